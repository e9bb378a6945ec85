#include "vulkan/gpu_render_job.h"

#include "base/errors.h"
#include "base/timer.h"
#include "cpu/cpu_backend.h"
#include "cpu/parallel_for.h"
#include "layout.h"
#include "render/method_report.h"
#include "render/plan_run.h"
#include "render/tiles.h"
#include "scene/settle_bound.h"
#include "vulkan/fallback_policy.h"
#include "vulkan/pixel_list_order.h"
#include "vulkan/tile_list.h"
#include "vulkan/workgroup_order.h"

#include <algorithm>

namespace rt::vulkan {

namespace {

constexpr int maxTileWidth = 4096;
// A dispatch that keeps running sums (48 bytes an item, 96 in double) draws at most 1 Mi
// items: 96 MiB, inside lavapipe's 128 MiB storage buffer range.
constexpr int maxSumItems = 1 << 20;

constexpr std::string_view noTimestamps = "the device has no timestamps: trace time is wall-clock";

Rgb8 rgbOf(std::uint32_t pixel) {
    return {std::uint8_t(pixel), std::uint8_t(pixel >> 8), std::uint8_t(pixel >> 16)};
}

std::uint8_t flagsOf(std::uint32_t pixel) { return std::uint8_t(pixel >> 24); }

std::size_t samplesIn(const SampleLevels& levels) {
    std::size_t samples = 0;
    for (const auto& level : levels) samples += level.size();
    return samples;
}

// Pixels a pass leaves for another: those float flagged as uncertain, and those the kernel
// could not finish within the device's loop limit (shaders/loop_budget.glsl).
struct Leftovers {
    std::vector<std::uint32_t> uncertain, unfinished;
};

class GpuRenderJob {
public:
    GpuRenderJob(GpuDevice& device, RenderJob& job)
        : device_(device), context_(device.context), job_(job), report_(job.report),
          sampling_(job.settings.sampling) {}

    void run() {
        if (!device_.batch.hasTimestamps()) report_.notes.emplace_back(noTimestamps);
        if (std::exchange(device_.firstRender, false)) report_.notes.push_back(device_.pipelineCache.note());
        const MethodPlan& plan = planOf(job_.prepared.method);
        visitVariant(plan.trace, [&](auto row) { renderPasses(row); });
    }

private:
    // The plan's trace variant: the first pass over every pixel, then adaptive sampling's
    // refine pass over the pixels whose neighbours differ; after each, the pixels it left.
    template <class Row>
    void renderPasses(Row) {
        if (kernelNeedsFloat64<Row>(job_.prepared.buffers<Row::variant>()) &&
            !device_.quirks.float64) {
            if (needsFloat64<Row>)
                throw InputError("--method double needs shaderFloat64, which " +
                                 context_.info.name +
                                 " does not have (--method auto or --backend cpu work without it)");
            renderOnCpu("robust's kernel (primary rays in double) needs shaderFloat64, which " +
                        context_.info.name + " lacks");
            return;
        }
        Leftovers left;
        renderTiles<Row>(firstPass(sampling_), left);
        finish(left, firstPass(sampling_));
        if (!sampling_.adaptive) return;
        left = {};
        renderList<Row>(refineList(), adaptiveLevels(), left, false);
        finish(left, adaptiveLevels());
    }

    // The whole band on the CPU twin, as the CPU backend renders it (the same bytes): for a
    // device that cannot run the plan's kernel. The note counts its pixels and refined ones.
    void renderOnCpu(const std::string& why) {
        const std::uint64_t refined = report_.refinedPixels;
        renderRowsOnCpu(job_, 0);
        const std::uint64_t pixels = std::uint64_t(job_.image.width) * std::uint64_t(job_.image.height);
        report_.pixelsOnCpu[why] += pixels + report_.refinedPixels - refined;
    }

    // The pixels a pass left: those the plan traces again, then those the device could not
    // finish, which the CPU traces as the whole plan would.
    void finish(const Leftovers& left, const SampleLevels& levels) {
        const MethodPlan& plan = planOf(job_.prepared.method);
        if (plan.whereUncertain)
            visitVariant(*plan.whereUncertain, [&](auto row) { retrace(row, left.uncertain, levels); });
        withPlanRun(job_.prepared, sampling_.threshold, [&](const auto& planRun) {
            finishOnCpu(left.unfinished, levels, planRun, loopLimitReason(context_.info.name));
        });
    }

    // The plan's second variant for the pixels its first flagged.
    template <class Row>
    void retrace(Row, const std::vector<std::uint32_t>& pixels, const SampleLevels& levels) {
        const auto onCpu = [traceRun = variantRun<Row>(job_.prepared, {sampling_.threshold})](
                               const cpu::PixelRun& run, const SampleLevels& l) {
            const std::uint64_t rays = traceRun(run, l);
            markRetraced(run);
            return rays;
        };
        const Retrace where = retraceWhere(device_.quirks, needsFloat64<Row>, context_.info.name);
        if (!where.onDevice) {
            finishOnCpu(pixels, levels, onCpu, where.why);
            return;
        }
        Leftovers again;
        renderList<Row>(pixels, levels, again, true);
        finishOnCpu(again.unfinished, levels, onCpu, loopLimitReason(context_.info.name));
    }

    // The kernel's specialisation for a scene and this render's sampling: only adaptive sampling
    // asks whether a pixel's samples agree, so only its sums keep their spread; the primary
    // and shadow rays' lists where the device reads them (GpuDevice::cellsFit, as its texels
    // hold them).
    template <class Real>
    KernelConstants constantsOf(const SceneBuffersOf<Real>& buffers) const {
        const bool cells = device_.cellsFit(buffers);
        return {.spheres = std::uint32_t(buffers.spheres.size()),
                .lights = std::uint32_t(buffers.lights.size()),
                .nodes = std::uint32_t(buffers.nodes.size()),
                .sampleSpread = sampling_.adaptive ? 1u : 0u,
                .cellColumns = cells ? buffers.cellColumns : 0u,
                .cellRows = cells ? buffers.cellRows : 0u,
                .lightCells = cells ? buffers.lightCells : 0u,
                .lightTable = cells ? buffers.lightTable : 0u,
                .lightMargin = cells ? buffers.lightMargin : 0.0f,
                .nodeBase = {buffers.nodeGrid.base.x, buffers.nodeGrid.base.y, buffers.nodeGrid.base.z},
                .nodeStep = {buffers.nodeGrid.step.x, buffers.nodeGrid.step.y, buffers.nodeGrid.step.z},
                .primaryInDouble = !buffers.exactSpheres.empty()};
    }

    // Refuses what this device cannot run whole.
    template <class Real>
    void checkFits(const SceneBuffersOf<Real>& buffers) const {
        const Scene& scene = job_.scene();
        const std::uint64_t texelsPerSphere = sizeof(typename GpuTypes<Real>::Sphere) / 16;
        const std::uint64_t texels =
            std::max({buffers.spheres.size() * texelsPerSphere, buffers.nodes.size(),
                      buffers.exactSpheres.size() * (sizeof(gpu::GpuSphereF64) / 16)});
        if (texels > device_.quirks.maxTexelBufferElements)
            throw InputError(scene.source + ": " + std::to_string(buffers.spheres.size()) +
                             " spheres need " + std::to_string(texels) + " texels; " +
                             context_.info.name + " reads at most " +
                             std::to_string(device_.quirks.maxTexelBufferElements) +
                             " from a buffer (--backend cpu has no such limit)");
        // A loop over the spheres (no BVH), the lights or the nodes of one walk must stay below
        // the device's loop limit even with the whole budget.
        const std::size_t longest = std::max({buffers.nodes.empty() ? buffers.spheres.size() : 0,
                                              buffers.lights.size(), buffers.nodes.size()});
        if (device_.quirks.loopLimit && longest > *device_.quirks.loopLimit)
            throw InputError(scene.source + ": a loop of " + std::to_string(longest) +
                             " iterations would be cut short on " + context_.info.name +
                             ", which stops loops at " + std::to_string(*device_.quirks.loopLimit) +
                             " (--backend cpu has no such limit)");
    }

    template <class Row>
    gpu::PushConstants pushConstants(const Tile& tile, const SampleCell& cell,
                                     std::uint32_t sampleFlags, std::uint32_t firstCell = 0,
                                     std::uint32_t cellCount = 0) const {
        const auto& buffers = job_.prepared.buffers<Row::variant>();
        // The plan traces its first variant's uncertain pixels again: their traces may end there.
        const MethodPlan& plan = planOf(job_.prepared.method);
        if (plan.whereUncertain && plan.trace == Row::variant) sampleFlags |= RT_TRACE_UNTIL_UNCERTAIN;
        gpu::PushConstants push{
            .imageWidth = std::uint32_t(buffers.width),
            .imageHeight = std::uint32_t(buffers.height),
            .tileOriginX = std::uint32_t(tile.x),
            .tileOriginY = std::uint32_t(tile.y),
            .tileWidth = std::uint32_t(tile.width),
            .tileHeight = std::uint32_t(tile.height),
            .sceneExtent = buffers.sceneExtent,
            .loopBudget = device_.quirks.loopBudget(),
            .remainingBound = buffers.remainingBound,
            .maxBounces = buffers.maxBounces,
            .sampleX = cell.i,
            .sampleY = cell.j,
            .gridSize = cell.n,
            .sampleFlags = sampleFlags,
            .threshold = sampling_.threshold,
            .firstCell = firstCell,
            .cellCount = cellCount,
        };
        push.workgroupStrides = workgroupStrides(workgroupsOf(push), device_.quirks.hostCpu);
        return push;
    }

    // The most items one dispatch draws: fewer where each keeps a running sum.
    int maxItems(bool sums) const {
        return sums ? std::min(device_.maxTilePixels, maxSumItems) : device_.maxTilePixels;
    }

    // At most how many loop iterations (spend() calls, shaders/loop_budget.glsl) one sample of
    // Row's kernel takes on these buffers. A query's walk enters each node once and each leaf's
    // spheres once, and each of its loops fails one check more: nodes + spheres + 3 leaves + 2
    // (without a tree: one "leaf" of every sphere). A bounce is one closest-hit query, a shadow
    // query a light, the light loop and settled()'s three channels; seed follows at most 10
    // bounces (the tutorial's), the reference kernels at most bouncesToSettle's (at most
    // maxBounces). traceSamples' loop adds one a sample.
    template <class Row>
    std::uint64_t loopIterationsPerSample() const {
        const auto& buffers = job_.prepared.buffers<Row::variant>();
        const std::uint64_t nodes = buffers.nodes.size(), lights = buffers.lights.size();
        const std::uint64_t leaves = nodes == 0 ? 1 : nodes;  // no more leaves than nodes
        const std::uint64_t query = nodes + buffers.spheres.size() + 3 * leaves + 2;
        const std::uint64_t bounce = query * (1 + lights) + (lights + 1) + 4 + 1;
        const std::uint64_t bounces =
            Row::variant == Variant::seed ? RT_SEED_LEVELS : bouncesToSettle(buffers) + 1;
        return bounces * bounce + 2;
    }

    // How the dispatches trace an item's samples (`levels`). Where loops run to their end, or
    // where an item's samples fit the device's loop budget, one dispatch traces all of them in
    // order (`inOne`: RT_SAMPLE_GRID for a whole grid, RT_SAMPLE_ADAPTIVE for adaptive
    // sampling's levels); where only some fit, one dispatch a chunk of them (`chunk` samples),
    // with running sums between. Either on items fewer by the chunk, so that a dispatch
    // does no more work than one of a sample each (a display driver's watchdog). Elsewhere one
    // dispatch a sample, with running sums where there are several.
    struct SampleDispatch {
        std::uint32_t inOne = 0;
        std::uint32_t chunk = 1;  // with inOne: the samples one invocation traces
        bool sums = false;
        int items = 0;  // at most, in one dispatch
    };
    template <class Row>
    SampleDispatch sampleDispatch(const SampleLevels& levels) {
        const std::size_t samples = samplesIn(levels);
        if (samples < 2) return {0, 1, false, maxItems(false)};
        const std::size_t fit = samplesThatFit<Row>(samples);
        const bool adaptive = levels == adaptiveLevels();
        const bool grid =
            levels.size() == 1 && levels.front() == gridSamples(int(levels.front().front().n));
        if ((adaptive || grid) && fit >= 2) {
            // As many dispatches as the budget needs, their chunks as even as they can be:
            // adaptive sampling's the 9 x 9 level's (its first nine samples in dispatches of
            // their own, addSampleLoops), so it always keeps sums.
            const std::size_t longest = adaptive ? levels.back().size() : samples;
            const std::size_t dispatches = (longest + fit - 1) / fit;
            const std::size_t chunk = (longest + dispatches - 1) / dispatches;
            const bool sums = adaptive || dispatches > 1;
            return {adaptive ? RT_SAMPLE_ADAPTIVE : RT_SAMPLE_GRID, std::uint32_t(chunk), sums,
                    std::max(1, maxItems(sums) / int(chunk))};
        }
        return {0, 1, true, maxItems(true)};
    }

    // How many of an item's `samples` may share one invocation without being cut short: all
    // where loops run to their end, else as many as fit the loop budget by the kernel's bound
    // (which a note says); or as the options force it (host/render/backend.h).
    template <class Row>
    std::size_t samplesThatFit(std::size_t samples) {
        if (device_.samplesPerInvocation)
            return std::min(samples, std::size_t(std::max(1, *device_.samplesPerInvocation)));
        if (!device_.quirks.loopLimit) return samples;
        const std::uint64_t each = loopIterationsPerSample<Row>();
        const std::uint64_t budget = device_.quirks.loopBudget();
        const auto fit = std::size_t(std::min<std::uint64_t>(samples, budget / each));
        if (fit < 2) return fit;
        const std::string note =
            "device: " + (fit == samples ? "a pixel's " : std::to_string(fit) + " of a pixel's ") +
            std::to_string(samples) + " samples fit its loop budget (at most " +
            std::to_string(fit * each) + " of " + std::to_string(budget) +
            " iterations): traced in one invocation";
        if (std::ranges::find(report_.notes, note) == report_.notes.end()) report_.notes.push_back(note);
        return fit;
    }

    // Sorts one traced pixel: into the image and its flags, or into the leftovers.
    // `tracedAgain`: the plan's second variant, whose pixels are uncertain by definition.
    void take(std::uint32_t pixel, glm::uvec2 at, Leftovers& left, bool tracedAgain) {
        std::uint8_t f = flagsOf(pixel);
        if (f & RT_FLAG_LOOP_LIMIT) {
            left.unfinished.push_back(gpu::packPosition(at.x, at.y));
            return;
        }
        job_.image.pixels[job_.indexOf(at)] = rgbOf(pixel);
        if (tracedAgain)
            f |= flagsRetraced;
        else if (f & RT_FLAG_UNCERTAIN)
            left.uncertain.push_back(gpu::packPosition(at.x, at.y));
        job_.flags[job_.indexOf(at)] = f;
    }

    // A tile's pixels as the device left them (tile.width to a row), a workgroup's span of a row
    // at a time: a pixel with no flag straight into the image, as take() would put it, any
    // other through take(); the background the list left out black with no flag, as the kernel
    // would write it. Returns the background's pixels, whose samples a kernel that counts them
    // would have counted. (Pixel by pixel through take() and drawsPixel() this loop was most of
    // the readback: 3.8 ms of a 640 x 480 render, against 1.0 now; docs/performance.md, section 9.)
    std::uint64_t takeTile(const std::uint32_t* pixels, const Tile& tile,
                           const TileWorkgroups& workgroups, Leftovers& left) {
        std::uint64_t background = 0;
        const auto width = std::uint32_t(tile.width);
        for (std::uint32_t y = 0; y < std::uint32_t(tile.height); ++y) {
            const std::uint32_t* row = pixels + std::size_t(y) * width;
            const std::size_t start = job_.indexOf(glm::uvec2(unsigned(tile.x), unsigned(tile.y) + y));
            Rgb8* rgb = job_.image.pixels.data() + start;
            std::uint8_t* flags = job_.flags.data() + start;
            for (std::uint32_t x0 = 0; x0 < width; x0 += RT_WORKGROUP_SIZE_X) {
                const std::uint32_t x1 = std::min(x0 + RT_WORKGROUP_SIZE_X, width);
                if (!workgroups.drawsPixel(x0, y)) {
                    std::fill(rgb + x0, rgb + x1, Rgb8{});
                    std::fill(flags + x0, flags + x1, std::uint8_t(0));
                    background += x1 - x0;
                    continue;
                }
                for (std::uint32_t x = x0; x < x1; ++x) {
                    if (flagsOf(row[x]) != 0) {
                        take(row[x], glm::uvec2(unsigned(tile.x) + x, unsigned(tile.y) + y), left, false);
                        continue;
                    }
                    rgb[x] = rgbOf(row[x]);
                    flags[x] = 0;
                }
            }
        }
        return background;
    }

    // Adaptive sampling's choice, made on the host from the whole one-ray image, so that a
    // tile's edge pixels see their neighbours in the next tile; in Z order, so that a
    // subgroup's lanes refine neighbours (host/vulkan/pixel_list_order.h).
    std::vector<std::uint32_t> refineList() {
        const Timer timer;
        std::vector<glm::uvec2> refine = pixelsToRefine(job_.image, sampling_.threshold);
        sortAlongZOrder(refine);
        std::vector<std::uint32_t> list;
        list.reserve(refine.size());
        for (const glm::uvec2 p : refine)
            list.push_back(gpu::packPosition(p.x, p.y + unsigned(job_.rows.first)));
        report_.refinedPixels += list.size();
        report_.traceMs += timer.milliseconds();  // the host's share of the work
        return list;
    }

    // The dispatches of a tile whose items trace their samples in the kernel's own loop
    // (how.inOne): the chunks in turn, the first starting each item's sum and the last writing
    // its average. Adaptive sampling's first nine samples end with RT_SAMPLE_SETTLE (an item
    // whose samples agree is done); the 9 x 9 level's chunks then trace the items the kernel
    // gathered as unsettled, and only those (RT_SAMPLE_UNSETTLED_LIST).
    template <class Row>
    void addSampleLoops(const TracePipeline& pipeline, DeviceScene& deviceScene, const Tile& tile,
                        const SampleLevels& levels, const SampleDispatch& how,
                        std::uint32_t listFlag, const TileWorkgroups* workgroups = nullptr) {
        const auto samples = std::uint32_t(samplesIn(levels));
        const bool adaptive = how.inOne == RT_SAMPLE_ADAPTIVE;
        const auto settle = adaptive ? samples - std::uint32_t(levels.back().size()) : samples;
        if (adaptive) {
            const std::uint32_t none = 0;  // no dispatch of this deviceScene is in flight
            deviceScene.unsettled.upload(std::span(&none, 1));
        }
        const SampleCell grid{0, 0, levels.back().front().n};
        for (std::uint32_t first = 0; first < samples;) {
            const std::uint32_t stageEnd = first < settle ? settle : samples;
            const std::uint32_t count = std::min(how.chunk, stageEnd - first);
            const std::uint32_t sampleFlags =
                how.inOne | listFlag | (first == 0 ? RT_SAMPLE_FIRST : 0u) |
                (first + count == samples ? RT_SAMPLE_LAST : 0u) |
                (adaptive && first + count == settle ? RT_SAMPLE_SETTLE : 0u) |
                (adaptive && first >= settle ? RT_SAMPLE_UNSETTLED_LIST : 0u);
            const gpu::PushConstants push = pushConstants<Row>(tile, grid, sampleFlags, first, count);
            device_.batch.add(pipeline, deviceScene, push,
                              workgroups ? workgroups->dispatch() : workgroupsOf(push), report_);
            first += count;
        }
    }

    // Traces the whole image tile by tile: one dispatch a sample of the (one) level, or of a
    // chunk of them (sampleDispatch).
    template <class Row>
    void renderTiles(const SampleLevels& levels, Leftovers& left) {
        const auto& buffers = job_.prepared.buffers<Row::variant>();
        checkFits(buffers);
        const std::vector<SampleCell>& cells = levels.front();
        const Image& image = job_.image;
        const SampleDispatch how = sampleDispatch<Row>(levels);
        const bool grid = how.inOne != 0;
        // One sample a pixel: the build that writes it straight to the pixels.
        const SampleKernel sampling = grid                ? SampleKernel::loop
                                      : cells.size() == 1 ? SampleKernel::single
                                                          : SampleKernel::summed;
        const TracePipeline& pipeline =
            device_.pipelineFor<Row>(constantsOf(buffers), sampling, report_);
        const int tileWidth = std::min({image.width, maxTileWidth, how.items});
        const int tileHeight = std::max(1, std::min(image.height, how.items / tileWidth));
        // A tile's dispatches draw the workgroups of a list (tileWorkgroups): as many entries
        // at most as a tile has workgroups.
        const glm::uvec2 mostGroups = workgroupsOf(std::uint32_t(tileWidth), std::uint32_t(tileHeight), false);
        DeviceScene deviceScene(context_, pipeline, device_.texelsFor<Row>(job_.prepared), buffers,
                                std::size_t(tileWidth) * std::size_t(tileHeight), how.sums,
                                std::size_t(mostGroups.x) * mostGroups.y);
        for (Tile tile : planTiles(image.width, image.height, tileWidth, tileHeight)) {
            tile.y += job_.rows.first;  // the kernel draws pixels of the whole image
            const gpu::PushConstants first = pushConstants<Row>(tile, cells[0], RT_SAMPLE_FIRST);
            const TileWorkgroups workgroups =
                tileWorkgroups(buffers.cover, tile, workgroupsOf(first), first.workgroupStrides);
            report_.tileWorkgroups += workgroups.drawn.size();
            report_.backgroundWorkgroups +=
                workgroups.drawn.size() - std::size_t(std::ranges::count(workgroups.drawn, true));
            if (!workgroups.list.empty())
                deviceScene.pixelList.upload(std::span<const std::uint32_t>(workgroups.list));
            // The one-sample build counts no samples: one for each of the tile's pixels.
            if (sampling == SampleKernel::single)
                report_.primaryRays += std::uint64_t(tile.width) * std::uint64_t(tile.height);
            if (grid && !workgroups.list.empty())
                addSampleLoops<Row>(pipeline, deviceScene, tile, levels, how, 0u, &workgroups);
            for (std::size_t k = 0; k < cells.size() && !grid && !workgroups.list.empty(); ++k) {
                const std::uint32_t sampleFlags = (k == 0 ? RT_SAMPLE_FIRST : 0u) |
                                                  (k + 1 == cells.size() ? RT_SAMPLE_LAST : 0u);
                device_.batch.add(pipeline, deviceScene, pushConstants<Row>(tile, cells[k], sampleFlags),
                                  workgroups.dispatch(), report_);
            }
            device_.batch.submit(report_);
            const Timer readTimer;
            const auto* pixels = static_cast<const std::uint32_t*>(deviceScene.pixels.read());
            const std::uint64_t background = takeTile(pixels, tile, workgroups, left);
            if (sampling != SampleKernel::single) report_.primaryRays += background * cells.size();
            report_.readbackMs += readTimer.milliseconds();
        }
    }

    // Traces the listed pixels again, level by level as host/render/supersampling.h orders
    // their samples, in chunks of at most a tile's items. `tracedAgain`: the plan's second pass.
    template <class Row>
    void renderList(const std::vector<std::uint32_t>& list, const SampleLevels& levels,
                    Leftovers& left, bool tracedAgain) {
        if (list.empty()) return;
        const auto& buffers = job_.prepared.buffers<Row::variant>();
        checkFits(buffers);
        const SampleDispatch how = sampleDispatch<Row>(levels);
        const TracePipeline& pipeline = device_.pipelineFor<Row>(
            constantsOf(buffers), how.inOne != 0 ? SampleKernel::loop : SampleKernel::summed, report_);
        const std::size_t chunk = std::min(list.size(), std::size_t(how.items));
        const int width = int(std::min<std::size_t>(chunk, maxTileWidth));
        const int height = int((chunk + std::size_t(width) - 1) / std::size_t(width));
        const Tile rows{0, 0, width, height};
        DeviceScene deviceScene(context_, pipeline, device_.texelsFor<Row>(job_.prepared), buffers,
                                std::size_t(width) * std::size_t(height), how.sums,
                                std::size_t(width) * std::size_t(height));
        std::vector<std::uint32_t> entries(std::size_t(width) * std::size_t(height));
        for (std::size_t start = 0; start < list.size(); start += entries.size()) {
            const std::size_t count = std::min(entries.size(), list.size() - start);
            std::fill(std::copy_n(list.begin() + std::ptrdiff_t(start), count, entries.begin()),
                      entries.end(), RT_NO_PIXEL);
            deviceScene.pixelList.upload(std::span<const std::uint32_t>(entries));
            if (how.inOne)
                addSampleLoops<Row>(pipeline, deviceScene, rows, levels, how, RT_SAMPLE_LIST);
            for (std::size_t level = 0; level < levels.size() && !how.inOne; ++level)
                for (std::size_t k = 0; k < levels[level].size(); ++k) {
                    // One level: its last sample writes the pixel. Several: the last only where
                    // the samples so far disagree, then a pass writes every pixel's average.
                    const bool first = level == 0 && k == 0;
                    const bool last = levels.size() == 1 && k + 1 == levels[level].size();
                    const bool unsettled = levels.size() > 1 && level + 1 == levels.size();
                    const std::uint32_t sampleFlags = RT_SAMPLE_LIST | (first ? RT_SAMPLE_FIRST : 0u) |
                                                      (last ? RT_SAMPLE_LAST : 0u) |
                                                      (unsettled ? RT_SAMPLE_UNSETTLED : 0u);
                    device_.batch.add(pipeline, deviceScene,
                                      pushConstants<Row>(rows, levels[level][k], sampleFlags), report_);
                }
            if (levels.size() > 1 && !how.inOne)
                device_.batch.add(pipeline, deviceScene,
                                  pushConstants<Row>(rows, {}, RT_SAMPLE_LIST | RT_SAMPLE_RESOLVE), report_);
            device_.batch.submit(report_);
            const Timer readTimer;
            const auto* pixels = static_cast<const std::uint32_t*>(deviceScene.pixels.read());
            for (std::size_t i = 0; i < count; ++i)
                take(pixels[i], gpu::unpackPosition(entries[i]), left, tracedAgain);
            report_.readbackMs += readTimer.milliseconds();
        }
    }

    // Pixels traced whole on the CPU with the same samples: the same bytes without the
    // device's loop limit, or the plan's second pass where the policy keeps it off the device.
    // Their rays count too, beside what the device spent on them before it gave up.
    template <class CpuRun>
    void finishOnCpu(const std::vector<std::uint32_t>& positions, const SampleLevels& levels,
                     const CpuRun& cpuRun, const std::string& why) {
        if (positions.empty()) return;
        report_.pixelsOnCpu[why] += positions.size();
        const Timer timer;
        // Every core once there are more than 1024 samples to trace (a pixel adaptive sampling
        // refines takes 9 at least), one thread below that, where starting a thread would cost
        // more than it saves.
        const std::size_t samples = positions.size() * leastSamples(levels);
        const unsigned threads = samples > 1024 ? threadsOrEveryCore(0) : 1u;
        // Primary rays alone: the device's part of these pixels' rays is not counted.
        report_.primaryRays += cpu::parallelFor(positions.size(), threads, [&](std::size_t i) {
            const glm::uvec2 at = gpu::unpackPosition(positions[i]);
            return cpuRun(cpu::PixelRun{.first = at,
                                        .count = 1,
                                        .rgb = &job_.image.pixels[job_.indexOf(at)],
                                        .flags = &job_.flags[job_.indexOf(at)]},
                          levels);
        }).primary;
        report_.traceMs += timer.milliseconds();
    }

    GpuDevice& device_;
    Context& context_;
    RenderJob& job_;
    RenderReport& report_;
    const Sampling& sampling_;
};

}  // namespace

void renderOnGpu(GpuDevice& device, RenderJob& job) { GpuRenderJob(device, job).run(); }

}  // namespace rt::vulkan
