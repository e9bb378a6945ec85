#include "image/temporary_files.h"

#include "base/errors.h"

#include <array>
#include <atomic>
#include <csignal>
#include <cstring>
#include <unistd.h>

namespace rt {

namespace {

// A signal handler may only use async-signal-safe calls, so the paths live in fixed slots
// that it can read without locks or allocation.
constexpr std::size_t slotCount = 8;
constexpr std::size_t pathCapacity = 4096;

struct Slot {
    std::atomic<bool> used{false};
    char path[pathCapacity]{};
};

std::array<Slot, slotCount> slots;

extern "C" void removeTemporariesAndExit(int signal) {
    for (Slot& slot : slots)
        if (slot.used.load()) ::unlink(slot.path);
    ::_exit(128 + signal);
}

}  // namespace

void installSignalCleanup() {
    struct sigaction action {};
    action.sa_handler = removeTemporariesAndExit;
    sigemptyset(&action.sa_mask);
    for (int signal : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&action.sa_mask, signal);
    for (int signal : {SIGINT, SIGTERM, SIGHUP}) sigaction(signal, &action, nullptr);
    // Past `ulimit -f` the kernel would kill us with SIGXFSZ mid-write; ignored, the write
    // fails with EFBIG instead and the error path removes the temporary file.
    std::signal(SIGXFSZ, SIG_IGN);
}

void registerTemporaryFile(const std::filesystem::path& path) {
    const std::string& text = path.native();
    if (text.size() >= pathCapacity) throw RuntimeError(text + ": path too long");
    for (Slot& slot : slots) {
        if (slot.used.load()) continue;
        std::memcpy(slot.path, text.c_str(), text.size() + 1);
        slot.used.store(true);
        return;
    }
    throw RuntimeError("too many temporary files open at once");
}

void unregisterTemporaryFile(const std::filesystem::path& path) {
    for (Slot& slot : slots)
        if (slot.used.load() && path.native() == slot.path) slot.used.store(false);
}

}  // namespace rt
