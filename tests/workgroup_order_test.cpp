// The order a dispatch's work is drawn in (host/vulkan/workgroup_order.h, layout.h's tileCell):
// permutations, so every pixel is drawn once, and a subgroup's lanes on a block of neighbours.
#include "vulkan/workgroup_order.h"

#include <glm/common.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <utility>
#include <vector>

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

// What lavapipe's first thread draws of a dispatch: its first half of the workgroups, in
// order (two threads, lp_cs_tpool.c's contiguous blocks).
std::vector<glm::uvec2> firstThreadsWorkgroups(glm::uvec2 groups, unsigned strides) {
    std::vector<glm::uvec2> drawn;
    for (unsigned w = 0; w < groups.x * groups.y / 2; ++w)
        drawn.push_back(gpu::scatteredWorkgroup({w % groups.x, w / groups.x}, groups, strides));
    return drawn;
}

TEST(WorkgroupOrder, ScatteredWorkgroupsArePermutations) {
    for (const auto& [width, height] :
         {std::pair{640, 480}, {320, 240}, {17, 9}, {8, 8}, {4096, 8}, {8, 4096}, {40, 24}}) {
        const glm::uvec2 groups = vulkan::workgroupsOf(unsigned(width), unsigned(height), false);
        for (const bool scatter : {true, false}) {
            const unsigned strides = vulkan::workgroupStrides(groups, scatter);
            std::set<std::pair<unsigned, unsigned>> seen;
            for (unsigned y = 0; y < groups.y; ++y)
                for (unsigned x = 0; x < groups.x; ++x) {
                    const glm::uvec2 drawn = gpu::scatteredWorkgroup({x, y}, groups, strides);
                    ASSERT_LT(drawn.x, groups.x);
                    ASSERT_LT(drawn.y, groups.y);
                    seen.insert({drawn.x, drawn.y});
                    if (!scatter) {
                        EXPECT_EQ(drawn, glm::uvec2(x, y));
                    }
                }
            EXPECT_EQ(seen.size(), std::size_t(groups.x) * groups.y) << width << " x " << height;
        }
    }
}

// A pixel list's dispatch (RT_SAMPLE_LIST): each of its width x height entries drawn once, a
// workgroup's 64 invocations on consecutive entries, and no workgroup without an entry. The
// shapes are those renderList gives: one row of up to 4096 entries, or rows of 4096.
TEST(WorkgroupOrder, ListEntriesAreEachDrawnOnceInRunsOfConsecutiveEntries) {
    constexpr unsigned run = RT_WORKGROUP_SIZE_X * RT_WORKGROUP_SIZE_Y;
    for (const auto& [width, height] :
         {std::pair{1, 1}, {63, 1}, {64, 1}, {100, 1}, {4096, 1}, {4096, 4}, {4096, 37}}) {
        const glm::uvec2 groups = vulkan::workgroupsOf(unsigned(width), unsigned(height), true);
        const unsigned entries = unsigned(width * height);
        EXPECT_EQ(groups.x * groups.y, (entries + run - 1) / run) << width << " x " << height;
        for (const bool scatter : {true, false}) {
            const unsigned strides = vulkan::workgroupStrides(groups, scatter);
            std::vector<int> drawn(entries, 0);
            for (unsigned y = 0; y < groups.y; ++y)
                for (unsigned x = 0; x < groups.x; ++x) {
                    const glm::uvec2 workgroup = gpu::scatteredWorkgroup({x, y}, groups, strides);
                    const unsigned first = gpu::listEntryOf(workgroup, groups, 0);
                    for (unsigned invocation = 0; invocation < run; ++invocation) {
                        const unsigned entry = gpu::listEntryOf(workgroup, groups, invocation);
                        ASSERT_EQ(entry, first + invocation);
                        if (entry < entries) ++drawn[entry];
                    }
                }
            EXPECT_EQ(std::count(drawn.begin(), drawn.end(), 1), std::ptrdiff_t(entries))
                << width << " x " << height;
        }
    }
}

// The point of the order: a thread's block of workgroups reaches both halves of the tile,
// across its rows, or along its one row of workgroups.
TEST(WorkgroupOrder, EachThreadsBlockReachesBothHalvesOfTheTile) {
    for (const auto& [width, height] : {std::pair{640, 480}, {320, 240}, {4096, 8}, {40, 24}}) {
        const glm::uvec2 groups = vulkan::workgroupsOf(unsigned(width), unsigned(height), false);
        const unsigned axis = groups.y > 1 ? 1 : 0;  // rows, or the one row's columns
        const unsigned scattered = vulkan::workgroupStrides(groups, true);
        bool near = false, far = false;
        for (const glm::uvec2 drawn : firstThreadsWorkgroups(groups, scattered)) {
            near = near || drawn[axis] < groups[axis] / 2;
            far = far || drawn[axis] >= groups[axis] / 2;
        }
        EXPECT_TRUE(near && far) << width << " x " << height;
        // In order, the first thread draws only the first half.
        const unsigned inOrder = vulkan::workgroupStrides(groups, false);
        far = false;
        for (const glm::uvec2 drawn : firstThreadsWorkgroups(groups, inOrder))
            far = far || drawn[axis] >= (groups[axis] + 1) / 2;
        EXPECT_FALSE(far) << width << " x " << height;
    }
}

}  // namespace
}  // namespace rt
