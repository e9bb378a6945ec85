// The GPU kernel against its CPU twin (host/cpu/): the same bytes on lavapipe, for the default
// scene and for random scenes of 1 ... 256 spheres at sizes that do not divide the workgroup,
// at every sampling: fixed grids and adaptive, in one tile and in many.
#include "render/method.h"
#include "scene/parse.h"
#include "scene/random_scene.h"
#include "support.h"

#include <gtest/gtest.h>

#include <tuple>
#include <utility>

namespace rt {
namespace {

TEST(Parity, DefaultSceneGpuEqualsCpu) {
    const Scene scene = loadScene(test::sourceDirectory() / "scenes/codermind.txt");
    test::expectParity(test::render(test::gpu(), scene), test::render(test::cpu(), scene),
                       "codermind.txt");
}

// A tile's dispatches leave out the workgroups no sphere is within reach of
// (host/vulkan/tile_list.h), and the host writes their background: the same bytes, flags and
// rays as the CPU (which leaves out its cells the same way, tests/covered_run_test.cpp), for
// every method, also in tiles of 97 x 10 pixels whose workgroups straddle the cells, at one
// sample, 4 and adaptive; and a scene whose sphere covers the image leaves none out.
TEST(Parity, TheBackgroundLeftOutOfTheDispatchIsTheCpus) {
    const std::unique_ptr<Backend> tiled =
        makeBackend({.kind = BackendKind::gpu, .validation = true, .maxTilePixels = 1000});
    const Scene scene = loadScene(test::sourceDirectory() / "scenes/codermind.txt");
    Scene small = scene;  // the default scene's spheres, in 97 x 61 pixels
    small.width = 97;
    small.height = 61;
    for (Sphere& s : small.spheres) {
        s.center = s.center / 6.0;
        s.radius /= 6;
    }
    for (Method method : {Method::seed, Method::robust, Method::float64, Method::automatic})
        for (auto [what, backend, shown, spp] : {std::tuple("whole", &test::gpu(), &std::as_const(scene), "1"),
                                                 std::tuple("tiled", tiled.get(), &std::as_const(small), "1"),
                                                 std::tuple("tiled", tiled.get(), &std::as_const(small), "4"),
                                                 std::tuple("tiled", tiled.get(), &std::as_const(small), "adaptive")}) {
            const RenderSettings settings{.method = method, .sampling = samplingFromName(spp)};
            RenderReport gpuReport, cpuReport;
            const std::string name = std::string(methodInfo(method).name) + ", " + what + ", spp " + spp;
            test::expectParity(backend->render(*shown, settings, gpuReport),
                               test::cpu().render(*shown, settings, cpuReport), name);
            EXPECT_EQ(gpuReport.tally, cpuReport.tally) << name;
            EXPECT_EQ(gpuReport.primaryRays, cpuReport.primaryRays) << name;
            // Measured: 2 818 (seed, whose boxes grow by some 10 pixels) to 3 058 of the
            // default scene's 4 800 workgroups are background; 19 to 68 of the small one's 169.
            EXPECT_GT(gpuReport.backgroundWorkgroups, shown == &scene ? 2400u : 0u) << name;
            EXPECT_LT(gpuReport.backgroundWorkgroups, gpuReport.tileWorkgroups) << name;
        }
    Scene covered = scene;
    covered.spheres.resize(1);
    covered.spheres[0].center = {320, 240, 1000};
    covered.spheres[0].radius = 1000;
    RenderReport report;
    test::gpu().render(covered, {}, report);
    EXPECT_EQ(report.tileWorkgroups, 4800u);
    EXPECT_EQ(report.backgroundWorkgroups, 0u);
}

struct RandomCase {
    std::uint32_t seed;
    int spheres, width, height;
    friend void PrintTo(const RandomCase& c, std::ostream* out) {
        *out << "seed " << c.seed << ", " << c.spheres << " spheres, " << c.width << "x" << c.height;
    }
};

class RandomParity : public testing::TestWithParam<RandomCase> {};

TEST_P(RandomParity, GpuEqualsCpu) {
    const RandomCase c = GetParam();
    const Scene scene = randomScene(
        {.seed = c.seed, .spheres = c.spheres, .width = c.width, .height = c.height});
    const Image gpuImage = test::render(test::gpu(), scene);
    const Image cpuImage = test::render(test::cpu(), scene);
    test::expectParity(gpuImage, cpuImage, scene.source);
    // A black image would pass trivially: make sure the scene shows something.
    std::size_t lit = 0;
    for (const Rgb8& p : cpuImage.pixels) lit += (p.r | p.g | p.b) != 0;
    EXPECT_GT(lit, cpuImage.pixels.size() / 100) << scene.source;
}

INSTANTIATE_TEST_SUITE_P(
    Scenes, RandomParity,
    testing::Values(RandomCase{1, 1, 64, 48}, RandomCase{2, 2, 97, 61}, RandomCase{3, 7, 160, 120},
                    RandomCase{4, 16, 333, 199}, RandomCase{5, 64, 640, 480},
                    RandomCase{6, 64, 1, 1000}, RandomCase{7, 128, 257, 129},
                    RandomCase{8, 256, 320, 240}, RandomCase{9, 256, 123, 45}),
    [](const testing::TestParamInfo<RandomCase>& info) {
        const RandomCase& c = info.param;
        return "seed" + std::to_string(c.seed) + "_" + std::to_string(c.spheres) + "spheres_" +
               std::to_string(c.width) + "x" + std::to_string(c.height);
    });

struct SamplingCase {
    std::string spp;
    float threshold;  // adaptive only
    RandomCase scene;
    std::string method = "seed";
    friend void PrintTo(const SamplingCase& c, std::ostream* out) {
        *out << c.method << ", spp " << c.spp << ", ";
        PrintTo(c.scene, out);
    }
};

Scene sceneFor(const RandomCase& c) {
    if (c.seed == 0) return loadScene(test::sourceDirectory() / "scenes/codermind.txt");
    return randomScene({.seed = c.seed, .spheres = c.spheres, .width = c.width, .height = c.height});
}

RenderSettings settingsFor(const SamplingCase& c) {
    RenderSettings settings{.method = methodFromName(c.method), .sampling = samplingFromName(c.spp)};
    if (settings.sampling.adaptive) settings.sampling.threshold = c.threshold;
    return settings;
}

// The notes both backends give: not the GPU's own on its pipeline cache and device quirks.
std::vector<std::string> sharedNotes(const RenderReport& report) {
    std::vector<std::string> notes;
    for (const std::string& note : report.notes)
        if (!note.starts_with("pipeline cache") && !note.starts_with("device:")) notes.push_back(note);
    return notes;
}

class SamplingParity : public testing::TestWithParam<SamplingCase> {};

TEST_P(SamplingParity, GpuEqualsCpuAndCountsTheSameRays) {
    const SamplingCase c = GetParam();
    const Scene scene = sceneFor(c.scene);
    RenderReport gpuReport, cpuReport;
    const Image gpuImage = test::gpu().render(scene, settingsFor(c), gpuReport);
    const Image cpuImage = test::cpu().render(scene, settingsFor(c), cpuReport);
    test::expectParity(gpuImage, cpuImage, scene.source + " " + c.method + " spp " + c.spp);
    EXPECT_EQ(sharedNotes(gpuReport), sharedNotes(cpuReport));
    EXPECT_EQ(gpuReport.tally, cpuReport.tally);  // auto: the same pixels traced in double  // auto: the same pixels traced in double
    if (test::onHostCpu()) {
        EXPECT_EQ(gpuReport.primaryRays, cpuReport.primaryRays);
        EXPECT_EQ(gpuReport.refinedPixels, cpuReport.refinedPixels);
    }
    if (settingsFor(c).sampling.adaptive) {
        EXPECT_GT(cpuReport.refinedPixels, 0u);
    }
}

// seed 0 is the default scene: float is unsure of 540 of its pixels (docs/accuracy.md), which
// auto traces again in double, every sample of them. Threshold 1 refines many pixels, so that
// most reach 9 x 9.
INSTANTIATE_TEST_SUITE_P(
    Methods, SamplingParity,
    testing::Values(SamplingCase{"4", 0, {0, 3, 640, 480}, "robust"},
                    SamplingCase{"adaptive", 8, {0, 3, 640, 480}, "robust"},
                    SamplingCase{"4", 0, {0, 3, 640, 480}, "double"},
                    SamplingCase{"adaptive", 8, {0, 3, 640, 480}, "double"},
                    SamplingCase{"4", 0, {0, 3, 640, 480}, "auto"},
                    SamplingCase{"adaptive", 8, {0, 3, 640, 480}, "auto"},
                    SamplingCase{"9", 0, {14, 24, 96, 64}, "auto"},
                    SamplingCase{"adaptive", 1, {14, 24, 96, 64}, "auto"}),
    [](const testing::TestParamInfo<SamplingCase>& info) {
        return "case" + std::to_string(info.index) + "_" + info.param.method + "_spp" + info.param.spp;
    });

INSTANTIATE_TEST_SUITE_P(
    Samplings, SamplingParity,
    testing::Values(SamplingCase{"4", 0, {0, 3, 640, 480}},
                    SamplingCase{"adaptive", 8, {0, 3, 640, 480}},
                    SamplingCase{"4", 0, {11, 16, 97, 61}}, SamplingCase{"9", 0, {11, 16, 97, 61}},
                    SamplingCase{"16", 0, {11, 16, 97, 61}},
                    SamplingCase{"64", 0, {11, 16, 97, 61}},
                    SamplingCase{"adaptive", 8, {11, 16, 97, 61}},
                    SamplingCase{"adaptive", 1, {12, 128, 160, 120}}),
    [](const testing::TestParamInfo<SamplingCase>& info) {
        return "case" + std::to_string(info.index) + "_spp" + info.param.spp;
    });

// Dispatches of at most 1000 items: tiles of 97 x 10 pixels and the refine list in chunks of
// 970 entries give the very image of one tile and of the CPU.
TEST(SamplingParity, SmallTilesAndListChunksGiveTheSameImage) {
    const std::unique_ptr<Backend> tiled =
        makeBackend({.kind = BackendKind::gpu, .validation = true, .maxTilePixels = 1000});
    const Scene scene = randomScene({.seed = 13, .spheres = 32, .width = 97, .height = 61});
    for (const char* spp : {"4", "adaptive"}) {
        const RenderSettings settings{.sampling = samplingFromName(spp)};
        RenderReport tiledReport, wholeReport, cpuReport;
        const Image tiledImage = tiled->render(scene, settings, tiledReport);
        test::expectParity(tiledImage, test::cpu().render(scene, settings, cpuReport),
                           std::string("tiled, spp ") + spp);
        EXPECT_EQ(tiledImage, test::gpu().render(scene, settings, wholeReport)) << spp;
        EXPECT_EQ(tiledReport.primaryRays, wholeReport.primaryRays);
        EXPECT_EQ(tiledReport.refinedPixels, wholeReport.refinedPixels);
        if (settings.sampling.adaptive) {
            EXPECT_GT(tiledReport.refinedPixels, 970u);  // more than one chunk
        }
    }
}

// Every sample of a pixel in one invocation (RT_SAMPLE_GRID, the default where a device has no
// loop limit), or a grid's in chunks (the default where only some fit a loop budget), forced
// here so that both run on this lavapipe too, whose loop budget they spend like any other loop:
// the very image and ray count of one dispatch a sample, and of the CPU, for every method, also
// in tiles smaller than the image.
TEST(SamplingParity, SamplesInOneInvocationGiveTheSameImage) {
    const std::unique_ptr<Backend> inOne = makeBackend(
        {.kind = BackendKind::gpu, .validation = true, .maxTilePixels = 4000, .samplesPerInvocation = 1024});
    // 16 samples in chunks of 3 (and a last of 1), 4 in two of 2, adaptive sampling's 81 in
    // chunks of 3; and in chunks of 4, which straddle its levels (samples 8 to 11) and end in 1.
    const std::unique_ptr<Backend> inChunks = makeBackend(
        {.kind = BackendKind::gpu, .validation = true, .maxTilePixels = 4000, .samplesPerInvocation = 3});
    const std::unique_ptr<Backend> inChunksOf4 = makeBackend(
        {.kind = BackendKind::gpu, .validation = true, .maxTilePixels = 4000, .samplesPerInvocation = 4});
    const std::unique_ptr<Backend> perDispatch = makeBackend(
        {.kind = BackendKind::gpu, .validation = true, .samplesPerInvocation = 1});
    const Scene scene = randomScene({.seed = 11, .spheres = 16, .width = 97, .height = 61});
    for (const char* method : {"seed", "robust", "double", "auto"})
        for (const char* spp : {"4", "16", "adaptive"}) {
            const RenderSettings settings{.method = methodFromName(method), .sampling = samplingFromName(spp)};
            RenderReport inOneReport, inChunksReport, inChunksOf4Report, perDispatchReport, cpuReport;
            const Image image = inOne->render(scene, settings, inOneReport);
            const std::string what = std::string(method) + ", spp " + spp;
            EXPECT_EQ(image, perDispatch->render(scene, settings, perDispatchReport)) << what;
            EXPECT_EQ(image, inChunks->render(scene, settings, inChunksReport)) << what << ", in chunks";
            EXPECT_EQ(image, inChunksOf4->render(scene, settings, inChunksOf4Report))
                << what << ", in chunks of 4";
            test::expectParity(image, test::cpu().render(scene, settings, cpuReport), what);
            // A pixel whose samples outrun this lavapipe's loop budget in one invocation is
            // traced again on the CPU, and the rays the device spent count too.
            for (const RenderReport* report : {&inOneReport, &inChunksReport, &inChunksOf4Report}) {
                if (report->pixelsOnCpu == perDispatchReport.pixelsOnCpu)
                    EXPECT_EQ(report->primaryRays, perDispatchReport.primaryRays) << what;
                else
                    EXPECT_GT(report->primaryRays, perDispatchReport.primaryRays) << what;
            }
            EXPECT_EQ(inOneReport.tally, cpuReport.tally) << what;
            EXPECT_EQ(inChunksReport.tally, cpuReport.tally) << what;
            EXPECT_EQ(inChunksOf4Report.tally, cpuReport.tally) << what;
            EXPECT_EQ(inChunksOf4Report.refinedPixels, perDispatchReport.refinedPixels) << what;
        }
}

}  // namespace
}  // namespace rt
