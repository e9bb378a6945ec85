// What the preview shows and how: the last good scene, the method, the backend, the last
// render's time, a scene error. No window and no device: the loop in preview.cpp asks it what
// to render and what the title says.
#pragma once

#include "render/backend.h"
#include "scene/scene.h"

#include <filesystem>
#include <optional>
#include <string>

namespace rt {

class PreviewState {
public:
    // Loads the scene: a bad file at the start is an InputError, as for a headless render.
    PreviewState(std::filesystem::path scenePath, const RenderSettings& settings,
                 BackendKind backend);

    // Reads the scene file again. On an error the last good scene stays, error() says what
    // went wrong (file, line, problem) and the result is false.
    bool reload();

    void cycleMethod();    // the next of allMethods(), round
    void switchBackend();  // GPU <-> CPU
    // + / -: the next sampling up or down 1, adaptive, 4, 16 ... 1024 samples per pixel.
    // False at either end.
    bool changeSamples(int direction);
    // The GPU was lost (the window stays, with nothing new in it until B or R): the title says so.
    void gpuLost(bool lost) { gpuLost_ = lost; }
    bool gpuLost() const { return gpuLost_; }
    void rendering() { renderMs_.reset(); }
    void rendered(double milliseconds) { renderMs_ = milliseconds; }

    const std::filesystem::path& scenePath() const { return scenePath_; }
    const Scene& scene() const { return scene_; }
    const RenderSettings& settings() const { return settings_; }
    BackendKind backend() const { return backend_; }
    const std::string& error() const { return error_; }
    // "codermind.txt | seed | gpu | 1 spp | 12.3 ms" ("adaptive" for its spp), with "error: ..." after the file name
    // while the file on disk is broken, "GPU lost: B for the CPU, R to retry" after a lost
    // device, and "rendering" while a render runs.
    std::string title() const;

private:
    std::filesystem::path scenePath_;
    Scene scene_;
    RenderSettings settings_;
    BackendKind backend_;
    std::string error_;
    std::optional<double> renderMs_;
    bool gpuLost_ = false;
};

}  // namespace rt
