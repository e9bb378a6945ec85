// The SPIR-V of each kernel, compiled from shaders/trace.comp by glslangValidator at build time.
#pragma once

#include <cstdint>
#include <span>

namespace rt::vulkan {

// Each traces the pixels of a tile or of a pixel list (auto's second pass, adaptive sampling's
// refine pass), one sample a dispatch.
enum class Kernel {
    seed,    // the tutorial
    robust,  // the reference semantics in float, flagging uncertain pixels
    float64  // the reference semantics in double
};

std::span<const std::uint32_t> kernelSpirv(Kernel kernel);
bool kernelNeedsFloat64(Kernel kernel);

}  // namespace rt::vulkan
