#include "image/compare.h"

#include "base/errors.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rt {

namespace {

int step(const Rgb8& a, const Rgb8& b) {
    return std::max({std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b)});
}

void requireSameSize(const Image& image, const Image& reference) {
    if (image.width != reference.width || image.height != reference.height)
        throw RuntimeError("cannot compare a " + std::to_string(image.width) + " x " +
                           std::to_string(image.height) + " image with a " +
                           std::to_string(reference.width) + " x " +
                           std::to_string(reference.height) + " one");
}

}  // namespace

ImageError compareImages(const Image& image, const Image& reference) {
    requireSameSize(image, reference);
    ImageError error;
    double squares = 0;
    for (std::size_t i = 0; i < image.pixels.size(); ++i) {
        const Rgb8 p = image.pixels[i], q = reference.pixels[i];
        const int s = step(p, q);
        error.maxStep = std::max(error.maxStep, s);
        error.differentPixels += s > 0;
        error.badPixels += s > 1;
        for (const int d : {p.r - q.r, p.g - q.g, p.b - q.b}) squares += double(d) * double(d);
    }
    const double count = double(std::max<std::size_t>(1, image.pixels.size()));
    error.badFraction = double(error.badPixels) / count;
    const double meanSquare = squares / (3 * count);
    error.psnr = meanSquare == 0 ? std::numeric_limits<double>::infinity()
                                 : 10 * std::log10(255.0 * 255.0 / meanSquare);
    return error;
}

Image differenceImage(const Image& image, const Image& reference) {
    requireSameSize(image, reference);
    Image out(image.width, image.height);
    for (std::size_t i = 0; i < image.pixels.size(); ++i) {
        const Rgb8 p = image.pixels[i], q = reference.pixels[i];
        const int s = step(p, q);
        const auto grey = std::uint8_t((q.r + q.g + q.b) / 12);
        if (s == 0)
            out.pixels[i] = {grey, grey, grey};
        else if (s == 1)
            out.pixels[i] = {0, 0, 200};
        else
            out.pixels[i] = {std::uint8_t(std::min(255, 128 + 2 * s)), 0, 0};
    }
    return out;
}

}  // namespace rt
