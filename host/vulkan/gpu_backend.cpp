#include "vulkan/gpu_backend.h"

#include "cpu/pixel.h"
#include "cpu/reference.h"
#include "cpu/sampling.h"
#include "errors.h"
#include "layout.h"
#include "method_report.h"
#include "scene/prepare.h"
#include "tiles.h"
#include "timer.h"
#include "vulkan/device_scene.h"
#include "vulkan/dispatch_batch.h"
#include "vulkan/shaders.h"
#include "vulkan/trace_pipeline.h"

#include <algorithm>
#include <map>

namespace rt {

namespace {

using namespace rt::vulkan;

// At most 4 Mi pixels (16 MiB of RGBA8) a dispatch: well inside every device's storage
// buffer range and short enough for a display driver's watchdog.
constexpr int maxTileWidth = 4096;
constexpr int defaultMaxTilePixels = 1 << 22;
// A dispatch that keeps running sums (48 bytes an item, 96 in double) draws at most 1 Mi
// items: 96 MiB, inside lavapipe's 128 MiB storage buffer range.
constexpr int maxSumItems = 1 << 20;

constexpr std::string_view noTimestamps = "the device has no timestamps: trace time is wall-clock";

Rgb8 rgbOf(std::uint32_t pixel) {
    return {std::uint8_t(pixel), std::uint8_t(pixel >> 8), std::uint8_t(pixel >> 16)};
}

std::uint8_t flagsOf(std::uint32_t pixel) { return std::uint8_t(pixel >> 24); }

std::uint32_t packPosition(unsigned x, unsigned y) { return x | (y << 16); }

std::size_t samplesIn(const SampleLevels& levels) {
    std::size_t samples = 0;
    for (const auto& level : levels) samples += level.size();
    return samples;
}

class GpuBackend final : public Backend {
public:
    GpuBackend(std::shared_ptr<Context> context, int maxTilePixels)
        : sharedContext_(std::move(context)),
          context_(*sharedContext_),
          maxTilePixels_(maxTilePixels > 0 ? maxTilePixels : defaultMaxTilePixels),
          batch_(context_, std::size_t(maxTilePixels_)) {
        context_.checkValidation();
    }

    Image render(const Scene& scene, const RenderSettings& settings,
                 RenderReport& report) override {
        const Timer timer;
        Image image(scene.width, scene.height);
        std::vector<std::uint8_t> flags(image.pixels.size(), 0);
        report_ = &report;
        sampling_ = settings.sampling;
        if (!batch_.hasTimestamps()) report.notes.emplace_back(noTimestamps);
        switch (settings.method) {
        case Method::seed: renderSampled(Kernel::seed, prepareSeed(scene), image, flags); break;
        case Method::robust:
            renderSampled(Kernel::robust, prepareReference<float>(scene), image, flags);
            break;
        case Method::float64:
            requireFloat64();
            renderSampled(Kernel::float64, prepareReference<double>(scene), image, flags);
            break;
        case Method::automatic: renderAutomatic(scene, image, flags); break;
        }
        report.renderMs = timer.milliseconds() - report.pipelineMs - report.readbackMs;
        PixelCounts counts;
        countPixels(flags, counts);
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
    gpu::PushConstants pushConstants(const SceneBuffersOf<Real>& buffers, const Tile& tile,
                                     const SampleCell& cell, std::uint32_t sampleFlags) const {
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
            .sampleX = cell.i,
            .sampleY = cell.j,
            .gridSize = cell.n,
            .sampleFlags = sampleFlags,
            .threshold = sampling_.threshold,
        };
    }

    // The most items one dispatch draws: fewer where each keeps a running sum.
    int maxItems(bool sums) const { return sums ? std::min(maxTilePixels_, maxSumItems) : maxTilePixels_; }

    // One method's sampling: the first pass over every pixel, then adaptive sampling's
    // refine pass over the pixels whose neighbours differ.
    template <class Real>
    void renderSampled(Kernel kernel, const SceneBuffersOf<Real>& buffers, Image& image,
                       std::vector<std::uint8_t>& flags) {
        renderTiles(kernel, buffers, firstPass(sampling_), image, flags, nullptr);
        if (sampling_.adaptive)
            renderList(kernel, buffers, refineList(image), adaptiveLevels(), image, flags, nullptr, false);
    }

    // Adaptive sampling's choice, made on the host from the whole one-ray image, so that a
    // tile's edge pixels see their neighbours in the next tile.
    std::vector<std::uint32_t> refineList(const Image& image) {
        const Timer timer;
        std::vector<std::uint32_t> list;
        for (const glm::uvec2 p : pixelsToRefine(image, sampling_.threshold)) list.push_back(packPosition(p.x, p.y));
        report_->refinedPixels += list.size();
        report_->traceMs += timer.milliseconds();  // the host's share of the work
        return list;
    }

    // Traces the whole image tile by tile, one dispatch a sample of the (one) level. Pixels
    // the kernel flags as uncertain are listed when `uncertain` is given.
    template <class Real>
    void renderTiles(Kernel kernel, const SceneBuffersOf<Real>& buffers, const SampleLevels& levels,
                     Image& image, std::vector<std::uint8_t>& flags,
                     std::vector<std::uint32_t>* uncertain) {
        const TracePipeline& pipeline = pipelineFor(kernel);
        const std::vector<SampleCell>& cells = levels.front();
        const int items = maxItems(cells.size() > 1);
        const int tileWidth = std::min({image.width, maxTileWidth, items});
        const int tileHeight = std::min(image.height, items / tileWidth);
        DeviceScene deviceScene(context_, pipeline, buffers,
                                std::size_t(tileWidth) * std::size_t(tileHeight), cells.size() > 1, false);
        for (const Tile& tile : planTiles(image.width, image.height, tileWidth, tileHeight)) {
            for (std::size_t k = 0; k < cells.size(); ++k) {
                const std::uint32_t sampleFlags = (k == 0 ? RT_SAMPLE_FIRST : 0u) |
                                                  (k + 1 == cells.size() ? RT_SAMPLE_LAST : 0u);
                batch_.add(pipeline, deviceScene, pushConstants(buffers, tile, cells[k], sampleFlags), *report_);
            }
            batch_.submit(deviceScene, *report_);
            const Timer readTimer;
            const auto* pixels = static_cast<const std::uint32_t*>(deviceScene.pixels.read());
            for (int y = 0; y < tile.height; ++y)
                for (int x = 0; x < tile.width; ++x) {
                    const std::uint32_t pixel = pixels[std::size_t(y) * std::size_t(tile.width) + std::size_t(x)];
                    const int px = tile.x + x, py = tile.y + y;
                    image.at(px, py) = rgbOf(pixel);
                    flags[std::size_t(py) * std::size_t(image.width) + std::size_t(px)] = flagsOf(pixel);
                    if (uncertain && (flagsOf(pixel) & RT_FLAG_UNCERTAIN))
                        uncertain->push_back(packPosition(unsigned(px), unsigned(py)));
                }
            report_->readbackMs += readTimer.milliseconds();
        }
    }

    // Traces the listed pixels again, level by level as host/supersampling.h orders their
    // samples, in chunks of at most a tile's items. `tracedInDouble`: auto's second pass.
    template <class Real>
    void renderList(Kernel kernel, const SceneBuffersOf<Real>& buffers,
                    const std::vector<std::uint32_t>& list, const SampleLevels& levels,
                    Image& image, std::vector<std::uint8_t>& flags,
                    std::vector<std::uint32_t>* uncertain, bool tracedInDouble) {
        if (list.empty()) return;
        const TracePipeline& pipeline = pipelineFor(kernel);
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
            for (std::size_t i = 0; i < count; ++i) {
                const unsigned x = entries[i] & 0xFFFF, y = entries[i] >> 16;
                image.at(int(x), int(y)) = rgbOf(pixels[i]);
                std::uint8_t f = flagsOf(pixels[i]);
                if (tracedInDouble) f |= RT_FLAG_UNCERTAIN | flagTracedInDouble;
                flags[std::size_t(y) * std::size_t(image.width) + x] = f;
                if (uncertain && (f & RT_FLAG_UNCERTAIN)) uncertain->push_back(entries[i]);
            }
            report_->readbackMs += readTimer.milliseconds();
        }
    }

    // Float everywhere, then double for the pixels any of whose samples float flagged: on the
    // device when it has shaderFloat64, else on the host with the CPU backend's double twin.
    // Adaptive sampling refines the result, again float first and double where flagged.
    void renderAutomatic(const Scene& scene, Image& image, std::vector<std::uint8_t>& flags) {
        const SceneBuffers buffers = prepareReference<float>(scene);
        const SceneBuffers64 buffers64 = prepareReference<double>(scene);
        std::vector<std::uint32_t> uncertain;
        renderTiles(Kernel::robust, buffers, firstPass(sampling_), image, flags, &uncertain);
        traceInDouble(buffers64, uncertain, firstPass(sampling_), image, flags);
        if (!sampling_.adaptive) return;
        uncertain.clear();
        renderList(Kernel::robust, buffers, refineList(image), adaptiveLevels(), image, flags, &uncertain, false);
        traceInDouble(buffers64, uncertain, adaptiveLevels(), image, flags);
    }

    void traceInDouble(const SceneBuffers64& buffers64, const std::vector<std::uint32_t>& list,
                       const SampleLevels& levels, Image& image, std::vector<std::uint8_t>& flags) {
        if (context_.info.float64) {
            renderList(Kernel::float64, buffers64, list, levels, image, flags, nullptr, true);
            return;
        }
        if (list.empty()) return;
        const std::string note = "auto: " + context_.info.name +
                                 " has no shaderFloat64; the double pixels are traced on the CPU";
        if (std::ranges::find(report_->notes, note) == report_->notes.end()) report_->notes.push_back(note);
        const auto trace64 = [&](glm::vec2 position, unsigned& f) {
            return cpu::Reference<double>::traceReference(buffers64, position, f);
        };
        for (const std::uint32_t position : list) {
            const unsigned x = position & 0xFFFF, y = position >> 16;
            const cpu::SampleSum<double> s =
                cpu::samplePixel<double>(trace64, glm::uvec2(x, y), levels, sampling_.threshold);
            image.at(int(x), int(y)) = s.average();
            flags[std::size_t(y) * std::size_t(image.width) + x] =
                std::uint8_t(s.flags | RT_FLAG_UNCERTAIN | flagTracedInDouble);
            report_->primaryRays += s.samples;
        }
    }

    std::shared_ptr<Context> sharedContext_;  // first: it outlives everything made from it
    Context& context_;
    int maxTilePixels_;
    DispatchBatch batch_;
    std::map<Kernel, TracePipeline> pipelines_;
    RenderReport* report_ = nullptr;  // the render in progress
    Sampling sampling_;               // and its sampling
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
