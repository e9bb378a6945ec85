// host/accel/bvh.cpp: the tree's invariants on random boxes, coincident ones included.
#include "accel/bvh.h"

#include <gtest/gtest.h>

#include <random>

namespace rt {
namespace {

std::vector<Box> randomBoxes(std::uint32_t seed, int count, int coincident) {
    std::mt19937 random(seed);
    const auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * (random() / 4294967296.0); };
    std::vector<Box> boxes;
    for (int i = 0; i < count; ++i) {
        const glm::dvec3 c(uniform(0, 640), uniform(0, 480), uniform(-200, 200));
        const double r = uniform(1, 30);
        boxes.push_back({c - r, c + r});
    }
    for (int i = 0; i < coincident; ++i) boxes.push_back(boxes.front());  // the tie rule's case
    return boxes;
}

bool contains(const Box& outer, const Box& inner) {
    return outer.lo.x <= inner.lo.x && outer.lo.y <= inner.lo.y && outer.lo.z <= inner.lo.z &&
           outer.hi.x >= inner.hi.x && outer.hi.y >= inner.hi.y && outer.hi.z >= inner.hi.z;
}

// Walks the subtree at `index` as the kernels do and checks it on the way.
std::uint32_t check(const Bvh& bvh, std::span<const Box> boxes, std::uint32_t index,
                    std::vector<int>& seen) {
    const BvhNode& node = bvh.nodes[index];
    if (node.count > 0) {
        EXPECT_LE(node.count, bvhMaxLeafSize);
        EXPECT_EQ(node.skip, index + 1);
        for (std::uint32_t k = node.first; k < node.first + node.count; ++k) {
            EXPECT_TRUE(contains(node.bounds, boxes[bvh.order[k]]));
            ++seen[bvh.order[k]];
        }
        return node.skip;
    }
    // An inner node: two children, the first right after it, the second at the first's skip.
    const std::uint32_t second = check(bvh, boxes, index + 1, seen);
    EXPECT_TRUE(contains(node.bounds, bvh.nodes[index + 1].bounds));
    EXPECT_TRUE(contains(node.bounds, bvh.nodes[second].bounds));
    const std::uint32_t after = check(bvh, boxes, second, seen);
    EXPECT_EQ(node.skip, after);
    return after;
}

class BvhInvariants : public testing::TestWithParam<std::pair<int, int>> {};

TEST_P(BvhInvariants, BoundsContainChildrenAndEveryBoxIsInExactlyOneLeaf) {
    const auto [count, coincident] = GetParam();
    const std::vector<Box> boxes = randomBoxes(std::uint32_t(count), count, coincident);
    const Bvh bvh = buildBvh(boxes);
    ASSERT_FALSE(bvh.nodes.empty());
    std::vector<int> seen(boxes.size(), 0);
    EXPECT_EQ(check(bvh, boxes, 0, seen), bvh.nodes.size());
    for (std::size_t i = 0; i < seen.size(); ++i) EXPECT_EQ(seen[i], 1) << "box " << i;
    EXPECT_EQ(bvh.order.size(), boxes.size());
}

INSTANTIATE_TEST_SUITE_P(Sizes, BvhInvariants,
                         testing::Values(std::pair{1, 0}, std::pair{2, 0}, std::pair{5, 0},
                                         std::pair{64, 0}, std::pair{512, 0}, std::pair{4096, 0},
                                         std::pair{16, 40}, std::pair{1, 99}));

TEST(Bvh, IsDeterministicAndUsesFewNodes) {
    const std::vector<Box> boxes = randomBoxes(7, 1000, 0);
    const Bvh a = buildBvh(boxes), b = buildBvh(boxes);
    ASSERT_EQ(a.nodes.size(), b.nodes.size());
    EXPECT_EQ(a.order, b.order);
    EXPECT_LT(a.nodes.size(), 2 * boxes.size());  // a binary tree with leaves of 1 to 4
}

TEST(Bvh, AnEmptySceneHasNoNodes) { EXPECT_TRUE(buildBvh({}).nodes.empty()); }

}  // namespace
}  // namespace rt
