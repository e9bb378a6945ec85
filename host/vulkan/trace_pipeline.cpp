#include "vulkan/trace_pipeline.h"

#include "layout.h"

#include <array>

namespace rt::vulkan {

namespace {

vk::raii::DescriptorSetLayout createSetLayout(const Context& context) {
    const std::array numbers{RT_BINDING_SPHERES, RT_BINDING_MATERIALS, RT_BINDING_LIGHTS,
                             RT_BINDING_PIXELS,  RT_BINDING_PIXEL_LIST, RT_BINDING_COUNTERS,
                             RT_BINDING_SUMS};
    std::array<vk::DescriptorSetLayoutBinding, numbers.size()> bindings;
    for (std::size_t i = 0; i < bindings.size(); ++i)
        bindings[i] = vk::DescriptorSetLayoutBinding{.binding = std::uint32_t(numbers[i]),
                       .descriptorType = vk::DescriptorType::eStorageBuffer,
                       .descriptorCount = 1,
                       .stageFlags = vk::ShaderStageFlagBits::eCompute};
    return vk::raii::DescriptorSetLayout(
        context.device, vk::DescriptorSetLayoutCreateInfo{
                            .bindingCount = std::uint32_t(bindings.size()),
                            .pBindings = bindings.data(),
                        });
}

vk::raii::PipelineLayout createLayout(const Context& context,
                                      const vk::raii::DescriptorSetLayout& setLayout) {
    const vk::PushConstantRange range{
        .stageFlags = vk::ShaderStageFlagBits::eCompute,
        .offset = 0,
        .size = sizeof(gpu::PushConstants),
    };
    return vk::raii::PipelineLayout(context.device, vk::PipelineLayoutCreateInfo{
                                                        .setLayoutCount = 1,
                                                        .pSetLayouts = &*setLayout,
                                                        .pushConstantRangeCount = 1,
                                                        .pPushConstantRanges = &range,
                                                    });
}

vk::raii::ShaderModule createShader(const Context& context, std::span<const std::uint32_t> spirv) {
    return vk::raii::ShaderModule(context.device, vk::ShaderModuleCreateInfo{
                                                      .codeSize = spirv.size_bytes(),
                                                      .pCode = spirv.data(),
                                                  });
}

vk::raii::Pipeline createPipeline(const Context& context, const vk::raii::PipelineLayout& layout,
                                  const vk::raii::ShaderModule& shader) {
    return vk::raii::Pipeline(context.device, nullptr,
                              vk::ComputePipelineCreateInfo{
                                  .stage = {.stage = vk::ShaderStageFlagBits::eCompute,
                                            .module = *shader,
                                            .pName = "main"},
                                  .layout = *layout,
                              });
}

}  // namespace

TracePipeline::TracePipeline(const Context& context, std::span<const std::uint32_t> spirv)
    : setLayout(createSetLayout(context)),
      layout(createLayout(context, setLayout)),
      shader(createShader(context, spirv)),
      pipeline(createPipeline(context, layout, shader)) {}

}  // namespace rt::vulkan
