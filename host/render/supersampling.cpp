#include "render/supersampling.h"

#include "base/errors.h"

#include <charconv>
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
    const auto differ = [threshold](Rgb8 a, Rgb8 b) {
        return float(std::abs(a.r - b.r)) > threshold || float(std::abs(a.g - b.g)) > threshold ||
               float(std::abs(a.b - b.b)) > threshold;
    };
    // Each pair of neighbours is compared once, and marks both of its pixels.
    std::vector<char> marked(coarse.pixels.size(), 0);
    const auto index = [&](int x, int y) { return std::size_t(y) * std::size_t(coarse.width) + std::size_t(x); };
    for (int y = 0; y < coarse.height; ++y)
        for (int x = 0; x < coarse.width; ++x) {
            const Rgb8 p = coarse.at(x, y);
            for (const auto& [dx, dy] : {std::pair{1, 0}, {-1, 1}, {0, 1}, {1, 1}}) {
                const int qx = x + dx, qy = y + dy;
                if (qx < 0 || qx >= coarse.width || qy >= coarse.height) continue;
                if (differ(p, coarse.at(qx, qy))) marked[index(x, y)] = marked[index(qx, qy)] = 1;
            }
        }
    std::vector<glm::uvec2> pixels;
    for (int y = 0; y < coarse.height; ++y)
        for (int x = 0; x < coarse.width; ++x)
            if (marked[index(x, y)]) pixels.push_back({x, y});
    return pixels;
}

}  // namespace rt
