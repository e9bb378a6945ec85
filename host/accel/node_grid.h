// A BVH's nodes as the kernels read them, one texel each (shaders/layout.h's GpuNode): each
// corner of a node's box is a 16-bit step of one grid over the root's box, lo rounded down and
// hi up, so the box a kernel decodes still holds everything the double box held.
#pragma once

#include "accel/bvh.h"
#include "layout.h"

#include <glm/vec3.hpp>

#include <cstdint>
#include <vector>

namespace rt {

// The grid a tree's corners are steps of: the kernel takes it as specialisation constants.
struct NodeGrid {
    glm::vec3 base{0.0f};
    glm::vec3 step{0.0f};
};

// Whether a grid can hold `root`: its corners rounded outward to float are finite (an infinite
// base or step would decode as NaN).
bool gridCanHold(const Box& root);

// The grid over `root`: base at or below its lowest corner, and RT_NODE_STEPS steps at or
// beyond its highest, in the kernels' own float decoding (gpu::nodeCorner). Throws
// std::domain_error where gridCanHold(root) is false.
NodeGrid nodeGridOver(const Box& root);

// The tree's nodes, their boxes on `grid` (which must be nodeGridOver the root's box).
std::vector<gpu::GpuNode> gridNodes(const Bvh& bvh, const NodeGrid& grid);

// A node as the CPU twin walks it: its box decoded once (gpu::nodeCorner, the very floats the
// kernel decodes at each visit), which spares the twin the decoding in its walk (a quarter of a
// dense scene's trace), and its link as the GpuNode holds it.
struct alignas(16) NodeBox {  // 32 bytes: two a cache line, as GpuNode was
    glm::vec3 lo{0.0f};
    std::uint32_t link = 0;
    glm::vec3 hi{0.0f};
};

std::vector<NodeBox> decodedNodes(const std::vector<gpu::GpuNode>& nodes, const NodeGrid& grid);

}  // namespace rt
