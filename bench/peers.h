// What raytrace-bench compares: each peer is a way to render, a backend of this program or
// another ray tracer (bench/peers/), as a Renderer. Adding a peer adds one row to allPeers().
#pragma once

#include "renderer.h"

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace rt::bench {

struct PeerOptions {
    std::optional<std::string> device;  // the GPU, as raytrace --device takes it
    unsigned threads = 0;               // CPU threads; 0: every core
    bool validation = false;
};

struct Peer {
    std::string name;
    std::string summary;
    std::function<std::unique_ptr<Renderer>(const PeerOptions&)> make;
    // The threads it computes on, for the CSV; 0 where that is not known (a real GPU).
    std::function<unsigned(const Renderer&, const PeerOptions&)> threads;
    // Another ray tracer (tutorial, embree): its own arithmetic and one ray per pixel, so it
    // runs once a scene, without this program's methods, samplings or acceleration choice.
    bool ownArithmetic = false;
};

const std::vector<Peer>& allPeers();  // those this build has: embree where Embree was found
std::vector<std::string> defaultPeers();
const Peer& peerNamed(const std::string& name);  // InputError listing the known names

// Whose images every error is measured against: the CPU backend, whose arithmetic is the
// C++ compiler's and so the same on every machine.
inline constexpr const char* referencePeer = "cpu";
// The tutorial's own code, on one thread: what the one-thread cases render in turn with.
inline constexpr const char* tutorialPeer = "tutorial";

}  // namespace rt::bench
