#include "vulkan/validation.h"

#include <iostream>

namespace rt::vulkan {

namespace {

VKAPI_ATTR VkBool32 VKAPI_CALL onMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                         VkDebugUtilsMessageTypeFlagsEXT,
                                         const VkDebugUtilsMessengerCallbackDataEXT* data,
                                         void* log) {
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
