// What one raytrace-bench run measures: its scenes, and for each a list of cases (peer x method
// x sampling), in the order they run: each scene's references first, so that every later case
// can be compared with them as soon as it is measured.
#pragma once

#include "render/backend.h"
#include "render/method.h"
#include "scene/scene.h"

#include <filesystem>
#include <string>
#include <vector>

namespace rt::bench {

struct BenchScene {
    std::string name;  // "codermind", "random512", "spheres-64", "pixels-1280x720"
    Scene scene;
};

// The groups a case belongs to, for the CSV and the charts (bench/plot.py).
inline constexpr const char* groupReference = "reference";  // the converged image
inline constexpr const char* groupAccuracy = "accuracy";    // speed against accuracy
inline constexpr const char* groupThreshold = "threshold";  // adaptive sampling's threshold
inline constexpr const char* groupSpheres = "spheres";      // time against sphere count
inline constexpr const char* groupPixels = "pixels";        // time against image size
// The targets plan's (issues 12 and 13): the default scene at 1 spp, the stress scenes, what
// more samples cost, and the CPU backend on one thread against the tutorial's one thread.
inline constexpr const char* groupDefaultScene = "default-scene";
inline constexpr const char* groupStress = "stress";
inline constexpr const char* groupSamples = "samples";
inline constexpr const char* groupOneThread = "one-thread";

struct BenchCase {
    std::string group;
    std::size_t scene = 0;  // index into Plan::scenes
    std::string peer;
    Method method = Method::seed;  // not for a peer of its own arithmetic
    Accel accel = Accel::automatic;
    Sampling sampling;
    bool errors = false;  // compared with the scene's references (the scaling cases are not)
    unsigned threads = 0;  // the CPU threads of this case alone; 0: the run's --threads
    // A peer rendered in turn with this case, render for render, so that their ratio is
    // measured side by side (the one-thread cases against the tutorial, `auto` against `seed`
    // on its own backend: on a shared machine two cases seconds apart can see loads 1.5 times
    // apart); empty: none. It renders versusMethod at 1 spp (a peer of its own arithmetic
    // ignores the method).
    std::string versus;
    Method versusMethod = Method::seed;
};

// Runs after the warm-up: at least minRuns, then more while under minSeconds and maxRuns.
struct RepeatRule {
    int minRuns = 1;
    double minSeconds = 1;
    int maxRuns = 10;
};

struct Plan {
    std::string name;
    std::vector<BenchScene> scenes;
    std::vector<BenchCase> cases;
    int referenceGrid = 32;  // the sampling reference: referenceGrid^2 samples per pixel
    RepeatRule repeat;
};

// "full", "quick" (under a minute here), "smoke" (seconds: what the tests run), "targets" (the
// figures issues 12 and 13 set targets for) or "targets-smoke" (the same cases on tiny scenes:
// what the tests run of it). With
// userScenes, those scene files instead of the plan's scenes, each with its references against
// every peer, method and the plan's samplings (named by their file names); a bad file is an
// InputError naming its file and line.
Plan makePlan(const std::string& name, const std::vector<std::string>& peers,
              const std::filesystem::path& scenesDirectory,
              const std::vector<std::filesystem::path>& userScenes = {});

// The method every error is measured against: `double` (the reference semantics) where it
// exists, else `robust`, else the first method there is.
Method referenceMethod();

}  // namespace rt::bench
