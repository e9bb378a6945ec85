// One pixel of each method on the CPU, with its flags counted: what the CPU backend runs for
// every pixel, and what the GPU backend runs for the pixels a device could not finish.
#pragma once

#include "cpu/pixel.h"
#include "cpu/reference.h"
#include "cpu/seed.h"
#include "method_report.h"

namespace rt::cpu {

inline Rgb8 seedPixel(const SceneBuffers& scene, glm::vec2 position) {
    return toRgb8(traceSeed(scene, position));
}

template <class Real>
Rgb8 referencePixel(const SceneBuffersOf<Real>& scene, glm::vec2 position, PixelCounts& counts) {
    unsigned flags = 0;
    const Rgb8 pixel = toRgb8(Reference<Real>::traceReference(scene, position, flags));
    counts.add(flags);
    return pixel;
}

// Float first; double again where float flagged the pixel as uncertain.
inline Rgb8 automaticPixel(const SceneBuffers& scene, const SceneBuffers64& scene64,
                           glm::vec2 position, PixelCounts& counts) {
    unsigned flags = 0;
    const Rgb8 pixel = toRgb8(Reference<float>::traceReference(scene, position, flags));
    if (!(flags & RT_FLAG_UNCERTAIN)) {
        counts.add(flags);
        return pixel;
    }
    unsigned flags64 = 0;
    const Rgb8 exact = toRgb8(Reference<double>::traceReference(scene64, position, flags64));
    counts.addRetraced(flags64);
    return exact;
}

}  // namespace rt::cpu
