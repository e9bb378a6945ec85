// What one pixel came to on the CPU: its bytes, its final RT_FLAG_... bits, and the rays it took.
#pragma once

#include "image/image.h"

#include <cstdint>

namespace rt::cpu {

struct PixelResult {
    Rgb8 rgb;
    std::uint8_t flags = 0;
    unsigned rays = 0;
};

}  // namespace rt::cpu
