// The SPIR-V of each kernel, compiled from shaders/trace.comp by glslangValidator at build time.
#pragma once

#include <cstdint>
#include <span>

namespace rt::vulkan {

enum class Kernel {
    seed,        // the tutorial
    robust,      // the reference semantics in float, flagging uncertain pixels
    float64,     // the reference semantics in double
    float64List  // the same, over a list of pixels (auto's second pass)
};

std::span<const std::uint32_t> kernelSpirv(Kernel kernel);
bool kernelNeedsFloat64(Kernel kernel);

}  // namespace rt::vulkan
