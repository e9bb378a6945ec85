#include "vulkan/gpu_backend.h"

#include "base/timer.h"
#include "vulkan/gpu_device.h"
#include "vulkan/gpu_render_job.h"

namespace rt {

namespace {

using namespace rt::vulkan;

// At most 4 Mi pixels (16 MiB of RGBA8) a dispatch: well inside every device's storage
// buffer range and short enough for a display driver's watchdog.
constexpr int defaultMaxTilePixels = 1 << 22;

class GpuBackend final : public Backend {
public:
    GpuBackend(std::shared_ptr<Context> context, int maxTilePixels,
               std::optional<int> samplesPerInvocation)
        : device_(std::move(context), maxTilePixels > 0 ? maxTilePixels : defaultMaxTilePixels,
                  samplesPerInvocation) {
        device_.context.checkValidation();
    }

    std::string name() const override { return "gpu"; }
    std::string deviceName() const override { return device_.context.info.name; }
    std::string driverName() const override { return device_.context.info.driver; }
    const DeviceQuirks* quirks() const override { return &device_.quirks; }

protected:
    void renderRows(RenderJob& job) override {
        if (std::string quirks = device_.quirks.describe(); !quirks.empty())
            job.report.notes.push_back(std::move(quirks));
        renderOnGpu(device_, job);
        device_.context.checkValidation();
    }

private:
    GpuDevice device_;
};

}  // namespace

namespace vulkan {

GpuDevice::GpuDevice(std::shared_ptr<Context> shared, int maxTilePixels_,
                     std::optional<int> samplesPerInvocation_)
    : sharedContext(std::move(shared)),
      context(*sharedContext),
      quirks(probeQuirks(context)),
      maxTilePixels(maxTilePixels_),
      samplesPerInvocation(samplesPerInvocation_),
      batch(context, std::size_t(maxTilePixels)),
      pipelineCache(context) {}

const TracePipeline& GpuDevice::pipelineFor(Kernel which, std::span<const std::uint32_t> kernel,
                                            KernelConstants constants, RenderReport& report) {
    const auto key = std::pair{which, constants};
    auto found = pipelines_.find(key);
    if (found == pipelines_.end()) {
        const Timer timer;
        found = pipelines_.try_emplace(key, context, pipelineCache.handle(), kernel, constants).first;
        report.pipelineMs += timer.milliseconds();
    }
    return found->second;
}

}  // namespace vulkan

vulkan::ValidationLevel validationLevel(const BackendOptions& options) {
    if (options.thoroughValidation) return ValidationLevel::thorough;
    return options.validation ? ValidationLevel::standard : ValidationLevel::off;
}

std::unique_ptr<Backend> makeGpuBackend(const BackendOptions& options) {
    return makeGpuBackend(std::make_shared<Context>(ContextOptions{
                              .device = options.device, .validation = validationLevel(options)}),
                          options.maxTilePixels, options.samplesPerInvocation);
}

std::unique_ptr<Backend> makeGpuBackend(std::shared_ptr<Context> context, int maxTilePixels,
                                        std::optional<int> samplesPerInvocation) {
    return std::make_unique<GpuBackend>(std::move(context), maxTilePixels, samplesPerInvocation);
}

}  // namespace rt
