// host/vulkan/pixel_list_order.h: the Z-order curve's known first steps, every position kept,
// and a silhouette's list whose runs of a subgroup's 8 entries lie closer together than in row
// order. (That the image does not depend on the order: the parity tests, which refine in it.)
#include "vulkan/pixel_list_order.h"

#include <glm/common.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace rt {
namespace {

TEST(PixelListOrder, TheCurveVisitsTwoByTwoBlocksThenTheirBlocks) {
    std::vector<glm::uvec2> grid;
    for (std::uint32_t y = 0; y < 4; ++y)
        for (std::uint32_t x = 0; x < 4; ++x) grid.push_back({x, y});
    vulkan::sortAlongZOrder(grid);
    const std::vector<glm::uvec2> firstEight{{0, 0}, {1, 0}, {0, 1}, {1, 1},
                                             {2, 0}, {3, 0}, {2, 1}, {3, 1}};
    EXPECT_TRUE(std::equal(firstEight.begin(), firstEight.end(), grid.begin()));
    EXPECT_EQ(grid.back(), glm::uvec2(3, 3));
    // The high bits too: x's bit 31 above every lower bit of either, below y's.
    EXPECT_LT(vulkan::zOrderKey({0x7fffffffu, 0x7fffffffu}), vulkan::zOrderKey({0x80000000u, 0}));
    EXPECT_LT(vulkan::zOrderKey({0x80000000u, 0}), vulkan::zOrderKey({0, 0x80000000u}));
}

// The pixels of a ring one to two pixels wide around a circle: a sphere's silhouette, as
// adaptive sampling's refine list holds it.
std::vector<glm::uvec2> ring(double cx, double cy, double radius) {
    std::vector<glm::uvec2> pixels;
    for (std::uint32_t y = 0; y < 480; ++y)
        for (std::uint32_t x = 0; x < 640; ++x) {
            const double d = std::hypot(x + 0.5 - cx, y + 0.5 - cy);
            if (std::abs(d - radius) < 1.0) pixels.push_back({x, y});
        }
    return pixels;
}

// The mean width plus height of the box around each run of 8 consecutive entries.
double meanRunSpan(const std::vector<glm::uvec2>& list) {
    double sum = 0;
    std::size_t runs = 0;
    for (std::size_t start = 0; start + 8 <= list.size(); start += 8, ++runs) {
        glm::uvec2 low = list[start], high = list[start];
        for (std::size_t k = start; k < start + 8; ++k) {
            low = glm::min(low, list[k]);
            high = glm::max(high, list[k]);
        }
        sum += double(high.x - low.x + high.y - low.y);
    }
    return sum / double(runs);
}

TEST(PixelListOrder, ASilhouettesRunsOfEightLieCloserThanInRowOrder) {
    std::vector<glm::uvec2> rows = ring(320, 240, 150);
    std::vector<glm::uvec2> curve = rows;
    vulkan::sortAlongZOrder(curve);
    ASSERT_TRUE(std::is_permutation(curve.begin(), curve.end(), rows.begin()));
    // In row order many runs hold both sides of the circle (up to 300 pixels apart); along the
    // curve a run spans a few pixels. Measured over its 1 888 pixels: 12.7 against 191.2, so a
    // factor of 10 is asserted.
    EXPECT_LT(meanRunSpan(curve) * 10, meanRunSpan(rows));
}

}  // namespace
}  // namespace rt
