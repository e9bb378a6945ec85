// Picks the writer from the file name: .png gives PNG, .tga the tutorial's TGA.
#pragma once

#include "image/image.h"

#include <filesystem>
#include <optional>

namespace rt {

enum class ImageFormat { tga, png };

// Throws InputError for a name that ends in neither .tga nor .png (any letter case).
ImageFormat imageFormatFor(const std::filesystem::path& path);

// `-` as OUTPUT: the image goes to standard output (host/image/standard_output.h).
bool isStandardOutput(const std::filesystem::path& path);

// OUTPUT's format: for `-` the --format given (required); for a file its extension, which a
// --format given as well must agree with. Throws InputError otherwise.
ImageFormat outputFormat(const std::filesystem::path& output, std::optional<ImageFormat> asked);

class ByteSink;

// Refuses, before any rendering, an image too large for the format's writer.
void checkImageFits(ImageFormat format, int width, int height);

// Encodes into an open file or standard output; the caller commits it.
void writeImage(const Image& image, ImageFormat format, ByteSink& file);

// Writes through a temporary file and a rename: the target is replaced whole or not at all.
void writeImage(const Image& image, const std::filesystem::path& path);

}  // namespace rt
