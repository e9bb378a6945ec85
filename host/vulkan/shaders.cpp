// The SPIR-V of host/render/variant.h's rows, compiled from shaders/trace.comp by
// glslangValidator at build time (rt_add_kernel in CMakeLists.txt), six a row (robust twelve: the
// same again finding primary hits in double, for its buffers with exactSpheres): one sample of a
// tile written straight to its pixels (RT_ONE_SAMPLE), one sample an invocation added to a sum,
// or all of an item's samples (RT_SAMPLE_LOOP); each with the tree's walks, or without them
// (RT_WITHOUT_TREE) for a scene that has no tree.
#include "render/variant.h"

#include <cstdint>

#include "traceDoubleLoopNoTreeSpv.spv.h"
#include "traceDoubleLoopSpv.spv.h"
#include "traceDoubleNoTreeSpv.spv.h"
#include "traceDoubleSingleNoTreeSpv.spv.h"
#include "traceDoubleSingleSpv.spv.h"
#include "traceDoubleSpv.spv.h"
#include "traceRobustExactLoopNoTreeSpv.spv.h"
#include "traceRobustExactLoopSpv.spv.h"
#include "traceRobustExactNoTreeSpv.spv.h"
#include "traceRobustExactSingleNoTreeSpv.spv.h"
#include "traceRobustExactSingleSpv.spv.h"
#include "traceRobustExactSpv.spv.h"
#include "traceRobustLoopNoTreeSpv.spv.h"
#include "traceRobustLoopSpv.spv.h"
#include "traceRobustNoTreeSpv.spv.h"
#include "traceRobustSingleNoTreeSpv.spv.h"
#include "traceRobustSingleSpv.spv.h"
#include "traceRobustSpv.spv.h"
#include "traceSeedLoopNoTreeSpv.spv.h"
#include "traceSeedLoopSpv.spv.h"
#include "traceSeedNoTreeSpv.spv.h"
#include "traceSeedSingleNoTreeSpv.spv.h"
#include "traceSeedSingleSpv.spv.h"
#include "traceSeedSpv.spv.h"

namespace rt {

namespace {

using Spirv = std::span<const std::uint32_t>;

// A row's six builds, with the tree's walks and without.
struct Builds {
    Spirv single, summed, loop;
    Spirv singleNoTree, summedNoTree, loopNoTree;
};

Spirv pick(KernelBuild build, const Builds& b) {
    switch (build.sampling) {
    case SampleKernel::single: return build.tree ? b.single : b.singleNoTree;
    case SampleKernel::loop: return build.tree ? b.loop : b.loopNoTree;
    case SampleKernel::summed: break;
    }
    return build.tree ? b.summed : b.summedNoTree;
}

}  // namespace

Spirv VariantRow<Variant::seed>::kernel(KernelBuild build) {
    return pick(build, {traceSeedSingleSpv, traceSeedSpv, traceSeedLoopSpv, traceSeedSingleNoTreeSpv,
                        traceSeedNoTreeSpv, traceSeedLoopNoTreeSpv});
}
Spirv VariantRow<Variant::robust>::kernel(KernelBuild build) {
    if (build.primaryInDouble)
        return pick(build, {traceRobustExactSingleSpv, traceRobustExactSpv, traceRobustExactLoopSpv,
                            traceRobustExactSingleNoTreeSpv, traceRobustExactNoTreeSpv,
                            traceRobustExactLoopNoTreeSpv});
    return pick(build, {traceRobustSingleSpv, traceRobustSpv, traceRobustLoopSpv,
                        traceRobustSingleNoTreeSpv, traceRobustNoTreeSpv, traceRobustLoopNoTreeSpv});
}
Spirv VariantRow<Variant::float64>::kernel(KernelBuild build) {
    return pick(build, {traceDoubleSingleSpv, traceDoubleSpv, traceDoubleLoopSpv,
                        traceDoubleSingleNoTreeSpv, traceDoubleNoTreeSpv, traceDoubleLoopNoTreeSpv});
}

}  // namespace rt
