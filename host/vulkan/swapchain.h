// The window's swapchain at one size, with one "ready to present" semaphore per image (a
// semaphore given to vkQueuePresentKHR may still be in use until its image comes back, so each
// image has its own). Made anew, from the old one, when the window's size changes or
// presentation says the swapchain is out of date.
#pragma once

#include "vulkan/context.h"

#include <vector>

namespace rt::vulkan {

// The size a swapchain for this framebuffer size must have now; 0 x 0 while the window is
// minimised, when there can be no swapchain at all.
vk::Extent2D swapchainExtent(const Context& context, vk::Extent2D framebuffer);

struct Swapchain {
    // extent: from swapchainExtent(), not 0 x 0; old: the one this replaces, or null.
    Swapchain(const Context& context, vk::Extent2D extent, const Swapchain* old);

    vk::SurfaceFormatKHR format;
    vk::Extent2D extent;
    vk::raii::SwapchainKHR swapchain;
    std::vector<vk::Image> images;
    std::vector<vk::raii::Semaphore> presentReady;  // one per image
};

}  // namespace rt::vulkan
