// Runs the cases of a plan in this process: one backend per peer, created once; each case a
// warm-up render and then the repeats of the plan's RepeatRule. Also estimates, from a probe
// render per peer and method, how long each case will take.
#pragma once

#include "measurement.h"
#include "peers.h"
#include "plan.h"

#include <map>
#include <memory>
#include <string>
#include <utility>

namespace rt::bench {

class Runner {
public:
    Runner(const Plan& plan, PeerOptions options);

    // Renders a small probe scene twice on every peer and method the plan uses: the first
    // render's one-off costs, the second's speed for estimateSeconds(); and each scene that
    // is sampled adaptively once, to see how many pixels it will refine.
    void calibrate();
    double estimateSeconds(const BenchCase& c) const;
    Measurement run(const BenchCase& c);

private:
    struct OneOff {
        double pipelineMs = 0, firstDispatchMs = 0;
        double secondsPerWork = 0, secondsPerDispatch = 0;
    };
    struct PeerState {
        std::unique_ptr<Renderer> renderer;
        double setupMs = 0;
        std::map<Method, OneOff> methods;
    };
    // One renderer per peer and thread count: a case's own threads (BenchCase::threads) get
    // their own.
    PeerState& peer(const std::string& name, unsigned threads = 0);
    PeerOptions optionsFor(unsigned threads) const;
    double raysPerPixel(const BenchCase& c) const;  // measured for adaptive by calibrate()
    double onceSeconds(const BenchCase& c) const;    // one render of the case, estimated
    const Image* reference(std::size_t scene, const std::string& key) const;

    const Plan& plan_;
    PeerOptions options_;
    std::map<std::pair<std::string, unsigned>, PeerState> peers_;
    std::map<std::pair<std::size_t, std::string>, Image> references_;
    std::map<std::pair<std::size_t, float>, double> adaptiveRays_;  // (scene, threshold)
};

}  // namespace rt::bench
