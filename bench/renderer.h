// What raytrace-bench renders with. Every peer is a Renderer: this program's backends through
// backendRenderer(), other ray tracers (bench/peers/) directly. Unlike rt::Backend, a Renderer
// always renders the whole image (the bench never asks for rows), and it reports what the
// bench measures (RenderRecord) rather than what --stats prints.
#pragma once

#include "measurement.h"
#include "render/backend.h"

#include <memory>
#include <string>

namespace rt::bench {

// What a case asks of a peer. A peer of its own arithmetic (tutorial, embree) has one way to
// render and ignores all three.
struct RenderChoice {
    Method method = Method::seed;
    Accel accel = Accel::automatic;
    Sampling sampling;
};

class Renderer {
public:
    virtual ~Renderer() = default;
    virtual RenderRecord render(const Scene& scene, const RenderChoice& choice) = 0;
    virtual std::string deviceName() const = 0;  // what computes
    virtual std::string driverName() const = 0;  // how: the driver, library and its version
    // The GPU backend's device quirks (host/vulkan/device_quirks.h); null for the others.
    virtual const vulkan::DeviceQuirks* quirks() const { return nullptr; }
};

// One of this program's backends as a peer.
std::unique_ptr<Renderer> backendRenderer(std::unique_ptr<Backend> backend);

}  // namespace rt::bench
