#include "vulkan/buffer.h"

#include "base/errors.h"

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
vk::MemoryRequirements requirementsOf(const Context& context, vk::DeviceSize size,
                                      vk::BufferUsageFlags usage) {
    return createBuffer(context, size, usage).getMemoryRequirements();
}

std::uint32_t chooseMemoryType(const Context& context, std::uint32_t allowed, MemoryUse use) {
    const vk::PhysicalDeviceMemoryProperties memory = context.physicalDevice.getMemoryProperties();
    const vk::MemoryPropertyFlags wanted =
        use == MemoryUse::upload ? Property::eDeviceLocal | Property::eHostVisible
                                 : Property::eHostVisible | Property::eHostCached;
    for (const vk::MemoryPropertyFlags needed : {wanted, vk::MemoryPropertyFlags(Property::eHostVisible)})
        for (std::uint32_t i = 0; i < memory.memoryTypeCount; ++i)
            if ((allowed & (1u << i)) && (memory.memoryTypes[i].propertyFlags & needed) == needed)
                return i;
    throw RuntimeError("the device offers no host-visible memory for a buffer");
}

// Out of memory is a vk::SystemError, which the buffer's owner names (vulkan/device_errors.h).
vk::raii::DeviceMemory allocate(const Context& context, vk::DeviceSize bytes,
                                std::uint32_t memoryType) {
    return vk::raii::DeviceMemory(context.device, vk::MemoryAllocateInfo{
                                                      .allocationSize = bytes,
                                                      .memoryTypeIndex = memoryType,
                                                  });
}

}  // namespace

Buffer::Buffer(const Context& context, vk::DeviceSize size, MemoryUse use,
               vk::BufferUsageFlags usage)
    : context_(context),
      size_(size),
      requirements_(requirementsOf(context, size, usage)),
      memoryType_(chooseMemoryType(context, requirements_.memoryTypeBits, use)),
      memory_(allocate(context, requirements_.size, memoryType_)),
      buffer_(createBuffer(context, size, usage)),
      coherent_(bool(context.physicalDevice.getMemoryProperties().memoryTypes[memoryType_].propertyFlags &
                     Property::eHostCoherent)),
      mapped_(bindAndMap()) {}

void* Buffer::bindAndMap() {
    // Asked of the buffer itself too: the spec promises the same answer, best practices wants
    // it asked, and a driver that broke the promise would fail here rather than corrupt memory.
    const vk::MemoryRequirements own = buffer_.getMemoryRequirements();
    if (own.size > requirements_.size || (own.memoryTypeBits & (1u << memoryType_)) == 0)
        throw RuntimeError("the Vulkan driver gave two like buffers different memory requirements");
    buffer_.bindMemory(*memory_, 0);
    return memory_.mapMemory(0, VK_WHOLE_SIZE);
}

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
