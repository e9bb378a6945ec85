// host/accel/node_grid.cpp: a tree's nodes in one texel each. Every decoded box holds its
// double box, as tightly as the grid allows, on scenes of every scale the stress suite has.
#include "accel/node_grid.h"

#include <gtest/gtest.h>

#include <limits>
#include <random>
#include <stdexcept>
#include <string>

namespace rt {
namespace {

struct Layout {
    std::string name;
    glm::dvec3 offset;  // added to every box: far from the origin, float's steps are coarse
    double floor;       // a sphere of this radius under the others (0: none), as huge-floor's
    int count;
};

std::vector<Box> boxesOf(const Layout& layout) {
    std::mt19937 random(17);
    const auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * (random() / 4294967296.0); };
    std::vector<Box> boxes;
    for (int i = 0; i < layout.count; ++i) {
        const glm::dvec3 c = layout.offset + glm::dvec3(uniform(0, 640), uniform(0, 480), uniform(-200, 200));
        const double r = uniform(0.5, 30);
        boxes.push_back({c - r, c + r});
    }
    if (layout.floor > 0) {
        const glm::dvec3 c = layout.offset + glm::dvec3(320, 240 + layout.floor + 10, 0);
        boxes.push_back({c - layout.floor, c + layout.floor});
    }
    return boxes;
}

float decoded(const NodeGrid& grid, int axis, std::uint32_t q) {
    glm::uvec3 steps(0u);
    steps[axis] = q;
    return gpu::nodeCorner(steps, grid.base, grid.step)[axis];
}

class NodeGridOf : public testing::TestWithParam<Layout> {};

TEST_P(NodeGridOf, EveryBoxHoldsItsSpheresAsTightlyAsItsGridAllows) {
    const Bvh bvh = buildBvh(boxesOf(GetParam()));
    ASSERT_FALSE(bvh.nodes.empty());
    const NodeGrid grid = nodeGridOver(bvh.nodes.front().bounds);
    const std::vector<gpu::GpuNode> nodes = gridNodes(bvh, grid);
    const std::vector<NodeBox> boxes = decodedNodes(nodes, grid);
    ASSERT_EQ(nodes.size(), bvh.nodes.size());
    ASSERT_EQ(boxes.size(), bvh.nodes.size());
    for (int axis = 0; axis < 3; ++axis) {
        // The grid's ends bracket the root's box.
        EXPECT_LE(double(decoded(grid, axis, 0)), bvh.nodes.front().bounds.lo[axis]);
        EXPECT_GE(double(decoded(grid, axis, RT_NODE_STEPS)), bvh.nodes.front().bounds.hi[axis]);
    }
    for (std::size_t i = 0; i < nodes.size(); ++i) {
        const BvhNode& n = bvh.nodes[i];
        const glm::uvec3 lo = gpu::nodeLoSteps(nodes[i]), hi = gpu::nodeHiSteps(nodes[i]);
        for (int axis = 0; axis < 3; ++axis) {
            // Outward: the decoded box holds the double one...
            EXPECT_LE(double(decoded(grid, axis, lo[axis])), n.bounds.lo[axis]) << "node " << i;
            EXPECT_GE(double(decoded(grid, axis, hi[axis])), n.bounds.hi[axis]) << "node " << i;
            // ... and no step nearer it would.
            if (lo[axis] < RT_NODE_STEPS) {
                EXPECT_GT(double(decoded(grid, axis, lo[axis] + 1)), n.bounds.lo[axis]) << "node " << i;
            }
            if (hi[axis] > 0) {
                EXPECT_LT(double(decoded(grid, axis, hi[axis] - 1)), n.bounds.hi[axis]) << "node " << i;
            }
        }
        // The CPU twin's decoded copy holds the very floats the kernel decodes.
        EXPECT_EQ(boxes[i].lo, gpu::nodeCorner(lo, grid.base, grid.step));
        EXPECT_EQ(boxes[i].hi, gpu::nodeCorner(hi, grid.base, grid.step));
        // A leaf names its spheres; an inner node the node after its subtree.
        const std::uint32_t link =
            n.count == 0 ? n.skip : RT_NODE_LEAF | gpu::packLeaf(n.first, n.count);
        EXPECT_EQ(nodes[i].link, link) << "node " << i;
        EXPECT_EQ(boxes[i].link, link) << "node " << i;
    }
}

INSTANTIATE_TEST_SUITE_P(
    Scenes, NodeGridOf,
    testing::Values(Layout{"bench", glm::dvec3(0), 0, 512}, Layout{"one", glm::dvec3(0), 0, 1},
                    Layout{"far1e6", glm::dvec3(1e6, -1e6, 1e6), 0, 64},
                    Layout{"hugefloor1e7", glm::dvec3(0), 1e7, 64},
                    Layout{"far1e7floor", glm::dvec3(-1e7, 0, 3e7), 1e7, 64}),
    [](const testing::TestParamInfo<Layout>& info) { return info.param.name; });

TEST(NodeGrid, ALeafBeyondWhatANodeCanNameIsRefused) {
    // A leaf's packLeaf(first, count) must stay below RT_NODE_LEAF, the bit that marks it.
    Bvh bvh;
    bvh.nodes.push_back({.bounds = {glm::dvec3(0), glm::dvec3(1)}, .skip = 1, .first = 1u << 27, .count = 1});
    const NodeGrid grid = nodeGridOver(bvh.nodes.front().bounds);
    EXPECT_THROW(gridNodes(bvh, grid), std::length_error);
    bvh.nodes.front().first = (1u << 27) - 1;
    EXPECT_EQ(gridNodes(bvh, grid).front().link, RT_NODE_LEAF | gpu::packLeaf((1u << 27) - 1, 1));
}

TEST(NodeGrid, ARootBeyondFloatsRangeIsRefused) {
    // Float's largest finite value holds; a corner that rounds outward to infinity does not
    // (the grid's base or step would be infinite, and decode as NaN).
    const double largest = std::numeric_limits<float>::max();
    const Box finite{glm::dvec3(-largest), glm::dvec3(largest)};
    EXPECT_TRUE(gridCanHold(finite));
    const NodeGrid grid = nodeGridOver(finite);
    EXPECT_GE(decoded(grid, 0, RT_NODE_STEPS), largest);
    EXPECT_LE(decoded(grid, 0, 0), -largest);
    for (int axis = 0; axis < 3; ++axis)
        for (const double beyond : {-1e39, 1e39}) {
            Box box = finite;
            (beyond < 0 ? box.lo : box.hi)[axis] = beyond;
            EXPECT_FALSE(gridCanHold(box)) << "axis " << axis << ", " << beyond;
            EXPECT_THROW(nodeGridOver(box), std::domain_error);
        }
}

}  // namespace
}  // namespace rt
