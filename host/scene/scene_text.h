// Writes a Scene back in the tutorial's v1.0 format; parseScene(sceneText(s)) gives s again
// (every number is printed with enough digits to read back the same double).
#pragma once

#include "scene/scene.h"

#include <string>

namespace rt {

std::string sceneText(const Scene& scene);

}  // namespace rt
