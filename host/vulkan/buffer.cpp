#include "vulkan/buffer.h"

#include "errors.h"

namespace rt::vulkan {

namespace {

using Property = vk::MemoryPropertyFlagBits;

vk::raii::Buffer createBuffer(const Context& context, vk::DeviceSize size,
                              vk::BufferUsageFlags usage) {
    return vk::raii::Buffer(context.device, vk::BufferCreateInfo{
                                                .size = size,
                                                .usage = usage,
                                                .sharingMode = vk::SharingMode::eExclusive,
                                            });
}

// The first memory type the buffer may live in that has every wanted property; failing
// that, any host-visible one.
std::uint32_t chooseMemoryType(const Context& context, const vk::raii::Buffer& buffer,
                               MemoryUse use) {
    const vk::PhysicalDeviceMemoryProperties memory = context.physicalDevice.getMemoryProperties();
    const std::uint32_t allowed = buffer.getMemoryRequirements().memoryTypeBits;
    const vk::MemoryPropertyFlags wanted =
        use == MemoryUse::upload ? Property::eDeviceLocal | Property::eHostVisible
                                 : Property::eHostVisible | Property::eHostCached;
    for (const vk::MemoryPropertyFlags needed : {wanted, vk::MemoryPropertyFlags(Property::eHostVisible)})
        for (std::uint32_t i = 0; i < memory.memoryTypeCount; ++i)
            if ((allowed & (1u << i)) && (memory.memoryTypes[i].propertyFlags & needed) == needed)
                return i;
    throw RuntimeError("the device offers no host-visible memory for a buffer");
}

vk::raii::DeviceMemory allocate(const Context& context, const vk::raii::Buffer& buffer,
                                std::uint32_t memoryType) {
    const vk::DeviceSize bytes = buffer.getMemoryRequirements().size;
    try {
        return vk::raii::DeviceMemory(context.device, vk::MemoryAllocateInfo{
                                                          .allocationSize = bytes,
                                                          .memoryTypeIndex = memoryType,
                                                      });
    } catch (const vk::OutOfDeviceMemoryError&) {
    } catch (const vk::OutOfHostMemoryError&) {
    }
    throw RuntimeError("out of memory: the device could not allocate " +
                       std::to_string(bytes) + " bytes (" + std::to_string(bytes >> 20) +
                       " MiB) for a buffer");
}

}  // namespace

Buffer::Buffer(const Context& context, vk::DeviceSize size, MemoryUse use,
               vk::BufferUsageFlags usage)
    : context_(context),
      size_(size),
      buffer_(createBuffer(context, size, usage)),
      memoryType_(chooseMemoryType(context, buffer_, use)),
      memory_(allocate(context, buffer_, memoryType_)),
      coherent_(bool(context.physicalDevice.getMemoryProperties().memoryTypes[memoryType_].propertyFlags &
                     Property::eHostCoherent)),
      mapped_((buffer_.bindMemory(*memory_, 0), memory_.mapMemory(0, VK_WHOLE_SIZE))) {}

void Buffer::flush() {
    if (!coherent_) context_.device.flushMappedMemoryRanges(vk::MappedMemoryRange{
        .memory = *memory_, .offset = 0, .size = VK_WHOLE_SIZE});
}

const void* Buffer::read() {
    if (!coherent_) context_.device.invalidateMappedMemoryRanges(vk::MappedMemoryRange{
        .memory = *memory_, .offset = 0, .size = VK_WHOLE_SIZE});
    return mapped_;
}

}  // namespace rt::vulkan
