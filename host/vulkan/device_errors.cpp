#include "vulkan/device_errors.h"

#include "vulkan/context.h"

#include <cctype>

namespace rt::vulkan {

namespace {

// vk::to_string's "ErrorOutOfDeviceMemory" as the C name users look up:
// "VK_ERROR_OUT_OF_DEVICE_MEMORY" ("ErrorSurfaceLostKHR": "VK_ERROR_SURFACE_LOST_KHR").
std::string cName(vk::Result result) {
    const std::string camel = vk::to_string(result);
    std::string name = "VK";
    for (std::size_t i = 0; i < camel.size(); ++i) {
        const unsigned char c = static_cast<unsigned char>(camel[i]);
        if (std::isupper(c) && (i == 0 || std::islower(static_cast<unsigned char>(camel[i - 1]))))
            name += '_';
        name += char(std::toupper(c));
    }
    return name;
}

}  // namespace

void throwDeviceError(std::string_view operation, const vk::SystemError& error, bool smallerMayFit) {
    const auto result = static_cast<vk::Result>(error.code().value());
    const std::string code = cName(result);
    const std::string during = " while " + std::string(operation);
    using Kind = DeviceError::Kind;
    switch (result) {
    case vk::Result::eErrorOutOfDeviceMemory:
    case vk::Result::eErrorOutOfHostMemory:
    case vk::Result::eErrorOutOfPoolMemory:
    case vk::Result::eErrorFragmentedPool:
    case vk::Result::eErrorFragmentation: {
        const std::string what = result == vk::Result::eErrorOutOfHostMemory     ? "host"
                                 : result == vk::Result::eErrorOutOfDeviceMemory ? "device"
                                                                                 : "descriptor pool";
        throw DeviceError(Kind::outOfMemory, smallerMayFit,
                          "out of " + what + " memory (" + code + ")" + during,
                              (smallerMayFit ? "try a smaller --band-rows N, or --backend cpu"
                                             : "close what else uses the GPU, or render with "
                                               "--backend cpu"));
    }
    case vk::Result::eErrorDeviceLost:
        throw DeviceError(Kind::lost, false,
                          "the GPU was lost (" + code + ")" + during,
                          "its driver reset it or it failed; run again, or render with "
                              "--backend cpu");
    default:
        throw DeviceError(Kind::other, false,
                          "the Vulkan driver failed (" + code + ")" + during,
                          "render with --backend cpu, which needs no Vulkan");
    }
}

void settle(const Context& context) noexcept {
    try {
        context.device.waitIdle();
    } catch (const vk::SystemError&) {  // lost: nothing runs any more
    }
}

}  // namespace rt::vulkan
