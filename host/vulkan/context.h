// The Vulkan objects every GPU path needs, created in declaration order and destroyed in
// reverse by vk::raii: instance (with validation when asked), the chosen physical device,
// a device with one compute queue.
#pragma once

#include "vulkan/devices.h"
#include "vulkan/validation.h"
#include "vulkan/raii.h"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace rt::vulkan {

// All members public and in creation order: declaration order is the order vk::raii builds
// them in, and the reverse is the order they are destroyed in.
class Context {
public:
    // choice: an index from listDevices() or part of a device name, case-insensitive;
    // none picks the first discrete GPU, else the first device.
    Context(const std::optional<std::string>& choice, bool validation);
    Context(const Context&) = delete;
    Context& operator=(const Context&) = delete;

    // Throws RuntimeError with the validation layer's messages, if it printed any.
    void checkValidation();

    std::unique_ptr<ValidationLog> log;  // null without validation; first: it hears vkCreateInstance
    vk::raii::Context loader;
    vk::raii::Instance instance;
    vk::raii::DebugUtilsMessengerEXT messenger;
    std::uint32_t deviceIndex;
    vk::raii::PhysicalDevice physicalDevice;
    DeviceInfo info;
    std::uint32_t queueFamily;
    vk::raii::Device device;
    vk::raii::Queue queue;
};

}  // namespace rt::vulkan
