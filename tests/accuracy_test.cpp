// Every method on every backend against the reference (`double` on the CPU), on scenes/ and
// scenes/stress/. docs/accuracy.md holds the same figures, made by raytrace-accuracy.
#include "image/compare.h"
#include "scene/parse.h"
#include "support.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace rt {
namespace {

// The target the accuracy issue sets: at most 0.01 % of pixels off by more than one step.
constexpr double target = 0.0001;

struct StressCase {
    const char* file;
    // seed's failures as measured (docs/accuracy.md), asserted so that a change that hides or
    // moves them is seen: at least this fraction of its pixels is bad. 0: seed holds here.
    double seedBadAtLeast;
    // robust (float) holds the target here; where it cannot, its measured failure is asserted
    // the same way as seed's.
    bool robustHolds;
    double robustBadAtLeast = 0;
    // auto's pixels traced in double, at most: a little above the measured fraction
    // (docs/accuracy.md), so that bounds that grow looser again are seen.
    double autoDoubleAtMost = 0;
    friend void PrintTo(const StressCase& c, std::ostream* out) { *out << c.file; }
};

class Accuracy : public testing::TestWithParam<StressCase> {};

TEST_P(Accuracy, MethodsAgainstTheReference) {
    const StressCase c = GetParam();
    const Scene scene = loadScene(test::sourceDirectory() / c.file);
    const Image reference = test::render(test::cpu(), scene, Method::float64);

    // The reference in double on the GPU is the reference.
    const Image gpuReference = test::render(test::gpu(), scene, Method::float64);
    test::expectParity(gpuReference, reference, std::string(c.file) + " double");
    EXPECT_EQ(compareImages(gpuReference, reference).badPixels, 0u);

    for (const Method method : {Method::seed, Method::robust, Method::automatic}) {
        const std::string what = std::string(c.file) + " " + std::string(methodInfo(method).name);
        const Image onCpu = test::render(test::cpu(), scene, method);
        const Image onGpu = test::render(test::gpu(), scene, method);
        test::expectParity(onGpu, onCpu, what);
        const double bad = compareImages(onCpu, reference).badFraction;
        if (method == Method::automatic) {
            EXPECT_EQ(compareImages(onCpu, reference).badPixels, 0u) << what;
            RenderReport report;
            test::cpu().render(scene, {.method = method}, report);
            const double inDouble = double(report.tally.traced64) / double(report.tally.pixels);
            EXPECT_LE(inDouble, c.autoDoubleAtMost) << what << ": pixels traced in double";
        } else if (method == Method::robust && c.robustHolds) {
            EXPECT_LE(bad, target) << what;
        } else {
            const double atLeast = method == Method::seed ? c.seedBadAtLeast : c.robustBadAtLeast;
            if (atLeast > 0)
                EXPECT_GE(bad, atLeast) << what << ": its measured failure changed";
            else
                EXPECT_LE(bad, target) << what;
        }
    }
}

// Fractions a little below the measured ones (in docs/accuracy.md), so that a real change shows.
INSTANTIATE_TEST_SUITE_P(
    Scenes, Accuracy,
    testing::Values(
        // robust: rays on the symmetry plane between the two upper spheres meet their seam,
        // where float and double pick different spheres (0.021 %).
        StressCase{"scenes/codermind.txt", 0.0003, false, 0.00015, 0.00074},
        StressCase{"scenes/stress/contacts.txt", 0.00005, true, 0, 0.0017},
        StressCase{"scenes/stress/dense-random-512.txt", 0.012, true, 0, 0.0012},
        StressCase{"scenes/stress/far-along-z-1e4.txt", 0.28, false, 0.00015, 0.00074},
        StressCase{"scenes/stress/far-along-z-1e7.txt", 0.28, false, 0.00015, 0.00074},
        StressCase{"scenes/stress/far-small-spheres.txt", 0.03, true, 0, 0.00075},
        StressCase{"scenes/stress/grazing.txt", 0.00001, true, 0, 0.0011},
        StressCase{"scenes/stress/hall-of-mirrors-0.9.txt", 0.04, true, 0, 0.05},
        StressCase{"scenes/stress/hall-of-mirrors-0.99.txt", 0.05, true, 0, 0.05},
        StressCase{"scenes/stress/hall-of-mirrors-1.0.txt", 0.05, true, 0, 0.05},
        StressCase{"scenes/stress/huge-floor-1e5.txt", 0.2, false, 0.0005, 0.066},
        StressCase{"scenes/stress/huge-floor-1e7.txt", 0.2, false, 0.02, 0.42},
        StressCase{"scenes/stress/light-near-surface.txt", 0, true, 0, 0.00055},
        // robust: the seams on the mirror planes are ties float and double break apart (0.076 %).
        StressCase{"scenes/stress/symmetry-planes.txt", 0.0007, false, 0.0007, 0.0029},
        StressCase{"scenes/stress/light-inside-sphere.txt", 0, true, 0, 0.0029},
        StressCase{"scenes/stress/nested-spheres.txt", 0, true, 0, 0.017},
        // robust: at 1e6 a float step is 0.06, where the small spheres touch the cap (0.013 %).
        StressCase{"scenes/stress/far-1e6.txt", 0.003, false, 0.0001, 0.046},
        StressCase{"scenes/stress/grazing-rows.txt", 0.0005, true, 0, 0.0072}),
    [](const testing::TestParamInfo<StressCase>& info) {
        std::string name = std::filesystem::path(info.param.file).stem().string();
        for (char& ch : name)
            if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
        return name;
    });

TEST(Accuracy, EveryStressSceneIsInTheSuite) {
    std::size_t files = 0;
    for (const auto& entry :
         std::filesystem::directory_iterator(test::sourceDirectory() / "scenes/stress"))
        files += entry.path().extension() == ".txt";
    EXPECT_EQ(files, 17u) << "a stress scene was added or removed: list it in the suite above";
}

TEST(Accuracy, TheReferenceDoesNotDependOnWhereTheSceneLies) {
    // The default scene moved by 1e7 along z renders as the default scene does, in double, but
    // for column x = 320: the scene's mirror plane, where rays meet the two upper spheres' seam
    // at exactly equal t and the last bit of the rebased frame breaks the tie (78 pixels).
    const Image near = test::render(
        test::cpu(), loadScene(test::sourceDirectory() / "scenes/codermind.txt"), Method::float64);
    const Image far = test::render(
        test::cpu(), loadScene(test::sourceDirectory() / "scenes/stress/far-along-z-1e7.txt"),
        Method::float64);
    std::size_t onMirrorPlane = 0;
    for (int y = 0; y < near.height; ++y)
        for (int x = 0; x < near.width; ++x) {
            const Rgb8 a = near.at(x, y), b = far.at(x, y);
            const int step = std::max({std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b)});
            if (step <= 1) continue;
            EXPECT_EQ(x, 320) << "pixel " << x << ", " << y << " differs by " << step;
            ++onMirrorPlane;
        }
    EXPECT_LE(onMirrorPlane, 100u);
}

}  // namespace
}  // namespace rt
