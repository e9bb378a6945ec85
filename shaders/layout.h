// The one description of what the host hands the kernel: buffer structs (std430), binding
// numbers, push constants and the workgroup size. Included by the GLSL shaders and by C++
// (host/scene/prepare.h), so the two sides cannot drift apart. Every vec3 is paired with a
// scalar so that std430 packs it into 16 bytes with no hidden padding; the C++ side checks
// sizes and offsets with static_assert.
#ifndef RT_LAYOUT_H
#define RT_LAYOUT_H

#ifdef __cplusplus
#include <glm/vec3.hpp>
#include <cstddef>
#include <cstdint>
namespace rt::gpu {
using vec3 = glm::vec3;
using dvec3 = glm::dvec3;
using uint = std::uint32_t;
#define RT_STRUCT(Name) struct alignas(16) Name
#define RT_STRUCT64(Name) struct alignas(32) Name
#else
#define RT_STRUCT(Name) struct Name
#define RT_STRUCT64(Name) struct Name
#endif

// Workgroup of 8 x 8 invocations: one pixel each. 64 fills two 32-wide warps or one
// 64-wide wave, and is 8 of lavapipe's 8-wide AVX2 subgroups.
#define RT_WORKGROUP_SIZE_X 8
#define RT_WORKGROUP_SIZE_Y 8

// The scene reaches the kernel through uniform texel buffers, whose texels hold the structs
// below byte for byte (RGBA32F for float data, RGBA32UI for double): lavapipe reads a texel
// buffer about 8 times faster than a storage buffer in a loop (docs/performance.md).
#define RT_BINDING_SPHERES 0
#define RT_BINDING_MATERIALS 1
#define RT_BINDING_LIGHTS 2
#define RT_BINDING_PIXELS 3
#define RT_BINDING_PIXEL_LIST 4  // kernels built with RT_PIXEL_LIST: which pixels to trace
#define RT_BINDING_NODES 5       // the BVH, when the scene has one

// Specialisation constants: the counts are constants of the compiled kernel, so its loops have
// constant trip counts (and short ones unroll). A node count of 0 means no BVH: every sphere is
// tested.
#define RT_SPEC_SPHERE_COUNT 0
#define RT_SPEC_LIGHT_COUNT 1
#define RT_SPEC_NODE_COUNT 2
#define RT_NO_PIXEL 0xFFFFFFFFu  // a pixel list entry that stands for nothing: x | y << 16

// Flags a kernel may leave in the alpha byte of a pixel (opaque pixels have none).
#define RT_FLAG_UNCERTAIN 1u  // float may be wrong here by more than a step: trace in double
#define RT_FLAG_BOUNCE_CAP 2u // the reflection series was cut at maxBounces, not settled
#define RT_FLAG_LOOP_LIMIT 4u // the kernel ran out of loop iterations: the CPU traces the pixel

// The reference methods follow reflections until the 8-bit result is settled, up to this many
// bounces; lavapipe ends any loop after 65535 iterations, well beyond it.
#define RT_MAX_BOUNCES 10000u

// How many times its first-order rounding-error bound a float decision must clear to count as
// certain (shaders/reference.glsl); below that the pixel is flagged RT_FLAG_UNCERTAIN. Measured
// on scenes/ and scenes/stress/ (docs/accuracy.md): `auto` has no bad pixel for margins down to
// 0.1 and first fails at 0.01; 1, the bound itself, keeps a factor of 10.
#define RT_ERROR_MARGIN 1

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

// The reference methods in double precision (built with RT_FLOAT64): the same fields.
#if defined(__cplusplus) || defined(RT_FLOAT64)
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

// A BVH node, in the depth-first order of host/accel/bvh.h. Its box is grown beyond its spheres
// by what rounding can move their hits (host/scene/acceleration.cpp), so no sphere a brute-force
// loop would find is ever culled. An inner node's first child is the next node; `skip` is the
// node after its subtree; a leaf has `leaf` = first << 4 | count (count 1 ... 15).
RT_STRUCT(GpuNode) {
    vec3 lo;
    uint skip;
    vec3 hi;
    uint leaf;
};

// Push constants: what changes between dispatches of one pipeline. The image is rendered
// in tiles: the invocation at (i, j) of a dispatch draws pixel tileOrigin + (i, j). A kernel
// built with RT_PIXEL_LIST instead draws pixel pixelList[i] for i < tileWidth.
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
};

#ifdef __cplusplus
static_assert(sizeof(GpuSphere) == 32 && offsetof(GpuSphere, radius) == 12 &&
              offsetof(GpuSphere, materialId) == 16 && offsetof(GpuSphere, order) == 20);
static_assert(sizeof(GpuNode) == 32 && offsetof(GpuNode, skip) == 12 &&
              offsetof(GpuNode, hi) == 16 && offsetof(GpuNode, leaf) == 28);
static_assert(sizeof(GpuMaterial) == 16 && offsetof(GpuMaterial, reflection) == 12);
static_assert(sizeof(GpuLight) == 32 && offsetof(GpuLight, intensity) == 16);
static_assert(sizeof(GpuSphereF64) == 64 && offsetof(GpuSphereF64, radius) == 24 &&
              offsetof(GpuSphereF64, materialId) == 32);
static_assert(sizeof(GpuMaterialF64) == 32 && offsetof(GpuMaterialF64, reflection) == 24);
static_assert(sizeof(GpuLightF64) == 64 && offsetof(GpuLightF64, intensity) == 32);
static_assert(sizeof(PushConstants) == 48 && offsetof(PushConstants, sceneExtent) == 24 &&
              offsetof(PushConstants, remainingBound) == 32 &&
              offsetof(PushConstants, maxBounces) == 44);
}  // namespace rt::gpu
#endif

#undef RT_STRUCT
#undef RT_STRUCT64
#endif
