#include "vulkan/dispatch_batch.h"

#include "base/errors.h"
#include "base/timer.h"
#include "vulkan/device_errors.h"

namespace rt::vulkan {

namespace {

vk::raii::CommandBuffer allocate(const Context& context, const vk::raii::CommandPool& pool) {
    return std::move(vk::raii::CommandBuffers(context.device,
                                              vk::CommandBufferAllocateInfo{
                                                  .commandPool = *pool,
                                                  .level = vk::CommandBufferLevel::ePrimary,
                                                  .commandBufferCount = 1,
                                              })
                         .front());
}

}  // namespace

DispatchBatch::DispatchBatch(const Context& context, std::size_t maxItems)
    : context_(context),
      maxItems_(maxItems),
      commandPool_(context.device, vk::CommandPoolCreateInfo{.queueFamilyIndex = context.queueFamily}),
      commandBuffer_(allocate(context, commandPool_)),
      fence_(context.device, vk::FenceCreateInfo{}),
      timestamps_(context) {}

void DispatchBatch::add(const TracePipeline& pipeline, DeviceScene& scene,
                        const gpu::PushConstants& push, glm::uvec2 groups, RenderReport& report) {
    if (boundScene_ && boundScene_ != &scene) submit(report);
    if (!boundScene_) {
        const gpu::GpuCounters zero{};
        scene.counters.upload(std::span(&zero, 1));
        commandPool_.reset();  // its one command buffer with it (best practices: not one by one)
        commandBuffer_.begin({.flags = vk::CommandBufferUsageFlagBits::eOneTimeSubmit});
        timestamps_.begin(commandBuffer_);
        boundScene_ = &scene;
    }
    if (boundPipeline_ != &pipeline) {
        // Every trace pipeline has the same set layout (host/vulkan/trace_pipeline.h).
        commandBuffer_.bindPipeline(vk::PipelineBindPoint::eCompute, *pipeline.pipeline);
        commandBuffer_.bindDescriptorSets(vk::PipelineBindPoint::eCompute, *pipeline.layout, 0,
                                          *scene.set, {});
        boundPipeline_ = &pipeline;
    }
    // Each sample adds to the sums the one before wrote (in this submission or an earlier one).
    const vk::MemoryBarrier sumsReady{
        .srcAccessMask = vk::AccessFlagBits::eShaderWrite,
        .dstAccessMask = vk::AccessFlagBits::eShaderRead | vk::AccessFlagBits::eShaderWrite};
    commandBuffer_.pipelineBarrier(vk::PipelineStageFlagBits::eComputeShader,
                                   vk::PipelineStageFlagBits::eComputeShader, {}, sumsReady, {}, {});
    commandBuffer_.pushConstants<gpu::PushConstants>(*pipeline.layout,
                                                     vk::ShaderStageFlagBits::eCompute, 0, push);
    commandBuffer_.dispatch(groups.x, groups.y, 1);
    items_ += std::size_t(push.tileWidth) * push.tileHeight;
    if (items_ >= maxItems_) submit(report);
}

void DispatchBatch::submit(RenderReport& report) {
    if (!boundScene_) return;
    DeviceScene& scene = *boundScene_;
    timestamps_.end(commandBuffer_);
    // The one synchronisation the host needs: the kernel's writes, visible to it.
    const vk::MemoryBarrier toHost{.srcAccessMask = vk::AccessFlagBits::eShaderWrite,
                                   .dstAccessMask = vk::AccessFlagBits::eHostRead};
    commandBuffer_.pipelineBarrier(vk::PipelineStageFlagBits::eComputeShader,
                                   vk::PipelineStageFlagBits::eHost, {}, toHost, {}, {});
    commandBuffer_.end();
    boundScene_ = nullptr;
    boundPipeline_ = nullptr;
    items_ = 0;
    const Timer wallTimer;
    duringWork(context_, "running the render on the GPU", [&] {
        context_.queue.submit(
            vk::SubmitInfo{.commandBufferCount = 1, .pCommandBuffers = &*commandBuffer_}, *fence_);
        if (context_.device.waitForFences(*fence_, VK_TRUE, UINT64_MAX) != vk::Result::eSuccess)
            throw RuntimeError("waiting for the GPU failed");
    });
    context_.device.resetFences(*fence_);
    report.traceMs += timestamps_.available() ? timestamps_.milliseconds() : wallTimer.milliseconds();
    const auto* counted = static_cast<const gpu::GpuCounters*>(scene.counters.read());
    report.primaryRays += std::uint64_t(counted->primaryRaysHigh) << 32 | counted->primaryRaysLow;
}

}  // namespace rt::vulkan
