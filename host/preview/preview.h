// raytrace SCENE --preview: a window that shows the render, follows the scene file as it is
// edited, and takes keys (keys.h). Renders only when something changed; otherwise it sleeps
// until an event comes.
#pragma once

#include "render/backend.h"

#include <filesystem>
#include <optional>

namespace rt {

struct PreviewOptions {
    std::filesystem::path scene;
    // Where S saves: this name, or the next free one beside it (save_name.h).
    std::filesystem::path saveAs;
    RenderSettings settings;
    BackendOptions backend;  // the backend to start with; device and validation for both
    // Render and present this many frames, each rendered anew, then quit (for tests and
    // timing); none: run until closed.
    std::optional<int> frames;
};

// Returns when the window is closed. Throws like a headless render (InputError for a bad
// scene at the start, RuntimeError for the device or a validation message); without GLFW
// in the build, a RuntimeError saying so.
void runPreview(const PreviewOptions& options);

}  // namespace rt
