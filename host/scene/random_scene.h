// Random scenes with a fixed seed, for parity tests and benchmarks. The numbers come straight
// from std::mt19937 (whose output the standard fixes), not from std:: distributions (whose
// output it does not), so a seed gives the same scene with every compiler.
#pragma once

#include "scene/scene.h"

#include <cstdint>

namespace rt {

struct RandomSceneOptions {
    std::uint32_t seed = 1;
    int spheres = 16;
    int width = 640;
    int height = 480;
    int lights = 2;
    int materials = 8;
};

// Spheres scattered over the image's area in front of the tutorial's ray origin, radii scaled
// to the image and the count, diffuse colours and reflections 0 ... 0.9, lights around them.
Scene randomScene(const RandomSceneOptions& options);

}  // namespace rt
