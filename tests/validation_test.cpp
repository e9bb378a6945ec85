// host/vulkan/context.cpp and validation.cpp at ValidationLevel::thorough: every render path of
// the GPU backend under synchronisation validation, GPU-assisted validation (the layer
// instruments the kernel and checks its buffer accesses on the device) and best practices.
// Any message fails the render that caused it; the justified best-practices warnings are
// listed, each with its reason, in host/vulkan/validation.cpp.
#include "scene/random_scene.h"
#include "support.h"

#include <gtest/gtest.h>

namespace rt {
namespace {

Backend& thorough() {
    static const std::unique_ptr<Backend> backend = makeBackend(
        {.kind = BackendKind::gpu, .validation = true, .thoroughValidation = true});
    return *backend;
}

// Also checks the image: validation must not change a single byte.
void renderBoth(const Scene& scene, const std::string& what) {
    test::expectParity(test::render(thorough(), scene), test::render(test::cpu(), scene), what);
}

TEST(ThoroughValidation, OneTile) {
    renderBoth(randomScene({.seed = 3, .spheres = 12, .width = 160, .height = 120}), "one tile");
}

// 5000 pixels wide: two dispatches (4096 and 904 columns) into one readback buffer, each
// waited for and read before the next overwrites it: the hazard sync validation looks for.
TEST(ThoroughValidation, TilesOneAfterAnother) {
    renderBoth(randomScene({.seed = 4, .spheres = 8, .width = 5000, .height = 8}), "two tiles");
}

// No lights and no spheres: buffers of one unused element, which must still be bound.
TEST(ThoroughValidation, EmptyBuffers) {
    Scene scene = randomScene({.seed = 5, .spheres = 4, .width = 64, .height = 48});
    scene.lights.clear();
    renderBoth(scene, "no lights");
    scene.spheres.clear();
    renderBoth(scene, "no spheres");
}

// A second render on the same backend reuses its pipeline, command pool and fence.
TEST(ThoroughValidation, RendersAgainOnTheSameBackend) {
    const Scene scene = randomScene({.seed = 6, .spheres = 6, .width = 96, .height = 64});
    renderBoth(scene, "first");
    renderBoth(scene, "again");
}

// Supersampling: dispatches that add to running sums one after another in one submission,
// the refine pass's pixel list, and auto's second pass over a list in double, with samples.
TEST(ThoroughValidation, SamplesSumsAndPixelLists) {
    const Scene scene = randomScene({.seed = 7, .spheres = 10, .width = 64, .height = 48});
    for (const char* method : {"seed", "auto"})
        for (const char* spp : {"4", "adaptive"}) {
            const RenderSettings settings{.method = methodFromName(method),
                                          .sampling = samplingFromName(spp)};
            RenderReport gpuReport, cpuReport;
            test::expectParity(thorough().render(scene, settings, gpuReport),
                               test::cpu().render(scene, settings, cpuReport),
                               std::string(method) + " spp " + spp);
        }
}

}  // namespace
}  // namespace rt
