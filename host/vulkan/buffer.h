// A buffer with its memory, mapped for the host for its whole life: a storage buffer for the
// kernels, or a transfer source for the preview's uploads.
#pragma once

#include "vulkan/context.h"

#include <cstring>
#include <span>

namespace rt::vulkan {

enum class MemoryUse {
    upload,    // host writes once, the kernel reads often: device-local if the host can map it
    readback,  // the kernel writes, the host reads: host-cached where there is such memory
};

class Buffer {
public:
    Buffer(const Context& context, vk::DeviceSize size, MemoryUse use,
           vk::BufferUsageFlags usage = vk::BufferUsageFlagBits::eStorageBuffer);

    vk::Buffer handle() const { return *buffer_; }
    vk::DeviceSize size() const { return size_; }

    template <class T>
    void upload(std::span<const T> data) {
        // An empty vector's data() may be null, and memcpy from null is undefined even for
        // 0 bytes (UBSan found it: a scene without lights).
        if (!data.empty()) std::memcpy(mapped_, data.data(), data.size_bytes());
        flush();
    }
    // Makes the kernel's writes visible to the host, for memory that is not coherent.
    const void* read();

private:
    void flush();
    void* bindAndMap();

    const Context& context_;
    vk::DeviceSize size_;
    // The memory before the buffer, so that vk::raii destroys the buffer first: freeing memory
    // that a buffer is still bound to is legal, but the validation layer warns about it. The
    // requirements come from an identical buffer made only to ask: buffers created alike have
    // equal requirements (Vulkan spec, vkGetBufferMemoryRequirements).
    vk::MemoryRequirements requirements_;
    std::uint32_t memoryType_;
    vk::raii::DeviceMemory memory_;
    vk::raii::Buffer buffer_;
    bool coherent_;
    void* mapped_;
};

}  // namespace rt::vulkan
