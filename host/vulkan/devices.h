// What --list-devices shows, without the weight of the Vulkan C++ headers.
#pragma once

#include <cstdint>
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

}  // namespace rt::vulkan
