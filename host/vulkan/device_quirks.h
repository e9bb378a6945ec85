// What a device does that the kernels and the host must allow for, measured once when the GPU
// backend opens it: by a probe dispatch where a probe can tell, else from its properties. No
// other code decides anything from a device's or driver's name.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace rt::vulkan {

class Context;

struct DeviceQuirks {
    // The loop iterations a subgroup may run in all before the device ends its loops without a
    // word (lavapipe of Mesa 22.3: 65535), probed; none where loops run to their end.
    std::optional<std::uint32_t> loopLimit;
    std::uint32_t subgroupSize = 1;
    bool float64 = false;  // shaderFloat64
    // The device computes on this machine's own CPU (lavapipe): the same cores the CPU backend
    // uses, with IEEE float arithmetic, so GPU and CPU images are the same bytes.
    bool hostCpu = false;
    std::uint64_t maxStorageBufferRange = 0;
    std::uint32_t maxTexelBufferElements = 0;

    // The loop iterations one invocation may spend (shaders/loop_budget.glsl): its share of the
    // limit, less a margin for the loops it still enters after running out (one check each, at
    // most 16 loop sites); unlimited where the device has no limit.
    std::uint32_t loopBudget() const;
    // For --stats, where there is a quirk to tell: "device: loops end after 65534 iterations a
    // subgroup (probed): ...", else nothing.
    std::string describe() const;
};

DeviceQuirks probeQuirks(const Context& context);

}  // namespace rt::vulkan
