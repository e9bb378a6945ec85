#include "vulkan/device_cache_file.h"

#include "vulkan/context.h"

#include <cstdlib>

namespace rt::vulkan {

std::optional<std::filesystem::path> cacheDirectory() {
    if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg)
        return std::filesystem::path(xdg) / "raytrace";
    if (const char* home = std::getenv("HOME"); home && *home)
        return std::filesystem::path(home) / ".cache" / "raytrace";
    return std::nullopt;
}

std::optional<std::filesystem::path> deviceCacheFile(const Context& context, const std::string& stem,
                                                     const std::string& extension) {
    const auto directory = cacheDirectory();
    if (!directory) return std::nullopt;
    const vk::PhysicalDeviceProperties p = context.physicalDevice.getProperties();
    std::string uuid;
    for (const std::uint8_t byte : p.pipelineCacheUUID) {
        constexpr char hex[] = "0123456789abcdef";
        uuid += hex[byte >> 4];
        uuid += hex[byte & 15];
    }
    return *directory / (stem + "-" + std::to_string(p.vendorID) + "-" + std::to_string(p.deviceID) +
                         "-" + uuid + "." + extension);
}

}  // namespace rt::vulkan
