// A scene prepared for one method's plan: the std430 buffers of every variant the plan uses
// (host/render/variant.h), BVH included. Made once an image, however many bands it is rendered
// in (host/render/band_render.h), and read by both backends.
#pragma once

#include "render/method.h"
#include "scene/prepare.h"
#include "scene/scene.h"

#include <cstdint>
#include <optional>
#include <string>
#include <tuple>
#include <utility>

namespace rt {

template <Variant V>
using VariantBuffers = SceneBuffersOf<typename VariantRow<V>::Real>;

class PreparedScene {
public:
    // `scene` must outlive the prepared scene.
    PreparedScene(const Scene& scene, Method method, Accel accel);

    const Scene& scene;
    const Method method;
    const Accel accel;
    // Unique in this process: what a device's copy of the buffers is kept under.
    const std::uint64_t id;
    // For --stats: which acceleration the plan's first variant got, and why.
    std::string accelerationNote;

    // The buffers of a variant of the plan.
    template <Variant V>
    const VariantBuffers<V>& buffers() const {
        return *std::get<std::size_t(V)>(buffers_);
    }

private:
    template <std::size_t... I>
    static auto optionalBuffers(std::index_sequence<I...>)
        -> std::tuple<std::optional<VariantBuffers<Variant(I)>>...>;
    decltype(optionalBuffers(std::make_index_sequence<variantCount>())) buffers_;
};

}  // namespace rt
