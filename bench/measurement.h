// One row of raytrace-bench's results: a case, how long it took, what it traced and how far
// its image is from the references.
#pragma once

#include "image/compare.h"
#include "plan.h"

#include <cstdint>
#include <optional>
#include <string>

namespace rt::bench {

struct Measurement {
    BenchCase what;
    std::string device, driver;
    unsigned threads = 0;  // 0: not known
    int runs = 0;
    double medianMs = 0, minMs = 0, maxMs = 0;  // GPU timestamps or the CPU's steady clock
    double wallMedianMs = 0;                    // the whole render() call, readback included
    double setupMs = 0, pipelineMs = 0, firstDispatchMs = 0;  // one-off costs of peer, method
    std::uint64_t primaryRays = 0, refinedPixels = 0;
    std::uint64_t sphereTests = 0;  // where the peer counts them (tutorial)
    double loadAverage = 0;  // the host's 1-minute load when the case began: is it shared?
    std::optional<ImageError> numerical;  // against the reference method, same samples
    std::optional<ImageError> sampling;   // against the converged image
};

}  // namespace rt::bench
