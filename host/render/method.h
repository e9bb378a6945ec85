// A method is data: its name, what it promises, and its plan over the tracer's variants
// (host/render/variant.h). Both backends follow the plan and nothing else, so adding a method
// adds a row here; adding a variant is described in host/render/variant.h.
#pragma once

#include "render/variant.h"

#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace rt {

enum class Method {
    seed,     // the tutorial as written
    robust,   // the reference semantics in float
    float64,  // the reference semantics in double: the reference itself ("double")
    automatic // "auto": float where float is enough, double for the pixels that need it
};

// Every pixel is traced by `trace`; a pixel that variant flags RT_FLAG_UNCERTAIN is traced
// again, whole, by `whereUncertain` when the plan has one (and keeps its flag otherwise).
struct MethodPlan {
    Variant trace;
    std::optional<Variant> whereUncertain;
};

struct MethodInfo {
    Method method;
    std::string_view name;
    std::string_view summary;
    MethodPlan plan;
};

std::span<const MethodInfo> allMethods();
const MethodInfo& methodInfo(Method method);
inline const MethodPlan& planOf(Method method) { return methodInfo(method).plan; }
Method methodFromName(std::string_view name);  // InputError listing the known names
std::string methodNames();                       // "seed|..." for --help

}  // namespace rt
