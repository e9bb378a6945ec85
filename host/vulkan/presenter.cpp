#include "vulkan/presenter.h"

#include "base/errors.h"
#include "preview/letterbox.h"
#include "vulkan/device_errors.h"
#include "vulkan/gpu_backend.h"
#include "vulkan/image_barrier.h"
#include "vulkan/shown_image.h"
#include "vulkan/swapchain.h"

#include <optional>

namespace rt::vulkan {

namespace {

using Stage = vk::PipelineStageFlagBits;
using Access = vk::AccessFlagBits;
using Layout = vk::ImageLayout;

// One frame in flight: each present() waits for its commands before it returns, which keeps
// the synchronisation to the acquire and present semaphores and one fence.
class WindowPresenter final : public Presenter {
public:
    explicit WindowPresenter(const ContextOptions& options)
        : context_(std::make_shared<Context>(options)),
          commandPool_(context_->device,
                       vk::CommandPoolCreateInfo{
                           .flags = vk::CommandPoolCreateFlagBits::eResetCommandBuffer,
                           .queueFamilyIndex = context_->queueFamily,
                       }),
          commands_(std::move(vk::raii::CommandBuffers(
                                  context_->device,
                                  vk::CommandBufferAllocateInfo{
                                      .commandPool = *commandPool_,
                                      .level = vk::CommandBufferLevel::ePrimary,
                                      .commandBufferCount = 1,
                                  })
                                  .front())),
          fence_(context_->device, vk::FenceCreateInfo{}),
          acquired_(context_->device, vk::SemaphoreCreateInfo{}) {
        context_->checkValidation();
    }

    // The presentation engine may still hold a semaphore or an image: let it finish before
    // the members go (a lost device has nothing left to finish).
    ~WindowPresenter() override { settle(*context_); }

    std::unique_ptr<Backend> makeGpuBackend() override { return rt::makeGpuBackend(context_); }

    void show(const Image& image) override {
        duringWork(*context_, "allocating the preview's image on the GPU", [&] {
            if (!shown_ || shown_->width() != image.width || shown_->height() != image.height) {
                context_->device.waitIdle();
                shown_.reset();
                shown_.emplace(*context_, image.width, image.height);
            }
            shown_->write(image);
        });
    }

    Frame present(int framebufferWidth, int framebufferHeight) override {
        return duringWork(*context_, "presenting the preview",
                          [&] { return presentFrame(framebufferWidth, framebufferHeight); });
    }

private:
    Frame presentFrame(int framebufferWidth, int framebufferHeight) {
        if (!shown_ || framebufferWidth <= 0 || framebufferHeight <= 0) return Frame::hidden;
        const vk::Extent2D extent = swapchainExtent(
            *context_, {std::uint32_t(framebufferWidth), std::uint32_t(framebufferHeight)});
        if (extent.width == 0 || extent.height == 0) return Frame::hidden;
        if (!swapchain_ || stale_ || swapchain_->extent != extent) remake(extent);

        std::uint32_t index = 0;
        try {
            const auto [result, acquired] =
                swapchain_->swapchain.acquireNextImage(UINT64_MAX, *acquired_, nullptr);
            index = acquired;
            stale_ = result == vk::Result::eSuboptimalKHR;  // shown now, made anew next frame
        } catch (const vk::OutOfDateKHRError&) {
            stale_ = true;
            return Frame::retry;
        }
        record(swapchain_->images[index]);
        const vk::PipelineStageFlags waitStage = Stage::eTransfer;
        const vk::Semaphore ready = *swapchain_->presentReady[index];
        context_->queue.submit(vk::SubmitInfo{.waitSemaphoreCount = 1,
                                              .pWaitSemaphores = &*acquired_,
                                              .pWaitDstStageMask = &waitStage,
                                              .commandBufferCount = 1,
                                              .pCommandBuffers = &*commands_,
                                              .signalSemaphoreCount = 1,
                                              .pSignalSemaphores = &ready},
                               *fence_);
        if (context_->device.waitForFences(*fence_, VK_TRUE, UINT64_MAX) != vk::Result::eSuccess)
            throw RuntimeError("waiting for the GPU failed");
        context_->device.resetFences(*fence_);

        Frame frame = Frame::presented;
        try {
            if (context_->queue.presentKHR(vk::PresentInfoKHR{
                    .waitSemaphoreCount = 1,
                    .pWaitSemaphores = &ready,
                    .swapchainCount = 1,
                    .pSwapchains = &*swapchain_->swapchain,
                    .pImageIndices = &index,
                }) == vk::Result::eSuboptimalKHR)
                stale_ = true;
        } catch (const vk::OutOfDateKHRError&) {
            stale_ = true;
            frame = Frame::retry;
        }
        context_->checkValidation();
        return frame;
    }

    void remake(vk::Extent2D extent) {
        context_->device.waitIdle();  // nothing may use the old swapchain's images or semaphores
        std::optional<Swapchain> old = std::move(swapchain_);
        swapchain_.emplace(*context_, extent, old ? &*old : nullptr);
        stale_ = false;
    }

    void record(vk::Image target) {
        const Placement placement =
            letterbox(shown_->width(), shown_->height(), int(swapchain_->extent.width),
                      int(swapchain_->extent.height));
        const bool bars = placement.width != int(swapchain_->extent.width) ||
                          placement.height != int(swapchain_->extent.height);
        commands_.reset();
        commands_.begin({.flags = vk::CommandBufferUsageFlagBits::eOneTimeSubmit});
        shown_->recordUpload(commands_);
        // The acquire semaphore is waited for at the transfer stage, which this barrier's
        // source stage chains to.
        transition(commands_, target,
                   {.from = Layout::eUndefined, .to = Layout::eTransferDstOptimal,
                    .fromAccess = {}, .toAccess = Access::eTransferWrite});
        if (bars) {
            commands_.clearColorImage(target, Layout::eTransferDstOptimal,
                                      vk::ClearColorValue{std::array{0.0f, 0.0f, 0.0f, 1.0f}},
                                      colourRange);
            transition(commands_, target,
                       {.from = Layout::eTransferDstOptimal, .to = Layout::eTransferDstOptimal,
                        .fromAccess = Access::eTransferWrite, .toAccess = Access::eTransferWrite});
        }
        // Row 0 of the image is the bottom of the picture; row 0 of the window is its top.
        const vk::ImageSubresourceLayers layer{.aspectMask = vk::ImageAspectFlagBits::eColor,
                                               .layerCount = 1};
        const vk::ImageBlit blit{
            .srcSubresource = layer,
            .srcOffsets = std::array{vk::Offset3D{0, 0, 0},
                                     vk::Offset3D{shown_->width(), shown_->height(), 1}},
            .dstSubresource = layer,
            .dstOffsets = std::array{
                vk::Offset3D{placement.x, placement.y + placement.height, 0},
                vk::Offset3D{placement.x + placement.width, placement.y, 1}},
        };
        commands_.blitImage(shown_->handle(), Layout::eTransferSrcOptimal, target,
                            Layout::eTransferDstOptimal, blit, vk::Filter::eNearest);
        transition(commands_, target,
                   {.from = Layout::eTransferDstOptimal, .to = Layout::ePresentSrcKHR,
                    .fromAccess = Access::eTransferWrite, .toAccess = {},
                    .toStage = Stage::eBottomOfPipe});
        commands_.end();
    }

    std::shared_ptr<Context> context_;  // shared with the GPU backend
    vk::raii::CommandPool commandPool_;
    vk::raii::CommandBuffer commands_;
    vk::raii::Fence fence_;
    vk::raii::Semaphore acquired_;
    std::optional<ShownImage> shown_;
    std::optional<Swapchain> swapchain_;
    bool stale_ = false;  // suboptimal or out of date: make the swapchain anew
};

}  // namespace

std::unique_ptr<Presenter> makePresenter(const ContextOptions& options) {
    return std::make_unique<WindowPresenter>(options);
}

}  // namespace rt::vulkan
