// The CPU pixel functions of host/render/variant.h's rows: one pixel, all its samples
// (host/render/supersampling.h) through the variant's traceSample, summed as trace.comp sums
// them (host/cpu/trace.h). One row a kernel build of trace.comp; compiled here once, so each
// exists in one contraction mode.
#include "cpu/reference.h"
#include "cpu/seed.h"
#include "cpu/trace.h"
#include "render/variant.h"

namespace rt {

namespace {

template <class Real>
cpu::PixelResult resultOf(const cpu::SampleSum<Real>& s) {
    const cpu::PackedPixel average = cpu::averagePixel(s);
    return {average.rgb, average.flags, s.samples};
}

template <class Real>
cpu::PixelResult referencePixel(const SceneBuffersOf<Real>& buffers, glm::uvec2 pixel,
                                const SampleLevels& levels, const PixelPass& pass) {
    const auto traceSample = [&](glm::vec2 position, unsigned& flags) {
        return cpu::Reference<Real>::traceReference(buffers, position, pass.untilUncertain, flags);
    };
    return resultOf(cpu::samplePixel<Real>(traceSample, pixel, levels, pass.threshold));
}

}  // namespace

// Flattened: traceSample's call and the sample's packing inline, as the tutorial's loop is.
[[gnu::flatten]] cpu::PixelResult VariantRow<Variant::seed>::pixel(const SceneBuffers& buffers,
                                                                   glm::uvec2 pixel,
                                                                   const SampleLevels& levels,
                                                                   const PixelPass& pass) {
    const auto traceSample = [&](glm::vec2 position, unsigned& flags) {
        flags = 0;
        return cpu::traceSeed(buffers, position);
    };
    return resultOf(cpu::samplePixel<float>(traceSample, pixel, levels, pass.threshold));
}

cpu::PixelResult VariantRow<Variant::robust>::pixel(const SceneBuffers& buffers, glm::uvec2 pixel,
                                                    const SampleLevels& levels, const PixelPass& pass) {
    return referencePixel(buffers, pixel, levels, pass);
}

cpu::PixelResult VariantRow<Variant::float64>::pixel(const SceneBuffers64& buffers, glm::uvec2 pixel,
                                                     const SampleLevels& levels, const PixelPass& pass) {
    return referencePixel(buffers, pixel, levels, pass);
}

}  // namespace rt
