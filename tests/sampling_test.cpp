// Supersampling (host/render/supersampling.h, host/cpu/sampling.h, shaders/sampling.glsl) against answers
// known without the program: the tutorial's single ray, the area of a disc inside a pixel, the
// ray count of a scene without edges.
#include "cpu/sampling.h"
#include "cpu/trace.h"
#include "cpu/seed.h"
#include "base/errors.h"
#include "scene/parse.h"
#include "scene/prepare.h"
#include "support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

namespace rt {
namespace {

TEST(SamplingName, AcceptsSquaresAndAdaptive) {
    EXPECT_EQ(samplingFromName("1"), Sampling{.gridSize = 1});
    EXPECT_EQ(samplingFromName("4"), Sampling{.gridSize = 2});
    EXPECT_EQ(samplingFromName("9"), Sampling{.gridSize = 3});
    EXPECT_EQ(samplingFromName("1024"), Sampling{.gridSize = 32});
    EXPECT_TRUE(samplingFromName("adaptive").adaptive);
    EXPECT_EQ(samplingName(samplingFromName("16")), "16");
    EXPECT_EQ(samplingName(samplingFromName("adaptive")), "adaptive");
}

TEST(SamplingName, RefusesWhatIsNoSquareGrid) {
    for (const char* bad : {"0", "2", "5", "-4", "4x", "", "many", "2048", "99999999999"})
        EXPECT_THROW(samplingFromName(bad), InputError) << bad;
}

TEST(SamplePosition, OneSampleIsThePixelItselfAndGridsNestByThrees) {
    EXPECT_EQ(cpu::samplePosition({7, 9}, 0, 0, 1), glm::vec2(7, 9));
    EXPECT_EQ(cpu::samplePosition({0, 0}, 0, 0, 2), glm::vec2(-0.25f, -0.25f));
    EXPECT_EQ(cpu::samplePosition({0, 0}, 1, 1, 2), glm::vec2(0.25f, 0.25f));
    // Adaptive's levels leave out the finer grid's cells (3i + 1, 3j + 1): they must be the
    // coarser grid's samples to the last bit, or a refined pixel would not be a true 9 x 9 grid.
    for (unsigned n : {1u, 3u})
        for (unsigned j = 0; j < n; ++j)
            for (unsigned i = 0; i < n; ++i)
                EXPECT_EQ(cpu::samplePosition({100, 200}, i, j, n),
                          cpu::samplePosition({100, 200}, 3 * i + 1, 3 * j + 1, 3 * n));
}

TEST(AdaptiveLevels, TogetherAreTheNineByNineGridEachCellOnce) {
    const auto& levels = adaptiveLevels();
    ASSERT_EQ(levels.size(), 3u);
    EXPECT_EQ(levels[0], gridSamples(1));
    EXPECT_EQ(levels[1].size(), 8u);
    EXPECT_EQ(levels[2].size(), 72u);
    std::set<std::pair<float, float>> positions;
    for (const auto& level : levels)
        for (const SampleCell& cell : level) {
            const glm::vec2 p = cpu::samplePosition({0, 0}, cell);
            positions.insert({p.x, p.y});
        }
    std::set<std::pair<float, float>> grid;
    for (const SampleCell& cell : gridSamples(9)) {
        const glm::vec2 p = cpu::samplePosition({0, 0}, cell);
        grid.insert({p.x, p.y});
    }
    EXPECT_EQ(positions, grid);
}

// What a pixel takes whatever its samples: a grid whole, adaptive's first nine (the last
// level only where they differ), the first pass's one ray.
TEST(AdaptiveLevels, EveryRefinedPixelTakesTheFirstNineAtLeast) {
    EXPECT_EQ(leastSamples(adaptiveLevels()), 9u);
    EXPECT_EQ(leastSamples(gridLevels(4)), 16u);
    EXPECT_EQ(leastSamples(firstPass({.adaptive = true})), 1u);
    EXPECT_EQ(leastSamples(SampleLevels{gridSamples(1), gridSamples(2)}), 1u);
}

TEST(PixelsToRefine, AreThePixelsBesideADifferenceBeyondTheThreshold) {
    Image coarse(6, 5);
    coarse.at(2, 2) = {0, 9, 0};  // 9 steps of green on a black image
    const std::vector<glm::uvec2> none = pixelsToRefine(coarse, 9);
    EXPECT_TRUE(none.empty());
    const std::vector<glm::uvec2> ring = pixelsToRefine(coarse, 8.5f);
    std::vector<glm::uvec2> expected;
    for (unsigned y = 1; y <= 3; ++y)
        for (unsigned x = 1; x <= 3; ++x) expected.push_back({x, y});
    EXPECT_EQ(ring, expected);  // the pixel and its eight neighbours, row by row
    coarse.at(0, 4) = {200, 0, 0};  // a corner: only the neighbours inside the image
    EXPECT_EQ(pixelsToRefine(coarse, 100),
              (std::vector<glm::uvec2>{{0, 3}, {1, 3}, {0, 4}, {1, 4}}));
}

// A difference is whole steps: beyond a threshold just under it, not beyond the threshold
// itself; nothing is beyond 255 steps, nor a threshold that is not a number.
TEST(PixelsToRefine, AWholeStepsDifferenceAgainstAnyThreshold) {
    Image coarse(2, 1);
    coarse.at(1, 0) = {0, 0, 9};
    EXPECT_EQ(pixelsToRefine(coarse, 8.99f).size(), 2u);
    EXPECT_TRUE(pixelsToRefine(coarse, 9).empty());
    EXPECT_EQ(pixelsToRefine(coarse, 0).size(), 2u);
    coarse.at(1, 0) = {255, 0, 0};
    EXPECT_EQ(pixelsToRefine(coarse, 254.5f).size(), 2u);
    EXPECT_TRUE(pixelsToRefine(coarse, 255).empty());
    EXPECT_TRUE(pixelsToRefine(coarse, 1e9f).empty());
    EXPECT_TRUE(pixelsToRefine(coarse, std::numeric_limits<float>::quiet_NaN()).empty());
    coarse.at(1, 0) = {0, 0, 0};  // the same: beyond any threshold below 0 only
    EXPECT_EQ(pixelsToRefine(coarse, -0.5f).size(), 2u);
    EXPECT_TRUE(pixelsToRefine(coarse, 0).empty());
}

// Each backend with each method: the sampling is the same whatever traces the samples.
class Sampled : public testing::TestWithParam<std::tuple<bool, Method>> {
protected:
    Backend& backend() { return std::get<0>(GetParam()) ? test::gpu() : test::cpu(); }
    Method method() const { return std::get<1>(GetParam()); }
    Image render(const Scene& scene, const Sampling& sampling, RenderReport* report = nullptr) {
        RenderReport own;
        return backend().render(scene, {.method = method(), .sampling = sampling},
                                report ? *report : own);
    }
};

TEST(Sampling, OneSampleIsTheTutorialsRayThroughThePixel) {
    const Scene scene = loadScene(test::sourceDirectory() / "scenes/codermind.txt");
    const SceneBuffers buffers = prepareSeed(scene);
    Image tutorial(scene.width, scene.height);
    for (int y = 0; y < scene.height; ++y)
        for (int x = 0; x < scene.width; ++x)
            tutorial.at(x, y) = cpu::toRgb8(cpu::traceSeed(buffers, glm::vec2(float(x), float(y))));
    for (Backend* backend : {&test::cpu(), &test::gpu()}) {
        RenderReport report;
        EXPECT_EQ(backend->render(scene, {.method = Method::seed, .sampling = samplingFromName("1")}, report),
                  tutorial) << backend->name();
        EXPECT_EQ(test::render(*backend, scene, Method::seed), tutorial)  // no sampling chosen
            << backend->name();
    }
}

// A wall that fills the view, lit at 45 degrees: Lambert cos 45 everywhere to within 1e-4
// (radius 1e5), so every pixel it fills is 0.7071 of white. In front of it a black disc of
// radius 3 whose left edge passes through the centre of pixel (8, 8). The disc sits 10 in
// front of the rays' origin, where the naive discriminant's terms are about 100 and float
// places its edge to 1e-5 of a pixel (at z = 0 they are 1e6, and the edge blurs by 0.01);
// its shadow falls 1490 pixels to the right, off the image.
constexpr int edgeX = 8, edgeY = 8;
constexpr double discRadius = 3;

Scene wall(double wallRadius) {
    Scene scene;
    scene.source = "wall";
    scene.width = 17;
    scene.height = 17;
    scene.materials.push_back({.diffuse = {1, 1, 1}, .reflection = 0});
    scene.materials.push_back({.diffuse = {0, 0, 0}, .reflection = 0});
    scene.spheres.push_back(
        {.center = {edgeX, edgeY, 500 + wallRadius}, .radius = wallRadius, .materialId = 0});
    scene.lights.push_back({.position = {edgeX - 1e6, edgeY, 500 - 1e6}, .intensity = {1, 1, 1}});
    return scene;
}

Scene wallWithDisc() {
    Scene scene = wall(1e5);
    scene.spheres.push_back(
        {.center = {edgeX + discRadius, edgeY, -990}, .radius = discRadius, .materialId = 1});
    return scene;
}

// The disc covers the pixel where x >= r - sqrt(r^2 - y^2), x and y from the pixel's centre:
// area = integral over y of (sqrt(r^2 - y^2) - (r - 0.5)), in closed form.
double discCoverage() {
    const double r = discRadius;
    const auto primitive = [r](double y) {
        return 0.5 * (y * std::sqrt(r * r - y * y) + r * r * std::asin(y / r)) - (r - 0.5) * y;
    };
    return primitive(0.5) - primitive(-0.5);
}

TEST_P(Sampled, AHalfCoveredPixelConvergesToItsCoverage) {
    const double wallSteps = std::sqrt(0.5) * 255;
    const double coverage = discCoverage();
    ASSERT_NEAR(coverage, 0.486, 0.001);  // "half": the disc's curve takes 0.014 of it
    const double exact = (1 - coverage) * wallSteps;
    const Scene scene = wallWithDisc();
    std::vector<double> errors;
    for (int n : {1, 2, 4, 8, 16, 32}) {
        const Image image = render(scene, {.gridSize = n});
        ASSERT_EQ(int(image.at(0, 0).r), int(wallSteps)) << "the bare wall";
        const double error = std::abs(image.at(edgeX, edgeY).r - exact);
        errors.push_back(error);
        // Each row of n samples misses the covered length by at most one sample (1/n of the
        // row), so the grid misses the area by at most 1/n; the byte truncates one step more.
        EXPECT_LE(error, wallSteps / n + 1) << n << " x " << n << " samples";
    }
    EXPECT_GT(errors.front(), 90);  // one ray, on the edge itself: all disc (black)
    // 1024 samples: the grid's area is 0.4883 (counted in double), 0.40 steps from the disc's;
    // with the byte's truncation that is less than one step.
    EXPECT_LE(errors.back(), 1.0);
}

// On a device with a loop limit (lavapipe of Mesa 22.3), a pixel's samples share one
// invocation where the host's bound on the kernel's loops says they fit its budget, a grid's in
// chunks where only some do; one dispatch a sample where no two fit. The bytes are the CPU's
// either way, and no pixel runs out of its budget.
TEST(SamplesInOneInvocation, AsManyAsFitTheLoopBudget) {
    // The note that says how many fit, or "" where it is one dispatch a sample.
    const auto fitNote = [](const RenderReport& report) {
        for (const std::string& note : report.notes)
            if (note.starts_with("device: ") && note.ends_with("traced in one invocation"))
                return note;
        return std::string();
    };
    const auto renderBoth = [&](const Scene& scene, Method method, int n) {
        const RenderSettings settings{.method = method, .sampling = {.gridSize = n}};
        RenderReport gpuReport, cpuReport;
        EXPECT_EQ(test::gpu().render(scene, settings, gpuReport),
                  test::cpu().render(scene, settings, cpuReport)) << n << " x " << n;
        EXPECT_TRUE(gpuReport.pixelsOnCpu.empty()) << n << " x " << n;
        return fitNote(gpuReport);
    };
    const Scene scene = wallWithDisc();  // 2 spheres, 1 light, no tree: 212 iterations a seed sample
    if (!test::gpuHasLoopLimit()) {
        EXPECT_EQ(renderBoth(scene, Method::seed, 8), "");  // no budget to fit: all in one, no note
        return;
    }
    for (int n : {2, 4})  // 4 and 16 samples: 848 and 3 392 of the 8 175 iterations
        EXPECT_TRUE(renderBoth(scene, Method::seed, n).starts_with("device: a pixel's "))
            << n << " x " << n;
    // 64 samples: 13 568 iterations, beyond the budget; 38 fit, so two dispatches of 32.
    EXPECT_TRUE(renderBoth(scene, Method::seed, 8).starts_with("device: 38 of a pixel's 64 samples fit"));
    // Neither material reflects: a reference trace settles after its first bounce (2 x 21
    // iterations and 2 more a sample).
    EXPECT_TRUE(renderBoth(scene, Method::robust, 4)
                    .starts_with("device: a pixel's 16 samples fit its loop budget (at most 704 of "));
    // A perfect mirror never settles: the reference kernels' bound is maxBounces, one a dispatch.
    Scene mirror = scene;
    mirror.materials[1].reflection = 1;
    EXPECT_EQ(renderBoth(mirror, Method::robust, 2), "");
}

TEST_P(Sampled, AdaptiveCostsExactlyOneRayPerPixelWithoutEdges) {
    // A wall of radius 1000 lit at 45 degrees: shading drifts by about 0.2 steps a pixel.
    const Scene smooth = wall(1000);
    RenderReport report;
    const Image image = render(smooth, {.adaptive = true}, &report);
    EXPECT_EQ(report.primaryRays, std::uint64_t(smooth.width * smooth.height));
    EXPECT_EQ(report.refinedPixels, 0u);
    EXPECT_EQ(image, render(smooth, {}));
    EXPECT_NE(image.at(0, 0), image.at(16, 16));  // shaded, not flat

    // The same wall with the disc's edge: those pixels, and only those, get more rays.
    RenderReport edged;
    const Image withDisc = render(wallWithDisc(), {.adaptive = true}, &edged);
    EXPECT_GT(edged.refinedPixels, 0u);
    EXPECT_LT(edged.refinedPixels, 17u * 6);  // the disc's outline: 6 pixels tall, 3 wide
    EXPECT_GE(edged.primaryRays, std::uint64_t(17 * 17) + 9 * edged.refinedPixels);
    EXPECT_LE(edged.primaryRays, std::uint64_t(17 * 17) + 82 * edged.refinedPixels);
    EXPECT_NEAR(withDisc.at(edgeX, edgeY).r, (1 - discCoverage()) * std::sqrt(0.5) * 255, 6);
}

TEST_P(Sampled, FixedGridsCountEveryRayTheyTrace) {
    const Scene scene = wallWithDisc();
    for (int n : {1, 3, 4}) {
        RenderReport report;
        render(scene, {.gridSize = n}, &report);
        const std::uint64_t grid = std::uint64_t(17 * 17 * n * n);
        if (method() == Method::automatic) {
            // A pixel float is unsure of (at the disc's edge) takes all its samples again.
            EXPECT_GE(report.primaryRays, grid) << n;
            EXPECT_EQ((report.primaryRays - grid) % std::uint64_t(n * n), 0u) << n;
        } else {
            EXPECT_EQ(report.primaryRays, grid) << n;
        }
        EXPECT_EQ(report.refinedPixels, 0u);
        EXPECT_GT(report.traceMs, 0.0);
    }
}

INSTANTIATE_TEST_SUITE_P(
    BackendsAndMethods, Sampled,
    testing::Combine(testing::Values(false, true),
                     testing::Values(Method::seed, Method::robust, Method::float64, Method::automatic)),
    [](const testing::TestParamInfo<std::tuple<bool, Method>>& info) {
        return std::string(std::get<0>(info.param) ? "gpu_" : "cpu_") +
               std::string(methodInfo(std::get<1>(info.param)).name);
    });

}  // namespace
}  // namespace rt
