// A run of pixels as a method's plan traces it on the CPU (host/render/method.h): its trace
// variant's CPU twin over the run, then, where the plan has one, its second variant for each
// pixel the first flagged. The CPU backend runs it over every row, the GPU backend over the
// pixels its device could not finish.
#pragma once

#include "cpu/pixel_run.h"
#include "layout.h"
#include "render/method_report.h"
#include "render/prepared_scene.h"

namespace rt {

// The pixels of a run the plan's second variant traced again: uncertain in the first by
// definition.
inline void markRetraced(const cpu::PixelRun& run) {
    for (unsigned x = 0; x < run.count; ++x) run.flags[x] |= flagsRetraced;
}

// The run function of one variant of a prepared scene: (run, levels) -> rays traced.
template <class Row>
auto variantRun(const PreparedScene& prepared, PixelPass pass) {
    return [&buffers = prepared.buffers<Row::variant>(), pass](const cpu::PixelRun& run,
                                                               const SampleLevels& levels) {
        return Row::traceRun(buffers, run, levels, pass);
    };
}

// Calls use(traceRun) with the plan's run function, chosen once, not once a pixel.
template <class Use>
decltype(auto) withPlanRun(const PreparedScene& prepared, float threshold, Use&& use) {
    const MethodPlan& plan = planOf(prepared.method);
    return visitVariant(plan.trace, [&](auto first) -> decltype(auto) {
        if (!plan.whereUncertain) return use(variantRun<decltype(first)>(prepared, {threshold}));
        // The first variant's uncertain pixels are traced again: its traces may end there.
        const auto firstRun = variantRun<decltype(first)>(prepared, {threshold, true});
        return visitVariant(*plan.whereUncertain, [&](auto second) -> decltype(auto) {
            const auto secondRun = variantRun<decltype(second)>(prepared, {threshold});
            return use([&](const cpu::PixelRun& run, const SampleLevels& levels) {
                std::uint64_t rays = firstRun(run, levels);
                for (unsigned x = 0; x < run.count; ++x) {
                    if (!(run.flags[x] & RT_FLAG_UNCERTAIN)) continue;
                    const cpu::PixelRun pixel = run.pixel(x);
                    rays += secondRun(pixel, levels);
                    markRetraced(pixel);
                }
                return rays;
            });
        });
    });
}

}  // namespace rt
