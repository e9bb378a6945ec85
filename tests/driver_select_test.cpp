// host/vulkan/driver_select.cpp: which drivers the loader is asked to open.
#include "vulkan/driver_select.h"

#include "support.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

namespace rt::vulkan {
namespace {

TEST(DriverSelect, ADeviceNamedAfterADriverSelectsThatDriver) {
    for (const bool drm : {false, true}) {
        EXPECT_EQ(driverSelection("llvmpipe", false, drm).files, "*lvp*");
        EXPECT_EQ(driverSelection("Lavapipe", false, drm).files, "*lvp*");
        EXPECT_EQ(driverSelection("AMD Radeon RX 7600 (RADV NAVI33)", false, drm).files,
                  "*radeon*");
        EXPECT_EQ(driverSelection("nvidia", false, drm).variable, "VK_LOADER_DRIVERS_SELECT");
    }
}

TEST(DriverSelect, WithoutADrmDeviceTheDriversForHardwareStayClosed) {
    const DriverSelection none = driverSelection(std::nullopt, false, false);
    EXPECT_EQ(none.variable, "VK_LOADER_DRIVERS_DISABLE");
    // Mesa's Intel and AMD drivers (this machine's), never lavapipe, nor NVIDIA's driver, which
    // can make its own device files.
    EXPECT_NE(none.files.find("*intel*"), std::string::npos);
    EXPECT_NE(none.files.find("*radeon*"), std::string::npos);
    EXPECT_EQ(none.files.find("lvp"), std::string::npos);
    EXPECT_EQ(none.files.find("nvidia"), std::string::npos);
    // A device the table does not know (an index, a name part) changes nothing else.
    EXPECT_EQ(driverSelection("1", false, false).variable, "VK_LOADER_DRIVERS_DISABLE");
    EXPECT_TRUE(driverSelection("1", false, true).variable.empty());
    EXPECT_TRUE(driverSelection(std::nullopt, false, true).variable.empty());
}

TEST(DriverSelect, TheUsersOwnDriverVariablesWin) {
    EXPECT_TRUE(driverSelection(std::nullopt, true, false).variable.empty());
    EXPECT_TRUE(driverSelection("llvmpipe", true, true).variable.empty());
}

TEST(DriverSelect, ADrmDeviceIsACardOrARenderNode) {
    const auto folder = std::filesystem::temp_directory_path() /
                        ("raytrace-dri-" + std::to_string(std::random_device{}()));
    EXPECT_FALSE(hasDrmNodes(folder));  // no such folder
    std::filesystem::create_directories(folder / "by-path");
    EXPECT_FALSE(hasDrmNodes(folder));
    std::ofstream(folder / "renderD128").put('\0');
    EXPECT_TRUE(hasDrmNodes(folder));
    std::filesystem::remove(folder / "renderD128");
    std::ofstream(folder / "card0").put('\0');
    EXPECT_TRUE(hasDrmNodes(folder));
    std::filesystem::remove_all(folder);
}

// The loader notes each driver it leaves closed, as a warning, through the validation layer's
// messenger: drivers the program left closed (--device, or no DRM device) are no fault of its,
// and --validate passes. Run without the tests' own VK_DRIVER_FILES, so the program chooses.
TEST(DriverSelect, DriversLeftClosedAreNoValidationMessage) {
    const test::TemporaryDirectory directory;
    const std::string scene = (test::sourceDirectory() / "scenes/codermind.txt").string();
    const std::vector<std::string> unset{"VK_DRIVER_FILES", "VK_ICD_FILENAMES"};
    for (const std::vector<std::string>& device :
         {std::vector<std::string>{"--device", "llvmpipe"}, std::vector<std::string>{}}) {
        std::vector<std::string> arguments{scene, (directory / "out.tga").string(), "--validate"};
        arguments.insert(arguments.end(), device.begin(), device.end());
        const auto result = test::runRaytrace(arguments, {}, unset);
        EXPECT_EQ(result.exitCode, 0) << result.err;
        EXPECT_EQ(result.err.find("vulkan validation"), std::string::npos) << result.err;
    }
}

}  // namespace
}  // namespace rt::vulkan
