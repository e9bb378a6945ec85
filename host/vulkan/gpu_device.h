// What the GPU backend keeps for as long as its device is open: the context, the quirks probed
// when it opened, the dispatch batch, the pipeline cache and pipelines, and the scene's texel
// buffers of the image being rendered (kept across its bands). Each render is a job of its own
// (host/vulkan/gpu_render_job.h) that borrows these.
#pragma once

#include "render/backend.h"
#include "render/prepared_scene.h"
#include "vulkan/context.h"
#include "vulkan/device_quirks.h"
#include "vulkan/device_scene.h"
#include "vulkan/dispatch_batch.h"
#include "vulkan/pipeline_cache.h"
#include "vulkan/trace_pipeline.h"

#include <array>
#include <map>
#include <memory>
#include <optional>

namespace rt::vulkan {

class GpuDevice {
public:
    GpuDevice(std::shared_ptr<Context> context, int maxTilePixels,
              std::optional<int> samplesPerInvocation);

    std::shared_ptr<Context> sharedContext;  // first: it outlives everything made from it
    Context& context;
    DeviceQuirks quirks;
    int maxTilePixels;
    // Forced (host/render/backend.h); unset, GpuRenderJob::sampleDispatch decides.
    std::optional<int> samplesPerInvocation;
    DispatchBatch batch;
    PipelineCache pipelineCache;

    // The pipeline of a variant's kernel for a scene's counts, compiled on first use (its time
    // goes to report.pipelineMs), in the build that samples as asked (host/render/variant.h's
    // SampleKernel). A scene without a tree (its lists come only with one) gets the build without
    // the walks, which compiles faster.
    template <class Row>
    const TracePipeline& pipelineFor(KernelConstants constants, SampleKernel sampling,
                                     RenderReport& report) {
        const KernelBuild build{.sampling = sampling,
                                .tree = constants.nodes != 0,
                                .primaryInDouble = constants.primaryInDouble};
        return pipelineFor({Row::variant, build}, Row::kernel(build), constants, report);
    }

    // A variant's buffers of `prepared` on the device: uploaded once for each prepared scene.
    template <class Row>
    const SceneTexels& texelsFor(const PreparedScene& prepared) {
        if (texelsOf_ != prepared.id) {
            for (auto& texels : texels_) texels.reset();
            texelsOf_ = prepared.id;
        }
        auto& slot = texels_[std::size_t(Row::variant)];
        const auto& buffers = prepared.buffers<Row::variant>();
        if (!slot) slot.emplace(context, buffers, cellsFit(buffers));
        return *slot;
    }

    // Whether the device reads a scene's primary and shadow rays' lists: where it has them and
    // one texel buffer holds them (a real GPU may read as few as 65 536 texels from one);
    // elsewhere those rays walk the tree, with the same bytes.
    template <class Real>
    bool cellsFit(const SceneBuffersOf<Real>& buffers) const {
        return !buffers.cells.empty() && buffers.cells.size() <= quirks.maxTexelBufferElements;
    }

    bool firstRender = true;  // the pipeline cache's note goes to the first render's report

private:
    using Kernel = std::pair<Variant, KernelBuild>;  // a variant's kernel, and which build
    const TracePipeline& pipelineFor(Kernel which, std::span<const std::uint32_t> kernel,
                                     KernelConstants constants, RenderReport& report);

    std::map<std::pair<Kernel, KernelConstants>, TracePipeline> pipelines_;
    std::uint64_t texelsOf_ = 0;  // the PreparedScene::id the texel buffers hold
    std::array<std::optional<SceneTexels>, variantCount> texels_;
};

}  // namespace rt::vulkan
