#include "preview/preview_state.h"

#include "base/errors.h"
#include "render/method.h"
#include "scene/parse.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <iostream>

namespace rt {

namespace {

// What + and - step through, cheapest first: adaptive sampling costs little more than one
// ray where the image has few edges, and far less than four.
const std::array<Sampling, 7> ladder{Sampling{.gridSize = 1}, Sampling{.adaptive = true},
                                     Sampling{.gridSize = 2},  Sampling{.gridSize = 4},
                                     Sampling{.gridSize = 8},  Sampling{.gridSize = 16},
                                     Sampling{.gridSize = 32}};

std::size_t rung(const Sampling& s) {
    for (std::size_t i = 0; i < ladder.size(); ++i)
        if (ladder[i].adaptive == s.adaptive && (s.adaptive || ladder[i].gridSize >= s.gridSize))
            return i;
    return ladder.size() - 1;
}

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

bool PreviewState::changeSamples(int direction) {
    const std::size_t at = rung(settings_.sampling);
    if ((direction < 0 && at == 0) || (direction > 0 && at + 1 == ladder.size())) return false;
    const float threshold = settings_.sampling.threshold;  // a --adaptive-threshold stays
    settings_.sampling = ladder[direction < 0 ? at - 1 : at + 1];
    settings_.sampling.threshold = threshold;
    return true;
}

std::string PreviewState::title() const {
    std::string title = scenePath_.filename().string();
    if (gpuLost_) title += " | GPU lost: B for the CPU, R to retry";
    if (!error_.empty()) title += " | error: " + error_;
    title += " | " + std::string(methodInfo(settings_.method).name);
    title += backend_ == BackendKind::gpu ? " | gpu" : " | cpu";
    title += settings_.sampling.adaptive ? std::string(" | adaptive")
                                         : " | " + samplingName(settings_.sampling) + " spp";
    if (renderMs_) {
        char milliseconds[32];
        std::snprintf(milliseconds, sizeof milliseconds, " | %.1f ms", *renderMs_);
        title += milliseconds;
    } else if (!gpuLost_) {
        title += " | rendering";
    }
    return title;
}

}  // namespace rt
