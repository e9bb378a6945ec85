#include "preview/file_watcher.h"

#include "base/errors.h"

#include <array>
#include <cerrno>
#include <cstring>
#include <poll.h>
#include <sys/eventfd.h>
#include <sys/inotify.h>
#include <unistd.h>

namespace rt {

namespace {

constexpr std::uint32_t fileEvents =
    IN_CLOSE_WRITE | IN_MOVED_TO | IN_CREATE | IN_DELETE | IN_MOVED_FROM;

[[noreturn]] void fail(const std::filesystem::path& folder, const char* what) {
    throw RuntimeError(folder.string() + ": cannot watch for changes (" + what + ": " +
                       std::strerror(errno) + ")");
}

}  // namespace

FileWatcher::FileWatcher(const std::filesystem::path& file, std::function<void()> changed) {
    const std::filesystem::path absolute = std::filesystem::absolute(file);
    const std::filesystem::path folder = absolute.parent_path();
    inotify_ = ::inotify_init1(IN_CLOEXEC | IN_NONBLOCK);
    if (inotify_ < 0) fail(folder, "inotify_init1");
    stop_ = ::eventfd(0, EFD_CLOEXEC);
    if (stop_ < 0 || ::inotify_add_watch(inotify_, folder.c_str(), fileEvents) < 0) {
        const int error = errno;
        ::close(inotify_);
        if (stop_ >= 0) ::close(stop_);
        errno = error;
        fail(folder, stop_ < 0 ? "eventfd" : "inotify_add_watch");
    }
    thread_ = std::jthread([this, name = absolute.filename().string(), changed = std::move(changed)] {
        watch(name, changed);
    });
}

FileWatcher::~FileWatcher() {
    const std::uint64_t one = 1;
    [[maybe_unused]] const ssize_t written = ::write(stop_, &one, sizeof one);
    thread_.join();
    ::close(stop_);
    ::close(inotify_);
}

void FileWatcher::watch(const std::string& name, const std::function<void()>& changed) const {
    std::array<pollfd, 2> fds{pollfd{inotify_, POLLIN, 0}, pollfd{stop_, POLLIN, 0}};
    // Aligned for inotify_event; room for many events with names of any length.
    alignas(inotify_event) std::array<char, 16 * 1024> buffer;
    for (;;) {
        if (::poll(fds.data(), fds.size(), -1) < 0) {
            if (errno == EINTR) continue;
            return;
        }
        if (fds[1].revents) return;
        bool matched = false;
        for (;;) {
            const ssize_t length = ::read(inotify_, buffer.data(), buffer.size());
            if (length <= 0) break;  // EAGAIN: everything read
            for (ssize_t offset = 0; offset < length;) {
                const auto* event = reinterpret_cast<const inotify_event*>(buffer.data() + offset);
                if ((event->len > 0 && name == event->name) || (event->mask & IN_Q_OVERFLOW))
                    matched = true;
                offset += ssize_t(sizeof(inotify_event) + event->len);
            }
        }
        // One call for a burst of events (an editor's save is several): the preview reloads
        // once and reads the file as it is now.
        if (matched) changed();
    }
}

}  // namespace rt
