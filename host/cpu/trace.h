// The twin of shaders/trace.comp, function for function: a sample traced and added to its
// pixel's sum, the spread of the samples so far, the average packed with the flags. The kernel
// is built once per method, and its traceSample() is that method; here samplePixel() takes the
// method's traceSample as an argument (host/cpu/trace_pixel.cpp gives one per variant). The
// host's loop of dispatches, sample after sample in the order of host/render/supersampling.h,
// and the kernel's own sample loop where it has one (traceSamples), are
// samplePixel()'s loop, so every sum rounds as the kernel's does. traceRun() is a row of
// invocations: a run of pixels, each as one invocation packs it.
#pragma once

#include "cpu/pixel_run.h"
#include "cpu/sampling.h"
#include "image/image.h"
#include "render/supersampling.h"

#include <cstdint>
#include <glm/common.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace rt::cpu {

// A colour's three bytes, as packPixel stores them.
template <class Real>
Rgb8 toRgb8(glm::vec<3, Real> colour) {
    return {toByte(colour.r), toByte(colour.g), toByte(colour.b)};
}

// What trace.comp's packPixel puts in one uint, RGB and the RT_FLAG_... bits, here put in the
// run's pixel x. Byte by byte into the row: bytes gathered in a struct and copied out whole
// are stored one way and loaded another, and the load waits for the stores to retire (a
// store-forwarding stall that was a fifth of the 1-spp loop's time on the default scene).
template <class Real>
void packPixel(glm::vec<3, Real> colour, unsigned flags, const PixelRun& run, unsigned x) {
    run.rgb[x].r = toByte(colour.r);
    run.rgb[x].g = toByte(colour.g);
    run.rgb[x].b = toByte(colour.b);
    run.flags[x] = std::uint8_t(flags);
}

// A pixel's samples so far, in the kernel's precision: shaders/layout.h's GpuSampleSum.
template <class Real>
struct SampleSum {
    glm::vec<3, Real> sum{Real(0)}, low{Real(0)}, high{Real(0)};
    unsigned samples = 0;
    unsigned flags = 0;  // RT_FLAG_... of any sample
};

template <class Real>
bool samplesAgree(const SampleSum<Real>& s, float threshold) {
    const glm::vec<3, Real> spread = s.high - s.low;
    const Real t = Real(threshold);
    return spread.r <= t && spread.g <= t && spread.b <= t;
}

// The kernel's first sample is RT_SAMPLE_FIRST's dispatch; here the sum's first. The spread
// (low, high) only where the samples are asked whether they agree (`spread`: the kernel's
// SAMPLE_SPREAD, adaptive sampling's levels).
template <class Real>
void addSample(SampleSum<Real>& s, glm::vec<3, Real> colour, unsigned flags, bool spread) {
    if (s.samples == 0) {
        s.sum = colour;
        s.samples = 1;
        s.flags = flags;
        if (spread) s.low = s.high = sampleSteps(colour);
    } else {
        s.sum = s.sum + colour;
        s.samples += 1;
        s.flags |= flags;
        if (spread) {
            s.low = glm::min(s.low, sampleSteps(colour));
            s.high = glm::max(s.high, sampleSteps(colour));
        }
    }
}

template <class Real>
void averagePixel(const SampleSum<Real>& s, const PixelRun& run, unsigned x) {
    packPixel(s.sum / Real(s.samples), s.flags, run, x);
}

// A pixel's samples level by level (host/render/supersampling.h) through one method's
// traceSample(position, flags): the dispatches of trace.comp's main(), the last level only
// where the samples so far do not agree (RT_SAMPLE_UNSETTLED).
template <class Real, class TraceSample>
SampleSum<Real> samplePixel(const TraceSample& traceSample, glm::uvec2 pixel,
                            const SampleLevels& levels, float threshold) {
    SampleSum<Real> s;
    const bool spread = levels.size() > 1;  // only a later level asks whether they agree
    for (std::size_t level = 0; level < levels.size(); ++level) {
        if (level > 0 && level + 1 == levels.size() && samplesAgree(s, threshold)) break;
        for (const SampleCell& cell : levels[level]) {
            unsigned flags = 0;
            const glm::vec<3, Real> colour = traceSample(samplePosition(pixel, cell), flags);
            addSample(s, colour, flags, spread);
        }
    }
    return s;
}

// One sample at the pixel's own position: --spp 1, the tutorial's ray.
inline bool oneSampleAtThePixel(const SampleLevels& levels) {
    return levels.size() == 1 && levels[0].size() == 1 && levels[0][0] == SampleCell{};
}

// A run of pixels, each sampled and averaged as trace.comp packs it; returns the rays traced.
// One sample at the pixel's own position (--spp 1, the tutorial's ray) is that sample, as
// trace.comp's one dispatch writes it: nothing to place, sum or spread, and the run's loop is
// the tutorial's loop over x.
template <class Real, class TraceSample>
std::uint64_t traceRun(const TraceSample& traceSample, const PixelRun& run,
                       const SampleLevels& levels, float threshold) {
    if (oneSampleAtThePixel(levels)) {
        for (unsigned x = 0; x < run.count; ++x) {
            unsigned flags = 0;
            const glm::vec<3, Real> colour = traceSample(glm::vec2(run.first + glm::uvec2(x, 0u)), flags);
            packPixel(colour, flags, run, x);
        }
        return run.count;
    }
    std::uint64_t rays = 0;
    for (unsigned x = 0; x < run.count; ++x) {
        const SampleSum<Real> s = samplePixel<Real>(traceSample, run.first + glm::uvec2(x, 0u), levels, threshold);
        averagePixel(s, run, x);
        rays += s.samples;
    }
    return rays;
}

}  // namespace rt::cpu
