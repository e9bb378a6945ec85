// The tracer's variants, one row each: the arithmetic a kernel and its CPU twin share. A
// method (host/render/method.h) is a plan over these rows. Each row carries its real type, how
// the scene is prepared for it, how far its rounding can move a hit (the BVH grows its boxes by
// that), its kernel's SPIR-V and its CPU pixel function, over a run of a row's pixels. Adding a
// variant adds an enumerator, a specialisation below, its case in visitVariant() and its
// members' definitions, each beside its concept (DEVELOPERS.md, "Adding a method").
#pragma once

#include "cpu/pixel_run.h"
#include "render/supersampling.h"
#include "scene/prepare.h"

#include <glm/vec2.hpp>

#include <cstdint>
#include <span>

namespace rt {

enum class Variant {
    seed,    // the tutorial's float arithmetic, as written
    robust,  // the reference semantics in float, flagging uncertain pixels
    float64  // the reference semantics in double
};
inline constexpr std::size_t variantCount = 3;

struct SceneExtent;  // host/scene/acceleration.h

// How a pass traces its pixels on the CPU: the adaptive threshold its levels refine by, and
// whether the plan traces an uncertain pixel again (the kernel's RT_TRACE_UNTIL_UNCERTAIN), so a
// reference trace may end at its first doubt.
struct PixelPass {
    float threshold = 0;
    bool untilUncertain = false;
};

// How a build of a row's kernel samples (shaders/trace.comp): `single`, one sample of each
// pixel of a tile, written straight to it (RT_ONE_SAMPLE: a render at 1 spp, whose kernel then
// holds no code for sums and lists, which lavapipe 22.3 would run anyway); `summed`, one sample
// a dispatch added to each item's sum, of a tile or a pixel list; `loop`, several of an item's
// samples in one invocation (RT_SAMPLE_LOOP).
enum class SampleKernel { single, summed, loop };

// Which build of a row's kernel a pipeline takes (host/vulkan/shaders.cpp): how it samples, and
// tree, the one with the tree's and cells' walks (without: RT_WITHOUT_TREE, for a scene that
// has neither).
struct KernelBuild {
    SampleKernel sampling = SampleKernel::summed;
    bool tree = true;
    // Robust's, for buffers with exactSpheres: primary hits found again in double
    // (RT_PRIMARY_IN_DOUBLE, shaders/primary_hit.glsl), which needs shaderFloat64.
    bool primaryInDouble = false;
    friend auto operator<=>(const KernelBuild&, const KernelBuild&) = default;
};

template <Variant V>
struct VariantRow;

template <>
struct VariantRow<Variant::seed> {
    using Real = float;
    static constexpr Variant variant = Variant::seed;
    static SceneBuffersOf<Real> prepare(const Scene& scene, Accel accel);
    static double boxGrowth(double radius, const SceneExtent& extent);
    static std::span<const std::uint32_t> kernel(KernelBuild build);
    static std::uint64_t traceRun(const SceneBuffersOf<Real>& buffers, const cpu::PixelRun& run,
                                  const SampleLevels& levels, const PixelPass& pass);
};

template <>
struct VariantRow<Variant::robust> {
    using Real = float;
    static constexpr Variant variant = Variant::robust;
    static SceneBuffersOf<Real> prepare(const Scene& scene, Accel accel);
    static double boxGrowth(double radius, const SceneExtent& extent);
    static std::span<const std::uint32_t> kernel(KernelBuild build);
    static std::uint64_t traceRun(const SceneBuffersOf<Real>& buffers, const cpu::PixelRun& run,
                                  const SampleLevels& levels, const PixelPass& pass);
};

template <>
struct VariantRow<Variant::float64> {
    using Real = double;
    static constexpr Variant variant = Variant::float64;
    static SceneBuffersOf<Real> prepare(const Scene& scene, Accel accel);
    static double boxGrowth(double radius, const SceneExtent& extent);
    static std::span<const std::uint32_t> kernel(KernelBuild build);
    static std::uint64_t traceRun(const SceneBuffersOf<Real>& buffers, const cpu::PixelRun& run,
                                  const SampleLevels& levels, const PixelPass& pass);
};

// Calls f(VariantRow<v>{}): the one switch from a variant chosen at run time to its row.
template <class F>
decltype(auto) visitVariant(Variant v, F&& f) {
    switch (v) {
    case Variant::seed: return f(VariantRow<Variant::seed>{});
    case Variant::robust: return f(VariantRow<Variant::robust>{});
    case Variant::float64: break;
    }
    return f(VariantRow<Variant::float64>{});
}

template <class Row>
inline constexpr bool needsFloat64 = std::is_same_v<typename Row::Real, double>;

// Whether a row's kernel for these buffers needs the device's shaderFloat64: double's, and
// robust's where it finds primary hits again in double (exactSpheres: shaders/primary_hit.glsl).
template <class Row>
bool kernelNeedsFloat64(const SceneBuffersOf<typename Row::Real>& buffers) {
    return needsFloat64<Row> || !buffers.exactSpheres.empty();
}

}  // namespace rt
