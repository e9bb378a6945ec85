#include "render/supersampling.h"

#include "base/errors.h"

#include <charconv>
#include <cmath>
#include <cstdlib>

namespace rt {

Sampling samplingFromName(std::string_view name) {
    if (name == "adaptive") return {.adaptive = true};
    int spp = 0;
    const auto [end, error] = std::from_chars(name.data(), name.data() + name.size(), spp);
    const std::string quoted = "--spp " + std::string(name);
    if (error != std::errc() || end != name.data() + name.size() || spp < 1)
        throw InputError(quoted + ": give a square number of samples per pixel (1, 4, 9, 16 ...) "
                                  "or 'adaptive'");
    if (spp > maxGridSize * maxGridSize)
        throw InputError(quoted + ": at most " + std::to_string(maxGridSize * maxGridSize) +
                         " samples per pixel");
    int grid = 1;
    while (grid * grid < spp) ++grid;
    if (grid * grid != spp)
        throw InputError(quoted + ": not a square; the samples form an n x n grid (1, 4, 9, 16 ...)");
    return {.gridSize = grid};
}

std::string samplingName(const Sampling& sampling) {
    return sampling.adaptive ? "adaptive" : std::to_string(samplesPerPixel(sampling));
}

int samplesPerPixel(const Sampling& sampling) {
    return sampling.adaptive ? 0 : sampling.gridSize * sampling.gridSize;
}

std::vector<SampleCell> gridSamples(int gridSize) {
    std::vector<SampleCell> cells;
    const auto n = unsigned(gridSize);
    for (unsigned j = 0; j < n; ++j)
        for (unsigned i = 0; i < n; ++i) cells.push_back({i, j, n});
    return cells;
}

SampleLevels gridLevels(int gridSize) { return {gridSamples(gridSize)}; }

SampleLevels firstPass(const Sampling& sampling) {
    return gridLevels(sampling.adaptive ? 1 : sampling.gridSize);
}

std::size_t leastSamples(const SampleLevels& levels) {
    std::size_t samples = 0;
    for (std::size_t level = 0; level < levels.size(); ++level)
        if (level == 0 || level + 1 < levels.size()) samples += levels[level].size();
    return samples;
}

const SampleLevels& adaptiveLevels() {
    static const SampleLevels levels = [] {
        SampleLevels result{gridSamples(1)};
        for (unsigned n : {3u, 9u}) {
            std::vector<SampleCell> level;
            for (const SampleCell& cell : gridSamples(int(n)))
                if (cell.i % 3 != 1 || cell.j % 3 != 1) level.push_back(cell);
            result.push_back(level);
        }
        return result;
    }();
    return levels;
}

std::vector<glm::uvec2> pixelsToRefine(const Image& coarse, float threshold) {
    // A channel's difference is a whole number of steps, so it lies beyond the threshold where
    // it exceeds the threshold's whole part (255 for a NaN, which no difference exceeds).
    const int most = !(threshold < 255) ? 255 : threshold < 0 ? -1 : int(std::floor(threshold));
    const auto differ = [most](Rgb8 a, Rgb8 b) {
        return std::abs(a.r - b.r) > most || std::abs(a.g - b.g) > most || std::abs(a.b - b.b) > most;
    };
    // Each pair of neighbours is compared once (right, and the three below), and marks both of
    // its pixels; row by row, the borders' missing neighbours left out.
    const auto width = std::size_t(coarse.width), height = std::size_t(coarse.height);
    std::vector<char> marked(coarse.pixels.size(), 0);
    for (std::size_t y = 0; y < height; ++y) {
        const Rgb8* row = coarse.pixels.data() + y * width;
        char* mark = marked.data() + y * width;
        for (std::size_t x = 0; x + 1 < width; ++x)
            if (differ(row[x], row[x + 1])) mark[x] = mark[x + 1] = 1;
        if (y + 1 == height) break;
        const Rgb8* below = row + width;
        char* markBelow = mark + width;
        for (std::size_t x = 0; x < width; ++x) {
            if (x > 0 && differ(row[x], below[x - 1])) mark[x] = markBelow[x - 1] = 1;
            if (differ(row[x], below[x])) mark[x] = markBelow[x] = 1;
            if (x + 1 < width && differ(row[x], below[x + 1])) mark[x] = markBelow[x + 1] = 1;
        }
    }
    std::vector<glm::uvec2> pixels;
    for (std::size_t i = 0; i < marked.size(); ++i)
        if (marked[i]) pixels.push_back({unsigned(i % width), unsigned(i / width)});
    return pixels;
}

}  // namespace rt
