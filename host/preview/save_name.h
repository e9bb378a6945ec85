// The file the preview's S key saves to: the first of NAME.EXT, NAME-2.EXT, NAME-3.EXT, ...
// that does not exist yet, so that saving never overwrites an earlier image.
#pragma once

#include <filesystem>

namespace rt {

std::filesystem::path nextFreeName(const std::filesystem::path& wanted);

}  // namespace rt
