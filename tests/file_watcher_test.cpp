// host/preview/file_watcher.cpp: the scene file's changes wake the preview, whichever way an
// editor saves it.
#include "preview/file_watcher.h"

#include "support.h"

#include <gtest/gtest.h>

#include <condition_variable>
#include <mutex>

namespace rt {
namespace {

// Counts the watcher's calls; waits for the next one.
class Calls {
public:
    std::function<void()> callback() {
        return [this] {
            const std::lock_guard lock(mutex_);
            ++count_;
            changed_.notify_all();
        };
    }
    // True once the count passes `seen` (a generous deadline: the machine may be loaded).
    bool after(int seen) {
        std::unique_lock lock(mutex_);
        return changed_.wait_for(lock, std::chrono::seconds(60), [&] { return count_ > seen; });
    }
    int count() {
        const std::lock_guard lock(mutex_);
        return count_;
    }

private:
    std::mutex mutex_;
    std::condition_variable changed_;
    int count_ = 0;
};

TEST(FileWatcher, SeesWritesRenamesAndRemovalsOfItsFile) {
    const test::TemporaryDirectory directory;
    const auto file = directory / "scene.txt";
    test::writeText(file, "one");
    Calls calls;
    const FileWatcher watcher(file, calls.callback());

    test::writeText(file, "two");  // in place
    ASSERT_TRUE(calls.after(0));

    int seen = calls.count();
    test::writeText(directory / "scene.txt.new", "three");
    std::filesystem::rename(directory / "scene.txt.new", file);  // as editors save
    ASSERT_TRUE(calls.after(seen));

    seen = calls.count();
    std::filesystem::remove(file);
    EXPECT_TRUE(calls.after(seen));
}

TEST(FileWatcher, AFolderThatCannotBeWatchedIsARuntimeError) {
    EXPECT_THROW(FileWatcher("/no/such/folder/scene.txt", [] {}), std::runtime_error);
}

}  // namespace
}  // namespace rt
