// What a tutorial user runs: the Codermind tutorial's algorithm as plain C++ on one thread, in
// its own words (its `vecteur`, its hitSphere, its loop of at most ten bounces), compiled like
// the rest of the project. The benchmark's baseline for "how much faster than the tutorial".
#pragma once

#include "image/image.h"
#include "scene/scene.h"

namespace rt::peers {

Image renderTutorial(const Scene& scene);

}  // namespace rt::peers
