// The workgroups a tile's dispatches draw, at any sampling: only those whose pixels a primary
// ray may meet a sphere from (host/accel/primary_cells.h's PrimaryCover), listed in the order
// scatteredWorkgroup would draw them (host/vulkan/workgroup_order.h). The others are the
// background, black with no flag in every method, which the host writes itself: on lavapipe a
// workgroup of sky costs about what one of spheres does (22.3 runs a branch's body whether or
// not a lane takes it), and on a GPU it still takes a slot.
#pragma once

#include "accel/primary_cells.h"
#include "layout.h"
#include "render/tiles.h"

#include <glm/vec2.hpp>

#include <algorithm>
#include <cstdint>
#include <vector>

namespace rt::vulkan {

struct TileWorkgroups {
    glm::uvec2 groups{0};  // the tile's workgroups, as workgroupsOf counts them
    std::vector<bool> drawn;  // each of them, row by row: whether the list holds it
    // The drawn ones' positions (packPosition), in the scattered order, then RT_NO_PIXEL up to
    // a whole row of `groups.x`: the dispatch is those rows (dispatch()).
    std::vector<std::uint32_t> list;

    // The dispatch's workgroups: the list's rows of groups.x.
    glm::uvec2 dispatch() const { return {groups.x, std::uint32_t(list.size() / groups.x)}; }
    bool drawsPixel(std::uint32_t x, std::uint32_t y) const {  // in the tile
        return drawn[std::size_t(y / RT_WORKGROUP_SIZE_Y) * groups.x + x / RT_WORKGROUP_SIZE_X];
    }
};

// `tile` in the whole image's pixels (the cover's cells start at pixel 0); `strides` as
// PushConstants::workgroupStrides packs them for these groups.
inline TileWorkgroups tileWorkgroups(const PrimaryCover& cover, const Tile& tile,
                                     glm::uvec2 groups, std::uint32_t strides) {
    TileWorkgroups t{.groups = groups};
    t.drawn.assign(std::size_t(groups.x) * groups.y, cover.columns == 0);
    if (cover.columns != 0)
        for (std::uint32_t gy = 0; gy < groups.y; ++gy)
            for (std::uint32_t gx = 0; gx < groups.x; ++gx) {
                // The workgroup's pixels, clipped to the tile, and the cells that hold them
                // (every sample of pixel p lies in cell p / RT_CELL_SIZE).
                const auto x0 = std::uint32_t(tile.x) + gx * RT_WORKGROUP_SIZE_X;
                const auto y0 = std::uint32_t(tile.y) + gy * RT_WORKGROUP_SIZE_Y;
                const auto x1 = std::min(x0 + RT_WORKGROUP_SIZE_X, std::uint32_t(tile.x + tile.width)) - 1;
                const auto y1 = std::min(y0 + RT_WORKGROUP_SIZE_Y, std::uint32_t(tile.y + tile.height)) - 1;
                bool met = false;
                for (std::uint32_t cy = y0 / RT_CELL_SIZE; cy <= y1 / RT_CELL_SIZE && !met; ++cy)
                    for (std::uint32_t cx = x0 / RT_CELL_SIZE; cx <= x1 / RT_CELL_SIZE && !met; ++cx)
                        met = cover.metAt(cx, cy);
                t.drawn[std::size_t(gy) * groups.x + gx] = met;
            }
    for (std::uint32_t y = 0; y < groups.y; ++y)
        for (std::uint32_t x = 0; x < groups.x; ++x) {
            const glm::uvec2 w = gpu::scatteredWorkgroup({x, y}, groups, strides);
            if (t.drawn[std::size_t(w.y) * groups.x + w.x]) t.list.push_back(gpu::packPosition(w.x, w.y));
        }
    t.list.resize((t.list.size() + groups.x - 1) / groups.x * groups.x, RT_NO_PIXEL);
    return t;
}

}  // namespace rt::vulkan
