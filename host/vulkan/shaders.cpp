#include "vulkan/shaders.h"

#include <cstdint>

#include "traceSeedSpv.spv.h"

namespace rt::vulkan {

std::span<const std::uint32_t> traceSpirv(Method method) {
    switch (method) {
    case Method::seed: return traceSeedSpv;
    }
    return {};
}

}  // namespace rt::vulkan
