#include "backend.h"

#include "cpu/cpu_backend.h"
#include "vulkan/gpu_backend.h"

namespace rt {

std::unique_ptr<Backend> makeBackend(const BackendOptions& options) {
    if (options.kind == BackendKind::cpu) return makeCpuBackend(options.threads);
    return makeGpuBackend(options);
}

}  // namespace rt
