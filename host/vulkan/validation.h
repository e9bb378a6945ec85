// Collects what the Khronos validation layer says. Every warning or error is kept and
// printed; a backend with any message fails its render, so no test can pass over one.
#pragma once

#include "vulkan/raii.h"

#include <mutex>
#include <string>
#include <vector>

namespace rt::vulkan {

class ValidationLog {
public:
    // For the pNext chain of the instance (messages during vkCreateInstance) and for the
    // messenger that follows.
    vk::DebugUtilsMessengerCreateInfoEXT messengerInfo();

    void add(std::string message);
    std::vector<std::string> take();  // the messages so far; the log is empty afterwards

private:
    std::mutex mutex_;
    std::vector<std::string> messages_;
};

}  // namespace rt::vulkan
