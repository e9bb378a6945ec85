// Which drivers the Vulkan loader opens (host/vulkan/context.cpp asks before it creates an
// instance). Opening every installed driver costs start-up time, as each probes for its
// hardware: about 10 ms of the default scene's 100 on a machine with Mesa's four.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace rt::vulkan {

struct DriverSelection {
    std::string variable;  // VK_LOADER_DRIVERS_SELECT or VK_LOADER_DRIVERS_DISABLE; empty: none
    std::string files;     // the loader's globs over the drivers' manifest file names
};

// choice: --device. A device named after a driver the loader knows by file name selects that
// driver alone; otherwise, where no DRM device exists (drmNodes false), Mesa's and AMD's drivers
// for hardware are disabled, as none of them could find a device (NVIDIA's, which can create
// its own device files, and every software driver still open). Nothing where the user set a
// driver variable (userChose).
DriverSelection driverSelection(const std::optional<std::string>& choice, bool userChose,
                                bool drmNodes);

// A --device name as both it and context.cpp's chooseDevice match it: without regard to case.
std::string lowercase(std::string text);

// Whether `dri` holds a DRM device (a card* or renderD* node).
bool hasDrmNodes(const std::filesystem::path& dri = "/dev/dri");

// Whether VK_DRIVER_FILES, VK_ICD_FILENAMES, VK_ADD_DRIVER_FILES, VK_LOADER_DRIVERS_SELECT or
// VK_LOADER_DRIVERS_DISABLE is set.
bool userChoseDrivers();

// driverSelection for this process, set in its environment for the loader.
void selectDrivers(const std::optional<std::string>& choice);

}  // namespace rt::vulkan
