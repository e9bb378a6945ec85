// One pixel as a method's plan traces it on the CPU (host/render/method.h): its trace
// variant's CPU twin, then, where the plan has one and that variant flagged the pixel, the
// whole pixel again in the second variant. The CPU backend runs it for every pixel, the GPU
// backend for the pixels its device could not finish.
#pragma once

#include "cpu/pixel_result.h"
#include "layout.h"
#include "render/method_report.h"
#include "render/prepared_scene.h"

namespace rt {

// A pixel the plan's second variant traced again: uncertain in the first by definition.
inline cpu::PixelResult retraced(cpu::PixelResult result) {
    result.flags |= flagsRetraced;
    return result;
}

// The pixel function of one variant of a prepared scene: (pixel, levels) -> PixelResult.
template <class Row>
auto variantPixel(const PreparedScene& prepared, PixelPass pass) {
    return [&buffers = prepared.buffers<Row::variant>(), pass](glm::uvec2 pixel,
                                                               const SampleLevels& levels) {
        return Row::pixel(buffers, pixel, levels, pass);
    };
}

// Calls use(tracePixel) with the plan's pixel function, chosen once, not once a pixel.
template <class Use>
decltype(auto) withPlanPixel(const PreparedScene& prepared, float threshold, Use&& use) {
    const MethodPlan& plan = planOf(prepared.method);
    return visitVariant(plan.trace, [&](auto first) -> decltype(auto) {
        if (!plan.whereUncertain) return use(variantPixel<decltype(first)>(prepared, {threshold}));
        // The first variant's uncertain pixels are traced again: its traces may end there.
        const auto firstPixel = variantPixel<decltype(first)>(prepared, {threshold, true});
        return visitVariant(*plan.whereUncertain, [&](auto second) -> decltype(auto) {
            const auto secondPixel = variantPixel<decltype(second)>(prepared, {threshold});
            return use([&](glm::uvec2 pixel, const SampleLevels& levels) {
                const cpu::PixelResult fast = firstPixel(pixel, levels);
                if (!(fast.flags & RT_FLAG_UNCERTAIN)) return fast;
                cpu::PixelResult exact = retraced(secondPixel(pixel, levels));
                exact.rays += fast.rays;
                return exact;
            });
        });
    });
}

}  // namespace rt
