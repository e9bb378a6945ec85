#include "preview/preview_state.h"

#include "errors.h"
#include "method.h"
#include "scene/parse.h"

#include <algorithm>
#include <cstdio>
#include <iostream>

namespace rt {

namespace {

// Supersampling arrives with RenderSettings::samplesPerPixel (the speed/accuracy work); until
// then every render takes one sample per pixel. This and changeSamples() are the two places
// that change then.
int samplesPerPixel(const RenderSettings&) { return 1; }

Scene loadReportingWarnings(const std::filesystem::path& path) {
    Scene scene = loadScene(path);
    for (const std::string& warning : scene.warnings) std::cerr << "warning: " << warning << '\n';
    return scene;
}

}  // namespace

PreviewState::PreviewState(std::filesystem::path scenePath, const RenderSettings& settings,
                           BackendKind backend)
    : scenePath_(std::move(scenePath)),
      scene_(loadReportingWarnings(scenePath_)),
      settings_(settings),
      backend_(backend) {}

bool PreviewState::reload() {
    try {
        scene_ = loadReportingWarnings(scenePath_);
        error_.clear();
        return true;
    } catch (const InputError& problem) {
        error_ = problem.what();
        return false;
    }
}

void PreviewState::cycleMethod() {
    const auto methods = allMethods();
    const auto current = std::ranges::find(methods, settings_.method, &MethodInfo::method);
    const auto next = current == methods.end() || current + 1 == methods.end() ? methods.begin()
                                                                               : current + 1;
    settings_.method = next->method;
}

void PreviewState::switchBackend() {
    backend_ = backend_ == BackendKind::gpu ? BackendKind::cpu : BackendKind::gpu;
}

bool PreviewState::changeSamples(int) { return false; }

std::string PreviewState::title() const {
    std::string title = scenePath_.filename().string();
    if (!error_.empty()) title += " | error: " + error_;
    title += " | " + std::string(methodInfo(settings_.method).name);
    title += backend_ == BackendKind::gpu ? " | gpu" : " | cpu";
    title += " | " + std::to_string(samplesPerPixel(settings_)) + " spp";
    if (renderMs_) {
        char milliseconds[32];
        std::snprintf(milliseconds, sizeof milliseconds, " | %.1f ms", *renderMs_);
        title += milliseconds;
    } else {
        title += " | rendering";
    }
    return title;
}

}  // namespace rt
