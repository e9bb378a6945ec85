#include "vulkan/shaders.h"

#include <cstdint>

#include "traceDoubleSpv.spv.h"
#include "traceRobustSpv.spv.h"
#include "traceSeedSpv.spv.h"

namespace rt::vulkan {

std::span<const std::uint32_t> kernelSpirv(Kernel kernel) {
    switch (kernel) {
    case Kernel::seed: return traceSeedSpv;
    case Kernel::robust: return traceRobustSpv;
    case Kernel::float64: return traceDoubleSpv;
    }
    return {};
}

bool kernelNeedsFloat64(Kernel kernel) {
    return kernel == Kernel::float64;
}

}  // namespace rt::vulkan
