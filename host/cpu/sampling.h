// Where a pixel's samples lie, how their spread is measured, and a colour's 8-bit value: the
// twin of shaders/sampling.glsl, function for function. Built with -ffp-contract=off like the
// rest of the program, so every sample lands at the shader's float position.
#pragma once

#include "render/supersampling.h"

#include <algorithm>
#include <cstdint>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace rt::cpu {

inline glm::vec2 samplePosition(glm::uvec2 pixel, unsigned i, unsigned j, unsigned n) {
    const glm::vec2 offset =
        (glm::vec2(float(2u * i + 1u), float(2u * j + 1u)) - float(n)) / float(2u * n);
    return glm::vec2(pixel) + offset;
}

inline glm::vec2 samplePosition(glm::uvec2 pixel, const SampleCell& cell) {
    return samplePosition(pixel, cell.i, cell.j, cell.n);
}

// The one place a colour is saturated (the reasons are in sampling.glsl).
template <class Real>
Real sampleStep(Real c) {
    const Real scaled = c * Real(255);
    return scaled > Real(0) ? std::min(scaled, Real(255)) : Real(0);
}

template <class Real>
glm::vec<3, Real> sampleSteps(glm::vec<3, Real> colour) {
    return {sampleStep(colour.r), sampleStep(colour.g), sampleStep(colour.b)};
}

template <class Real>
std::uint8_t toByte(Real c) {
    return std::uint8_t(sampleStep(c));
}

}  // namespace rt::cpu
