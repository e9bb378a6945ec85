#version 450
// Spheres in a storage buffer: the obvious way.
#extension GL_GOOGLE_include_directive : require
layout(std430, binding = 0) readonly buffer Spheres { vec4 spheres[]; };
vec4 sphereAt(uint i) { return spheres[i]; }
#include "brute_force.glsl"
