// host/cpu/covered_run.h: a run with the background's cells left out comes to the very bytes,
// flags and ray counts of the run traced whole, wherever it starts and ends, in every variant;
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
    for (const unsigned y : {100u, 140u, 290u, 300u, 479u})
        for (const auto& [x, count] : {std::pair{0u, 640u}, std::pair{37u, 200u}, std::pair{133u, 1u}, std::pair{7u, 9u}}) {
            const glm::uvec2 first(x, y);
            // The variant's own run function does the leaving out; its stretches go to
            // cpu::traceRun. Against it: the same run through buffers with no cover.
            const Row covered = trace([&](const cpu::PixelRun& run) {
                return Variant::traceRun(buffers, run, gridLevels(1), {});
            }, first, count);
            auto uncovered = buffers;
            uncovered.cover = PrimaryCover{};
            const Row whole = trace([&](const cpu::PixelRun& run) {
                return Variant::traceRun(uncovered, run, gridLevels(1), {});
            }, first, count);
            EXPECT_EQ(covered, whole) << "variant " << int(Variant::variant) << ", row " << y << " from " << x;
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
