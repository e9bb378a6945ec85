// The twin of shaders/traversal.glsl: which spheres a ray must be tested against. Inline, for
// the loops of seed.cpp and reference.cpp, the two files that include it.
#pragma once

#include "layout.h"
#include "scene/prepare.h"

#include <glm/common.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <span>

namespace rt::cpu {

inline glm::vec3 safeInverse(glm::vec3 d) {
    const auto component = [](float c) { return 1.0f / (c >= 0.0f ? std::max(c, 1e-20f) : std::min(c, -1e-20f)); };
    return {component(d.x), component(d.y), component(d.z)};
}

// What nextLeaf's box tests take of a ray's direction: 1 / d, worked out only where there is a
// tree to walk (without one nextLeaf tests no box).
inline glm::vec3 walkInverse(std::span<const NodeBox> nodes, glm::vec3 d) {
    return nodes.empty() ? glm::vec3(0.0f) : safeInverse(d);
}

inline glm::vec2 boxSpan(glm::vec3 lo, glm::vec3 hi, glm::vec3 origin, glm::vec3 inverseDir,
                         float margin) {
    const glm::vec3 a = (lo - glm::vec3(margin) - origin) * inverseDir;
    const glm::vec3 b = (hi + glm::vec3(margin) - origin) * inverseDir;
    const glm::vec3 near = glm::min(a, b), far = glm::max(a, b);
    return {std::max(std::max(near.x, near.y), near.z), std::min(std::min(far.x, far.y), far.z)};
}

struct BoxGrowth {
    float base;
    float slope;
    float cap;
};

inline BoxGrowth noGrowth() { return {0.0f, 0.0f, 0.0f}; }

inline float widestMargin(BoxGrowth growth) { return growth.base + growth.slope * growth.cap; }

inline float nodeMargin(glm::vec3 lo, glm::vec3 hi, glm::vec3 origin, BoxGrowth growth) {
    if (growth.slope == 0.0f) return growth.base;
    const glm::vec3 reach = glm::max(glm::abs(lo - origin), glm::abs(hi - origin));
    return growth.base + growth.slope * std::min(reach.x + reach.y + reach.z, growth.cap);
}

// The kernel decodes a node's box as it visits it (shaders/scene_buffers.glsl's nodeBox); the
// twin reads the boxes the host decoded once (host/accel/node_grid.h's NodeBox), the same floats.
inline bool nextLeaf(std::span<const NodeBox> nodes, std::uint32_t sphereCount,
                     std::uint32_t& node, glm::vec3 origin, glm::vec3 inverseDir, float low,
                     float high, BoxGrowth growth, std::uint32_t& first, std::uint32_t& count) {
    if (nodes.empty()) {
        first = 0;
        count = sphereCount;
        const bool more = node == 0;
        node = 1;
        return more;
    }
    while (node < nodes.size()) {
        const NodeBox& n = nodes[node];
        const glm::vec3 lo = n.lo, hi = n.hi;
        const glm::vec2 span = boxSpan(lo, hi, origin, inverseDir, nodeMargin(lo, hi, origin, growth));
        const bool leaf = (n.link & RT_NODE_LEAF) != 0;
        if (span.x > span.y || span.y < low || span.x > high) {
            node = leaf ? node + 1 : n.link;
        } else if (!leaf) {
            ++node;
        } else {
            first = gpu::leafFirst(n.link & ~RT_NODE_LEAF);
            count = gpu::leafCount(n.link);
            ++node;
            return true;
        }
    }
    first = count = 0;
    return false;
}

// Primary rays' candidate lists (host/accel/primary_cells.h): the entries [entry, end) of the
// list of the cell that holds the ray's (x, y).
template <class Buffers>
void cellList(const Buffers& scene, glm::vec3 origin, std::uint32_t& entry, std::uint32_t& end) {
    const float cellX = std::floor((origin.x + 0.5f) / float(RT_CELL_SIZE));
    const float cellY = std::floor((origin.y + 0.5f) / float(RT_CELL_SIZE));
    const auto x = std::uint32_t(std::clamp(cellX, 0.0f, float(scene.cellColumns - 1)));
    const auto y = std::uint32_t(std::clamp(cellY, 0.0f, float(scene.cellRows - 1)));
    const std::uint32_t c = y * scene.cellColumns + x;
    entry = scene.cells[c].sphere;
    end = scene.cells[c + 1].sphere;
}

inline bool nextCandidate(std::span<const gpu::GpuCellEntry> cells, std::uint32_t& entry,
                          std::uint32_t end, float originZ, float margin, float high,
                          std::uint32_t& first, std::uint32_t& count) {
    first = count = 0;
    if (entry >= end) return false;
    const gpu::GpuCellEntry& e = cells[entry];
    if (e.nearZ - margin - originZ > high) return false;
    first = e.sphere;
    count = 1;
    ++entry;
    return true;
}

// Shadow rays' candidate lists (host/accel/light_cells.h): false where the scene has none, the
// ray's margin is wider than they hold, or the origin is the light.
template <class Buffers>
bool lightList(const Buffers& scene, std::uint32_t light, glm::vec3 fromLight, float margin,
               std::uint32_t& entry, std::uint32_t& end) {
    entry = end = 0;
    if (scene.lightCells == 0 || margin > scene.lightMargin || fromLight == glm::vec3(0.0f))
        return false;
    const std::uint32_t c = scene.lightTable + gpu::lightCellOf(light, fromLight, scene.lightCells);
    entry = scene.cells[c].sphere;
    end = scene.cells[c + 1].sphere;
    return true;
}

template <class Buffers>
bool nextBlockers(const Buffers& scene, bool lists, std::uint32_t& node, std::uint32_t end,
                  float reach, glm::vec3 origin, glm::vec3 inverseDir, float low, float high,
                  BoxGrowth growth, std::uint32_t& first, std::uint32_t& count) {
    if (lists) return nextCandidate(scene.cells, node, end, 0.0f, 0.0f, reach, first, count);
    return nextLeaf(scene.nodeBoxes, std::uint32_t(scene.spheres.size()), node, origin, inverseDir,
                    low, high, growth, first, count);
}

template <class Buffers>
bool nextSpheres(const Buffers& scene, bool cells, std::uint32_t& node, std::uint32_t end,
                 glm::vec3 origin, glm::vec3 inverseDir, float low, float high, BoxGrowth growth,
                 std::uint32_t& first, std::uint32_t& count) {
    if (cells)
        return nextCandidate(scene.cells, node, end, origin.z, widestMargin(growth), high, first,
                             count);
    return nextLeaf(scene.nodeBoxes, std::uint32_t(scene.spheres.size()), node, origin, inverseDir,
                    low, high, growth, first, count);
}

}  // namespace rt::cpu
