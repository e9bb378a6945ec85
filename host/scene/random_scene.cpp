#include "scene/random_scene.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace rt {

namespace {

class Numbers {
public:
    explicit Numbers(std::uint32_t seed) : engine_(seed) {}
    double uniform(double low, double high) {
        return low + (high - low) * (double(engine_()) / 4294967296.0);
    }
    std::uint32_t below(std::uint32_t count) { return engine_() % count; }

private:
    std::mt19937 engine_;
};

}  // namespace

Scene randomScene(const RandomSceneOptions& o) {
    Numbers random(o.seed);
    Scene scene;
    scene.source = "random(seed=" + std::to_string(o.seed) + ")";
    scene.width = o.width;
    scene.height = o.height;
    const double area = double(o.width) * double(o.height);
    const double size = std::sqrt(area);
    // Radii shrink as spheres multiply, so few spheres still fill the image and many do not
    // all overlap: n discs of the largest radius would cover the image's area once.
    const double maxRadius = std::sqrt(area / (3.14159 * std::max(1, o.spheres)));
    for (int i = 0; i < o.materials; ++i)
        scene.materials.push_back({.diffuse = {random.uniform(0, 1), random.uniform(0, 1),
                                               random.uniform(0, 1)},
                                   .reflection = random.uniform(0, 0.9)});
    for (int i = 0; i < o.spheres; ++i)
        scene.spheres.push_back(
            {.center = {random.uniform(0, o.width), random.uniform(0, o.height),
                        random.uniform(-size / 2, size / 2)},
             .radius = random.uniform(maxRadius / 8, maxRadius),
             .materialId = random.below(std::uint32_t(o.materials))});
    for (int i = 0; i < o.lights; ++i)
        scene.lights.push_back(
            {.position = {random.uniform(-o.width / 2.0, 1.5 * o.width),
                          random.uniform(-o.height / 2.0, 1.5 * o.height),
                          random.uniform(-3 * size, -size / 2)},
             .intensity = {random.uniform(0.3, 1), random.uniform(0.3, 1), random.uniform(0.3, 1)}});
    return scene;
}

}  // namespace rt
