#include "render/band_render.h"

#include "base/timer.h"

#include <algorithm>

namespace rt {

namespace {

// Rows [first, first + count) cut out of a render of rows [from, ...).
Image cropRows(const Image& rendered, int from, int first, int count) {
    Image band(rendered.width, count);
    band.copyRows(rendered, first - from, count, 0);
    return band;
}

}  // namespace

int rowsHolding(std::uint64_t pixels, int width) {
    return int(std::max<std::uint64_t>(1, pixels / std::uint64_t(std::max(1, width))));
}

void renderInBands(Backend& backend, const Scene& scene, const RenderSettings& settings,
                   const BandOptions& options, RenderReport& report,
                   const std::function<void(const Image& band, int firstRow)>& take) {
    const int height = scene.height;
    const int maxRows = options.maxRows > 0 ? std::min(options.maxRows, height) : height;
    // With progress to show, the first band is a sixteenth: long enough to time, short enough
    // to be the first step of a bar.
    const int sixteenth = std::max(1, (height + 15) / 16);
    int rows = options.progress ? std::min(maxRows, sixteenth) : maxRows;
    const int margin = settings.sampling.adaptive ? 1 : 0;
    // The scene's buffers and BVH once, not once a band.
    const PreparedScene prepared(scene, settings.method, settings.accel);
    const Timer timer;
    bool showing = false;
    for (int first = 0; first < height;) {
        const int count = std::min(rows, height - first);
        const int from = std::max(0, first - margin);
        const int to = std::min(height, first + count + margin);
        RenderSettings band = settings;
        band.rows = {.first = from, .count = to - from, .marginBelow = first - from,
                     .marginAbove = to - first - count};
        RenderReport bandReport;
        const Image rendered = backend.render(prepared, band, bandReport);
        report += bandReport;
        if (from == first && rendered.height == count)
            take(rendered, first);
        else
            take(cropRows(rendered, from, first, count), first);
        if (first == 0 && options.progress) {
            // Too short to need a bar: the rest in as few bands as memory allows. The kernels'
            // compilation, once a render, is no part of what the other bands will take.
            const double estimate = std::max(0.0, timer.milliseconds() - bandReport.pipelineMs) / 1000 *
                                    double(height) / double(count);
            showing = estimate > options.progressAfterSeconds;
            if (!showing) rows = maxRows;
        }
        first += count;
        if (showing) options.progress(double(first) / height, timer.milliseconds() / 1000);
    }
}

}  // namespace rt
