#version 450
// Spheres in a uniform buffer (at most 64 KiB: 4096 spheres).
#extension GL_GOOGLE_include_directive : require
layout(std140, binding = 0) uniform Spheres { vec4 spheres[4096]; };
vec4 sphereAt(uint i) { return spheres[i]; }
#include "brute_force.glsl"
