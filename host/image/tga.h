// The tutorial's output format: uncompressed 24-bit TGA, BGR, rows from y = 0 (the bottom) up.
#pragma once

#include "image/image.h"

#include <array>
#include <cstdint>
#include <vector>

namespace rt {

class ByteSink;

inline constexpr int tgaMaxSide = 65535;  // width and height are 16-bit fields

// The 18-byte header: no id, no colour map, type 2 (true colour), origin (0, 0),
// 24 bits per pixel, descriptor 0 (bottom-left origin).
std::array<std::uint8_t, 18> tgaHeader(int width, int height);

// One row of pixels as TGA stores it: b, g, r for each pixel.
void appendTgaRow(const Rgb8* row, int width, std::vector<std::uint8_t>& out);

void writeTga(const Image& image, ByteSink& file);

// Writes a TGA a band of rows at a time, from y = 0 up, as a banded render hands them on
// (host/render/band_render.h): memory bounded by the band, not the image.
class TgaWriter {
public:
    TgaWriter(ByteSink& file, int width, int height);  // writes the header
    void writeRows(const Image& rows);                   // the next rows.height rows
    int rowsWritten() const { return rowsWritten_; }

private:
    ByteSink& file_;
    int width_, height_, rowsWritten_ = 0;
    std::vector<std::uint8_t> chunk_;
};

}  // namespace rt
