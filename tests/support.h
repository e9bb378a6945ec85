// Helpers shared by the tests: one backend of each kind per test process, image comparison,
// temporary folders, and running programs (raytrace itself) beside the test.
#pragma once

#include "render/backend.h"
#include "image/image.h"
#include "scene/scene.h"

#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace rt::test {

// The GPU backend on the default device, validation layer on: a render that makes the layer
// print anything throws, so every test that renders on the GPU checks validation too.
Backend& gpu();
Backend& cpu();
// The GPU backend runs on this machine's own CPU (lavapipe): GPU and CPU images are then the same
// bytes (host/vulkan/device_quirks.h).
bool onHostCpu();
// The GPU device ends loops early (a loop limit, probed when it opened).
bool gpuHasLoopLimit();

Image render(Backend& backend, const Scene& scene, Method method = Method::seed);

// GPU against CPU: byte-identical on lavapipe (measured: the prototype and every scene here);
// elsewhere at most 0.1 % of pixels may differ (GPU sqrt and division need not round as the
// CPU's do), and the test prints what it saw.
void expectParity(const Image& gpuImage, const Image& cpuImage, const std::string& what);

class TemporaryDirectory {
public:
    TemporaryDirectory();
    ~TemporaryDirectory();
    const std::filesystem::path& path() const { return path_; }
    std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

private:
    std::filesystem::path path_;
};

void writeText(const std::filesystem::path& path, const std::string& text);
std::string readText(const std::filesystem::path& path);

struct ProcessResult {
    int exitCode = -1;  // 128 + signal when a signal ended it
    std::string out, err;
    bool signalled = false;  // killed by a signal (so no handler of its own ran to the end)
};

using Environment = std::map<std::string, std::string>;

// A program running beside the test. Its output goes to files, so it can run as long as it
// likes while the test does other things; the destructor kills it if it still runs.
// `environment` adds to or overrides ours; `unset` names variables it does not get.
class Process {
public:
    Process(std::vector<std::string> argv, const Environment& environment = {},
            const std::vector<std::string>& unset = {});
    ~Process();
    Process(const Process&) = delete;
    Process& operator=(const Process&) = delete;

    int pid() const { return pid_; }
    bool running();
    ProcessResult wait();  // until it exits: its exit code and everything it printed
    std::string out() const;  // what it has printed so far
    std::string err() const;

private:
    TemporaryDirectory output_;
    int pid_ = -1;
    std::optional<int> exitCode_;
    bool signalled_ = false;
    void ended(int status);
};

// Runs build/.../raytrace with these arguments and waits for it.
ProcessResult runRaytrace(const std::vector<std::string>& arguments,
                          const Environment& environment = {},
                          const std::vector<std::string>& unset = {});
std::vector<std::string> raytraceCommand(const std::vector<std::string>& arguments);
// The same, run by another command with its arguments: {"setpriv", ...}, or
// {"/bin/sh", "-c", "ulimit -f 100 && exec \"$0\" \"$@\""}.
ProcessResult runRaytraceThrough(const std::vector<std::string>& wrapper,
                                 const std::vector<std::string>& arguments);
// Runs any program (an absolute path) with these arguments and waits for it.
ProcessResult runProgram(const std::string& program, const std::vector<std::string>& arguments);

// Checks `condition` every 50 ms until it holds or `seconds` have passed (they are many: the
// machine may be loaded, and a condition that holds returns at once). True if it held.
bool waitUntil(const std::function<bool()>& condition, double seconds = 120);

std::filesystem::path sourceDirectory();

// Where RT_FUZZ_CORPUS names a folder (the SceneFuzz.seedCorpus test), writes `text` there as
// one seed input of scene-fuzz; otherwise does nothing. Texts over 64 KiB are left out.
void addToFuzzCorpus(std::string_view text);
// One line of a CSV file as raytrace-bench writes it (RFC 4180 quoting), and back.
std::vector<std::string> splitCsvLine(const std::string& line);
std::string joinCsvLine(const std::vector<std::string>& fields);

}  // namespace rt::test
