#version 450
// One invocation renders one pixel of the current tile: the whole reflection loop runs here.
#extension GL_GOOGLE_include_directive : require

#include "layout.h"

layout(local_size_x = RT_WORKGROUP_SIZE_X, local_size_y = RT_WORKGROUP_SIZE_Y) in;

#include "scene_buffers.glsl"
#include "seed.glsl"

// The tutorial's naive saturation, min(c * 255, 255) truncated to a byte. The test for > 0
// only keeps a negative or NaN value from being undefined; no tutorial value changes.
uint toByte(float c) {
    precise float scaled = c * 255.0;
    return scaled > 0.0 ? uint(min(scaled, 255.0)) : 0u;
}

uint packRgba8(vec3 colour) {
    return toByte(colour.r) | (toByte(colour.g) << 8) | (toByte(colour.b) << 16) | (255u << 24);
}

void main() {
    const uvec2 local = gl_GlobalInvocationID.xy;
    if (local.x >= push.tileWidth || local.y >= push.tileHeight) return;
    const uvec2 pixel = uvec2(push.tileOriginX, push.tileOriginY) + local;
    const vec3 colour = traceSeed(vec2(pixel));
    pixels[local.y * push.tileWidth + local.x] = packRgba8(colour);
}
