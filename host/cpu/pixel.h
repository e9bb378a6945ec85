// The twin of trace.comp's toByte(): a linear colour to the tutorial's 8-bit value.
#pragma once

#include "image/image.h"

#include <algorithm>
#include <cstdint>
#include <glm/vec3.hpp>

namespace rt::cpu {

template <class Real>
std::uint8_t toByte(Real c) {
    const Real scaled = c * Real(255);
    return scaled > Real(0) ? std::uint8_t(std::min(scaled, Real(255))) : std::uint8_t(0);
}

template <class Real>
Rgb8 toRgb8(glm::vec<3, Real> colour) {
    return {toByte(colour.r), toByte(colour.g), toByte(colour.b)};
}

}  // namespace rt::cpu
