// host/scene/prepare.cpp: the start plane, the rebased frame and the bound on what further
// bounces can add.
#include "scene/prepare.h"
#include "scene/random_scene.h"

#include <gtest/gtest.h>

#include <cmath>

namespace rt {
namespace {

Scene twoSpheres() {
    Scene scene;
    scene.width = 100;
    scene.height = 100;
    scene.materials.push_back({.diffuse = {0.5, 0.25, 1.0}, .reflection = 0.75});
    scene.materials.push_back({.diffuse = {1.0, 0.5, 0.0}, .reflection = 0.5});
    scene.spheres.push_back({.center = {50, 50, 300}, .radius = 20, .materialId = 0});
    scene.spheres.push_back({.center = {10, 90, 1e6}, .radius = 5, .materialId = 1});
    scene.lights.push_back({.position = {0, 0, -100}, .intensity = {1, 2, 0.5}});
    scene.lights.push_back({.position = {0, 0, -100}, .intensity = {1, 1, 1}});
    return scene;
}

TEST(Prepare, TheStartPlaneLiesJustInFrontOfTheNearestSphere) {
    // The near sphere's front is at z = 280; the margin is 1 plus 1e-6 of the deepest sphere
    // the image can show (the small one at z = 1e6 lies within the image's rectangle).
    EXPECT_DOUBLE_EQ(startPlane(twoSpheres()), 280 - 1 - 1e-6 * (1e6 + 5));
}

TEST(Prepare, ASphereNoPrimaryRayCanMeetDoesNotMoveTheStartPlane) {
    Scene scene = twoSpheres();
    // Far in front, but 10 beside the image's rectangle with a radius of 9.
    scene.spheres.push_back({.center = {-0.5 - 10, 50, -5000}, .radius = 9, .materialId = 0});
    EXPECT_EQ(startPlane(scene), startPlane(twoSpheres()));
    // Its radius grown to 11, its edge reaches the rectangle and the plane comes forward.
    scene.spheres.back().radius = 11;
    EXPECT_LT(startPlane(scene), -5000);
}

TEST(Prepare, TheRebasedFramePutsTheStartPlaneAtZero) {
    const Scene scene = twoSpheres();
    const SceneBuffers buffers = prepareReference<float>(scene);
    EXPECT_EQ(buffers.startPlane, startPlane(scene));
    EXPECT_FLOAT_EQ(buffers.spheres[0].center.z, float(300 - buffers.startPlane));
    EXPECT_FLOAT_EQ(buffers.lights[0].position.z, float(-100 - buffers.startPlane));
    EXPECT_EQ(buffers.spheres[0].center.x, 50.0f);  // x and y stay pixel coordinates
    EXPECT_EQ(buffers.maxBounces, RT_MAX_BOUNCES);
}

TEST(Prepare, RobustKeepsItsSpheresInDoubleTooInItsOwnOrder) {
    // With a tree the spheres come in its leaf order; the double copies (for primary rays,
    // host/cpu/primary_hit.h) follow it, each the scene's sphere rebased in double.
    const Scene scene = randomScene({.seed = 3, .spheres = 40, .width = 64, .height = 48});
    const SceneBuffers buffers = prepareReference<float>(scene, Accel::cells);
    ASSERT_FALSE(buffers.nodes.empty());
    ASSERT_EQ(buffers.exactSpheres.size(), buffers.spheres.size());
    bool reordered = false;
    for (std::size_t k = 0; k < buffers.spheres.size(); ++k) {
        const gpu::GpuSphereF64& exact = buffers.exactSpheres[k];
        const Sphere& written = scene.spheres[buffers.spheres[k].order];
        reordered |= buffers.spheres[k].order != k;
        EXPECT_EQ(exact.order, buffers.spheres[k].order);
        EXPECT_EQ(exact.materialId, written.materialId);
        EXPECT_EQ(exact.center, written.center - glm::dvec3(0, 0, buffers.startPlane));
        EXPECT_EQ(exact.radius, written.radius);
        EXPECT_EQ(glm::vec3(exact.center), buffers.spheres[k].center);
    }
    EXPECT_TRUE(reordered);
    // Without a tree too (the bytes must not depend on it); below primaryInDoubleFrom, none.
    EXPECT_EQ(prepareReference<float>(scene, Accel::none).exactSpheres.size(), scene.spheres.size());
    Scene few = scene;
    few.spheres.resize(primaryInDoubleFrom - 1);
    EXPECT_TRUE(prepareReference<float>(few, Accel::cells).exactSpheres.empty());
    EXPECT_TRUE(prepareReference<double>(scene).exactSpheres.empty());
    EXPECT_TRUE(prepareSeed(scene).exactSpheres.empty());
}

TEST(Prepare, TheRemainingBoundIsLightTimesBrightestDiffuseOverOneMinusTheMaxReflection) {
    // Lights sum to (2, 3, 1.5), the brightest diffuse is (1, 0.5, 1), reflections at most 0.75.
    const glm::vec3 bound = prepareReference<double>(twoSpheres()).remainingBound;
    EXPECT_NEAR(bound.r, 2 * 1.0 / 0.25, 1e-5);
    EXPECT_NEAR(bound.g, 3 * 0.5 / 0.25, 1e-5);
    EXPECT_NEAR(bound.b, 1.5 * 1.0 / 0.25, 1e-5);
    EXPECT_GE(bound.r, 8.0f);  // rounded up, never down
}

TEST(Prepare, APerfectMirrorLeavesNoBound) {
    Scene scene = twoSpheres();
    scene.materials[1].reflection = 1;
    EXPECT_TRUE(std::isinf(prepareReference<float>(scene).remainingBound.g));
}

TEST(Prepare, SeedKeepsTheTutorialsCoordinates) {
    const SceneBuffers buffers = prepareSeed(twoSpheres());
    EXPECT_EQ(buffers.spheres[1].center.z, 1e6f);
    EXPECT_EQ(buffers.lights[0].intensity.g, 2.0f);
}

}  // namespace
}  // namespace rt
