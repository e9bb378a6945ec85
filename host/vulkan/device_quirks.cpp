#include "vulkan/device_quirks.h"

#include "base/errors.h"
#include "layout.h"
#include "vulkan/buffer.h"
#include "image/atomic_file.h"
#include "vulkan/context.h"
#include "vulkan/device_cache_file.h"
#include "vulkan/device_errors.h"

#include "probeLoopLimitSpv.spv.h"

#include <algorithm>
#include <fstream>
#include <span>

namespace rt::vulkan {

namespace {

// Each of the probe's two loops runs this many times on a device that lets them: together
// more than any limit seen (lavapipe of Mesa 22.3.6: the two ran 40000 and 25534 times).
constexpr std::uint32_t probeCount = 40000;

constexpr std::string_view probing = "probing the device's loop limit";  // for a device failure

// The iterations the probe's two loops ran in all.
std::uint32_t probeLoops(const Context& context) {
    Buffer counts(context, 8, MemoryUse::readback);
    const vk::DescriptorSetLayoutBinding binding{.binding = RT_BINDING_PROBE_COUNTS,
                                                 .descriptorType = vk::DescriptorType::eStorageBuffer,
                                                 .descriptorCount = 1,
                                                 .stageFlags = vk::ShaderStageFlagBits::eCompute};
    const vk::raii::DescriptorSetLayout setLayout(
        context.device, vk::DescriptorSetLayoutCreateInfo{.bindingCount = 1, .pBindings = &binding});
    const vk::PushConstantRange range{.stageFlags = vk::ShaderStageFlagBits::eCompute, .size = 4};
    const vk::raii::PipelineLayout layout(
        context.device, vk::PipelineLayoutCreateInfo{.setLayoutCount = 1,
                                                     .pSetLayouts = &*setLayout,
                                                     .pushConstantRangeCount = 1,
                                                     .pPushConstantRanges = &range});
    const vk::raii::ShaderModule shader(
        context.device, vk::ShaderModuleCreateInfo{.codeSize = sizeof probeLoopLimitSpv,
                                                   .pCode = probeLoopLimitSpv});
    const vk::raii::Pipeline pipeline(
        context.device, nullptr,
        vk::ComputePipelineCreateInfo{
            .stage = {.stage = vk::ShaderStageFlagBits::eCompute, .module = *shader, .pName = "main"},
            .layout = *layout});
    const vk::DescriptorPoolSize size{.type = vk::DescriptorType::eStorageBuffer, .descriptorCount = 1};
    const vk::raii::DescriptorPool pool(
        context.device,
        vk::DescriptorPoolCreateInfo{.flags = vk::DescriptorPoolCreateFlagBits::eFreeDescriptorSet,
                                     .maxSets = 1,
                                     .poolSizeCount = 1,
                                     .pPoolSizes = &size});
    const vk::raii::DescriptorSets sets(
        context.device, vk::DescriptorSetAllocateInfo{
                            .descriptorPool = *pool, .descriptorSetCount = 1, .pSetLayouts = &*setLayout});
    const vk::DescriptorBufferInfo info{.buffer = counts.handle(), .range = VK_WHOLE_SIZE};
    context.device.updateDescriptorSets(
        vk::WriteDescriptorSet{.dstSet = *sets[0],
                               .dstBinding = RT_BINDING_PROBE_COUNTS,
                               .descriptorCount = 1,
                               .descriptorType = vk::DescriptorType::eStorageBuffer,
                               .pBufferInfo = &info},
        {});

    const vk::raii::CommandPool commandPool(
        context.device, vk::CommandPoolCreateInfo{.queueFamilyIndex = context.queueFamily});
    const vk::raii::CommandBuffers commands(
        context.device, vk::CommandBufferAllocateInfo{.commandPool = *commandPool,
                                                      .level = vk::CommandBufferLevel::ePrimary,
                                                      .commandBufferCount = 1});
    const vk::raii::CommandBuffer& command = commands.front();
    command.begin({.flags = vk::CommandBufferUsageFlagBits::eOneTimeSubmit});
    command.bindPipeline(vk::PipelineBindPoint::eCompute, *pipeline);
    command.bindDescriptorSets(vk::PipelineBindPoint::eCompute, *layout, 0, *sets[0], {});
    command.pushConstants<std::uint32_t>(*layout, vk::ShaderStageFlagBits::eCompute, 0, probeCount);
    command.dispatch(1, 1, 1);
    const vk::MemoryBarrier toHost{.srcAccessMask = vk::AccessFlagBits::eShaderWrite,
                                   .dstAccessMask = vk::AccessFlagBits::eHostRead};
    command.pipelineBarrier(vk::PipelineStageFlagBits::eComputeShader,
                            vk::PipelineStageFlagBits::eHost, {}, toHost, {}, {});
    command.end();
    const vk::raii::Fence fence(context.device, vk::FenceCreateInfo{});
    // Settled while the fence and the command buffer are still there to be waited for.
    duringWork(context, probing, [&] {
        context.queue.submit(vk::SubmitInfo{.commandBufferCount = 1, .pCommandBuffers = &*command}, *fence);
        if (context.device.waitForFences(*fence, VK_TRUE, UINT64_MAX) != vk::Result::eSuccess)
            throw RuntimeError("waiting for the GPU failed (the loop-limit probe)");
    });
    const auto* result = static_cast<const std::uint32_t*>(counts.read());
    return result[0] + result[1];
}

// The probe's finding, kept beside the pipeline cache for this device and build of its driver:
// "loops N" (the iterations its two loops ran in all). Unreadable or absent: nothing.
std::optional<std::uint32_t> rememberedLoops(const std::optional<std::filesystem::path>& file) {
    if (!file) return std::nullopt;
    std::ifstream in(*file);
    std::string word;
    std::uint64_t ran = 0;
    if (!(in >> word >> ran) || word != "loops" || ran > 2 * probeCount) return std::nullopt;
    return std::uint32_t(ran);
}

// Best effort, as the pipeline cache: a run that cannot write it probes again next time.
void remember(const std::optional<std::filesystem::path>& file, std::uint32_t ran) {
    if (!file) return;
    try {
        std::filesystem::create_directories(file->parent_path());
        AtomicFile out(*file);
        const std::string text = "loops " + std::to_string(ran) + "\n";
        out.write(std::as_bytes(std::span(text)));
        out.commit();
    } catch (const std::exception&) {
    }
}

}  // namespace

std::uint32_t DeviceQuirks::loopBudget() const {
    if (!loopLimit) return 0xFFFFFFFFu;
    const std::uint32_t lanes = std::max(1u, subgroupSize);
    return *loopLimit > 16 * lanes ? (*loopLimit - 16 * lanes) / lanes : 0u;
}

std::string DeviceQuirks::describe() const {
    if (!loopLimit) return {};
    return "device: loops end after " + std::to_string(*loopLimit) +
           " iterations a subgroup (probed): each invocation gets a budget of " +
           std::to_string(loopBudget());
}

DeviceQuirks probeQuirks(const Context& context) {
    const auto chain = context.physicalDevice.getProperties2<vk::PhysicalDeviceProperties2,
                                                             vk::PhysicalDeviceSubgroupProperties>();
    const vk::PhysicalDeviceProperties& properties = chain.get<vk::PhysicalDeviceProperties2>().properties;
    DeviceQuirks quirks{
        .subgroupSize = std::max(1u, chain.get<vk::PhysicalDeviceSubgroupProperties>().subgroupSize),
        .float64 = context.info.float64,
        .hostCpu = properties.deviceType == vk::PhysicalDeviceType::eCpu,
        .maxStorageBufferRange = properties.limits.maxStorageBufferRange,
        .maxTexelBufferElements = properties.limits.maxTexelBufferElements,
    };
    // The probe compiles a pipeline (about 10 ms on lavapipe), so its finding is kept per driver
    // build, like the pipeline cache.
    const auto file = deviceCacheFile(context, "loop-probe", "txt");
    std::optional<std::uint32_t> ran = rememberedLoops(file);
    if (!ran) {
        ran = duringWork(context, probing, [&] { return probeLoops(context); });
        remember(file, *ran);
    }
    if (*ran < 2 * probeCount) quirks.loopLimit = *ran;
    return quirks;
}

}  // namespace rt::vulkan
