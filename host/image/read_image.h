// Reads back what write_image.h writes (24-bit uncompressed TGA, PNG through stb_image), for
// the tests, the accuracy report and comparisons with saved renders.
#pragma once

#include "image/image.h"

#include <filesystem>

namespace rt {

Image readImage(const std::filesystem::path& path);  // RuntimeError on anything else

}  // namespace rt
