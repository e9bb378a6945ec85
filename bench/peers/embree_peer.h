// The ray tracer a CPU user would pick instead: Intel Embree 3 with its built-in sphere
// primitive, occlusion queries for shadows, and the reference's reflection loop, on every core.
// Its arithmetic is Embree's own (single precision, an epsilon to leave a surface), so the
// benchmark reports its error against the reference beside its time.
#pragma once

#include "image/image.h"
#include "scene/scene.h"

#include <memory>

namespace rt::peers {

class EmbreePeer {
public:
    explicit EmbreePeer(const Scene& scene);  // builds Embree's BVH: the peer's set-up
    ~EmbreePeer();
    EmbreePeer(const EmbreePeer&) = delete;
    EmbreePeer& operator=(const EmbreePeer&) = delete;

    Image render(unsigned threads) const;

    struct State;

private:
    std::unique_ptr<State> state_;
};

}  // namespace rt::peers
