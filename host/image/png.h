// PNG output through stb_image_write, for viewers that do not read TGA.
#pragma once

#include "image/image.h"

namespace rt {

class ByteSink;

// stb_image_write encodes the whole file in memory with int sizes: refuse what overflows.
void checkPngFits(int width, int height);

void writePng(const Image& image, ByteSink& file);

}  // namespace rt
