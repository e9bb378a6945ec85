#include "renderer.h"

namespace rt::bench {

namespace {

class BackendRenderer final : public Renderer {
public:
    explicit BackendRenderer(std::unique_ptr<Backend> backend) : backend_(std::move(backend)) {}
    RenderRecord render(const Scene& scene, const RenderChoice& choice) override {
        RenderReport report;
        Image image = backend_->render(
            scene, {.method = choice.method, .accel = choice.accel, .sampling = choice.sampling}, report);
        return {.image = std::move(image),
                .traceMs = report.traceMs,
                .wallMs = report.renderMs + report.readbackMs,
                .pipelineMs = report.pipelineMs,
                .primaryRays = report.primaryRays,
                .refinedPixels = report.refinedPixels,
                .retracedPixels = report.tally.traced64,
                .raysTraced = report.raysTraced};
    }
    std::string deviceName() const override { return backend_->deviceName(); }
    std::string driverName() const override { return backend_->driverName(); }
    const vulkan::DeviceQuirks* quirks() const override { return backend_->quirks(); }

private:
    std::unique_ptr<Backend> backend_;
};

}  // namespace

std::unique_ptr<Renderer> backendRenderer(std::unique_ptr<Backend> backend) {
    return std::make_unique<BackendRenderer>(std::move(backend));
}

}  // namespace rt::bench
