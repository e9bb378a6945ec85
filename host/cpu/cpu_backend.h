// The CPU backend: the kernels of host/cpu/ run over the image on every core.
#pragma once

#include "render/backend.h"

namespace rt {

std::unique_ptr<Backend> makeCpuBackend(unsigned threads);

// `threads`, or every core for 0.
unsigned threadsOrEveryCore(unsigned threads);

// The CPU backend's render of a job's rows, on `threads` threads (0: every core): also what the
// GPU backend does with a whole job its device cannot run (host/vulkan/gpu_render_job.cpp).
void renderRowsOnCpu(RenderJob& job, unsigned threads);

}  // namespace rt
