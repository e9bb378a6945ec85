#include "support.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <poll.h>
#include <spawn.h>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace rt::test {

Backend& gpu() {
    static const std::unique_ptr<Backend> backend =
        makeBackend({.kind = BackendKind::gpu, .validation = true});
    return *backend;
}

Backend& cpu() {
    static const std::unique_ptr<Backend> backend = makeBackend({.kind = BackendKind::cpu});
    return *backend;
}

bool onLavapipe() { return gpu().deviceName().starts_with("llvmpipe"); }

Image render(Backend& backend, const Scene& scene, Method method) {
    RenderReport report;
    return backend.render(scene, {.method = method}, report);
}

Difference compare(const Image& a, const Image& b) {
    EXPECT_EQ(a.width, b.width);
    EXPECT_EQ(a.height, b.height);
    Difference difference;
    if (a.pixels.size() != b.pixels.size()) return {a.pixels.size(), 255};
    for (std::size_t i = 0; i < a.pixels.size(); ++i) {
        const Rgb8 p = a.pixels[i], q = b.pixels[i];
        const int step = std::max({std::abs(p.r - q.r), std::abs(p.g - q.g), std::abs(p.b - q.b)});
        if (step > 0) ++difference.pixels;
        difference.maxStep = std::max(difference.maxStep, step);
    }
    return difference;
}

void expectParity(const Image& gpuImage, const Image& cpuImage, const std::string& what) {
    const Difference d = compare(gpuImage, cpuImage);
    if (onLavapipe()) {
        EXPECT_EQ(d.pixels, 0u) << what << ": " << d.pixels << " pixels differ, by up to "
                                << d.maxStep << " steps";
        return;
    }
    const double fraction = double(d.pixels) / double(cpuImage.pixels.size());
    std::cout << what << " on " << gpu().deviceName() << ": " << d.pixels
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

// Reads both pipes until the child closes them, so neither can fill up and stall it.
void drain(int outFd, int errFd, ProcessResult& result) {
    pollfd fds[2] = {{outFd, POLLIN, 0}, {errFd, POLLIN, 0}};
    std::string* targets[2] = {&result.out, &result.err};
    int open = 2;
    while (open > 0) {
        if (::poll(fds, 2, -1) < 0) break;
        for (int i = 0; i < 2; ++i) {
            if (fds[i].fd < 0 || !(fds[i].revents & (POLLIN | POLLHUP))) continue;
            char buffer[4096];
            const ssize_t n = ::read(fds[i].fd, buffer, sizeof buffer);
            if (n > 0) {
                targets[i]->append(buffer, std::size_t(n));
            } else {
                ::close(fds[i].fd);
                fds[i].fd = -1;
                --open;
            }
        }
    }
}

}  // namespace

ProcessResult runRaytrace(const std::vector<std::string>& arguments,
                          const std::map<std::string, std::string>& environment) {
    std::vector<std::string> argv{RT_RAYTRACE_EXE};
    argv.insert(argv.end(), arguments.begin(), arguments.end());
    std::map<std::string, std::string> variables;
    for (char** e = environ; *e; ++e) {
        const std::string entry = *e;
        const auto equals = entry.find('=');
        variables[entry.substr(0, equals)] = equals == std::string::npos ? "" : entry.substr(equals + 1);
    }
    for (const auto& [name, value] : environment) variables[name] = value;
    std::vector<std::string> envStrings;
    for (const auto& [name, value] : variables) envStrings.push_back(name + "=" + value);

    std::vector<char*> argvPointers, envPointers;
    for (std::string& a : argv) argvPointers.push_back(a.data());
    for (std::string& e : envStrings) envPointers.push_back(e.data());
    argvPointers.push_back(nullptr);
    envPointers.push_back(nullptr);

    int outPipe[2], errPipe[2];
    if (::pipe(outPipe) != 0 || ::pipe(errPipe) != 0) throw std::runtime_error("pipe failed");
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, outPipe[1], 1);
    posix_spawn_file_actions_adddup2(&actions, errPipe[1], 2);
    posix_spawn_file_actions_addclose(&actions, outPipe[0]);
    posix_spawn_file_actions_addclose(&actions, errPipe[0]);
    pid_t pid = 0;
    const int spawned = posix_spawn(&pid, argvPointers[0], &actions, nullptr, argvPointers.data(),
                                    envPointers.data());
    posix_spawn_file_actions_destroy(&actions);
    ::close(outPipe[1]);
    ::close(errPipe[1]);
    ProcessResult result;
    if (spawned != 0) {
        ::close(outPipe[0]);
        ::close(errPipe[0]);
        throw std::runtime_error("cannot start " + argv[0]);
    }
    drain(outPipe[0], errPipe[0], result);
    int status = 0;
    ::waitpid(pid, &status, 0);
    result.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    return result;
}

std::filesystem::path sourceDirectory() { return RT_SOURCE_DIR; }

}  // namespace rt::test
