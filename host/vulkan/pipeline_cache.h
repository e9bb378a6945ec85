// The driver's compiled pipelines, kept between runs in the user's cache directory
// ($XDG_CACHE_HOME/raytrace/, else ~/.cache/raytrace/), one file per device and driver version.
// A file that is not this device's cache (another device, another driver, damaged) is ignored
// with a warning on stderr, never trusted; saving is best effort, also with a warning.
#pragma once

#include "vulkan/context.h"

#include <filesystem>
#include <optional>
#include <string>

namespace rt::vulkan {

class PipelineCache {
public:
    explicit PipelineCache(const Context& context);
    ~PipelineCache();  // writes the cache back when pipelines were added
    PipelineCache(const PipelineCache&) = delete;
    PipelineCache& operator=(const PipelineCache&) = delete;

    const vk::raii::PipelineCache& handle() const { return cache_; }
    // What happened at start, for --stats: "pipeline cache: read 123 bytes from PATH".
    const std::string& note() const { return note_; }

private:
    const Context& context_;
    std::optional<std::filesystem::path> path_;
    std::size_t loadedBytes_ = 0;
    std::string note_;
    vk::raii::PipelineCache cache_;
};

}  // namespace rt::vulkan
