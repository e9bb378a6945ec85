// host/cpu/traversal.h, the twin of shaders/traversal.glsl: beyondReach may skip a node only
// where no exact ray its growth allows (an origin within the origin's error, a unit direction
// within `slope` of the float one) meets the box. Random rays and boxes from a fixed seed; for
// every box skipped, exact rays sampled on the edge of what the growth allows, met with the box
// in double.
#include "cpu/traversal.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>

namespace rt::cpu {
namespace {

// Uniform in [lo, hi) from mt19937's own output (fixed by the standard, unlike distributions).
double uniform(std::mt19937& random, double lo, double hi) {
    return lo + (hi - lo) * (double(random()) / 4294967296.0);
}

glm::dvec3 inUnitBall(std::mt19937& random) {
    for (;;) {
        const glm::dvec3 v(uniform(random, -1, 1), uniform(random, -1, 1), uniform(random, -1, 1));
        if (glm::dot(v, v) <= 1.0 && glm::dot(v, v) > 1e-6) return v;
    }
}

glm::dvec3 onUnitSphere(std::mt19937& random) { return glm::normalize(inUnitBall(random)); }

// Whether the ray origin + s dir meets the box [lo, hi] at some s >= 0 (the slab test, in double).
bool meets(glm::dvec3 origin, glm::dvec3 dir, glm::dvec3 lo, glm::dvec3 hi) {
    double enter = 0.0, leave = INFINITY;
    for (int a = 0; a < 3; ++a) {
        if (dir[a] == 0.0) {
            if (origin[a] < lo[a] || origin[a] > hi[a]) return false;
            continue;
        }
        const double t0 = (lo[a] - origin[a]) / dir[a], t1 = (hi[a] - origin[a]) / dir[a];
        enter = std::max(enter, std::min(t0, t1));
        leave = std::min(leave, std::max(t0, t1));
    }
    return enter <= leave;
}

TEST(BeyondReach, SkipsNoBoxAnExactRayCanMeet) {
    std::mt19937 random(41);
    int skipped = 0, wideSkipped = 0;
    for (int trial = 0; trial < 20000; ++trial) {
        const glm::dvec3 origin(uniform(random, -200, 200), uniform(random, -200, 200),
                                uniform(random, -200, 200));
        const glm::dvec3 dir = onUnitSphere(random);
        const double slope = RT_WIDE_SLOPE * std::exp2(uniform(random, 0.01, 5.5));  // to 2.8
        const double originError = uniform(random, 0.0, 2.0);
        // The growth's model is first order: base holds the origin's error, and slope times it
        // (a product of two errors) as well, for a fair test of the reach alone.
        const BoxGrowth growth{float((1.0 + slope) * originError + 1e-3), float(slope), 1e4f,
                               glm::vec3(dir), true};
        const glm::dvec3 centre = origin + glm::dvec3(uniform(random, -300, 300),
                                                      uniform(random, -300, 300),
                                                      uniform(random, -300, 300));
        const glm::dvec3 half(uniform(random, 0.05, 40), uniform(random, 0.05, 40),
                              uniform(random, 0.05, 40));
        const gpu::GpuNode node{.lo = glm::vec3(centre - half), .hi = glm::vec3(centre + half)};
        const glm::vec3 o(origin);
        const glm::vec2 span =
            boxSpan(node, o, safeInverse(glm::vec3(dir)), nodeMargin(node, o, growth));
        if (span.x > span.y || !beyondReach(node, o, span.y, growth)) continue;
        ++skipped;
        if (slope >= 1.0) ++wideSkipped;
        for (int k = 0; k < 200; ++k) {
            const glm::dvec3 exactOrigin = glm::dvec3(o) + originError * onUnitSphere(random);
            // A direction on the edge of the cone: the float one moved by slope, made unit.
            const glm::dvec3 exactDir = glm::normalize(glm::dvec3(glm::vec3(dir)) + slope * onUnitSphere(random));
            if (glm::length(exactDir - glm::dvec3(glm::vec3(dir))) > slope) continue;
            ASSERT_FALSE(meets(exactOrigin, exactDir, glm::dvec3(node.lo), glm::dvec3(node.hi)))
                << "trial " << trial << ": a skipped box met by an exact ray (slope " << slope
                << ", origin error " << originError << ")";
        }
    }
    // Enough of them skipped for the test to say something, some at slopes of 1 or more (where
    // only the first of beyondReach's two tests may skip): 4175 and 6 with this seed.
    EXPECT_GT(skipped, 2000);
    EXPECT_GT(wideSkipped, 0);
}

}  // namespace
}  // namespace rt::cpu
