#include "peers.h"

#include "base/errors.h"
#include "peers/tutorial_peer.h"
#include "base/timer.h"
#ifdef RT_HAVE_EMBREE
#include "peers/embree_peer.h"

#include <embree3/rtcore_config.h>
#endif

#include <cstdlib>
#include <thread>

namespace rt::bench {

namespace {

unsigned cores() { return std::max(1u, std::thread::hardware_concurrency()); }

// lavapipe runs its shaders on LP_NUM_THREADS threads, by default one per core.
unsigned lavapipeThreads(const Renderer& backend, const PeerOptions&) {
    if (!backend.deviceName().starts_with("llvmpipe")) return 0;
    if (const char* threads = std::getenv("LP_NUM_THREADS")) return unsigned(std::atoi(threads));
    return cores();
}

// The tutorial's algorithm on one thread, counting its sphere tests.
class TutorialRenderer final : public Renderer {
public:
    RenderRecord render(const Scene& scene, const RenderChoice&) override {
        const Timer timer;
        RenderRecord record;
        record.image = peers::renderTutorial(scene, &record.sphereTests);
        record.wallMs = record.traceMs = timer.milliseconds();
        record.primaryRays = std::uint64_t(scene.width) * std::uint64_t(scene.height);
        return record;
    }
    std::string deviceName() const override { return "CPU, 1 thread"; }
    std::string driverName() const override { return "the tutorial's C++ (bench/peers/tutorial_peer.cpp)"; }
};

#ifdef RT_HAVE_EMBREE
// Embree 3 on every core; building its BVH is part of the render's wall time, not of its
// trace time (this program's GPU trace time leaves out its BVH build too).
class EmbreeRenderer final : public Renderer {
public:
    explicit EmbreeRenderer(unsigned threads) : threads_(threads ? threads : cores()) {}
    RenderRecord render(const Scene& scene, const RenderChoice&) override {
        const Timer timer;
        const peers::EmbreePeer peer(scene);
        RenderRecord record;
        record.buildMs = timer.milliseconds();
        const Timer trace;
        record.image = peer.render(threads_);
        record.traceMs = trace.milliseconds();
        record.wallMs = timer.milliseconds();
        record.primaryRays = std::uint64_t(scene.width) * std::uint64_t(scene.height);
        return record;
    }
    std::string deviceName() const override {
        return "CPU, " + std::to_string(threads_) + " thread" + (threads_ == 1 ? "" : "s");
    }
    std::string driverName() const override {
        return "Embree " RTC_VERSION_STRING;
    }

private:
    unsigned threads_;
};
#endif

}  // namespace

std::vector<std::string> defaultPeers() {
    std::vector<std::string> names;
    for (const Peer& peer : allPeers()) names.push_back(peer.name);
    return names;
}

const std::vector<Peer>& allPeers() {
    static const std::vector<Peer> peers{
        {.name = "gpu",
         .summary = "this program's Vulkan compute kernel",
         .make = [](const PeerOptions& o) {
             return backendRenderer(
                 makeBackend({.kind = BackendKind::gpu, .device = o.device, .validation = o.validation}));
         },
         .threads = lavapipeThreads},
        {.name = "cpu",
         .summary = "this program's CPU backend, the kernel's C++ twin",
         .make = [](const PeerOptions& o) {
             return backendRenderer(makeBackend({.kind = BackendKind::cpu, .threads = o.threads}));
         },
         .threads = [](const Renderer&, const PeerOptions& o) { return o.threads ? o.threads : cores(); }},
        {.name = "tutorial",
         .summary = "the tutorial's algorithm as plain C++ on one thread",
         .make = [](const PeerOptions&) -> std::unique_ptr<Renderer> { return std::make_unique<TutorialRenderer>(); },
         .threads = [](const Renderer&, const PeerOptions&) { return 1u; },
         .ownArithmetic = true},
#ifdef RT_HAVE_EMBREE
        {.name = "embree",
         .summary = "Intel Embree 3, its sphere primitive and occlusion rays, on every core",
         .make = [](const PeerOptions& o) -> std::unique_ptr<Renderer> {
             return std::make_unique<EmbreeRenderer>(o.threads);
         },
         .threads = [](const Renderer&, const PeerOptions& o) { return o.threads ? o.threads : cores(); },
         .ownArithmetic = true},
#endif
    };
    return peers;
}

const Peer& peerNamed(const std::string& name) {
    std::string known;
    for (const Peer& peer : allPeers()) {
        if (peer.name == name) return peer;
        known += (known.empty() ? "" : ", ") + peer.name;
    }
#ifndef RT_HAVE_EMBREE
    if (name == "embree")
        throw InputError("peer 'embree' is not built: CMake found no Embree 3 (libembree-dev)");
#endif
    throw InputError("unknown peer '" + name + "' (known: " + known + ")");
}

}  // namespace rt::bench
