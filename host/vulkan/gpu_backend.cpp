#include "vulkan/gpu_backend.h"

#include "cpu/parallel_for.h"
#include "cpu/trace_pixel.h"
#include "base/errors.h"
#include "layout.h"
#include "render/method_report.h"
#include "scene/acceleration.h"
#include "scene/prepare.h"
#include "render/tiles.h"
#include "base/timer.h"
#include "vulkan/device_scene.h"
#include "vulkan/dispatch_batch.h"
#include "vulkan/pipeline_cache.h"
#include "vulkan/shaders.h"
#include "vulkan/trace_pipeline.h"

#include <algorithm>
#include <map>
#include <thread>

namespace rt {

namespace {

using namespace rt::vulkan;
using cpu::PixelResult;

// At most 4 Mi pixels (16 MiB of RGBA8) a dispatch: well inside every device's storage
// buffer range and short enough for a display driver's watchdog.
constexpr int maxTileWidth = 4096;
constexpr int defaultMaxTilePixels = 1 << 22;
// A dispatch that keeps running sums (48 bytes an item, 96 in double) draws at most 1 Mi
// items: 96 MiB, inside lavapipe's 128 MiB storage buffer range.
constexpr int maxSumItems = 1 << 20;

constexpr std::string_view noTimestamps = "the device has no timestamps: trace time is wall-clock";

// lavapipe ends a subgroup's loops, without a word, once they have run 65535 iterations in all.
constexpr std::uint32_t lavapipeLoopLimit = 65535;
bool endsLoopsEarly(const Context& context) { return context.info.name.starts_with("llvmpipe"); }

// shaders/loop_budget.glsl: on lavapipe each invocation gets its share of the loop limit, less
// a margin for the loops it still enters after running out (one check each, at most 16 loop
// sites); elsewhere there is no such limit.
std::uint32_t loopBudgetOf(const Context& context) {
    if (!endsLoopsEarly(context)) return 0xFFFFFFFFu;
    const auto chain = context.physicalDevice.getProperties2<vk::PhysicalDeviceProperties2,
                                                             vk::PhysicalDeviceSubgroupProperties>();
    const std::uint32_t lanes = std::max(1u, chain.get<vk::PhysicalDeviceSubgroupProperties>().subgroupSize);
    return (lavapipeLoopLimit - 16 * lanes) / lanes;
}

template <class Real>
SceneCounts countsOf(const SceneBuffersOf<Real>& buffers) {
    return {std::uint32_t(buffers.spheres.size()), std::uint32_t(buffers.lights.size()),
            std::uint32_t(buffers.nodes.size())};
}

Rgb8 rgbOf(std::uint32_t pixel) {
    return {std::uint8_t(pixel), std::uint8_t(pixel >> 8), std::uint8_t(pixel >> 16)};
}

std::uint8_t flagsOf(std::uint32_t pixel) { return std::uint8_t(pixel >> 24); }

std::uint32_t packPosition(unsigned x, unsigned y) { return x | (y << 16); }

glm::uvec2 unpackPosition(std::uint32_t position) { return {position & 0xFFFFu, position >> 16}; }

std::size_t samplesIn(const SampleLevels& levels) {
    std::size_t samples = 0;
    for (const auto& level : levels) samples += level.size();
    return samples;
}

// Pixels a pass leaves for another: those float flagged as uncertain, and those the kernel
// could not finish within the device's loop limit (shaders/loop_budget.glsl).
struct Leftovers {
    std::vector<std::uint32_t> uncertain, unfinished;
};

class GpuBackend final : public Backend {
public:
    GpuBackend(std::shared_ptr<Context> context, int maxTilePixels)
        : sharedContext_(std::move(context)),
          context_(*sharedContext_),
          maxTilePixels_(maxTilePixels > 0 ? maxTilePixels : defaultMaxTilePixels),
          batch_(context_, std::size_t(maxTilePixels_)),
          pipelineCache_(context_),
          loopBudget_(loopBudgetOf(context_)) {
        context_.checkValidation();
    }

    Image render(const Scene& scene, const RenderSettings& settings,
                 RenderReport& report) override {
        const Timer timer;
        rows_ = resolveRows(settings.rows, scene.height);
        Image image(scene.width, rows_.count);
        std::vector<std::uint8_t> flags(image.pixels.size(), 0);
        report_ = &report;
        scene_ = &scene;
        sampling_ = settings.sampling;
        accel_ = settings.accel;
        const float threshold = sampling_.threshold;
        if (!batch_.hasTimestamps()) report.notes.emplace_back(noTimestamps);
        if (std::exchange(firstRender_, false)) report.notes.push_back(pipelineCache_.note());
        switch (settings.method) {
        case Method::seed: {
            const SceneBuffers buffers = prepared(prepareSeed(scene, settings.accel));
            renderSampled(Kernel::seed, buffers, image, flags,
                          [&](glm::uvec2 pixel, const SampleLevels& levels) {
                              return cpu::seedPixel(buffers, pixel, levels, threshold);
                          });
            break;
        }
        case Method::robust: {
            const SceneBuffers buffers = prepared(prepareReference<float>(scene, settings.accel));
            renderSampled(Kernel::robust, buffers, image, flags,
                          [&](glm::uvec2 pixel, const SampleLevels& levels) {
                              return cpu::referencePixel(buffers, pixel, levels, threshold);
                          });
            break;
        }
        case Method::float64: {
            requireFloat64();
            const SceneBuffers64 buffers = prepared(prepareReference<double>(scene, settings.accel));
            renderSampled(Kernel::float64, buffers, image, flags,
                          [&](glm::uvec2 pixel, const SampleLevels& levels) {
                              return cpu::referencePixel(buffers, pixel, levels, threshold);
                          });
            break;
        }
        case Method::automatic: renderAutomatic(scene, image, flags); break;
        }
        report.renderMs = timer.milliseconds() - report.pipelineMs - report.readbackMs;
        tallyPixels(settings.method, flags, image.width, rows_, report);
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
        // A loop over the spheres (no BVH), the lights or the nodes of one walk must stay below
        // lavapipe's limit even with the whole budget.
        const std::size_t longest = std::max({buffers.nodes.empty() ? buffers.spheres.size() : 0,
                                              buffers.lights.size(), buffers.nodes.size()});
        if (endsLoopsEarly(context_) && longest > lavapipeLoopLimit)
            throw InputError(scene_->source + ": a loop of " + std::to_string(longest) +
                             " iterations would be cut short on lavapipe, which stops loops at "
                             "65535 (--backend cpu has no such limit)");
        if (describe) report_->notes.push_back(describeAcceleration(buffers, accel_));
        return buffers;
    }

    template <class Real>
    gpu::PushConstants pushConstants(const SceneBuffersOf<Real>& buffers, const Tile& tile,
                                     const SampleCell& cell, std::uint32_t sampleFlags) const {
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
            .sampleX = cell.i,
            .sampleY = cell.j,
            .gridSize = cell.n,
            .sampleFlags = sampleFlags,
            .threshold = sampling_.threshold,
        };
    }

    // The most items one dispatch draws: fewer where each keeps a running sum.
    int maxItems(bool sums) const { return sums ? std::min(maxTilePixels_, maxSumItems) : maxTilePixels_; }

    // Where pixel `at` of the whole image lies in the image of the rows being rendered.
    std::size_t indexOf(glm::uvec2 at, const Image& image) const {
        return std::size_t(at.y - unsigned(rows_.first)) * std::size_t(image.width) + at.x;
    }

    // Sorts one traced pixel: into the image and its flags, or into the leftovers.
    // `tracedInDouble`: auto's second pass, whose pixels are uncertain by definition.
    void take(std::uint32_t pixel, glm::uvec2 at, Image& image, std::vector<std::uint8_t>& flags,
              Leftovers& left, bool tracedInDouble) const {
        std::uint8_t f = flagsOf(pixel);
        if (f & RT_FLAG_LOOP_LIMIT) {
            left.unfinished.push_back(packPosition(at.x, at.y));
            return;
        }
        image.pixels[indexOf(at, image)] = rgbOf(pixel);
        if (tracedInDouble)
            f |= RT_FLAG_UNCERTAIN | flagTracedInDouble;
        else if (f & RT_FLAG_UNCERTAIN)
            left.uncertain.push_back(packPosition(at.x, at.y));
        flags[indexOf(at, image)] = f;
    }

    // One method's sampling: the first pass over every pixel, then adaptive sampling's refine
    // pass over the pixels whose neighbours differ; after each, finish(leftovers, levels) deals
    // with the pixels the pass left.
    template <class Real, class Finish>
    void renderPasses(Kernel kernel, const SceneBuffersOf<Real>& buffers, Image& image,
                      std::vector<std::uint8_t>& flags, const Finish& finish) {
        Leftovers left;
        renderTiles(kernel, buffers, firstPass(sampling_), image, flags, left);
        finish(left, firstPass(sampling_));
        if (!sampling_.adaptive) return;
        left = {};
        renderList(kernel, buffers, refineList(image), adaptiveLevels(), image, flags, left, false);
        finish(left, adaptiveLevels());
    }

    // A method traced whole by one kernel: the CPU twin finishes the pixels the device could not.
    template <class Real, class CpuTwin>
    void renderSampled(Kernel kernel, const SceneBuffersOf<Real>& buffers, Image& image,
                       std::vector<std::uint8_t>& flags, const CpuTwin& cpuTwin) {
        renderPasses(kernel, buffers, image, flags, [&](const Leftovers& left, const SampleLevels& levels) {
            finishOnCpu(left.unfinished, levels, image, flags, cpuTwin, loopLimit());
        });
    }

    // Adaptive sampling's choice, made on the host from the whole one-ray image, so that a
    // tile's edge pixels see their neighbours in the next tile.
    std::vector<std::uint32_t> refineList(const Image& image) {
        const Timer timer;
        std::vector<std::uint32_t> list;
        for (const glm::uvec2 p : pixelsToRefine(image, sampling_.threshold))
            list.push_back(packPosition(p.x, p.y + unsigned(rows_.first)));
        report_->refinedPixels += list.size();
        report_->traceMs += timer.milliseconds();  // the host's share of the work
        return list;
    }

    // Traces the whole image tile by tile, one dispatch a sample of the (one) level.
    template <class Real>
    void renderTiles(Kernel kernel, const SceneBuffersOf<Real>& buffers, const SampleLevels& levels,
                     Image& image, std::vector<std::uint8_t>& flags, Leftovers& left) {
        const TracePipeline& pipeline = pipelineFor(kernel, countsOf(buffers));
        const std::vector<SampleCell>& cells = levels.front();
        const int items = maxItems(cells.size() > 1);
        const int tileWidth = std::min({image.width, maxTileWidth, items});
        const int tileHeight = std::min(image.height, items / tileWidth);
        DeviceScene deviceScene(context_, pipeline, buffers,
                                std::size_t(tileWidth) * std::size_t(tileHeight), cells.size() > 1, false);
        for (Tile tile : planTiles(image.width, image.height, tileWidth, tileHeight)) {
            tile.y += rows_.first;  // the kernel draws pixels of the whole image
            for (std::size_t k = 0; k < cells.size(); ++k) {
                const std::uint32_t sampleFlags = (k == 0 ? RT_SAMPLE_FIRST : 0u) |
                                                  (k + 1 == cells.size() ? RT_SAMPLE_LAST : 0u);
                batch_.add(pipeline, deviceScene, pushConstants(buffers, tile, cells[k], sampleFlags), *report_);
            }
            batch_.submit(deviceScene, *report_);
            const Timer readTimer;
            const auto* pixels = static_cast<const std::uint32_t*>(deviceScene.pixels.read());
            for (int y = 0; y < tile.height; ++y)
                for (int x = 0; x < tile.width; ++x)
                    take(pixels[std::size_t(y) * std::size_t(tile.width) + std::size_t(x)],
                         glm::uvec2(tile.x + x, tile.y + y), image, flags, left, false);
            report_->readbackMs += readTimer.milliseconds();
        }
    }

    // Traces the listed pixels again, level by level as host/render/supersampling.h orders their
    // samples, in chunks of at most a tile's items. `tracedInDouble`: auto's second pass.
    template <class Real>
    void renderList(Kernel kernel, const SceneBuffersOf<Real>& buffers,
                    const std::vector<std::uint32_t>& list, const SampleLevels& levels,
                    Image& image, std::vector<std::uint8_t>& flags, Leftovers& left,
                    bool tracedInDouble) {
        if (list.empty()) return;
        const TracePipeline& pipeline = pipelineFor(kernel, countsOf(buffers));
        const bool sums = samplesIn(levels) > 1;
        const std::size_t chunk = std::min<std::size_t>(list.size(), std::size_t(maxItems(sums)));
        const int width = int(std::min<std::size_t>(chunk, maxTileWidth));
        const int height = int((chunk + std::size_t(width) - 1) / std::size_t(width));
        const Tile rows{0, 0, width, height};
        DeviceScene deviceScene(context_, pipeline, buffers,
                                std::size_t(width) * std::size_t(height), sums, true);
        std::vector<std::uint32_t> entries(std::size_t(width) * std::size_t(height));
        for (std::size_t start = 0; start < list.size(); start += entries.size()) {
            const std::size_t count = std::min(entries.size(), list.size() - start);
            std::fill(std::copy_n(list.begin() + std::ptrdiff_t(start), count, entries.begin()),
                      entries.end(), RT_NO_PIXEL);
            deviceScene.pixelList.upload(std::span<const std::uint32_t>(entries));
            for (std::size_t level = 0; level < levels.size(); ++level)
                for (std::size_t k = 0; k < levels[level].size(); ++k) {
                    // One level: its last sample writes the pixel. Several: the last only where
                    // the samples so far disagree, then a pass writes every pixel's average.
                    const bool first = level == 0 && k == 0;
                    const bool last = levels.size() == 1 && k + 1 == levels[level].size();
                    const bool unsettled = levels.size() > 1 && level + 1 == levels.size();
                    const std::uint32_t sampleFlags = RT_SAMPLE_LIST | (first ? RT_SAMPLE_FIRST : 0u) |
                                                      (last ? RT_SAMPLE_LAST : 0u) |
                                                      (unsettled ? RT_SAMPLE_UNSETTLED : 0u);
                    batch_.add(pipeline, deviceScene,
                               pushConstants(buffers, rows, levels[level][k], sampleFlags), *report_);
                }
            if (levels.size() > 1)
                batch_.add(pipeline, deviceScene,
                           pushConstants(buffers, rows, {}, RT_SAMPLE_LIST | RT_SAMPLE_RESOLVE), *report_);
            batch_.submit(deviceScene, *report_);
            const Timer readTimer;
            const auto* pixels = static_cast<const std::uint32_t*>(deviceScene.pixels.read());
            for (std::size_t i = 0; i < count; ++i)
                take(pixels[i], unpackPosition(entries[i]), image, flags, left, tracedInDouble);
            report_->readbackMs += readTimer.milliseconds();
        }
    }

    // Pixels traced whole on the CPU with the same samples: the CPU twin of the kernel, the same
    // bytes without the device's loop limit, or auto's few double pixels. Their rays count too,
    // beside what the device spent on them before it gave up: both were traced.
    template <class CpuTwin>
    void finishOnCpu(const std::vector<std::uint32_t>& positions, const SampleLevels& levels,
                     Image& image, std::vector<std::uint8_t>& flags, const CpuTwin& cpuTwin,
                     const std::string& why) {
        if (positions.empty()) return;
        report_->pixelsOnCpu[why] += positions.size();
        const Timer timer;
        const unsigned threads = positions.size() > 1024 ? std::max(1u, std::thread::hardware_concurrency()) : 1u;
        report_->primaryRays += cpu::parallelFor(positions.size(), threads, [&](std::size_t i) {
            const glm::uvec2 at = unpackPosition(positions[i]);
            const PixelResult r = cpuTwin(at, levels);
            image.pixels[indexOf(at, image)] = r.rgb;
            flags[indexOf(at, image)] = r.flags;
            return std::uint64_t(r.rays);
        });
        report_->traceMs += timer.milliseconds();
    }

    std::string loopLimit() const { return context_.info.name + "'s loop limit"; }

    // Float everywhere, then double for the pixels any of whose samples float flagged: on the
    // device when it has shaderFloat64 and is not the CPU itself. On lavapipe the CPU twin traces
    // those few pixels in less time than compiling the double kernel takes (about 20 ms), with
    // the same bytes; on a device without shaderFloat64 it has to. Adaptive sampling refines the
    // result, again float first and double where flagged.
    void renderAutomatic(const Scene& scene, Image& image, std::vector<std::uint8_t>& flags) {
        const SceneBuffers buffers = prepared(prepareReference<float>(scene, accel_));
        const SceneBuffers64 buffers64 = prepared(prepareReference<double>(scene, accel_), false);
        renderPasses(Kernel::robust, buffers, image, flags, [&](const Leftovers& left, const SampleLevels& levels) {
            finishAutomatic(buffers, buffers64, left, levels, image, flags);
        });
    }

    void finishAutomatic(const SceneBuffers& buffers, const SceneBuffers64& buffers64,
                         const Leftovers& left, const SampleLevels& levels, Image& image,
                         std::vector<std::uint8_t>& flags) {
        const float threshold = sampling_.threshold;
        const auto inDouble = [&](glm::uvec2 pixel, const SampleLevels& l) {
            return cpu::doublePixel(buffers64, pixel, l, threshold);
        };
        if (!context_.info.float64) {
            finishOnCpu(left.uncertain, levels, image, flags, inDouble,
                        "auto: no shaderFloat64 on " + context_.info.name);
        } else if (context_.info.type == "Cpu") {
            finishOnCpu(left.uncertain, levels, image, flags, inDouble,
                        "auto: in double on the CPU " + context_.info.name + " runs on");
        } else {
            Leftovers again;
            renderList(Kernel::float64, buffers64, left.uncertain, levels, image, flags, again, true);
            finishOnCpu(again.unfinished, levels, image, flags, inDouble, loopLimit());
        }
        finishOnCpu(left.unfinished, levels, image, flags,
                    [&](glm::uvec2 pixel, const SampleLevels& l) {
                        return cpu::automaticPixel(buffers, buffers64, pixel, l, threshold);
                    },
                    loopLimit());
    }

    std::shared_ptr<Context> sharedContext_;  // first: it outlives everything made from it
    Context& context_;
    int maxTilePixels_;
    DispatchBatch batch_;
    PipelineCache pipelineCache_;
    std::map<std::pair<Kernel, SceneCounts>, TracePipeline> pipelines_;
    std::uint32_t loopBudget_;
    bool firstRender_ = true;
    RenderReport* report_ = nullptr;  // the render in progress
    const Scene* scene_ = nullptr;    // and its scene
    Sampling sampling_;               // and its sampling
    Rows rows_;                       // and the rows it draws
    Accel accel_ = Accel::automatic;  // and the acceleration asked for
};

}  // namespace

vulkan::ValidationLevel validationLevel(const BackendOptions& options) {
    if (options.thoroughValidation) return ValidationLevel::thorough;
    return options.validation ? ValidationLevel::standard : ValidationLevel::off;
}

std::unique_ptr<Backend> makeGpuBackend(const BackendOptions& options) {
    return makeGpuBackend(std::make_shared<Context>(ContextOptions{
                              .device = options.device, .validation = validationLevel(options)}),
                          options.maxTilePixels);
}

std::unique_ptr<Backend> makeGpuBackend(std::shared_ptr<Context> context, int maxTilePixels) {
    return std::make_unique<GpuBackend>(std::move(context), maxTilePixels);
}

}  // namespace rt
