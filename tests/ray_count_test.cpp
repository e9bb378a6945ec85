// host/cpu/ray_count.h: every ray the CPU backend traces, counted (RenderReport::raysTraced).
// One sphere lit from far down the view axis: every pixel's primary ray, and at each pixel the
// sphere covers one shadow ray (the light faces every point a ray can hit, nothing blocks it)
// and, where the material reflects, one reflected ray (back out towards the viewer, hitting
// nothing). The pixels it covers are the ones the light makes bright, read off the image.
#include "support.h"

#include "cpu/cpu_backend.h"

#include <gtest/gtest.h>

namespace rt {
namespace {

Scene oneLitSphere(float reflection) {
    Scene scene;
    scene.source = "ray-count";
    scene.width = 48;
    scene.height = 32;
    scene.materials.push_back({.diffuse = {1, 1, 1}, .reflection = reflection});
    scene.spheres.push_back({.center = {20.5, 15.25, 0}, .radius = 12, .materialId = 0});
    scene.lights.push_back({.position = {20.5, 15.25, -1e6}, .intensity = {1, 1, 1}});
    return scene;
}

std::uint64_t litPixels(const Image& image) {
    std::uint64_t lit = 0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) lit += image.at(x, y).r > 0;
    return lit;
}

struct Counted {
    Image image;
    RenderReport report;
};

Counted render(Backend& backend, const Scene& scene, Method method, Sampling sampling = {}) {
    Counted counted;
    counted.image = backend.render(scene, {.method = method, .sampling = sampling}, counted.report);
    return counted;
}

class RayCount : public testing::TestWithParam<Method> {};

TEST_P(RayCount, IsEachPixelsPrimaryRayAndALitPixelsShadowAndReflectedRays) {
    for (const float reflection : {0.0f, 0.5f}) {
        const Scene scene = oneLitSphere(reflection);
        const Counted counted = render(test::cpu(), scene, GetParam());
        const std::uint64_t pixels = std::uint64_t(scene.width) * std::uint64_t(scene.height);
        const std::uint64_t lit = litPixels(counted.image);
        ASSERT_GT(lit, 300u) << "the sphere covers about 450 pixels";
        ASSERT_LT(lit, pixels / 2);
        const std::uint64_t perLitPixel = reflection > 0 ? 2 : 1;
        EXPECT_EQ(counted.report.primaryRays, pixels) << reflection;
        EXPECT_EQ(counted.report.raysTraced, pixels + perLitPixel * lit) << reflection;
    }
}

INSTANTIATE_TEST_SUITE_P(Methods, RayCount,
                         testing::Values(Method::seed, Method::robust, Method::float64),
                         [](const auto& info) { return std::string(methodInfo(info.param).name == "double" ? "float64" : methodInfo(info.param).name); });

// Each thread counts its own rays: two threads add up to what one counts.
TEST(RayCountThreads, TwoThreadsCountWhatOneDoes) {
    const Scene scene = oneLitSphere(0.5f);
    for (const Method method : {Method::seed, Method::automatic}) {
        const Counted one = render(*makeCpuBackend(1), scene, method, {.adaptive = true});
        const Counted two = render(*makeCpuBackend(2), scene, method, {.adaptive = true});
        EXPECT_EQ(one.image, two.image);
        EXPECT_GT(one.report.refinedPixels, 0u) << "the silhouette's pixels get more samples";
        EXPECT_GT(one.report.raysTraced, one.report.primaryRays);
        EXPECT_EQ(two.report.raysTraced, one.report.raysTraced) << methodInfo(method).name;
    }
}

// The kernel counts primary rays alone; the GPU backend says nothing of the rest.
TEST(RayCountGpu, TheGpuBackendCountsNoRaysButPrimaryOnes) {
    const Scene scene = oneLitSphere(0.5f);
    const Counted gpu = render(test::gpu(), scene, Method::seed);
    EXPECT_EQ(gpu.report.primaryRays, std::uint64_t(scene.width) * std::uint64_t(scene.height));
    EXPECT_EQ(gpu.report.raysTraced, 0u);
}

}  // namespace
}  // namespace rt
