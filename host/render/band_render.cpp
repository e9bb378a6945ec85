#include "render/band_render.h"

#include "base/errors.h"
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

// Where the device runs out of memory for a band's buffers, bands of half the rows are tried,
// this many times, before the render fails: a band needs about half the memory then.
constexpr int smallerBandTries = 4;

// backend.render() of the band from row `first`, with bands of half the rows while the device
// has no memory for `rows` (lowered for the rest of the image); `count`: the rows it rendered.
// A failed try counts nothing but its notes and its kernels' compilation, which stays done.
Image renderShrinking(Backend& backend, const PreparedScene& prepared, const RenderSettings& settings,
                      int first, int margin, int& rows, RenderReport& report, int& count) {
    const int height = prepared.scene.height;
    RenderReport failed;
    for (int tries = 0;; ++tries) {
        count = std::min(rows, height - first);
        const int from = std::max(0, first - margin);
        const int to = std::min(height, first + count + margin);
        RenderSettings band = settings;
        band.rows = {.first = from, .count = to - from, .marginBelow = first - from,
                     .marginAbove = to - first - count};
        RenderReport attempt;
        try {
            Image image = backend.render(prepared, band, attempt);
            report = std::move(attempt);
            report.pipelineMs += failed.pipelineMs;
            report.notes.insert(report.notes.begin(), failed.notes.begin(), failed.notes.end());
            return image;
        } catch (const DeviceError& error) {
            if (error.kind() != DeviceError::Kind::outOfMemory || !error.smallerMayFit()) throw;
            if (tries == smallerBandTries || count == 1)
                throw DeviceError(error.kind(), false,
                                  error.problem() + ", also in bands of " + std::to_string(count) +
                                      " rows",
                                  "render with --backend cpu, or on a GPU with more memory");
            rows = std::max(1, count / 2);
            failed.pipelineMs += attempt.pipelineMs;
            failed.notes.insert(failed.notes.end(), attempt.notes.begin(), attempt.notes.end());
            failed.notes.push_back("the device ran out of memory for a band of " +
                                   std::to_string(count) + " rows: rendered on in bands of " +
                                   std::to_string(rows));
        }
    }
}

}  // namespace

int rowsHolding(std::uint64_t pixels, int width) {
    return int(std::max<std::uint64_t>(1, pixels / std::uint64_t(std::max(1, width))));
}

void renderInBands(Backend& backend, const Scene& scene, const RenderSettings& settings,
                   const BandOptions& options, RenderReport& report,
                   const std::function<void(const Image& band, int firstRow)>& take) {
    const int height = scene.height;
    int maxRows = options.maxRows > 0 ? std::min(options.maxRows, height) : height;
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
        int count = 0;
        RenderReport bandReport;
        const int asked = rows;
        const Image rendered =
            renderShrinking(backend, prepared, settings, first, margin, rows, bandReport, count);
        if (rows < asked) maxRows = rows;  // what the device had no memory for stays too big
        const int from = std::max(0, first - margin);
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
