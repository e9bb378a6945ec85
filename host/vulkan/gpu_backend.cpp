#include "vulkan/gpu_backend.h"

#include "errors.h"
#include "layout.h"
#include "scene/prepare.h"
#include "tiles.h"
#include "timer.h"
#include "vulkan/buffer.h"
#include "vulkan/shaders.h"
#include "vulkan/trace_pipeline.h"

#include <array>
#include <map>

namespace rt {

namespace {

using namespace rt::vulkan;

// At most 4 Mi pixels (16 MiB of RGBA8) a dispatch: well inside every device's storage
// buffer range and short enough for a display driver's watchdog.
constexpr int maxTileWidth = 4096;
constexpr int maxTilePixels = 1 << 22;

template <class T>
Buffer uploadBuffer(const Context& context, const std::vector<T>& data) {
    // A Vulkan buffer cannot be empty; a scene with no lights still binds one element.
    Buffer buffer(context, sizeof(T) * std::max<std::size_t>(1, data.size()), MemoryUse::upload);
    buffer.upload(std::span<const T>(data));
    return buffer;
}

// The scene's buffers on the device and the descriptor set that binds them.
struct DeviceScene {
    DeviceScene(const Context& context, const TracePipeline& pipeline, const SceneBuffers& scene,
                vk::DeviceSize tileBytes)
        : spheres(uploadBuffer(context, scene.spheres)),
          materials(uploadBuffer(context, scene.materials)),
          lights(uploadBuffer(context, scene.lights)),
          pixels(context, tileBytes, MemoryUse::readback),
          pool(createPool(context)),
          set(std::move(vk::raii::DescriptorSets(
              context.device, vk::DescriptorSetAllocateInfo{.descriptorPool = *pool,
                                                            .descriptorSetCount = 1,
                                                            .pSetLayouts = &*pipeline.setLayout})
                            .front())) {
        const std::array buffers{std::pair{RT_BINDING_SPHERES, &spheres},
                                 std::pair{RT_BINDING_MATERIALS, &materials},
                                 std::pair{RT_BINDING_LIGHTS, &lights},
                                 std::pair{RT_BINDING_PIXELS, &pixels}};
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

    static vk::raii::DescriptorPool createPool(const Context& context) {
        const vk::DescriptorPoolSize size{.type = vk::DescriptorType::eStorageBuffer,
                                          .descriptorCount = 4};
        return vk::raii::DescriptorPool(
            context.device,
            vk::DescriptorPoolCreateInfo{
                // vk::raii frees its set, which the pool must allow.
                .flags = vk::DescriptorPoolCreateFlagBits::eFreeDescriptorSet,
                .maxSets = 1,
                .poolSizeCount = 1,
                .pPoolSizes = &size,
            });
    }

    Buffer spheres, materials, lights, pixels;
    vk::raii::DescriptorPool pool;
    vk::raii::DescriptorSet set;
};

class GpuBackend final : public Backend {
public:
    explicit GpuBackend(std::shared_ptr<Context> context)
        : sharedContext_(std::move(context)),
          context_(*sharedContext_),
          commandPool_(context_.device,
                       vk::CommandPoolCreateInfo{
                           .flags = vk::CommandPoolCreateFlagBits::eResetCommandBuffer,
                           .queueFamilyIndex = context_.queueFamily,
                       }),
          commandBuffer_(std::move(vk::raii::CommandBuffers(
                                       context_.device,
                                       vk::CommandBufferAllocateInfo{
                                           .commandPool = *commandPool_,
                                           .level = vk::CommandBufferLevel::ePrimary,
                                           .commandBufferCount = 1,
                                       })
                                       .front())),
          fence_(context_.device, vk::FenceCreateInfo{}) {
        context_.checkValidation();
    }

    Image render(const Scene& scene, const RenderSettings& settings,
                 RenderReport& report) override {
        const TracePipeline& pipeline = pipelineFor(settings.method, report);
        const Timer renderTimer;
        const SceneBuffers buffers = prepareSeed(scene);
        const int tileWidth = std::min(scene.width, maxTileWidth);
        const int tileHeight = std::min(scene.height, maxTilePixels / tileWidth);
        DeviceScene deviceScene(context_, pipeline, buffers,
                                vk::DeviceSize(tileWidth) * vk::DeviceSize(tileHeight) * 4);
        Image image(scene.width, scene.height);
        double readback = 0;
        for (const Tile& tile : planTiles(scene.width, scene.height, tileWidth, tileHeight)) {
            dispatch(pipeline, deviceScene, buffers, tile);
            const Timer readTimer;
            copyTile(deviceScene.pixels, tile, image);
            readback += readTimer.milliseconds();
        }
        report.readbackMs = readback;
        report.renderMs = renderTimer.milliseconds() - readback;
        context_.checkValidation();
        return image;
    }

    std::string name() const override { return "gpu"; }
    std::string deviceName() const override { return context_.info.name; }
    std::string driverName() const override { return context_.info.driver; }

private:
    const TracePipeline& pipelineFor(Method method, RenderReport& report) {
        auto found = pipelines_.find(method);
        if (found == pipelines_.end()) {
            const Timer timer;
            found = pipelines_.try_emplace(method, context_, traceSpirv(method)).first;
            report.pipelineMs = timer.milliseconds();
        }
        return found->second;
    }

    void dispatch(const TracePipeline& pipeline, const DeviceScene& deviceScene,
                  const SceneBuffers& buffers, const Tile& tile) {
        const gpu::PushConstants push{
            .imageWidth = std::uint32_t(buffers.width),
            .imageHeight = std::uint32_t(buffers.height),
            .tileOriginX = std::uint32_t(tile.x),
            .tileOriginY = std::uint32_t(tile.y),
            .tileWidth = std::uint32_t(tile.width),
            .tileHeight = std::uint32_t(tile.height),
            .sphereCount = std::uint32_t(buffers.spheres.size()),
            .lightCount = std::uint32_t(buffers.lights.size()),
        };
        commandBuffer_.reset();
        commandBuffer_.begin({.flags = vk::CommandBufferUsageFlagBits::eOneTimeSubmit});
        commandBuffer_.bindPipeline(vk::PipelineBindPoint::eCompute, *pipeline.pipeline);
        commandBuffer_.bindDescriptorSets(vk::PipelineBindPoint::eCompute, *pipeline.layout, 0,
                                          *deviceScene.set, {});
        commandBuffer_.pushConstants<gpu::PushConstants>(
            *pipeline.layout, vk::ShaderStageFlagBits::eCompute, 0, push);
        commandBuffer_.dispatch(
            std::uint32_t((tile.width + RT_WORKGROUP_SIZE_X - 1) / RT_WORKGROUP_SIZE_X),
            std::uint32_t((tile.height + RT_WORKGROUP_SIZE_Y - 1) / RT_WORKGROUP_SIZE_Y), 1);
        // The one synchronisation the render needs: the kernel's writes, visible to the host.
        const vk::MemoryBarrier toHost{.srcAccessMask = vk::AccessFlagBits::eShaderWrite,
                                       .dstAccessMask = vk::AccessFlagBits::eHostRead};
        commandBuffer_.pipelineBarrier(vk::PipelineStageFlagBits::eComputeShader,
                                       vk::PipelineStageFlagBits::eHost, {}, toHost, {}, {});
        commandBuffer_.end();
        context_.queue.submit(vk::SubmitInfo{.commandBufferCount = 1,
                                             .pCommandBuffers = &*commandBuffer_},
                              *fence_);
        if (context_.device.waitForFences(*fence_, VK_TRUE, UINT64_MAX) != vk::Result::eSuccess)
            throw RuntimeError("waiting for the GPU failed");
        context_.device.resetFences(*fence_);
    }

    static void copyTile(Buffer& pixels, const Tile& tile, Image& image) {
        const auto* rgba = static_cast<const std::uint32_t*>(pixels.read());
        for (int y = 0; y < tile.height; ++y) {
            const std::uint32_t* row = rgba + std::size_t(y) * std::size_t(tile.width);
            Rgb8* out = &image.at(tile.x, tile.y + y);
            for (int x = 0; x < tile.width; ++x)
                out[x] = {std::uint8_t(row[x]), std::uint8_t(row[x] >> 8),
                          std::uint8_t(row[x] >> 16)};
        }
    }

    std::shared_ptr<Context> sharedContext_;  // first: it outlives everything made from it
    Context& context_;
    vk::raii::CommandPool commandPool_;
    vk::raii::CommandBuffer commandBuffer_;
    vk::raii::Fence fence_;
    std::map<Method, TracePipeline> pipelines_;
};

}  // namespace

std::unique_ptr<Backend> makeGpuBackend(const std::optional<std::string>& device, bool validation) {
    return makeGpuBackend(
        std::make_shared<Context>(ContextOptions{.device = device, .validation = validation}));
}

std::unique_ptr<Backend> makeGpuBackend(std::shared_ptr<Context> context) {
    return std::make_unique<GpuBackend>(std::move(context));
}

}  // namespace rt
