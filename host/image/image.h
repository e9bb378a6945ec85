// An 8-bit RGB image as the tutorial lays it out: row 0 is y = 0, the bottom of the picture.
#pragma once

#include "base/errors.h"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <new>
#include <string>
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
    // Throws RuntimeError saying how many bytes it asked for when there is not enough memory.
    Image(int w, int h) : width(w), height(h), pixels(allocatePixels(w, h)) {}

    Rgb8& at(int x, int y) { return pixels[std::size_t(y) * std::size_t(width) + std::size_t(x)]; }
    const Rgb8& at(int x, int y) const {
        return pixels[std::size_t(y) * std::size_t(width) + std::size_t(x)];
    }
    friend bool operator==(const Image&, const Image&) = default;

    // Copies `count` whole rows from `source`'s row `sourceRow` to this image's row `row`.
    void copyRows(const Image& source, int sourceRow, int count, int row) {
        std::copy_n(&source.at(0, sourceRow), std::size_t(count) * std::size_t(width), &at(0, row));
    }

private:
    static std::vector<Rgb8> allocatePixels(int w, int h) {
        const std::size_t count = std::size_t(w) * std::size_t(h);
        try {
            return std::vector<Rgb8>(count);
        } catch (const std::bad_alloc&) {
            throw RuntimeError("out of memory: the " + std::to_string(w) + " x " +
                               std::to_string(h) + " image needs " +
                               std::to_string(count * sizeof(Rgb8)) + " bytes");
        }
    }
};

}  // namespace rt
