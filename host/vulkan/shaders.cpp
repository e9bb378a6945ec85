// The SPIR-V of host/render/variant.h's rows, compiled from shaders/trace.comp by
// glslangValidator at build time (rt_add_kernel in CMakeLists.txt).
#include "render/variant.h"

#include <cstdint>

#include "traceDoubleSpv.spv.h"
#include "traceRobustSpv.spv.h"
#include "traceSeedSpv.spv.h"

namespace rt {

std::span<const std::uint32_t> VariantRow<Variant::seed>::kernel() { return traceSeedSpv; }
std::span<const std::uint32_t> VariantRow<Variant::robust>::kernel() { return traceRobustSpv; }
std::span<const std::uint32_t> VariantRow<Variant::float64>::kernel() { return traceDoubleSpv; }

}  // namespace rt
