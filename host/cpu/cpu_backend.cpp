#include "cpu/cpu_backend.h"

#include "base/timer.h"
#include "cpu/parallel_for.h"
#include "render/plan_run.h"

#include <thread>
#include <vector>

namespace rt {

namespace {

using cpu::PixelRun;

// One render on the CPU: the sampling of host/render/supersampling.h around the plan's run
// function, the first pass over every row, then adaptive sampling's refine pass.
class CpuRenderJob {
public:
    CpuRenderJob(RenderJob& job, unsigned threads) : job_(job), threads_(threads) {}

    void run() {
        const Timer timer;
        withPlanRun(job_.prepared, job_.settings.sampling.threshold,
                    [&](const auto& traceRun) { renderSampled(traceRun); });
        job_.report.traceMs += timer.milliseconds();
    }

private:
    template <class TraceRun>
    void renderSampled(const TraceRun& traceRun) {
        Image& image = job_.image;
        const SampleLevels first = firstPass(job_.settings.sampling);
        const unsigned firstRow = unsigned(job_.rows.first);
        const unsigned width = unsigned(image.width);
        count(cpu::parallelFor(std::size_t(image.height), threads_, [&](std::size_t row) {
            return traceRun(PixelRun{.first = {0u, firstRow + unsigned(row)},
                                     .count = width,
                                     .rgb = &image.at(0, int(row)),
                                     .flags = &job_.flags[row * width]},
                            first);
        }));
        if (!job_.settings.sampling.adaptive) return;
        const std::vector<glm::uvec2> refine = pixelsToRefine(image, job_.settings.sampling.threshold);
        job_.report.refinedPixels += refine.size();
        Image refined = image;
        count(cpu::parallelFor(refine.size(), threads_, [&](std::size_t item) {
            const glm::uvec2 pixel = refine[item];  // in the band's rows
            return traceRun(PixelRun{.first = pixel + glm::uvec2(0, firstRow),
                                     .count = 1,
                                     .rgb = &refined.at(int(pixel.x), int(pixel.y)),
                                     .flags = &job_.flags[std::size_t(pixel.y) * width + pixel.x]},
                            adaptiveLevels());
        }));
        image = std::move(refined);
    }

    void count(const cpu::RaysTraced& rays) {
        job_.report.primaryRays += rays.primary;
        job_.report.raysTraced += rays.all;
    }

    RenderJob& job_;
    unsigned threads_;
};

class CpuBackend final : public Backend {
public:
    explicit CpuBackend(unsigned threads) : threads_(threadsOrEveryCore(threads)) {}

    std::string name() const override { return "cpu"; }
    std::string deviceName() const override {
        return "CPU, " + std::to_string(threads_) + " thread" + (threads_ == 1 ? "" : "s");
    }
    std::string driverName() const override { return "host/cpu (C++20, GLM)"; }

protected:
    void renderRows(RenderJob& job) override { CpuRenderJob(job, threads_).run(); }

private:
    unsigned threads_;
};

}  // namespace

unsigned threadsOrEveryCore(unsigned threads) {
    return threads ? threads : std::max(1u, std::thread::hardware_concurrency());
}

std::unique_ptr<Backend> makeCpuBackend(unsigned threads) {
    return std::make_unique<CpuBackend>(threads);
}

void renderRowsOnCpu(RenderJob& job, unsigned threads) {
    CpuRenderJob(job, threadsOrEveryCore(threads)).run();
}

}  // namespace rt
