#version 450
// Does the device end loops early? Two loops of push.count iterations each, one after the
// other, in one invocation: on a device that runs loops to their end each counts push.count.
// lavapipe before Mesa 24 ends every loop of a subgroup once they have run about 65535
// iterations in all (host/vulkan/device_quirks.cpp reads the counts).
#extension GL_GOOGLE_include_directive : require
#include "layout.h"
layout(local_size_x = 1) in;
layout(std430, binding = RT_BINDING_PROBE_COUNTS) writeonly buffer Counts { uint counts[]; };
layout(push_constant) uniform Push { uint count; } push;
void main() {
    uint first = 0u, second = 0u;
    for (uint i = 0u; i < push.count; ++i) ++first;
    for (uint i = 0u; i < push.count; ++i) ++second;
    counts[0] = first;
    counts[1] = second;
}
