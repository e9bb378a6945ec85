// Dispatches of the trace kernel, recorded into one command buffer and submitted together
// once they hold enough work: a render of many samples is many small dispatches (one sample
// each), and a submission apiece would cost lavapipe more than some of them take. GPU
// timestamps time each submission; the kernel's counters are read after it.
#pragma once

#include "render/backend.h"
#include "layout.h"
#include "vulkan/context.h"
#include "vulkan/device_scene.h"
#include "vulkan/timestamps.h"
#include "vulkan/trace_pipeline.h"
#include "vulkan/workgroup_order.h"

namespace rt::vulkan {

class DispatchBatch {
public:
    // maxItems: the items (pixels or refine-list entries) one submission traces at most,
    // which keeps it short for a display driver's watchdog.
    DispatchBatch(const Context& context, std::size_t maxItems);

    bool hasTimestamps() const { return timestamps_.available(); }
    // Records a dispatch of push.tileWidth x push.tileHeight invocations; submits when full.
    // A dispatch with another pipeline binds it; one for another scene first submits what the
    // batch holds, whose counters are that scene's.
    void add(const TracePipeline& pipeline, DeviceScene& scene, const gpu::PushConstants& push,
             RenderReport& report) {
        add(pipeline, scene, push, workgroupsOf(push), report);
    }
    // The same with the dispatch's workgroups given: a tile's list of them
    // (host/vulkan/tile_list.h), which draws fewer than its pixels ask for.
    void add(const TracePipeline& pipeline, DeviceScene& scene, const gpu::PushConstants& push,
             glm::uvec2 groups, RenderReport& report);
    // Submits what is recorded and waits: afterwards the host may read what it wrote.
    void submit(RenderReport& report);

private:
    const Context& context_;
    std::size_t maxItems_;
    vk::raii::CommandPool commandPool_;
    vk::raii::CommandBuffer commandBuffer_;
    vk::raii::Fence fence_;
    Timestamps timestamps_;
    std::size_t items_ = 0;  // recorded since the last submission
    // While recording: what the command buffer has bound, and whose counters it adds to.
    const TracePipeline* boundPipeline_ = nullptr;
    DeviceScene* boundScene_ = nullptr;
};

}  // namespace rt::vulkan
