#include "vulkan/pipeline_cache.h"

#include "image/atomic_file.h"
#include "vulkan/device_cache_file.h"

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <iterator>
#include <vector>

namespace rt::vulkan {

namespace {

std::vector<char> readFile(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return {};
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The header every Vulkan pipeline cache starts with (VK_PIPELINE_CACHE_HEADER_VERSION_ONE):
// data made by another device or driver, or not a cache at all, is refused before the driver
// sees it.
bool isThisDevicesCache(const std::vector<char>& data, const Context& context) {
    struct Header {
        std::uint32_t length, version, vendorID, deviceID;
        std::uint8_t uuid[VK_UUID_SIZE];
    } header;
    if (data.size() < sizeof header) return false;
    std::memcpy(&header, data.data(), sizeof header);
    const vk::PhysicalDeviceProperties p = context.physicalDevice.getProperties();
    return header.length >= sizeof header && header.length <= data.size() &&
           header.version == VK_PIPELINE_CACHE_HEADER_VERSION_ONE && header.vendorID == p.vendorID &&
           header.deviceID == p.deviceID &&
           std::memcmp(header.uuid, p.pipelineCacheUUID.data(), VK_UUID_SIZE) == 0;
}

vk::raii::PipelineCache createCache(const Context& context, const std::vector<char>& data) {
    return vk::raii::PipelineCache(context.device, vk::PipelineCacheCreateInfo{
                                                       .initialDataSize = data.size(),
                                                       .pInitialData = data.data(),
                                                   });
}

}  // namespace

PipelineCache::PipelineCache(const Context& context)
    : context_(context), path_(deviceCacheFile(context, "pipelines", "bin")), cache_(nullptr) {
    std::vector<char> data = path_ ? readFile(*path_) : std::vector<char>{};
    if (!data.empty() && !isThisDevicesCache(data, context)) {
        std::cerr << "raytrace: warning: " << path_->string()
                  << ": not a pipeline cache of this device and driver; ignored\n";
        data.clear();
    }
    loadedBytes_ = data.size();
    cache_ = createCache(context, data);
    note_ = !path_ ? "pipeline cache: none (no XDG_CACHE_HOME or HOME)"
            : data.empty()
                ? "pipeline cache: new, " + path_->string()
                : "pipeline cache: read " + std::to_string(data.size()) + " bytes from " +
                      path_->string();
}

PipelineCache::~PipelineCache() {
    if (!path_) return;
    try {
        const std::vector<std::uint8_t> data = cache_.getData();
        if (data.size() == loadedBytes_) return;  // nothing new
        std::filesystem::create_directories(path_->parent_path());
        AtomicFile file(*path_);
        file.write(std::as_bytes(std::span(data)));
        file.commit();
    } catch (const std::exception& error) {
        std::cerr << "raytrace: warning: the pipeline cache was not saved: " << error.what() << '\n';
    }
}

}  // namespace rt::vulkan
