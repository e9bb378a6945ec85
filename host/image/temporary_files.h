// Temporary files that must not outlive the process: on SIGINT, SIGTERM or SIGHUP the handler
// removes them and exits with 128 + the signal number (130 for Ctrl-C), so an interrupted run
// leaves neither a partial image nor a stray temporary file.
#pragma once

#include <filesystem>

namespace rt {

void installSignalCleanup();  // once, in main(); also makes a too-large write fail with EFBIG
void registerTemporaryFile(const std::filesystem::path& path);
void unregisterTemporaryFile(const std::filesystem::path& path);

}  // namespace rt
