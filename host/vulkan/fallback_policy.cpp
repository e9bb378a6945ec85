#include "vulkan/fallback_policy.h"

namespace rt::vulkan {

Retrace retraceWhere(const DeviceQuirks& quirks, bool needsFloat64, const std::string& deviceName) {
    if (needsFloat64 && !quirks.float64) return {false, "auto: no shaderFloat64 on " + deviceName};
    if (quirks.hostCpu) return {false, "auto: in double on the CPU " + deviceName + " runs on"};
    return {true, {}};
}

std::string loopLimitReason(const std::string& deviceName) { return deviceName + "'s loop limit"; }

}  // namespace rt::vulkan
