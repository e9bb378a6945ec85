#include "render/backend.h"

#include "cpu/cpu_backend.h"
#include "vulkan/gpu_backend.h"

#include "base/errors.h"
#include "base/timer.h"
#include "render/method_report.h"

#include <algorithm>

#include <string>

namespace rt {

Rows resolveRows(const Rows& rows, int height) {
    if (rows.count == 0 && rows.first == 0) return {0, height};
    if (rows.first < 0 || rows.count < 1 || rows.first > height - rows.count || rows.marginBelow < 0 ||
        rows.marginAbove < 0 || rows.marginBelow + rows.marginAbove >= rows.count)
        throw InputError("rows " + std::to_string(rows.first) + " + " + std::to_string(rows.count) +
                         " are not inside an image " + std::to_string(height) + " rows tall");
    return rows;
}

RenderReport& RenderReport::operator+=(const RenderReport& other) {
    pipelineMs += other.pipelineMs;
    renderMs += other.renderMs;
    readbackMs += other.readbackMs;
    traceMs += other.traceMs;
    primaryRays += other.primaryRays;
    raysTraced += other.raysTraced;
    refinedPixels += other.refinedPixels;
    tileWorkgroups += other.tileWorkgroups;
    backgroundWorkgroups += other.backgroundWorkgroups;
    method = other.method;
    tally.pixels += other.tally.pixels;
    tally.uncertain += other.tally.uncertain;
    tally.traced64 += other.tally.traced64;
    tally.capped += other.tally.capped;
    for (const auto& [why, pixels] : other.pixelsOnCpu) pixelsOnCpu[why] += pixels;
    for (const std::string& note : other.notes)
        if (std::find(notes.begin(), notes.end(), note) == notes.end()) notes.push_back(note);
    return *this;
}

Image Backend::render(const Scene& scene, const RenderSettings& settings, RenderReport& report) {
    const PreparedScene prepared(scene, settings.method, settings.accel);
    return render(prepared, settings, report);
}

Image Backend::render(const PreparedScene& prepared, const RenderSettings& settings,
                      RenderReport& report) {
    if (prepared.method != settings.method || prepared.accel != settings.accel)
        throw RuntimeError("a scene prepared for one method rendered with another");
    const Timer timer;
    const double before = report.pipelineMs + report.readbackMs;
    const Rows rows = resolveRows(settings.rows, prepared.scene.height);
    RenderJob job{.prepared = prepared,
                  .settings = settings,
                  .rows = rows,
                  .image = Image(prepared.scene.width, rows.count),
                  .flags = std::vector<std::uint8_t>(std::size_t(prepared.scene.width) * std::size_t(rows.count)),
                  .report = report};
    report.notes.push_back(prepared.accelerationNote);
    renderRows(job);
    // What is not compiling kernels or reading back: upload, trace, wait.
    report.renderMs += timer.milliseconds() - (report.pipelineMs + report.readbackMs - before);
    tallyPixels(settings.method, job.flags, job.image.width, rows, report);
    return std::move(job.image);
}

std::unique_ptr<Backend> makeBackend(const BackendOptions& options) {
    if (options.kind == BackendKind::cpu) return makeCpuBackend(options.threads);
    return makeGpuBackend(options);
}

}  // namespace rt
