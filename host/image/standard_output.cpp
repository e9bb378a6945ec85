#include "image/standard_output.h"

#include "base/errors.h"

#include <cerrno>
#include <cstring>
#include <string>
#include <unistd.h>

namespace rt {

namespace {

[[noreturn]] void fail(int error) {
    if (error == EPIPE)
        throw RuntimeError(std::string(standardOutputName) +
                           ": the reader closed the pipe before the image was written");
    throw RuntimeError(std::string(standardOutputName) + ": cannot write: " + std::strerror(error));
}

}  // namespace

StandardOutput::StandardOutput() {
    if (::isatty(STDOUT_FILENO))
        throw InputError("OUTPUT - writes the image to standard output, which is a terminal: "
                         "redirect it to a file or a pipe");
}

void StandardOutput::write(std::span<const std::byte> bytes) {
    while (!bytes.empty()) {
        const ssize_t written = ::write(STDOUT_FILENO, bytes.data(), bytes.size());
        if (written < 0) {
            if (errno == EINTR) continue;
            fail(errno);
        }
        bytes = bytes.subspan(std::size_t(written));
    }
}

void StandardOutput::commit() {}

}  // namespace rt
