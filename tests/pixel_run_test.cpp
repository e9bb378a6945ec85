// host/cpu/pixel_run.h and the run functions over it (host/cpu/trace.h's traceRun, the rows'
// traceRun in host/cpu/trace_pixel.cpp, host/render/plan_run.h): a run of a row's pixels must
// come to what its pixels come to one by one, whatever the sampling and wherever the run starts.
#include "cpu/seed.h"
#include "cpu/trace.h"
#include "render/plan_run.h"
#include "scene/parse.h"
#include "support.h"

#include <gtest/gtest.h>

#include <vector>

namespace rt {
namespace {

// A row through the hall of mirrors' contact (row 120): pixels robust flags as uncertain,
// between certain ones (reference_test.cpp's AutosFirstPassEnds... uses the same row).
constexpr unsigned hallRow = 120;

Scene hall() { return loadScene(test::sourceDirectory() / "scenes/stress/hall-of-mirrors-1.0.txt"); }

struct Traced {
    std::vector<Rgb8> rgb;
    std::vector<std::uint8_t> flags;
    std::uint64_t rays = 0;
    friend bool operator==(const Traced&, const Traced&) = default;
};

// count pixels from `first` through traceRun: as one run, or as runs of one pixel each.
template <class TraceRun>
Traced trace(const TraceRun& traceRun, glm::uvec2 first, unsigned count, const SampleLevels& levels,
             bool oneByOne) {
    Traced t{std::vector<Rgb8>(count), std::vector<std::uint8_t>(count, 0xff), 0};
    const cpu::PixelRun run{.first = first, .count = count, .rgb = t.rgb.data(), .flags = t.flags.data()};
    if (!oneByOne) {
        t.rays = traceRun(run, levels);
    } else {
        for (unsigned x = 0; x < count; ++x) t.rays += traceRun(run.pixel(x), levels);
    }
    return t;
}

std::vector<SampleLevels> samplings() { return {gridLevels(1), gridLevels(2), adaptiveLevels()}; }

template <class Row>
void expectRunIsItsPixels(const PreparedScene& prepared, PixelPass pass) {
    const auto traceRun = variantRun<Row>(prepared, pass);
    int flagged = 0;
    for (const SampleLevels& levels : samplings()) {
        // From x = 37, not 0: a run's pixels are its own, wherever it starts.
        const glm::uvec2 first(37, hallRow);
        const Traced whole = trace(traceRun, first, 200, levels, false);
        EXPECT_EQ(whole, trace(traceRun, first, 200, levels, true))
            << "variant " << int(Row::variant) << ", " << levels.size() << " levels";
        std::uint64_t samples = 0;
        for (const auto& level : levels) samples += level.size();
        EXPECT_GE(whole.rays, 200u) << int(Row::variant);
        EXPECT_LE(whole.rays, 200u * samples) << int(Row::variant);
        for (const std::uint8_t f : whole.flags) flagged += (f & RT_FLAG_UNCERTAIN) != 0;
    }
    if constexpr (Row::variant == Variant::robust) {
        EXPECT_GT(flagged, 0) << "the row must hold doubts";
    }
}

TEST(PixelRun, ARowsRunIsItsPixelsTracedOneByOne) {
    const Scene scene = hall();
    expectRunIsItsPixels<VariantRow<Variant::seed>>(PreparedScene(scene, Method::seed, Accel::automatic), {});
    const PreparedScene automatic(scene, Method::automatic, Accel::automatic);
    expectRunIsItsPixels<VariantRow<Variant::robust>>(automatic, {.untilUncertain = true});
    expectRunIsItsPixels<VariantRow<Variant::float64>>(automatic, {});
}

TEST(PixelRun, OneSampleAtThePixelIsThatSampleAsAnAverageOfOne) {
    // traceRun's --spp 1 loop skips the sum; the general loop of samplePixel and averagePixel
    // must give the same bytes for the same cell.
    const SceneBuffers buffers = prepareSeed(loadScene(test::sourceDirectory() / "scenes/codermind.txt"));
    const auto traceSample = [&](glm::vec2 position, unsigned& flags) {
        flags = 0;
        return cpu::traceSeed(buffers, position);
    };
    for (const unsigned y : {0u, 240u, 479u}) {
        const Traced fast = trace([&](const cpu::PixelRun& run, const SampleLevels& levels) {
            return cpu::traceRun<float>(traceSample, run, levels, 0);
        }, {0u, y}, 640, gridLevels(1), false);
        Traced averaged{std::vector<Rgb8>(640), std::vector<std::uint8_t>(640, 0xff), 0};
        const cpu::PixelRun row{.first = {0u, y}, .count = 640, .rgb = averaged.rgb.data(),
                                .flags = averaged.flags.data()};
        for (unsigned x = 0; x < 640; ++x) {
            const cpu::SampleSum<float> sum = cpu::samplePixel<float>(traceSample, {x, y}, gridLevels(1), 0);
            ASSERT_EQ(sum.samples, 1u);
            cpu::averagePixel(sum, row, x);
            ASSERT_EQ(fast.rgb[x], averaged.rgb[x]) << x << ", " << y;
            ASSERT_EQ(fast.flags[x], averaged.flags[x]) << x << ", " << y;
        }
    }
}

TEST(PlanRun, AutoTracesItsRunInFloatAndAgainInDoubleOnlyWhereFloatFlaggedIt) {
    const Scene scene = hall();
    const PreparedScene prepared(scene, Method::automatic, Accel::automatic);
    constexpr float threshold = 8;  // adaptive's: the last level where the samples differ
    const auto robust = variantRun<VariantRow<Variant::robust>>(prepared, {threshold, true});
    const auto exact = variantRun<VariantRow<Variant::float64>>(prepared, {threshold});
    const glm::uvec2 first(0, hallRow);
    const unsigned count = unsigned(scene.width);
    for (const SampleLevels& levels : samplings()) {
        const Traced planned = withPlanRun(prepared, threshold, [&](const auto& planRun) {
            return trace(planRun, first, count, levels, false);
        });
        const Traced floats = trace(robust, first, count, levels, true);
        const Traced doubles = trace(exact, first, count, levels, true);
        std::uint64_t rays = floats.rays;
        int retraced = 0;
        for (unsigned x = 0; x < count; ++x) {
            if (floats.flags[x] & RT_FLAG_UNCERTAIN) {
                ++retraced;
                EXPECT_EQ(planned.rgb[x], doubles.rgb[x]) << x;
                EXPECT_EQ(planned.flags[x], doubles.flags[x] | flagsRetraced) << x;
                rays += trace(exact, first + glm::uvec2(x, 0u), 1, levels, false).rays;
            } else {
                EXPECT_EQ(planned.rgb[x], floats.rgb[x]) << x;
                EXPECT_EQ(planned.flags[x], floats.flags[x]) << x;
            }
        }
        EXPECT_GT(retraced, 0);
        EXPECT_LT(retraced, int(count));
        EXPECT_EQ(planned.rays, rays);
    }
}

}  // namespace
}  // namespace rt
