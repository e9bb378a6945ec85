// What a tutorial user runs: the Codermind tutorial's algorithm as plain C++ on one thread, in
// its own words (its `vecteur`, its hitSphere, its loop of at most ten bounces), compiled like
// the rest of the project. The benchmark's baseline for "how much faster than the tutorial".
#pragma once

#include "image/image.h"
#include "scene/scene.h"

#include <cstdint>

namespace rt::peers {

// sphereTests, when given: how many ray-sphere tests the image took (hitSphere calls), the
// brute-force work the bench divides by time to compare with the FMA ceiling.
Image renderTutorial(const Scene& scene, std::uint64_t* sphereTests = nullptr);

}  // namespace rt::peers
