// --version: the program's version (CMake's, plus `git describe` when built from git), the
// Vulkan loader's, and the device a render would use with its driver, or why there is none.
#pragma once

#include <optional>
#include <ostream>
#include <string>

namespace rt {

void printVersion(std::ostream& out, const std::optional<std::string>& device);

}  // namespace rt
