// Tells when a file may have changed, so the preview can reload it without polling. It
// watches the file's folder, not the file: editors often save by writing a new file and
// renaming it over the old one, which a watch on the old file would not see.
#pragma once

#include <filesystem>
#include <functional>
#include <thread>

namespace rt {

class FileWatcher {
public:
    // `changed` runs on the watcher's own thread after the file was written and closed,
    // renamed onto, created or removed (once for a burst of such events).
    // RuntimeError if the folder cannot be watched.
    FileWatcher(const std::filesystem::path& file, std::function<void()> changed);
    ~FileWatcher();  // stops and joins the thread
    FileWatcher(const FileWatcher&) = delete;
    FileWatcher& operator=(const FileWatcher&) = delete;

private:
    void watch(const std::string& name, const std::function<void()>& changed) const;

    int inotify_ = -1;
    int stop_ = -1;  // an eventfd the destructor signals
    std::jthread thread_;
};

}  // namespace rt
