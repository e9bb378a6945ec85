// Which pixels of a GPU render go to the CPU twin, and why: the policy, apart from the
// mechanics of host/vulkan/gpu_render_job.cpp.
#pragma once

#include "vulkan/device_quirks.h"

#include <string>

namespace rt::vulkan {

// Where the pixels a plan traces again (auto's double pass) are traced.
struct Retrace {
    bool onDevice = false;
    std::string why;  // when not on the device: the note --stats gives the CPU's pixels
};

// On the device where it runs the variant (shaderFloat64 for double) and is not the host's
// own CPU: on lavapipe the CPU twin traces auto's few double pixels in less time than
// compiling the double kernel takes (about 20 ms), with the same bytes.
Retrace retraceWhere(const DeviceQuirks& quirks, bool needsFloat64, const std::string& deviceName);

// The note for pixels the device could not finish within its loop limit.
std::string loopLimitReason(const std::string& deviceName);

}  // namespace rt::vulkan
