// Converts the scene as written (double) into the std430 buffers a method traces. Both
// backends consume the very same buffers, so they start from identical bits.
#pragma once

#include "accel/node_grid.h"
#include "accel/primary_cells.h"
#include "layout.h"
#include "scene/scene.h"

#include <cstddef>
#include <type_traits>
#include <vector>

namespace rt {

// The buffer structs of shaders/layout.h in float (Real = float) or double precision.
template <class Real>
struct GpuTypes {
    using Sphere = gpu::GpuSphere;
    using Material = gpu::GpuMaterial;
    using Light = gpu::GpuLight;
};
template <>
struct GpuTypes<double> {
    using Sphere = gpu::GpuSphereF64;
    using Material = gpu::GpuMaterialF64;
    using Light = gpu::GpuLightF64;
};

template <class Real>
struct SceneBuffersOf {
    int width = 0;
    int height = 0;
    std::vector<typename GpuTypes<Real>::Sphere> spheres;
    std::vector<typename GpuTypes<Real>::Material> materials;
    std::vector<typename GpuTypes<Real>::Light> lights;
    // Reference methods only: where the frame puts z = 0 in the scene's coordinates, and what
    // later bounces can add at most, per channel, per unit of reflection coefficient left
    // (infinite when some material reflects everything).
    double startPlane = 0;
    glm::vec3 remainingBound{0.0f};
    unsigned maxBounces = 0;
    // The BVH over `spheres` (which then hold the spheres in its leaf order), or nothing: every
    // sphere is tested (host/scene/acceleration.h).
    std::vector<gpu::GpuNode> nodes;
    NodeGrid nodeGrid;  // what the nodes' corners are steps of
    std::vector<NodeBox> nodeBoxes;  // the nodes decoded, for the CPU twin's walks
    // Primary rays' candidate lists over the image's cells (host/accel/primary_cells.h), or none
    // (cellColumns 0): primary rays then walk the tree too, or test every sphere.
    std::uint32_t cellColumns = 0, cellRows = 0;
    // After them in the same entries, shadow rays' lists over each light's cube of directions
    // (host/accel/light_cells.h), or none (lightCells 0): shadow rays then walk the tree. Their
    // table starts at lightTable; a shadow ray whose margin exceeds lightMargin walks the tree.
    std::uint32_t lightCells = 0, lightTable = 0;
    float lightMargin = 0;
    std::vector<gpu::GpuCellEntry> cells;
    // The cells whose primary rays may meet a sphere (host/accel/primary_cells.h): the others
    // are the background, which the GPU does not trace.
    PrimaryCover cover;
    float sceneExtent = 0;  // the diagonal of the scene's bounds and of the start rectangle
    // Robust, from primaryInDoubleFrom spheres on: the spheres again in double, in the order of
    // `spheres`, where primary rays' hits are found again (host/cpu/primary_hit.h).
    std::vector<gpu::GpuSphereF64> exactSpheres;
};

// Robust finds its primary hits again in double from this many spheres on, with or without a
// tree (the bytes must not depend on --accel). A scene of fewer has few doubts its primary rays'
// rounding raises, and a trace the work in double would cost a third more (the default scene's
// 3 spheres: docs/performance.md, section 9).
inline constexpr std::size_t primaryInDoubleFrom = 8;
inline bool keepsExactSpheres(std::size_t sphereCount) {
    return sphereCount >= primaryInDoubleFrom;
}

using SceneBuffers = SceneBuffersOf<float>;
using SceneBuffers64 = SceneBuffersOf<double>;

enum class Accel {
    automatic,  // a BVH and cells when the scene has enough spheres for them to pay
    none,       // test every sphere
    bvh,        // a BVH for every ray, primary rays too
    cells,      // a BVH, and candidate lists for primary rays (host/accel/primary_cells.h)
                // and for shadow rays (host/accel/light_cells.h)
};

inline const char* accelName(Accel accel) {
    switch (accel) {
    case Accel::none: return "none";
    case Accel::bvh: return "bvh";
    case Accel::cells: return "cells";
    case Accel::automatic: break;
    }
    return "auto";
}

// The tutorial's data: every value rounded once from the double it was written as to the
// float the tutorial stores, as its (float)atof() does.
SceneBuffers prepareSeed(const Scene& scene, Accel accel = Accel::automatic);

// The reference semantics' data in float or double. The scene is moved, in double, along z
// so that the start plane, just in front of every sphere that a primary ray can meet, is at
// z = 0: floats then hold small numbers however far the scene lies.
template <class Real>
SceneBuffersOf<Real> prepareReference(const Scene& scene, Accel accel = Accel::automatic);

// The z of the start plane, in the scene's coordinates: in front of the part of every sphere
// that lies within the image's rectangle (primary rays start there and go along +z).
double startPlane(const Scene& scene);

}  // namespace rt
