// The scene's buffers on the device, what the kernel reads and writes as it samples (the
// pixels, the pixel list, the ray counters, the samples' running sums), and the descriptor set
// that binds them at shaders/layout.h's binding numbers.
#pragma once

#include "layout.h"
#include "scene/prepare.h"
#include "vulkan/buffer.h"
#include "vulkan/trace_pipeline.h"

#include <array>

namespace rt::vulkan {

struct DeviceScene {
    // `items`: the most one dispatch draws, pixels of a tile or entries of a pixel list;
    // `sums`: whether its items take more than one sample; `list`: whether it reads a list.
    template <class Real>
    DeviceScene(const Context& context, const TracePipeline& pipeline,
                const SceneBuffersOf<Real>& scene, std::size_t items, bool sums, bool list)
        : spheres(uploadBuffer(context, scene.spheres)),
          materials(uploadBuffer(context, scene.materials)),
          lights(uploadBuffer(context, scene.lights)),
          pixels(context, vk::DeviceSize(items) * 4, MemoryUse::readback),
          pixelList(context, vk::DeviceSize(list ? items : 1) * 4, MemoryUse::upload),
          counters(context, sizeof(gpu::GpuCounters), MemoryUse::readback),
          sums(context, sizeof(SampleSum<Real>) * vk::DeviceSize(sums ? items : 1),
               MemoryUse::upload),
          pool(createPool(context)),
          set(allocateSet(context, pool, pipeline)) {
        bind(context);
    }

    Buffer spheres, materials, lights, pixels, pixelList, counters, sums;
    vk::raii::DescriptorPool pool;
    vk::raii::DescriptorSet set;

private:
    template <class Real>
    using SampleSum = std::conditional_t<std::is_same_v<Real, double>, gpu::GpuSampleSumF64,
                                         gpu::GpuSampleSum>;

    template <class T>
    static Buffer uploadBuffer(const Context& context, const std::vector<T>& data) {
        // A Vulkan buffer cannot be empty; a scene with no lights still binds one element.
        Buffer buffer(context, sizeof(T) * std::max<std::size_t>(1, data.size()), MemoryUse::upload);
        buffer.upload(std::span<const T>(data));
        return buffer;
    }
    static vk::raii::DescriptorPool createPool(const Context& context);
    static vk::raii::DescriptorSet allocateSet(const Context& context,
                                               const vk::raii::DescriptorPool& pool,
                                               const TracePipeline& pipeline);
    void bind(const Context& context);
};

}  // namespace rt::vulkan
