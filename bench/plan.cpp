#include "plan.h"

#include "base/errors.h"
#include "peers.h"
#include "scene/parse.h"
#include "scene/random_scene.h"

#include <algorithm>

namespace rt::bench {

namespace {

struct Size {
    int width, height;
};

// The figures issues 12 and 13 set targets for (bench/plot.py's targets table), at 1 spp on every
// peer and method unless said: the default scene, random scenes, the stress scenes; on the default
// scene gpu and cpu, seed and auto, also at costGrid^2 samples and adaptive (what samples cost);
// the cpu peer on one thread, seed and auto, on the default and random scenes (against the
// tutorial's one thread).
struct TargetSpec {
    bool defaultScene = false;    // scenes/codermind.txt
    std::vector<int> spheres;     // random scenes at `size`, spheres-N as the full plan names them
    Size size{640, 480};
    bool stress = false;          // every file in the --scenes folder's stress/, errors against double
    int costGrid = 4;
    Size fileSize{0, 0};          // scenes from files cropped to their middle this size; 0: their own
};

// What a plan measures; the plans differ only in these numbers.
struct Spec {
    bool defaultScene;              // scenes/codermind.txt
    std::vector<int> headlineSpheres;  // random scenes at headlineSize
    Size headlineSize;
    std::vector<int> grids;         // fixed samplings: grid sizes; adaptive is always added
    std::vector<float> thresholds;  // adaptive's threshold, swept with the reference method
                                    // on the reference peer: sampling error alone
    int referenceGrid;
    std::vector<int> sphereCounts;  // the sphere-count scaling, at scalingSize
    Size scalingSize;
    std::vector<Size> sizes;        // the image-size scaling, with scalingSpheres
    int scalingSpheres;
    RepeatRule repeat;
    TargetSpec targets{};
};

Spec specFor(const std::string& name) {
    if (name == "full")
        return {.defaultScene = true,
                .headlineSpheres = {512},
                .headlineSize = {640, 480},
                .grids = {1, 2, 4, 8},
                .thresholds = {1, 2, 4, 8, 16, 32},
                .referenceGrid = maxGridSize,
                .sphereCounts = {1, 4, 16, 64, 256, 512, 1024, 4096},
                .scalingSize = {640, 480},
                .sizes = {{160, 120}, {320, 240}, {640, 480}, {1280, 720}, {1920, 1080}, {3840, 2160},
                          {7680, 4320}},
                .scalingSpheres = 64,
                .repeat = {.minRuns = 1, .minSeconds = 2, .maxRuns = 15}};
    if (name == "quick")
        return {.defaultScene = true,
                .headlineSpheres = {},
                .headlineSize = {160, 120},
                .grids = {1, 2},
                .thresholds = {8, 16},
                .referenceGrid = 16,
                .sphereCounts = {1, 16, 128},
                .scalingSize = {160, 120},
                .sizes = {{160, 120}, {320, 240}},
                .scalingSpheres = 16,
                .repeat = {.minRuns = 1, .minSeconds = 0.2, .maxRuns = 3}};
    if (name == "smoke")
        return {.defaultScene = false,
                .headlineSpheres = {8},
                .headlineSize = {48, 32},
                .grids = {1, 2},
                .thresholds = {8},
                .referenceGrid = 4,
                .sphereCounts = {1, 8},
                .scalingSize = {48, 32},
                .sizes = {{32, 24}, {48, 32}},
                .scalingSpheres = 8,
                .repeat = {.minRuns = 2, .minSeconds = 0, .maxRuns = 2}};
    if (name == "targets" || name == "targets-smoke") {
        const bool smoke = name == "targets-smoke";
        return {.defaultScene = false,
                .headlineSpheres = {},
                .headlineSize = {0, 0},
                .grids = {},
                .thresholds = {},
                .referenceGrid = 1,
                .sphereCounts = {},
                .scalingSize = {0, 0},
                .sizes = {},
                .scalingSpheres = 0,
                .repeat = smoke ? RepeatRule{.minRuns = 1, .minSeconds = 0, .maxRuns = 1}
                                : RepeatRule{.minRuns = 1, .minSeconds = 1, .maxRuns = 7},
                .targets = {.defaultScene = true,
                            .spheres = smoke ? std::vector<int>{8, 64} : std::vector<int>{512, 4096},
                            .size = smoke ? Size{48, 32} : Size{640, 480},
                            .stress = true,
                            .costGrid = smoke ? 2 : 4,
                            .fileSize = smoke ? Size{48, 32} : Size{0, 0}}};
    }
    throw InputError("unknown plan '" + name + "' (known: full, quick, smoke, targets, targets-smoke)");
}

Scene random(int spheres, Size size) {
    return randomScene({.seed = 1, .spheres = spheres, .width = size.width, .height = size.height});
}

Sampling adaptive(float threshold) { return {.adaptive = true, .threshold = threshold}; }

class Builder {
public:
    Builder(Plan& plan, const std::vector<std::string>& peers) : plan_(plan), peers_(peers) {}

    // The converged image and the reference method's image at each sampling come first: the
    // other cases are measured against them.
    void addAccuracyScene(const std::string& name, Scene scene, const Spec& spec) {
        const std::size_t index = addScene(name, std::move(scene));
        std::vector<Sampling> samplings;
        for (int grid : spec.grids) samplings.push_back({.gridSize = grid});
        samplings.push_back({.adaptive = true});
        const Method reference = referenceMethod();
        add(groupReference, index, referencePeer, reference, {.gridSize = spec.referenceGrid}, true);
        for (const Sampling& s : samplings) add(groupAccuracy, index, referencePeer, reference, s, true);
        for (float t : spec.thresholds) add(groupThreshold, index, referencePeer, reference, adaptive(t), true);
        for (const std::string& peer : peers_) {
            if (peerNamed(peer).ownArithmetic) {
                add(groupAccuracy, index, peer, reference, {}, true);  // its own rays, one a pixel
                continue;
            }
            for (const MethodInfo& method : allMethods())
                for (const Sampling& s : samplings)
                    if (peer != referencePeer || method.method != reference)
                        add(groupAccuracy, index, peer, method.method, s, true);
        }
    }

    // Every method with the acceleration the renderer picks; for the sphere counts also auto
    // with none and with a BVH forced, which shows where the BVH starts to pay.
    void addScaling(const char* group, const std::string& name, Scene scene) {
        const std::size_t index = addScene(name, std::move(scene));
        for (const std::string& peer : peers_) {
            if (peerNamed(peer).ownArithmetic) {
                add(group, index, peer, referenceMethod(), {}, false);
                continue;
            }
            for (const MethodInfo& method : allMethods()) add(group, index, peer, method.method, {}, false);
            if (group == std::string(groupSpheres))
                for (const Accel accel : {Accel::none, Accel::bvh, Accel::cells})
                    add(group, index, peer, Method::automatic, {}, false, accel);
        }
    }

    // Every peer and method at 1 spp; with errors the reference peer's reference method first,
    // which the others are measured against (numerically only: no converged image). `auto`
    // renders in turn with `seed` on its own backend (issue 13's ratio, side by side).
    std::size_t addOneSample(const char* group, const std::string& name, Scene scene, bool errors) {
        const std::size_t index = addScene(name, std::move(scene));
        const Method reference = referenceMethod();
        if (errors) add(group, index, referencePeer, reference, {}, true);
        for (const std::string& peer : peers_) {
            if (peerNamed(peer).ownArithmetic) {
                add(group, index, peer, reference, {}, errors);
                continue;
            }
            for (const MethodInfo& method : allMethods()) {
                if (errors && peer == referencePeer && method.method == reference) continue;
                add(group, index, peer, method.method, {}, errors);
                if (method.method == Method::automatic) plan_.cases.back().versus = peer;
            }
        }
        return index;
    }

    // This program's backends, seed and auto (the default), at more than one sample: what a
    // sample costs against the scene's 1-spp cases.
    void addSamplingCost(std::size_t scene, int grid) {
        for (const std::string& peer : peers_)
            if (!peerNamed(peer).ownArithmetic)
                for (const Method method : {Method::seed, Method::automatic})
                    for (const Sampling& s : {Sampling{.gridSize = grid}, Sampling{.adaptive = true}})
                        add(groupSamples, scene, peer, method, s, false);
    }

    // The CPU backend on one thread, seed and auto, against the tutorial's one thread.
    void addOneThread(std::size_t scene) {
        if (!has(referencePeer)) return;
        for (const Method method : {Method::seed, Method::automatic}) {
            add(groupOneThread, scene, referencePeer, method, {}, false, Accel::automatic, 1);
            if (has(tutorialPeer)) plan_.cases.back().versus = tutorialPeer;
        }
    }

private:
    bool has(const std::string& peer) const {
        return std::find(peers_.begin(), peers_.end(), peer) != peers_.end();
    }
    std::size_t addScene(const std::string& name, Scene scene) {
        scene.source = name;
        plan_.scenes.push_back({name, std::move(scene)});
        return plan_.scenes.size() - 1;
    }
    void add(const char* group, std::size_t scene, const std::string& peer, Method method,
             const Sampling& sampling, bool errors, Accel accel = Accel::automatic, unsigned threads = 0) {
        plan_.cases.push_back({.group = group,
                               .scene = scene,
                               .peer = peer,
                               .method = method,
                               .accel = accel,
                               .sampling = sampling,
                               .errors = errors,
                               .threads = threads});
    }

    Plan& plan_;
    const std::vector<std::string>& peers_;
};

// The middle of the scene's image, `size` large: where the default scene's three spheres meet,
// so that a tiny plan's rays bounce, cast shadows and refine too.
Scene cropped(Scene scene, Size size) {
    if (size.width <= 0) return scene;
    const double dx = (scene.width - size.width) / 2, dy = (scene.height - size.height) / 2;
    for (Sphere& sphere : scene.spheres) sphere.center -= glm::dvec3(dx, dy, 0);
    for (Light& light : scene.lights) light.position -= glm::dvec3(dx, dy, 0);
    scene.width = size.width;
    scene.height = size.height;
    return scene;
}

void addTargets(Builder& builder, const TargetSpec& targets, const std::filesystem::path& scenesDirectory) {
    const std::size_t defaultScene = builder.addOneSample(
        groupDefaultScene, "codermind", cropped(loadScene(scenesDirectory / "codermind.txt"), targets.fileSize), false);
    builder.addSamplingCost(defaultScene, targets.costGrid);
    builder.addOneThread(defaultScene);
    for (int spheres : targets.spheres)
        builder.addOneThread(
            builder.addOneSample(groupSpheres, "spheres-" + std::to_string(spheres), random(spheres, targets.size), false));
    if (!targets.stress) return;
    std::vector<std::filesystem::path> files;
    std::error_code error;
    for (const auto& entry : std::filesystem::directory_iterator(scenesDirectory / "stress", error))
        if (entry.path().extension() == ".txt") files.push_back(entry.path());
    if (error) throw InputError((scenesDirectory / "stress").string() + ": " + error.message());
    std::sort(files.begin(), files.end());
    for (const std::filesystem::path& file : files)
        builder.addOneSample(groupStress, file.stem().string(), cropped(loadScene(file), targets.fileSize), true);
}

}  // namespace

Method referenceMethod() {
    for (const char* name : {"double", "robust"})
        for (const MethodInfo& info : allMethods())
            if (info.name == name) return info.method;
    return allMethods().front().method;
}

// A user's scene is named by its file name without .txt; a second of the same name gets "-2".
std::string sceneName(const std::filesystem::path& file, const Plan& plan) {
    const std::string stem = file.stem().string();
    std::string name = stem;
    for (int n = 2; std::any_of(plan.scenes.begin(), plan.scenes.end(),
                                [&](const BenchScene& s) { return s.name == name; });
         ++n)
        name = stem + "-" + std::to_string(n);
    return name;
}

Plan makePlan(const std::string& name, const std::vector<std::string>& peers,
              const std::filesystem::path& scenesDirectory,
              const std::vector<std::filesystem::path>& userScenes) {
    const Spec spec = specFor(name);
    for (const std::string& peer : peers) peerNamed(peer);  // refuse unknown names now
    Plan plan{.name = name, .referenceGrid = spec.referenceGrid, .repeat = spec.repeat};
    Builder builder(plan, peers);
    const TargetSpec& targets = spec.targets;
    if (!userScenes.empty()) {
        for (const std::filesystem::path& file : userScenes) {
            if (targets.defaultScene)  // the targets plans: as a stress scene is
                builder.addOneSample(groupStress, sceneName(file, plan), loadScene(file), true);
            else
                builder.addAccuracyScene(sceneName(file, plan), loadScene(file), spec);
        }
        return plan;
    }
    if (targets.defaultScene) addTargets(builder, targets, scenesDirectory);
    if (spec.defaultScene)
        builder.addAccuracyScene("codermind", loadScene(scenesDirectory / "codermind.txt"), spec);
    for (int spheres : spec.headlineSpheres)
        builder.addAccuracyScene("random" + std::to_string(spheres),
                                 random(spheres, spec.headlineSize), spec);
    for (int spheres : spec.sphereCounts)
        builder.addScaling(groupSpheres, "spheres-" + std::to_string(spheres),
                           random(spheres, spec.scalingSize));
    for (const Size& size : spec.sizes)
        builder.addScaling(groupPixels,
                           "pixels-" + std::to_string(size.width) + "x" + std::to_string(size.height),
                           random(spec.scalingSpheres, size));
    return plan;
}

}  // namespace rt::bench
