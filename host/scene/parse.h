// Reading the tutorial's v1.0 scene text into rt::Scene, strictly: every problem is an
// InputError "source:line: Section: problem" naming the original line, so a user can
// fix the file; harmless oddities (unknown keys, unused sections) become warnings.
#pragma once

#include "errors.h"
#include "scene/scene.h"

#include <filesystem>
#include <string>
#include <string_view>

namespace rt {

// Parses the tutorial's v1.0 scene text. `source` is the name used in messages.
// Throws InputError("source:line: Section: problem") on the first error.
Scene parseScene(std::string_view text, std::string source);

// Reads a file and parses it. Refuses (InputError naming the file) a path that is a
// directory, does not exist, cannot be read, or holds binary data (a NUL byte or other
// control characters except tab/CR/LF; says at which line).
Scene loadScene(const std::filesystem::path& path);

}  // namespace rt
