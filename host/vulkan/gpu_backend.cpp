#include "vulkan/gpu_backend.h"

#include "cpu/trace_pixel.h"
#include "errors.h"
#include "layout.h"
#include "method_report.h"
#include "scene/acceleration.h"
#include "scene/prepare.h"
#include "tiles.h"
#include "timer.h"
#include "vulkan/buffer.h"
#include "vulkan/pipeline_cache.h"
#include "vulkan/shaders.h"
#include "vulkan/trace_pipeline.h"

#include <array>
#include <atomic>
#include <thread>
#include <map>

namespace rt {

namespace {

using namespace rt::vulkan;

// At most 4 Mi pixels (16 MiB of RGBA8) a dispatch: well inside every device's storage
// buffer range and short enough for a display driver's watchdog.
constexpr int maxTileWidth = 4096;
constexpr int maxTilePixels = 1 << 22;

// A scene buffer read through a texel view: RGBA32F texels for float data, RGBA32UI for the
// halves of doubles (shaders/scene_buffers.glsl reads them back into the layout.h structs).
struct TexelBuffer {
    template <class T>
    TexelBuffer(const Context& context, const std::vector<T>& data, vk::Format format)
        // A Vulkan buffer cannot be empty; a scene with no lights still binds one element.
        : buffer(context, sizeof(T) * std::max<std::size_t>(1, data.size()), MemoryUse::upload,
                 vk::BufferUsageFlagBits::eUniformTexelBuffer),
          view((buffer.upload(std::span<const T>(data)),
                vk::raii::BufferView(context.device, vk::BufferViewCreateInfo{
                                                         .buffer = buffer.handle(),
                                                         .format = format,
                                                         .range = VK_WHOLE_SIZE}))) {}

    Buffer buffer;
    vk::raii::BufferView view;
};

vk::raii::DescriptorPool createPool(const Context& context) {
    const std::array sizes{vk::DescriptorPoolSize{.type = vk::DescriptorType::eUniformTexelBuffer,
                                                  .descriptorCount = 4},
                           vk::DescriptorPoolSize{.type = vk::DescriptorType::eStorageBuffer,
                                                  .descriptorCount = 2}};
    return vk::raii::DescriptorPool(
        context.device, vk::DescriptorPoolCreateInfo{
                            // vk::raii frees its set, which the pool must allow.
                            .flags = vk::DescriptorPoolCreateFlagBits::eFreeDescriptorSet,
                            .maxSets = 1,
                            .poolSizeCount = std::uint32_t(sizes.size()),
                            .pPoolSizes = sizes.data(),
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

template <class Real>
constexpr vk::Format sceneFormat =
    std::is_same_v<Real, float> ? vk::Format::eR32G32B32A32Sfloat : vk::Format::eR32G32B32A32Uint;

// The scene's buffers on the device, the tile's pixels, the pixel list of list kernels, and
// the descriptor set that binds them at shaders/layout.h's binding numbers.
struct DeviceScene {
    template <class Real>
    DeviceScene(const Context& context, const TracePipeline& pipeline,
                const SceneBuffersOf<Real>& scene, vk::DeviceSize tilePixels)
        : spheres(context, scene.spheres, sceneFormat<Real>),
          materials(context, scene.materials, sceneFormat<Real>),
          lights(context, scene.lights, sceneFormat<Real>),
          nodes(context, scene.nodes, vk::Format::eR32G32B32A32Sfloat),
          pixels(context, tilePixels * 4, MemoryUse::readback),
          pixelList(context, tilePixels * 4, MemoryUse::upload),
          pool(createPool(context)),
          set(allocateSet(context, pool, pipeline)) {
        const std::array texels{std::pair{RT_BINDING_SPHERES, &spheres},
                                std::pair{RT_BINDING_MATERIALS, &materials},
                                std::pair{RT_BINDING_LIGHTS, &lights},
                                std::pair{RT_BINDING_NODES, &nodes}};
        const std::array storage{std::pair{RT_BINDING_PIXELS, &pixels},
                                 std::pair{RT_BINDING_PIXEL_LIST, &pixelList}};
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

    TexelBuffer spheres, materials, lights, nodes;
    Buffer pixels, pixelList;
    vk::raii::DescriptorPool pool;
    vk::raii::DescriptorSet set;
};

// shaders/loop_budget.glsl: on lavapipe a subgroup may run 65535 loop iterations in all, so
// each invocation gets its share, less a margin for the loops it still enters after running
// out (one check each, at most 16 loop sites); elsewhere there is no such limit.
std::uint32_t loopBudgetOf(const Context& context) {
    if (!context.info.name.starts_with("llvmpipe")) return 0xFFFFFFFFu;
    const auto chain = context.physicalDevice.getProperties2<vk::PhysicalDeviceProperties2,
                                                             vk::PhysicalDeviceSubgroupProperties>();
    const std::uint32_t lanes = std::max(1u, chain.get<vk::PhysicalDeviceSubgroupProperties>().subgroupSize);
    return (65535 - 16 * lanes) / lanes;
}

template <class Real>
SceneCounts countsOf(const SceneBuffersOf<Real>& buffers) {
    return {std::uint32_t(buffers.spheres.size()), std::uint32_t(buffers.lights.size()),
            std::uint32_t(buffers.nodes.size())};
}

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
          fence_(context_.device, vk::FenceCreateInfo{}),
          pipelineCache_(context_),
          loopBudget_(loopBudgetOf(context_)) {
        context_.checkValidation();
    }

    Image render(const Scene& scene, const RenderSettings& settings,
                 RenderReport& report) override {
        const Timer timer;
        Image image(scene.width, scene.height);
        PixelCounts counts;
        report_ = &report;
        scene_ = &scene;
        if (std::exchange(firstRender_, false)) report.notes.push_back(pipelineCache_.note());
        switch (settings.method) {
        case Method::seed: {
            const SceneBuffers buffers = prepared(prepareSeed(scene, settings.accel));
            finishOnCpu(renderTiles(Kernel::seed, buffers, image, counts).unfinished, image,
                        [&](glm::vec2 p) { return cpu::seedPixel(buffers, p); }, loopLimit());
            break;
        }
        case Method::robust: {
            const SceneBuffers buffers = prepared(prepareReference<float>(scene, settings.accel));
            finishOnCpu(renderTiles(Kernel::robust, buffers, image, counts).unfinished, image,
                        [&](glm::vec2 p) { return cpu::referencePixel(buffers, p, counts); },
                        loopLimit());
            break;
        }
        case Method::float64: {
            requireFloat64();
            const SceneBuffers64 buffers =
                prepared(prepareReference<double>(scene, settings.accel));
            finishOnCpu(renderTiles(Kernel::float64, buffers, image, counts).unfinished, image,
                        [&](glm::vec2 p) { return cpu::referencePixel(buffers, p, counts); },
                        loopLimit());
            break;
        }
        case Method::automatic: renderAutomatic(scene, settings.accel, image, counts); break;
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

    const TracePipeline& pipelineFor(Kernel kernel, SceneCounts counts) {
        const auto key = std::pair{kernel, counts};
        auto found = pipelines_.find(key);
        if (found == pipelines_.end()) {
            const Timer timer;
            found = pipelines_.try_emplace(key, context_, pipelineCache_.handle(),
                                           kernelSpirv(kernel), counts).first;
            report_->pipelineMs += timer.milliseconds();
        }
        return found->second;
    }

    // Refuses what this device cannot run whole, and says which acceleration the scene got
    // (once a render: auto prepares the scene twice).
    template <class Real>
    SceneBuffersOf<Real> prepared(SceneBuffersOf<Real> buffers, bool describe = true) {
        const std::uint64_t texelsPerSphere = sizeof(typename GpuTypes<Real>::Sphere) / 16;
        const std::uint64_t texels =
            std::max(buffers.spheres.size() * texelsPerSphere, buffers.nodes.size() * 2);
        if (texels > context_.limits.maxTexelBufferElements)
            throw InputError(scene_->source + ": " + std::to_string(buffers.spheres.size()) +
                             " spheres need " + std::to_string(texels) + " texels; " +
                             context_.info.name + " reads at most " +
                             std::to_string(context_.limits.maxTexelBufferElements) +
                             " from a buffer (--backend cpu has no such limit)");
        // lavapipe ends any loop after 65535 iterations without a word: a loop over the spheres
        // (no BVH), the lights or the nodes of one walk must stay below that.
        const std::size_t longest = std::max({buffers.nodes.empty() ? buffers.spheres.size() : 0,
                                              buffers.lights.size(), buffers.nodes.size()});
        if (context_.info.name.starts_with("llvmpipe") && longest > 65535)
            throw InputError(scene_->source + ": a loop of " + std::to_string(longest) +
                             " iterations would be cut short on lavapipe, which stops loops at "
                             "65535 (--backend cpu has no such limit)");
        if (describe) report_->notes.push_back(describeAcceleration(buffers));
        return buffers;
    }

    template <class Real>
    gpu::PushConstants pushConstants(const SceneBuffersOf<Real>& buffers, const Tile& tile) const {
        return {
            .imageWidth = std::uint32_t(buffers.width),
            .imageHeight = std::uint32_t(buffers.height),
            .tileOriginX = std::uint32_t(tile.x),
            .tileOriginY = std::uint32_t(tile.y),
            .tileWidth = std::uint32_t(tile.width),
            .tileHeight = std::uint32_t(tile.height),
            .sceneExtent = buffers.sceneExtent,
            .loopBudget = loopBudget_,
            .remainingBound = buffers.remainingBound,
            .maxBounces = buffers.maxBounces,
        };
    }

    // Pixels a pass leaves for another: those float flagged as uncertain, and those the kernel
    // could not finish within the device's loop limit (shaders/loop_budget.glsl).
    struct Leftovers {
        std::vector<std::uint32_t> uncertain, unfinished;
    };

    // Sorts one traced pixel: into the image and the counts, or into the leftovers.
    static void take(std::uint32_t pixel, int x, int y, Image& image, PixelCounts& counts,
                     Leftovers& left, bool retraced) {
        const unsigned flags = flagsOf(pixel);
        if (flags & RT_FLAG_LOOP_LIMIT) {
            left.unfinished.push_back(packPosition(x, y));
            return;
        }
        image.at(x, y) = rgbOf(pixel);
        if (retraced)
            counts.addRetraced(flags);
        else
            counts.add(flags);
        if (flags & RT_FLAG_UNCERTAIN) left.uncertain.push_back(packPosition(x, y));
    }

    // Traces the whole image tile by tile.
    template <class Real>
    Leftovers renderTiles(Kernel kernel, const SceneBuffersOf<Real>& buffers, Image& image,
                          PixelCounts& counts) {
        const TracePipeline& pipeline = pipelineFor(kernel, countsOf(buffers));
        const int tileWidth = std::min(image.width, maxTileWidth);
        const int tileHeight = std::min(image.height, maxTilePixels / tileWidth);
        DeviceScene deviceScene(context_, pipeline, buffers,
                                vk::DeviceSize(tileWidth) * vk::DeviceSize(tileHeight));
        Leftovers left;
        for (const Tile& tile : planTiles(image.width, image.height, tileWidth, tileHeight)) {
            dispatch(pipeline, deviceScene, pushConstants(buffers, tile));
            const Timer readTimer;
            const auto* pixels = static_cast<const std::uint32_t*>(deviceScene.pixels.read());
            for (int y = 0; y < tile.height; ++y)
                for (int x = 0; x < tile.width; ++x)
                    take(pixels[std::size_t(y) * std::size_t(tile.width) + std::size_t(x)],
                         tile.x + x, tile.y + y, image, counts, left, false);
            report_->readbackMs += readTimer.milliseconds();
        }
        return left;
    }

    // Traces the listed pixels again with a list kernel, in chunks of at most a tile.
    template <class Real>
    Leftovers renderList(Kernel kernel, const SceneBuffersOf<Real>& buffers,
                         const std::vector<std::uint32_t>& list, Image& image,
                         PixelCounts& counts) {
        Leftovers left;
        if (list.empty()) return left;
        const TracePipeline& pipeline = pipelineFor(kernel, countsOf(buffers));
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
            for (std::size_t i = 0; i < count; ++i)
                take(pixels[i], int(entries[i] & 0xFFFF), int(entries[i] >> 16), image, counts,
                     left, true);
            report_->readbackMs += readTimer.milliseconds();
        }
        return left;
    }

    // The pixels the device left unfinished, traced by the CPU twin of the same kernel: the
    // same bytes, without the device's limit.
    template <class TracePixel>
    void finishOnCpu(const std::vector<std::uint32_t>& positions, Image& image,
                     const TracePixel& tracePixel, const std::string& why) {
        if (positions.empty()) return;
        report_->notes.push_back(why + ": " + std::to_string(positions.size()) +
                                 " pixels traced on the CPU");
        std::atomic<std::size_t> next{0};
        const auto worker = [&] {
            for (std::size_t i = next++; i < positions.size(); i = next++) {
                const int x = int(positions[i] & 0xFFFF), y = int(positions[i] >> 16);
                image.at(x, y) = tracePixel(glm::vec2(float(x), float(y)));
            }
        };
        std::vector<std::jthread> pool;
        if (positions.size() > 1024)
            for (unsigned t = 1; t < std::thread::hardware_concurrency(); ++t) pool.emplace_back(worker);
        worker();
    }

    std::string loopLimit() const { return context_.info.name + "'s loop limit"; }

    // Float everywhere, then double for the pixels float flagged: on the device when it has
    // shaderFloat64 and is not the CPU itself. On lavapipe the CPU twin traces those few pixels
    // in less time than compiling the double kernel takes (about 20 ms), with the same bytes;
    // on a device without shaderFloat64 it has to.
    void renderAutomatic(const Scene& scene, Accel accel, Image& image, PixelCounts& counts) {
        const SceneBuffers buffers = prepared(prepareReference<float>(scene, accel));
        const SceneBuffers64 buffers64 = prepared(prepareReference<double>(scene, accel), false);
        PixelCounts floatCounts;
        const Leftovers left = renderTiles(Kernel::robust, buffers, image, floatCounts);
        counts.capped += floatCounts.capped;  // flagged pixels' caps come from their double trace
        const auto inDouble = [&](glm::vec2 p) {
            unsigned flags = 0;
            const Rgb8 pixel = cpu::toRgb8(cpu::Reference<double>::traceReference(buffers64, p, flags));
            counts.addRetraced(flags);
            return pixel;
        };
        if (!context_.info.float64)
            finishOnCpu(left.uncertain, image, inDouble, "auto: no shaderFloat64 on " + context_.info.name);
        else if (context_.info.type == "Cpu")
            finishOnCpu(left.uncertain, image, inDouble,
                        "auto: in double on the CPU " + context_.info.name + " runs on");
        else
            finishOnCpu(renderList(Kernel::float64List, buffers64, left.uncertain, image, counts)
                            .unfinished,
                        image, inDouble, loopLimit());
        finishOnCpu(left.unfinished, image,
                    [&](glm::vec2 p) { return cpu::automaticPixel(buffers, buffers64, p, counts); },
                    loopLimit());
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
    PipelineCache pipelineCache_;
    std::map<std::pair<Kernel, SceneCounts>, TracePipeline> pipelines_;
    std::uint32_t loopBudget_;
    bool firstRender_ = true;
    RenderReport* report_ = nullptr;  // the render in progress
    const Scene* scene_ = nullptr;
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
