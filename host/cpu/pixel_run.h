// A run of pixels along one image row, and where what they come to goes: their bytes and their
// final RT_FLAG_... bits. What the CPU traces in one call (host/render/variant.h's traceRun), so
// the sampling is looked at once a row, not once a pixel.
#pragma once

#include "image/image.h"

#include <glm/vec2.hpp>

#include <cstdint>

namespace rt::cpu {

struct PixelRun {
    glm::uvec2 first;     // its first pixel, in the image's coordinates (a band's rows included)
    unsigned count = 1;   // pixels along x
    Rgb8* rgb;            // count pixels' bytes
    std::uint8_t* flags;  // and their flags

    // Its pixel x, as a run of one.
    PixelRun pixel(unsigned x) const { return {first + glm::uvec2(x, 0u), 1, rgb + x, flags + x}; }
};

}  // namespace rt::cpu
