#include "vulkan/gpu_backend.h"

#include "cpu/pixel.h"
#include "cpu/reference.h"
#include "errors.h"
#include "layout.h"
#include "method_report.h"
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

vk::raii::DescriptorPool createPool(const Context& context) {
    const vk::DescriptorPoolSize size{.type = vk::DescriptorType::eStorageBuffer,
                                      .descriptorCount = 5};
    return vk::raii::DescriptorPool(
        context.device, vk::DescriptorPoolCreateInfo{
                            // vk::raii frees its set, which the pool must allow.
                            .flags = vk::DescriptorPoolCreateFlagBits::eFreeDescriptorSet,
                            .maxSets = 1,
                            .poolSizeCount = 1,
                            .pPoolSizes = &size,
                        });
}

vk::raii::DescriptorSet allocateSet(const Context& context, const vk::raii::DescriptorPool& pool,
                                    const TracePipeline& pipeline) {
    return std::move(vk::raii::DescriptorSets(context.device,
                                              vk::DescriptorSetAllocateInfo{
                                                  .descriptorPool = *pool,
                                                  .descriptorSetCount = 1,
                                                  .pSetLayouts = &*pipeline.setLayout,
                                              })
                         .front());
}

// The scene's buffers on the device, the tile's pixels, the pixel list of list kernels, and
// the descriptor set that binds them at shaders/layout.h's binding numbers.
struct DeviceScene {
    template <class Real>
    DeviceScene(const Context& context, const TracePipeline& pipeline,
                const SceneBuffersOf<Real>& scene, vk::DeviceSize tilePixels)
        : spheres(uploadBuffer(context, scene.spheres)),
          materials(uploadBuffer(context, scene.materials)),
          lights(uploadBuffer(context, scene.lights)),
          pixels(context, tilePixels * 4, MemoryUse::readback),
          pixelList(context, tilePixels * 4, MemoryUse::upload),
          pool(createPool(context)),
          set(allocateSet(context, pool, pipeline)) {
        const std::array buffers{std::pair{RT_BINDING_SPHERES, &spheres},
                                 std::pair{RT_BINDING_MATERIALS, &materials},
                                 std::pair{RT_BINDING_LIGHTS, &lights},
                                 std::pair{RT_BINDING_PIXELS, &pixels},
                                 std::pair{RT_BINDING_PIXEL_LIST, &pixelList}};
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

    Buffer spheres, materials, lights, pixels, pixelList;
    vk::raii::DescriptorPool pool;
    vk::raii::DescriptorSet set;
};

Rgb8 rgbOf(std::uint32_t pixel) {
    return {std::uint8_t(pixel), std::uint8_t(pixel >> 8), std::uint8_t(pixel >> 16)};
}

unsigned flagsOf(std::uint32_t pixel) { return pixel >> 24; }

std::uint32_t packPosition(int x, int y) { return std::uint32_t(x) | (std::uint32_t(y) << 16); }

class GpuBackend final : public Backend {
public:
    explicit GpuBackend(std::shared_ptr<Context> context)
        : sharedContext_(std::move(context)),
          context_(*sharedContext_),
          commandPool_(context_.device,
                       vk::CommandPoolCreateInfo{.queueFamilyIndex = context_.queueFamily}),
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
        const Timer timer;
        Image image(scene.width, scene.height);
        PixelCounts counts;
        report_ = &report;
        switch (settings.method) {
        case Method::seed: renderTiles(Kernel::seed, prepareSeed(scene), image, counts); break;
        case Method::robust:
            renderTiles(Kernel::robust, prepareReference<float>(scene), image, counts);
            break;
        case Method::float64:
            requireFloat64();
            renderTiles(Kernel::float64, prepareReference<double>(scene), image, counts);
            break;
        case Method::automatic: renderAutomatic(scene, image, counts); break;
        }
        report.renderMs = timer.milliseconds() - report.pipelineMs - report.readbackMs;
        describeCounts(settings.method, counts, image, report);
        context_.checkValidation();
        return image;
    }

    std::string name() const override { return "gpu"; }
    std::string deviceName() const override { return context_.info.name; }
    std::string driverName() const override { return context_.info.driver; }

private:
    void requireFloat64() const {
        if (!context_.info.float64)
            throw InputError("--method double needs shaderFloat64, which " + context_.info.name +
                             " does not have (--method auto or --backend cpu work without it)");
    }

    const TracePipeline& pipelineFor(Kernel kernel) {
        auto found = pipelines_.find(kernel);
        if (found == pipelines_.end()) {
            const Timer timer;
            found = pipelines_.try_emplace(kernel, context_, kernelSpirv(kernel)).first;
            report_->pipelineMs += timer.milliseconds();
        }
        return found->second;
    }

    template <class Real>
    static gpu::PushConstants pushConstants(const SceneBuffersOf<Real>& buffers, const Tile& tile) {
        return {
            .imageWidth = std::uint32_t(buffers.width),
            .imageHeight = std::uint32_t(buffers.height),
            .tileOriginX = std::uint32_t(tile.x),
            .tileOriginY = std::uint32_t(tile.y),
            .tileWidth = std::uint32_t(tile.width),
            .tileHeight = std::uint32_t(tile.height),
            .sphereCount = std::uint32_t(buffers.spheres.size()),
            .lightCount = std::uint32_t(buffers.lights.size()),
            .remainingBound = buffers.remainingBound,
            .maxBounces = buffers.maxBounces,
        };
    }

    // Traces the whole image tile by tile. Pixels the kernel flags as uncertain are counted,
    // and listed when `uncertain` is given.
    template <class Real>
    void renderTiles(Kernel kernel, const SceneBuffersOf<Real>& buffers, Image& image,
                     PixelCounts& counts, std::vector<std::uint32_t>* uncertain = nullptr) {
        const TracePipeline& pipeline = pipelineFor(kernel);
        const int tileWidth = std::min(image.width, maxTileWidth);
        const int tileHeight = std::min(image.height, maxTilePixels / tileWidth);
        DeviceScene deviceScene(context_, pipeline, buffers,
                                vk::DeviceSize(tileWidth) * vk::DeviceSize(tileHeight));
        for (const Tile& tile : planTiles(image.width, image.height, tileWidth, tileHeight)) {
            dispatch(pipeline, deviceScene, pushConstants(buffers, tile));
            const Timer readTimer;
            const auto* pixels = static_cast<const std::uint32_t*>(deviceScene.pixels.read());
            for (int y = 0; y < tile.height; ++y)
                for (int x = 0; x < tile.width; ++x) {
                    const std::uint32_t pixel = pixels[std::size_t(y) * std::size_t(tile.width) + x];
                    image.at(tile.x + x, tile.y + y) = rgbOf(pixel);
                    counts.add(flagsOf(pixel));
                    if (uncertain && (flagsOf(pixel) & RT_FLAG_UNCERTAIN))
                        uncertain->push_back(packPosition(tile.x + x, tile.y + y));
                }
            report_->readbackMs += readTimer.milliseconds();
        }
    }

    // Traces the listed pixels again with a list kernel, in chunks of at most a tile.
    template <class Real>
    void renderList(Kernel kernel, const SceneBuffersOf<Real>& buffers,
                    const std::vector<std::uint32_t>& list, Image& image, PixelCounts& counts) {
        if (list.empty()) return;
        const TracePipeline& pipeline = pipelineFor(kernel);
        const std::size_t chunk = std::min<std::size_t>(list.size(), maxTilePixels);
        const int width = int(std::min<std::size_t>(chunk, maxTileWidth));
        const int height = int((chunk + std::size_t(width) - 1) / std::size_t(width));
        DeviceScene deviceScene(context_, pipeline, buffers,
                                vk::DeviceSize(width) * vk::DeviceSize(height));
        std::vector<std::uint32_t> entries(std::size_t(width) * std::size_t(height));
        for (std::size_t start = 0; start < list.size(); start += entries.size()) {
            const std::size_t count = std::min(entries.size(), list.size() - start);
            std::fill(std::copy_n(list.begin() + std::ptrdiff_t(start), count, entries.begin()),
                      entries.end(), RT_NO_PIXEL);
            deviceScene.pixelList.upload(std::span<const std::uint32_t>(entries));
            dispatch(pipeline, deviceScene, pushConstants(buffers, Tile{0, 0, width, height}));
            const Timer readTimer;
            const auto* pixels = static_cast<const std::uint32_t*>(deviceScene.pixels.read());
            for (std::size_t i = 0; i < count; ++i) {
                image.at(int(entries[i] & 0xFFFF), int(entries[i] >> 16)) = rgbOf(pixels[i]);
                counts.addRetraced(flagsOf(pixels[i]));
            }
            report_->readbackMs += readTimer.milliseconds();
        }
    }

    // Float everywhere, then double for the pixels float flagged: on the device when it has
    // shaderFloat64, else on the host with the CPU backend's double twin.
    void renderAutomatic(const Scene& scene, Image& image, PixelCounts& counts) {
        std::vector<std::uint32_t> uncertain;
        PixelCounts floatCounts;
        renderTiles(Kernel::robust, prepareReference<float>(scene), image, floatCounts, &uncertain);
        counts.capped += floatCounts.capped;  // flagged pixels' caps come from their double trace
        const SceneBuffers64 buffers64 = prepareReference<double>(scene);
        if (context_.info.float64) {
            renderList(Kernel::float64List, buffers64, uncertain, image, counts);
            return;
        }
        report_->notes.push_back("auto: " + context_.info.name +
                                 " has no shaderFloat64; the double pixels are traced on the CPU");
        for (const std::uint32_t position : uncertain) {
            const int x = int(position & 0xFFFF), y = int(position >> 16);
            unsigned flags = 0;
            image.at(x, y) = cpu::toRgb8(cpu::Reference<double>::traceReference(
                buffers64, glm::vec2(float(x), float(y)), flags));
            counts.addRetraced(flags);
        }
    }

    void dispatch(const TracePipeline& pipeline, const DeviceScene& deviceScene,
                  const gpu::PushConstants& push) {
        commandPool_.reset();  // its one command buffer with it (best practices: not one by one)
        commandBuffer_.begin({.flags = vk::CommandBufferUsageFlagBits::eOneTimeSubmit});
        commandBuffer_.bindPipeline(vk::PipelineBindPoint::eCompute, *pipeline.pipeline);
        commandBuffer_.bindDescriptorSets(vk::PipelineBindPoint::eCompute, *pipeline.layout, 0,
                                          *deviceScene.set, {});
        commandBuffer_.pushConstants<gpu::PushConstants>(
            *pipeline.layout, vk::ShaderStageFlagBits::eCompute, 0, push);
        commandBuffer_.dispatch(
            (push.tileWidth + RT_WORKGROUP_SIZE_X - 1) / RT_WORKGROUP_SIZE_X,
            (push.tileHeight + RT_WORKGROUP_SIZE_Y - 1) / RT_WORKGROUP_SIZE_Y, 1);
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

    std::shared_ptr<Context> sharedContext_;  // first: it outlives everything made from it
    Context& context_;
    vk::raii::CommandPool commandPool_;
    vk::raii::CommandBuffer commandBuffer_;
    vk::raii::Fence fence_;
    std::map<Kernel, TracePipeline> pipelines_;
    RenderReport* report_ = nullptr;  // the render in progress
};

}  // namespace

vulkan::ValidationLevel validationLevel(const BackendOptions& options) {
    if (options.thoroughValidation) return ValidationLevel::thorough;
    return options.validation ? ValidationLevel::standard : ValidationLevel::off;
}

std::unique_ptr<Backend> makeGpuBackend(const BackendOptions& options) {
    return makeGpuBackend(std::make_shared<Context>(
        ContextOptions{.device = options.device, .validation = validationLevel(options)}));
}

std::unique_ptr<Backend> makeGpuBackend(std::shared_ptr<Context> context) {
    return std::make_unique<GpuBackend>(std::move(context));
}

}  // namespace rt
