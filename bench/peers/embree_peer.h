// The ray tracer a CPU user would pick instead, called as an Embree expert would call it:
// Intel Embree 3's sphere primitive in a BVH of build quality high; packets (rtcIntersect8,
// rtcOccluded8; 4 where Embree has no native 8) for the primary rays, the reflections and
// every shadow ray; the machine's own ISA (AVX-512 here); flush-to-zero and
// denormals-are-zero; TBB limited to the bench's threads; 8 x 8 tiles. It traces the
// tutorial's algorithm (rays from z = -1000 that give up at t = 2000, t > 0.1, at most ten
// bounces) in the tutorial's own floats: the same bytes on the default scene; elsewhere
// Embree's sphere test, free of the tutorial's cancellation, is the difference (measured in
// docs/performance.md; the bench reports its error against the reference as for any peer).
#pragma once

#include "image/image.h"
#include "scene/scene.h"

#include <memory>
#include <string>

namespace rt::peers {

struct EmbreeOptions {
    unsigned threads = 1;
    // Rays in packets of the native width; false: every ray alone (rtcIntersect1,
    // rtcOccluded1), the peer `embree-single`, for comparison.
    bool packets = true;
    // With packets: the reflected rays and their shadows in packets too, else alone once the
    // first hit has scattered them. Measured (docs/performance.md): packets win.
    bool packetReflections = true;
    int packetWidth = 0;  // 4, 8 or 16; 0: 8 where Embree has it natively (the fastest, measured)
};

struct EmbreeRender {
    Image image;
    double buildMs = 0;  // the scene's BVH, built anew for each render
    double traceMs = 0;
};

class EmbreePeer {
public:
    explicit EmbreePeer(const EmbreeOptions& options);  // the device and its threads: set-up
    ~EmbreePeer();
    EmbreePeer(const EmbreePeer&) = delete;
    EmbreePeer& operator=(const EmbreePeer&) = delete;

    EmbreeRender render(const Scene& scene) const;
    std::string description() const;  // "Embree 3.13.5, avx512, 16-wide packets"

    struct State;

private:
    std::unique_ptr<State> state_;
};

}  // namespace rt::peers
