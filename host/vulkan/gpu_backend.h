// The GPU backend: the kernels of shaders/ on a Vulkan device.
#pragma once

#include "render/backend.h"
#include "vulkan/context_options.h"

#include <memory>
#include <optional>
#include <string>

namespace rt {

namespace vulkan {
class Context;
}

// On a headless context of its own: the device and validation of `options`.
std::unique_ptr<Backend> makeGpuBackend(const BackendOptions& options);
vulkan::ValidationLevel validationLevel(const BackendOptions& options);

// On a context it shares: the preview traces and presents on one device. maxTilePixels as
// BackendOptions has it.
std::unique_ptr<Backend> makeGpuBackend(std::shared_ptr<vulkan::Context> context,
                                        int maxTilePixels = 0,
                                        std::optional<int> samplesPerInvocation = {});

}  // namespace rt
