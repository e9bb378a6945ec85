// The one description of what the host hands the kernel: buffer structs (std430), binding
// numbers, push constants and the workgroup size. Included by the GLSL shaders and by C++
// (host/scene/prepare.h), so the two sides cannot drift apart. Every vec3 is paired with a
// scalar so that std430 packs it into 16 bytes with no hidden padding; the C++ side checks
// sizes and offsets with static_assert.
#ifndef RT_LAYOUT_H
#define RT_LAYOUT_H

#ifdef __cplusplus
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <cstddef>
#include <cstdint>
namespace rt::gpu {
using uvec2 = glm::uvec2;
using uvec3 = glm::uvec3;
using vec3 = glm::vec3;
using dvec3 = glm::dvec3;
using uint = std::uint32_t;
#define RT_STRUCT(Name) struct alignas(16) Name
#define RT_STRUCT64(Name) struct alignas(32) Name
#define RT_SHARED inline
#define RT_PRECISE  // C++ is built with -ffp-contract=off: no fused multiply-add anywhere
#else
#define RT_STRUCT(Name) struct Name
#define RT_STRUCT64(Name) struct Name
#define RT_SHARED
#define RT_PRECISE precise
#endif

// Workgroup of 8 x 8 invocations: one pixel (one sample of it) each. 64 fills two 32-wide warps or one
// 64-wide wave, and is 8 of lavapipe's 8-wide AVX2 subgroups.
#define RT_WORKGROUP_SIZE_X 8
#define RT_WORKGROUP_SIZE_Y 8

// Where in its 8 x 8 tile invocation `index` (gl_LocalInvocationIndex) draws: in Z order, so a
// subgroup (consecutive indexes: 8 lanes on lavapipe's AVX2, 16 with AVX-512, 32 or 64 on GPUs)
// holds a 4 x 2, 4 x 4, 8 x 4 or 8 x 8 block of neighbours rather than a strip of one row.
RT_SHARED uvec2 tileCell(uint index) {
    return uvec2((index & 1u) | ((index >> 1) & 2u) | ((index >> 2) & 4u),
                 ((index >> 1) & 1u) | ((index >> 2) & 2u) | ((index >> 3) & 4u));
}

// Which workgroup of the tile dispatch workgroup `workgroup` (of `groups`) draws: each axis
// scattered by its own stride, x's in the low 16 bits of `strides` and y's in the high ones (a
// permutation where each is coprime with its axis's count; 1 keeps the order). lavapipe hands
// each thread one contiguous block of workgroups, whole rows of them, so scattered rows give
// every thread a share of the costly parts of the image (host/vulkan/workgroup_order.h). One
// remainder an axis: lavapipe divides integers lane by lane, and a remainder over the whole
// dispatch's count and then a column and a row out of it cost a sixth of a large 1-spp trace
// (docs/performance.md, section 9).
RT_SHARED uvec2 scatteredWorkgroup(uvec2 workgroup, uvec2 groups, uint strides) {
    return uvec2(workgroup.x * (strides & 0xffffu) % groups.x,
                 workgroup.y * (strides >> 16) % groups.y);
}

// The strides as scatteredWorkgroup takes them (each below 2^16): x's low, y's high.
RT_SHARED uint packStrides(uvec2 strides) { return strides.x | (strides.y << 16u); }

// The pixel list entry (RT_SAMPLE_LIST) invocation `invocation` of the workgroup that draws
// `workgroup` (of `groups`) traces: a workgroup's invocations take a run of consecutive entries,
// neighbours along the image's rows as the host lists them, so a subgroup's lanes trace alike
// and every lane of a short list has an entry (host/vulkan/workgroup_order.h's workgroupsOf).
RT_SHARED uint listEntryOf(uvec2 workgroup, uvec2 groups, uint invocation) {
    return (workgroup.y * groups.x + workgroup.x) * (RT_WORKGROUP_SIZE_X * RT_WORKGROUP_SIZE_Y) +
           invocation;
}

// The scene reaches the kernel through uniform texel buffers, whose texels hold the structs
// below byte for byte (RGBA32F for float data, RGBA32UI for double): lavapipe reads a texel
// buffer about 8 times faster than a storage buffer in a loop (docs/performance.md).
#define RT_BINDING_SPHERES 0
#define RT_BINDING_MATERIALS 1
#define RT_BINDING_LIGHTS 2
#define RT_BINDING_PIXELS 3
#define RT_BINDING_PIXEL_LIST 4  // with RT_SAMPLE_LIST: which pixels to trace
#define RT_BINDING_NODES 5       // the BVH, when the scene has one
#define RT_NO_PIXEL 0xFFFFFFFFu  // a pixel list entry that stands for nothing (packPosition below)
#define RT_BINDING_COUNTERS 6
#define RT_BINDING_SUMS 7
#define RT_BINDING_CELLS 8       // primary rays' candidate lists, when the scene has them
#define RT_BINDING_EXACT_SPHERES 9  // robust: its spheres in double, for primary rays
#define RT_BINDING_UNSETTLED 10  // RT_SAMPLE_SETTLE's items that go on: a count, then the items
#define RT_BINDING_PROBE_COUNTS 0  // shaders/probe_loop_limit.comp: its one buffer

// Specialisation constants: the counts are constants of the compiled kernel, so its loops have
// constant trip counts (and short ones unroll). A node count of 0 means no BVH: every sphere is
// tested.
#define RT_SPEC_SPHERE_COUNT 0
#define RT_SPEC_LIGHT_COUNT 1
#define RT_SPEC_NODE_COUNT 2
#define RT_SPEC_SAMPLE_SPREAD 3  // the sums keep low and high: adaptive sampling's kernel
#define RT_SPEC_CELL_COLUMNS 4   // primary rays' cells across and down the image: 0 for none
#define RT_SPEC_CELL_ROWS 5
#define RT_SPEC_LIGHT_CELLS 6    // shadow rays' cells across a face of each light's cube: 0 for none
#define RT_SPEC_LIGHT_TABLE 7    // where in the cells' texels the shadow rays' table starts
#define RT_SPEC_LIGHT_MARGIN 8   // the widest margin of a shadow ray the lists were built for
#define RT_SPEC_NODE_BASE 9      // 9, 10, 11: the BVH's grid (GpuNode below): its lowest corner
#define RT_SPEC_NODE_STEP 12     // 12, 13, 14: and its step along x, y and z

// A cell of the primary rays' lists is this many pixels a side (host/accel/primary_cells.h).
#define RT_CELL_SIZE 8

// Shadow rays' candidate lists (host/accel/light_cells.h): the cell of light `light`'s cube that
// holds direction d from the light (d != 0), `across` x `across` cells a face, faces +x, -x, +y,
// -y, +z, -z; an index into the lights' table. Written once, so both twins take the same list.
RT_SHARED uint lightCellOf(uint light, vec3 d, uint across) {
    const float ax = d.x < 0.0f ? -d.x : d.x;
    const float ay = d.y < 0.0f ? -d.y : d.y;
    const float az = d.z < 0.0f ? -d.z : d.z;
    uint face = 4u;
    float major = az, a = d.x, b = d.y;
    if (ax >= ay && ax >= az) {
        face = 0u;
        major = ax;
        a = d.y;
        b = d.z;
    } else if (ay >= az) {
        face = 2u;
        major = ay;
        a = d.z;
        b = d.x;
    }
    if ((face == 0u ? d.x : face == 2u ? d.y : d.z) < 0.0f) face += 1u;
    const float scale = 0.5f * float(across);
    const float column = (a / major + 1.0f) * scale, row = (b / major + 1.0f) * scale;
    const float last = float(across - 1u);
    const uint x = uint(column < 0.0f ? 0.0f : column > last ? last : column);
    const uint y = uint(row < 0.0f ? 0.0f : row > last ? last : row);
    return ((light * 6u + face) * across + y) * across + x;
}

// How far from its light a shadow ray's list is walked: the light's distance and the ray's
// margin at both ends of its segment, and 10^-4 more for the rounding of the boxes' distances
// and of the ray's own (host/accel/light_cells.h: a box that matters lies no farther).
RT_SHARED float lightReach(float distance, float margin) {
    return (distance + 2.0f * margin) * 1.0001f;
}

// What a dispatch does with its sample (PushConstants::sampleFlags).
#define RT_SAMPLE_FIRST 1u      // the item's first sample (or chunk of them): its sum starts here
#define RT_SAMPLE_LAST 2u       // the item's last: write the average to pixels
#define RT_SAMPLE_LIST 4u       // items are the pixel list's pixels, not the tile's
#define RT_SAMPLE_UNSETTLED 8u  // only items whose samples so far differ beyond the threshold
#define RT_SAMPLE_RESOLVE 16u   // trace nothing: write every item's average so far
#define RT_SAMPLE_GRID 32u      // cells of the gridSize x gridSize grid (firstCell ...) in one invocation
#define RT_SAMPLE_ADAPTIVE 64u  // a listed pixel's adaptive levels (supersampling.h), in one invocation
                                // (or in chunks, as RT_SAMPLE_GRID)
#define RT_TRACE_UNTIL_UNCERTAIN 128u  // the plan traces an uncertain pixel again (method auto):
                                       // its float colour is not kept, so a trace ends at its doubt
#define RT_SAMPLE_SETTLE 256u  // RT_SAMPLE_ADAPTIVE's first nine samples end here: an item whose
                               // samples agree writes its average, the others join the
                               // unsettled list
#define RT_SAMPLE_UNSETTLED_LIST 512u  // with RT_SAMPLE_LIST: items are the unsettled list's

// Flags a kernel may leave in the alpha byte of a pixel (opaque pixels have none).
#define RT_FLAG_UNCERTAIN 1u  // float may be wrong here by more than a step: trace in double
#define RT_FLAG_BOUNCE_CAP 2u // the reflection series was cut at maxBounces, not settled
#define RT_FLAG_LOOP_LIMIT 4u // the kernel ran out of loop iterations: the CPU traces the pixel

// The reference methods follow reflections until the 8-bit result is settled, up to this many
// bounces. (lavapipe ends every loop of an invocation once all its loops together have run
// 65535 times: a ray through s spheres spends about 3 s of them a bounce.)
#define RT_MAX_BOUNCES 10000u

// How many times its first-order rounding-error bound a float decision must clear to count as
// certain (shaders/reference.glsl); below that the pixel is flagged RT_FLAG_UNCERTAIN. Measured
// on scenes/ and scenes/stress/ (docs/accuracy.md): `auto` has no bad pixel for margins down to
// 0.1 and first fails at 0.01; 1, the bound itself, keeps a factor of 10.
#define RT_ERROR_MARGIN 1

// A closest-hit query whose ray's direction error (the growth's slope) is above this doubts at
// once and walks float's own line (reference.glsl's closestHit): a cone that wide could meet
// almost anything, and walking it through a tree cost random 4096 spheres a third of `robust`'s
// trace on lavapipe (docs/performance.md, section 3). 1/16 was the slope from which the cone
// tests that walked such rays paid (they are gone); it adds 0.05 to 0.13 % of the pixels of
// dense and mirror scenes to those traced in double.
#define RT_WIDE_SLOPE 0.0625f

// The tutorial's constants, as float literals that GLSL and C++ both read as floats: its
// primary rays start at z = -1000 and give up at t = 2000, a root must lie beyond 0.1, and a
// ray that met nothing has t = FLT_MAX.
#define RT_SEED_START_Z (-1000.0f)
#define RT_SEED_FAR 2000.0f
#define RT_SEED_EPSILON 0.1f
#define RT_FLOAT_MAX 3.402823466e38f
// Its reflection loop follows a path for at most 10 hits.
#define RT_SEED_LEVELS 10

// Encodings the host writes and the kernels read, written once for both languages (on the C++
// side they are inline functions of rt::gpu). A pixel of a pixel list is x | y << 16 (images
// are at most 65535 wide; RT_NO_PIXEL is no pixel); a BVH leaf is first << 4 | count, its
// first sphere and how many (1 ... 15: host/accel/bvh.h's bvhMaxLeafSize fits).
RT_SHARED uint packPosition(uint x, uint y) { return x | (y << 16); }
RT_SHARED uvec2 unpackPosition(uint position) { return uvec2(position & 0xFFFFu, position >> 16); }
RT_SHARED uint packLeaf(uint first, uint count) { return (first << 4) | count; }
RT_SHARED uint leafFirst(uint leaf) { return leaf >> 4; }
RT_SHARED uint leafCount(uint leaf) { return leaf & 15u; }

// `order` is the sphere's index in the scene file: with a BVH the buffer holds the spheres in
// leaf order, and ties between equal hits still go to the lowest index of the file.
RT_STRUCT(GpuSphere) {
    vec3 center;
    float radius;
    uint materialId;
    uint order;
    uint pad0;
    uint pad1;
};

RT_STRUCT(GpuMaterial) {
    vec3 diffuse;
    float reflection;
};

RT_STRUCT(GpuLight) {
    vec3 position;
    float pad0;
    vec3 intensity;
    float pad1;
};

// The reference methods in double precision (built with RT_FLOAT64): the same fields; robust's
// kernels read their spheres in double too, for primary rays (RT_PRIMARY_IN_DOUBLE).
#if defined(__cplusplus) || defined(RT_FLOAT64) || defined(RT_PRIMARY_IN_DOUBLE)
RT_STRUCT64(GpuSphereF64) {
    dvec3 center;
    double radius;
    uint materialId;
    uint order;
    uint pad1;
    uint pad2;
    uint pad3;
    uint pad4;
    uint pad5;
    uint pad6;
};

RT_STRUCT64(GpuMaterialF64) {
    dvec3 diffuse;
    double reflection;
};

RT_STRUCT64(GpuLightF64) {
    dvec3 position;
    double pad0;
    dvec3 intensity;
    double pad1;
};
#endif

// Primary rays' candidate lists (host/accel/primary_cells.h), one texel (RG32F) an entry: the
// first columns x rows + 1 entries are the table, entry c's `sphere` where cell c's list
// starts (and entry c + 1's where it ends); then the lists, each the spheres whose box covers
// the cell, by the near z of their box (the start plane's frame), nearest first. 8 bytes, not
// 16: a texel buffer's elements are packed. Shadow rays' lists (host/accel/light_cells.h) follow
// in the same texels, a table of lights x 6 x across^2 + 1 entries from RT_SPEC_LIGHT_TABLE on,
// then their lists, each by the distance of its boxes from the light (in nearZ), nearest first.
struct GpuCellEntry {
    uint sphere;
    float nearZ;
};

// A BVH node, in the depth-first order of host/accel/bvh.h, in one texel (RGBA32UI): a texel
// fetch fewer a node visited, which on Mesa 22.3.6 is a call into a gather helper (a fifth of a
// dense scene's trace: docs/performance.md, section 9). Its box's corners are 16-bit steps of the
// tree's grid (nodeCorner below), lo rounded down and hi up, and the box is grown beyond its
// spheres by what rounding can move their hits (host/scene/acceleration.cpp), so no sphere a
// brute-force loop would find is ever culled. `link`: an inner node's first child is the next
// node, and `link` is the node after its subtree; a leaf (RT_NODE_LEAF set) is followed by the
// next node, and its low bits are packLeaf(first, count) (above).
RT_STRUCT(GpuNode) {
    uint loXY;    // lo's steps: x in the low 16 bits, y in the high
    uint loZHiX;  // lo's z, hi's x
    uint hiYZ;    // hi's y, hi's z
    uint link;
};
#define RT_NODE_LEAF 0x80000000u
#define RT_NODE_STEPS 65535u  // a corner's steps run from 0 (the grid's base) to this

RT_SHARED uvec3 nodeLoSteps(GpuNode n) { return uvec3(n.loXY & 0xFFFFu, n.loXY >> 16, n.loZHiX & 0xFFFFu); }
RT_SHARED uvec3 nodeHiSteps(GpuNode n) { return uvec3(n.loZHiX >> 16, n.hiYZ & 0xFFFFu, n.hiYZ >> 16); }

// A corner `steps` along the grid of `base` and `step` (RT_SPEC_NODE_BASE, RT_SPEC_NODE_STEP),
// in float, a product and a sum rounded apiece in both twins (the host rounds each corner
// outward through this very function).
RT_SHARED vec3 nodeCorner(uvec3 steps, vec3 base, vec3 step) {
    RT_PRECISE const vec3 corner = base + vec3(steps) * step;
    return corner;
}

// What the kernel counts in one submission (host/render/backend.h's RenderReport adds them up):
// primary rays, one per sample position, in two words, which a submission of large tiles
// (BackendOptions::maxTilePixels) can outgrow.
RT_STRUCT(GpuCounters) {
    uint primaryRaysLow;
    uint primaryRaysHigh;
    uint pad0;
    uint pad1;
};

// One item's samples so far: their sum, how many, the RT_FLAG_... bits of any of them, and the
// range of each channel in 8-bit steps (adaptive sampling refines while it exceeds the
// threshold). In the kernel's precision, like the colours summed.
RT_STRUCT(GpuSampleSum) {
    vec3 sum;
    uint samples;
    vec3 low;
    uint flags;
    vec3 high;
    float pad0;
};
#if defined(__cplusplus) || defined(RT_FLOAT64)
RT_STRUCT64(GpuSampleSumF64) {
    dvec3 sum;
    uint samples;
    uint flags;
    dvec3 low;
    double pad0;
    dvec3 high;
    double pad1;
};
#endif

// Push constants: what changes between dispatches of one pipeline. A dispatch traces one
// sample for each of its items: the pixels of a tile (the invocation at (i, j) draws pixel
// tileOrigin + (i, j)) or, with RT_SAMPLE_LIST, the pixels of the list's tileWidth x tileHeight
// entries, 64 consecutive entries a workgroup (listEntryOf). The sample
// is cell (sampleX, sampleY) of the gridSize x gridSize grid over the pixel
// (host/render/supersampling.h). With RT_SAMPLE_GRID or RT_SAMPLE_ADAPTIVE an invocation loops
// over several samples instead, where the host knows they fit the device's loop budget.
RT_STRUCT(PushConstants) {
    uint imageWidth;
    uint imageHeight;
    uint tileOriginX;
    uint tileOriginY;
    uint tileWidth;
    uint tileHeight;
    // The scene's size (the diagonal of everything in it, and of the start plane's rectangle):
    // how far a ray can travel inside it, for the growth of a ray's error bound along it.
    float sceneExtent;
    // How many loop iterations an invocation may run (shaders/loop_budget.glsl).
    uint loopBudget;
    // Reference methods: what all further bounces can add to each channel, per unit of the
    // reflection coefficient left (sum of light * brightest diffuse / (1 - max reflection)).
    vec3 remainingBound;
    uint maxBounces;
    uint sampleX;
    uint sampleY;
    uint gridSize;
    uint sampleFlags;  // RT_SAMPLE_...
    float threshold;   // RT_SAMPLE_UNSETTLED: in 8-bit steps
    // The order the dispatch's workgroups draw the tile in: scatteredWorkgroup's strides,
    // x's in the low 16 bits and y's in the high ones (host/vulkan/workgroup_order.h).
    uint workgroupStrides;
    // RT_SAMPLE_GRID, RT_SAMPLE_ADAPTIVE: the samples this invocation traces, cellCount of them
    // from firstCell (the grid's cell, row by row; adaptive sampling's sample, level by level):
    // a chunk of them where the device's loop budget holds no more.
    uint firstCell;
    uint cellCount;
};

#ifdef __cplusplus
static_assert(sizeof(GpuSphere) == 32 && offsetof(GpuSphere, radius) == 12 &&
              offsetof(GpuSphere, materialId) == 16 && offsetof(GpuSphere, order) == 20);
static_assert(sizeof(GpuNode) == 16 && offsetof(GpuNode, loZHiX) == 4 &&
              offsetof(GpuNode, hiYZ) == 8 && offsetof(GpuNode, link) == 12);
static_assert(sizeof(GpuCellEntry) == 8 && offsetof(GpuCellEntry, nearZ) == 4);
static_assert(sizeof(GpuMaterial) == 16 && offsetof(GpuMaterial, reflection) == 12);
static_assert(sizeof(GpuLight) == 32 && offsetof(GpuLight, intensity) == 16);
static_assert(sizeof(GpuSphereF64) == 64 && offsetof(GpuSphereF64, radius) == 24 &&
              offsetof(GpuSphereF64, materialId) == 32);
static_assert(sizeof(GpuMaterialF64) == 32 && offsetof(GpuMaterialF64, reflection) == 24);
static_assert(sizeof(GpuLightF64) == 64 && offsetof(GpuLightF64, intensity) == 32);
static_assert(sizeof(GpuCounters) == 16);
static_assert(RT_WORKGROUP_SIZE_X == 8 && RT_WORKGROUP_SIZE_Y == 8, "tileCell orders an 8 x 8 tile");
static_assert(sizeof(GpuSampleSum) == 48 && offsetof(GpuSampleSum, samples) == 12 &&
              offsetof(GpuSampleSum, low) == 16 && offsetof(GpuSampleSum, flags) == 28 &&
              offsetof(GpuSampleSum, high) == 32);
static_assert(sizeof(GpuSampleSumF64) == 96 && offsetof(GpuSampleSumF64, samples) == 24 &&
              offsetof(GpuSampleSumF64, flags) == 28 && offsetof(GpuSampleSumF64, low) == 32 &&
              offsetof(GpuSampleSumF64, high) == 64);
static_assert(sizeof(PushConstants) == 80 && offsetof(PushConstants, sceneExtent) == 24 &&
              offsetof(PushConstants, remainingBound) == 32 &&
              offsetof(PushConstants, maxBounces) == 44 && offsetof(PushConstants, sampleX) == 48 &&
              offsetof(PushConstants, sampleFlags) == 60 && offsetof(PushConstants, threshold) == 64 &&
              offsetof(PushConstants, workgroupStrides) == 68 &&
              offsetof(PushConstants, firstCell) == 72 && offsetof(PushConstants, cellCount) == 76);
}  // namespace rt::gpu
#endif

#undef RT_STRUCT
#undef RT_STRUCT64
#undef RT_SHARED
#endif
