// A run of a row's pixels with the background left out: the pixels of the cells the cover
// leaves out (host/accel/primary_cells.h's PrimaryCover: no sphere is within reach of their
// rays, and every sample of a pixel lies in the pixel's cell) are black with no flag in every
// method, so they are written so, not traced, as the GPU's tile dispatches leave out the
// workgroups over them (host/vulkan/tile_list.h). The met cells' pixels go to the variant's
// run in stretches.
#pragma once

#include "accel/primary_cells.h"
#include "cpu/pixel_run.h"
#include "cpu/ray_count.h"
#include "cpu/trace.h"
#include "layout.h"

#include <algorithm>
#include <cstdint>

namespace rt::cpu {

// The samples samplePixel traces for a pixel whose every sample is black: asked of samplePixel
// itself, so that its rule for settling a pixel early is the one counted.
inline std::uint64_t backgroundSamples(const SampleLevels& levels, float threshold) {
    const auto black = [](glm::vec2, unsigned& flags) {
        flags = 0;
        return glm::vec3(0.0f);
    };
    return samplePixel<float>(black, glm::uvec2(0u), levels, threshold).samples;
}

// traceRun(run): the variant's run over a stretch of met cells; returns its rays (samples).
template <class TraceRun>
std::uint64_t coveredRun(const PrimaryCover& cover, const PixelRun& run, const SampleLevels& levels,
                         float threshold, const TraceRun& traceRun) {
    if (cover.columns == 0) return traceRun(run);
    const std::uint64_t samples = backgroundSamples(levels, threshold);
    const std::uint32_t row = run.first.y / RT_CELL_SIZE;
    const auto metAt = [&](unsigned x) { return cover.metAt((run.first.x + x) / RT_CELL_SIZE, row); };
    std::uint64_t rays = 0;
    for (unsigned x = 0; x < run.count;) {
        // The stretch from x to the end of the last cell alike.
        const bool met = metAt(x);
        unsigned end = x;
        while (end < run.count && metAt(end) == met)
            end = std::min(run.count, end + RT_CELL_SIZE - (run.first.x + end) % RT_CELL_SIZE);
        const PixelRun stretch{run.first + glm::uvec2(x, 0u), end - x, run.rgb + x, run.flags + x};
        if (met) {
            rays += traceRun(stretch);
        } else {
            std::fill_n(stretch.rgb, stretch.count, Rgb8{0, 0, 0});
            std::fill_n(stretch.flags, stretch.count, std::uint8_t(0));
            // Their primary rays count as traced, as the kernel's count and a query that met
            // nothing would count them (cpu/ray_count.h).
            raysTraced += stretch.count * samples;
            rays += stretch.count * samples;
        }
        x = end;
    }
    return rays;
}

}  // namespace rt::cpu
