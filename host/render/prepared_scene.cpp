#include "render/prepared_scene.h"

#include "scene/acceleration.h"

#include <atomic>

namespace rt {

namespace {

std::uint64_t nextId() {
    static std::atomic<std::uint64_t> last{0};
    return ++last;
}

}  // namespace

PreparedScene::PreparedScene(const Scene& scene_, Method method_, Accel accel_)
    : scene(scene_), method(method_), accel(accel_), id(nextId()) {
    const MethodPlan& plan = planOf(method);
    const auto prepare = [&](auto row) {
        using Row = decltype(row);
        auto& slot = std::get<std::size_t(Row::variant)>(buffers_);
        if (!slot) slot = Row::prepare(scene, accel);
        return describeAcceleration(*slot, accel);
    };
    accelerationNote = visitVariant(plan.trace, prepare);
    if (plan.whereUncertain) visitVariant(*plan.whereUncertain, prepare);
}

}  // namespace rt
