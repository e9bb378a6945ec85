// The CPU backend: the kernels of host/cpu/ run over the image on every core.
#pragma once

#include "render/backend.h"

namespace rt {

std::unique_ptr<Backend> makeCpuBackend(unsigned threads);

}  // namespace rt
