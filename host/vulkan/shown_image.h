// The render the window shows, on the device: an R8G8B8A8 image that every frame blits from,
// and the host-visible buffer a new render is copied into it from. Both backends' images
// take this one path (the GPU's render is read back like the CPU's), so the window shows
// exactly the bytes a headless render writes.
#pragma once

#include "image/image.h"
#include "vulkan/buffer.h"
#include "vulkan/context.h"

namespace rt::vulkan {

class ShownImage {
public:
    ShownImage(const Context& context, int width, int height);  // RuntimeError if too large

    // Into the buffer; the next recordUpload() copies it into the image. The previous frame
    // must be finished (the presenter waits for each frame).
    void write(const Image& image);
    // If written since the last upload: the copy, and the barriers that make the image a blit
    // source for the commands that follow.
    void recordUpload(const vk::raii::CommandBuffer& commands);

    vk::Image handle() const { return *image_; }
    int width() const { return width_; }
    int height() const { return height_; }

private:
    int width_, height_;
    Buffer staging_;
    vk::raii::Image image_;
    vk::raii::DeviceMemory memory_;
    bool pending_ = false;
};

}  // namespace rt::vulkan
