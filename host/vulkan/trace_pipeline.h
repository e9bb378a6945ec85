// The compute pipeline of one kernel for one scene's counts: the scene's texel buffers, the
// pixels and the pixel list at the bindings of shaders/layout.h, push constants for the tile,
// the counts as specialisation constants.
#pragma once

#include "vulkan/context.h"

#include <array>
#include <cstdint>
#include <span>

namespace rt::vulkan {

// The values of shaders/layout.h's RT_SPEC_... constants: the scene's counts, and whether the
// sums keep their spread.
struct KernelConstants {
    std::uint32_t spheres = 0, lights = 0, nodes = 0;
    std::uint32_t sampleSpread = 1;  // a VkBool32: adaptive sampling's sums keep low and high
    std::uint32_t cellColumns = 0, cellRows = 0;  // primary rays' cells, 0 for none
    std::uint32_t lightCells = 0, lightTable = 0;  // shadow rays' cells, 0 for none
    float lightMargin = 0;
    std::array<float, 3> nodeBase{}, nodeStep{};  // the tree's grid (host/accel/node_grid.h)
    // Not a constant: the build robust takes where its buffers hold exactSpheres (GpuDevice).
    bool primaryInDouble = false;
    friend auto operator<=>(const KernelConstants&, const KernelConstants&) = default;
};

struct TracePipeline {
    TracePipeline(const Context& context, const vk::raii::PipelineCache& cache,
                  std::span<const std::uint32_t> spirv, KernelConstants constants);

    vk::raii::DescriptorSetLayout setLayout;
    vk::raii::PipelineLayout layout;
    vk::raii::ShaderModule shader;
    vk::raii::Pipeline pipeline;
};

}  // namespace rt::vulkan
