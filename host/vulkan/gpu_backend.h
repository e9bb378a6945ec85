// The GPU backend: the kernels of shaders/ on a Vulkan device.
#pragma once

#include "backend.h"

#include <optional>
#include <string>

namespace rt {

std::unique_ptr<Backend> makeGpuBackend(const std::optional<std::string>& device, bool validation);

}  // namespace rt
