#include "vulkan/device_scene.h"

#include <array>
#include <vector>

namespace rt::vulkan {

vk::raii::DescriptorPool DeviceScene::createPool(const Context& context) {
    const std::array sizes{vk::DescriptorPoolSize{.type = vk::DescriptorType::eUniformTexelBuffer,
                                                  .descriptorCount = 6},
                           vk::DescriptorPoolSize{.type = vk::DescriptorType::eStorageBuffer,
                                                  .descriptorCount = 5}};
    return vk::raii::DescriptorPool(
        context.device, vk::DescriptorPoolCreateInfo{
                            // vk::raii frees its set, which the pool must allow.
                            .flags = vk::DescriptorPoolCreateFlagBits::eFreeDescriptorSet,
                            .maxSets = 1,
                            .poolSizeCount = std::uint32_t(sizes.size()),
                            .pPoolSizes = sizes.data(),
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
    const std::array texels{std::pair{RT_BINDING_SPHERES, &this->texels.spheres},
                            std::pair{RT_BINDING_MATERIALS, &this->texels.materials},
                            std::pair{RT_BINDING_LIGHTS, &this->texels.lights},
                            std::pair{RT_BINDING_NODES, &this->texels.nodes},
                            std::pair{RT_BINDING_CELLS, &this->texels.cells},
                            std::pair{RT_BINDING_EXACT_SPHERES, &this->texels.exactSpheres}};
    const std::array storage{std::pair{RT_BINDING_PIXELS, &pixels},
                             std::pair{RT_BINDING_PIXEL_LIST, &pixelList},
                             std::pair{RT_BINDING_COUNTERS, &counters},
                             std::pair{RT_BINDING_SUMS, &sums},
                             std::pair{RT_BINDING_UNSETTLED, &unsettled}};
    std::array<vk::BufferView, texels.size()> views;
    std::array<vk::DescriptorBufferInfo, storage.size()> infos;
    std::vector<vk::WriteDescriptorSet> writes;
    for (std::size_t i = 0; i < texels.size(); ++i) {
        views[i] = *texels[i].second->view;
        writes.push_back({.dstSet = *set,
                          .dstBinding = std::uint32_t(texels[i].first),
                          .descriptorCount = 1,
                          .descriptorType = vk::DescriptorType::eUniformTexelBuffer,
                          .pTexelBufferView = &views[i]});
    }
    for (std::size_t i = 0; i < storage.size(); ++i) {
        infos[i] = vk::DescriptorBufferInfo{
            .buffer = storage[i].second->handle(), .offset = 0, .range = VK_WHOLE_SIZE};
        writes.push_back({.dstSet = *set,
                          .dstBinding = std::uint32_t(storage[i].first),
                          .descriptorCount = 1,
                          .descriptorType = vk::DescriptorType::eStorageBuffer,
                          .pBufferInfo = &infos[i]});
    }
    context.device.updateDescriptorSets(writes, {});
}

}  // namespace rt::vulkan
