// host/cpu/primary_hit.cpp (and shaders/primary_hit.glsl through the GPU backend): robust's
// primary hits again in double, against the double variant's own walk over its own buffers.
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
    Exact::closestHit(buffers, ray, true, -1, false, false, true, false, d.hit, d.doubt);
    if (d.hit.sphere < 0) return d;
    d.point = ray.origin + d.hit.t * ray.dir;
    d.normal = Exact::normalizeR(d.point - buffers.spheres[std::size_t(d.hit.sphere)].center);
    return d;
}

// Float's primary hit at `position`, and its surface again in double where float is sure.
struct FloatHit {
    Robust::HitR hit;
    bool doubt = false, exact = false;
    glm::vec3 point{0.0f}, n{0.0f};
    float pointError = 0, nError = 0;
};

FloatHit floatHit(const SceneBuffers& buffers, glm::vec2 position) {
    FloatHit f;
    Robust::closestHit(buffers, {glm::vec3(position, 0.0f), {0, 0, 1}, 0.0f, 0.0f}, true, -1,
                       false, false, true, false, f.hit, f.doubt);
    if (f.hit.sphere >= 0 && !buffers.exactSpheres.empty())
        f.exact = cpu::exactPrimarySurface(buffers, position, f.hit, f.point, f.n, f.pointError,
                                           f.nError);
    return f;
}

TEST(PrimaryHit, TheSurfaceInDoubleIsDoublesOwnWithinTheBoundsHandedOn) {
    // A dense scene (a tree and cells, the spheres in another order than double's buffers) at
    // every pixel centre and a quarter pixel beside it: where float is sure of its sphere, it is
    // double's, and the point and normal handed on lie within their bounds of double's own.
    const Scene scene = randomScene({.seed = 7, .spheres = 300, .width = 160, .height = 120});
    const SceneBuffers robust = prepareReference<float>(scene, Accel::cells);
    const SceneBuffers64 reference = prepareReference<double>(scene, Accel::cells);
    ASSERT_NE(robust.cellColumns, 0u);
    int hits = 0, doubts = 0;
    for (int y = 0; y < scene.height; ++y)
        for (int x = 0; x < scene.width; ++x)
            for (const glm::vec2 position : {glm::vec2(x, y), glm::vec2(x + 0.25f, y - 0.25f)}) {
                const FloatHit f = floatHit(robust, position);
                const DoubleHit d = doubleHit(reference, position);
                if (f.doubt || d.doubt) {
                    ++doubts;
                    continue;
                }
                ASSERT_EQ(f.hit.sphere < 0, d.hit.sphere < 0) << x << ", " << y;
                if (f.hit.sphere < 0) continue;
                ++hits;
                ASSERT_TRUE(f.exact) << x << ", " << y;
                ASSERT_EQ(robust.spheres[std::size_t(f.hit.sphere)].order,
                          reference.spheres[std::size_t(d.hit.sphere)].order)
                    << x << ", " << y;
                EXPECT_LE(glm::length(glm::dvec3(f.point) - d.point), double(f.pointError))
                    << x << ", " << y;
                EXPECT_LE(glm::length(glm::dvec3(f.n) - d.normal), double(f.nError))
                    << x << ", " << y;
            }
    EXPECT_GT(hits, scene.width * scene.height / 4);
    EXPECT_LT(doubts, scene.width * scene.height / 50);  // float is sure of most primary hits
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
    // Copies of the sphere far below the image, for primaryInDoubleFrom (host/scene/prepare.h).
    for (std::size_t k = 1; k < primaryInDoubleFrom; ++k)
        scene.spheres.push_back({.center = {50, -1e3 * double(k), 1e4}, .radius = 1, .materialId = 0});
    const SceneBuffers buffers = prepareReference<float>(scene);
    ASSERT_FALSE(buffers.exactSpheres.empty());
    const FloatHit f = floatHit(buffers, glm::vec2(50.25f + 39.99f, 50.0f));
    ASSERT_GE(f.hit.sphere, 0);
    ASSERT_EQ(buffers.spheres[std::size_t(f.hit.sphere)].order, 0u);
    EXPECT_FALSE(f.doubt);
    ASSERT_TRUE(f.exact);
    const float u = Robust::roundoff;
    EXPECT_LE(f.pointError, 3 * u * Robust::sizeR(f.point));
    EXPECT_LE(f.nError, 3 * u);
    EXPECT_GT(f.hit.tError, 10 * f.pointError);
}

}  // namespace
}  // namespace rt
