#version 450
// One invocation traces one sample of one item (a pixel of the tile, or of a pixel list)
// through the whole reflection loop and adds it to the item's sum; the host dispatches sample
// after sample (host/vulkan/gpu_backend.cpp). Built once per method: RT_METHOD_SEED (the
// tutorial), RT_METHOD_REFERENCE (in float, or in double with RT_FLOAT64). The CPU twin is
// host/cpu/trace.h, function for function.
#extension GL_GOOGLE_include_directive : require
#extension GL_KHR_shader_subgroup_arithmetic : require

#include "layout.h"
#include "real.glsl"

layout(local_size_x = RT_WORKGROUP_SIZE_X, local_size_y = RT_WORKGROUP_SIZE_Y) in;

#include "scene_buffers.glsl"
#include "loop_budget.glsl"
#include "traversal.glsl"
#include "sampling.glsl"

#if defined(RT_METHOD_SEED)
#include "seed.glsl"
#elif defined(RT_METHOD_REFERENCE)
#include "reference.glsl"
#else
#error "build trace.comp with RT_METHOD_SEED or RT_METHOD_REFERENCE"
#endif

// RGB (sampling.glsl's toByte) in the low three bytes; the kernel's RT_FLAG_... bits in the
// alpha byte.
uint packPixel(VEC3 colour, uint flags) {
    return toByte(colour.r) | (toByte(colour.g) << 8) | (toByte(colour.b) << 16) | (flags << 24);
}

// The method: the colour of one sample position and its RT_FLAG_... bits.
VEC3 traceSample(vec2 position, out uint flags) {
#if defined(RT_METHOD_SEED)
    const vec3 colour = traceSeed(position);
    flags = outOfBudget() ? RT_FLAG_LOOP_LIMIT : 0u;
    return colour;
#else
    return traceReference(position, flags);
#endif
}

bool hasFlag(uint flag) { return (push.sampleFlags & flag) != 0u; }

// The item's samples so far differ by no more than the threshold in any channel.
bool samplesAgree(SAMPLE_SUM_T s) {
    precise VEC3 spread = s.high - s.low;
    return all(lessThanEqual(spread, VEC3(REAL(push.threshold))));
}

// One atomic a subgroup, not one a ray; a carry out of the low word goes to the high one.
void countSample() {
    const uint rays = subgroupAdd(1u);
    if (!subgroupElect()) return;
    const uint before = atomicAdd(counters.primaryRaysLow, rays);
    if (before + rays < before) atomicAdd(counters.primaryRaysHigh, 1u);
}

// Adds in the order the host dispatches the samples: the order of the CPU's loop.
void addSample(uint item, VEC3 colour, uint flags) {
    SAMPLE_SUM_T s = sums[item];
    if (hasFlag(RT_SAMPLE_FIRST)) {
        s.sum = colour;
        s.samples = 1u;
        s.flags = flags;
        s.low = s.high = sampleSteps(colour);
    } else {
        precise VEC3 sum = s.sum + colour;
        s.sum = sum;
        s.samples += 1u;
        s.flags |= flags;
        s.low = min(s.low, sampleSteps(colour));
        s.high = max(s.high, sampleSteps(colour));
    }
    sums[item] = s;
}

uint averagePixel(SAMPLE_SUM_T s) {
    precise VEC3 average = s.sum / REAL(s.samples);
    return packPixel(average, s.flags);
}

void main() {
    const uvec2 id = gl_GlobalInvocationID.xy;
    if (id.x >= push.tileWidth || id.y >= push.tileHeight) return;
    const uint item = id.y * push.tileWidth + id.x;
    uvec2 pixel = uvec2(push.tileOriginX, push.tileOriginY) + id;
    if (hasFlag(RT_SAMPLE_LIST)) {
        // The list is laid out as a tile; entries past its end hold RT_NO_PIXEL.
        const uint packed = pixelList[item];
        if (packed == RT_NO_PIXEL) return;
        pixel = unpackPosition(packed);
    }
    if (hasFlag(RT_SAMPLE_RESOLVE)) {
        pixels[item] = averagePixel(sums[item]);
        return;
    }
    if (hasFlag(RT_SAMPLE_UNSETTLED) && samplesAgree(sums[item])) return;
    loopBudget = push.loopBudget;
    uint flags;
    const VEC3 colour = traceSample(samplePosition(pixel, push.sampleX, push.sampleY, push.gridSize), flags);
    countSample();
    if (hasFlag(RT_SAMPLE_FIRST) && hasFlag(RT_SAMPLE_LAST)) {
        pixels[item] = packPixel(colour, flags);  // one sample: no sum to keep
        return;
    }
    addSample(item, colour, flags);
    if (hasFlag(RT_SAMPLE_LAST)) pixels[item] = averagePixel(sums[item]);
}
