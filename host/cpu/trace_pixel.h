// One pixel of each method on the CPU, all its samples (host/render/supersampling.h) summed as the
// kernel sums them: what the CPU backend runs for every pixel, and what the GPU backend runs
// for the pixels a device could not finish (RT_FLAG_LOOP_LIMIT) or auto's double pixels on
// lavapipe.
#pragma once

#include "cpu/pixel.h"
#include "cpu/reference.h"
#include "cpu/sampling.h"
#include "cpu/seed.h"
#include "render/method_report.h"

#include <cstdint>

namespace rt::cpu {

// What one pixel came to: its bytes, its final flags, and the rays it took.
struct PixelResult {
    Rgb8 rgb;
    std::uint8_t flags = 0;
    unsigned rays = 0;
};

template <class Real>
PixelResult resultOf(const SampleSum<Real>& s) {
    return {s.average(), std::uint8_t(s.flags), s.samples};
}

inline PixelResult seedPixel(const SceneBuffers& scene, glm::uvec2 pixel,
                             const SampleLevels& levels, float threshold) {
    const auto trace = [&](glm::vec2 position, unsigned& flags) {
        flags = 0;
        return traceSeed(scene, position);
    };
    return resultOf(samplePixel<float>(trace, pixel, levels, threshold));
}

template <class Real>
PixelResult referencePixel(const SceneBuffersOf<Real>& scene, glm::uvec2 pixel,
                           const SampleLevels& levels, float threshold) {
    const auto trace = [&](glm::vec2 position, unsigned& flags) {
        return Reference<Real>::traceReference(scene, position, flags);
    };
    return resultOf(samplePixel<Real>(trace, pixel, levels, threshold));
}

// auto's second pass: the pixel again in double, marked as traced so.
inline PixelResult doublePixel(const SceneBuffers64& scene64, glm::uvec2 pixel,
                               const SampleLevels& levels, float threshold) {
    PixelResult exact = referencePixel(scene64, pixel, levels, threshold);
    exact.flags |= RT_FLAG_UNCERTAIN | flagTracedInDouble;
    return exact;
}

// Float first; a pixel any of whose samples float flags as uncertain again in double.
inline PixelResult automaticPixel(const SceneBuffers& scene, const SceneBuffers64& scene64,
                                  glm::uvec2 pixel, const SampleLevels& levels, float threshold) {
    const PixelResult fast = referencePixel(scene, pixel, levels, threshold);
    if (!(fast.flags & RT_FLAG_UNCERTAIN)) return fast;
    PixelResult exact = doublePixel(scene64, pixel, levels, threshold);
    exact.rays += fast.rays;
    return exact;
}

}  // namespace rt::cpu
