#include "cpu/cpu_backend.h"

#include "cpu/pixel.h"
#include "cpu/reference.h"
#include "cpu/seed.h"
#include "method_report.h"
#include "scene/prepare.h"
#include "timer.h"

#include <atomic>
#include <thread>
#include <vector>

namespace rt {

namespace {

// Rows are handed out one at a time from a shared counter, so a thread that draws cheap
// background rows takes more of them.
template <class TracePixel>
void renderRows(Image& image, unsigned threads, const TracePixel& tracePixel) {
    std::atomic<int> nextRow{0};
    const auto worker = [&] {
        for (int y = nextRow++; y < image.height; y = nextRow++)
            for (int x = 0; x < image.width; ++x) image.at(x, y) = tracePixel(x, y);
    };
    std::vector<std::jthread> pool;
    for (unsigned i = 1; i < threads; ++i) pool.emplace_back(worker);
    worker();
}

glm::vec2 pixelCentre(int x, int y) { return {float(x), float(y)}; }

class CpuBackend final : public Backend {
public:
    explicit CpuBackend(unsigned threads)
        : threads_(threads ? threads : std::max(1u, std::thread::hardware_concurrency())) {}

    Image render(const Scene& scene, const RenderSettings& settings,
                 RenderReport& report) override {
        const Timer timer;
        Image image(scene.width, scene.height);
        PixelCounts counts;
        switch (settings.method) {
        case Method::seed: {
            const SceneBuffers buffers = prepareSeed(scene);
            renderRows(image, threads_, [&](int x, int y) {
                return cpu::toRgb8(cpu::traceSeed(buffers, pixelCentre(x, y)));
            });
            break;
        }
        case Method::robust: renderReference<float>(scene, image, counts); break;
        case Method::float64: renderReference<double>(scene, image, counts); break;
        case Method::automatic: renderAutomatic(scene, image, counts); break;
        }
        report.renderMs = timer.milliseconds();
        describeCounts(settings.method, counts, image, report);
        return image;
    }

    std::string name() const override { return "cpu"; }
    std::string deviceName() const override {
        return "CPU, " + std::to_string(threads_) + " thread" + (threads_ == 1 ? "" : "s");
    }
    std::string driverName() const override { return "host/cpu (C++20, GLM)"; }

private:
    template <class Real>
    void renderReference(const Scene& scene, Image& image, PixelCounts& counts) {
        const SceneBuffersOf<Real> buffers = prepareReference<Real>(scene);
        renderRows(image, threads_, [&](int x, int y) {
            unsigned flags = 0;
            const Rgb8 pixel = cpu::toRgb8(
                cpu::Reference<Real>::traceReference(buffers, pixelCentre(x, y), flags));
            counts.add(flags);
            return pixel;
        });
    }

    // Float first; the pixels it flags as uncertain again in double.
    void renderAutomatic(const Scene& scene, Image& image, PixelCounts& counts) {
        const SceneBuffers buffers = prepareReference<float>(scene);
        const SceneBuffers64 buffers64 = prepareReference<double>(scene);
        renderRows(image, threads_, [&](int x, int y) {
            unsigned flags = 0;
            const glm::vec2 position = pixelCentre(x, y);
            const Rgb8 pixel =
                cpu::toRgb8(cpu::Reference<float>::traceReference(buffers, position, flags));
            if (!(flags & RT_FLAG_UNCERTAIN)) {
                counts.add(flags);
                return pixel;
            }
            unsigned flags64 = 0;
            const Rgb8 exact =
                cpu::toRgb8(cpu::Reference<double>::traceReference(buffers64, position, flags64));
            counts.addRetraced(flags64);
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
