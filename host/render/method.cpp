#include "render/method.h"

#include "base/errors.h"

#include <array>

namespace rt {

namespace {

constexpr std::array methods{
    MethodInfo{Method::seed, "seed",
               "the tutorial as written: float, t > 0.1, 10 bounces, rays from z = -1000",
               {Variant::seed}},
    MethodInfo{Method::robust, "robust",
               "the reference semantics in float: no clipping, no epsilon, bounces until settled",
               {Variant::robust}},
    MethodInfo{Method::float64, "double", "the reference semantics in double: the reference",
               {Variant::float64}},
    MethodInfo{Method::automatic, "auto",
               "robust float, and double for the pixels where float may be off by a step",
               {Variant::robust, Variant::float64}},
};

}  // namespace

std::span<const MethodInfo> allMethods() { return methods; }

const MethodInfo& methodInfo(Method method) {
    for (const MethodInfo& info : methods)
        if (info.method == method) return info;
    throw RuntimeError("unknown method id");
}

Method methodFromName(std::string_view name) {
    for (const MethodInfo& info : methods)
        if (info.name == name) return info.method;
    throw InputError("unknown method '" + std::string(name) + "' (known: " + methodNames() + ")");
}

std::string methodNames() {
    std::string names;
    for (const MethodInfo& info : methods) {
        if (!names.empty()) names += "|";
        names += info.name;
    }
    return names;
}

}  // namespace rt
