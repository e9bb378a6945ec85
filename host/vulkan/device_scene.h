// The scene's buffers on the device, what the kernel reads and writes as it samples (the
// pixels, the pixel list, the ray counters, the samples' running sums, the unsettled items),
// and the descriptor set that binds them at shaders/layout.h's binding numbers.
#pragma once

#include "layout.h"
#include "scene/prepare.h"
#include "vulkan/buffer.h"
#include "vulkan/device_errors.h"
#include "vulkan/trace_pipeline.h"

#include <algorithm>
#include <type_traits>

namespace rt::vulkan {

// A scene buffer read through a texel view: RGBA32F texels for float data (RG32F for primary
// rays' cells), RGBA32UI for the halves of doubles and for BVH nodes (shaders/scene_buffers.glsl
// reads them back into the layout.h structs).
struct TexelBuffer {
    template <class T>
    TexelBuffer(const Context& context, const std::vector<T>& data, vk::Format format)
        // A Vulkan buffer cannot be empty; a scene with no lights still binds one element.
        : buffer(context, sizeof(T) * std::max<std::size_t>(1, data.size()), MemoryUse::upload,
                 vk::BufferUsageFlagBits::eUniformTexelBuffer),
          view((buffer.upload(std::span<const T>(data)),
                vk::raii::BufferView(context.device, vk::BufferViewCreateInfo{
                                                         .buffer = buffer.handle(),
                                                         .format = format,
                                                         .range = VK_WHOLE_SIZE}))) {}

    Buffer buffer;
    vk::raii::BufferView view;
};

// A prepared scene's buffers of one variant on the device, as texel buffers: made once an
// image, however many bands and passes trace it.
struct SceneTexels {
    // `withCells`: the device reads the primary and shadow rays' lists (cellsFit); else they stay here.
    template <class Real>
    SceneTexels(const Context& context, const SceneBuffersOf<Real>& scene, bool withCells) try
        : spheres(context, scene.spheres, sceneFormat<Real>),
          materials(context, scene.materials, sceneFormat<Real>),
          lights(context, scene.lights, sceneFormat<Real>),
          nodes(context, scene.nodes, vk::Format::eR32G32B32A32Uint),
          cells(context, withCells ? scene.cells : std::vector<gpu::GpuCellEntry>{},
                vk::Format::eR32G32Sfloat),
          exactSpheres(context, scene.exactSpheres, vk::Format::eR32G32B32A32Uint) {
    } catch (const vk::SystemError& error) {
        throwDeviceError("allocating the scene's buffers on the GPU", error);
    }

    TexelBuffer spheres, materials, lights, nodes, cells;
    TexelBuffer exactSpheres;  // robust's, for its primary rays (one unread element elsewhere)

private:
    template <class Real>
    static constexpr vk::Format sceneFormat = std::is_same_v<Real, float>
                                                  ? vk::Format::eR32G32B32A32Sfloat
                                                  : vk::Format::eR32G32B32A32Uint;
};

// What one pass's dispatches read and write besides the scene, and the set that binds it all.
struct DeviceScene {
    // `items`: the most one dispatch draws, pixels of a tile or entries of a pixel list;
    // `sums`: whether its items take more than one sample; `listEntries`: the most entries of
    // the list it reads (a pixel list, or a tile's workgroups), 0 for none.
    // A Vulkan failure is a DeviceError that fewer rows may avoid (band_render.cpp retries).
    template <class Real>
    DeviceScene(const Context& context, const TracePipeline& pipeline, const SceneTexels& texels,
                const SceneBuffersOf<Real>&, std::size_t items, bool sums, std::size_t listEntries) try
        : texels(texels),
          pixels(context, vk::DeviceSize(items) * 4, MemoryUse::readback),
          pixelList(context, vk::DeviceSize(std::max<std::size_t>(listEntries, 1)) * 4, MemoryUse::upload),
          counters(context, sizeof(gpu::GpuCounters), MemoryUse::readback),
          sums(context, sizeof(SampleSum<Real>) * vk::DeviceSize(sums ? items : 1),
               MemoryUse::upload),
          unsettled(context, 4 * (1 + vk::DeviceSize(listEntries != 0 && sums ? items : 0)),
                    MemoryUse::upload),
          pool(createPool(context)),
          set(allocateSet(context, pool, pipeline)) {
        bind(context);
    } catch (const vk::SystemError& error) {
        throwDeviceError("allocating a band's buffers on the GPU", error, true);
    }

    const SceneTexels& texels;
    Buffer pixels, pixelList, counters, sums;
    Buffer unsettled;  // adaptive sampling's refine pass: the items its 9 x 9 level traces
    vk::raii::DescriptorPool pool;
    vk::raii::DescriptorSet set;

private:
    template <class Real>
    using SampleSum = std::conditional_t<std::is_same_v<Real, double>, gpu::GpuSampleSumF64,
                                         gpu::GpuSampleSum>;

    static vk::raii::DescriptorPool createPool(const Context& context);
    static vk::raii::DescriptorSet allocateSet(const Context& context,
                                               const vk::raii::DescriptorPool& pool,
                                               const TracePipeline& pipeline);
    void bind(const Context& context);
};

}  // namespace rt::vulkan
