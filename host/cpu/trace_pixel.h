// One pixel of each variant on the CPU, all its samples (host/render/supersampling.h) summed as
// the kernel sums them: the rows of host/render/variant.h point here, and
// host/render/plan_pixel.h follows a method's plan over them, for every pixel of the CPU
// backend and for the pixels the GPU backend leaves to the CPU.
#pragma once

#include "cpu/pixel.h"
#include "cpu/pixel_result.h"
#include "cpu/reference.h"
#include "cpu/sampling.h"
#include "cpu/seed.h"

#include <cstdint>

namespace rt::cpu {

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

}  // namespace rt::cpu
