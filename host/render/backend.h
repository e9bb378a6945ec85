// What a backend is: something that turns a scene into an image with a given method.
// The CLI, the tests, the benchmark and the preview all render through this.
#pragma once

#include "image/image.h"
#include "render/method.h"
#include "render/prepared_scene.h"
#include "scene/prepare.h"
#include "scene/scene.h"
#include "render/supersampling.h"

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace rt {

// Which rows of the image to render: y = first ... first + count - 1 (count 0: all of them).
// The image a backend returns holds just those rows, its row 0 being y = first; each pixel is
// the very pixel of the whole image (host/render/band_render.h streams an image so, band by band).
// Adaptive sampling decides from the rows it has: a band's first and last rows lack their
// neighbours outside it, which renderInBands() gives it as a row of margin on each side.
struct Rows {
    int first = 0;
    int count = 0;
    // Of those, rows at the top and bottom that are rendered for their neighbours' sake but
    // not counted in the report's tally (renderInBands() drops them).
    int marginBelow = 0, marginAbove = 0;
};

// What to render, beyond the scene: everything a user can choose per image.
struct RenderSettings {
    Method method = Method::seed;
    Accel accel = Accel::automatic;
    Sampling sampling;
    Rows rows;
};

// The rows `rows` stands for in an image `height` tall; throws InputError outside it.
Rows resolveRows(const Rows& rows, int height);

// The pixels the reference methods flag, counted the same way by both backends
// (host/render/method_report.h): of `pixels`, those float was unsure of, those traced in double, those
// whose reflections reached the bounce cap.
struct PixelTally {
    std::uint64_t pixels = 0, uncertain = 0, traced64 = 0, capped = 0;
    friend bool operator==(const PixelTally&, const PixelTally&) = default;
};

// What one render did. Milliseconds of each phase (0 for a phase a backend does not have),
// and notes on what the backend chose and why, for --stats.
struct RenderReport {
    double pipelineMs = 0;  // kernel preparation, once per method and backend
    double renderMs = 0;    // upload, trace, wait
    double readbackMs = 0;  // from the device's buffer into the Image
    // The tracing alone, inside renderMs: GPU timestamps around the dispatches on the GPU
    // backend (the steady clock where the device has none), plus the host's share of adaptive
    // sampling; the steady clock around the pixel loops on the CPU backend. What
    // raytrace-bench compares.
    double traceMs = 0;
    std::uint64_t primaryRays = 0;    // sample positions traced, counted by the kernel
    // Every ray traced: primary, reflected and shadow rays (host/cpu/ray_count.h). Counted where
    // the CPU twin renders the whole job (the CPU backend, or a GPU job its device cannot run);
    // 0 where the kernel traced, which counts primary rays only.
    std::uint64_t raysTraced = 0;
    std::uint64_t refinedPixels = 0;  // adaptive sampling: pixels given more than one ray
    // The GPU's tile dispatches: their 8 x 8 workgroups, and those of them left out as
    // background (host/vulkan/tile_list.h).
    std::uint64_t tileWorkgroups = 0, backgroundWorkgroups = 0;
    std::vector<std::string> notes;  // what the backend chose, and why
    Method method = Method::seed;    // and its counts, which renderNotes() words
    PixelTally tally;
    std::map<std::string, std::uint64_t> pixelsOnCpu;  // why: pixels the GPU left to its CPU twin

    // Adds another render's phases, rays and counts (the bands of one image); each distinct
    // note once.
    RenderReport& operator+=(const RenderReport& other);
};

// The notes, then the counts in words: what --stats prints. Kept apart until then so that the
// bands of one image add up (host/render/band_render.h).
std::vector<std::string> renderNotes(const RenderReport& report);

// One render in progress, made by Backend::render() and handed to the backend's own job: the
// prepared scene, the settings, the rows, the image and each pixel's final flags (both hold just
// the rows being rendered), and the report.
struct RenderJob {
    const PreparedScene& prepared;
    const RenderSettings& settings;
    Rows rows;
    Image image;
    std::vector<std::uint8_t> flags;
    RenderReport& report;

    const Scene& scene() const { return prepared.scene; }
    // Where pixel `at` of the whole image lies in image.pixels and flags.
    std::size_t indexOf(glm::uvec2 at) const {
        return std::size_t(at.y - unsigned(rows.first)) * std::size_t(image.width) + at.x;
    }
};

namespace vulkan {
struct DeviceQuirks;
}

class Backend {
public:
    virtual ~Backend() = default;
    // Prepares the scene for settings.method and settings.accel, then renders settings.rows.
    Image render(const Scene& scene, const RenderSettings& settings, RenderReport& report);
    // A scene prepared once, for an image in bands: settings.method and accel must be its own.
    Image render(const PreparedScene& prepared, const RenderSettings& settings, RenderReport& report);

    virtual std::string name() const = 0;        // "gpu" or "cpu"
    virtual std::string deviceName() const = 0;  // what runs the kernel
    virtual std::string driverName() const = 0;
    // What was measured of the device when it opened; null for the CPU backend.
    virtual const vulkan::DeviceQuirks* quirks() const { return nullptr; }

protected:
    // Fills job.image and job.flags (already sized to job.rows) and adds the backend's phases,
    // rays and notes to job.report. render() around it times, resolves rows and tallies.
    virtual void renderRows(RenderJob& job) = 0;
};

enum class BackendKind { gpu, cpu };

struct BackendOptions {
    BackendKind kind = BackendKind::gpu;
    std::optional<std::string> device;  // GPU: an index from --list-devices or part of a name
    bool validation = false;            // GPU: Khronos validation layer; any message is an error
    bool thoroughValidation = false;    // GPU: also sync, GPU-assisted, best practices (implies validation)
    unsigned threads = 0;               // CPU: 0 means every core
    int maxTilePixels = 0;              // GPU: pixels a dispatch draws at most; 0: 4 Mi
    // GPU: how many of a pixel's samples one invocation traces (RT_SAMPLE_GRID, a grid's, or
    // RT_SAMPLE_ADAPTIVE, adaptive sampling's refine pass: in chunks of this many); 1 is one
    // dispatch a sample. By default all where the device has no loop limit, else as many as fit
    // its loop budget by the kernel's bound. Forced, the loop budget still holds on a device
    // with a limit (the tests take these paths so on lavapipe 22.3).
    std::optional<int> samplesPerInvocation;
};

// Creating a GPU backend is the "setup" phase: instance, device, queue.
std::unique_ptr<Backend> makeBackend(const BackendOptions& options);

}  // namespace rt
