// The GPU kernel against its CPU twin (host/cpu/): the same bytes on lavapipe, for the default
// scene and for random scenes of 1 ... 256 spheres at sizes that do not divide the workgroup.
#include "scene/parse.h"
#include "scene/random_scene.h"
#include "support.h"

#include <gtest/gtest.h>

namespace rt {
namespace {

TEST(Parity, DefaultSceneGpuEqualsCpu) {
    const Scene scene = loadScene(test::sourceDirectory() / "scenes/codermind.txt");
    test::expectParity(test::render(test::gpu(), scene), test::render(test::cpu(), scene),
                       "codermind.txt");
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

}  // namespace
}  // namespace rt
