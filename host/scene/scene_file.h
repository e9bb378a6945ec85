// Reading a scene file's bytes, refusing what cannot be a scene text before the parser sees it:
// a path that is missing, a directory or unreadable, a file larger than a scene text may be,
// and binary data (read in chunks, so /dev/zero or /dev/urandom is refused at once).
#pragma once

#include "base/errors.h"

#include <cstddef>
#include <filesystem>
#include <string>

namespace rt {

// The largest scene text: far beyond any real scene (a million spheres take about 130 MB),
// and small enough that every position in it fits in 32 bits and every line number in an int.
inline constexpr std::size_t maxSceneBytes = std::size_t(1) << 30;

// The file's text; `-` reads standard input. Throws InputError naming the file (and the line,
// for binary data).
std::string readSceneFile(const std::filesystem::path& path);

// What messages call the file: its path, or `<stdin>` for `-`.
std::string sceneSourceName(const std::filesystem::path& path);

}  // namespace rt
