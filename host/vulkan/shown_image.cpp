#include "vulkan/shown_image.h"

#include "base/errors.h"
#include "vulkan/image_barrier.h"

#include <vector>

namespace rt::vulkan {

namespace {

vk::DeviceSize checkedBytes(const Context& context, int width, int height) {
    const std::uint32_t most = context.physicalDevice.getProperties().limits.maxImageDimension2D;
    if (std::uint32_t(width) > most || std::uint32_t(height) > most)
        throw RuntimeError("the preview cannot show a " + std::to_string(width) + " x " +
                           std::to_string(height) + " image: " + context.info.name +
                           " takes images of at most " + std::to_string(most) + " x " +
                           std::to_string(most));
    return vk::DeviceSize(width) * vk::DeviceSize(height) * 4;
}

void checkBlitSource(const Context& context) {
    if (!(context.physicalDevice.getFormatProperties(vk::Format::eR8G8B8A8Unorm)
              .optimalTilingFeatures &
          vk::FormatFeatureFlagBits::eBlitSrc))
        throw RuntimeError(context.info.name + " cannot blit from R8G8B8A8 images, which the "
                                               "preview needs");
}

vk::raii::Image createImage(const Context& context, int width, int height) {
    checkBlitSource(context);
    return vk::raii::Image(
        context.device,
        vk::ImageCreateInfo{
            .imageType = vk::ImageType::e2D,
            .format = vk::Format::eR8G8B8A8Unorm,
            .extent = {std::uint32_t(width), std::uint32_t(height), 1},
            .mipLevels = 1,
            .arrayLayers = 1,
            .samples = vk::SampleCountFlagBits::e1,
            .tiling = vk::ImageTiling::eOptimal,
            .usage = vk::ImageUsageFlagBits::eTransferDst | vk::ImageUsageFlagBits::eTransferSrc,
            .sharingMode = vk::SharingMode::eExclusive,
            .initialLayout = vk::ImageLayout::eUndefined,
        });
}

// Device-local memory where the device has it, else any type the image may live in.
vk::raii::DeviceMemory allocate(const Context& context, const vk::raii::Image& image) {
    const vk::MemoryRequirements needs = image.getMemoryRequirements();
    const vk::PhysicalDeviceMemoryProperties memory = context.physicalDevice.getMemoryProperties();
    std::optional<std::uint32_t> chosen;
    for (std::uint32_t i = 0; i < memory.memoryTypeCount && !chosen; ++i)
        if ((needs.memoryTypeBits & (1u << i)) &&
            (memory.memoryTypes[i].propertyFlags & vk::MemoryPropertyFlagBits::eDeviceLocal))
            chosen = i;
    for (std::uint32_t i = 0; i < memory.memoryTypeCount && !chosen; ++i)
        if (needs.memoryTypeBits & (1u << i)) chosen = i;
    if (!chosen) throw RuntimeError("the device offers no memory for the preview's image");
    vk::raii::DeviceMemory allocated(context.device, vk::MemoryAllocateInfo{
                                                         .allocationSize = needs.size,
                                                         .memoryTypeIndex = *chosen,
                                                     });
    image.bindMemory(*allocated, 0);
    return allocated;
}

}  // namespace

ShownImage::ShownImage(const Context& context, int width, int height)
    : width_(width),
      height_(height),
      staging_(context, checkedBytes(context, width, height), MemoryUse::upload,
               vk::BufferUsageFlagBits::eTransferSrc),
      image_(createImage(context, width, height)),
      memory_(allocate(context, image_)) {}

void ShownImage::write(const Image& image) {
    std::vector<std::uint32_t> rgba(image.pixels.size());
    for (std::size_t i = 0; i < rgba.size(); ++i) {
        const Rgb8 p = image.pixels[i];
        rgba[i] = std::uint32_t(p.r) | std::uint32_t(p.g) << 8 | std::uint32_t(p.b) << 16 |
                  0xffu << 24;
    }
    staging_.upload(std::span<const std::uint32_t>(rgba));
    pending_ = true;
}

void ShownImage::recordUpload(const vk::raii::CommandBuffer& commands) {
    if (!pending_) return;
    using Access = vk::AccessFlagBits;
    using Layout = vk::ImageLayout;
    // Earlier frames' blits read the old contents: they finish before the copy writes.
    transition(commands, *image_,
               {.from = Layout::eUndefined, .to = Layout::eTransferDstOptimal,
                .fromAccess = {}, .toAccess = Access::eTransferWrite});
    commands.copyBufferToImage(
        staging_.handle(), *image_, Layout::eTransferDstOptimal,
        vk::BufferImageCopy{
            .imageSubresource = {.aspectMask = vk::ImageAspectFlagBits::eColor, .layerCount = 1},
            .imageExtent = {std::uint32_t(width_), std::uint32_t(height_), 1}});
    transition(commands, *image_,
               {.from = Layout::eTransferDstOptimal, .to = Layout::eTransferSrcOptimal,
                .fromAccess = Access::eTransferWrite, .toAccess = Access::eTransferRead});
    pending_ = false;
}

}  // namespace rt::vulkan
