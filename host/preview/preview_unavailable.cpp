// The build without GLFW: --preview says what is missing.
#include "preview/preview.h"

#include "base/errors.h"

namespace rt {

void runPreview(const PreviewOptions&) {
    throw RuntimeError("this build has no preview window: install libglfw3-dev and rebuild");
}

}  // namespace rt
