// Every ray the CPU twin traces: primary and reflected rays (a closest-hit query each) and
// shadow rays (an occlusion query each), so that a render's cost can be weighed by its rays, not
// only by its samples: adaptive sampling's extra samples fall on edges, whose rays bounce and
// cast shadows more than the image's average. One counter a thread (one add a ray, no cache line
// shared), read by parallelFor around its items. The kernel counts primary rays alone
// (trace.comp's countSamples); the GPU traces the very same rays (the same decisions, the same
// bytes), so the twin's count stands for both.
#pragma once

#include <cstdint>

namespace rt::cpu {

inline thread_local std::uint64_t raysTraced = 0;

inline void countRay() { ++raysTraced; }

}  // namespace rt::cpu
