#include "peers.h"

#include "base/errors.h"
#include "peers/tutorial_peer.h"
#include "vulkan/device_quirks.h"
#include "base/timer.h"

#ifdef RT_HAVE_EMBREE
#include "peers/embree_peer.h"
#endif

#include <cstdlib>
#include <thread>

namespace rt::bench {

namespace {

unsigned cores() { return std::max(1u, std::thread::hardware_concurrency()); }

// A device on this machine's CPU (lavapipe) runs its shaders on LP_NUM_THREADS threads, by
// default one per core; a real GPU's are not counted.
unsigned lavapipeThreads(const Renderer& renderer, const PeerOptions&) {
    if (!renderer.quirks() || !renderer.quirks()->hostCpu) return 0;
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
// Embree 3 (bench/peers/embree_peer.h). Its BVH is built within each render, reported apart
// (build_ms) and left out of the trace time, as this program's GPU trace time leaves out its
// BVH build too.
class EmbreeRenderer final : public Renderer {
public:
    explicit EmbreeRenderer(const peers::EmbreeOptions& options) : peer_(options), threads_(options.threads) {}
    RenderRecord render(const Scene& scene, const RenderChoice&) override {
        peers::EmbreeRender render = peer_.render(scene);
        return {.image = std::move(render.image),
                .traceMs = render.traceMs,
                .wallMs = render.buildMs + render.traceMs,
                .buildMs = render.buildMs,
                .primaryRays = std::uint64_t(scene.width) * std::uint64_t(scene.height)};
    }
    std::string deviceName() const override {
        return "CPU, " + std::to_string(threads_) + " thread" + (threads_ == 1 ? "" : "s");
    }
    std::string driverName() const override { return peer_.description(); }

private:
    peers::EmbreePeer peer_;
    unsigned threads_;
};

std::unique_ptr<Renderer> makeEmbree(const PeerOptions& o, bool packets) {
    return std::make_unique<EmbreeRenderer>(
        peers::EmbreeOptions{.threads = o.threads ? o.threads : cores(), .packets = packets});
}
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
        {.name = tutorialPeer,
         .summary = "the tutorial's algorithm as plain C++ on one thread",
         .make = [](const PeerOptions&) -> std::unique_ptr<Renderer> { return std::make_unique<TutorialRenderer>(); },
         .threads = [](const Renderer&, const PeerOptions&) { return 1u; },
         .ownArithmetic = true},
#ifdef RT_HAVE_EMBREE
        {.name = "embree",
         .summary = "Intel Embree 3 as an expert calls it: native-width packets, BVH quality high, FTZ/DAZ, 8x8 tiles",
         .make = [](const PeerOptions& o) { return makeEmbree(o, true); },
         .threads = [](const Renderer&, const PeerOptions& o) { return o.threads ? o.threads : cores(); },
         .ownArithmetic = true},
        {.name = "embree-single",
         .summary = "the same Embree peer with every ray alone (rtcIntersect1, rtcOccluded1)",
         .make = [](const PeerOptions& o) { return makeEmbree(o, false); },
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
