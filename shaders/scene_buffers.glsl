// The scene as the host prepared it (host/scene/prepare.h), in the kernel's precision
// (shaders/real.glsl), and what the kernel reads and writes as it samples. Spheres, materials,
// lights, BVH nodes and primary rays' cells come through uniform texel buffers that hold
// shaders/layout.h's structs byte for byte; the functions below read one struct back from its
// texels. The counts, and whether the sums keep a spread, are specialisation constants.
#ifndef RT_SCENE_BUFFERS_GLSL
#define RT_SCENE_BUFFERS_GLSL

layout(constant_id = RT_SPEC_SPHERE_COUNT) const uint SPHERE_COUNT = 1u;
layout(constant_id = RT_SPEC_LIGHT_COUNT) const uint LIGHT_COUNT = 1u;
layout(constant_id = RT_SPEC_NODE_COUNT) const uint NODE_COUNT = 0u;
// Primary rays' cells across and down the image (host/accel/primary_cells.h): 0 for none.
layout(constant_id = RT_SPEC_CELL_COLUMNS) const uint CELL_COLUMNS = 0u;
layout(constant_id = RT_SPEC_CELL_ROWS) const uint CELL_ROWS = 0u;
// Shadow rays' cells across a face of each light's cube (host/accel/light_cells.h): 0 for none;
// where their table starts among the cells' texels, and the widest margin they hold.
layout(constant_id = RT_SPEC_LIGHT_CELLS) const uint LIGHT_CELLS = 0u;
layout(constant_id = RT_SPEC_LIGHT_TABLE) const uint LIGHT_TABLE = 0u;
layout(constant_id = RT_SPEC_LIGHT_MARGIN) const float LIGHT_MARGIN = 0.0;
// The BVH's grid, which its nodes' corners are steps of (layout.h's nodeCorner).
layout(constant_id = RT_SPEC_NODE_BASE) const float NODE_BASE_X = 0.0;
layout(constant_id = RT_SPEC_NODE_BASE + 1) const float NODE_BASE_Y = 0.0;
layout(constant_id = RT_SPEC_NODE_BASE + 2) const float NODE_BASE_Z = 0.0;
layout(constant_id = RT_SPEC_NODE_STEP) const float NODE_STEP_X = 0.0;
layout(constant_id = RT_SPEC_NODE_STEP + 1) const float NODE_STEP_Y = 0.0;
layout(constant_id = RT_SPEC_NODE_STEP + 2) const float NODE_STEP_Z = 0.0;
// Whether the sums keep their samples' spread (adaptive sampling asks whether they agree): a
// constant, so that a fixed grid's kernel has no code for it (lavapipe 22.3 runs both sides of
// every branch).
layout(constant_id = RT_SPEC_SAMPLE_SPREAD) const bool SAMPLE_SPREAD = true;

layout(std430, binding = RT_BINDING_PIXELS) writeonly buffer Pixels { uint pixels[]; };
layout(std430, binding = RT_BINDING_PIXEL_LIST) readonly buffer PixelList { uint pixelList[]; };
layout(std430, binding = RT_BINDING_COUNTERS) buffer Counters { GpuCounters counters; };
layout(std430, binding = RT_BINDING_SUMS) buffer Sums { SAMPLE_SUM_T sums[]; };
layout(std430, binding = RT_BINDING_UNSETTLED) buffer Unsettled {
    uint unsettledCount;  // the host sets it to 0 before a list's first dispatch
    uint unsettledItems[];
};
layout(push_constant) uniform Push { PushConstants push; };
layout(binding = RT_BINDING_NODES) uniform utextureBuffer nodeTexels;
layout(binding = RT_BINDING_CELLS) uniform textureBuffer cellTexels;

#if defined(RT_FLOAT64) || defined(RT_PRIMARY_IN_DOUBLE)
// A double is two 32-bit halves, low first, as the host wrote it.
dvec2 doublesOf(uvec4 t) { return dvec2(packDouble2x32(t.xy), packDouble2x32(t.zw)); }

// A GpuSphereF64 from its first three texels (the fourth is padding).
GpuSphereF64 sphereF64Of(uvec4 xy, uvec4 zr, uvec4 ids) {
    const dvec2 zRadius = doublesOf(zr);
    return GpuSphereF64(dvec3(doublesOf(xy), zRadius.x), zRadius.y, ids.x, ids.y, 0u, 0u, 0u, 0u,
                        0u, 0u);
}
#endif

#ifdef RT_PRIMARY_IN_DOUBLE
// Robust's spheres again in double, in the same order, for its primary rays (primary_hit.glsl).
layout(binding = RT_BINDING_EXACT_SPHERES) uniform utextureBuffer exactSphereTexels;

GpuSphereF64 exactSphereAt(uint i) {
    return sphereF64Of(texelFetch(exactSphereTexels, int(4u * i)),
                       texelFetch(exactSphereTexels, int(4u * i + 1u)),
                       texelFetch(exactSphereTexels, int(4u * i + 2u)));
}
#endif

#ifdef RT_FLOAT64
layout(binding = RT_BINDING_SPHERES) uniform utextureBuffer sphereTexels;
layout(binding = RT_BINDING_MATERIALS) uniform utextureBuffer materialTexels;
layout(binding = RT_BINDING_LIGHTS) uniform utextureBuffer lightTexels;

GpuSphereF64 sphereAt(uint i) {
    return sphereF64Of(texelFetch(sphereTexels, int(4u * i)),
                       texelFetch(sphereTexels, int(4u * i + 1u)),
                       texelFetch(sphereTexels, int(4u * i + 2u)));
}

// Without a tree, sphere i's geometry alone: its order is i, and the loops need no material.
GpuSphereF64 sphereShapeAt(uint i) {
    return sphereF64Of(texelFetch(sphereTexels, int(4u * i)),
                       texelFetch(sphereTexels, int(4u * i + 1u)), uvec4(0u, i, 0u, 0u));
}

GpuMaterialF64 materialAt(uint i) {
    const dvec2 rg = doublesOf(texelFetch(materialTexels, int(2u * i)));
    const dvec2 bReflection = doublesOf(texelFetch(materialTexels, int(2u * i + 1u)));
    return GpuMaterialF64(dvec3(rg, bReflection.x), bReflection.y);
}

GpuLightF64 lightAt(uint i) {
    const dvec2 xy = doublesOf(texelFetch(lightTexels, int(4u * i)));
    const dvec2 z = doublesOf(texelFetch(lightTexels, int(4u * i + 1u)));
    const dvec2 rg = doublesOf(texelFetch(lightTexels, int(4u * i + 2u)));
    const dvec2 b = doublesOf(texelFetch(lightTexels, int(4u * i + 3u)));
    return GpuLightF64(dvec3(xy, z.x), 0.0lf, dvec3(rg, b.x), 0.0lf);
}
#else
layout(binding = RT_BINDING_SPHERES) uniform textureBuffer sphereTexels;
layout(binding = RT_BINDING_MATERIALS) uniform textureBuffer materialTexels;
layout(binding = RT_BINDING_LIGHTS) uniform textureBuffer lightTexels;

GpuSphere sphereAt(uint i) {
    const vec4 geometry = texelFetch(sphereTexels, int(2u * i));
    const uvec4 ids = floatBitsToUint(texelFetch(sphereTexels, int(2u * i + 1u)));
    return GpuSphere(geometry.xyz, geometry.w, ids.x, ids.y, 0u, 0u);
}

// Without a tree, sphere i's geometry alone: its order is i, and the loops need no material.
GpuSphere sphereShapeAt(uint i) {
    const vec4 geometry = texelFetch(sphereTexels, int(2u * i));
    return GpuSphere(geometry.xyz, geometry.w, 0u, i, 0u, 0u);
}

GpuMaterial materialAt(uint i) {
    const vec4 m = texelFetch(materialTexels, int(i));
    return GpuMaterial(m.rgb, m.a);
}

GpuLight lightAt(uint i) {
    return GpuLight(texelFetch(lightTexels, int(2u * i)).xyz, 0.0,
                    texelFetch(lightTexels, int(2u * i + 1u)).rgb, 0.0);
}
#endif

GpuCellEntry cellAt(uint i) {
    const vec2 entry = texelFetch(cellTexels, int(i)).xy;
    return GpuCellEntry(floatBitsToUint(entry.x), entry.y);
}

GpuNode nodeAt(uint i) {
    const uvec4 t = texelFetch(nodeTexels, int(i));
    return GpuNode(t.x, t.y, t.z, t.w);
}

// Node `n`'s box, its corners on the grid.
void nodeBox(GpuNode n, out vec3 lo, out vec3 hi) {
    const vec3 base = vec3(NODE_BASE_X, NODE_BASE_Y, NODE_BASE_Z);
    const vec3 step = vec3(NODE_STEP_X, NODE_STEP_Y, NODE_STEP_Z);
    lo = nodeCorner(nodeLoSteps(n), base, step);
    hi = nodeCorner(nodeHiSteps(n), base, step);
}

#endif
