// Candidate lists for primary rays. Every primary ray runs along +z from the start plane, at a
// sample position in the image's rectangle, so the spheres it can meet are those whose box
// covers its (x, y). The image is cut into cells of RT_CELL_SIZE x RT_CELL_SIZE pixels, and each
// cell lists the spheres whose box, grown by `pad`, overlaps the cell's sample positions, nearest
// box first: a primary ray tests its cell's list in that order and stops at the first box beyond
// its nearest hit so far, with no tree to walk (shaders/traversal.glsl's nextCandidate).
#pragma once

#include "accel/bvh.h"
#include "layout.h"

#include <cstdint>
#include <span>
#include <vector>

namespace rt {

struct PrimaryCells {
    std::uint32_t columns = 0, rows = 0;  // 0: no lists (primary rays walk the tree)
    std::vector<gpu::GpuCellEntry> entries;  // shaders/layout.h's table, then the lists
};

// The cells across `pixels` (a width or a height): the last may be part of one.
inline std::uint32_t cellsAcross(int pixels) {
    return std::uint32_t((pixels + RT_CELL_SIZE - 1) / RT_CELL_SIZE);
}

// A table and its lists hold at most this many entries (8 bytes each, 16 MiB): beyond, none is
// built.
inline constexpr std::size_t maxCellEntries = std::size_t(1) << 21;

// `boxes[k]`: sphere k's box (in the order the kernel holds the spheres), already grown by what
// rounding can do to its hits; `pad`: how far beyond that a ray's own margin can reach, in the
// plane. The near z is rounded down to float.
PrimaryCells buildPrimaryCells(std::span<const Box> boxes, int width, int height, double pad);

// Which cells a primary ray may meet or graze a sphere in: those whose list buildPrimaryCells
// would give an entry, for the same boxes and pad, row by row. A ray of any other cell misses
// every sphere by more than its method's margin, so its pixel is the background, black and with
// no flag, in every method: the GPU leaves its workgroups out of a tile's dispatches
// (host/vulkan/tile_list.h) and the CPU twin its pixels out of a run (host/cpu/covered_run.h).
// Built for any number of spheres, tree or none; none (columns 0) where the cells would be more
// than maxCoverCells.
struct PrimaryCover {
    std::uint32_t columns = 0, rows = 0;
    std::vector<bool> met;

    bool metAt(std::uint32_t x, std::uint32_t y) const { return met[std::size_t(y) * columns + x]; }
};

inline constexpr std::size_t maxCoverCells = std::size_t(1) << 24;  // 2 MiB of bits

PrimaryCover primaryCover(std::span<const Box> boxes, int width, int height, double pad);

}  // namespace rt
