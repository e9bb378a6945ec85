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

void addReport(RenderReport& total, const RenderReport& band) {
    total.pipelineMs += band.pipelineMs;
    total.renderMs += band.renderMs;
    total.readbackMs += band.readbackMs;
    total.traceMs += band.traceMs;
    total.primaryRays += band.primaryRays;
    total.refinedPixels += band.refinedPixels;
    total.method = band.method;
    total.tally.pixels += band.tally.pixels;
    total.tally.uncertain += band.tally.uncertain;
    total.tally.traced64 += band.tally.traced64;
    total.tally.capped += band.tally.capped;
    for (const auto& [why, pixels] : band.pixelsOnCpu) total.pixelsOnCpu[why] += pixels;
    for (const std::string& note : band.notes)
        if (std::find(total.notes.begin(), total.notes.end(), note) == total.notes.end())
            total.notes.push_back(note);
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
        const Image rendered = backend.render(scene, band, bandReport);
        addReport(report, bandReport);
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
