#include "cpu/cpu_backend.h"

#include "cpu/parallel_for.h"
#include "cpu/trace_pixel.h"
#include "render/method_report.h"
#include "scene/acceleration.h"
#include "scene/prepare.h"
#include "base/timer.h"

#include <thread>
#include <vector>

namespace rt {

namespace {

using cpu::PixelResult;

class CpuBackend final : public Backend {
public:
    explicit CpuBackend(unsigned threads)
        : threads_(threads ? threads : std::max(1u, std::thread::hardware_concurrency())) {}

    Image render(const Scene& scene, const RenderSettings& settings,
                 RenderReport& report) override {
        const Timer timer;
        rows_ = resolveRows(settings.rows, scene.height);
        Image image(scene.width, rows_.count);
        std::vector<std::uint8_t> flags(image.pixels.size(), 0);
        const Sampling& sampling = settings.sampling;
        const float threshold = sampling.threshold;
        switch (settings.method) {
        case Method::seed: {
            const SceneBuffers buffers = prepared(prepareSeed(scene, settings.accel), settings.accel, report);
            renderSampled(sampling, image, flags, report, [&](glm::uvec2 pixel, const SampleLevels& levels) {
                return cpu::seedPixel(buffers, pixel, levels, threshold);
            });
            break;
        }
        case Method::robust: renderReference<float>(scene, settings, image, flags, report); break;
        case Method::float64: renderReference<double>(scene, settings, image, flags, report); break;
        case Method::automatic: {
            const SceneBuffers buffers = prepared(prepareReference<float>(scene, settings.accel), settings.accel, report);
            const SceneBuffers64 buffers64 = prepareReference<double>(scene, settings.accel);
            renderSampled(sampling, image, flags, report, [&](glm::uvec2 pixel, const SampleLevels& levels) {
                return cpu::automaticPixel(buffers, buffers64, pixel, levels, threshold);
            });
            break;
        }
        }
        report.renderMs = timer.milliseconds();
        report.traceMs = report.renderMs;
        tallyPixels(settings.method, flags, image.width, rows_, report);
        return image;
    }

    std::string name() const override { return "cpu"; }
    std::string deviceName() const override {
        return "CPU, " + std::to_string(threads_) + " thread" + (threads_ == 1 ? "" : "s");
    }
    std::string driverName() const override { return "host/cpu (C++20, GLM)"; }

private:
    // The sampling of host/render/supersampling.h around one method's tracePixel(pixel, levels):
    // the first pass over every pixel, then adaptive sampling's refine pass.
    template <class TracePixel>
    void renderSampled(const Sampling& sampling, Image& image, std::vector<std::uint8_t>& flags,
                       RenderReport& report, const TracePixel& tracePixel) {
        const SampleLevels first = firstPass(sampling);
        const unsigned firstRow = unsigned(rows_.first);
        report.primaryRays += cpu::parallelFor(std::size_t(image.height), threads_, [&](std::size_t row) {
            std::uint64_t rays = 0;
            for (int x = 0; x < image.width; ++x) {
                const PixelResult r = tracePixel(glm::uvec2(unsigned(x), firstRow + unsigned(row)), first);
                image.at(x, int(row)) = r.rgb;
                flags[row * std::size_t(image.width) + std::size_t(x)] = r.flags;
                rays += r.rays;
            }
            return rays;
        });
        if (!sampling.adaptive) return;
        const std::vector<glm::uvec2> refine = pixelsToRefine(image, sampling.threshold);
        report.refinedPixels += refine.size();
        Image refined = image;
        report.primaryRays += cpu::parallelFor(refine.size(), threads_, [&](std::size_t item) {
            const glm::uvec2 pixel = refine[item];  // in the band's rows
            const PixelResult r = tracePixel(pixel + glm::uvec2(0, firstRow), adaptiveLevels());
            refined.at(int(pixel.x), int(pixel.y)) = r.rgb;
            flags[std::size_t(pixel.y) * std::size_t(image.width) + pixel.x] = r.flags;
            return std::uint64_t(r.rays);
        });
        image = std::move(refined);
    }

    template <class Real>
    static SceneBuffersOf<Real> prepared(SceneBuffersOf<Real> buffers, Accel asked, RenderReport& report) {
        report.notes.push_back(describeAcceleration(buffers, asked));
        return buffers;
    }

    template <class Real>
    void renderReference(const Scene& scene, const RenderSettings& settings, Image& image,
                         std::vector<std::uint8_t>& flags, RenderReport& report) {
        const SceneBuffersOf<Real> buffers = prepared(prepareReference<Real>(scene, settings.accel), settings.accel, report);
        renderSampled(settings.sampling, image, flags, report, [&](glm::uvec2 pixel, const SampleLevels& levels) {
            return cpu::referencePixel(buffers, pixel, levels, settings.sampling.threshold);
        });
    }

    unsigned threads_;
    Rows rows_;  // of the render in progress
};

}  // namespace

std::unique_ptr<Backend> makeCpuBackend(unsigned threads) {
    return std::make_unique<CpuBackend>(threads);
}

}  // namespace rt
