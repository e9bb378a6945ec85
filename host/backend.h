// What a backend is: something that turns a scene into an image with a given method.
// The CLI, the tests, the benchmark and the preview all render through this.
#pragma once

#include "image/image.h"
#include "method.h"
#include "scene/prepare.h"
#include "scene/scene.h"
#include "supersampling.h"

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace rt {

// What to render, beyond the scene: everything a user can choose per image.
struct RenderSettings {
    Method method = Method::seed;
    Accel accel = Accel::automatic;
    Sampling sampling;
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
    std::uint64_t refinedPixels = 0;  // adaptive sampling: pixels given more than one ray
    std::uint64_t sphereTests = 0;    // ray-sphere tests, where a renderer counts them (the
                                      // bench's tutorial peer): 0 where it does not
    std::vector<std::string> notes;
};

class Backend {
public:
    virtual ~Backend() = default;
    virtual Image render(const Scene& scene, const RenderSettings& settings,
                         RenderReport& report) = 0;
    virtual std::string name() const = 0;        // "gpu" or "cpu"
    virtual std::string deviceName() const = 0;  // what runs the kernel
    virtual std::string driverName() const = 0;
};

enum class BackendKind { gpu, cpu };

struct BackendOptions {
    BackendKind kind = BackendKind::gpu;
    std::optional<std::string> device;  // GPU: an index from --list-devices or part of a name
    bool validation = false;            // GPU: Khronos validation layer; any message is an error
    bool thoroughValidation = false;    // GPU: also sync, GPU-assisted, best practices (implies validation)
    unsigned threads = 0;               // CPU: 0 means every core
    int maxTilePixels = 0;              // GPU: pixels a dispatch draws at most; 0: 4 Mi
};

// Creating a GPU backend is the "setup" phase: instance, device, queue.
std::unique_ptr<Backend> makeBackend(const BackendOptions& options);

}  // namespace rt
