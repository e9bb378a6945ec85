// How many bounces a reference trace (shaders/reference.glsl's traceReference) can follow at
// most before settled() ends it, whatever the path: the host's bound on the kernel's loop
// iterations (host/vulkan/gpu_render_job.cpp) needs it to know what fits a device's loop budget.
#pragma once

#include "scene/prepare.h"

namespace rt {

// The reflection coefficient shrinks by the largest reflection (at most) a bounce. Once
// coef * remainingBound is below half a unit in the last place of 2^-9 in Real, adding it
// moves no colour at or above 2^-9 (it rounds back), and none below 2^-9 reaches a byte
// (2^-9 * 255 < 1): settled() holds. buffers.maxBounces where nothing shrinks (a perfect mirror).
template <class Real>
unsigned bouncesToSettle(const SceneBuffersOf<Real>& buffers);

}  // namespace rt
