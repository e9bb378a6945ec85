#include "scene/acceleration.h"

#include "accel/bvh.h"
#include "accel/float_bounds.h"
#include "accel/light_cells.h"
#include "accel/node_grid.h"
#include "accel/primary_cells.h"
#include "layout.h"

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace rt {

namespace {

constexpr double floatRoundoff = 0x1p-24;
constexpr double doubleRoundoff = 0x1p-53;

// The extent of everything in the scene; primary rays start at z = startZ.
template <class Real>
SceneExtent extentOf(const SceneBuffersOf<Real>& buffers, double startZ) {
    Box b{glm::dvec3(-0.5, -0.5, startZ), glm::dvec3(buffers.width - 0.5, buffers.height - 0.5, startZ)};
    for (const auto& s : buffers.spheres) {
        b.lo = glm::min(b.lo, glm::dvec3(s.center) - double(s.radius));
        b.hi = glm::max(b.hi, glm::dvec3(s.center) + double(s.radius));
    }
    for (const auto& l : buffers.lights) {
        b.lo = glm::min(b.lo, glm::dvec3(l.position));
        b.hi = glm::max(b.hi, glm::dvec3(l.position));
    }
    const glm::dvec3 corner = glm::max(glm::abs(b.lo), glm::abs(b.hi));
    return {b.lo, b.hi, glm::length(b.hi - b.lo), corner.x + corner.y + corner.z};
}

// The float slab test's own rounding, which every variant's boxes allow for.
double slabSlack(const SceneExtent& e) { return 16 * floatRoundoff * (e.magnitude + e.size); }

// The reference kernels' own grazing margin for a ray that has no error yet (its error's
// growth is added per ray, shaders/reference.glsl's rayGrowth), in units of roundoff u.
double referenceGrowth(double u, double radius, const SceneExtent& e) {
    return RT_ERROR_MARGIN * u * (6 * e.magnitude + 3 * radius) + slabSlack(e);
}

// How far beyond its box a primary ray's box test can meet a sphere, in the plane: the margin
// the reference kernels grow a primary ray's boxes by (shaders/reference.glsl's rayGrowth: 16 u
// (|x| + |y| + the scene's extent), with no error of its own yet), seed's none; and a pixel
// more, for the rounding of a sample position's cell in the kernel.
template <class Real>
double primaryPad(Variant variant, const SceneBuffersOf<Real>& buffers) {
    if (variant == Variant::seed) return 1;
    const double u = variant == Variant::float64 ? doubleRoundoff : floatRoundoff;
    const double reach = double(buffers.width) + double(buffers.height) + double(buffers.sceneExtent);
    return 1 + 1.01 * RT_ERROR_MARGIN * 16 * u * reach;
}

// The widest margin of a shadow ray that may walk the lights' lists: 2^10 roundoffs of the
// scene's extent, above what a ray with a small error of its own is grown by (shaders/
// reference.glsl's rayGrowth: 16 u (|origin| + extent) and its origin's error). A shadow ray's
// float segment runs within 3 margins (the box's margin and the segment's ends beyond the point
// and the light) plus its direction's rounding of the exact one from the light, which the pad
// (four of these margins) holds.
double lightMarginOf(const SceneExtent& e) { return 0x1p-14 * (e.magnitude + e.size); }

}  // namespace

bool usesBvh(std::size_t sphereCount, Accel accel) {
    switch (accel) {
    case Accel::none: return false;
    case Accel::bvh:
    case Accel::cells: return sphereCount > 0;
    case Accel::automatic: return sphereCount >= bvhCrossover;
    }
    return false;
}

bool usesLightCells(std::size_t sphereCount, Accel accel) {
    if (!usesBvh(sphereCount, accel) || accel == Accel::bvh) return false;
    return accel == Accel::cells || sphereCount >= lightCellsCrossover;
}

// How far beyond the exact sphere a hit test in each variant's arithmetic can find a hit, or
// how much before its box a root can lie; plus the float slab test's own rounding.
double VariantRow<Variant::seed>::boxGrowth(double radius, const SceneExtent& e) {
    // The naive discriminant B*B - |f|^2 + r^2 is off by up to ~16 u D^2 (D: the largest
    // distance in the scene): a ray 8 u D^2 / r beyond the sphere may still hit it, and a
    // root moves by up to sqrt(16 u) D where the discriminant is near 0.
    return 8 * floatRoundoff * e.size * e.size / radius + 4 * std::sqrt(floatRoundoff) * e.size +
           slabSlack(e);
}

double VariantRow<Variant::robust>::boxGrowth(double radius, const SceneExtent& e) {
    return referenceGrowth(floatRoundoff, radius, e);
}

double VariantRow<Variant::float64>::boxGrowth(double radius, const SceneExtent& e) {
    return referenceGrowth(doubleRoundoff, radius, e);
}

static_assert(bvhMaxLeafSize <= 15, "a leaf's count has 4 bits: shaders/layout.h's packLeaf");

template <class Real>
void accelerate(SceneBuffersOf<Real>& buffers, Variant variant, Accel accel) {
    // Seed's primary rays start at the tutorial's z; the reference frame puts them at 0.
    const double startZ = variant == Variant::seed ? double(RT_SEED_START_Z) : 0.0;
    const SceneExtent extent = extentOf(buffers, startZ);
    const auto growth = visitVariant(variant, [](auto row) { return &decltype(row)::boxGrowth; });
    buffers.sceneExtent = floatAbove(extent.size);
    buffers.nodes.clear();
    buffers.nodeGrid = {};
    buffers.nodeBoxes.clear();
    buffers.cellColumns = buffers.cellRows = 0;
    buffers.lightCells = buffers.lightTable = 0;
    buffers.lightMargin = 0;
    buffers.cells.clear();
    std::vector<Box> boxes;
    for (const auto& s : buffers.spheres) {
        const double reach = double(s.radius) + growth(double(s.radius), extent);
        boxes.push_back({glm::dvec3(s.center) - reach, glm::dvec3(s.center) + reach});
    }
    // The background's cells, whatever the acceleration: the same boxes and pad as the cells'
    // lists. A reference trace of no bounces is no background (its flag says the cap).
    buffers.cover = variant == Variant::seed || buffers.maxBounces > 0
                        ? primaryCover(boxes, buffers.width, buffers.height, primaryPad(variant, buffers))
                        : PrimaryCover{};
    if (!usesBvh(buffers.spheres.size(), accel)) return;

    const Bvh bvh = buildBvh(boxes);
    // A root beyond float's range (a scene 1e19 across, where seed's growth squares the extent)
    // is more than the nodes' grid can hold, and its boxes would cull nothing: such a scene
    // traces every sphere without a tree, as its walk would have to.
    if (!gridCanHold(bvh.nodes.front().bounds)) return;
    auto spheres = buffers.spheres;
    for (std::size_t i = 0; i < bvh.order.size(); ++i) buffers.spheres[i] = spheres[bvh.order[i]];
    if (accel != Accel::bvh) {
        std::vector<Box> ordered;
        for (const std::uint32_t k : bvh.order) ordered.push_back(boxes[k]);
        PrimaryCells cells = buildPrimaryCells(ordered, buffers.width, buffers.height,
                                               primaryPad(variant, buffers));
        buffers.cellColumns = cells.columns;
        buffers.cellRows = cells.rows;
        buffers.cells = std::move(cells.entries);
        if (usesLightCells(ordered.size(), accel)) {
            std::vector<glm::dvec3> lights;
            for (const auto& l : buffers.lights) lights.push_back(glm::dvec3(l.position));
            const double margin = floatBelow(lightMarginOf(extent));
            LightCells shadows;  // fewer cells a face where many lights' lists would be too many
            for (std::uint32_t across = lightCellsAcross(ordered.size());
                 across >= 8 && shadows.across == 0; across /= 2)
                shadows = buildLightCells(ordered, lights, 4 * margin, across,
                                          buffers.cells.size(), maxCellEntries);
            if (shadows.across != 0) {
                buffers.lightCells = shadows.across;
                buffers.lightTable = std::uint32_t(buffers.cells.size());
                buffers.lightMargin = float(margin);
                buffers.cells.insert(buffers.cells.end(), shadows.entries.begin(),
                                     shadows.entries.end());
            }
        }
    }
    buffers.nodeGrid = nodeGridOver(bvh.nodes.front().bounds);
    buffers.nodes = gridNodes(bvh, buffers.nodeGrid);
    buffers.nodeBoxes = decodedNodes(buffers.nodes, buffers.nodeGrid);
}

template <class Real>
std::string describeAcceleration(const SceneBuffersOf<Real>& buffers, Accel asked) {
    const std::string crossover = std::to_string(bvhCrossover);
    const bool unbounded = buffers.nodes.empty() && usesBvh(buffers.spheres.size(), asked);
    const std::string why = unbounded ? " (its boxes reach beyond float's range: a box there culls nothing)"
                            : asked != Accel::automatic ? std::string(" (--accel ") + accelName(asked) + ")"
                            : buffers.nodes.empty()  ? " (auto: a BVH pays from " + crossover + " spheres on)"
                                                     : " (auto: " + crossover + " spheres or more)";
    if (buffers.nodes.empty())
        return "accel: none, every ray tests all " + std::to_string(buffers.spheres.size()) +
               " spheres" + why;
    const std::size_t primaryEnd = buffers.lightCells == 0 ? buffers.cells.size() : buffers.lightTable;
    const std::size_t table = std::size_t(buffers.cellColumns) * buffers.cellRows + 1;
    std::string cells =
        buffers.cellColumns == 0
            ? ""
            : "; primary rays by lists over " + std::to_string(buffers.cellColumns) + " x " +
                  std::to_string(buffers.cellRows) + " cells, " +
                  std::to_string(primaryEnd - table) + " entries";
    if (buffers.lightCells != 0) {
        const std::size_t across = buffers.lightCells;
        const std::size_t lightTable = buffers.lights.size() * 6 * across * across + 1;
        cells += "; shadow rays by lists over " + std::to_string(buffers.lights.size()) +
                 " x 6 x " + std::to_string(across) + " x " + std::to_string(across) + " cells, " +
                 std::to_string(buffers.cells.size() - primaryEnd - lightTable) + " entries";
    }
    return "accel: bvh of " + std::to_string(buffers.nodes.size()) + " nodes over " +
           std::to_string(buffers.spheres.size()) + " spheres" + why + cells;
}

template std::string describeAcceleration<float>(const SceneBuffersOf<float>&, Accel);
template std::string describeAcceleration<double>(const SceneBuffersOf<double>&, Accel);
template void accelerate<float>(SceneBuffersOf<float>&, Variant, Accel);
template void accelerate<double>(SceneBuffersOf<double>&, Variant, Accel);

}  // namespace rt
