#include "image/atomic_file.h"

#include "base/errors.h"
#include "image/temporary_files.h"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <string>
#include <sys/stat.h>
#include <unistd.h>

namespace rt {

namespace {

mode_t currentUmask() {
    const mode_t mask = ::umask(0);
    ::umask(mask);
    return mask;
}

}  // namespace

AtomicFile::AtomicFile(std::filesystem::path target) : target_(std::move(target)) {
    if (std::filesystem::is_directory(target_))
        throw RuntimeError(target_.string() + ": is a directory, cannot write the image there");
    std::filesystem::path directory = target_.parent_path();
    if (directory.empty()) directory = ".";
    std::string pattern = (directory / ("." + target_.filename().string() + ".XXXXXX")).string();
    fd_ = ::mkstemp(pattern.data());
    if (fd_ < 0) fail("cannot create a file in its directory");
    temporary_ = pattern;
    registerTemporaryFile(temporary_);
    // mkstemp makes the file 0600; give the image the permissions any new file would get.
    ::fchmod(fd_, 0666 & ~currentUmask());
}

AtomicFile::~AtomicFile() {
    if (fd_ >= 0) ::close(fd_);
    if (!temporary_.empty()) {
        ::unlink(temporary_.c_str());
        unregisterTemporaryFile(temporary_);
    }
}

void AtomicFile::write(std::span<const std::byte> bytes) {
    while (!bytes.empty()) {
        const ssize_t written = ::write(fd_, bytes.data(), bytes.size());
        if (written < 0) {
            if (errno == EINTR) continue;
            fail("cannot write");
        }
        bytes = bytes.subspan(std::size_t(written));
    }
}

void AtomicFile::commit() {
    if (::fsync(fd_) != 0) fail("cannot flush");
    const int fd = fd_;
    fd_ = -1;
    if (::close(fd) != 0) fail("cannot close");
    if (::rename(temporary_.c_str(), target_.c_str()) != 0) fail("cannot rename into place");
    unregisterTemporaryFile(temporary_);
    temporary_.clear();
}

void AtomicFile::fail(const char* what) {
    const int error = errno;  // before anything below can change it
    throw RuntimeError(target_.string() + ": " + what + ": " + std::strerror(error));
}

}  // namespace rt
