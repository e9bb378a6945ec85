#include "cpu/cpu_backend.h"

#include "cpu/pixel.h"
#include "cpu/seed.h"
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

class CpuBackend final : public Backend {
public:
    explicit CpuBackend(unsigned threads)
        : threads_(threads ? threads : std::max(1u, std::thread::hardware_concurrency())) {}

    Image render(const Scene& scene, const RenderSettings& settings,
                 RenderReport& report) override {
        const Timer timer;
        Image image(scene.width, scene.height);
        switch (settings.method) {
        case Method::seed: {
            const SceneBuffers buffers = prepareSeed(scene);
            renderRows(image, threads_, [&](int x, int y) {
                return cpu::toRgb8(cpu::traceSeed(buffers, glm::vec2(float(x), float(y))));
            });
            break;
        }
        }
        report.renderMs = timer.milliseconds();
        return image;
    }

    std::string name() const override { return "cpu"; }
    std::string deviceName() const override {
        return "CPU, " + std::to_string(threads_) + " thread" + (threads_ == 1 ? "" : "s");
    }
    std::string driverName() const override { return "host/cpu (C++20, GLM)"; }

private:
    unsigned threads_;
};

}  // namespace

std::unique_ptr<Backend> makeCpuBackend(unsigned threads) {
    return std::make_unique<CpuBackend>(threads);
}

}  // namespace rt
