// host/preview/preview_state.cpp: what the preview shows, what its title says, and that a
// broken scene file keeps the last good scene.
#include "preview/preview_state.h"

#include "base/errors.h"
#include "render/method.h"
#include "scene/random_scene.h"
#include "scene/scene_text.h"
#include "support.h"

#include <gtest/gtest.h>

namespace rt {
namespace {

class PreviewStateTest : public testing::Test {
protected:
    PreviewStateTest() { test::writeText(path, sceneText(randomScene({.width = 64, .height = 32}))); }

    test::TemporaryDirectory directory;
    std::filesystem::path path = directory / "tiny.txt";
};

TEST_F(PreviewStateTest, TheTitleNamesSceneMethodBackendSamplesAndTime) {
    PreviewState state(path, {}, BackendKind::gpu);
    EXPECT_EQ(state.title(), "tiny.txt | seed | gpu | 1 spp | rendering");
    state.rendered(12.34);
    EXPECT_EQ(state.title(), "tiny.txt | seed | gpu | 1 spp | 12.3 ms");
    state.switchBackend();
    EXPECT_EQ(state.backend(), BackendKind::cpu);
    EXPECT_EQ(state.title(), "tiny.txt | seed | cpu | 1 spp | 12.3 ms");
    state.switchBackend();
    EXPECT_EQ(state.backend(), BackendKind::gpu);
}

TEST_F(PreviewStateTest, ALostGpuIsInTheTitleUntilTheWindowHasADeviceAgain) {
    PreviewState state(path, {}, BackendKind::gpu);
    state.rendering();
    state.gpuLost(true);
    EXPECT_TRUE(state.gpuLost());
    EXPECT_EQ(state.title(), "tiny.txt | GPU lost: B for the CPU, R to retry | seed | gpu | 1 spp");
    state.gpuLost(false);
    EXPECT_EQ(state.title(), "tiny.txt | seed | gpu | 1 spp | rendering");
}

TEST_F(PreviewStateTest, ABrokenFileKeepsTheLastGoodSceneAndTheTitleSaysWhy) {
    PreviewState state(path, {}, BackendKind::gpu);
    state.rendered(1);
    test::writeText(path, sceneText(randomScene({.width = 20, .height = 10})));
    EXPECT_TRUE(state.reload());
    EXPECT_EQ(state.scene().width, 20);

    test::writeText(path, "Scene { Version.Major = 3; Version.Minor = 0; }\n");
    EXPECT_FALSE(state.reload());
    EXPECT_EQ(state.scene().width, 20);
    EXPECT_NE(state.error().find("tiny.txt:1: Scene: unsupported version 3.0"), std::string::npos)
        << state.error();
    EXPECT_EQ(state.title(), "tiny.txt | error: " + state.error() + " | seed | gpu | 1 spp | 1.0 ms");

    std::filesystem::remove(path);
    EXPECT_FALSE(state.reload());
    EXPECT_NE(state.error().find("tiny.txt"), std::string::npos) << state.error();

    test::writeText(path, sceneText(randomScene({.width = 30, .height = 10})));
    EXPECT_TRUE(state.reload());
    EXPECT_EQ(state.error(), "");
    EXPECT_EQ(state.scene().width, 30);
}

TEST_F(PreviewStateTest, ABadFileAtTheStartIsAnInputError) {
    test::writeText(path, "nonsense");
    EXPECT_THROW(PreviewState(path, {}, BackendKind::gpu), InputError);
}

TEST_F(PreviewStateTest, TheMethodGoesRoundAllMethods) {
    PreviewState state(path, {}, BackendKind::cpu);
    for (const MethodInfo& method : allMethods()) {
        EXPECT_EQ(state.settings().method, method.method);
        state.cycleMethod();
    }
    EXPECT_EQ(state.settings().method, allMethods().front().method);
}

TEST_F(PreviewStateTest, PlusAndMinusStepThroughTheSamplingsAndStopAtTheEnds) {
    PreviewState state(path, {}, BackendKind::gpu);
    state.rendered(1);
    EXPECT_FALSE(state.changeSamples(-1));  // one ray is the fewest
    std::vector<std::string> titles;
    while (state.changeSamples(+1)) titles.push_back(state.title());
    ASSERT_EQ(titles.size(), 6u);
    EXPECT_NE(titles[0].find("| adaptive |"), std::string::npos) << titles[0];
    EXPECT_NE(titles[1].find("| 4 spp |"), std::string::npos) << titles[1];
    EXPECT_NE(titles[5].find("| 1024 spp |"), std::string::npos) << titles[5];
    EXPECT_EQ(state.settings().sampling, Sampling{.gridSize = 32});
    for (int i = 0; i < 6; ++i) EXPECT_TRUE(state.changeSamples(-1));
    EXPECT_EQ(state.settings().sampling, Sampling{.gridSize = 1});
}

TEST_F(PreviewStateTest, AnAdaptiveThresholdFromTheCommandLineStays) {
    PreviewState state(path, {.sampling = {.adaptive = true, .threshold = 3}}, BackendKind::gpu);
    EXPECT_TRUE(state.changeSamples(+1));
    EXPECT_TRUE(state.changeSamples(-1));
    EXPECT_EQ(state.settings().sampling, (Sampling{.adaptive = true, .threshold = 3}));
}

}  // namespace
}  // namespace rt
