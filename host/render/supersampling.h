// Which samples a pixel gets, on both backends: a fixed stratified grid of n x n cells over
// the pixel's square, or adaptive sampling, which traces one ray per pixel and more only where
// the image needs them. The order samples are summed in is fixed here, so the GPU and the CPU
// add the same floats in the same order (the positions: shaders/sampling.glsl and
// host/cpu/sampling.h).
#pragma once

#include "image/image.h"

#include <glm/vec2.hpp>
#include <string>
#include <string_view>
#include <vector>

namespace rt {

struct Sampling {
    int gridSize = 1;       // fixed grid: gridSize x gridSize samples; 1 is the tutorial's ray
    bool adaptive = false;  // one ray, then 3 x 3, then 9 x 9 where neighbours or samples differ
    // Adaptive: how many 8-bit steps neighbours (or a pixel's samples) may differ by in any
    // channel before the pixel gets more samples. Chosen by measurement (docs/benchmarks.md).
    float threshold = 8.0f;

    friend bool operator==(const Sampling&, const Sampling&) = default;
};

inline constexpr int maxGridSize = 32;  // 1024 samples: the sampling reference

// "1", "4", ... "1024" or "adaptive"; InputError for anything else (not a square, too many).
Sampling samplingFromName(std::string_view name);
std::string samplingName(const Sampling& sampling);  // "16" or "adaptive"
int samplesPerPixel(const Sampling& sampling);        // the grid's count; 0 for adaptive

// Cell (i, j) of the n x n grid over a pixel.
struct SampleCell {
    unsigned i = 0, j = 0, n = 1;
    friend bool operator==(const SampleCell&, const SampleCell&) = default;
};

// A pixel's samples in the order they are summed, in levels: every level but the last is
// traced; the last, where there are several, only while the samples so far differ by more
// than the threshold.
using SampleLevels = std::vector<std::vector<SampleCell>>;

// The samples every pixel takes: each level but the last, or the only one.
std::size_t leastSamples(const SampleLevels& levels);

// A fixed grid's samples, row by row: one level.
std::vector<SampleCell> gridSamples(int gridSize);
SampleLevels gridLevels(int gridSize);

// Adaptive sampling, for a pixel it refines: level 0 is the centre, level 1 the rest of the
// 3 x 3 grid, level 2 the rest of the 9 x 9 grid (each grid's cell centres are cells of the
// next: (i, j) of 3 x 3 is (3i + 1, 3j + 1) of 9 x 9). Every refined pixel gets levels 0 and
// 1; level 2 only if its first nine samples differ by more than the threshold.
const SampleLevels& adaptiveLevels();

// The first pass over every pixel: the grid, or adaptive sampling's one ray.
SampleLevels firstPass(const Sampling& sampling);

// Adaptive sampling's first decision, on the one-ray image: the pixels, row by row, that
// differ from one of their eight neighbours by more than threshold steps in some channel.
std::vector<glm::uvec2> pixelsToRefine(const Image& coarse, float threshold);

}  // namespace rt
