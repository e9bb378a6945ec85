// An 8-bit RGB image as the tutorial lays it out: row 0 is y = 0, the bottom of the picture.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace rt {

struct Rgb8 {
    std::uint8_t r = 0, g = 0, b = 0;
    friend bool operator==(const Rgb8&, const Rgb8&) = default;
};

struct Image {
    int width = 0;
    int height = 0;
    std::vector<Rgb8> pixels;  // width * height, row by row from y = 0 upward

    Image() = default;
    Image(int w, int h) : width(w), height(h), pixels(std::size_t(w) * std::size_t(h)) {}

    Rgb8& at(int x, int y) { return pixels[std::size_t(y) * std::size_t(width) + std::size_t(x)]; }
    const Rgb8& at(int x, int y) const {
        return pixels[std::size_t(y) * std::size_t(width) + std::size_t(x)];
    }
    friend bool operator==(const Image&, const Image&) = default;
};

}  // namespace rt
