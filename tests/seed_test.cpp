// host/cpu/seed.cpp and shaders/seed.glsl against answers worked out by hand: the silhouette
// of one sphere pixel by pixel, and its Lambert shading at chosen pixels.
#include "support.h"

#include <gtest/gtest.h>

#include <cmath>

namespace rt {
namespace {

// One white sphere, one white light straight in front of it. The sphere sits at z = -900,
// 100 in front of the ray origin, so the naive discriminant's B * B is only 1e4 and float
// rounds it to 0.001; the centre (32.5, 32.25) keeps every pixel's squared distance from the
// axis at least 0.1875 away from r * r = 400, far beyond that rounding.
constexpr double cx = 32.5, cy = 32.25, cz = -900, radius = 20;
constexpr double lx = 30, ly = 40, lz = -1100;

// With the light far down the view axis instead, every point the rays hit faces it: the
// dimmest covered pixel has |n.z| >= sqrt(0.1875) / 20, a Lambert value of 5.5 steps.
Scene oneSphereLitFromTheViewer() {
    Scene scene;
    scene.source = "one-sphere";
    scene.width = 64;
    scene.height = 64;
    scene.materials.push_back({.diffuse = {1, 1, 1}, .reflection = 0});
    scene.spheres.push_back({.center = {cx, cy, cz}, .radius = radius, .materialId = 0});
    scene.lights.push_back({.position = {cx, cy, -1e6}, .intensity = {1, 1, 1}});
    return scene;
}

Scene oneSphere() {
    Scene scene = oneSphereLitFromTheViewer();
    scene.lights[0].position = {lx, ly, lz};
    return scene;
}

bool covered(int x, int y) { return (x - cx) * (x - cx) + (y - cy) * (y - cy) <= radius * radius; }

// Lambert at the front of the sphere under pixel (x, y), in exact arithmetic.
double lambert(int x, int y) {
    const double dx = x - cx, dy = y - cy, dz = -std::sqrt(radius * radius - dx * dx - dy * dy);
    const double hx = x, hy = y, hz = cz + dz;  // the hit point
    const double toLight[3] = {lx - hx, ly - hy, lz - hz};
    const double length = std::sqrt(toLight[0] * toLight[0] + toLight[1] * toLight[1] +
                                    toLight[2] * toLight[2]);
    return (dx * toLight[0] + dy * toLight[1] + dz * toLight[2]) / (radius * length);
}

class SeedAnalytic : public testing::TestWithParam<bool> {
protected:
    Image image(const Scene& scene) {
        return test::render(GetParam() ? test::gpu() : test::cpu(), scene);
    }
};

TEST_P(SeedAnalytic, SilhouetteIsExactlyThePixelsInsideTheCircle) {
    const Image img = image(oneSphereLitFromTheViewer());
    int inside = 0;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            const Rgb8 p = img.at(x, y);
            const bool lit = (p.r | p.g | p.b) != 0;
            EXPECT_EQ(lit, covered(x, y)) << "pixel " << x << ", " << y;
            if (covered(x, y)) {
                EXPECT_GE(p.r, 5) << "pixel " << x << ", " << y;
            }
            inside += covered(x, y);
        }
    EXPECT_GT(inside, 1200);  // pi * 400 = 1257: the mask is not degenerate
}

TEST_P(SeedAnalytic, LambertMatchesTheHandComputedValue) {
    const Image img = image(oneSphere());
    int checked = 0;
    for (auto [x, y] : {std::pair{32, 32}, {30, 40}, {45, 30}, {20, 20}, {50, 35}, {32, 51}}) {
        ASSERT_TRUE(covered(x, y));
        const double exact = std::min(lambert(x, y) * 255, 255.0);
        // float carries ~7 digits: a value within 0.01 of a whole step may round either way.
        if (exact - std::floor(exact) < 0.01 || exact - std::floor(exact) > 0.99) continue;
        ++checked;
        EXPECT_EQ(img.at(x, y).r, int(exact)) << "pixel " << x << ", " << y << " exact " << exact;
        EXPECT_EQ(img.at(x, y).g, img.at(x, y).r);
        EXPECT_EQ(img.at(x, y).b, img.at(x, y).r);
    }
    EXPECT_GE(checked, 5);
}

TEST_P(SeedAnalytic, ASphereBetweenPointAndLightCastsAShadow) {
    // The hit point under pixel (45, 30) is (45, 30, -915.45); the light is at (30, 40, -1100).
    // A blocker of radius 2 at their midpoint hides the light from that point, while in the
    // view it only covers the pixels within 2 of (37.5, 35), far from (45, 30).
    Scene scene = oneSphere();
    const Image lit = image(scene);
    scene.spheres.push_back({.center = {37.5, 35, -1007.7}, .radius = 2, .materialId = 0});
    const Image shadowed = image(scene);
    EXPECT_GT(lit.at(45, 30).r, 100);
    EXPECT_EQ(shadowed.at(45, 30), (Rgb8{0, 0, 0}));
    EXPECT_GT(shadowed.at(37, 35).r, 0);  // the blocker itself, lit from the front
    EXPECT_EQ(shadowed.at(20, 20), lit.at(20, 20));  // elsewhere nothing changes
}

INSTANTIATE_TEST_SUITE_P(Backends, SeedAnalytic, testing::Values(false, true),
                         [](const testing::TestParamInfo<bool>& info) {
                             return info.param ? "gpu" : "cpu";
                         });

}  // namespace
}  // namespace rt
