// The SPIR-V of host/render/variant.h's rows, compiled from shaders/trace.comp by
// glslangValidator at build time (rt_add_kernel in CMakeLists.txt), four a row: one sample an
// invocation, or all of an item's samples (RT_SAMPLE_LOOP); each with the tree's walks, or
// without them (RT_WITHOUT_TREE) for a scene that has no tree.
#include "render/variant.h"

#include <cstdint>

#include "traceDoubleLoopNoTreeSpv.spv.h"
#include "traceDoubleLoopSpv.spv.h"
#include "traceDoubleNoTreeSpv.spv.h"
#include "traceDoubleSpv.spv.h"
#include "traceRobustLoopNoTreeSpv.spv.h"
#include "traceRobustLoopSpv.spv.h"
#include "traceRobustNoTreeSpv.spv.h"
#include "traceRobustSpv.spv.h"
#include "traceSeedLoopNoTreeSpv.spv.h"
#include "traceSeedLoopSpv.spv.h"
#include "traceSeedNoTreeSpv.spv.h"
#include "traceSeedSpv.spv.h"

namespace rt {

namespace {

using Spirv = std::span<const std::uint32_t>;

Spirv pick(KernelBuild build, Spirv one, Spirv loop, Spirv oneNoTree, Spirv loopNoTree) {
    if (build.tree) return build.sampleLoop ? loop : one;
    return build.sampleLoop ? loopNoTree : oneNoTree;
}

}  // namespace

Spirv VariantRow<Variant::seed>::kernel(KernelBuild build) {
    return pick(build, traceSeedSpv, traceSeedLoopSpv, traceSeedNoTreeSpv, traceSeedLoopNoTreeSpv);
}
Spirv VariantRow<Variant::robust>::kernel(KernelBuild build) {
    return pick(build, traceRobustSpv, traceRobustLoopSpv, traceRobustNoTreeSpv,
                traceRobustLoopNoTreeSpv);
}
Spirv VariantRow<Variant::float64>::kernel(KernelBuild build) {
    return pick(build, traceDoubleSpv, traceDoubleLoopSpv, traceDoubleNoTreeSpv,
                traceDoubleLoopNoTreeSpv);
}

}  // namespace rt
