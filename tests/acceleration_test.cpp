// host/scene/acceleration.cpp with the kernels' walks (shaders/traversal.glsl and its CPU twin):
// with a BVH or without, and with the primary and shadow rays' lists (--accel cells) or without,
// every method gives the same bytes on both backends, and the same pixels are in doubt.
#include "base/errors.h"
#include "render/plan_run.h"
#include "scene/parse.h"
#include "scene/acceleration.h"
#include "scene/random_scene.h"
#include "support.h"
#include "vulkan/device_quirks.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <utility>
#include <vector>

namespace rt {
namespace {

struct AccelCase {
    std::uint32_t seed;
    int spheres, width, height;
    int copies;  // spheres repeated exactly (same centre and radius, another material): ties
    friend void PrintTo(const AccelCase& c, std::ostream* out) {
        *out << c.spheres << " spheres + " << c.copies << " copies, " << c.width << "x" << c.height;
    }
};

Scene sceneFor(const AccelCase& c) {
    Scene scene = randomScene({.seed = c.seed, .spheres = c.spheres, .width = c.width, .height = c.height});
    for (int i = 0; i < c.copies; ++i) {
        Sphere copy = scene.spheres[std::size_t(i) % scene.spheres.size()];
        copy.materialId = (copy.materialId + 1) % std::uint32_t(scene.materials.size());
        scene.spheres.push_back(copy);
    }
    return scene;
}

class SameWithAndWithoutBvh : public testing::TestWithParam<AccelCase> {};

TEST_P(SameWithAndWithoutBvh, EveryMethodOnBothBackends) {
    const Scene scene = sceneFor(GetParam());
    for (const Method method : {Method::seed, Method::robust, Method::float64, Method::automatic}) {
        const std::string name(methodInfo(method).name);
        RenderReport report, bruteReport, bvhReport, cellsReport;
        const Image brute =
            test::cpu().render(scene, {.method = method, .accel = Accel::none}, bruteReport);
        const Image cpuBvh =
            test::cpu().render(scene, {.method = method, .accel = Accel::bvh}, bvhReport);
        const Image cpuCells =
            test::cpu().render(scene, {.method = method, .accel = Accel::cells}, cellsReport);
        const Image gpuBvh = test::gpu().render(scene, {.method = method, .accel = Accel::bvh}, report);
        const Image gpuCells =
            test::gpu().render(scene, {.method = method, .accel = Accel::cells}, report);
        const Image gpuBrute =
            test::gpu().render(scene, {.method = method, .accel = Accel::none}, report);
        EXPECT_EQ(cpuBvh, brute) << name << ": the CPU's BVH changed the image";
        EXPECT_EQ(cpuCells, brute) << name << ": the CPU's primary and shadow lists changed the image";
        // The walk's boxes grow only as far as each one's own reach needs, yet every pixel's
        // doubt is the same as when every sphere is tested; so with primary and shadow rays' lists.
        EXPECT_EQ(bvhReport.tally.uncertain, bruteReport.tally.uncertain) << name;
        EXPECT_EQ(bvhReport.tally.traced64, bruteReport.tally.traced64) << name;
        EXPECT_EQ(cellsReport.tally.uncertain, bruteReport.tally.uncertain) << name;
        EXPECT_EQ(cellsReport.tally.traced64, bruteReport.tally.traced64) << name;
        test::expectParity(gpuBvh, cpuBvh, name + " with a BVH");
        test::expectParity(gpuCells, cpuCells, name + " with primary and shadow lists");
        test::expectParity(gpuBrute, brute, name + " without");
    }
}

INSTANTIATE_TEST_SUITE_P(Scenes, SameWithAndWithoutBvh,
                         testing::Values(AccelCase{21, 1, 64, 48, 0}, AccelCase{22, 2, 64, 48, 1},
                                         AccelCase{23, 7, 97, 61, 3}, AccelCase{24, 64, 160, 120, 16},
                                         AccelCase{25, 512, 200, 150, 64},
                                         // Small spheres, dense: many reflections off them
                                         // know their direction only within a wide cone
                                         // (closestHit doubts at once for them).
                                         AccelCase{32, 1024, 160, 120, 0},
                                         AccelCase{26, 4096, 96, 72, 256}),
                         [](const testing::TestParamInfo<AccelCase>& info) {
                             return std::to_string(info.param.spheres) + "spheres";
                         });

// The background's cover (host/accel/primary_cells.h, built in acceleration.cpp from each
// variant's grown boxes): every pixel of a cell it leaves out is black and unflagged in that
// variant's CPU twin, on the default scene, every stress scene (seed's rounding far along z
// reaches pixels beyond its spheres) and random ones, with a tree and without. The GPU writes
// those pixels so without tracing them (host/vulkan/tile_list.h).
template <class Row>
void expectTheCoversBackgroundIsBlack(const PreparedScene& prepared, const std::string& name,
                                      std::size_t& background, std::size_t& drawn) {
    const auto& buffers = prepared.buffers<Row::variant>();
    const PrimaryCover& cover = buffers.cover;
    ASSERT_EQ(cover.columns, cellsAcross(buffers.width)) << name;
    const auto traceRun = variantRun<Row>(prepared, {});
    const auto width = unsigned(buffers.width);
    std::vector<Rgb8> rgb(width);
    std::vector<std::uint8_t> flags(width);
    for (unsigned y = 0; y < unsigned(buffers.height); ++y) {
        traceRun(cpu::PixelRun{.first = {0u, y}, .count = width, .rgb = rgb.data(), .flags = flags.data()},
                 gridLevels(1));
        for (unsigned x = 0; x < width; ++x) {
            const bool shown = (rgb[x].r | rgb[x].g | rgb[x].b | flags[x]) != 0;
            if (cover.metAt(x / RT_CELL_SIZE, y / RT_CELL_SIZE)) {
                drawn += shown;
                continue;
            }
            ++background;
            ASSERT_FALSE(shown) << name << ", variant " << int(Row::variant) << ": pixel " << x
                                << ", " << y << " outside the cover";
        }
    }
}

TEST(Acceleration, TheCoversBackgroundIsBlackInEveryVariant) {
    std::vector<std::pair<std::string, Scene>> scenes;
    scenes.emplace_back("codermind.txt", loadScene(test::sourceDirectory() / "scenes/codermind.txt"));
    for (const auto& entry : std::filesystem::directory_iterator(test::sourceDirectory() / "scenes/stress"))
        scenes.emplace_back(entry.path().filename().string(), loadScene(entry.path()));
    scenes.emplace_back("random 64", randomScene({.seed = 41, .spheres = 64, .width = 160, .height = 120}));
    std::size_t background = 0, drawn = 0;
    for (const auto& [name, scene] : scenes)
        for (const Accel accel : {Accel::automatic, Accel::none, Accel::bvh}) {
            const PreparedScene seed(scene, Method::seed, accel);
            expectTheCoversBackgroundIsBlack<VariantRow<Variant::seed>>(seed, name, background, drawn);
            const PreparedScene automatic(scene, Method::automatic, accel);
            expectTheCoversBackgroundIsBlack<VariantRow<Variant::robust>>(automatic, name, background, drawn);
            expectTheCoversBackgroundIsBlack<VariantRow<Variant::float64>>(automatic, name, background, drawn);
        }
    // Neither side empty: the cover leaves pixels out, and what it keeps shows something.
    EXPECT_GT(background, 1000000u);
    EXPECT_GT(drawn, 1000000u);
}

TEST(Acceleration, AutoBuildsATreeFromTheCrossoverOn) {
    EXPECT_FALSE(usesBvh(bvhCrossover - 1, Accel::automatic));
    EXPECT_TRUE(usesBvh(bvhCrossover, Accel::automatic));
    EXPECT_FALSE(usesBvh(100000, Accel::none));
    EXPECT_TRUE(usesBvh(1, Accel::bvh));
    EXPECT_FALSE(usesBvh(0, Accel::bvh));  // nothing to build a tree over
}

TEST(Acceleration, AutoBuildsShadowRaysListsFromTheirCrossoverOn) {
    EXPECT_FALSE(usesLightCells(lightCellsCrossover - 1, Accel::automatic));
    EXPECT_TRUE(usesLightCells(lightCellsCrossover, Accel::automatic));
    EXPECT_TRUE(usesLightCells(bvhCrossover, Accel::cells));  // asked for: with any tree
    EXPECT_FALSE(usesLightCells(100000, Accel::bvh));
    EXPECT_FALSE(usesLightCells(100000, Accel::none));
    const Scene few = randomScene({.seed = 2, .spheres = 31, .width = 8, .height = 8});
    EXPECT_EQ(describeAcceleration(prepareSeed(few), Accel::automatic).find("shadow"), std::string::npos);
    EXPECT_NE(describeAcceleration(prepareSeed(few, Accel::cells), Accel::cells).find("shadow rays by lists"),
              std::string::npos);
}

TEST(Acceleration, StatsSayWhichAndWhy) {
    const Scene few = randomScene({.seed = 2, .spheres = 3, .width = 8, .height = 8});
    const Scene many = randomScene({.seed = 2, .spheres = 64, .width = 8, .height = 8});
    EXPECT_EQ(describeAcceleration(prepareSeed(few), Accel::automatic),
              "accel: none, every ray tests all 3 spheres (auto: a BVH pays from 8 spheres on)");
    EXPECT_TRUE(describeAcceleration(prepareSeed(few, Accel::bvh), Accel::bvh).starts_with("accel: bvh of "));
    EXPECT_TRUE(describeAcceleration(prepareSeed(few, Accel::bvh), Accel::bvh).ends_with(" over 3 spheres (--accel bvh)"));
    const std::string automatic = describeAcceleration(prepareSeed(many), Accel::automatic);
    EXPECT_NE(automatic.find(" over 64 spheres (auto: 8 spheres or more)"), std::string::npos);
    EXPECT_EQ(describeAcceleration(prepareSeed(many, Accel::none), Accel::none),
              "accel: none, every ray tests all 64 spheres (--accel none)");
    // From the crossover on, primary rays walk an 8 x 8 image's one cell (its list: every
    // sphere whose box covers the image); with --accel bvh they walk the tree.
    EXPECT_NE(automatic.find("; primary rays by lists over 1 x 1 cells, "), std::string::npos);
    EXPECT_EQ(describeAcceleration(prepareSeed(many, Accel::bvh), Accel::bvh).find("primary"),
              std::string::npos);
    // And shadow rays their light's lists, 23 cells across each face of its cube for 64 spheres
    // (lightCellsAcross), or with --accel bvh the tree.
    const std::string lights = std::to_string(many.lights.size());
    EXPECT_NE(automatic.find("; shadow rays by lists over " + lights + " x 6 x 23 x 23 cells, "),
              std::string::npos)
        << automatic;
    EXPECT_EQ(describeAcceleration(prepareSeed(many, Accel::bvh), Accel::bvh).find("shadow"),
              std::string::npos);
}

TEST(Acceleration, BoxesBeyondFloatsRangeTraceWithoutATree) {
    // A light 3e23 away: seed's growth, which squares the scene's extent, takes every box beyond
    // float's range, where a box culls nothing and the nodes' grid cannot reach (scene-fuzz
    // found the NaN it decoded). Every sphere is then tested, as with --accel none.
    Scene scene = randomScene({.seed = 3, .spheres = 16, .width = 32, .height = 24});
    EXPECT_FALSE(prepareSeed(scene).nodes.empty());
    scene.lights.front().position.y = 3e23;
    for (const Accel accel : {Accel::automatic, Accel::bvh, Accel::cells}) {
        const SceneBuffers seed = prepareSeed(scene, accel);
        EXPECT_TRUE(seed.nodes.empty()) << accelName(accel);
        EXPECT_EQ(seed.cellColumns, 0u) << accelName(accel);
        EXPECT_EQ(describeAcceleration(seed, accel),
                  "accel: none, every ray tests all 16 spheres (its boxes reach beyond float's "
                  "range: a box there culls nothing)");
    }
    // The reference variants' growth is linear in the extent: they keep their tree.
    EXPECT_FALSE(prepareReference<float>(scene).nodes.empty());
    RenderReport report;
    EXPECT_EQ(test::cpu().render(scene, {.method = Method::seed}, report),
              test::cpu().render(scene, {.method = Method::seed, .accel = Accel::none}, report));
    EXPECT_EQ(test::gpu().render(scene, {.method = Method::seed}, report),
              test::cpu().render(scene, {.method = Method::seed}, report));
}

TEST(Acceleration, TheTreeKeepsEverySphereAndItsFileOrder) {
    const Scene scene = sceneFor({27, 300, 100, 100, 20});
    const SceneBuffers buffers = prepareReference<float>(scene, Accel::bvh);
    ASSERT_FALSE(buffers.nodes.empty());
    std::vector<int> seen(scene.spheres.size(), 0);
    for (const gpu::GpuSphere& s : buffers.spheres) {
        ASSERT_LT(s.order, scene.spheres.size());
        ++seen[s.order];
        EXPECT_EQ(s.materialId, scene.spheres[s.order].materialId);
        EXPECT_EQ(s.radius, float(scene.spheres[s.order].radius));
    }
    for (int count : seen) EXPECT_EQ(count, 1);
    EXPECT_GT(buffers.sceneExtent, 0.0f);
}

TEST(Acceleration, ADeviceWithALoopLimitRefusesALoopItWouldCutShort) {
    if (!test::gpuHasLoopLimit()) GTEST_SKIP() << "this device has no loop limit to refuse a loop for";
    Scene scene = randomScene({.seed = 28, .spheres = 70000, .width = 8, .height = 8});
    RenderReport report;
    try {
        test::gpu().render(scene, {.method = Method::seed, .accel = Accel::none}, report);
        ADD_FAILURE() << "70000 spheres without a BVH were not refused";
    } catch (const InputError& error) {
        const std::string limit = std::to_string(*test::gpu().quirks()->loopLimit);
        EXPECT_NE(std::string(error.what()).find("stops loops at " + limit), std::string::npos) << error.what();
    }
    // With a BVH no loop is that long: the same scene renders.
    EXPECT_NO_THROW(test::gpu().render(scene, {.method = Method::seed, .accel = Accel::bvh}, report));
}

}  // namespace
}  // namespace rt
