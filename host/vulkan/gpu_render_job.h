// One render on the GPU backend: the plan's trace variant over every tile of the rows asked
// for, adaptive sampling's refine pass, then the pixels each pass leaves (host/vulkan/
// fallback_policy.h): those the plan traces again, on the device or by the CPU twin, and those
// the device could not finish within its loop limit, by the CPU twin. It owns nothing that
// outlives the render; the device's objects are borrowed from host/vulkan/gpu_device.h.
#pragma once

#include "render/backend.h"
#include "vulkan/gpu_device.h"

namespace rt::vulkan {

void renderOnGpu(GpuDevice& device, RenderJob& job);

}  // namespace rt::vulkan
