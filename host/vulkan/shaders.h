// The SPIR-V of each method's kernel, compiled from shaders/ by glslangValidator at build time.
#pragma once

#include "method.h"

#include <cstdint>
#include <span>

namespace rt::vulkan {

std::span<const std::uint32_t> traceSpirv(Method method);

}  // namespace rt::vulkan
