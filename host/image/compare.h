// How far an image is from a reference image of the same size: the figures the accuracy
// report, the benchmark and the tests use, and a picture of where the two differ.
#pragma once

#include "image/image.h"

#include <cstddef>

namespace rt {

struct ImageError {
    std::size_t badPixels = 0;  // pixels with a channel off by more than one 8-bit step
    double badFraction = 0;     // badPixels / all pixels
    std::size_t differentPixels = 0;  // pixels with any channel off at all
    int maxStep = 0;                  // largest difference of one channel, in steps
    double psnr = 0;                  // in dB over all channels; infinite for equal images
};

ImageError compareImages(const Image& image, const Image& reference);

// Where they differ, over a dimmed grey copy of the reference: blue where a channel is off by
// one step, red (brighter for larger errors) where it is off by more.
Image differenceImage(const Image& image, const Image& reference);

}  // namespace rt
