#include "vulkan/validation.h"

#include <algorithm>
#include <array>
#include <iostream>
#include <string_view>

namespace rt::vulkan {

namespace {

// Best-practices warnings that are right in general and wrong here, each with its reason.
constexpr std::array<std::string_view, 3> justified{
    // "VK_EXT_debug_utils and VK_EXT_validation_features are meant for debugging": they are
    // enabled only when validation is asked for, which is debugging.
    "UNASSIGNED-BestPractices-vkCreateInstance-specialuse-extension-debugging",
    // "Make one large allocation and sub-allocate": a render allocates four buffers once
    // (spheres, materials, lights, one tile of pixels), the first three a few bytes a sphere.
    // Four vkAllocateMemory calls per render cost nothing next to the trace; sub-allocation
    // would need an allocator for no gain that can be measured.
    "UNASSIGNED-BestPractices-vkAllocateMemory-small-allocation",
    "UNASSIGNED-BestPractices-vkBindMemory-small-dedicated-allocation",
};

VKAPI_ATTR VkBool32 VKAPI_CALL onMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                         VkDebugUtilsMessageTypeFlagsEXT,
                                         const VkDebugUtilsMessengerCallbackDataEXT* data,
                                         void* log) {
    if (data->pMessageIdName &&
        std::ranges::find(justified, std::string_view(data->pMessageIdName)) != justified.end())
        return VK_FALSE;
    // The loader, not the validation layer, says so of layers the user enabled through
    // VK_INSTANCE_LAYERS (the fault-injection layer of the tests, docs/reliability.md): a
    // choice made on purpose, not a fault of this program's.
    const std::string_view text(data->pMessage);
    if (text.starts_with("env var 'VK_INSTANCE_LAYERS' defined and adding layers")) return VK_FALSE;
    // Nor of drivers left closed through VK_LOADER_DRIVERS_SELECT or _DISABLE, by the user or by
    // this program (host/vulkan/driver_select.h: --device, or a machine without DRM devices).
    if (text.starts_with("Driver \"") &&
        (text.find("ignored because it was disabled by env var 'VK_LOADER_DRIVERS_DISABLE'") != text.npos ||
         text.find("ignored because not selected by env var 'VK_LOADER_DRIVERS_SELECT'") != text.npos))
        return VK_FALSE;
    const char* level =
        severity >= VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT ? "error" : "warning";
    std::string message = std::string("vulkan validation ") + level + ": " + data->pMessage;
    std::cerr << message << '\n';
    static_cast<ValidationLog*>(log)->add(std::move(message));
    return VK_FALSE;  // never abort the call: report it and let the render fail afterwards
}

}  // namespace

vk::DebugUtilsMessengerCreateInfoEXT ValidationLog::messengerInfo() {
    using Severity = vk::DebugUtilsMessageSeverityFlagBitsEXT;
    using Type = vk::DebugUtilsMessageTypeFlagBitsEXT;
    return {
        .messageSeverity = Severity::eWarning | Severity::eError,
        .messageType = Type::eGeneral | Type::eValidation | Type::ePerformance,
        .pfnUserCallback = onMessage,
        .pUserData = this,
    };
}

void ValidationLog::add(std::string message) {
    const std::lock_guard lock(mutex_);
    messages_.push_back(std::move(message));
}

std::vector<std::string> ValidationLog::take() {
    const std::lock_guard lock(mutex_);
    return std::exchange(messages_, {});
}

}  // namespace rt::vulkan
