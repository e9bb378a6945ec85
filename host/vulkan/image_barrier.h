// One image layout transition with its memory dependency: the only barriers the preview's
// transfers (upload, clear, blit, present) need.
#pragma once

#include "vulkan/raii.h"

namespace rt::vulkan {

inline constexpr vk::ImageSubresourceRange colourRange{
    .aspectMask = vk::ImageAspectFlagBits::eColor, .levelCount = 1, .layerCount = 1};

struct Transition {
    vk::ImageLayout from, to;
    vk::AccessFlags fromAccess, toAccess;
    vk::PipelineStageFlags fromStage = vk::PipelineStageFlagBits::eTransfer;
    vk::PipelineStageFlags toStage = vk::PipelineStageFlagBits::eTransfer;
};

inline void transition(const vk::raii::CommandBuffer& commands, vk::Image image,
                       const Transition& t) {
    commands.pipelineBarrier(t.fromStage, t.toStage, {}, {}, {},
                             vk::ImageMemoryBarrier{.srcAccessMask = t.fromAccess,
                                                    .dstAccessMask = t.toAccess,
                                                    .oldLayout = t.from,
                                                    .newLayout = t.to,
                                                    .srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
                                                    .dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
                                                    .image = image,
                                                    .subresourceRange = colourRange});
}

}  // namespace rt::vulkan
