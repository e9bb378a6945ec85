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
using uint = std::uint32_t;
#define RT_STRUCT(Name) struct alignas(16) Name
#else
#define RT_STRUCT(Name) struct Name
#endif

// Workgroup of 8 x 8 invocations: one pixel each. 64 fills two 32-wide warps or one
// 64-wide wave, and is 8 of lavapipe's 8-wide AVX2 subgroups.
#define RT_WORKGROUP_SIZE_X 8
#define RT_WORKGROUP_SIZE_Y 8

#define RT_BINDING_SPHERES 0
#define RT_BINDING_MATERIALS 1
#define RT_BINDING_LIGHTS 2
#define RT_BINDING_PIXELS 3

RT_STRUCT(GpuSphere) {
    vec3 center;
    float radius;
    uint materialId;
    uint pad0;
    uint pad1;
    uint pad2;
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

// Push constants: what changes between dispatches of one pipeline. The image is rendered
// in tiles: the invocation at (i, j) of a dispatch draws pixel tileOrigin + (i, j).
RT_STRUCT(PushConstants) {
    uint imageWidth;
    uint imageHeight;
    uint tileOriginX;
    uint tileOriginY;
    uint tileWidth;
    uint tileHeight;
    uint sphereCount;
    uint lightCount;
};

#ifdef __cplusplus
static_assert(sizeof(GpuSphere) == 32 && offsetof(GpuSphere, radius) == 12 &&
              offsetof(GpuSphere, materialId) == 16);
static_assert(sizeof(GpuMaterial) == 16 && offsetof(GpuMaterial, reflection) == 12);
static_assert(sizeof(GpuLight) == 32 && offsetof(GpuLight, intensity) == 16);
static_assert(sizeof(PushConstants) == 32 && offsetof(PushConstants, sphereCount) == 24);
}  // namespace rt::gpu
#endif

#undef RT_STRUCT
#endif
