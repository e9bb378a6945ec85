// A bounding volume hierarchy over boxes, built on the host with binned SAH, laid out for
// stackless traversal: nodes in depth-first order, each with the index of the node that follows
// its subtree ("skip"). A ray walks it with one index and no stack: into a node's first child
// (the next node) when it meets the node's box, past the subtree (to skip) when it does not.
// The order the leaves hold the primitives in is `order`.
#pragma once

#include <glm/vec3.hpp>

#include <cstdint>
#include <span>
#include <vector>

namespace rt {

struct Box {
    glm::dvec3 lo{0.0}, hi{0.0};
};

struct BvhNode {
    Box bounds;
    std::uint32_t skip = 0;   // the node after this subtree; nodes.size() ends the walk
    std::uint32_t first = 0;  // a leaf's primitives: order[first, first + count)
    std::uint32_t count = 0;  // 0 for an inner node, whose children follow it
};

struct Bvh {
    std::vector<BvhNode> nodes;
    std::vector<std::uint32_t> order;  // primitive indices, leaf by leaf
};

inline constexpr std::uint32_t bvhMaxLeafSize = 4;

// Deterministic: the same boxes give the same tree on every machine.
Bvh buildBvh(std::span<const Box> primitives);

}  // namespace rt
