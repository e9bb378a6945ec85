// Where a pixel's samples lie, how their spread is measured, and how they are summed: the
// twin of shaders/sampling.glsl and of trace.comp's addSample(), dispatch after dispatch.
// Built with -ffp-contract=off like the rest of host/cpu/, so every sample lands at the
// shader's float position and every sum rounds as the kernel's does.
#pragma once

#include "cpu/pixel.h"
#include "render/supersampling.h"

#include <algorithm>
#include <glm/common.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace rt::cpu {

inline glm::vec2 samplePosition(glm::uvec2 pixel, unsigned i, unsigned j, unsigned n) {
    const glm::vec2 offset =
        (glm::vec2(float(2u * i + 1u), float(2u * j + 1u)) - float(n)) / float(2u * n);
    return glm::vec2(pixel) + offset;
}

inline glm::vec2 samplePosition(glm::uvec2 pixel, const SampleCell& cell) {
    return samplePosition(pixel, cell.i, cell.j, cell.n);
}

template <class Real>
Real sampleStep(Real c) {
    const Real scaled = c * Real(255);
    return scaled > Real(0) ? std::min(scaled, Real(255)) : Real(0);
}

template <class Real>
glm::vec<3, Real> sampleSteps(glm::vec<3, Real> colour) {
    return {sampleStep(colour.r), sampleStep(colour.g), sampleStep(colour.b)};
}

// A pixel's samples so far, in the kernel's precision: shaders/layout.h's GpuSampleSum.
template <class Real>
struct SampleSum {
    using Vec3 = glm::vec<3, Real>;
    Vec3 sum{Real(0)}, low{Real(0)}, high{Real(0)};
    unsigned samples = 0;
    unsigned flags = 0;  // RT_FLAG_... of any sample

    void add(Vec3 colour, unsigned sampleFlags) {
        const Vec3 steps = sampleSteps(colour);
        if (samples == 0) {
            sum = colour;
            flags = sampleFlags;
            low = high = steps;
        } else {
            sum = sum + colour;
            flags |= sampleFlags;
            low = glm::min(low, steps);
            high = glm::max(high, steps);
        }
        ++samples;
    }
    bool agree(float threshold) const {
        const Vec3 spread = high - low;
        const Real t = Real(threshold);
        return spread.r <= t && spread.g <= t && spread.b <= t;
    }
    Rgb8 average() const { return toRgb8(sum / Real(samples)); }
};

// A pixel's samples level by level (host/render/supersampling.h) through one method's
// trace(position, flags): the sums trace.comp's dispatches make of them.
template <class Real, class Trace>
SampleSum<Real> samplePixel(const Trace& trace, glm::uvec2 pixel, const SampleLevels& levels,
                            float threshold) {
    SampleSum<Real> s;
    for (std::size_t level = 0; level < levels.size(); ++level) {
        if (level > 0 && level + 1 == levels.size() && s.agree(threshold)) break;
        for (const SampleCell& cell : levels[level]) {
            unsigned flags = 0;
            const glm::vec<3, Real> colour = trace(samplePosition(pixel, cell), flags);
            s.add(colour, flags);
        }
    }
    return s;
}

}  // namespace rt::cpu
