#include "cpu/cpu_backend.h"

#include "cpu/trace_pixel.h"
#include "method_report.h"
#include "scene/acceleration.h"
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
            const SceneBuffers buffers = prepareSeed(scene, settings.accel);
            report.notes.push_back(describeAcceleration(buffers));
            renderRows(image, threads_,
                       [&](int x, int y) { return cpu::seedPixel(buffers, pixelCentre(x, y)); });
            break;
        }
        case Method::robust:
            renderReference<float>(scene, settings.accel, image, counts, report);
            break;
        case Method::float64:
            renderReference<double>(scene, settings.accel, image, counts, report);
            break;
        case Method::automatic: renderAutomatic(scene, settings.accel, image, counts, report); break;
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
    void renderReference(const Scene& scene, Accel accel, Image& image, PixelCounts& counts,
                         RenderReport& report) {
        const SceneBuffersOf<Real> buffers = prepareReference<Real>(scene, accel);
        report.notes.push_back(describeAcceleration(buffers));
        renderRows(image, threads_, [&](int x, int y) {
            return cpu::referencePixel(buffers, pixelCentre(x, y), counts);
        });
    }

    // Float first; the pixels it flags as uncertain again in double.
    void renderAutomatic(const Scene& scene, Accel accel, Image& image, PixelCounts& counts,
                         RenderReport& report) {
        const SceneBuffers buffers = prepareReference<float>(scene, accel);
        const SceneBuffers64 buffers64 = prepareReference<double>(scene, accel);
        report.notes.push_back(describeAcceleration(buffers));
        renderRows(image, threads_, [&](int x, int y) {
            return cpu::automaticPixel(buffers, buffers64, pixelCentre(x, y), counts);
        });
    }

    unsigned threads_;
};

}  // namespace

std::unique_ptr<Backend> makeCpuBackend(unsigned threads) {
    return std::make_unique<CpuBackend>(threads);
}

}  // namespace rt
