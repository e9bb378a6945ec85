// Candidate lists for shadow rays: a light buffer (Haines and Greenberg, 1986). A shadow ray
// runs from a point to a point light, so every sphere it can meet lies in the direction of the
// point as seen from the light. Each light gets a cube of directions, `across` x `across` cells
// a face (shaders/layout.h's lightCellOf), and each cell lists the spheres whose box, grown by
// `pad`, some direction of the cell (or a little beyond its edges) meets, by the box's distance
// from the light, nearest first: a shadow ray tests its cell's list in that order and stops at
// the first box beyond the point, with no tree to walk (shaders/traversal.glsl's lightList).
#pragma once

#include "accel/bvh.h"
#include "layout.h"

#include <glm/vec3.hpp>

#include <cstdint>
#include <span>
#include <vector>

namespace rt {

struct LightCells {
    std::uint32_t across = 0;  // 0: no lists (shadow rays walk the tree)
    std::vector<gpu::GpuCellEntry> entries;  // the table, then the lists
};

// How far beyond the exact edges of a cell its list reaches, in units of the face's plane at
// distance 1 (a cell is 2 / across wide): more than the rounding of lightCellOf's direction,
// which may put a direction near an edge into the next cell, or onto the next face.
inline constexpr double lightCellSlack = 0x1p-12;

// Cells across a face of a light's cube for a scene of `spheres` spheres: about 8 N cells a face,
// from 8 to 128 (measured on random scenes of 512 and 4096 spheres, docs/performance.md,
// section 3: at 4096 spheres 128 traces fastest on both lavapipes and on the CPU, 32 slower
// than no lists at all).
std::uint32_t lightCellsAcross(std::size_t spheres);

// The most memory buildLightCells takes for these counts, its lists included: the table, every
// box in every cell (up to maxEntries), the counts and the spans it keeps while it fills them;
// and the lists once more, for their copy after the primary rays' lists in one array. The most
// of every try from `across` down, halving (host/scene/acceleration.cpp's).
std::uint64_t lightCellsBytes(std::size_t lights, std::size_t spheres, std::uint32_t across,
                              std::size_t maxEntries);

// The bytes of the span the builder keeps for each light, face and box it sees, as
// lightCellsBytes counts them (light_cells.cpp asserts its record's size).
inline constexpr std::size_t lightCellsSpanBytes = 40;

// `boxes[k]`: sphere k's box (in the order the kernel holds the spheres), already grown by what
// rounding can do to its hits; `pad`: how far beyond that a shadow ray's own margin and its
// rounding can reach. The table's heads count from `first` (where the table will sit in the
// texels that hold it); more than `maxEntries` entries in all build none.
LightCells buildLightCells(std::span<const Box> boxes, std::span<const glm::dvec3> lights,
                           double pad, std::uint32_t across, std::size_t first,
                           std::size_t maxEntries);

}  // namespace rt
