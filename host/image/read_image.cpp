#include "image/read_image.h"

#include "base/errors.h"
#include "image/write_image.h"

#include <stb_image.h>

#include <fstream>
#include <iterator>
#include <memory>
#include <vector>

namespace rt {

namespace {

std::vector<unsigned char> readBytes(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw RuntimeError(path.string() + ": cannot open");
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

Image readTga(const std::filesystem::path& path, const std::vector<unsigned char>& bytes) {
    if (bytes.size() < 18 || bytes[1] != 0 || bytes[2] != 2 || bytes[16] != 24)
        throw RuntimeError(path.string() + ": not an uncompressed 24-bit TGA file");
    const int width = bytes[12] | (bytes[13] << 8);
    const int height = bytes[14] | (bytes[15] << 8);
    const std::size_t start = 18 + bytes[0];
    if (bytes.size() < start + 3 * std::size_t(width) * std::size_t(height))
        throw RuntimeError(path.string() + ": TGA file is truncated");
    const bool topDown = bytes[17] & 0x20;
    Image image(width, height);
    const unsigned char* p = bytes.data() + start;
    for (int row = 0; row < height; ++row)
        for (int x = 0; x < width; ++x, p += 3)
            image.at(x, topDown ? height - 1 - row : row) = {p[2], p[1], p[0]};
    return image;
}

Image readPng(const std::filesystem::path& path, const std::vector<unsigned char>& bytes) {
    int width = 0, height = 0, channels = 0;
    const std::unique_ptr<unsigned char, void (*)(void*)> pixels(
        stbi_load_from_memory(bytes.data(), int(bytes.size()), &width, &height, &channels, 3),
        stbi_image_free);
    if (!pixels) throw RuntimeError(path.string() + ": " + stbi_failure_reason());
    Image image(width, height);
    for (int row = 0; row < height; ++row)  // PNG's first row is the top one
        for (int x = 0; x < width; ++x) {
            const unsigned char* p = pixels.get() + 3 * (std::size_t(row) * width + x);
            image.at(x, height - 1 - row) = {p[0], p[1], p[2]};
        }
    return image;
}

}  // namespace

Image readImage(const std::filesystem::path& path) {
    const std::vector<unsigned char> bytes = readBytes(path);
    return imageFormatFor(path) == ImageFormat::png ? readPng(path, bytes) : readTga(path, bytes);
}

}  // namespace rt
