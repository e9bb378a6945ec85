// The compute pipeline of one kernel: the scene's storage buffers at the bindings of
// shaders/layout.h, push constants for the tile.
#pragma once

#include "vulkan/context.h"

#include <cstdint>
#include <span>

namespace rt::vulkan {

struct TracePipeline {
    TracePipeline(const Context& context, std::span<const std::uint32_t> spirv);

    vk::raii::DescriptorSetLayout setLayout;
    vk::raii::PipelineLayout layout;
    vk::raii::ShaderModule shader;
    vk::raii::Pipeline pipeline;
};

}  // namespace rt::vulkan
