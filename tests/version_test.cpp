// host/cli/version.cpp and cmake/version.cmake: --version names the program's version, the
// Vulkan loader's and the device's driver, and exits 0 even where there is no device.
#include "support.h"

#include <gtest/gtest.h>

namespace rt {
namespace {

TEST(Version, NamesTheProgramTheLoaderAndTheDevicesDriver) {
    const auto result = test::runRaytrace({"--version"});
    EXPECT_EQ(result.exitCode, 0) << result.err;
    EXPECT_EQ(result.err, "");
    EXPECT_TRUE(result.out.starts_with("raytrace " RT_PROJECT_VERSION)) << result.out;
    // This test is built from a git checkout (a worktree's .git is a file).
    if (std::filesystem::exists(test::sourceDirectory() / ".git")) {
        EXPECT_NE(result.out.find(" (git "), std::string::npos) << result.out;
    }
    EXPECT_NE(result.out.find("\nVulkan loader 1."), std::string::npos) << result.out;
    EXPECT_NE(result.out.find("\ndevice 0: llvmpipe"), std::string::npos) << result.out;
    EXPECT_NE(result.out.find("driver llvmpipe Mesa"), std::string::npos) << result.out;
}

TEST(Version, SaysThereIsNoDeviceAndStillExitsZero) {
    const auto result = test::runRaytrace({"--version"}, {{"VK_DRIVER_FILES", "/nonexistent.json"}});
    EXPECT_EQ(result.exitCode, 0) << result.err;
    EXPECT_NE(result.out.find("\nVulkan loader 1."), std::string::npos) << result.out;
    EXPECT_NE(result.out.find("\nno Vulkan device: no Vulkan driver found"), std::string::npos)
        << result.out;
}

TEST(Version, ADeviceThatIsNotThereIsBadInput) {
    const auto result = test::runRaytrace({"--version", "--device", "9"});
    EXPECT_EQ(result.exitCode, 2);
    EXPECT_NE(result.err.find("--device 9"), std::string::npos) << result.err;
}

// A source tree outside git (a release tarball): the header has the version and no git part.
TEST(Version, ATreeWithoutGitGivesTheVersionAlone) {
    const test::TemporaryDirectory directory;
    const auto header = directory / "raytrace_version.h";
    const auto result = test::runProgram(
        RT_CMAKE_COMMAND, {"-DSOURCE_DIR=" + directory.path().string(), "-DVERSION=7.3",
                           "-DOUTPUT=" + header.string(),
                           "-P", (test::sourceDirectory() / "cmake/version.cmake").string()});
    ASSERT_EQ(result.exitCode, 0) << result.err;
    const std::string text = test::readText(header);
    EXPECT_NE(text.find("programVersion = \"7.3\""), std::string::npos) << text;
    EXPECT_NE(text.find("gitDescription = \"\""), std::string::npos) << text;
}

}  // namespace
}  // namespace rt
