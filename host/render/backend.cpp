#include "render/backend.h"

#include "cpu/cpu_backend.h"
#include "vulkan/gpu_backend.h"

#include "base/errors.h"

#include <string>

namespace rt {

Rows resolveRows(const Rows& rows, int height) {
    if (rows.count == 0 && rows.first == 0) return {0, height};
    if (rows.first < 0 || rows.count < 1 || rows.first > height - rows.count || rows.marginBelow < 0 ||
        rows.marginAbove < 0 || rows.marginBelow + rows.marginAbove >= rows.count)
        throw InputError("rows " + std::to_string(rows.first) + " + " + std::to_string(rows.count) +
                         " are not inside an image " + std::to_string(height) + " rows tall");
    return rows;
}

std::unique_ptr<Backend> makeBackend(const BackendOptions& options) {
    if (options.kind == BackendKind::cpu) return makeCpuBackend(options.threads);
    return makeGpuBackend(options);
}

}  // namespace rt
