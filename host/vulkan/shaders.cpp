#include "vulkan/shaders.h"

#include <cstdint>

#include "traceDoubleListSpv.spv.h"
#include "traceDoubleSpv.spv.h"
#include "traceRobustSpv.spv.h"
#include "traceSeedSpv.spv.h"

namespace rt::vulkan {

std::span<const std::uint32_t> kernelSpirv(Kernel kernel) {
    switch (kernel) {
    case Kernel::seed: return traceSeedSpv;
    case Kernel::robust: return traceRobustSpv;
    case Kernel::float64: return traceDoubleSpv;
    case Kernel::float64List: return traceDoubleListSpv;
    }
    return {};
}

bool kernelNeedsFloat64(Kernel kernel) {
    return kernel == Kernel::float64 || kernel == Kernel::float64List;
}

}  // namespace rt::vulkan
