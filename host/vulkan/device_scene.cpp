#include "vulkan/device_scene.h"

namespace rt::vulkan {

vk::raii::DescriptorPool DeviceScene::createPool(const Context& context) {
    const vk::DescriptorPoolSize size{.type = vk::DescriptorType::eStorageBuffer,
                                      .descriptorCount = 7};
    return vk::raii::DescriptorPool(
        context.device, vk::DescriptorPoolCreateInfo{
                            // vk::raii frees its set, which the pool must allow.
                            .flags = vk::DescriptorPoolCreateFlagBits::eFreeDescriptorSet,
                            .maxSets = 1,
                            .poolSizeCount = 1,
                            .pPoolSizes = &size,
                        });
}

vk::raii::DescriptorSet DeviceScene::allocateSet(const Context& context,
                                                 const vk::raii::DescriptorPool& pool,
                                                 const TracePipeline& pipeline) {
    return std::move(vk::raii::DescriptorSets(context.device,
                                              vk::DescriptorSetAllocateInfo{
                                                  .descriptorPool = *pool,
                                                  .descriptorSetCount = 1,
                                                  .pSetLayouts = &*pipeline.setLayout,
                                              })
                         .front());
}

void DeviceScene::bind(const Context& context) {
    const std::array buffers{std::pair{RT_BINDING_SPHERES, &spheres},
                             std::pair{RT_BINDING_MATERIALS, &materials},
                             std::pair{RT_BINDING_LIGHTS, &lights},
                             std::pair{RT_BINDING_PIXELS, &pixels},
                             std::pair{RT_BINDING_PIXEL_LIST, &pixelList},
                             std::pair{RT_BINDING_COUNTERS, &counters},
                             std::pair{RT_BINDING_SUMS, &sums}};
    std::array<vk::DescriptorBufferInfo, buffers.size()> infos;
    std::array<vk::WriteDescriptorSet, buffers.size()> writes;
    for (std::size_t i = 0; i < buffers.size(); ++i) {
        infos[i] = vk::DescriptorBufferInfo{
            .buffer = buffers[i].second->handle(), .offset = 0, .range = VK_WHOLE_SIZE};
        writes[i] = vk::WriteDescriptorSet{.dstSet = *set,
                                           .dstBinding = std::uint32_t(buffers[i].first),
                                           .descriptorCount = 1,
                                           .descriptorType = vk::DescriptorType::eStorageBuffer,
                                           .pBufferInfo = &infos[i]};
    }
    context.device.updateDescriptorSets(writes, {});
}

}  // namespace rt::vulkan
