#include "preview/preview.h"

#include "base/errors.h"
#include "cpu/cpu_backend.h"
#include "image/write_image.h"
#include "render/method.h"
#include "preview/file_watcher.h"
#include "preview/preview_state.h"
#include "preview/save_name.h"
#include "preview/window.h"
#include "base/timer.h"
#include "vulkan/gpu_backend.h"
#include "vulkan/presenter.h"

#include <atomic>
#include <iostream>
#include <optional>
#include <utility>

namespace rt {

namespace {

// The two backends, made when first used; the GPU one on the window's device.
class Backends {
public:
    Backends(vulkan::Presenter& presenter, unsigned threads)
        : presenter_(presenter), threads_(threads) {}

    Backend& get(BackendKind kind) {
        std::unique_ptr<Backend>& backend = kind == BackendKind::gpu ? gpu_ : cpu_;
        if (!backend)
            backend =
                kind == BackendKind::gpu ? presenter_.makeGpuBackend() : makeCpuBackend(threads_);
        return *backend;
    }

private:
    vulkan::Presenter& presenter_;
    unsigned threads_;
    std::unique_ptr<Backend> gpu_, cpu_;
};

void save(const Image& image, const std::filesystem::path& wanted) {
    // A failed save is reported and the preview goes on: the window is still worth having.
    try {
        const std::filesystem::path path = nextFreeName(wanted);
        writeImage(image, path);
        std::cout << "saved " << path.string() << std::endl;
    } catch (const std::exception& error) {
        std::cerr << "raytrace: cannot save the image: " << error.what() << std::endl;
    }
}

// What the loop must do next; everything starts out needed.
struct Pending {
    bool render = true;
    bool present = true;
    bool revive = false;  // after a lost GPU: make a new device (B or R was pressed)
};

void handle(Action action, PreviewState& state, Pending& pending, Window& window,
            const Image& shown, const PreviewOptions& options) {
    const bool lost = state.gpuLost();
    switch (action) {
    case Action::cycleMethod: {
        const Method before = state.settings().method;
        state.cycleMethod();
        const MethodInfo& method = methodInfo(state.settings().method);
        std::cout << "method " << method.name << ": " << method.summary << std::endl;
        pending.render |= method.method != before;
        break;
    }
    case Action::switchBackend:
        // After a loss B means the CPU; the window still presents through a new device.
        if (!lost || state.backend() == BackendKind::gpu) state.switchBackend();
        pending.render = true;
        pending.revive = lost;
        break;
    case Action::retryGpu:
        if (!lost) std::cout << "the GPU works: nothing to retry" << std::endl;
        pending.render |= lost;
        pending.revive = lost;
        break;
    case Action::moreSamples:
    case Action::fewerSamples:
        if (state.changeSamples(action == Action::moreSamples ? 1 : -1))
            pending.render = true;
        else
            std::cout << (action == Action::moreSamples ? "already the most samples per pixel"
                                                        : "already one sample per pixel")
                      << std::endl;
        break;
    case Action::save:
        if (!shown.pixels.empty()) save(shown, options.saveAs);
        break;
    case Action::help: std::cout << "keys:\n" << keyList() << std::flush; break;
    case Action::quit: window.close(); break;
    }
}

// The window's device and the backends on it: made anew after the GPU was lost.
struct Device {
    Device(const Window& window, const PreviewOptions& options)
        : presenter(vulkan::makePresenter({.device = options.backend.device,
                                           .validation = validationLevel(options.backend),
                                           .window = window.surface()})),
          backends(*presenter, options.backend.threads) {}

    std::unique_ptr<vulkan::Presenter> presenter;
    Backends backends;
};

// A lost device keeps the window (with --frames, where no one can press a key, it fails the
// run as a headless render does); any other device failure ends the preview.
void loseDevice(const DeviceError& error, std::optional<Device>& device, PreviewState& state,
                const PreviewOptions& options) {
    if (error.kind() != DeviceError::Kind::lost || options.frames) throw;
    device.reset();
    state.gpuLost(true);
    std::cerr << "raytrace: " << error.problem()
              << ": the window stays; B renders on the CPU, R tries the GPU again" << std::endl;
}

}  // namespace

void runPreview(const PreviewOptions& options) {
    PreviewState state(options.scene, options.settings, options.backend.kind);
    Window window(state.scene().width, state.scene().height, state.title());
    std::optional<Device> device(std::in_place, window, options);
    std::atomic<bool> sceneChanged{false};
    const FileWatcher watcher(options.scene, [&sceneChanged] {
        sceneChanged = true;
        Window::wake();
    });
    std::cout << "F1 lists the keys" << std::endl;

    Image shown;
    Pending pending;
    int frames = 0;
    std::string title;
    while (!window.closing()) {
        if (sceneChanged.exchange(false)) {
            if (state.reload())
                pending.render = true;
            else
                std::cerr << "raytrace: " << state.error()
                          << " (the window keeps the last good image)" << std::endl;
        }
        for (const Action action : window.takeActions())
            handle(action, state, pending, window, shown, options);
        if (window.closing()) break;
        pending.present |= window.takeRedraw();
        if (!device && std::exchange(pending.revive, false)) {
            try {
                device.emplace(window, options);
                state.gpuLost(false);
                pending = {};
            } catch (const DeviceError& error) {
                loseDevice(error, device, state, options);
            }
        }
        if (!device) {  // lost: nothing to render on or present with until B or R
            if (const std::string now = state.title(); now != title) window.setTitle(title = now);
            window.waitEvents();
            continue;
        }
        vulkan::Frame frame = vulkan::Frame::hidden;
        try {
            if (pending.render || options.frames) {
                state.rendering();
                window.setTitle(title = state.title());
                RenderReport report;
                const Timer timer;
                Image image = device->backends.get(state.backend())
                                  .render(state.scene(), state.settings(), report);
                state.rendered(timer.milliseconds());
                // A scene of another size gets a window of its size (the user resizes from there).
                if (image.width != shown.width || image.height != shown.height)
                    if (!shown.pixels.empty()) window.resize(image.width, image.height);
                shown = std::move(image);
                device->presenter->show(shown);
                pending = {.render = false, .present = true};
            }
            if (const std::string now = state.title(); now != title) window.setTitle(title = now);

            if (pending.present) {
                const Window::Size size = window.framebufferSize();
                frame = device->presenter->present(size.width, size.height);
                if (frame == vulkan::Frame::presented) {
                    pending.present = false;
                    if (options.frames && ++frames >= *options.frames) break;
                }
            }
        } catch (const DeviceError& error) {
            loseDevice(error, device, state, options);
            continue;
        }
        if (options.frames || frame == vulkan::Frame::retry)
            window.pollEvents();
        else
            window.waitEvents();  // nothing to do until something changes: no CPU used
    }
}

}  // namespace rt
