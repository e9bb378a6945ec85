// The twin of shaders/primary_hit.glsl: robust's primary rays, met in double.
#pragma once

#include "cpu/reference.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace rt::cpu {

// The nearest hit of the primary ray at `position`, found in double over the buffers' tree and
// cells and their exactSpheres, and where the float bounces go on from: its point and normal,
// rounded once to float, with their error bounds (double's own, and that one rounding). A
// primary ray is exact in float, so in double its hit is known to double's roundoff, where
// float's root error, which a glancing hit magnifies by r / halfChord, would set every later
// bounce's bounds. hit.sphere indexes `spheres` and `exactSpheres` alike; doubt as closestHit's.
void closestPrimaryHit(const SceneBuffers& scene, glm::vec2 position, bool doubtCounts,
                       bool untilUncertain, Reference<float>::HitR& hit, bool& doubt,
                       glm::vec3& point, glm::vec3& n, float& pointError, float& nError);

}  // namespace rt::cpu
