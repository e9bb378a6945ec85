#include "accel/primary_cells.h"

#include "accel/float_bounds.h"

#include <algorithm>
#include <cmath>

namespace rt {

namespace {

// The cells a span [lo, hi] of positions overlaps, along an axis of `count` cells whose first
// starts at -0.5 (the sample positions of pixel 0 start there); false if it overlaps none.
bool cellSpan(double lo, double hi, std::uint32_t count, std::uint32_t& first, std::uint32_t& last) {
    const double a = std::floor((lo + 0.5) / RT_CELL_SIZE), b = std::floor((hi + 0.5) / RT_CELL_SIZE);
    if (!(b >= 0) || !(a < double(count))) return false;
    first = std::uint32_t(std::max(a, 0.0));
    last = std::uint32_t(std::min(b, double(count - 1)));
    return true;
}

}  // namespace

PrimaryCover primaryCover(std::span<const Box> boxes, int width, int height, double pad) {
    PrimaryCover cover;
    if (width <= 0 || height <= 0) return cover;
    const std::uint32_t columns = cellsAcross(width), rows = cellsAcross(height);
    if (std::size_t(columns) * rows > maxCoverCells) return cover;
    cover.columns = columns;
    cover.rows = rows;
    cover.met.assign(std::size_t(columns) * rows, false);
    for (const Box& box : boxes) {
        std::uint32_t x0, x1, y0, y1;
        if (!cellSpan(box.lo.x - pad, box.hi.x + pad, columns, x0, x1) ||
            !cellSpan(box.lo.y - pad, box.hi.y + pad, rows, y0, y1))
            continue;
        for (std::uint32_t y = y0; y <= y1; ++y)
            for (std::uint32_t x = x0; x <= x1; ++x) cover.met[std::size_t(y) * columns + x] = true;
    }
    return cover;
}

PrimaryCells buildPrimaryCells(std::span<const Box> boxes, int width, int height, double pad) {
    PrimaryCells cells;
    if (boxes.empty() || width <= 0 || height <= 0) return cells;
    // A cell covers the sample positions of its pixels, [x - 0.5, x + 0.5] each.
    const std::uint32_t columns = cellsAcross(width), rows = cellsAcross(height);
    // The table alone may be over the limit (a large image): then nothing is counted either.
    std::size_t total = std::size_t(columns) * rows + 1;
    if (total > maxCellEntries) return cells;
    std::vector<std::uint32_t> counts(std::size_t(columns) * rows, 0);
    struct Covered {
        std::uint32_t x0, x1, y0, y1;
    };
    std::vector<Covered> covered(boxes.size(), {1, 0, 1, 0});  // empty unless it overlaps a cell
    for (std::size_t k = 0; k < boxes.size(); ++k) {
        Covered c{};
        if (!cellSpan(boxes[k].lo.x - pad, boxes[k].hi.x + pad, columns, c.x0, c.x1) ||
            !cellSpan(boxes[k].lo.y - pad, boxes[k].hi.y + pad, rows, c.y0, c.y1))
            continue;
        covered[k] = c;
        total += std::size_t(c.x1 - c.x0 + 1) * (c.y1 - c.y0 + 1);
        if (total > maxCellEntries) return {};
        for (std::uint32_t y = c.y0; y <= c.y1; ++y)
            for (std::uint32_t x = c.x0; x <= c.x1; ++x) ++counts[std::size_t(y) * columns + x];
    }
    cells.columns = columns;
    cells.rows = rows;
    cells.entries.resize(total);
    std::uint32_t start = std::uint32_t(counts.size() + 1);
    for (std::size_t c = 0; c < counts.size(); ++c) {
        cells.entries[c] = {.sphere = start, .nearZ = 0.0f};
        start += counts[c];
    }
    cells.entries[counts.size()] = {.sphere = start, .nearZ = 0.0f};
    std::vector<std::uint32_t> filled(counts.size(), 0);
    for (std::size_t k = 0; k < boxes.size(); ++k) {
        const Covered& c = covered[k];
        for (std::uint32_t y = c.y0; y <= c.y1 && c.x0 <= c.x1; ++y)
            for (std::uint32_t x = c.x0; x <= c.x1; ++x) {
                const std::size_t cell = std::size_t(y) * columns + x;
                cells.entries[cells.entries[cell].sphere + filled[cell]++] = {
                    .sphere = std::uint32_t(k), .nearZ = floatBelow(boxes[k].lo.z)};
            }
    }
    // Nearest box first; an equal near z by sphere index, so the lists are the same everywhere.
    for (std::size_t c = 0; c < counts.size(); ++c)
        std::sort(cells.entries.begin() + cells.entries[c].sphere,
                  cells.entries.begin() + cells.entries[c + 1].sphere,
                  [](const gpu::GpuCellEntry& a, const gpu::GpuCellEntry& b) {
                      return a.nearZ < b.nearZ || (a.nearZ == b.nearZ && a.sphere < b.sphere);
                  });
    return cells;
}

}  // namespace rt
