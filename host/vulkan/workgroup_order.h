// The order a dispatch's workgroups draw their part of the tile in (PushConstants::
// workgroupStrides, layout.h's scatteredWorkgroup). On a device that is this machine's CPU,
// lavapipe gives each thread one contiguous block of workgroups (Mesa's lp_cs_tpool.c): a band
// of whole rows of them, so a thread that draws empty sky waits for one that draws the spheres.
// A stride near n times the golden ratio along each axis sends each band all over the tile.
// Elsewhere workgroups keep their order.
#pragma once

#include "layout.h"

#include <glm/vec2.hpp>

#include <algorithm>
#include <cstdint>
#include <numeric>

namespace rt::vulkan {

// The workgroups of a dispatch of width x height invocations (one a pixel or list entry): a
// tile's 8 x 8 blocks of pixels, or, for a pixel list (`list`: RT_SAMPLE_LIST), a workgroup for
// each run of 64 entries along each of its rows (layout.h's listEntryOf).
inline glm::uvec2 workgroupsOf(std::uint32_t width, std::uint32_t height, bool list) {
    constexpr std::uint32_t run = RT_WORKGROUP_SIZE_X * RT_WORKGROUP_SIZE_Y;
    if (list) return {(width + run - 1) / run, height};
    return {(width + RT_WORKGROUP_SIZE_X - 1) / RT_WORKGROUP_SIZE_X,
            (height + RT_WORKGROUP_SIZE_Y - 1) / RT_WORKGROUP_SIZE_Y};
}

// The workgroups of the dispatch these push constants go with: the one count both the
// dispatch and its strides (workgroupStrides) are made from.
inline glm::uvec2 workgroupsOf(const gpu::PushConstants& push) {
    return workgroupsOf(push.tileWidth, push.tileHeight, (push.sampleFlags & RT_SAMPLE_LIST) != 0);
}

// A stride that scatters n workgroups along one axis: coprime with n, so a permutation of
// 0 ... n - 1, and below 2^16, as scatteredWorkgroup packs two (n itself is at most
// maxComputeWorkGroupCount, 65 535 on lavapipe).
inline std::uint32_t scatterStride(std::uint32_t n) {
    if (n < 3 || n > 0xffffu) return 1;
    std::uint32_t stride = std::max(2u, std::uint32_t(double(n) * 0.6180339887498949));
    while (std::gcd(stride, n) != 1) ++stride;
    return stride;
}

// The strides for a dispatch of `groups` workgroups, packed (packStrides).
inline std::uint32_t workgroupStrides(glm::uvec2 groups, bool scatter) {
    if (!scatter) return gpu::packStrides({1, 1});
    return gpu::packStrides({scatterStride(groups.x), scatterStride(groups.y)});
}

}  // namespace rt::vulkan
