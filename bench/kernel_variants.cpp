// raytrace-kernel-variants: how one device runs the same brute-force sphere loop when the
// spheres come from a storage buffer, a uniform buffer or a texel buffer, with the count as a
// push constant or a specialisation constant (shaders/variants/). Prints the median of the
// repeats for each variant and sphere count, and its ratio to the storage buffer's; all
// variants run in one process, one after the other, so the ratios compare like with like.
#include "base/errors.h"
#include "base/exit_code.h"
#include "scene/random_scene.h"
#include "base/timer.h"
#include "vulkan/buffer.h"
#include "vulkan/context.h"
#include "vulkan/device_quirks.h"

#include <CLI/CLI.hpp>
#include <glm/vec4.hpp>

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <span>

#include "variantStorageSpv.spv.h"
#include "variantStorageSpecSpv.spv.h"
#include "variantStorageBroadcastSpv.spv.h"
#include "variantTexelSpv.spv.h"
#include "variantTexelSpecSpv.spv.h"
#include "variantUniformSpv.spv.h"
#include "variantUniformSpecSpv.spv.h"

namespace {

using namespace rt;
using namespace rt::vulkan;

// One recorded dispatch of a pipeline (push constants: three words), with the barrier that
// makes its writes visible to the host, and a fence to wait for each run.
struct RecordedDispatch {
    RecordedDispatch(const Context& context, const vk::raii::Pipeline& pipeline,
                     const vk::raii::PipelineLayout& layout, const vk::raii::DescriptorSet& set,
                     std::array<std::uint32_t, 3> push, std::array<std::uint32_t, 2> groups)
        : context(context),
          pool(context.device, vk::CommandPoolCreateInfo{.queueFamilyIndex = context.queueFamily}),
          commands(context.device, vk::CommandBufferAllocateInfo{.commandPool = *pool,
                                                                 .level = vk::CommandBufferLevel::ePrimary,
                                                                 .commandBufferCount = 1}),
          fence(context.device, vk::FenceCreateInfo{}) {
        const vk::raii::CommandBuffer& command = commands[0];
        command.begin({});
        command.bindPipeline(vk::PipelineBindPoint::eCompute, *pipeline);
        command.bindDescriptorSets(vk::PipelineBindPoint::eCompute, *layout, 0, *set, {});
        command.pushConstants<std::uint32_t>(*layout, vk::ShaderStageFlagBits::eCompute, 0, push);
        command.dispatch(groups[0], groups[1], 1);
        const vk::MemoryBarrier toHost{.srcAccessMask = vk::AccessFlagBits::eShaderWrite,
                                       .dstAccessMask = vk::AccessFlagBits::eHostRead};
        command.pipelineBarrier(vk::PipelineStageFlagBits::eComputeShader, vk::PipelineStageFlagBits::eHost,
                                {}, toHost, {}, {});
        command.end();
    }

    void run() const {
        context.queue.submit(vk::SubmitInfo{.commandBufferCount = 1, .pCommandBuffers = &*commands[0]}, *fence);
        if (context.device.waitForFences(*fence, VK_TRUE, UINT64_MAX) != vk::Result::eSuccess)
            throw RuntimeError("waiting for the device failed");
        context.device.resetFences(*fence);
    }

    const Context& context;
    vk::raii::CommandPool pool;
    vk::raii::CommandBuffers commands;
    vk::raii::Fence fence;
};

enum class Data { storage, uniform, texel };

struct Variant {
    const char* name;
    std::span<const std::uint32_t> spirv;
    Data data;
    bool specialised;
};

const Variant variants[] = {
    {"storage buffer", variantStorageSpv, Data::storage, false},
    {"storage, count specialised", variantStorageSpecSpv, Data::storage, true},
    {"storage, subgroupBroadcastFirst index", variantStorageBroadcastSpv, Data::storage, false},
    {"uniform buffer", variantUniformSpv, Data::uniform, false},
    {"uniform, count specialised", variantUniformSpecSpv, Data::uniform, true},
    {"texel buffer", variantTexelSpv, Data::texel, false},
    {"texel, count specialised", variantTexelSpecSpv, Data::texel, true},
};

constexpr int width = 640, height = 480;
constexpr std::size_t uniformSpheres = 4096;  // the uniform variant's array size: 64 KiB

vk::DescriptorType descriptorType(Data data) {
    switch (data) {
    case Data::storage: return vk::DescriptorType::eStorageBuffer;
    case Data::uniform: return vk::DescriptorType::eUniformBuffer;
    case Data::texel: return vk::DescriptorType::eUniformTexelBuffer;
    }
    return vk::DescriptorType::eStorageBuffer;
}

vk::BufferUsageFlags bufferUsage(Data data) {
    switch (data) {
    case Data::storage: return vk::BufferUsageFlagBits::eStorageBuffer;
    case Data::uniform: return vk::BufferUsageFlagBits::eUniformBuffer;
    case Data::texel: return vk::BufferUsageFlagBits::eUniformTexelBuffer;
    }
    return {};
}

// Median milliseconds of `repeats` dispatches of the whole image, and a checksum of its pixels
// (every variant must draw the same image).
std::pair<double, std::uint64_t> measure(const Context& context, const Variant& variant,
                                         std::span<const glm::vec4> spheres, int repeats) {
    std::vector<glm::vec4> data(spheres.begin(), spheres.end());
    if (variant.data == Data::uniform) data.resize(uniformSpheres);
    Buffer sphereBuffer(context, data.size() * sizeof(glm::vec4), MemoryUse::upload,
                        bufferUsage(variant.data));
    sphereBuffer.upload(std::span<const glm::vec4>(data));
    Buffer pixels(context, std::size_t(width) * height * 4, MemoryUse::readback);
    const vk::raii::BufferView view =
        variant.data == Data::texel
            ? vk::raii::BufferView(context.device,
                                   vk::BufferViewCreateInfo{.buffer = sphereBuffer.handle(),
                                                            .format = vk::Format::eR32G32B32A32Sfloat,
                                                            .range = VK_WHOLE_SIZE})
            : vk::raii::BufferView(nullptr);

    const std::array bindings{
        vk::DescriptorSetLayoutBinding{.binding = 0, .descriptorType = descriptorType(variant.data),
                                       .descriptorCount = 1,
                                       .stageFlags = vk::ShaderStageFlagBits::eCompute},
        vk::DescriptorSetLayoutBinding{.binding = 1, .descriptorType = vk::DescriptorType::eStorageBuffer,
                                       .descriptorCount = 1,
                                       .stageFlags = vk::ShaderStageFlagBits::eCompute}};
    const vk::raii::DescriptorSetLayout setLayout(
        context.device, vk::DescriptorSetLayoutCreateInfo{.bindingCount = 2, .pBindings = bindings.data()});
    const vk::PushConstantRange range{.stageFlags = vk::ShaderStageFlagBits::eCompute, .size = 12};
    const vk::raii::PipelineLayout layout(
        context.device, vk::PipelineLayoutCreateInfo{.setLayoutCount = 1, .pSetLayouts = &*setLayout,
                                                     .pushConstantRangeCount = 1, .pPushConstantRanges = &range});
    const vk::raii::ShaderModule shader(
        context.device, vk::ShaderModuleCreateInfo{.codeSize = variant.spirv.size_bytes(),
                                                   .pCode = variant.spirv.data()});
    const std::uint32_t count = std::uint32_t(spheres.size());
    const vk::SpecializationMapEntry entry{.constantID = 0, .offset = 0, .size = 4};
    const vk::SpecializationInfo specialisation{.mapEntryCount = 1, .pMapEntries = &entry,
                                                .dataSize = 4, .pData = &count};
    const vk::raii::Pipeline pipeline(
        context.device, nullptr,
        vk::ComputePipelineCreateInfo{
            .stage = {.stage = vk::ShaderStageFlagBits::eCompute, .module = *shader, .pName = "main",
                      .pSpecializationInfo = variant.specialised ? &specialisation : nullptr},
            .layout = *layout});

    const std::array sizes{vk::DescriptorPoolSize{.type = descriptorType(variant.data), .descriptorCount = 1},
                           vk::DescriptorPoolSize{.type = vk::DescriptorType::eStorageBuffer, .descriptorCount = 1}};
    const vk::raii::DescriptorPool pool(
        context.device,
        vk::DescriptorPoolCreateInfo{.flags = vk::DescriptorPoolCreateFlagBits::eFreeDescriptorSet,
                                     .maxSets = 1, .poolSizeCount = 2, .pPoolSizes = sizes.data()});
    vk::raii::DescriptorSets sets(context.device, vk::DescriptorSetAllocateInfo{
                                                      .descriptorPool = *pool, .descriptorSetCount = 1,
                                                      .pSetLayouts = &*setLayout});
    const vk::DescriptorBufferInfo sphereInfo{.buffer = sphereBuffer.handle(), .range = VK_WHOLE_SIZE};
    const vk::DescriptorBufferInfo pixelInfo{.buffer = pixels.handle(), .range = VK_WHOLE_SIZE};
    const vk::BufferView texelView = variant.data == Data::texel ? *view : vk::BufferView{};
    vk::WriteDescriptorSet sphereWrite{.dstSet = *sets[0], .dstBinding = 0, .descriptorCount = 1,
                                       .descriptorType = descriptorType(variant.data)};
    if (variant.data == Data::texel)
        sphereWrite.pTexelBufferView = &texelView;
    else
        sphereWrite.pBufferInfo = &sphereInfo;
    const std::array writes{sphereWrite,
                            vk::WriteDescriptorSet{.dstSet = *sets[0], .dstBinding = 1, .descriptorCount = 1,
                                                   .descriptorType = vk::DescriptorType::eStorageBuffer,
                                                   .pBufferInfo = &pixelInfo}};
    context.device.updateDescriptorSets(writes, {});

    const RecordedDispatch dispatch(context, pipeline, layout, sets[0], {width, height, count},
                                    {width / 8, height / 8});
    std::vector<double> times;
    for (int r = 0; r <= repeats; ++r) {  // the first run compiles: it is not counted
        const Timer timer;
        dispatch.run();
        if (r > 0) times.push_back(timer.milliseconds());
    }
    std::ranges::sort(times);
    const auto* result = static_cast<const std::uint32_t*>(pixels.read());
    std::uint64_t checksum = 0;
    for (int i = 0; i < width * height; ++i) checksum = checksum * 31 + result[i];
    return {times[times.size() / 2], checksum};
}


int run(int argc, char** argv) {
    CLI::App app{"Times one brute-force sphere loop with the scene data in storage, uniform and "
                 "texel buffers, on one device.",
                 "raytrace-kernel-variants"};
    std::vector<int> counts{3, 64, 512};
    int repeats = 5;
    std::optional<std::string> device;
    app.add_option("--spheres", counts, "sphere counts (random scenes, seed 5)")->capture_default_str();
    app.add_option("--repeats", repeats, "timed dispatches per variant")->capture_default_str();
    app.add_option("--device", device, "as raytrace --device");
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& error) {
        return app.exit(error) == 0 ? 0 : exitInputError;
    }
    const Context context(ContextOptions{.device = device});
    std::cout << "device: " << context.info.name << " (" << context.info.driver << "), " << width
              << " x " << height << ", median of " << repeats << "\n\n";
    // The probe the GPU backend runs when it opens a device (host/vulkan/device_quirks.cpp).
    const DeviceQuirks quirks = probeQuirks(context);
    std::printf("loop limit: %s\n\n", quirks.loopLimit ? quirks.describe().c_str()
                                                       : "none (probed: loops run to their end)");
    std::printf("%-40s %8s %12s %10s\n", "variant", "spheres", "median ms", "vs storage");
    for (const int count : counts) {
        if (count < 1 || std::size_t(count) > uniformSpheres)
            throw InputError("--spheres: from 1 to " + std::to_string(uniformSpheres));
        const Scene scene = randomScene({.seed = 5, .spheres = count, .width = width, .height = height});
        std::vector<glm::vec4> spheres;
        for (const Sphere& s : scene.spheres) spheres.emplace_back(glm::vec3(s.center), float(s.radius));
        double storageMs = 0;
        std::uint64_t expected = 0;
        for (const Variant& variant : variants) {
            const auto [ms, checksum] = measure(context, variant, spheres, repeats);
            if (&variant == &variants[0]) storageMs = ms, expected = checksum;
            if (checksum != expected) throw RuntimeError(std::string(variant.name) + " drew another image");
            std::printf("%-40s %8d %12.1f %9.2fx\n", variant.name, count, ms, storageMs / ms);
        }
        std::printf("\n");
    }
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    return rt::exitCodeOf("raytrace-kernel-variants", [&] { return run(argc, argv); });
}
