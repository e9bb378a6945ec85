// host/vulkan/tile_list.h: a tile's list holds each workgroup a primary ray may
// meet a sphere from once, in the order the scattered dispatch would draw them, and leaves out
// only workgroups whose every pixel lies in a cell without a sphere. (That the GPU's image is
// then the CPU's: tests/parity_test.cpp.)
#include "vulkan/tile_list.h"

#include "vulkan/workgroup_order.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

namespace rt {
namespace {

// A cover of `columns` x `rows` cells, met where `met(x, y)`.
template <class Met>
PrimaryCover coverOf(std::uint32_t columns, std::uint32_t rows, Met met) {
    PrimaryCover cover{.columns = columns, .rows = rows};
    for (std::uint32_t y = 0; y < rows; ++y)
        for (std::uint32_t x = 0; x < columns; ++x) cover.met.push_back(met(x, y));
    return cover;
}

TEST(TileList, WithoutACoverEveryWorkgroupIsDrawnInTheScatteredOrder) {
    const Tile tile{0, 0, 100, 61};
    const glm::uvec2 groups = vulkan::workgroupsOf(100, 61, false);
    const std::uint32_t strides = vulkan::workgroupStrides(groups, true);
    const vulkan::TileWorkgroups t = vulkan::tileWorkgroups(PrimaryCover{}, tile, groups, strides);
    ASSERT_EQ(t.list.size(), std::size_t(groups.x) * groups.y);
    EXPECT_EQ(t.dispatch(), groups);
    for (std::uint32_t y = 0; y < groups.y; ++y)
        for (std::uint32_t x = 0; x < groups.x; ++x) {
            const glm::uvec2 w = gpu::scatteredWorkgroup({x, y}, groups, strides);
            EXPECT_EQ(t.list[std::size_t(y) * groups.x + x], gpu::packPosition(w.x, w.y));
        }
    EXPECT_EQ(std::ranges::count(t.drawn, true), std::ptrdiff_t(t.drawn.size()));
}

// A tile that starts mid-cell (a band of 13 rows, 4096 pixels across at most): each workgroup
// straddles two rows of cells, and is drawn where either is met.
TEST(TileList, ListsEachWorkgroupOverAMetCellOnceAndPadsTheLastRow) {
    const int width = 100;  // 61 rows: 13 x 8 cells
    const PrimaryCover cover = coverOf(13, 8, [](std::uint32_t x, std::uint32_t y) {
        return (x == 3 && y == 2) || (x == 12 && y == 7) || (x == 7 && y == 4);
    });
    const Tile tile{0, 13, width, 40};  // rows 13 to 52: cells 1 to 6
    const glm::uvec2 groups = vulkan::workgroupsOf(std::uint32_t(tile.width), std::uint32_t(tile.height), false);
    const std::uint32_t strides = vulkan::workgroupStrides(groups, true);
    const vulkan::TileWorkgroups t = vulkan::tileWorkgroups(cover, tile, groups, strides);
    std::set<std::uint32_t> expected;
    for (std::uint32_t gy = 0; gy < groups.y; ++gy)
        for (std::uint32_t gx = 0; gx < groups.x; ++gx) {
            // Rows 13 + 8 gy to 20 + 8 gy (clipped to the tile) fall in cells (13 + 8 gy) / 8 and
            // (20 + 8 gy) / 8; columns are whole cells.
            const std::uint32_t y0 = 13 + 8 * gy, y1 = std::min(y0 + 7, 52u);
            bool met = false;
            for (std::uint32_t cy = y0 / 8; cy <= y1 / 8; ++cy) met = met || cover.metAt(gx, cy);
            EXPECT_EQ(t.drawn[std::size_t(gy) * groups.x + gx], met) << gx << ", " << gy;
            if (met) expected.insert(gpu::packPosition(gx, gy));
        }
    // Cell (3, 2) is under workgroup rows 0 and 1 (rows 13 to 28), (7, 4) under rows 2 and 3;
    // (12, 7) lies below the tile.
    EXPECT_EQ(expected.size(), 4u);
    std::vector<std::uint32_t> listed;
    for (const std::uint32_t entry : t.list)
        if (entry != RT_NO_PIXEL) listed.push_back(entry);
    EXPECT_EQ(std::set<std::uint32_t>(listed.begin(), listed.end()), expected);
    EXPECT_EQ(listed.size(), expected.size());  // each once
    // Whole rows of the dispatch, the padding after every entry.
    EXPECT_EQ(t.list.size(), std::size_t(groups.x));
    EXPECT_EQ(t.dispatch(), glm::uvec2(groups.x, 1u));
    EXPECT_TRUE(std::all_of(t.list.begin() + std::ptrdiff_t(listed.size()), t.list.end(),
                            [](std::uint32_t e) { return e == RT_NO_PIXEL; }));
    // In the order the scattered dispatch draws them.
    std::vector<std::uint32_t> scattered;
    for (std::uint32_t y = 0; y < groups.y; ++y)
        for (std::uint32_t x = 0; x < groups.x; ++x) {
            const glm::uvec2 w = gpu::scatteredWorkgroup({x, y}, groups, strides);
            if (expected.contains(gpu::packPosition(w.x, w.y))) scattered.push_back(gpu::packPosition(w.x, w.y));
        }
    EXPECT_EQ(listed, scattered);
    // A pixel of the tile is drawn where its workgroup is.
    EXPECT_TRUE(t.drawsPixel(3 * 8 + 5, 2));
    EXPECT_FALSE(t.drawsPixel(3 * 8 + 5, 20));
}

TEST(TileList, NoMetCellListsNothing) {
    const PrimaryCover cover = coverOf(13, 8, [](std::uint32_t, std::uint32_t) { return false; });
    const Tile tile{0, 0, 100, 61};
    const glm::uvec2 groups = vulkan::workgroupsOf(100, 61, false);
    const vulkan::TileWorkgroups t = vulkan::tileWorkgroups(cover, tile, groups, vulkan::workgroupStrides(groups, true));
    EXPECT_TRUE(t.list.empty());
    EXPECT_EQ(std::ranges::count(t.drawn, true), 0);
}

}  // namespace
}  // namespace rt
