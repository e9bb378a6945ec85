#include "scene/scene_file.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <string_view>
#include <sys/stat.h>
#include <unistd.h>

namespace rt {

namespace {

class FileDescriptor {
public:
    explicit FileDescriptor(int fd) : fd_(fd) {}
    ~FileDescriptor() { ::close(fd_); }
    FileDescriptor(const FileDescriptor&) = delete;
    FileDescriptor& operator=(const FileDescriptor&) = delete;
    int get() const { return fd_; }

private:
    int fd_;
};

bool isControl(char c) {
    const auto u = static_cast<unsigned char>(c);
    return (u < 0x20 && c != '\t' && c != '\n' && c != '\r') || u == 0x7F;
}

// An image or an executable given by mistake would only give a baffling syntax error.
// `line` is the line the chunk starts on; it is advanced past the chunk.
void refuseBinary(std::string_view chunk, long& line, const std::string& source) {
    const auto bad = std::find_if(chunk.begin(), chunk.end(), isControl);
    line += std::count(chunk.begin(), bad, '\n');
    if (bad == chunk.end()) return;
    const char* hex = "0123456789ABCDEF";
    const auto u = static_cast<unsigned char>(*bad);
    const std::string what =
        u == 0 ? "a NUL byte" : std::string("control character 0x") + hex[u >> 4] + hex[u & 15];
    throw InputError(source + ":" + std::to_string(line) + ": contains " + what +
                     ": not a scene text file");
}

[[noreturn]] void refuseSize(const std::string& source) {
    throw InputError(source + ": is larger than a scene file may be (1 GiB)");
}

// The text behind an open descriptor, checked as it comes.
std::string readSceneText(int fd, const std::string& source) {
    struct stat status {};
    if (::fstat(fd, &status) != 0)
        throw InputError(source + ": cannot be read: " + std::strerror(errno));
    if (S_ISDIR(status.st_mode)) throw InputError(source + ": is a directory, not a scene file");
    std::string text;
    if (S_ISREG(status.st_mode)) {
        if (std::size_t(status.st_size) > maxSceneBytes) refuseSize(source);
        text.reserve(std::size_t(status.st_size));  // one allocation, not a doubling string
    }
    // In chunks, checked as they come: a device that never ends is refused at its first one.
    long line = 1;
    char chunk[1 << 16];
    for (;;) {
        const ssize_t n = ::read(fd, chunk, sizeof chunk);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) throw InputError(source + ": cannot be read: " + std::strerror(errno));
        if (n == 0) return text;
        refuseBinary(std::string_view(chunk, std::size_t(n)), line, source);
        if (text.size() + std::size_t(n) > maxSceneBytes) refuseSize(source);
        text.append(chunk, std::size_t(n));
    }
}

}  // namespace

std::string sceneSourceName(const std::filesystem::path& path) {
    return path == "-" ? "<stdin>" : path.string();
}

std::string readSceneFile(const std::filesystem::path& path) {
    const std::string source = sceneSourceName(path);
    if (path == "-") return readSceneText(STDIN_FILENO, source);  // not ours to close
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) {
        if (errno == ENOENT) throw InputError(source + ": no such file");
        throw InputError(source + ": cannot be opened: " + std::strerror(errno));
    }
    const FileDescriptor file(fd);
    return readSceneText(fd, source);
}

}  // namespace rt
