// host/preview/save_name.cpp: S never overwrites an earlier image.
#include "preview/save_name.h"

#include "support.h"

#include <gtest/gtest.h>

namespace rt {
namespace {

TEST(SaveName, TheWantedNameWhileItIsFreeThenTheNextNumber) {
    const test::TemporaryDirectory directory;
    const auto wanted = directory / "shot.png";
    EXPECT_EQ(nextFreeName(wanted), wanted);
    test::writeText(wanted, "taken");
    EXPECT_EQ(nextFreeName(wanted), directory / "shot-2.png");
    test::writeText(directory / "shot-2.png", "taken");
    test::writeText(directory / "shot-4.png", "taken");
    EXPECT_EQ(nextFreeName(wanted), directory / "shot-3.png");
}

TEST(SaveName, ADanglingLinkIsTakenToo) {
    const test::TemporaryDirectory directory;
    std::filesystem::create_symlink(directory / "nowhere", directory / "shot.tga");
    EXPECT_EQ(nextFreeName(directory / "shot.tga"), directory / "shot-2.tga");
}

}  // namespace
}  // namespace rt
