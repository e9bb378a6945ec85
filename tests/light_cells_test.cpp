// host/accel/light_cells.h: every box a segment from a light to a point meets is in the list of
// the cell shaders/layout.h's lightCellOf gives for the point's float direction, no farther
// from the light than the point, and each list holds the nearest box first. (That the lists give
// the tree's bytes and doubts on both backends: tests/acceleration_test.cpp.)
#include "accel/light_cells.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace rt {
namespace {

// Whether the segment from a to b meets box (the slab test, in double).
bool meets(const Box& box, glm::dvec3 a, glm::dvec3 b) {
    double enter = 0, leave = 1;
    for (int i = 0; i < 3; ++i) {
        const double d = b[i] - a[i];
        if (d == 0) {
            if (a[i] < box.lo[i] || a[i] > box.hi[i]) return false;
            continue;
        }
        double t0 = (box.lo[i] - a[i]) / d, t1 = (box.hi[i] - a[i]) / d;
        if (t0 > t1) std::swap(t0, t1);
        enter = std::max(enter, t0);
        leave = std::min(leave, t1);
    }
    return enter <= leave;
}

Box grown(const Box& box, double pad) { return {box.lo - pad, box.hi + pad}; }

struct Lists {
    std::vector<Box> boxes;
    std::vector<glm::dvec3> lights;
    double pad;
    std::uint32_t across;
    LightCells cells;
};

// Boxes of many sizes around a few lights, one light inside a box.
Lists randomLists(std::uint32_t seed, double pad, std::uint32_t across) {
    std::mt19937 random(seed);
    std::uniform_real_distribution<double> position(-60, 60), size(0.05, 12);
    Lists lists{.pad = pad, .across = across};
    for (int i = 0; i < 400; ++i) {
        const glm::dvec3 lo(position(random), position(random), position(random));
        lists.boxes.push_back({lo, lo + glm::dvec3(size(random), size(random), size(random))});
    }
    lists.lights = {glm::dvec3(0.5, -3, 2), glm::dvec3(40, 41, -39),
                    (lists.boxes[7].lo + lists.boxes[7].hi) * 0.5};
    lists.cells = buildLightCells(lists.boxes, lists.lights, pad, across, 5, std::size_t(1) << 22);
    return lists;
}

// The points the segments end at: random ones, and those whose direction from the light lies on
// a face's edge or corner, on an axis, or very near the light, where lightCellOf's rounding picks
// the cell or the face.
std::vector<glm::vec3> pointsAround(glm::vec3 light, std::uint32_t seed) {
    std::mt19937 random(seed);
    std::uniform_real_distribution<float> position(-70, 70), tiny(-1e-3f, 1e-3f);
    std::vector<glm::vec3> points;
    for (int i = 0; i < 3000; ++i)
        points.push_back(glm::vec3(position(random), position(random), position(random)));
    for (int i = 0; i < 2000; ++i) {
        const float a = position(random), b = position(random);
        const glm::vec3 edges[] = {{a, a, b}, {a, -a, b}, {a, b, a}, {b, a, -a}, {a, a, a},
                                   {a, -a, a}, {a, 0, 0}, {0, a, b}};
        for (const glm::vec3& e : edges) points.push_back(light + e * (1 + tiny(random)));
        points.push_back(light + glm::vec3(tiny(random), tiny(random), tiny(random)));
    }
    return points;
}

TEST(LightCells, EveryBoxASegmentMeetsIsInItsCellNoFartherThanThePoint) {
    for (const double pad : {0.0, 0.75}) {
        const Lists lists = randomLists(11, pad, 16);
        ASSERT_EQ(lists.cells.across, 16u);
        const std::size_t perLight = 6 * 16 * 16;
        ASSERT_EQ(lists.cells.entries.size(), lists.cells.entries[lists.lights.size() * perLight].sphere - 5);
        std::size_t checked = 0, listed = 0, queries = 0;
        for (std::uint32_t j = 0; j < lists.lights.size(); ++j) {
            const glm::vec3 light(lists.lights[j]);
            for (const glm::vec3 p : pointsAround(light, 100 + j)) {
                const glm::vec3 fromLight = p - light;  // as the kernels work it out
                if (fromLight == glm::vec3(0.0f)) continue;
                const std::uint32_t c = gpu::lightCellOf(j, fromLight, 16);
                ASSERT_LT(c, lists.lights.size() * perLight);
                const std::uint32_t first = lists.cells.entries[c].sphere - 5;
                const std::uint32_t end = lists.cells.entries[c + 1].sphere - 5;
                std::vector<float> nearOf(lists.boxes.size(), -1);
                for (std::uint32_t i = first; i < end; ++i) {
                    const gpu::GpuCellEntry& e = lists.cells.entries[i];
                    nearOf[e.sphere] = e.nearZ;
                    if (i > first) {
                        ASSERT_LE(lists.cells.entries[i - 1].nearZ, e.nearZ);
                    }
                }
                const double length = glm::length(glm::dvec3(p) - lists.lights[j]);
                for (std::uint32_t k = 0; k < lists.boxes.size(); ++k) {
                    if (!meets(grown(lists.boxes[k], pad), lists.lights[j], glm::dvec3(p))) continue;
                    ++checked;
                    ASSERT_GE(nearOf[k], 0.0f) << "box " << k << " missing from light " << j
                                               << "'s cell " << c << " for point " << p.x << ", "
                                               << p.y << ", " << p.z;
                    EXPECT_LE(double(nearOf[k]), length) << "box " << k;
                }
                listed += end - first;
                ++queries;
            }
        }
        EXPECT_GT(checked, 10000u);  // the segments meet boxes often enough to tell
        // And the lists are short: a cell holds a few percent of the boxes, not all of them.
        EXPECT_LT(double(listed) / double(queries), 0.1 * double(lists.boxes.size())) << pad;
    }
}

TEST(LightCells, ABoxThatEndsJustShortOfACellsEdgeIsInTheNextCellToo) {
    // Boxes on the +z face whose last direction lies a hair short of where a column ends (its
    // x / z just below the edge, where the face's columns are narrowest in float: x / z near
    // -1), and points seen through that last direction: the float direction rounds onto the
    // edge, into the next column, which must list the box too.
    std::mt19937 random(13);
    std::uniform_real_distribution<double> unit(0, 1);
    const glm::dvec3 light(glm::vec3(0.1f, 0.3f, -0.7f));  // a float, as the kernels hold it
    std::vector<Box> boxes;
    std::vector<glm::vec3> points;
    for (int i = 0; i < 2000; ++i) {
        const double edge = -1 + 2.0 * (1 + i % 4) / 64;  // where column 1 + i % 4 starts
        const double far = 5 + 50 * unit(random), y = -far * 0.5 * unit(random);
        const double x = (edge - 3e-8 * unit(random)) * far;
        boxes.push_back({light + glm::dvec3(x - 3, y, far * 0.5), light + glm::dvec3(x, y + 1, far)});
        points.push_back(glm::vec3(light + glm::dvec3(x, y + 0.5, far) * (1 + 0.5 * unit(random))));
    }
    const std::vector<glm::dvec3> lights{light};
    const LightCells cells = buildLightCells(boxes, lights, 0, 64, 0, std::size_t(1) << 22);
    std::size_t met = 0, missing = 0;
    for (std::uint32_t k = 0; k < boxes.size(); ++k) {
        if (!meets(boxes[k], light, glm::dvec3(points[k]))) continue;
        ++met;
        const std::uint32_t c = gpu::lightCellOf(0, points[k] - glm::vec3(light), 64);
        const auto begin = cells.entries.begin();
        if (std::find_if(begin + cells.entries[c].sphere, begin + cells.entries[c + 1].sphere,
                         [&](const gpu::GpuCellEntry& e) { return e.sphere == k; }) ==
            begin + cells.entries[c + 1].sphere)
            ++missing;
    }
    EXPECT_GT(met, 200u);
    EXPECT_EQ(missing, 0u) << "of " << met;
}

TEST(LightCells, AListHoldsEachBoxOnceAtItsDistanceFromTheLight) {
    const Lists lists = randomLists(12, 0.5, 8);
    const std::size_t cells = lists.lights.size() * 6 * 8 * 8;
    for (std::size_t c = 0; c < cells; ++c) {
        std::vector<bool> seen(lists.boxes.size(), false);
        for (std::uint32_t i = lists.cells.entries[c].sphere - 5; i < lists.cells.entries[c + 1].sphere - 5; ++i) {
            const gpu::GpuCellEntry& e = lists.cells.entries[i];
            ASSERT_FALSE(seen[e.sphere]) << "cell " << c;
            seen[e.sphere] = true;
            // The distance of the grown box from the light, rounded down.
            const Box box = grown(lists.boxes[e.sphere], 0.5);
            const glm::dvec3 light = lists.lights[c / (6 * 8 * 8)];
            const glm::dvec3 nearest = glm::clamp(light, box.lo, box.hi);
            const double distance = glm::length(nearest - light);
            EXPECT_LE(double(e.nearZ), distance);
            EXPECT_GT(double(e.nearZ), distance - 1e-5 * (1 + distance));
        }
    }
    // The light inside box 7 sees it in every cell of its cube, at distance 0.
    for (std::size_t c = 2 * 6 * 64; c < cells; ++c) {
        const auto begin = lists.cells.entries.begin();
        EXPECT_NE(std::find_if(begin + lists.cells.entries[c].sphere - 5,
                               begin + lists.cells.entries[c + 1].sphere - 5,
                               [](const gpu::GpuCellEntry& e) { return e.sphere == 7 && e.nearZ == 0; }),
                  begin + lists.cells.entries[c + 1].sphere - 5)
            << "cell " << c;
    }
}

TEST(LightCells, TooManyEntriesBuildNone) {
    const std::vector<Box> boxes(10, Box{glm::dvec3(-1), glm::dvec3(1)});  // each around the light
    const std::vector<glm::dvec3> lights{glm::dvec3(0)};
    const std::size_t table = 6 * 4 * 4 + 1;
    EXPECT_EQ(buildLightCells(boxes, lights, 0, 4, 0, table + 10 * 96).entries.size(), table + 960);
    const LightCells over = buildLightCells(boxes, lights, 0, 4, 0, table + 10 * 96 - 1);
    EXPECT_EQ(over.across, 0u);
    EXPECT_TRUE(over.entries.empty());
    EXPECT_EQ(buildLightCells(boxes, lights, 0, 64, 0, 6 * 64 * 64).across, 0u);  // the table alone
}

}  // namespace
}  // namespace rt
