// The twin of shaders/primary_hit.glsl: robust's primary rays, their hit again in double.
#pragma once

#include "cpu/reference.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace rt::cpu {

// The hit of the primary ray at `position` on the sphere float's closestHit found (hit.sphere,
// an index of the buffers' spheres and exactSpheres alike), in double, and where the float
// bounces go on from: its point and normal rounded once to float, with their error bounds
// (double's own, and that one rounding). A primary ray is exact in float, so its hit in double
// is known to double's roundoff, where float's root error, which a glancing hit magnifies by
// r / halfChord, would set every later bounce's bounds. False where double's line misses that
// sphere (float's hit was a graze its margin missed): the caller doubts it.
bool exactPrimarySurface(const SceneBuffers& scene, glm::vec2 position,
                         const Reference<float>::HitR& hit, glm::vec3& point, glm::vec3& n,
                         float& pointError, float& nError);

}  // namespace rt::cpu
