// host/accel/primary_cells.h: each cell lists exactly the spheres whose padded box overlaps its
// sample positions, nearest box first, and a table too large for the limit is not built. (That
// the lists give the tree's bytes and doubts on both backends: tests/acceleration_test.cpp.)
#include "accel/primary_cells.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace rt {
namespace {

// Whether a box, grown by pad in the plane, overlaps the sample positions of cell (x, y):
// [8x - 0.5, 8x + 7.5) along x, the same along y (a position on a boundary is the next cell's).
bool overlaps(const Box& b, double pad, std::uint32_t x, std::uint32_t y) {
    const double x0 = RT_CELL_SIZE * double(x) - 0.5, y0 = RT_CELL_SIZE * double(y) - 0.5;
    return b.lo.x - pad < x0 + RT_CELL_SIZE && b.hi.x + pad >= x0 && b.lo.y - pad < y0 + RT_CELL_SIZE &&
           b.hi.y + pad >= y0;
}

std::vector<Box> randomBoxes(int count, std::uint32_t seed) {
    std::mt19937 random(seed);
    std::uniform_real_distribution<double> position(-40, 140), size(0.1, 30), depth(-500, 500);
    std::vector<Box> boxes;
    for (int i = 0; i < count; ++i) {
        const glm::dvec3 lo(position(random), position(random), depth(random));
        boxes.push_back({lo, lo + glm::dvec3(size(random), size(random), size(random))});
    }
    return boxes;
}

TEST(PrimaryCells, EachCellListsTheBoxesOverItNearestFirst) {
    const std::vector<Box> boxes = randomBoxes(300, 3);
    const int width = 100, height = 61;  // not multiples of the cell: the last cells are partial
    const double pad = 1.5;
    const PrimaryCells cells = buildPrimaryCells(boxes, width, height, pad);
    ASSERT_EQ(cells.columns, 13u);
    ASSERT_EQ(cells.rows, 8u);
    const std::size_t table = std::size_t(cells.columns) * cells.rows + 1;
    ASSERT_EQ(cells.entries[table - 1].sphere, cells.entries.size());
    std::size_t listed = 0;
    for (std::uint32_t y = 0; y < cells.rows; ++y)
        for (std::uint32_t x = 0; x < cells.columns; ++x) {
            const std::size_t c = std::size_t(y) * cells.columns + x;
            const std::uint32_t first = cells.entries[c].sphere, end = cells.entries[c + 1].sphere;
            ASSERT_LE(first, end);
            std::vector<bool> inList(boxes.size(), false);
            for (std::uint32_t i = first; i < end; ++i) {
                const gpu::GpuCellEntry& e = cells.entries[i];
                ASSERT_LT(e.sphere, boxes.size());
                inList[e.sphere] = true;
                EXPECT_LE(double(e.nearZ), boxes[e.sphere].lo.z);  // rounded down
                EXPECT_GT(double(e.nearZ), boxes[e.sphere].lo.z - 1e-4);
                if (i > first) {
                    EXPECT_LE(cells.entries[i - 1].nearZ, e.nearZ) << "cell " << c;
                }
            }
            for (std::size_t k = 0; k < boxes.size(); ++k)
                EXPECT_EQ(inList[k], overlaps(boxes[k], pad, x, y)) << "box " << k << ", cell " << x << ", " << y;
            listed += end - first;
        }
    EXPECT_EQ(listed + table, cells.entries.size());
    EXPECT_GT(listed, boxes.size());  // boxes span several cells; some lie outside the image
}

TEST(PrimaryCells, TooManyEntriesBuildNone) {
    // Boxes over the whole image: each is in every one of the 80 x 60 cells.
    const Box whole{glm::dvec3(-10, -10, 0), glm::dvec3(700, 500, 1)};
    const std::size_t perBox = 80 * 60;
    const std::vector<Box> fits(maxCellEntries / perBox - 1, whole);
    EXPECT_EQ(buildPrimaryCells(fits, 640, 480, 1).columns, 80u);
    const std::vector<Box> tooMany(maxCellEntries / perBox + 1, whole);
    const PrimaryCells none = buildPrimaryCells(tooMany, 640, 480, 1);
    EXPECT_EQ(none.columns, 0u);
    EXPECT_TRUE(none.entries.empty());
    // An image whose table alone is over the limit (8192 x 8192 cells), even with no box over it.
    const std::vector<Box> offImage(1, Box{glm::dvec3(-50, -50, 0), glm::dvec3(-40, -40, 1)});
    const PrimaryCells huge = buildPrimaryCells(offImage, 65535, 65535, 1);
    EXPECT_EQ(huge.columns, 0u);
    EXPECT_TRUE(huge.entries.empty());
}

// The background's cells are the cells without a list, for the same boxes and pad.
TEST(PrimaryCells, TheCoverHoldsTheCellsThatHaveAList) {
    const std::vector<Box> boxes = randomBoxes(40, 5);
    const int width = 100, height = 61;
    const double pad = 1.5;
    const PrimaryCells cells = buildPrimaryCells(boxes, width, height, pad);
    const PrimaryCover cover = primaryCover(boxes, width, height, pad);
    ASSERT_EQ(cover.columns, cells.columns);
    ASSERT_EQ(cover.rows, cells.rows);
    std::size_t met = 0;
    for (std::uint32_t y = 0; y < cover.rows; ++y)
        for (std::uint32_t x = 0; x < cover.columns; ++x) {
            const std::size_t c = std::size_t(y) * cells.columns + x;
            EXPECT_EQ(cover.metAt(x, y), cells.entries[c + 1].sphere > cells.entries[c].sphere)
                << "cell " << x << ", " << y;
            met += cover.metAt(x, y);
        }
    // Some of each: 40 boxes over a part of the image, not all of it.
    EXPECT_GT(met, 0u);
    EXPECT_LT(met, cover.met.size());
    // The pad counts: a box a pixel left of cell 2's positions is in it only with a pad.
    const std::vector<Box> beside(1, Box{glm::dvec3(5.0, 3.0, 0), glm::dvec3(14.5, 4.0, 1)});
    EXPECT_FALSE(primaryCover(beside, 64, 8, 0.5).metAt(2, 0));
    EXPECT_TRUE(primaryCover(beside, 64, 8, 1.5).metAt(2, 0));
    EXPECT_TRUE(primaryCover(beside, 64, 8, 0.5).metAt(1, 0));
}

TEST(PrimaryCells, NoCoverBeyondItsLimitAndNoneMetWithoutSpheres) {
    EXPECT_EQ(primaryCover({}, 640, 480, 1).columns, 80u);
    const PrimaryCover empty = primaryCover({}, 640, 480, 1);
    EXPECT_EQ(std::ranges::count(empty.met, true), 0);
    // 65535 x 65535 pixels are 8192 x 8192 cells, over maxCoverCells: no cover, so no pixel
    // counts as background.
    EXPECT_EQ(primaryCover({}, 65535, 65535, 1).columns, 0u);
}

}  // namespace
}  // namespace rt
