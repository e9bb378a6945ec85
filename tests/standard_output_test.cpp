// host/image/standard_output.cpp through the program: OUTPUT - writes the image to a pipe,
// byte for byte what a file gets, and nothing else; a reader that goes away is one message and
// exit 1, never a silent SIGPIPE.
#include "image/read_image.h"
#include "support.h"

#include <gtest/gtest.h>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>

extern char** environ;

namespace rt {
namespace {

const std::string defaultScene = (test::sourceDirectory() / "scenes/codermind.txt").string();

// raytrace ARGUMENTS | cat > FILE: the program's stdout is a pipe, as in a shell.
test::ProcessResult runIntoPipe(const std::vector<std::string>& arguments,
                                const std::filesystem::path& file) {
    return test::runRaytraceThrough(
        {"/bin/bash", "-c", "set -o pipefail; \"$0\" \"$@\" | cat > '" + file.string() + "'"},
        arguments);
}

long lineCount(const std::string& text) { return std::ranges::count(text, '\n'); }

TEST(StandardOutput, APngThroughAPipeIsTheImageAndTheBytesOfTheFile) {
    const test::TemporaryDirectory directory;
    const auto file = directory / "file.png", piped = directory / "piped.png";
    const auto direct = test::runRaytrace({defaultScene, file.string(), "--validate"});
    ASSERT_EQ(direct.exitCode, 0) << direct.err;
    const auto result =
        runIntoPipe({defaultScene, "-", "--format", "png", "--validate", "--stats"}, piped);
    ASSERT_EQ(result.exitCode, 0) << result.err;
    EXPECT_EQ(readImage(piped), readImage(file));
    EXPECT_EQ(test::readText(piped), test::readText(file));
    // --stats went to stderr: stdout held the PNG and nothing else.
    EXPECT_NE(result.err.find("render    gpu"), std::string::npos) << result.err;
    EXPECT_EQ(result.out, "");
}

// The TGA goes out band by band as they are rendered (three bands of 200, 200, 80 rows here).
TEST(StandardOutput, ATgaStreamedInBandsThroughAPipeIsTheBytesOfTheFile) {
    const test::TemporaryDirectory directory;
    const auto file = directory / "file.tga", piped = directory / "piped.tga";
    ASSERT_EQ(test::runRaytrace({defaultScene, file.string(), "--backend", "cpu"}).exitCode, 0);
    const auto result = runIntoPipe(
        {defaultScene, "-", "--format", "tga", "--backend", "cpu", "--band-rows", "200"}, piped);
    ASSERT_EQ(result.exitCode, 0) << result.err;
    EXPECT_EQ(result.err, "");
    EXPECT_EQ(test::readText(piped), test::readText(file));
    EXPECT_EQ(readImage(piped), readImage(file));
}

TEST(StandardOutput, NeedsFormatAndAFormatMustAgreeWithAFileName) {
    const test::TemporaryDirectory directory;
    const auto piped = directory / "piped";
    const auto without = runIntoPipe({defaultScene, "-", "--backend", "cpu"}, piped);
    EXPECT_EQ(without.exitCode, 2);
    EXPECT_EQ(without.err, "raytrace: OUTPUT - writes to standard output: say which format with "
                           "--format tga or --format png\n");
    EXPECT_EQ(std::filesystem::file_size(piped), 0u);

    const auto out = directory / "out.tga";
    const auto disagrees =
        test::runRaytrace({defaultScene, out.string(), "--format", "png", "--backend", "cpu"});
    EXPECT_EQ(disagrees.exitCode, 2);
    EXPECT_NE(disagrees.err.find("--format png disagrees with the file's extension"),
              std::string::npos) << disagrees.err;
    EXPECT_FALSE(std::filesystem::exists(out));
    const auto agrees =
        test::runRaytrace({defaultScene, out.string(), "--format", "tga", "--backend", "cpu"});
    EXPECT_EQ(agrees.exitCode, 0) << agrees.err;
    EXPECT_EQ(readImage(out).width, 640);
}

// script(1) gives the program a terminal as standard output.
TEST(StandardOutput, ATerminalIsRefused) {
    std::string command;
    for (const std::string& a : test::raytraceCommand({defaultScene, "-", "--format", "png"}))
        command += "'" + a + "' ";
    const auto result = test::runProgram("/usr/bin/script", {"-qec", command, "/dev/null"});
    EXPECT_EQ(result.exitCode, 2) << result.out;
    EXPECT_NE(result.out.find("raytrace: OUTPUT - writes the image to standard output, which is "
                              "a terminal"),
              std::string::npos)
        << result.out;
    EXPECT_EQ(result.out.find("PNG"), std::string::npos);  // and no image on it
}

// `| head -c 10`: head takes the TGA header's first bytes and goes; the image (900 KiB, more
// than a pipe holds) then meets a closed pipe.
TEST(StandardOutput, AReaderThatStopsEarlyGivesExitOneAndOneMessage) {
    const auto result = test::runRaytraceThrough(
        {"/bin/bash", "-c", "set -o pipefail; \"$0\" \"$@\" | head -c 10 > /dev/null"},
        {defaultScene, "-", "--format", "tga", "--backend", "cpu"});
    EXPECT_EQ(result.exitCode, 1) << result.err;
    EXPECT_FALSE(result.signalled);
    EXPECT_EQ(lineCount(result.err), 1) << result.err;
    EXPECT_EQ(result.err,
              "raytrace: <stdout>: the reader closed the pipe before the image was written\n");
}

// A pipe whose reading end is closed before the program starts: its first write fails, for
// certain, however small the image (a PNG is written in one go at the end).
TEST(StandardOutput, APipeClosedBeforeTheStartGivesExitOneAndOneMessage) {
    const test::TemporaryDirectory directory;
    const std::string err = (directory / "err").string();
    int ends[2];
    ASSERT_EQ(::pipe(ends), 0);
    ::close(ends[0]);
    std::vector<std::string> argv =
        test::raytraceCommand({defaultScene, "-", "--format", "png", "--backend", "cpu"});
    std::vector<char*> pointers;
    for (std::string& a : argv) pointers.push_back(a.data());
    pointers.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, ends[1], STDOUT_FILENO);
    posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, err.c_str(),
                                     O_WRONLY | O_CREAT | O_TRUNC, 0600);
    // The test process may ignore SIGPIPE itself: the child gets the default, as from a shell.
    posix_spawnattr_t attributes;
    posix_spawnattr_init(&attributes);
    sigset_t defaults;
    sigemptyset(&defaults);
    sigaddset(&defaults, SIGPIPE);
    posix_spawnattr_setsigdefault(&attributes, &defaults);
    posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGDEF);
    pid_t pid = 0;
    ASSERT_EQ(posix_spawn(&pid, pointers[0], &actions, &attributes, pointers.data(), environ), 0);
    posix_spawn_file_actions_destroy(&actions);
    posix_spawnattr_destroy(&attributes);
    ::close(ends[1]);
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    ASSERT_TRUE(WIFEXITED(status)) << "ended by signal " << WTERMSIG(status);
    EXPECT_EQ(WEXITSTATUS(status), 1);
    EXPECT_EQ(test::readText(err),
              "raytrace: <stdout>: the reader closed the pipe before the image was written\n");
}

}  // namespace
}  // namespace rt
