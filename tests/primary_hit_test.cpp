// host/cpu/primary_hit.cpp (and shaders/primary_hit.glsl through the GPU backend): robust's
// primary rays met in double, against the double variant's own walk over its own buffers.
#include "cpu/primary_hit.h"
#include "scene/random_scene.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

namespace rt {
namespace {

using Exact = cpu::Reference<double>;
using Robust = cpu::Reference<float>;

// The double variant's primary hit, point and normal at `position`, over its own buffers.
struct DoubleHit {
    Exact::HitR hit;
    bool doubt = false;
    glm::dvec3 point{0.0}, normal{0.0};
};

DoubleHit doubleHit(const SceneBuffers64& buffers, glm::vec2 position) {
    DoubleHit d;
    const Exact::RayR ray{glm::dvec3(position.x, position.y, 0.0), {0, 0, 1}, 0, 0};
    Exact::closestHit(buffers, std::span(buffers.spheres), ray, true, -1, false, false, true,
                      false, d.hit, d.doubt);
    if (d.hit.sphere < 0) return d;
    d.point = ray.origin + d.hit.t * ray.dir;
    d.normal = Exact::normalizeR(d.point - buffers.spheres[std::size_t(d.hit.sphere)].center);
    return d;
}

TEST(PrimaryHit, MeetsTheSphereDoubleMeetsWithTheNormalAndPointWithinTheirBounds) {
    // A dense scene (a tree and cells, the spheres in another order than double's buffers) at
    // every pixel centre and a quarter pixel beside it: the same sphere as double's own walk,
    // and its point and normal within the bounds handed on, save where either doubts.
    const Scene scene = randomScene({.seed = 7, .spheres = 300, .width = 160, .height = 120});
    const SceneBuffers robust = prepareReference<float>(scene, Accel::cells);
    const SceneBuffers64 reference = prepareReference<double>(scene, Accel::cells);
    ASSERT_NE(robust.cellColumns, 0u);
    int hits = 0, doubts = 0;
    for (int y = 0; y < scene.height; ++y)
        for (int x = 0; x < scene.width; ++x)
            for (const glm::vec2 position : {glm::vec2(x, y), glm::vec2(x + 0.25f, y - 0.25f)}) {
                Robust::HitR hit;
                bool doubt = false;
                glm::vec3 point, n;
                float pointError = 0, nError = 0;
                cpu::closestPrimaryHit(robust, position, true, false, hit, doubt, point, n,
                                       pointError, nError);
                const DoubleHit d = doubleHit(reference, position);
                if (doubt || d.doubt) {
                    ++doubts;
                    continue;
                }
                ASSERT_EQ(hit.sphere < 0, d.hit.sphere < 0) << x << ", " << y;
                if (hit.sphere < 0) continue;
                ++hits;
                ASSERT_EQ(robust.spheres[std::size_t(hit.sphere)].order,
                          reference.spheres[std::size_t(d.hit.sphere)].order)
                    << x << ", " << y;
                EXPECT_LE(glm::length(glm::dvec3(point) - d.point), double(pointError)) << x << ", " << y;
                EXPECT_LE(glm::length(glm::dvec3(n) - d.normal), double(nError)) << x << ", " << y;
            }
    EXPECT_GT(hits, scene.width * scene.height / 4);
    EXPECT_LT(doubts, 10);  // double doubts only at exact ties and grazes (none here, as it happens)
}

TEST(PrimaryHit, AGlancingHitHandsOnAFewUnitsInTheLastPlaceNotFloatsRootError) {
    // 0.01 inside the silhouette of a radius-40 sphere 1e4 deep the chord is short (the slope
    // r / halfChord is 45): float's own hit moves by its displacement times that slope, while
    // the hit in double, rounded once, is off by about u |point|.
    Scene scene;
    scene.width = 100;
    scene.height = 100;
    scene.materials.push_back({.diffuse = {1, 1, 1}, .reflection = 0.5});
    scene.spheres.push_back({.center = {50.25, 50, 1e4}, .radius = 40, .materialId = 0});
    scene.lights.push_back({.position = {0, 0, 0}, .intensity = {1, 1, 1}});
    const SceneBuffers buffers = prepareReference<float>(scene);
    const glm::vec2 position(50.25f + 39.99f, 50.0f);
    Robust::HitR hit;
    bool doubt = true;
    glm::vec3 point, n;
    float pointError = 0, nError = 0;
    cpu::closestPrimaryHit(buffers, position, true, false, hit, doubt, point, n, pointError,
                           nError);
    ASSERT_EQ(hit.sphere, 0);
    EXPECT_FALSE(doubt);
    const float u = Robust::roundoff;
    EXPECT_LE(pointError, 3 * u * Robust::sizeR(point));
    EXPECT_LE(nError, 3 * u);

    Robust::HitR floatHit;
    bool floatDoubt = true;
    Robust::closestHit(buffers, std::span(buffers.spheres),
                       {glm::vec3(position, 0.0f), {0, 0, 1}, 0.0f, 0.0f}, true, -1, false, false,
                       true, false, floatHit, floatDoubt);
    ASSERT_EQ(floatHit.sphere, 0);
    EXPECT_GT(floatHit.tError, 10 * pointError);
}

}  // namespace
}  // namespace rt
