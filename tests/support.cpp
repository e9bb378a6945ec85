#include "support.h"

#include "image/compare.h"
#include "vulkan/device_quirks.h"

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <fcntl.h>
#include <fstream>
#include <functional>
#include <spawn.h>
#include <sstream>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

extern char** environ;

namespace rt::test {

namespace {

// The tests' pipeline caches go to a folder of their own, not the user's cache; child
// processes (the raytrace program) inherit it.
const bool cacheOutsideHome = [] {
    const auto folder = std::filesystem::temp_directory_path() / "raytrace-test-cache";
    ::setenv("XDG_CACHE_HOME", folder.c_str(), 1);
    return true;
}();

}  // namespace

Backend& gpu() {
    static const std::unique_ptr<Backend> backend =
        makeBackend({.kind = BackendKind::gpu, .validation = true});
    return *backend;
}

Backend& cpu() {
    static const std::unique_ptr<Backend> backend = makeBackend({.kind = BackendKind::cpu});
    return *backend;
}

bool onHostCpu() { return gpu().quirks()->hostCpu; }

bool gpuHasLoopLimit() { return gpu().quirks()->loopLimit.has_value(); }

Image render(Backend& backend, const Scene& scene, Method method) {
    RenderReport report;
    return backend.render(scene, {.method = method}, report);
}

void expectParity(const Image& gpuImage, const Image& cpuImage, const std::string& what) {
    const ImageError d = compareImages(gpuImage, cpuImage);
    if (onHostCpu()) {
        EXPECT_EQ(d.differentPixels, 0u) << what << ": " << d.differentPixels
                                         << " pixels differ, by up to " << d.maxStep << " steps";
        return;
    }
    const double fraction = double(d.differentPixels) / double(cpuImage.pixels.size());
    std::cout << what << " on " << gpu().deviceName() << ": " << d.differentPixels
              << " pixels differ (" << 100 * fraction << " %), max " << d.maxStep << " steps\n";
    EXPECT_LE(fraction, 0.001) << what;
}

TemporaryDirectory::TemporaryDirectory() {
    std::string pattern = (std::filesystem::temp_directory_path() / "raytrace-test-XXXXXX").string();
    if (!::mkdtemp(pattern.data())) throw std::runtime_error("mkdtemp failed");
    path_ = pattern;
}

TemporaryDirectory::~TemporaryDirectory() {
    std::error_code ignored;
    std::filesystem::permissions(path_, std::filesystem::perms::owner_all,
                                 std::filesystem::perm_options::add, ignored);
    std::filesystem::remove_all(path_, ignored);
}

void writeText(const std::filesystem::path& path, const std::string& text) {
    std::ofstream(path, std::ios::binary) << text;
}

std::string readText(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

namespace {

std::vector<std::string> environmentStrings(const Environment& environment,
                                            const std::vector<std::string>& unset) {
    std::map<std::string, std::string> variables;
    for (char** e = environ; *e; ++e) {
        const std::string entry = *e;
        const auto equals = entry.find('=');
        variables[entry.substr(0, equals)] =
            equals == std::string::npos ? "" : entry.substr(equals + 1);
    }
    for (const auto& [name, value] : environment) variables[name] = value;
    for (const std::string& name : unset) variables.erase(name);
    std::vector<std::string> strings;
    for (const auto& [name, value] : variables) strings.push_back(name + "=" + value);
    return strings;
}

std::vector<char*> pointers(std::vector<std::string>& strings) {
    std::vector<char*> result;
    for (std::string& s : strings) result.push_back(s.data());
    result.push_back(nullptr);
    return result;
}

}  // namespace

Process::Process(std::vector<std::string> argv, const Environment& environment,
                 const std::vector<std::string>& unset) {
    std::vector<std::string> envStrings = environmentStrings(environment, unset);
    const std::vector<char*> argvPointers = pointers(argv);
    const std::vector<char*> envPointers = pointers(envStrings);
    const std::string out = (output_ / "out").string(), err = (output_ / "err").string();
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    posix_spawn_file_actions_addopen(&actions, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    pid_t pid = 0;
    const int spawned = posix_spawnp(&pid, argvPointers[0], &actions, nullptr, argvPointers.data(),
                                     envPointers.data());
    posix_spawn_file_actions_destroy(&actions);
    if (spawned != 0) throw std::runtime_error("cannot start " + argv[0]);
    pid_ = pid;
}

Process::~Process() {
    if (!running()) return;
    ::kill(pid_, SIGKILL);
    wait();
}

bool Process::running() {
    if (exitCode_) return false;
    int status = 0;
    if (::waitpid(pid_, &status, WNOHANG) != pid_) return true;
    ended(status);
    return false;
}

void Process::ended(int status) {
    exitCode_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    signalled_ = WIFSIGNALED(status);
}

ProcessResult Process::wait() {
    if (!exitCode_) {
        int status = 0;
        ::waitpid(pid_, &status, 0);
        ended(status);
    }
    return {*exitCode_, out(), err(), signalled_};
}

std::string Process::out() const { return readText(output_ / "out"); }
std::string Process::err() const { return readText(output_ / "err"); }

std::vector<std::string> raytraceCommand(const std::vector<std::string>& arguments) {
    std::vector<std::string> argv{RT_RAYTRACE_EXE};
    argv.insert(argv.end(), arguments.begin(), arguments.end());
    return argv;
}

ProcessResult runRaytrace(const std::vector<std::string>& arguments,
                          const Environment& environment, const std::vector<std::string>& unset) {
    return Process(raytraceCommand(arguments), environment, unset).wait();
}

ProcessResult runRaytraceThrough(const std::vector<std::string>& wrapper,
                                 const std::vector<std::string>& arguments) {
    std::vector<std::string> argv = wrapper;
    for (std::string& a : raytraceCommand(arguments)) argv.push_back(std::move(a));
    return Process(argv).wait();
}

ProcessResult runProgram(const std::string& program, const std::vector<std::string>& arguments) {
    std::vector<std::string> argv{program};
    argv.insert(argv.end(), arguments.begin(), arguments.end());
    return Process(argv).wait();
}

bool waitUntil(const std::function<bool()>& condition, double seconds) {
    const auto deadline = std::chrono::steady_clock::now() +
                          std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                              std::chrono::duration<double>(seconds));
    while (!condition()) {
        if (std::chrono::steady_clock::now() > deadline) return false;
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return true;
}

std::filesystem::path sourceDirectory() { return RT_SOURCE_DIR; }

void addToFuzzCorpus(std::string_view text) {
    const char* corpus = std::getenv("RT_FUZZ_CORPUS");
    if (!corpus || text.size() > 65536) return;
    char name[32];
    std::snprintf(name, sizeof name, "test-%016zx", std::hash<std::string_view>{}(text));
    std::ofstream(std::filesystem::path(corpus) / name, std::ios::binary) << text;
}

std::vector<std::string> splitCsvLine(const std::string& line) {
    std::vector<std::string> fields(1);
    bool quoted = false;
    for (std::size_t i = 0; i < line.size(); ++i) {
        const char c = line[i];
        if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
            fields.back() += '"';
            ++i;
        } else if (c == '"') {
            quoted = !quoted;
        } else if (c == ',' && !quoted) {
            fields.emplace_back();
        } else {
            fields.back() += c;
        }
    }
    return fields;
}

std::string joinCsvLine(const std::vector<std::string>& fields) {
    std::string line;
    for (std::size_t i = 0; i < fields.size(); ++i) {
        if (i) line += ',';
        if (fields[i].find_first_of(",\"") == std::string::npos) {
            line += fields[i];
            continue;
        }
        line += '"';
        for (char c : fields[i]) line += c == '"' ? std::string("\"\"") : std::string(1, c);
        line += '"';
    }
    return line;
}

}  // namespace rt::test
