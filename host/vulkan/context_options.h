// How to make a Vulkan context, without the weight of the Vulkan C++ headers: which device,
// validation, and for the preview the window it presents to. Only C handles, so that the
// window code (host/preview/) needs nothing from host/vulkan/ but this.
#pragma once

#include <vulkan/vulkan_core.h>

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace rt::vulkan {

// What a window system gives a context so that it can present.
struct WindowSurface {
    std::vector<std::string> instanceExtensions;     // what the window system asks for
    std::function<VkSurfaceKHR(VkInstance)> create;  // the window's surface on the new instance
};

// How much the Khronos validation layer checks. Any message it prints fails the render.
enum class ValidationLevel {
    off,
    standard,  // the layer's default checks: --validate, and every GPU test
    // Also synchronisation validation, GPU-assisted validation (the layer instruments the
    // shader to check every buffer access on the device) and best practices, through
    // VK_EXT_validation_features: --validate-thorough, and tests/validation_test.cpp.
    thorough,
};

struct ContextOptions {
    // An index from listDevices() or part of a device name, case-insensitive; none picks the
    // first discrete GPU, else the first device (among those that can present, for a window).
    std::optional<std::string> device;
    ValidationLevel validation = ValidationLevel::off;  // messages are collected in `log`
    // With a window: its surface, VK_KHR_swapchain, and a queue that computes, blits and
    // presents (one device for the trace and the presentation). Without one (headless), no
    // surface or swapchain extension is enabled: nothing touches a window system.
    std::optional<WindowSurface> window;
};

}  // namespace rt::vulkan
