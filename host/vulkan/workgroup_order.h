// The order a dispatch's workgroups draw their part of the tile in (PushConstants::
// workgroupStride, shaders/trace.comp's tilePosition()). On a device that is this machine's
// CPU, lavapipe gives each thread one contiguous block of workgroups (Mesa's lp_cs_tpool.c), so
// a thread that draws empty sky waits for one that draws the spheres; a stride near n times the
// golden ratio sends each block all over the tile. Elsewhere workgroups keep their order.
#pragma once

#include "layout.h"

#include <glm/vec2.hpp>

#include <cstdint>
#include <numeric>

namespace rt::vulkan {

// The workgroups of a dispatch of width x height invocations (one a pixel or list entry).
inline glm::uvec2 workgroupsOf(std::uint32_t width, std::uint32_t height) {
    return {(width + RT_WORKGROUP_SIZE_X - 1) / RT_WORKGROUP_SIZE_X,
            (height + RT_WORKGROUP_SIZE_Y - 1) / RT_WORKGROUP_SIZE_Y};
}

// The stride for a tile of width x height pixels.
inline std::uint32_t workgroupStride(int width, int height, bool scatter) {
    const glm::uvec2 groups = workgroupsOf(std::uint32_t(width), std::uint32_t(height));
    const std::uint32_t workgroups = groups.x * groups.y;
    if (!scatter || workgroups < 3) return 1;
    std::uint32_t stride = std::uint32_t(double(workgroups) * 0.6180339887498949);
    while (std::gcd(stride, workgroups) != 1) ++stride;  // a permutation of 0 ... n - 1
    return stride;
}

}  // namespace rt::vulkan
