// One row of raytrace-bench's results: a case, how long it took, what it traced and how far
// its image is from the references.
#pragma once

#include "image/compare.h"
#include "image/image.h"
#include "plan.h"

#include <cstdint>
#include <optional>
#include <string>

namespace rt::bench {

// What one render of a peer gave: its image and the figures the bench keeps of it.
struct RenderRecord {
    Image image;
    double traceMs = 0;     // the tracing alone: GPU timestamps or the CPU's steady clock
    double wallMs = 0;      // the whole render, readback and buildMs included
    double buildMs = 0;     // an acceleration structure built within the render (embree's)
    double pipelineMs = 0;  // kernel preparation, once per method and backend
    std::uint64_t primaryRays = 0, refinedPixels = 0;
    std::uint64_t retracedPixels = 0;  // pixels float was unsure of, traced again in double (auto)
    std::uint64_t sphereTests = 0;  // ray-sphere tests, where the peer counts them (tutorial)
    std::uint64_t raysTraced = 0;   // primary, reflected and shadow rays, where counted (cpu)
};

struct Measurement {
    BenchCase what;
    std::string device, driver;
    unsigned threads = 0;  // 0: not known
    int runs = 0;
    double medianMs = 0, minMs = 0, maxMs = 0;  // GPU timestamps or the CPU's steady clock
    double wallMedianMs = 0;                    // the whole render() call, readback included
    double buildMedianMs = 0;  // the peer's own BVH build within each render, apart from the trace
    double setupMs = 0, pipelineMs = 0, firstDispatchMs = 0;  // one-off costs of peer, method
    std::uint64_t primaryRays = 0, refinedPixels = 0;
    std::uint64_t retracedPixels = 0;  // auto: pixels traced again in double
    std::uint64_t sphereTests = 0;  // where the peer counts them (tutorial)
    std::uint64_t raysTraced = 0;   // every ray, where the peer counts them (cpu)
    // The case's time over its BenchCase::versus peer's, render by render in turn: their median.
    double versusRatio = 0;
    double loadAverage = 0;  // the host's 1-minute load when the case began: is it shared?
    std::optional<ImageError> numerical;  // against the reference method, same samples
    std::optional<ImageError> sampling;   // against the converged image
};

}  // namespace rt::bench
