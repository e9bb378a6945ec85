// A file in the user's cache folder ($XDG_CACHE_HOME/raytrace/, else ~/.cache/raytrace/) that
// belongs to one device and one build of its driver: named by vendor, device and the driver's
// pipeline cache UUID (not its version number: two Mesa releases' lavapipes both say 1).
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace rt::vulkan {

class Context;

std::optional<std::filesystem::path> cacheDirectory();
// "STEM-VENDOR-DEVICE-UUID.EXTENSION" in cacheDirectory(); none where there is no such folder.
std::optional<std::filesystem::path> deviceCacheFile(const Context& context, const std::string& stem,
                                                     const std::string& extension);

}  // namespace rt::vulkan
