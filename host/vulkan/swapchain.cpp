#include "vulkan/swapchain.h"

#include "base/errors.h"

#include <algorithm>
#include <iostream>

namespace rt::vulkan {

namespace {

// A UNORM format keeps the render's bytes as they are (an SRGB one would encode them again);
// the blit reorders the channels for a BGRA swapchain without changing a value.
vk::SurfaceFormatKHR chooseFormat(const Context& context) {
    const auto formats = context.physicalDevice.getSurfaceFormatsKHR(*context.surface);
    if (formats.empty()) throw RuntimeError("the window offers no surface format");
    for (const vk::Format wanted : {vk::Format::eB8G8R8A8Unorm, vk::Format::eR8G8B8A8Unorm,
                                    vk::Format::eA8B8G8R8UnormPack32})
        for (const vk::SurfaceFormatKHR& format : formats)
            if (format.format == wanted && format.colorSpace == vk::ColorSpaceKHR::eSrgbNonlinear)
                return format;
    std::cerr << "warning: the window offers no 8-bit UNORM format; the preview shows the image "
                 "converted to "
              << vk::to_string(formats.front().format) << '\n';
    return formats.front();
}

vk::CompositeAlphaFlagBitsKHR chooseCompositeAlpha(vk::CompositeAlphaFlagsKHR supported) {
    using Alpha = vk::CompositeAlphaFlagBitsKHR;
    for (const Alpha alpha : {Alpha::eOpaque, Alpha::eInherit, Alpha::ePreMultiplied,
                              Alpha::ePostMultiplied})
        if (supported & alpha) return alpha;
    return Alpha::eOpaque;
}

vk::raii::SwapchainKHR createSwapchain(const Context& context, vk::SurfaceFormatKHR format,
                                       vk::Extent2D extent, const Swapchain* old) {
    const vk::SurfaceCapabilitiesKHR capabilities =
        context.physicalDevice.getSurfaceCapabilitiesKHR(*context.surface);
    if (!(capabilities.supportedUsageFlags & vk::ImageUsageFlagBits::eTransferDst))
        throw RuntimeError("the window's swapchain images cannot be a transfer destination, "
                           "which the preview needs to blit the render into them");
    if (!(context.physicalDevice.getFormatProperties(format.format).optimalTilingFeatures &
          vk::FormatFeatureFlagBits::eBlitDst))
        throw RuntimeError("the device cannot blit into the window's format " +
                           vk::to_string(format.format));
    // One image more than the minimum, so that acquiring one never waits on the display.
    std::uint32_t imageCount = capabilities.minImageCount + 1;
    if (capabilities.maxImageCount > 0) imageCount = std::min(imageCount, capabilities.maxImageCount);
    return vk::raii::SwapchainKHR(
        context.device,
        vk::SwapchainCreateInfoKHR{
            .surface = *context.surface,
            .minImageCount = imageCount,
            .imageFormat = format.format,
            .imageColorSpace = format.colorSpace,
            .imageExtent = extent,
            .imageArrayLayers = 1,
            .imageUsage = vk::ImageUsageFlagBits::eTransferDst,
            .imageSharingMode = vk::SharingMode::eExclusive,
            .preTransform = capabilities.currentTransform,
            .compositeAlpha = chooseCompositeAlpha(capabilities.supportedCompositeAlpha),
            .presentMode = vk::PresentModeKHR::eFifo,  // the one mode every device has
            .clipped = VK_TRUE,
            .oldSwapchain = old ? *old->swapchain : vk::SwapchainKHR{},
        });
}

std::vector<vk::raii::Semaphore> createSemaphores(const Context& context, std::size_t count) {
    std::vector<vk::raii::Semaphore> semaphores;
    for (std::size_t i = 0; i < count; ++i)
        semaphores.emplace_back(context.device, vk::SemaphoreCreateInfo{});
    return semaphores;
}

}  // namespace

vk::Extent2D swapchainExtent(const Context& context, vk::Extent2D framebuffer) {
    const vk::SurfaceCapabilitiesKHR capabilities =
        context.physicalDevice.getSurfaceCapabilitiesKHR(*context.surface);
    // The surface's own size where it has one; otherwise the framebuffer's, within limits.
    if (capabilities.currentExtent.width != UINT32_MAX) return capabilities.currentExtent;
    return {std::clamp(framebuffer.width, capabilities.minImageExtent.width,
                       capabilities.maxImageExtent.width),
            std::clamp(framebuffer.height, capabilities.minImageExtent.height,
                       capabilities.maxImageExtent.height)};
}

Swapchain::Swapchain(const Context& context, vk::Extent2D size, const Swapchain* old)
    : format(chooseFormat(context)),
      extent(size),
      swapchain(createSwapchain(context, format, extent, old)),
      images(swapchain.getImages()),
      presentReady(createSemaphores(context, images.size())) {}

}  // namespace rt::vulkan
