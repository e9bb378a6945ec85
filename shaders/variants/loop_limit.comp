#version 450
// Does the device end loops early? Two loops of push.count iterations each, one after the
// other, in one invocation: each should count push.count (bench/kernel_variants.cpp).
layout(local_size_x = 1) in;
layout(std430, binding = 1) writeonly buffer Counts { uint counts[]; };
layout(push_constant) uniform Push { uint unused0, unused1, count; } push;
void main() {
    uint first = 0u, second = 0u;
    for (uint i = 0u; i < push.count; ++i) ++first;
    for (uint i = 0u; i < push.count; ++i) ++second;
    counts[0] = first;
    counts[1] = second;
}
