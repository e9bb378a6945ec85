// The CPU pixel functions of host/render/variant.h's rows: a run of pixels, each with all its
// samples (host/render/supersampling.h) through the variant's traceSample, summed as trace.comp
// sums them (host/cpu/trace.h). One row a kernel build of trace.comp; compiled here once, so
// each exists in one contraction mode.
#include "cpu/covered_run.h"
#include "cpu/reference.h"
#include "cpu/seed.h"
#include "cpu/trace.h"
#include "render/variant.h"

namespace rt {

namespace {

template <class Real>
std::uint64_t referenceRun(const SceneBuffersOf<Real>& buffers, const cpu::PixelRun& run,
                           const SampleLevels& levels, const PixelPass& pass) {
    const auto traceSample = [&](glm::vec2 position, unsigned& flags) {
        return cpu::Reference<Real>::traceReference(buffers, position, pass.untilUncertain, flags);
    };
    return cpu::coveredRun(buffers.cover, run, levels, pass.threshold, [&](const cpu::PixelRun& stretch) {
        return cpu::traceRun<Real>(traceSample, stretch, levels, pass.threshold);
    });
}

}  // namespace

// Flattened: traceSample's call and the sample's packing inline in the run's loop, as the
// tutorial's loop over x is.
[[gnu::flatten]] std::uint64_t VariantRow<Variant::seed>::traceRun(const SceneBuffers& buffers,
                                                                   const cpu::PixelRun& run,
                                                                   const SampleLevels& levels,
                                                                   const PixelPass& pass) {
    const auto traceSample = [&](glm::vec2 position, unsigned& flags) {
        flags = 0;
        return cpu::traceSeed(buffers, position);
    };
    return cpu::coveredRun(buffers.cover, run, levels, pass.threshold, [&](const cpu::PixelRun& stretch) {
        return cpu::traceRun<float>(traceSample, stretch, levels, pass.threshold);
    });
}

std::uint64_t VariantRow<Variant::robust>::traceRun(const SceneBuffers& buffers,
                                                    const cpu::PixelRun& run,
                                                    const SampleLevels& levels,
                                                    const PixelPass& pass) {
    return referenceRun(buffers, run, levels, pass);
}

std::uint64_t VariantRow<Variant::float64>::traceRun(const SceneBuffers64& buffers,
                                                     const cpu::PixelRun& run,
                                                     const SampleLevels& levels,
                                                     const PixelPass& pass) {
    return referenceRun(buffers, run, levels, pass);
}

}  // namespace rt
