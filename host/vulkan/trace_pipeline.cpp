#include "vulkan/trace_pipeline.h"

#include "layout.h"
#include "vulkan/device_errors.h"

#include <array>
#include <cstddef>

namespace rt::vulkan {

namespace {

vk::raii::DescriptorSetLayout createSetLayout(const Context& context) {
    using Type = vk::DescriptorType;
    const std::array kinds{std::pair{RT_BINDING_SPHERES, Type::eUniformTexelBuffer},
                           std::pair{RT_BINDING_MATERIALS, Type::eUniformTexelBuffer},
                           std::pair{RT_BINDING_LIGHTS, Type::eUniformTexelBuffer},
                           std::pair{RT_BINDING_NODES, Type::eUniformTexelBuffer},
                           std::pair{RT_BINDING_CELLS, Type::eUniformTexelBuffer},
                           std::pair{RT_BINDING_EXACT_SPHERES, Type::eUniformTexelBuffer},
                           std::pair{RT_BINDING_PIXELS, Type::eStorageBuffer},
                           std::pair{RT_BINDING_PIXEL_LIST, Type::eStorageBuffer},
                           std::pair{RT_BINDING_COUNTERS, Type::eStorageBuffer},
                           std::pair{RT_BINDING_SUMS, Type::eStorageBuffer},
                           std::pair{RT_BINDING_UNSETTLED, Type::eStorageBuffer}};
    std::array<vk::DescriptorSetLayoutBinding, kinds.size()> bindings;
    for (std::size_t i = 0; i < bindings.size(); ++i)
        bindings[i] = vk::DescriptorSetLayoutBinding{.binding = std::uint32_t(kinds[i].first),
                                                     .descriptorType = kinds[i].second,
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

vk::raii::Pipeline createPipeline(const Context& context, const vk::raii::PipelineCache& cache,
                                  const vk::raii::PipelineLayout& layout,
                                  const vk::raii::ShaderModule& shader, KernelConstants constants) {
    const auto entry = [](std::uint32_t id, std::size_t offset) {
        return vk::SpecializationMapEntry{.constantID = id, .offset = std::uint32_t(offset), .size = 4};
    };
    const std::array entries{entry(RT_SPEC_SPHERE_COUNT, offsetof(KernelConstants, spheres)),
                             entry(RT_SPEC_LIGHT_COUNT, offsetof(KernelConstants, lights)),
                             entry(RT_SPEC_NODE_COUNT, offsetof(KernelConstants, nodes)),
                             entry(RT_SPEC_SAMPLE_SPREAD, offsetof(KernelConstants, sampleSpread)),
                             entry(RT_SPEC_CELL_COLUMNS, offsetof(KernelConstants, cellColumns)),
                             entry(RT_SPEC_CELL_ROWS, offsetof(KernelConstants, cellRows)),
                             entry(RT_SPEC_LIGHT_CELLS, offsetof(KernelConstants, lightCells)),
                             entry(RT_SPEC_LIGHT_TABLE, offsetof(KernelConstants, lightTable)),
                             entry(RT_SPEC_LIGHT_MARGIN, offsetof(KernelConstants, lightMargin)),
                             entry(RT_SPEC_NODE_BASE, offsetof(KernelConstants, nodeBase)),
                             entry(RT_SPEC_NODE_BASE + 1, offsetof(KernelConstants, nodeBase) + 4),
                             entry(RT_SPEC_NODE_BASE + 2, offsetof(KernelConstants, nodeBase) + 8),
                             entry(RT_SPEC_NODE_STEP, offsetof(KernelConstants, nodeStep)),
                             entry(RT_SPEC_NODE_STEP + 1, offsetof(KernelConstants, nodeStep) + 4),
                             entry(RT_SPEC_NODE_STEP + 2, offsetof(KernelConstants, nodeStep) + 8)};
    const vk::SpecializationInfo specialisation{.mapEntryCount = std::uint32_t(entries.size()),
                                                .pMapEntries = entries.data(),
                                                .dataSize = sizeof constants,
                                                .pData = &constants};
    return vk::raii::Pipeline(context.device, cache,
                              vk::ComputePipelineCreateInfo{
                                  .stage = {.stage = vk::ShaderStageFlagBits::eCompute,
                                            .module = *shader,
                                            .pName = "main",
                                            .pSpecializationInfo = &specialisation},
                                  .layout = *layout,
                              });
}

}  // namespace

TracePipeline::TracePipeline(const Context& context, const vk::raii::PipelineCache& cache,
                             std::span<const std::uint32_t> spirv, KernelConstants constants) try
    : setLayout(createSetLayout(context)),
      layout(createLayout(context, setLayout)),
      shader(createShader(context, spirv)),
      pipeline(createPipeline(context, cache, layout, shader, constants)) {
} catch (const vk::SystemError& error) {
    throwDeviceError("compiling the trace kernel", error);
}

}  // namespace rt::vulkan
