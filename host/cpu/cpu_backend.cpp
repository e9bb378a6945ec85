#include "cpu/cpu_backend.h"

#include "cpu/pixel.h"
#include "cpu/reference.h"
#include "cpu/sampling.h"
#include "cpu/seed.h"
#include "method_report.h"
#include "scene/prepare.h"
#include "timer.h"

#include <atomic>
#include <thread>
#include <vector>

namespace rt {

namespace {

// What one pixel came to: its bytes, its final flags, and the rays it took.
struct PixelResult {
    Rgb8 rgb;
    std::uint8_t flags = 0;
    unsigned rays = 0;
};

template <class Real>
PixelResult resultOf(const cpu::SampleSum<Real>& s) {
    return {s.average(), std::uint8_t(s.flags), s.samples};
}

// Items (rows, refined pixels) are handed out one at a time from a shared counter, so a
// thread that draws cheap background rows takes more of them. Returns the rays traced.
template <class Work>
std::uint64_t parallelFor(std::size_t items, unsigned threads, const Work& work) {
    std::atomic<std::size_t> next{0};
    std::vector<std::uint64_t> rays(threads, 0);
    const auto worker = [&](unsigned thread) {
        std::uint64_t own = 0;  // on the thread's stack: no cache line shared with another
        for (std::size_t item = next++; item < items; item = next++) own += work(item);
        rays[thread] = own;
    };
    {
        std::vector<std::jthread> pool;
        for (unsigned i = 1; i < threads; ++i) pool.emplace_back(worker, i);
        worker(0);
    }
    std::uint64_t total = 0;
    for (const std::uint64_t r : rays) total += r;
    return total;
}

class CpuBackend final : public Backend {
public:
    explicit CpuBackend(unsigned threads)
        : threads_(threads ? threads : std::max(1u, std::thread::hardware_concurrency())) {}

    Image render(const Scene& scene, const RenderSettings& settings,
                 RenderReport& report) override {
        const Timer timer;
        Image image(scene.width, scene.height);
        std::vector<std::uint8_t> flags(image.pixels.size(), 0);
        const float threshold = settings.sampling.threshold;
        switch (settings.method) {
        case Method::seed: {
            const SceneBuffers buffers = prepareSeed(scene);
            const auto trace = [&](glm::vec2 position, unsigned& f) {
                f = 0;
                return cpu::traceSeed(buffers, position);
            };
            renderSampled(settings.sampling, image, flags, report, [&](glm::uvec2 pixel, const SampleLevels& levels) {
                return resultOf(cpu::samplePixel<float>(trace, pixel, levels, threshold));
            });
            break;
        }
        case Method::robust: renderReference<float>(scene, settings.sampling, image, flags, report); break;
        case Method::float64: renderReference<double>(scene, settings.sampling, image, flags, report); break;
        case Method::automatic: renderAutomatic(scene, settings.sampling, image, flags, report); break;
        }
        report.renderMs = timer.milliseconds();
        report.traceMs = report.renderMs;
        PixelCounts counts;
        countPixels(flags, counts);
        describeCounts(settings.method, counts, image, report);
        return image;
    }

    std::string name() const override { return "cpu"; }
    std::string deviceName() const override {
        return "CPU, " + std::to_string(threads_) + " thread" + (threads_ == 1 ? "" : "s");
    }
    std::string driverName() const override { return "host/cpu (C++20, GLM)"; }

private:
    // The sampling of host/supersampling.h around one method's tracePixel(pixel, levels):
    // the first pass over every pixel, then adaptive sampling's refine pass.
    template <class TracePixel>
    void renderSampled(const Sampling& sampling, Image& image, std::vector<std::uint8_t>& flags,
                       RenderReport& report, const TracePixel& tracePixel) {
        const SampleLevels first = firstPass(sampling);
        report.primaryRays += parallelFor(std::size_t(image.height), threads_, [&](std::size_t row) {
            std::uint64_t rays = 0;
            for (int x = 0; x < image.width; ++x) {
                const PixelResult r = tracePixel(glm::uvec2(x, row), first);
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
        report.primaryRays += parallelFor(refine.size(), threads_, [&](std::size_t item) {
            const glm::uvec2 pixel = refine[item];
            const PixelResult r = tracePixel(pixel, adaptiveLevels());
            refined.at(int(pixel.x), int(pixel.y)) = r.rgb;
            flags[std::size_t(pixel.y) * std::size_t(image.width) + pixel.x] = r.flags;
            return std::uint64_t(r.rays);
        });
        image = std::move(refined);
    }

    template <class Real>
    void renderReference(const Scene& scene, const Sampling& sampling, Image& image,
                         std::vector<std::uint8_t>& flags, RenderReport& report) {
        const SceneBuffersOf<Real> buffers = prepareReference<Real>(scene);
        const auto trace = [&](glm::vec2 position, unsigned& f) {
            return cpu::Reference<Real>::traceReference(buffers, position, f);
        };
        renderSampled(sampling, image, flags, report, [&](glm::uvec2 pixel, const SampleLevels& levels) {
            return resultOf(cpu::samplePixel<Real>(trace, pixel, levels, sampling.threshold));
        });
    }

    // Float first; a pixel any of whose samples float flags as uncertain again in double.
    void renderAutomatic(const Scene& scene, const Sampling& sampling, Image& image,
                         std::vector<std::uint8_t>& flags, RenderReport& report) {
        const SceneBuffers buffers = prepareReference<float>(scene);
        const SceneBuffers64 buffers64 = prepareReference<double>(scene);
        const auto trace = [&](glm::vec2 position, unsigned& f) {
            return cpu::Reference<float>::traceReference(buffers, position, f);
        };
        const auto trace64 = [&](glm::vec2 position, unsigned& f) {
            return cpu::Reference<double>::traceReference(buffers64, position, f);
        };
        renderSampled(sampling, image, flags, report, [&](glm::uvec2 pixel, const SampleLevels& levels) {
            const cpu::SampleSum<float> s = cpu::samplePixel<float>(trace, pixel, levels, sampling.threshold);
            if (!(s.flags & RT_FLAG_UNCERTAIN)) return resultOf(s);
            PixelResult exact = resultOf(cpu::samplePixel<double>(trace64, pixel, levels, sampling.threshold));
            exact.flags |= RT_FLAG_UNCERTAIN | flagTracedInDouble;
            exact.rays += s.samples;
            return exact;
        });
    }

    unsigned threads_;
};

}  // namespace

std::unique_ptr<Backend> makeCpuBackend(unsigned threads) {
    return std::make_unique<CpuBackend>(threads);
}

}  // namespace rt
