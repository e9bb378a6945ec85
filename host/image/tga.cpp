#include "image/tga.h"

#include "base/errors.h"
#include "image/byte_sink.h"

#include <string>

namespace rt {

std::array<std::uint8_t, 18> tgaHeader(int width, int height) {
    if (width < 1 || height < 1 || width > tgaMaxSide || height > tgaMaxSide)
        throw InputError("a TGA image holds 1 to 65535 pixels a side, not " +
                         std::to_string(width) + " x " + std::to_string(height));
    std::array<std::uint8_t, 18> header{};
    header[2] = 2;
    header[12] = std::uint8_t(width & 0xFF);
    header[13] = std::uint8_t(width >> 8);
    header[14] = std::uint8_t(height & 0xFF);
    header[15] = std::uint8_t(height >> 8);
    header[16] = 24;
    return header;
}

void appendTgaRow(const Rgb8* row, int width, std::vector<std::uint8_t>& out) {
    // Grown once, then filled in place: a push_back a byte cost the default scene's write about
    // 0.3 of its 2 ms (median of 9, 2.05 -> 1.75 ms).
    const std::size_t start = out.size();
    out.resize(start + 3 * std::size_t(width));
    std::uint8_t* bgr = out.data() + start;
    for (int x = 0; x < width; ++x, bgr += 3) {
        bgr[0] = row[x].b;
        bgr[1] = row[x].g;
        bgr[2] = row[x].r;
    }
}

void writeTga(const Image& image, ByteSink& file) {
    TgaWriter writer(file, image.width, image.height);
    writer.writeRows(image);
}

TgaWriter::TgaWriter(ByteSink& file, int width, int height)
    : file_(file), width_(width), height_(height) {
    const auto header = tgaHeader(width, height);
    file_.write(std::as_bytes(std::span(header)));
}

void TgaWriter::writeRows(const Image& rows) {
    if (rows.width != width_ || rows.height > height_ - rowsWritten_)
        throw RuntimeError("TGA writer: " + std::to_string(rows.width) + " x " + std::to_string(rows.height) +
                           " rows do not fit the " + std::to_string(width_) + " x " + std::to_string(height_) +
                           " image after its " + std::to_string(rowsWritten_) + " rows");
    // A chunk of rows at a time: bounded extra memory, few system calls.
    constexpr std::size_t chunkBytes = std::size_t(1) << 20;
    chunk_.reserve(chunkBytes + std::size_t(width_) * 3);
    for (int y = 0; y < rows.height; ++y) {
        appendTgaRow(&rows.at(0, y), rows.width, chunk_);
        if (chunk_.size() >= chunkBytes || y + 1 == rows.height) {
            file_.write(std::as_bytes(std::span(chunk_)));
            chunk_.clear();
        }
    }
    rowsWritten_ += rows.height;
}

}  // namespace rt
