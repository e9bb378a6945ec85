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
unsigned lavapipeThreads(const Backend& backend, const PeerOptions&) {
    if (!backend.deviceName().starts_with("llvmpipe")) return 0;
    if (const char* threads = std::getenv("LP_NUM_THREADS")) return unsigned(std::atoi(threads));
    return cores();
}

// The tutorial's algorithm on one thread, counting its sphere tests.
class TutorialBackend final : public Backend {
public:
    std::string name() const override { return "tutorial"; }
    std::string deviceName() const override { return "CPU, 1 thread"; }
    std::string driverName() const override { return "the tutorial's C++ (bench/peers/tutorial_peer.cpp)"; }

protected:
    // The whole image, whose rows the job asked for are kept.
    void renderRows(RenderJob& job) override {
        const Timer timer;
        const Image image = peers::renderTutorial(job.scene(), &job.report.sphereTests);
        job.report.traceMs += timer.milliseconds();
        job.image.copyRows(image, job.rows.first, job.rows.count, 0);
        job.report.primaryRays += std::uint64_t(image.width) * std::uint64_t(image.height);
    }
};

#ifdef RT_HAVE_EMBREE
// Embree 3 on every core; building its BVH is part of the render's wall time, not of its
// trace time (this program's GPU trace time leaves out its BVH build too).
class EmbreeBackend final : public Backend {
public:
    explicit EmbreeBackend(unsigned threads) : threads_(threads ? threads : cores()) {}
    std::string name() const override { return "embree"; }
    std::string deviceName() const override {
        return "CPU, " + std::to_string(threads_) + " thread" + (threads_ == 1 ? "" : "s");
    }
    std::string driverName() const override {
        return "Embree " RTC_VERSION_STRING;
    }

protected:
    void renderRows(RenderJob& job) override {
        const peers::EmbreePeer peer(job.scene());
        const Timer trace;
        const Image image = peer.render(threads_);
        job.report.traceMs += trace.milliseconds();
        job.image.copyRows(image, job.rows.first, job.rows.count, 0);
        job.report.primaryRays += std::uint64_t(image.width) * std::uint64_t(image.height);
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
             return makeBackend({.kind = BackendKind::gpu, .device = o.device, .validation = o.validation});
         },
         .threads = lavapipeThreads},
        {.name = "cpu",
         .summary = "this program's CPU backend, the kernel's C++ twin",
         .make = [](const PeerOptions& o) {
             return makeBackend({.kind = BackendKind::cpu, .threads = o.threads});
         },
         .threads = [](const Backend&, const PeerOptions& o) { return o.threads ? o.threads : cores(); }},
        {.name = "tutorial",
         .summary = "the tutorial's algorithm as plain C++ on one thread",
         .make = [](const PeerOptions&) -> std::unique_ptr<Backend> { return std::make_unique<TutorialBackend>(); },
         .threads = [](const Backend&, const PeerOptions&) { return 1u; },
         .ownArithmetic = true},
#ifdef RT_HAVE_EMBREE
        {.name = "embree",
         .summary = "Intel Embree 3, its sphere primitive and occlusion rays, on every core",
         .make = [](const PeerOptions& o) -> std::unique_ptr<Backend> {
             return std::make_unique<EmbreeBackend>(o.threads);
         },
         .threads = [](const Backend&, const PeerOptions& o) { return o.threads ? o.threads : cores(); },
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
