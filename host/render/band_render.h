// An image rendered band by band, each band handed on as soon as it is done, from y = 0 up:
// the order a TGA file stores its rows in, so the writer streams them and memory is bounded by
// a band, not by the image. The bytes are those of one render of the whole image: every pixel
// is traced at its own position, and adaptive sampling sees a row of margin beyond each band
// (traced, used for the band's decisions, and dropped).
#pragma once

#include "render/backend.h"

#include <functional>

namespace rt {

struct BandOptions {
    int maxRows = 0;  // rows a band holds at most; 0: the whole image in one
    // After the first band: how much of the image is done (0 ... 1) and the seconds so far.
    // Renders estimated at over progressAfterSeconds go on in bands of a sixteenth of the
    // image, so that progress has something to report.
    std::function<void(double done, double seconds)> progress;
    double progressAfterSeconds = 1;
};

// Calls take(band, firstRow) for each band in turn. The report adds up the bands' phases, rays
// and notes (each distinct note once).
void renderInBands(Backend& backend, const Scene& scene, const RenderSettings& settings,
                   const BandOptions& options, RenderReport& report,
                   const std::function<void(const Image& band, int firstRow)>& take);

// Rows of width `width` that hold about `pixels` pixels, at least one.
int rowsHolding(std::uint64_t pixels, int width);

}  // namespace rt
