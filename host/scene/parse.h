// Reading the tutorial's v1.0 scene text into rt::Scene, strictly: every problem is an
// InputError "source:line: Section: problem" naming the original line, so a user can
// fix the file; harmless oddities (unknown keys, unused sections) become warnings.
#pragma once

#include "base/errors.h"
#include "scene/scene.h"

#include <filesystem>
#include <string>
#include <string_view>

namespace rt {

// Parses the tutorial's v1.0 scene text. `source` is the name used in messages.
// Throws InputError("source:line: Section: problem") on the first error. Scene::warnings holds
// the first 100 warnings by line, then one line that counts the others.
Scene parseScene(std::string_view text, std::string source);

// Reads a file and parses it. Refuses (InputError naming the file) a path that is a
// directory, does not exist, cannot be read, is larger than 1 GiB, or holds binary data (a
// NUL byte or other control characters except tab/CR/LF; says at which line): see
// scene/scene_file.h. Time and memory are linear in the file; the parser works in the
// file's own buffer.
Scene loadScene(const std::filesystem::path& path);

}  // namespace rt
