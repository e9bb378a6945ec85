// Whether a scene gets a BVH, and the BVH itself: built over the prepared spheres, whose order
// it changes to its leaves' order. Each sphere's box is grown by what rounding can do to the
// method's hit test (a hit the exact sphere would not have, a root before the box), so a ray
// that skips a box skips nothing the brute-force loop would have found: images are the same
// bytes with and without it.
#pragma once

#include "render/variant.h"
#include "scene/prepare.h"

#include <cstddef>
#include <string>

namespace rt {

// Everything a ray can start at, pass through or end at: the spheres, the lights, the
// rectangle primary rays start from. A variant's boxGrowth() reads it.
struct SceneExtent {
    glm::dvec3 lo{0.0}, hi{0.0};
    double size = 0;       // the diagonal of the bounds
    double magnitude = 0;  // the largest |x| + |y| + |z| in them
};

// Below this many spheres testing them all is faster than walking a tree on lavapipe
// (measured by raytrace-bench --accel none|bvh, docs/performance.md).
inline constexpr std::size_t bvhCrossover = 8;

bool usesBvh(std::size_t sphereCount, Accel accel);

// Below this many spheres shadow rays walk the tree faster than their lights' lists (random
// scenes of 8 to 256 spheres, docs/performance.md, section 3): --accel auto builds the lists
// from here on, --accel cells for any tree.
inline constexpr std::size_t lightCellsCrossover = 32;

bool usesLightCells(std::size_t sphereCount, Accel accel);

// Sets buffers.sceneExtent and, when usesBvh(), buffers.nodes (reordering buffers.spheres),
// each sphere's box grown by `variant`'s boxGrowth(); the primary rays' cells unless --accel
// bvh, and the shadow rays' lists where usesLightCells().
template <class Real>
void accelerate(SceneBuffersOf<Real>& buffers, Variant variant, Accel accel);

// For --stats, which and why: "accel: bvh of 977 nodes over 512 spheres (auto: 8 spheres or
// more)", "accel: none, every ray tests all 3 spheres (auto: a BVH pays from 8 spheres on)".
template <class Real>
std::string describeAcceleration(const SceneBuffersOf<Real>& buffers, Accel asked);

}  // namespace rt
