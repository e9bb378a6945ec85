#version 450
// One invocation traces one sample of one item (a pixel of the tile, or of a pixel list)
// through the whole reflection loop and adds it to the item's sum; the host dispatches sample
// after sample (host/vulkan/gpu_render_job.cpp). Where the device has no loop limit, or the
// samples fit its loop budget, one invocation of the RT_SAMPLE_LOOP build traces all of an
// item's samples instead (RT_SAMPLE_GRID, RT_SAMPLE_ADAPTIVE), or a grid's in chunks where only
// some fit; a 1-spp render's build (RT_ONE_SAMPLE) writes one sample of each pixel of a tile
// straight to it. A tile's dispatches draw the workgroups the host lists (the background it
// writes itself). Built once per method: RT_METHOD_SEED (the tutorial), RT_METHOD_REFERENCE (in
// float, or in double with RT_FLOAT64). The CPU twin is host/cpu/trace.h, function for function.
#extension GL_GOOGLE_include_directive : require
#extension GL_KHR_shader_subgroup_arithmetic : require
#extension GL_EXT_samplerless_texture_functions : require  // texelFetch on a textureBuffer
#extension GL_EXT_control_flow_attributes : require       // [[dont_unroll]] (loop_budget.glsl)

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
void countSamples(uint samples) {
    const uint rays = subgroupAdd(samples);
    if (!subgroupElect()) return;
    const uint before = atomicAdd(counters.primaryRaysLow, rays);
    if (before + rays < before) atomicAdd(counters.primaryRaysHigh, 1u);
}

// Adds one sample to a running sum, in the order of the CPU's loop (host/cpu/trace.h). The
// spread (low, high) only where the samples are asked whether they agree (SAMPLE_SPREAD:
// adaptive sampling's kernel; a fixed grid's folds it away).
void addTo(inout SAMPLE_SUM_T s, VEC3 colour, uint flags, bool first) {
    if (first) {
        s.sum = colour;
        s.samples = 1u;
        s.flags = flags;
        if (SAMPLE_SPREAD) s.low = s.high = sampleSteps(colour);
    } else {
        precise VEC3 sum = s.sum + colour;
        s.sum = sum;
        s.samples += 1u;
        s.flags |= flags;
        if (SAMPLE_SPREAD) {
            s.low = min(s.low, sampleSteps(colour));
            s.high = max(s.high, sampleSteps(colour));
        }
    }
}

// An item's running sum from the buffer: read only after its first sample, and its spread
// (low, high) only in a kernel whose dispatches ask whether the samples agree (SAMPLE_SPREAD:
// adaptive sampling's), so a fixed grid's dispatch moves 5 of the sum's 11 words: lavapipe
// moves storage-buffer words lane by lane.
SAMPLE_SUM_T loadSum(uint item) {
    SAMPLE_SUM_T s;
    s.sum = sums[item].sum;
    s.samples = sums[item].samples;
    s.flags = sums[item].flags;
    s.low = s.high = VEC3(0);
    if (SAMPLE_SPREAD) {
        s.low = sums[item].low;
        s.high = sums[item].high;
    }
    return s;
}

void storeSum(uint item, SAMPLE_SUM_T s) {
    sums[item].sum = s.sum;
    sums[item].samples = s.samples;
    sums[item].flags = s.flags;
    if (SAMPLE_SPREAD) {
        sums[item].low = s.low;
        sums[item].high = s.high;
    }
}

// Adds in the order the host dispatches the samples: the order of the CPU's loop. Returns the
// sum as it now stands, so that the last sample's dispatch averages it without reading it back.
SAMPLE_SUM_T addSample(uint item, VEC3 colour, uint flags) {
    const bool first = hasFlag(RT_SAMPLE_FIRST);
    SAMPLE_SUM_T s;
    if (!first) s = loadSum(item);
    addTo(s, colour, flags, first);
    storeSum(item, s);
    return s;
}

uint averagePixel(SAMPLE_SUM_T s) {
    precise VEC3 average = s.sum / REAL(s.samples);
    return packPixel(average, s.flags);
}

// The tile position this invocation draws, or false: its workgroup is an entry of the host's
// list (host/vulkan/tile_list.h), the tile's workgroups whose rays may meet a sphere, already
// in scatteredWorkgroup's order, RT_NO_PIXEL past its end; within it, the cell layout.h's
// tileCell gives, so that a subgroup's lanes trace neighbours. The others are background,
// which the host writes.
bool tilePosition(out uvec2 id) {
    const uint drawn = pixelList[gl_WorkGroupID.y * gl_NumWorkGroups.x + gl_WorkGroupID.x];
    id = unpackPosition(drawn) * gl_WorkGroupSize.xy + tileCell(gl_LocalInvocationIndex);
    return drawn != RT_NO_PIXEL && id.x < push.tileWidth && id.y < push.tileHeight;
}

// The list entry this invocation draws (layout.h's listEntryOf), its workgroups scattered by
// scatteredWorkgroup. Laid out as a tile, an 8 x 8 workgroup over a list of 4 rows left half
// its lanes out, and took the rest from entries 4096 apart.
uint listEntry() {
    const uvec2 workgroup = scatteredWorkgroup(gl_WorkGroupID.xy, gl_NumWorkGroups.xy, push.workgroupStrides);
    return listEntryOf(workgroup, gl_NumWorkGroups.xy, gl_LocalInvocationIndex);
}

#if defined(RT_SAMPLE_LOOP)
// Where sample f of a refined pixel's adaptive levels lies (host/render/supersampling.h's
// adaptiveLevels): the grid `n` and the index `k` of its cell, row by row. Sample 0 is the
// centre; 1 to 8 the 3 x 3 grid's cells but its centre (k 4); 9 to 80 the 9 x 9 grid's but
// the 3 x 3 cells' centres, which leave 6 of the 9 cells of every row 3b + 1: 24 a band of 3.
void adaptiveCell(uint f, out uint n, out uint k) {
    if (f == 0u) {
        n = 1u;
        k = 0u;
    } else if (f < 9u) {
        n = 3u;
        k = f - 1u + (f >= 5u ? 1u : 0u);
    } else {
        n = 9u;
        const uint band = (f - 9u) / 24u, r = (f - 9u) % 24u;
        const uint m = r - 9u;  // in the band's middle row: x = 0, 2, 3, 5, 6, 8
        k = r < 9u ? 27u * band + r : r < 15u ? 27u * band + 9u + m + (m + 1u) / 2u : 27u * band + 3u + r;
    }
}

// The items RT_SAMPLE_SETTLE leaves unsettled, gathered at the front of the unsettled list, so
// that the 9 x 9 level's dispatches give every lane a pixel that traces all 72 of its samples:
// in a subgroup of listed pixels, nearly always one disagrees, and the others waited on it
// masked. The order they land in varies; each item's sum does not.
void appendUnsettled(uint item) { unsettledItems[atomicAdd(unsettledCount, 1u)] = item; }

// RT_SAMPLE_LOOP: the item's samples (RT_SAMPLE_GRID or RT_SAMPLE_ADAPTIVE) in this one
// invocation, summed as one dispatch a sample sums them; where the host chose it
// (GpuRenderJob::sampleDispatch). A chunk after the first goes on from the item's sum, and one
// before the last leaves its sum there (RT_SAMPLE_FIRST, RT_SAMPLE_LAST). The chunk is samples
// firstCell to firstCell + cellCount - 1 in the host's order: RT_SAMPLE_GRID's the gridSize x
// gridSize grid's cells, row by row; RT_SAMPLE_ADAPTIVE's a refined pixel's levels
// (host/render/supersampling.h's adaptiveLevels, adaptiveCell above): the centre and the rest
// of the 3 x 3 grid, whose chunk ends with RT_SAMPLE_SETTLE, then, for the unsettled list's
// items only (RT_SAMPLE_UNSETTLED_LIST: those nine disagree), the rest of the 9 x 9 grid. One
// counted loop over the samples, each cell worked out of its index: lavapipe 22.3 runs every
// branch of a loop's body, and a walk that stepped from cell to cell, skipping the 3 x 3
// cells' centres, cost up to a tenth of a 16-spp trace there. `traced`: the samples this
// invocation traced.
void traceSamples(uint item, uvec2 pixel, out uint traced) {
    // Only adaptive sampling's kernel keeps the spread: in a fixed grid's the constant folds
    // the adaptive code out of the loop (lavapipe 22.3 would run it masked).
    const bool adaptive = SAMPLE_SPREAD && hasFlag(RT_SAMPLE_ADAPTIVE);
    SAMPLE_SUM_T s;
    s.sum = s.low = s.high = VEC3(0);
    s.samples = s.flags = 0u;
    if (!hasFlag(RT_SAMPLE_FIRST)) s = loadSum(item);
    const uint before = s.samples;
    const uint total = adaptive ? 81u : push.gridSize * push.gridSize;  // 81: 1 + 8 + 72
    const uint end = min(push.firstCell + push.cellCount, total);
    for (uint f = push.firstCell; spend() && f < end; ++f) {
        uint n = push.gridSize, k = f;
        if (adaptive) adaptiveCell(f, n, k);
        uint flags;
        const VEC3 colour = traceSample(samplePosition(pixel, k % n, k / n, n), flags);
        addTo(s, colour, flags, s.samples == 0u);
    }
    if (outOfBudget()) s.flags |= RT_FLAG_LOOP_LIMIT;
    traced = s.samples - before;
    const bool settling = adaptive && hasFlag(RT_SAMPLE_SETTLE);
    if (hasFlag(RT_SAMPLE_LAST) || (settling && samplesAgree(s))) {
        pixels[item] = averagePixel(s);
    } else {
        storeSum(item, s);
        if (settling) appendUnsettled(item);
    }
}
#endif

#if defined(RT_ONE_SAMPLE)
// A render's one sample of each pixel of a tile, written straight to it: the build of a 1-spp
// render (host/render/variant.h's SampleKernel::single), with no code for sums or pixel lists,
// which lavapipe 22.3 would run masked in every invocation, nor for counting its samples. The
// same pixel as the build below gives for a dispatch with RT_SAMPLE_FIRST and RT_SAMPLE_LAST.
void main() {
    uvec2 id;
    if (!tilePosition(id)) return;
    const uvec2 pixel = uvec2(push.tileOriginX, push.tileOriginY) + id;
    loopBudget = push.loopBudget;
    uint flags;
    const VEC3 colour = traceSample(samplePosition(pixel, push.sampleX, push.sampleY, push.gridSize), flags);
    // No countSamples: each of the tile's pixels takes one sample, which the host counts (a
    // subgroup sum and an atomic cost lavapipe a tenth of a 1-spp trace of the default scene).
    pixels[id.y * push.tileWidth + id.x] = packPixel(colour, flags);
}
#else
void main() {
    uint item;
    uvec2 pixel;
    if (hasFlag(RT_SAMPLE_LIST)) {
        // The dispatch covers the list's tileWidth x tileHeight entries; those past its end
        // hold RT_NO_PIXEL.
        item = listEntry();
        if (item >= push.tileWidth * push.tileHeight) return;
#if defined(RT_SAMPLE_LOOP)
        if (hasFlag(RT_SAMPLE_UNSETTLED_LIST)) {
            if (item >= unsettledCount) return;  // the list holds fewer
            item = unsettledItems[item];
        }
#endif
        const uint packed = pixelList[item];
        if (packed == RT_NO_PIXEL) return;
        pixel = unpackPosition(packed);
    } else {
        uvec2 id;
        if (!tilePosition(id)) return;
        item = id.y * push.tileWidth + id.x;
        pixel = uvec2(push.tileOriginX, push.tileOriginY) + id;
    }
    if (hasFlag(RT_SAMPLE_RESOLVE)) {
        pixels[item] = averagePixel(sums[item]);
        return;
    }
    if (hasFlag(RT_SAMPLE_UNSETTLED) && samplesAgree(sums[item])) return;
    loopBudget = push.loopBudget;
    // A build of its own, not a flag: each kernel holds the method's code once (every inlined
    // copy costs lavapipe compile time), and the one-sample kernel has no sample loop.
#if defined(RT_SAMPLE_LOOP)
    uint traced;
    traceSamples(item, pixel, traced);
    countSamples(traced);
#else
    uint flags;
    const VEC3 colour = traceSample(samplePosition(pixel, push.sampleX, push.sampleY, push.gridSize), flags);
    countSamples(1u);
    if (hasFlag(RT_SAMPLE_FIRST) && hasFlag(RT_SAMPLE_LAST)) {
        pixels[item] = packPixel(colour, flags);  // one sample: no sum to keep
        return;
    }
    const SAMPLE_SUM_T s = addSample(item, colour, flags);
    if (hasFlag(RT_SAMPLE_LAST)) pixels[item] = averagePixel(s);
#endif
}
#endif
