// The order a dispatch's work is drawn in (host/vulkan/workgroup_order.h, layout.h's tileCell):
// permutations, so every pixel is drawn once, and a subgroup's lanes on a block of neighbours.
#include "vulkan/workgroup_order.h"

#include <glm/common.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <utility>

namespace rt {
namespace {

TEST(WorkgroupOrder, TileCellIsAPermutationOfTheWorkgroupsTile) {
    std::set<std::pair<unsigned, unsigned>> cells;
    for (unsigned index = 0; index < RT_WORKGROUP_SIZE_X * RT_WORKGROUP_SIZE_Y; ++index) {
        const glm::uvec2 cell = gpu::tileCell(index);
        ASSERT_LT(cell.x, unsigned(RT_WORKGROUP_SIZE_X));
        ASSERT_LT(cell.y, unsigned(RT_WORKGROUP_SIZE_Y));
        cells.insert({cell.x, cell.y});
    }
    EXPECT_EQ(cells.size(), std::size_t(RT_WORKGROUP_SIZE_X * RT_WORKGROUP_SIZE_Y));
}

// Lanes come in runs of consecutive indexes; each run of 8, 16 or 32 must fill a block as near
// square as its size allows (4 x 2, 4 x 4, 8 x 4), where a row-major order gives 8 x 1 strips.
TEST(WorkgroupOrder, EachSubgroupOfLanesDrawsABlockOfNeighbours) {
    const std::pair<unsigned, glm::uvec2> blocks[] = {{8, {4, 2}}, {16, {4, 4}}, {32, {8, 4}}};
    for (const auto& [lanes, block] : blocks) {
        for (unsigned first = 0; first < RT_WORKGROUP_SIZE_X * RT_WORKGROUP_SIZE_Y; first += lanes) {
            glm::uvec2 lo = gpu::tileCell(first), hi = lo;
            for (unsigned index = first; index < first + lanes; ++index) {
                lo = glm::min(lo, gpu::tileCell(index));
                hi = glm::max(hi, gpu::tileCell(index));
            }
            EXPECT_EQ(hi - lo + 1u, block) << lanes << " lanes from index " << first;
        }
    }
}

TEST(WorkgroupOrder, ScatteredWorkgroupsArePermutations) {
    for (const auto& [width, height] : {std::pair{640, 480}, {320, 240}, {17, 9}, {8, 8}}) {
        const glm::uvec2 groups = vulkan::workgroupsOf(unsigned(width), unsigned(height));
        const unsigned n = groups.x * groups.y;
        const unsigned stride = vulkan::workgroupStride(width, height, true);
        std::set<unsigned> seen;
        for (unsigned w = 0; w < n; ++w) seen.insert(w * stride % n);
        EXPECT_EQ(seen.size(), std::size_t(n)) << width << " x " << height;
        EXPECT_EQ(vulkan::workgroupStride(width, height, false), 1u);
    }
}

}  // namespace
}  // namespace rt
