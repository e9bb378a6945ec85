// A method is data: its name, what it promises, and (in each backend) the kernel it selects.
// Adding a method adds a row here and one case per backend (host/cpu/cpu_backend.cpp,
// host/vulkan/shaders.cpp).
#pragma once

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

struct MethodInfo {
    Method method;
    std::string_view name;
    std::string_view summary;
};

std::span<const MethodInfo> allMethods();
const MethodInfo& methodInfo(Method method);
Method methodFromName(std::string_view name);  // InputError listing the known names
std::string methodNames();                       // "seed|..." for --help

}  // namespace rt
