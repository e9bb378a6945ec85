// The preview's Vulkan side: one device that traces and presents. Each frame blits the shown
// image onto a swapchain image: scaled with aspect kept (letterboxed), flipped so that y = 0
// is at the bottom of the window, NEAREST. At the window's own size the blit is 1:1 and the
// window holds the render's bytes exactly. Only C handles here (see context_options.h).
#pragma once

#include "render/backend.h"
#include "image/image.h"
#include "vulkan/context_options.h"

#include <memory>

namespace rt::vulkan {

enum class Frame {
    presented,
    retry,   // the swapchain was out of date and is made anew: present again
    hidden,  // the window has no area (minimised): nothing to present until it has
};

class Presenter {
public:
    virtual ~Presenter() = default;
    // A GPU backend on the presenter's device and queue (never two devices for one window).
    virtual std::unique_ptr<Backend> makeGpuBackend() = 0;
    // What every later frame shows, until the next call.
    virtual void show(const Image& image) = 0;
    // One frame at the window's framebuffer size; throws RuntimeError on a validation message.
    virtual Frame present(int framebufferWidth, int framebufferHeight) = 0;
};

// options.window is required.
std::unique_ptr<Presenter> makePresenter(const ContextOptions& options);

}  // namespace rt::vulkan
