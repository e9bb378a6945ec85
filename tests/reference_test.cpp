// host/cpu/reference.h (and shaders/reference.glsl through the GPU backend): the exact rules of
// the reference semantics, against answers worked out by hand.
#include "cpu/reference.h"
#include "cpu/sampling.h"
#include "cpu/seed.h"
#include "scene/parse.h"
#include "support.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace rt {
namespace {

using Exact = cpu::Reference<double>;
using Robust = cpu::Reference<float>;

Exact::Sphere sphereAt(glm::dvec3 centre, double radius) {
    return {.center = centre, .radius = radius, .materialId = 0};
}

TEST(Reference, AGrazingRayHitsAtTheHandComputedDistance) {
    // A ray along z, 1e-6 inside the silhouette of a radius-10 sphere 100 ahead: it meets the
    // sphere at t = 100 - sqrt(r^2 - offset^2), a chord of only 2 * 0.00447.
    const double offset = 10 - 1e-6;
    const Exact::RayR ray{{offset, 0, -100}, {0, 0, 1}, 0, 0};
    Exact::RootsR roots;
    ASSERT_TRUE(Exact::sphereRoots(ray, sphereAt({0, 0, 0}, 10), roots));
    const double halfChord = std::sqrt(10.0 * 10.0 - offset * offset);
    EXPECT_TRUE(roots.hit);
    EXPECT_NEAR(roots.tNear, 100 - halfChord, 1e-12);
    EXPECT_NEAR(roots.tFar, 100 + halfChord, 1e-12);
    // 1e-6 outside, it misses.
    const Exact::RayR outside{{10 + 1e-6, 0, -100}, {0, 0, 1}, 0, 0};
    EXPECT_FALSE(Exact::sphereRoots(outside, sphereAt({0, 0, 0}, 10), roots) && roots.hit);
}

TEST(Reference, FloatResolvesTheSameGrazingRayWhereTheNaiveDiscriminantCannot) {
    // The same geometry 1000 ahead, 1e-3 inside: the chord is 2 * 0.1414. robust's
    // (r - |l|)(r + |l|) keeps it in float; the tutorial's B * B - |f|^2 + r^2, with B * B = 1e6
    // where a float step is 0.06, rounds r^2 - offset^2 = 0.02 to 0 and puts the hit 0.14 late.
    const float offset = 10 - 1e-3f;
    const double exact = 1000 - std::sqrt(100.0 - double(offset) * offset);
    const Robust::RayR ray{{offset, 0, -1000}, {0, 0, 1}, 0, 0};
    Robust::RootsR roots;
    ASSERT_TRUE(Robust::sphereRoots(ray, {.center = {0, 0, 0}, .radius = 10}, roots));
    EXPECT_TRUE(roots.hit);
    EXPECT_NEAR(roots.tNear, exact, 1e-3);
    float t = 2000;
    const cpu::Ray seedRay{{offset, 0, -1000}, {0, 0, 1}};
    ASSERT_TRUE(cpu::hitSphere(seedRay, {.center = {0, 0, 0}, .radius = 10}, t));
    EXPECT_GT(std::abs(t - exact), 0.1);
}

// Two spheres 0.05 apart: a point on top of a large one, a small one hanging 0.05 above it,
// a light straight above both.
struct Gap {
    static constexpr double gap = 0.05, small = 0.02;
    SceneBuffersOf<double> scene;
    glm::dvec3 point{0, 0, 0};  // on sphere 0, right under sphere 1
    glm::dvec3 light{0, 100, 0};

    Gap() {
        scene.spheres.push_back(sphereAt({0, -10, 0}, 10));
        scene.spheres.push_back(sphereAt({0, gap + small, 0}, small));
    }
};

TEST(Reference, ASphereAcrossAGapOfAFewHundredthsCastsItsContactShadow) {
    const Gap g;
    const double distance = glm::length(g.light - g.point);
    const Exact::RayR shadowRay{g.point, (g.light - g.point) / distance, 0, 0};
    bool doubt = false;
    // The point lies on sphere 0, which the shadow ray leaves; sphere 1 blocks it between
    // t = 0.05 and t = 0.09.
    EXPECT_TRUE(Exact::occluded(g.scene, shadowRay, distance, 0, 0, 0,
                                glm::vec3(g.point - g.light), false, doubt));
    EXPECT_FALSE(doubt);
    // The tutorial ignores both roots, being within t = 0.1 of the point: its light leaks.
    float t = float(distance);
    const cpu::Ray seedRay{glm::vec3(g.point), glm::vec3(shadowRay.dir)};
    const gpu::GpuSphere blocker{.center = glm::vec3(g.scene.spheres[1].center),
                                 .radius = float(Gap::small)};
    EXPECT_FALSE(cpu::hitSphere(seedRay, blocker, t));
}

TEST(Reference, TheSphereARayLeavesIsExcludedExactly) {
    // A ray leaving a sphere's surface never meets that sphere again, whatever the rounding of
    // its origin; another sphere right next to the origin still counts, at any t > 0.
    const Gap g;
    const Exact::RayR up{g.point, {0, 1, 0}, 0, 0};
    Exact::HitR hit;
    bool doubt = false;
    Exact::closestHit(g.scene, up, false, 0, false, false, true, false, hit, doubt);  // leaving sphere 0 upwards
    EXPECT_EQ(hit.sphere, 1);
    EXPECT_NEAR(hit.t, Gap::gap, 1e-12);
    const Exact::RayR down{g.point, {0, -1, 0}, 0, 0};  // as if it left sphere 1 downwards
    Exact::closestHit(g.scene, down, false, 1, false, false, true, false, hit, doubt);
    EXPECT_EQ(hit.sphere, 0);
    EXPECT_EQ(hit.inside, true);  // it starts on sphere 0's surface: the far root, 20 below
    EXPECT_NEAR(hit.t, 20, 1e-9);
}

// A staircase of mirrors: the ray under the test pixel meets sphere 0 where its normal is at 45
// degrees, turns to -x, meets sphere 1 at 45 degrees, turns to +z, and so on, 14 hits before it
// escapes. A light far away in the direction (-1, 0, -1) lights the even hits head-on and
// leaves the odd ones in the dark, and every even hit sees it (a 106 clearance past the radius
// 100 neighbours). So the pixel's value is a geometric series with a closed form:
//   I * D * (1 + R^2 + R^4 + ... + R^12) = I * D * (1 - R^14) / (1 - R^2).
struct Staircase {
    static constexpr int hits = 14;
    static constexpr double radius = 100, step = 150, reflection = 0.9, light = 0.19;
    static constexpr int pixel = 32;

    static Scene scene() {
        const double s = std::sqrt(0.5);
        Scene scene;
        scene.source = "staircase";
        scene.width = scene.height = 64;
        scene.materials.push_back({.diffuse = {1, 1, 1}, .reflection = reflection});
        for (int i = 0; i < hits; ++i) {
            const int k = i / 2;
            const glm::dvec3 hit = i % 2 == 0 ? glm::dvec3(-k * step, 0, k * step)
                                              : glm::dvec3(-(k + 1) * step, 0, k * step);
            const glm::dvec3 normal = i % 2 == 0 ? glm::dvec3(-s, 0, -s) : glm::dvec3(s, 0, s);
            scene.spheres.push_back(
                {.center = glm::dvec3(pixel, pixel, 0) + hit - radius * normal, .radius = radius});
        }
        scene.lights.push_back({.position = glm::dvec3(pixel, pixel, 0) + 1e7 * glm::dvec3(-s, 0, -s),
                                .intensity = {light, light, light}});
        return scene;
    }

    // The closed form, and the tutorial's cut after 10 hits (lit hits 0, 2, 4, 6, 8).
    static int exactByte() { return int(255 * light * (1 - std::pow(reflection, hits)) / (1 - reflection * reflection)); }
    static int tenBounceByte() { return int(255 * light * (1 - std::pow(reflection, 10)) / (1 - reflection * reflection)); }
};

TEST(Reference, TheMirrorStaircaseSumsItsWholeSeriesOnBothBackends) {
    ASSERT_EQ(Staircase::exactByte(), 196);  // 196.65: far from a step boundary
    ASSERT_EQ(Staircase::tenBounceByte(), 166);
    const Scene scene = Staircase::scene();
    const int p = Staircase::pixel;
    for (Backend* backend : {&test::cpu(), &test::gpu()}) {
        for (const Method method : {Method::float64, Method::automatic}) {
            const Rgb8 value = test::render(*backend, scene, method).at(p, p);
            EXPECT_EQ(value, (Rgb8{196, 196, 196})) << backend->name() << " " << methodInfo(method).name;
        }
        // The tutorial stops after 10 iterations, which cuts the series at 166 at best; in float
        // its path also drifts off the staircase after a few bounces (it gives 145).
        EXPECT_LE(test::render(*backend, scene, Method::seed).at(p, p).r, 166) << backend->name();
    }
}

TEST(Reference, FloatKnowsItCannotFollowFourteenCurvedMirrors) {
    // Each bounce on a radius-100 mirror 150 from the last multiplies an error about fivefold:
    // float's last bits are gone long before the 14th hit, and robust says so.
    const SceneBuffers buffers = prepareReference<float>(Staircase::scene());
    unsigned flags = 0;
    Robust::traceReference(buffers, glm::vec2(Staircase::pixel), false, flags);
    EXPECT_TRUE(flags & RT_FLAG_UNCERTAIN);
    // At the image's edge the ray meets sphere 0 once, away from the others, and escapes:
    // nothing there is in doubt.
    Robust::traceReference(buffers, glm::vec2(63, Staircase::pixel), false, flags);
    EXPECT_FALSE(flags & RT_FLAG_UNCERTAIN);
}

// A ray known only within a wide cone (a slope above RT_WIDE_SLOPE, as after bounces off convex
// mirrors) doubts at once, with a tree to walk or without: robust still gets float's nearest hit
// (walking float's own line), auto's float pass ends there with none; at half that slope, on the
// same line, nothing is in doubt.
TEST(Reference, ARayKnownOnlyWithinAWideConeDoubtsAtOnce) {
    Scene scene;
    scene.materials.push_back({});
    for (int i = 0; i < 9; ++i)  // a row far apart: a tree from 8 spheres on
        scene.spheres.push_back({.center = {100.0 + 100 * i, 200, 500}, .radius = 5, .materialId = 0});
    for (const Accel accel : {Accel::none, Accel::bvh}) {
        const SceneBuffers buffers = prepareReference<float>(scene, accel);
        ASSERT_EQ(buffers.nodes.empty(), accel == Accel::none);
        const std::uint32_t k = 4;  // a sphere in the middle of the row, in the buffer's order
        const glm::vec3 origin = buffers.spheres[k].center - glm::vec3(0, 0, 20);
        const auto nearest = [&](float dirError, bool untilUncertain, bool& doubt) {
            Robust::HitR hit;
            Robust::closestHit(buffers, {origin, {0, 0, 1}, 0.0f, dirError}, false, -1, false, false,
                               true, untilUncertain, hit, doubt);
            return hit;
        };
        bool doubt = true;
        const Robust::HitR narrow = nearest(0.5f * RT_WIDE_SLOPE, false, doubt);
        EXPECT_FALSE(doubt) << int(accel);
        ASSERT_EQ(narrow.sphere, int(k));
        EXPECT_FLOAT_EQ(narrow.t, 15.0f);
        const Robust::HitR wide = nearest(2.0f * RT_WIDE_SLOPE, false, doubt);
        EXPECT_TRUE(doubt) << int(accel);
        EXPECT_EQ(wide.sphere, int(k));
        EXPECT_EQ(wide.t, narrow.t);
        doubt = false;
        EXPECT_EQ(nearest(2.0f * RT_WIDE_SLOPE, true, doubt).sphere, -1);
        EXPECT_TRUE(doubt) << int(accel);
    }
}

TEST(Reference, AutosFirstPassEndsAnUncertainTraceThereAndStillFlagsIt) {
    // Under method auto an uncertain pixel is traced again in double, so its float trace may
    // end at its first doubt. In the hall of mirrors (a row through the mirrors' contact, where
    // paths bounce on after their doubt) every pixel must keep its flags, a certain one its
    // colour, and some uncertain ones must end early (less light summed).
    const SceneBuffers buffers = prepareReference<float>(
        loadScene(test::sourceDirectory() / "scenes/stress/hall-of-mirrors-1.0.txt"));
    int endedEarly = 0;
    for (int x = 0; x < buffers.width; ++x) {
        const glm::vec2 position(x, 120);
        unsigned whole = 0, cut = 0;
        const glm::vec3 full = Robust::traceReference(buffers, position, false, whole);
        const glm::vec3 early = Robust::traceReference(buffers, position, true, cut);
        ASSERT_EQ(cut & RT_FLAG_UNCERTAIN, whole & RT_FLAG_UNCERTAIN) << "x = " << x;
        if (!(whole & RT_FLAG_UNCERTAIN)) {
            ASSERT_EQ(cut, whole) << "x = " << x;
            ASSERT_EQ(early, full) << "x = " << x;
        }
        endedEarly += early != full;
    }
    EXPECT_GT(endedEarly, 0);
}

TEST(Reference, ABounceCapCutsTheSeriesAndSaysSo) {
    SceneBuffers64 buffers = prepareReference<double>(Staircase::scene());
    buffers.maxBounces = 5;
    unsigned flags = 0;
    const glm::dvec3 colour =
        Exact::traceReference(buffers, glm::vec2(Staircase::pixel), false, flags);
    EXPECT_TRUE(flags & RT_FLAG_BOUNCE_CAP);
    // Hits 0, 2 and 4 were lit before the cap: 0.19 * (1 + 0.81 + 0.6561).
    EXPECT_NEAR(colour.r, 0.19 * (1 + 0.81 + 0.6561), 1e-6);
}

TEST(Reference, TheSeriesStopsOnceNoFurtherBounceCanChangeAByte) {
    // The staircase with mirrors of reflection 0.5 and a light of 0.29: after the 8th hit what
    // is left is at most 0.5^8 * 0.29 / (1 - 0.5), 0.58 of a step on top of 98.22, so the path
    // stops there, six hits early, and still gives the closed form's byte (98.6 -> 98).
    Scene scene = Staircase::scene();
    scene.materials[0].reflection = 0.5;
    scene.lights[0].intensity = {0.29, 0.29, 0.29};
    const SceneBuffers64 buffers = prepareReference<double>(scene);
    unsigned flags = 0;
    const glm::dvec3 colour = Exact::traceReference(buffers, glm::vec2(Staircase::pixel), false, flags);
    const double exact = 0.29 * (1 - std::pow(0.5, 14)) / (1 - 0.25);
    EXPECT_EQ(cpu::toByte(colour.r), 98);
    EXPECT_EQ(cpu::toByte(exact), 98);
    // Lit hits 8, 10 and 12 would have added 0.29 * (0.5^8 + 0.5^10 + 0.5^12) = 0.0015.
    EXPECT_NEAR(colour.r, 0.29 * (1 + 0.25 + 0.0625 + 0.015625), 1e-9);
}

// The kernel's certain-miss decision, as shaders/roots.glsl's sphereRoots makes it (the CPU twin
// asks a cheaper bound first): true where the line meets or grazes the sphere.
template <class Real, class R = cpu::Reference<Real>>
bool kernelMeetsOrGrazes(const typename R::RayR& ray, const typename R::Sphere& s) {
    const Real u = R::roundoff;
    const auto f = ray.origin - s.center;
    const Real b = R::dotR(f, ray.dir);
    const auto l = f - b * ray.dir;
    const Real offAxis = std::sqrt(R::dotR(l, l));
    const Real fError = ray.originError + u * (R::sizeR(ray.origin) + R::sizeR(s.center));
    const Real offError =
        fError + std::abs(b) * ray.dirError + Real(2) * u * (R::sizeR(f) + offAxis);
    return offAxis <= s.radius ||
           std::abs(offAxis - s.radius) <= R::errorMargin * (offError + u * s.radius);
}

// Lines across a sphere's silhouette, within a few dozen grazing margins of it, near the origin
// and 1e6 from it, with and without error in the ray: the twin's early certain miss agrees
// with the kernel's decision on every one (a bound too tight would call grazing lines misses).
template <class Real, class R = cpu::Reference<Real>>
void expectTheEarlyMissAgreesWithTheKernel() {
    using Vec3 = typename R::Vec3;
    std::mt19937 random(12);
    std::uniform_real_distribution<double> unit(-1, 1);
    int grazing = 0, misses = 0;
    for (int i = 0; i < 200000; ++i) {
        const double far = i % 2 ? 1e6 : 10;
        const glm::dvec3 origin(far * unit(random), far * unit(random), far * unit(random));
        const glm::dvec3 dir = glm::normalize(glm::dvec3(unit(random), unit(random), unit(random)));
        const glm::dvec3 across = glm::normalize(glm::cross(dir, glm::dvec3(unit(random), 1, 0)));
        const double radius = std::exp2(12 * unit(random));
        const double t = far * (2 + unit(random));
        const Real dirError = (i / 2) % 3 == 0 ? Real(0) : Real(std::exp2(-30 + 10 * unit(random)));
        const Real originError = (i / 6) % 2 == 0 ? Real(0) : Real(1e-7 * far);
        const double margin = double(R::roundoff) * (3 * far + t + radius) + t * double(dirError) +
                              double(originError);
        const double offset = radius + 40 * margin * unit(random);
        const glm::dvec3 centre = origin + t * dir + offset * across;
        const typename R::RayR ray{Vec3(origin), Vec3(dir), originError, dirError};
        const typename R::Sphere sphere{.center = Vec3(centre), .radius = Real(radius)};
        typename R::RootsR roots;
        const bool meets = R::sphereRoots(ray, sphere, roots);
        ASSERT_EQ(meets, kernelMeetsOrGrazes<Real>(ray, sphere)) << "line " << i;
        grazing += meets && !roots.hit;
        misses += !meets;
    }
    // The lines straddle the margin: many graze, many miss.
    EXPECT_GT(grazing, 1000);
    EXPECT_GT(misses, 1000);
}

TEST(Reference, TheTwinsEarlyCertainMissRejectsOnlyWhatTheKernelDoes) {
    expectTheEarlyMissAgreesWithTheKernel<float>();
    expectTheEarlyMissAgreesWithTheKernel<double>();
}

// The twin's background shortcut asks the early certain miss of a primary ray with its terms
// worked out for (x, y, 0) along +z: the same answer as certainMiss on that ray, for pixels
// near the origin and 1e6 from it, sample positions between pixels, centres in front of the
// start plane and behind it, silhouettes within a few dozen margins either way.
template <class Real, class R = cpu::Reference<Real>>
void expectThePrimaryShortcutAgreesWithTheEarlyMiss() {
    std::mt19937 random(13);
    std::uniform_real_distribution<double> unit(-1, 1);
    int misses = 0, near = 0;
    for (int i = 0; i < 200000; ++i) {
        const double far = i % 2 ? 1e6 : 2000;
        const glm::vec2 position(float(far * unit(random)), float(far * unit(random)));
        const double radius = std::exp2(12 * unit(random));
        const double angle = 3.14159265358979 * unit(random);
        const double margin = double(R::roundoff) * (3 * far + radius);
        const double offset = radius + 40 * margin * unit(random);
        const typename R::Sphere sphere{
            .center = {Real(position.x + offset * std::cos(angle)),
                       Real(position.y + offset * std::sin(angle)), Real(far * unit(random))},
            .radius = Real(radius)};
        const auto origin = R::primaryRay(position).origin;
        const Real originSize = std::abs(origin.x) + std::abs(origin.y);
        const bool miss = R::certainMiss(R::primaryRay(position), sphere);
        ASSERT_EQ(R::primaryCertainMiss(origin, originSize, sphere), miss) << "ray " << i;
        misses += miss;
        near += !miss;
    }
    // The silhouettes straddle the bound: many miss, many do not.
    EXPECT_GT(misses, 1000);
    EXPECT_GT(near, 1000);
}

TEST(Reference, ThePrimaryRaysShortcutMissesWhatTheEarlyMissDoes) {
    expectThePrimaryShortcutAgreesWithTheEarlyMiss<float>();
    expectThePrimaryShortcutAgreesWithTheEarlyMiss<double>();
}

}  // namespace
}  // namespace rt
