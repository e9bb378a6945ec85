// host/scene/scene_file.cpp: what cannot be a scene text is refused before it is parsed, in
// time and memory that do not depend on how much there is of it.
#include "scene/scene_file.h"
#include "support.h"

#include <gtest/gtest.h>

#include <fcntl.h>
#include <unistd.h>

namespace rt {
namespace {

template <class Run>
std::string refusalOf(Run run) {
    try {
        run();
    } catch (const InputError& error) {
        return error.what();
    }
    return "(accepted)";
}

TEST(SceneFile, ReadsTheTextAsItIs) {
    const test::TemporaryDirectory directory;
    const std::string text = "Scene {\r\n\tVersion.Major = 1; }\n// \xC3\xA9t\xC3\xA9\n";
    test::writeText(directory / "scene.txt", text);
    EXPECT_EQ(readSceneFile(directory / "scene.txt"), text);
}

TEST(SceneFile, RefusesAFileLargerThanAGibibyteWithoutReadingIt) {
    const test::TemporaryDirectory directory;
    const auto path = directory / "huge.txt";
    // Sparse: 1 GiB and one byte that take no room on the disk.
    const int fd = ::open(path.c_str(), O_CREAT | O_WRONLY, 0644);
    ASSERT_GE(fd, 0);
    ASSERT_EQ(::ftruncate(fd, off_t(maxSceneBytes) + 1), 0);
    ::close(fd);
    EXPECT_EQ(refusalOf([&] { readSceneFile(path); }),
              path.string() + ": is larger than a scene file may be (1 GiB)");
}

TEST(SceneFile, RefusesADeviceThatNeverEndsAtItsFirstBytes) {
    EXPECT_EQ(refusalOf([] { readSceneFile("/dev/zero"); }),
              "/dev/zero:1: contains a NUL byte: not a scene text file");
}

TEST(SceneFile, NamesTheLineOfBinaryDataPastTheFirstChunk) {
    const test::TemporaryDirectory directory;
    const std::string lines(100'000, '\n');  // more than one 64 KiB chunk
    test::writeText(directory / "scene.txt", lines + "x\x7F");
    EXPECT_EQ(refusalOf([&] { readSceneFile(directory / "scene.txt"); }),
              (directory / "scene.txt").string() +
                  ":100001: contains control character 0x7F: not a scene text file");
}

// Opened, but every read fails: /proc/self/mem at offset 0, which no process maps. As root
// (where permissions do not stop a read) this is a real read error that can still be made.
TEST(SceneFile, SaysWhyAFileCannotBeRead) {
    EXPECT_EQ(refusalOf([] { readSceneFile("/proc/self/mem"); }),
              "/proc/self/mem: cannot be read: Input/output error");
}

TEST(SceneFile, SaysWhyAFileCannotBeOpened) {
    const test::TemporaryDirectory directory;
    test::writeText(directory / "file", "");
    const auto path = directory / "file" / "scene.txt";  // a file where a folder should be
    EXPECT_EQ(refusalOf([&] { readSceneFile(path); }),
              path.string() + ": cannot be opened: Not a directory");
}

// `-` is standard input. Here the test's own stdin is swapped for a file for the call.
TEST(SceneFile, DashReadsStandardInputAndIsCalledStdinInMessages) {
    const test::TemporaryDirectory directory;
    test::writeText(directory / "scene.txt", "Scene {}\n\nbinary \x01\n");
    const int saved = ::dup(STDIN_FILENO);
    const int file = ::open((directory / "scene.txt").c_str(), O_RDONLY);
    ASSERT_GE(file, 0);
    ::dup2(file, STDIN_FILENO);
    ::close(file);
    const std::string refusal = refusalOf([] { readSceneFile("-"); });
    ::dup2(saved, STDIN_FILENO);
    ::close(saved);
    EXPECT_EQ(refusal, "<stdin>:3: contains control character 0x01: not a scene text file");
    EXPECT_EQ(sceneSourceName("-"), "<stdin>");
    EXPECT_EQ(sceneSourceName("./-"), "./-");  // a file that is called `-`
}

// The program with SCENE -: a scene through a pipe gives the very bytes the file gives.
TEST(SceneFile, AScenePipedToTheProgramRendersTheSameBytesAsTheFile) {
    const test::TemporaryDirectory directory;
    const std::string scene = (test::sourceDirectory() / "scenes/codermind.txt").string();
    const auto fromFile = directory / "file.tga", fromPipe = directory / "pipe.tga";
    const auto file = test::runRaytrace({scene, fromFile.string(), "--backend", "cpu"});
    ASSERT_EQ(file.exitCode, 0) << file.err;
    const auto piped = test::runRaytraceThrough(
        {"/bin/bash", "-c", "set -o pipefail; cat '" + scene + "' | \"$0\" \"$@\""},
        {"-", fromPipe.string(), "--backend", "cpu"});
    ASSERT_EQ(piped.exitCode, 0) << piped.err;
    EXPECT_EQ(piped.err, "");
    EXPECT_EQ(test::readText(fromPipe), test::readText(fromFile));
}

TEST(SceneFile, ABrokenSceneOnStandardInputIsNamedStdinWithItsLine) {
    const test::TemporaryDirectory directory;
    test::writeText(directory / "bad.txt",
                    "Scene { Version.Major = 1; Version.Minor = 0;\n"
                    "NumberOfMaterials = 0; NumberOfSpheres = 1; NumberOfLights = 0; }\n"
                    "\n"
                    "Sphere0 { Center = 0, 0, 0; Size = 1; Material.Id = 3; }\n");
    const auto out = directory / "out.tga";
    const auto result = test::runRaytraceThrough(
        {"/bin/bash", "-c", "exec \"$0\" \"$@\" < '" + (directory / "bad.txt").string() + "'"},
        {"-", out.string()});
    EXPECT_EQ(result.exitCode, 2);
    EXPECT_EQ(result.err, "raytrace: <stdin>:4: Sphere0: Material.Id 3 is out of range (0 materials)\n");
    EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace
}  // namespace rt
