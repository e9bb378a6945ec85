#version 450
// Spheres in a uniform texel buffer (RGBA32F), read with texelFetch.
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_samplerless_texture_functions : require
layout(binding = 0) uniform textureBuffer spheres;
vec4 sphereAt(uint i) { return texelFetch(spheres, int(i)); }
#include "brute_force.glsl"
