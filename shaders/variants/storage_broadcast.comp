#version 450
// A storage buffer whose index is made uniform for the subgroup by subgroupBroadcastFirst.
#extension GL_GOOGLE_include_directive : require
#extension GL_KHR_shader_subgroup_ballot : require
layout(std430, binding = 0) readonly buffer Spheres { vec4 spheres[]; };
vec4 sphereAt(uint i) { return spheres[subgroupBroadcastFirst(i)]; }
#include "brute_force.glsl"
