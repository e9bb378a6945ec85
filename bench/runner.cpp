#include "runner.h"

#include "base/errors.h"
#include "scene/random_scene.h"
#include "render/supersampling.h"
#include "base/timer.h"

#include <algorithm>
#include <cmath>
#include <fstream>

namespace rt::bench {

namespace {

// The key of a reference image: its sampling, with adaptive's threshold.
std::string samplingKey(const Sampling& s) {
    return s.adaptive ? "adaptive@" + std::to_string(s.threshold) : samplingName(s);
}

// A unit of work for the estimate: a primary ray against every sphere, plus a fixed share for
// the shading and the pixel.
double work(const Scene& scene, double raysPerPixel) {
    return double(scene.width) * double(scene.height) * raysPerPixel *
           (double(scene.spheres.size()) + 4);
}

double dispatches(const Sampling& s) {
    return s.adaptive ? 2.0 + 81 : double(samplesPerPixel(s));
}

double loadAverage() {
    double load = 0;
    std::ifstream("/proc/loadavg") >> load;
    return load;
}

double median(std::vector<double> values) {
    std::sort(values.begin(), values.end());
    const std::size_t n = values.size();
    return n % 2 ? values[n / 2] : (values[n / 2 - 1] + values[n / 2]) / 2;
}

}  // namespace

Runner::Runner(const Plan& plan, PeerOptions options) : plan_(plan), options_(std::move(options)) {}

PeerOptions Runner::optionsFor(unsigned threads) const {
    PeerOptions options = options_;
    if (threads) options.threads = threads;
    return options;
}

Runner::PeerState& Runner::peer(const std::string& name, unsigned threads) {
    auto found = peers_.find({name, threads});
    if (found != peers_.end()) return found->second;
    const Timer setup;
    std::unique_ptr<Renderer> renderer = peerNamed(name).make(optionsFor(threads));
    return peers_.emplace(std::pair{name, threads}, PeerState{std::move(renderer), setup.milliseconds(), {}})
        .first->second;
}

double Runner::raysPerPixel(const BenchCase& c) const {
    if (!c.sampling.adaptive) return samplesPerPixel(c.sampling);
    return adaptiveRays_.at({c.scene, c.sampling.threshold});
}

void Runner::calibrate() {
    const Scene probe = randomScene({.seed = 2, .spheres = 64, .width = 160, .height = 120});
    const Scene tiny = randomScene({.seed = 2, .spheres = 1, .width = 8, .height = 8});
    for (const BenchCase& c : plan_.cases) {
        PeerState& state = peer(c.peer, c.threads);
        if (state.methods.contains(c.method)) continue;
        const RenderChoice one{.method = c.method};
        const RenderRecord first = state.renderer->render(probe, one);
        const RenderRecord second = state.renderer->render(probe, one);
        const RenderRecord overhead = state.renderer->render(tiny, {.method = c.method, .sampling = {.gridSize = 4}});
        state.methods[c.method] = {
            .pipelineMs = first.pipelineMs,
            .firstDispatchMs = std::max(0.0, first.traceMs - second.traceMs),
            .secondsPerWork = second.traceMs / 1000 / work(probe, 1),
            .secondsPerDispatch = overhead.traceMs / 1000 / 16,
        };
    }
    // Adaptive sampling's cost depends on how many pixels it refines: the reference peer's
    // one-ray image says, and a refined pixel takes 50 rays on average (10 or 82; measured:
    // 41 on the default scene, 61 on 512 random spheres).
    std::map<std::size_t, Image> oneRay;
    for (const BenchCase& c : plan_.cases) {
        if (!c.sampling.adaptive || adaptiveRays_.contains({c.scene, c.sampling.threshold})) continue;
        const Scene& scene = plan_.scenes[c.scene].scene;
        if (!oneRay.contains(c.scene))
            oneRay[c.scene] = peer(referencePeer).renderer->render(scene, {.method = referenceMethod()}).image;
        const double refined = double(pixelsToRefine(oneRay[c.scene], c.sampling.threshold).size()) /
                               (double(scene.width) * double(scene.height));
        adaptiveRays_[{c.scene, c.sampling.threshold}] = 1 + 50 * refined;
    }
}

double Runner::onceSeconds(const BenchCase& c) const {
    const OneOff& o = peers_.at({c.peer, c.threads}).methods.at(c.method);
    return o.secondsPerWork * work(plan_.scenes[c.scene].scene, raysPerPixel(c)) +
           o.secondsPerDispatch * dispatches(c.sampling);
}

// A render estimated this long needs no warm-up: calibrate() built its pipeline, and caches
// are nothing beside it.
constexpr double ownWarmUpSeconds = 10;

double Runner::estimateSeconds(const BenchCase& c) const {
    const double once = onceSeconds(c);
    const BenchCase oneRay{.group = c.group, .scene = c.scene, .peer = c.peer, .method = c.method};
    const double warmUp = once > ownWarmUpSeconds ? 0 : onceSeconds(oneRay);
    // A repeat is the case's render and, where it has one, its versus peer's render before it
    // (where calibrate() timed that peer's method): run()'s clock holds both.
    double pair = once;
    if (const auto found = peers_.find({c.versus, 0}); !c.versus.empty() && found != peers_.end() &&
                                                      found->second.methods.contains(c.versusMethod))
        pair += onceSeconds({.group = c.group, .scene = c.scene, .peer = c.versus, .method = c.versusMethod});
    const RepeatRule& r = plan_.repeat;
    const double runs = std::clamp(std::ceil(r.minSeconds / std::max(pair, 1e-9)), double(r.minRuns),
                                   double(std::max(r.minRuns, r.maxRuns)));
    return warmUp + runs * pair;
}

const Image* Runner::reference(std::size_t scene, const std::string& key) const {
    const auto found = references_.find({scene, key});
    return found == references_.end() ? nullptr : &found->second;
}

Measurement Runner::run(const BenchCase& c) {
    PeerState& state = peer(c.peer, c.threads);
    Renderer& renderer = *state.renderer;
    const Scene& scene = plan_.scenes[c.scene].scene;
    const RenderChoice choice{.method = c.method, .accel = c.accel, .sampling = c.sampling};
    const double load = loadAverage();
    if (onceSeconds(c) <= ownWarmUpSeconds)
        renderer.render(scene, {.method = c.method, .accel = c.accel});  // caches, the JIT

    // The versus peer renders before each of the case's renders, so that each pair sees the
    // same load; its own case (another row) keeps its repeats apart.
    Renderer* versus = c.versus.empty() ? nullptr : peer(c.versus).renderer.get();
    const RenderChoice versusChoice{.method = c.versusMethod};
    if (versus) versus->render(scene, versusChoice);  // its caches warm as the case's are
    std::vector<double> traces, walls, builds, ratios;
    RenderRecord last;
    double elapsed = 0;
    const RepeatRule& rule = plan_.repeat;
    while (int(traces.size()) < rule.minRuns ||
           (elapsed < rule.minSeconds && int(traces.size()) < rule.maxRuns)) {
        const Timer timer;
        const double versusMs = versus ? versus->render(scene, versusChoice).traceMs : 0;
        last = renderer.render(scene, choice);
        elapsed += timer.milliseconds() / 1000;
        traces.push_back(last.traceMs);
        walls.push_back(last.wallMs);
        builds.push_back(last.buildMs);
        if (versus) ratios.push_back(last.traceMs / versusMs);
    }
    const Image& image = last.image;
    const OneOff& oneOff = state.methods.at(c.method);
    Measurement m{
        .what = c,
        .device = renderer.deviceName(),
        .driver = renderer.driverName(),
        .threads = peerNamed(c.peer).threads(renderer, optionsFor(c.threads)),
        .runs = int(traces.size()),
        .medianMs = median(traces),
        .minMs = *std::min_element(traces.begin(), traces.end()),
        .maxMs = *std::max_element(traces.begin(), traces.end()),
        .wallMedianMs = median(walls),
        .buildMedianMs = median(builds),
        .setupMs = state.setupMs,
        .pipelineMs = oneOff.pipelineMs,
        .firstDispatchMs = oneOff.firstDispatchMs,
        .primaryRays = last.primaryRays,
        .refinedPixels = last.refinedPixels,
        .retracedPixels = last.retracedPixels,
        .sphereTests = last.sphereTests,
        .raysTraced = last.raysTraced,
        .versusRatio = ratios.empty() ? 0 : median(ratios),
        .loadAverage = load,
    };
    if (!c.errors) return m;

    // The reference peer's reference method makes the references; the plan runs them first.
    const bool isReference = c.peer == referencePeer && c.method == referenceMethod();
    const std::string key = c.group == std::string(groupReference) ? "converged" : samplingKey(c.sampling);
    if (isReference) references_[{c.scene, key}] = image;
    // A plan without a converged image (the targets plans) measures the numerical error alone.
    const Image* numerical = reference(c.scene, key);
    const Image* converged = reference(c.scene, "converged");
    if (!numerical) throw RuntimeError("the plan measured " + plan_.scenes[c.scene].name + " before its reference");
    m.numerical = compareImages(image, *numerical);
    if (converged) m.sampling = compareImages(image, *converged);
    return m;
}

}  // namespace rt::bench
