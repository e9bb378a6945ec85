// The twin of trace.comp's toByte(): a linear colour to the tutorial's 8-bit value.
#pragma once

#include "image/image.h"

#include <algorithm>
#include <cstdint>
#include <glm/vec3.hpp>

namespace rt::cpu {

inline std::uint8_t toByte(float c) {
    const float scaled = c * 255.0f;
    return scaled > 0.0f ? std::uint8_t(std::min(scaled, 255.0f)) : std::uint8_t(0);
}

inline Rgb8 toRgb8(glm::vec3 colour) {
    return {toByte(colour.r), toByte(colour.g), toByte(colour.b)};
}

}  // namespace rt::cpu
