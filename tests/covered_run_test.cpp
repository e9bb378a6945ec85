// host/cpu/covered_run.h: a run with the background's cells left out comes to the very bytes,
// flags and ray counts of the run traced whole, wherever it starts and ends, in every variant
// and sampling;
// and it does leave pixels out (the default scene is three fifths background).
#include "cpu/covered_run.h"

#include "render/plan_run.h"
#include "scene/parse.h"
#include "support.h"

#include <gtest/gtest.h>

#include <vector>

namespace rt {
namespace {

struct Row {
    std::vector<Rgb8> rgb;
    std::vector<std::uint8_t> flags;
    std::uint64_t rays = 0, counted = 0;  // returned; counted by cpu::raysTraced
    friend bool operator==(const Row&, const Row&) = default;
};

template <class Run>
Row trace(const Run& run, glm::uvec2 first, unsigned count) {
    Row r{std::vector<Rgb8>(count, Rgb8{1, 2, 3}), std::vector<std::uint8_t>(count, 0xff)};
    const std::uint64_t before = cpu::raysTraced;
    r.rays = run(cpu::PixelRun{.first = first, .count = count, .rgb = r.rgb.data(), .flags = r.flags.data()});
    r.counted = cpu::raysTraced - before;
    return r;
}

template <class Variant>
void expectTheWholeRunsBytes(const PreparedScene& prepared, std::size_t& leftOut) {
    const auto& buffers = prepared.buffers<Variant::variant>();
    auto uncovered = buffers;
    uncovered.cover = PrimaryCover{};
    // Adaptive sampling's levels with a threshold (the last level skipped where the ones before
    // agree) and with none (every level traced: a spread of 0 is not within -1).
    const std::vector<std::pair<SampleLevels, float>> samplings{
        {gridLevels(1), 8.0f}, {gridLevels(2), 8.0f}, {adaptiveLevels(), 8.0f}, {adaptiveLevels(), -1.0f}};
    for (const auto& [levels, threshold] : samplings)
    for (const unsigned y : {100u, 140u, 290u, 300u, 479u})
        for (const auto& [x, count] : {std::pair{0u, 640u}, std::pair{37u, 200u}, std::pair{133u, 1u}, std::pair{7u, 9u}}) {
            const glm::uvec2 first(x, y);
            // The variant's own run function does the leaving out; its stretches go to
            // cpu::traceRun. Against it: the same run through buffers with no cover.
            const PixelPass pass{.threshold = threshold};
            const Row covered = trace([&](const cpu::PixelRun& run) {
                return Variant::traceRun(buffers, run, levels, pass);
            }, first, count);
            const Row whole = trace([&](const cpu::PixelRun& run) {
                return Variant::traceRun(uncovered, run, levels, pass);
            }, first, count);
            EXPECT_EQ(covered, whole) << "variant " << int(Variant::variant) << ", row " << y << " from "
                                      << x << ", " << levels.size() << " levels, threshold " << threshold;
            for (unsigned i = 0; i < count; ++i)
                leftOut += !buffers.cover.metAt((x + i) / RT_CELL_SIZE, y / RT_CELL_SIZE);
        }
}

TEST(CoveredRun, GivesTheWholeRunsBytesFlagsAndRays) {
    const Scene scene = loadScene(test::sourceDirectory() / "scenes/codermind.txt");
    std::size_t leftOut = 0;
    expectTheWholeRunsBytes<VariantRow<Variant::seed>>(PreparedScene(scene, Method::seed, Accel::automatic), leftOut);
    const PreparedScene automatic(scene, Method::automatic, Accel::automatic);
    expectTheWholeRunsBytes<VariantRow<Variant::robust>>(automatic, leftOut);
    expectTheWholeRunsBytes<VariantRow<Variant::float64>>(automatic, leftOut);
    EXPECT_GT(leftOut, 3000u);
}

}  // namespace
}  // namespace rt
