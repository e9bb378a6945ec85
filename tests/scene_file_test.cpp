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

}  // namespace
}  // namespace rt
