#include "image/tga.h"

#include "errors.h"
#include "image/atomic_file.h"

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
    for (int x = 0; x < width; ++x) {
        out.push_back(row[x].b);
        out.push_back(row[x].g);
        out.push_back(row[x].r);
    }
}

void writeTga(const Image& image, AtomicFile& file) {
    const auto header = tgaHeader(image.width, image.height);
    file.write(std::as_bytes(std::span(header)));
    // A band of rows at a time: bounded extra memory, few system calls.
    constexpr std::size_t bandBytes = std::size_t(1) << 20;
    std::vector<std::uint8_t> band;
    band.reserve(bandBytes + std::size_t(image.width) * 3);
    for (int y = 0; y < image.height; ++y) {
        appendTgaRow(&image.at(0, y), image.width, band);
        if (band.size() >= bandBytes || y + 1 == image.height) {
            file.write(std::as_bytes(std::span(band)));
            band.clear();
        }
    }
}

}  // namespace rt
