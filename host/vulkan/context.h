// The Vulkan objects every GPU path needs, created in declaration order and destroyed in
// reverse by vk::raii: instance (with validation when asked), the chosen physical device,
// a device with one compute queue. For the preview window it also holds the window's surface,
// and its device and queue can present to it.
#pragma once

#include "vulkan/context_options.h"
#include "vulkan/devices.h"
#include "vulkan/validation.h"
#include "vulkan/raii.h"

#include <memory>
#include <vector>

namespace rt::vulkan {

// All members public and in creation order: declaration order is the order vk::raii builds
// them in, and the reverse is the order they are destroyed in.
class Context {
public:
    explicit Context(const ContextOptions& options);
    Context(const Context&) = delete;
    Context& operator=(const Context&) = delete;

    // Throws RuntimeError with the validation layer's messages, if it printed any.
    void checkValidation();

    std::unique_ptr<ValidationLog> log;  // null without validation; first: it hears vkCreateInstance
    vk::raii::Context loader;
    vk::raii::Instance instance;
    vk::raii::DebugUtilsMessengerEXT messenger;
    vk::raii::SurfaceKHR surface;  // null when headless
    std::uint32_t deviceIndex;
    vk::raii::PhysicalDevice physicalDevice;
    DeviceInfo info;
    vk::PhysicalDeviceLimits limits;
    std::uint32_t queueFamily;
    vk::raii::Device device;
    vk::raii::Queue queue;
};

}  // namespace rt::vulkan
