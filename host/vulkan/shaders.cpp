// The SPIR-V of host/render/variant.h's rows, compiled from shaders/trace.comp by
// glslangValidator at build time (rt_add_kernel in CMakeLists.txt), two a row: one sample an
// invocation, and all of an item's samples (RT_SAMPLE_LOOP).
#include "render/variant.h"

#include <cstdint>

#include "traceDoubleLoopSpv.spv.h"
#include "traceDoubleSpv.spv.h"
#include "traceRobustLoopSpv.spv.h"
#include "traceRobustSpv.spv.h"
#include "traceSeedLoopSpv.spv.h"
#include "traceSeedSpv.spv.h"

namespace rt {

// sampleLoop: the kernel built with RT_SAMPLE_LOOP, which traces all of an item's samples.
std::span<const std::uint32_t> VariantRow<Variant::seed>::kernel(bool sampleLoop) {
    return sampleLoop ? std::span<const std::uint32_t>(traceSeedLoopSpv) : traceSeedSpv;
}
std::span<const std::uint32_t> VariantRow<Variant::robust>::kernel(bool sampleLoop) {
    return sampleLoop ? std::span<const std::uint32_t>(traceRobustLoopSpv) : traceRobustSpv;
}
std::span<const std::uint32_t> VariantRow<Variant::float64>::kernel(bool sampleLoop) {
    return sampleLoop ? std::span<const std::uint32_t>(traceDoubleLoopSpv) : traceDoubleSpv;
}

}  // namespace rt
