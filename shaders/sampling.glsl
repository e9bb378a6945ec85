// Where a pixel's samples lie, how their spread is measured, and a colour's 8-bit value: the
// twin of host/cpu/sampling.h. A pixel's square is [x - 0.5, x + 0.5] x [y - 0.5, y + 0.5]
// around the tutorial's ray at its integer (x, y). Every value is `precise` and each offset is one
// division, so both backends place every sample at the very same float position.
#ifndef RT_SAMPLING_GLSL
#define RT_SAMPLING_GLSL

// The centre of cell (i, j) of an n x n grid over the pixel's square. For n = 1 it is the
// pixel's own (x, y); the cell centres of a grid are also centres of the grid three times
// finer (cell (3i + 1, 3j + 1)), so adaptive sampling reuses them (host/render/supersampling.h).
vec2 samplePosition(uvec2 pixel, uint i, uint j, uint n) {
    precise vec2 offset = (vec2(float(2u * i + 1u), float(2u * j + 1u)) - float(n)) / float(2u * n);
    precise vec2 position = vec2(pixel) + offset;
    return position;
}

// A channel in 8-bit steps, saturated to [0, 255] but not truncated: what the spread of a
// pixel's samples is measured in, in the kernel's precision. The tutorial's naive saturation,
// min(c * 255, 255); the test for > 0 only keeps a negative or NaN value from being undefined
// in toByte(), and changes no tutorial value. The one place a colour is saturated.
REAL sampleStep(REAL c) {
    precise REAL scaled = c * REAL(255);
    return scaled > REAL(0) ? min(scaled, REAL(255)) : REAL(0);
}

VEC3 sampleSteps(VEC3 colour) {
    return VEC3(sampleStep(colour.r), sampleStep(colour.g), sampleStep(colour.b));
}

// The tutorial's 8-bit value of a channel: its step, truncated. What a pixel holds
// (trace.comp's packPixel) and what the reference methods settle on (reference.glsl).
uint toByte(REAL c) { return uint(sampleStep(c)); }

#endif
