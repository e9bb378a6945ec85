#include "peers.h"

#include "errors.h"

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

}  // namespace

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
    };
    return peers;
}

const Peer& peerNamed(const std::string& name) {
    std::string known;
    for (const Peer& peer : allPeers()) {
        if (peer.name == name) return peer;
        known += (known.empty() ? "" : ", ") + peer.name;
    }
    throw InputError("unknown peer '" + name + "' (known: " + known + ")");
}

}  // namespace rt::bench
