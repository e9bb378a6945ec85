// host/image/atomic_file.cpp: a file appears whole or not at all.
#include "image/atomic_file.h"
#include "base/errors.h"
#include "support.h"

#include <gtest/gtest.h>

#include <sys/stat.h>

namespace rt {
namespace {

std::span<const std::byte> bytesOf(const std::string& text) { return std::as_bytes(std::span(text)); }

std::size_t entries(const std::filesystem::path& directory) {
    return std::size_t(std::distance(std::filesystem::directory_iterator(directory), {}));
}

TEST(AtomicFile, AppearsOnlyWhenCommitted) {
    const test::TemporaryDirectory directory;
    const auto target = directory / "out.tga";
    {
        AtomicFile file(target);
        file.write(bytesOf("image"));
        EXPECT_FALSE(std::filesystem::exists(target));
        EXPECT_TRUE(std::filesystem::exists(file.temporaryPath()));
        file.commit();
    }
    EXPECT_EQ(test::readText(target), "image");
    EXPECT_EQ(entries(directory.path()), 1u);
}

TEST(AtomicFile, AnUncommittedFileLeavesTheOldOneAndNoTemporary) {
    const test::TemporaryDirectory directory;
    const auto target = directory / "out.tga";
    test::writeText(target, "good old image");
    {
        AtomicFile file(target);
        file.write(bytesOf("half a"));
    }  // an exception unwinding here, in a real run
    EXPECT_EQ(test::readText(target), "good old image");
    EXPECT_EQ(entries(directory.path()), 1u);
}

TEST(AtomicFile, GivesTheNewFileOrdinaryPermissions) {
    const test::TemporaryDirectory directory;
    const mode_t old = ::umask(022);
    {
        AtomicFile file(directory / "out.tga");
        file.commit();
    }
    ::umask(old);
    struct stat status {};
    ASSERT_EQ(::stat((directory / "out.tga").c_str(), &status), 0);
    EXPECT_EQ(status.st_mode & 0777, 0644u);
}

TEST(AtomicFile, RefusesAMissingDirectoryAndADirectoryAsTarget) {
    const test::TemporaryDirectory directory;
    EXPECT_THROW(AtomicFile(directory / "missing" / "out.tga"), RuntimeError);
    EXPECT_THROW(AtomicFile(directory.path()), RuntimeError);
    EXPECT_EQ(entries(directory.path()), 0u);
}

}  // namespace
}  // namespace rt
