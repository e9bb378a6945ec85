// The order a dispatch's workgroups draw their part of the tile in (PushConstants::
// workgroupStride, shaders/trace.comp's tilePosition()). On a device that is this machine's
// CPU, lavapipe gives each thread one contiguous block of workgroups (Mesa's lp_cs_tpool.c), so
// a thread that draws empty sky waits for one that draws the spheres; a stride near n times the
// golden ratio sends each block all over the tile. Elsewhere workgroups keep their order.
#pragma once

#include <cstdint>
#include <numeric>

namespace rt::vulkan {

inline std::uint32_t workgroupStride(std::uint32_t workgroups, bool scatter) {
    if (!scatter || workgroups < 3) return 1;
    std::uint32_t stride = std::uint32_t(double(workgroups) * 0.6180339887498949);
    while (std::gcd(stride, workgroups) != 1) ++stride;  // a permutation of 0 ... n - 1
    return stride;
}

}  // namespace rt::vulkan
