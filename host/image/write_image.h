// Picks the writer from the file name: .png gives PNG, .tga the tutorial's TGA.
#pragma once

#include "image/image.h"

#include <filesystem>

namespace rt {

enum class ImageFormat { tga, png };

// Throws InputError for a name that ends in neither .tga nor .png (any letter case).
ImageFormat imageFormatFor(const std::filesystem::path& path);

class AtomicFile;

// Refuses, before any rendering, an image too large for the format's writer.
void checkImageFits(ImageFormat format, int width, int height);

// Encodes into an open AtomicFile; the caller commits it.
void writeImage(const Image& image, ImageFormat format, AtomicFile& file);

// Writes through a temporary file and a rename: the target is replaced whole or not at all.
void writeImage(const Image& image, const std::filesystem::path& path);

}  // namespace rt
