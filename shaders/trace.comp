#version 450
// One invocation renders one pixel: the whole reflection loop runs here. Built once per
// method: RT_METHOD_SEED (the tutorial), RT_METHOD_REFERENCE (in float, or in double with
// RT_FLOAT64); with RT_PIXEL_LIST it traces the pixels of a list instead of a tile.
#extension GL_GOOGLE_include_directive : require

#include "layout.h"
#include "real.glsl"

layout(local_size_x = RT_WORKGROUP_SIZE_X, local_size_y = RT_WORKGROUP_SIZE_Y) in;

#include "scene_buffers.glsl"
#include "loop_budget.glsl"
#include "traversal.glsl"

#if defined(RT_METHOD_SEED)
#include "seed.glsl"
#elif defined(RT_METHOD_REFERENCE)
#include "reference.glsl"
#else
#error "build trace.comp with RT_METHOD_SEED or RT_METHOD_REFERENCE"
#endif

// The tutorial's naive saturation, min(c * 255, 255) truncated to a byte. The test for > 0
// only keeps a negative or NaN value from being undefined; no tutorial value changes.
uint toByte(REAL c) {
    precise REAL scaled = c * REAL(255);
    return scaled > REAL(0) ? uint(min(scaled, REAL(255))) : 0u;
}

// RGB in the low three bytes; the kernel's RT_FLAG_... bits in the alpha byte.
uint packPixel(VEC3 colour, uint flags) {
    return toByte(colour.r) | (toByte(colour.g) << 8) | (toByte(colour.b) << 16) | (flags << 24);
}

uint tracePixel(vec2 position) {
#if defined(RT_METHOD_SEED)
    const vec3 colour = traceSeed(position);
    return packPixel(colour, outOfBudget() ? RT_FLAG_LOOP_LIMIT : 0u);
#else
    uint flags;
    const VEC3 colour = traceReference(position, flags);
    return packPixel(colour, flags);
#endif
}

void main() {
    const uvec2 local = gl_GlobalInvocationID.xy;
    if (local.x >= push.tileWidth || local.y >= push.tileHeight) return;
    const uint index = local.y * push.tileWidth + local.x;
#ifdef RT_PIXEL_LIST
    // The list is laid out as a tile; entries past its end hold RT_NO_PIXEL.
    const uint packed = pixelList[index];
    if (packed == RT_NO_PIXEL) return;
    const uvec2 pixel = uvec2(packed & 0xFFFFu, packed >> 16);
#else
    const uvec2 pixel = uvec2(push.tileOriginX, push.tileOriginY) + local;
#endif
    loopBudget = push.loopBudget;
    pixels[index] = tracePixel(vec2(pixel));
}
