#include "accel/node_grid.h"

#include "accel/float_bounds.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace rt {

namespace {

// Where step `q` of an axis lies, as both kernels decode it.
float cornerAt(const NodeGrid& grid, int axis, std::uint32_t q) {
    glm::uvec3 steps(0u);
    steps[axis] = q;
    return gpu::nodeCorner(steps, grid.base, grid.step)[axis];
}

// The last step at or below `v`; step 0, the base, is below every corner of the tree.
std::uint32_t stepBelow(const NodeGrid& grid, int axis, double v) {
    const double guess = grid.step[axis] > 0 ? (v - grid.base[axis]) / grid.step[axis] : 0;
    auto q = std::uint32_t(std::clamp(std::floor(guess), 0.0, double(RT_NODE_STEPS)));
    while (q > 0 && double(cornerAt(grid, axis, q)) > v) --q;
    while (q < RT_NODE_STEPS && double(cornerAt(grid, axis, q + 1)) <= v) ++q;
    return q;
}

// The first step at or above `v`; step RT_NODE_STEPS is above every corner of the tree.
std::uint32_t stepAbove(const NodeGrid& grid, int axis, double v) {
    const double guess = grid.step[axis] > 0 ? (v - grid.base[axis]) / grid.step[axis] : 0;
    auto q = std::uint32_t(std::clamp(std::ceil(guess), 0.0, double(RT_NODE_STEPS)));
    while (q < RT_NODE_STEPS && double(cornerAt(grid, axis, q)) < v) ++q;
    while (q > 0 && double(cornerAt(grid, axis, q - 1)) >= v) --q;
    return q;
}

}  // namespace

bool gridCanHold(const Box& root) {
    for (int axis = 0; axis < 3; ++axis)
        if (!std::isfinite(floatBelow(root.lo[axis])) || !std::isfinite(floatAbove(root.hi[axis])))
            return false;
    return true;
}

NodeGrid nodeGridOver(const Box& root) {
    if (!gridCanHold(root)) throw std::domain_error("a BVH's root box reaches beyond float's range");
    NodeGrid grid;
    for (int axis = 0; axis < 3; ++axis) {
        grid.base[axis] = floatBelow(root.lo[axis]);
        grid.step[axis] = floatAbove((root.hi[axis] - double(grid.base[axis])) / RT_NODE_STEPS);
        while (double(cornerAt(grid, axis, RT_NODE_STEPS)) < root.hi[axis])
            grid.step[axis] = std::nextafter(grid.step[axis], std::numeric_limits<float>::infinity());
    }
    return grid;
}

std::vector<gpu::GpuNode> gridNodes(const Bvh& bvh, const NodeGrid& grid) {
    std::vector<gpu::GpuNode> nodes;
    nodes.reserve(bvh.nodes.size());
    for (std::size_t i = 0; i < bvh.nodes.size(); ++i) {
        const BvhNode& n = bvh.nodes[i];
        glm::uvec3 lo, hi;
        for (int axis = 0; axis < 3; ++axis) {
            lo[axis] = stepBelow(grid, axis, n.bounds.lo[axis]);
            hi[axis] = stepAbove(grid, axis, n.bounds.hi[axis]);
        }
        const std::uint32_t leaf = n.count == 0 ? 0 : gpu::packLeaf(n.first, n.count);
        // A leaf is followed by the next node, which the walk takes without a link.
        if (n.count != 0 && n.skip != i + 1) throw std::logic_error("a BVH leaf's skip is not the next node");
        if (leaf >= RT_NODE_LEAF)
            throw std::length_error("a BVH leaf's first sphere " + std::to_string(n.first) +
                                    " is beyond what a node can name");
        nodes.push_back({
            .loXY = lo.x | (lo.y << 16),
            .loZHiX = lo.z | (hi.x << 16),
            .hiYZ = hi.y | (hi.z << 16),
            .link = n.count == 0 ? n.skip : RT_NODE_LEAF | leaf,
        });
    }
    return nodes;
}

std::vector<NodeBox> decodedNodes(const std::vector<gpu::GpuNode>& nodes, const NodeGrid& grid) {
    std::vector<NodeBox> boxes;
    boxes.reserve(nodes.size());
    for (const gpu::GpuNode& n : nodes)
        boxes.push_back({.lo = gpu::nodeCorner(gpu::nodeLoSteps(n), grid.base, grid.step),
                         .link = n.link,
                         .hi = gpu::nodeCorner(gpu::nodeHiSteps(n), grid.base, grid.step)});
    return boxes;
}

}  // namespace rt
