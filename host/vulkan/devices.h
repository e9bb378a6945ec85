// What --list-devices and --version show, without the weight of the Vulkan C++ headers.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace rt::vulkan {

struct DeviceInfo {
    std::uint32_t index = 0;
    std::string name;
    std::string type;    // "DiscreteGpu", "Cpu", ...
    std::string driver;  // driver name and version, as the driver says
    std::string apiVersion;
    bool float64 = false;
};

// Every device the loader offers, in its order (the indices --device takes).
std::vector<DeviceInfo> listDevices();

// The Vulkan loader's own version (vkEnumerateInstanceVersion), e.g. "1.3.239".
std::string loaderVersion();

// The device a render with this --device would use. Throws RuntimeError when there is none.
DeviceInfo chosenDevice(const std::optional<std::string>& choice);

}  // namespace rt::vulkan
