// raytrace-bench (bench/) end to end: the real program on lavapipe, a CSV that bench/plot.py
// can read, with plausible numbers and the errors the references must have.
#include "image/compare.h"
#include "peers.h"
#include "plan.h"
#include "scene/parse.h"
#include "scene/random_scene.h"
#include "support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

namespace rt {
namespace {

using Table = std::vector<std::map<std::string, std::string>>;

Table readCsv(const std::string& text, std::vector<std::string>& header) {
    std::istringstream in(text);
    std::string line;
    std::getline(in, line);
    header = test::splitCsvLine(line);
    Table rows;
    while (std::getline(in, line)) {
        const std::vector<std::string> fields = test::splitCsvLine(line);
        EXPECT_EQ(fields.size(), header.size()) << line;
        std::map<std::string, std::string> row;
        for (std::size_t i = 0; i < header.size() && i < fields.size(); ++i) row[header[i]] = fields[i];
        rows.push_back(row);
    }
    return rows;
}

double number(const std::map<std::string, std::string>& row, const std::string& column) {
    return std::stod(row.at(column));  // "inf" reads as infinity
}

class Bench : public testing::Test {
protected:
    static void SetUpTestSuite() {
        directory_ = new test::TemporaryDirectory;
        result_ = new test::ProcessResult(test::runProgram(
            RT_BENCH_EXE, {"--plan", "smoke", "--out", directory_->path().string(), "--validate"}));
    }
    static void TearDownTestSuite() {
        delete result_;
        delete directory_;
    }
    static test::TemporaryDirectory* directory_;
    static test::ProcessResult* result_;
};

test::TemporaryDirectory* Bench::directory_ = nullptr;
test::ProcessResult* Bench::result_ = nullptr;

TEST_F(Bench, WritesAWellFormedCsvWithEveryColumn) {
    ASSERT_EQ(result_->exitCode, 0) << result_->err;
    std::vector<std::string> header;
    const Table rows = readCsv(test::readText(*directory_ / "results.csv"), header);
    for (const char* column :
         {"plan", "date", "commit", "host_cpu", "host_threads", "load_average", "group", "scene", "width", "height",
          "spheres", "lights", "peer", "device", "driver", "threads", "method", "accel", "reference_method",
          "spp", "threshold", "runs", "median_ms", "min_ms", "max_ms", "wall_median_ms", "build_ms", "setup_ms",
          "pipeline_ms", "first_dispatch_ms", "primary_rays", "rays_per_pixel", "refined_pixels",
          "retraced_pixels", "sphere_tests", "rays_traced", "versus_peer", "versus_method", "versus_ratio",
          "fma_per_s",
          "reference_spp", "num_bad_fraction", "num_max_step", "num_psnr_db", "bad_fraction",
          "max_step", "psnr_db"})
        EXPECT_NE(std::find(header.begin(), header.end(), column), header.end()) << column;
    std::set<std::string> groups, peers;
    for (const auto& row : rows) {
        groups.insert(row.at("group"));
        peers.insert(row.at("peer"));
        EXPECT_EQ(row.at("plan"), "smoke");
        EXPECT_GT(number(row, "fma_per_s"), 1e8) << "any core does more than this";
        const bool own = row.at("peer") == "tutorial" || row.at("peer").starts_with("embree");
        EXPECT_EQ(row.at("method") == "own", own) << row.at("peer");
        EXPECT_EQ(row.at("accel") == "own", own) << row.at("peer");
        if (row.at("peer") == "tutorial") {
            // Every primary ray tests every sphere; shadow rays and bounces add more.
            EXPECT_GT(number(row, "sphere_tests"),
                      number(row, "width") * number(row, "height") * number(row, "spheres"));
        } else {
            EXPECT_EQ(row.at("sphere_tests"), "") << row.at("peer") << " does not count them";
        }
        // The cpu twin counts every ray it traces (host/cpu/ray_count.h): a sample's primary ray
        // and, on the scenes with spheres in view, shadow and reflected rays beside; no other
        // peer counts them.
        if (row.at("peer") == "cpu") {
            EXPECT_GT(number(row, "rays_traced"), number(row, "primary_rays")) << row.at("scene");
        } else {
            EXPECT_EQ(row.at("rays_traced"), "") << row.at("peer") << " does not count them";
        }
        // Embree builds its BVH within each render and says how long apart from the trace.
        if (row.at("peer").starts_with("embree")) {
            EXPECT_GT(number(row, "build_ms"), 0) << row.at("peer");
        } else {
            EXPECT_EQ(row.at("build_ms"), "") << row.at("peer");
        }
        EXPECT_FALSE(row.at("commit").empty());
        EXPECT_FALSE(row.at("device").empty());
        EXPECT_FALSE(row.at("driver").empty());
        EXPECT_GT(number(row, "threads"), 0) << "cpu and lavapipe both know their threads";
        EXPECT_EQ(number(row, "runs"), 2);
        EXPECT_GT(number(row, "median_ms"), 0);
        EXPECT_LE(number(row, "min_ms"), number(row, "median_ms"));
        EXPECT_LE(number(row, "median_ms"), number(row, "max_ms"));
        EXPECT_GE(number(row, "wall_median_ms"), number(row, "median_ms") * 0.99);
        const double pixels = number(row, "width") * number(row, "height");
        EXPECT_GE(number(row, "primary_rays"), pixels);
        // The CSV prints 6 significant digits.
        EXPECT_NEAR(number(row, "rays_per_pixel"), number(row, "primary_rays") / pixels,
                    1e-5 * number(row, "rays_per_pixel"));
        // auto traces the pixels float is unsure of again in double: more rays than samples.
        if (row.at("spp") != "adaptive" && row.at("method") != "auto") {
            EXPECT_EQ(number(row, "primary_rays"), pixels * std::stod(row.at("spp")));
        }
    }
    EXPECT_EQ(groups, (std::set<std::string>{"reference", "accuracy", "threshold", "spheres", "pixels"}));
    for (const char* peer : {"gpu", "cpu", "tutorial"}) EXPECT_TRUE(peers.contains(peer)) << peer;
}

TEST_F(Bench, TheReferenceHasNoErrorAgainstItselfAndTheScalingCasesNone) {
    ASSERT_EQ(result_->exitCode, 0) << result_->err;
    std::vector<std::string> header;
    const Table rows = readCsv(test::readText(*directory_ / "results.csv"), header);
    int references = 0;
    for (const auto& row : rows) {
        const std::string group = row.at("group");
        if (group == "spheres" || group == "pixels") {
            EXPECT_EQ(row.at("bad_fraction"), "");
            EXPECT_EQ(row.at("num_psnr_db"), "");
            continue;
        }
        const bool referenceMethodOnCpu = row.at("peer") == "cpu" && row.at("method") == row.at("reference_method");
        if (referenceMethodOnCpu) {
            EXPECT_EQ(number(row, "num_bad_fraction"), 0);
            EXPECT_EQ(number(row, "num_max_step"), 0);
            EXPECT_TRUE(std::isinf(number(row, "num_psnr_db")));
        }
        if (group == "reference") {
            ++references;
            EXPECT_EQ(row.at("spp"), row.at("reference_spp"));
            EXPECT_EQ(number(row, "bad_fraction"), 0);
            EXPECT_EQ(number(row, "max_step"), 0);
            EXPECT_EQ(row.at("psnr_db"), "inf");
        } else {
            // One ray a pixel is not the converged image: the sampling error is there to see.
            if (row.at("spp") == "1") {
                EXPECT_GT(number(row, "bad_fraction"), 0) << row.at("peer");
            }
            EXPECT_LT(number(row, "psnr_db"), 1e9);
        }
    }
    EXPECT_EQ(references, 1);
    // The tutorial peer is the seed method's algorithm: its image is the seed image, so it is as
    // far from the reference as seed at one sample.
    int tutorials = 0;
    for (const auto& tutorial : rows) {
        if (tutorial.at("peer") != "tutorial" || tutorial.at("group") != "accuracy") continue;
        for (const auto& seed : rows)
            if (seed.at("peer") == "cpu" && seed.at("method") == "seed" && seed.at("spp") == "1" &&
                seed.at("group") == "accuracy" && seed.at("scene") == tutorial.at("scene")) {
                ++tutorials;
                for (const char* column : {"num_bad_fraction", "num_max_step", "num_psnr_db"})
                    EXPECT_EQ(tutorial.at(column), seed.at(column)) << column;
            }
    }
    EXPECT_GT(tutorials, 0);
    // GPU and CPU are byte-identical on lavapipe: the same errors, case by case.
    if (!test::onHostCpu()) return;
    int compared = 0;
    for (const auto& gpu : rows) {
        if (gpu.at("peer") != "gpu" || gpu.at("group") != "accuracy") continue;
        for (const auto& cpu : rows)
            if (cpu.at("peer") == "cpu" && cpu.at("group") == "accuracy" &&
                cpu.at("scene") == gpu.at("scene") && cpu.at("method") == gpu.at("method") &&
                cpu.at("spp") == gpu.at("spp")) {
                ++compared;
                for (const char* column : {"num_bad_fraction", "num_max_step", "bad_fraction", "max_step", "psnr_db"})
                    EXPECT_EQ(gpu.at(column), cpu.at(column)) << column << " " << gpu.at("method");
            }
    }
    EXPECT_GT(compared, 0);
}

TEST(BenchInput, RefusesAnUnknownPeerOrPlanAndWritesNothing) {
    const test::TemporaryDirectory directory;
    const auto peer = test::runProgram(RT_BENCH_EXE, {"--plan", "smoke", "--peers", "fpga", "--out",
                                                      directory.path().string()});
    EXPECT_EQ(peer.exitCode, 2);
    EXPECT_NE(peer.err.find("unknown peer 'fpga'"), std::string::npos) << peer.err;
    const auto plan = test::runProgram(RT_BENCH_EXE, {"--plan", "huge", "--out", directory.path().string()});
    EXPECT_EQ(plan.exitCode, 2);
    EXPECT_NE(plan.err.find("unknown plan 'huge'"), std::string::npos) << plan.err;
    EXPECT_FALSE(std::filesystem::exists(directory / "results.csv"));
}

// A user's scene, small enough for the smoke plan: two spheres that see each other, one light.
constexpr const char* userScene =
    "Scene { Version.Major = 1; Version.Minor = 0; Image.Width = 40; Image.Height = 30;\n"
    "        NumberOfMaterials = 1; NumberOfSpheres = 2; NumberOfLights = 1; }\n"
    "Material0 { Diffuse = 1.0, 0.5, 0.2; Reflection = 0.5; }\n"
    "Sphere0 { Center = 14.0, 15.0, 0.0; Size = 9.0; Material.Id = 0; }\n"
    "Sphere1 { Center = 29.0, 15.0, 0.0; Size = 7.0; Material.Id = 0; }\n"
    "Light0 { Position = 0.0, 0.0, -100.0; Intensity = 1.0, 1.0, 1.0; }\n";

TEST(BenchInput, MeasuresTheUsersOwnScenesInsteadOfThePlans) {
    const test::TemporaryDirectory directory;
    test::writeText(directory / "mine.txt", userScene);
    std::filesystem::create_directories(directory / "again");
    test::writeText(directory / "again" / "mine.txt", userScene);
    // The environment names a driver that is not there: --driver must be what the loader reads.
    test::Process bench({RT_BENCH_EXE, "--plan", "smoke", "--validate", "--out", directory.path().string(),
                         "--driver", "/usr/share/vulkan/icd.d/lvp_icd.x86_64.json", "--scene",
                         (directory / "mine.txt").string(), (directory / "again" / "mine.txt").string()},
                        {{"VK_DRIVER_FILES", (directory / "no-such-driver.json").string()}});
    const test::ProcessResult result = bench.wait();
    ASSERT_EQ(result.exitCode, 0) << result.err;
    std::vector<std::string> header;
    const Table rows = readCsv(test::readText(directory / "results.csv"), header);
    std::set<std::string> scenes, groups, peers;
    for (const auto& row : rows) {
        scenes.insert(row.at("scene"));
        groups.insert(row.at("group"));
        peers.insert(row.at("peer"));
        EXPECT_EQ(row.at("width"), "40");
        EXPECT_EQ(row.at("height"), "30");
        EXPECT_EQ(row.at("spheres"), "2");
        if (row.at("peer") == "gpu") {
            EXPECT_NE(row.at("driver").find("Mesa"), std::string::npos) << row.at("driver");
        }
    }
    EXPECT_EQ(scenes, (std::set<std::string>{"mine", "mine-2"})) << "the plan's own scenes are not measured";
    EXPECT_EQ(groups, (std::set<std::string>{"reference", "accuracy", "threshold"}));
    for (const std::string& peer : bench::defaultPeers()) EXPECT_TRUE(peers.contains(peer)) << peer;
    for (const MethodInfo& method : allMethods()) {
        const bool measured = std::any_of(rows.begin(), rows.end(), [&](const auto& row) {
            return row.at("peer") == "gpu" && row.at("scene") == "mine-2" && row.at("method") == method.name;
        });
        EXPECT_TRUE(measured) << method.name;
    }
}

TEST(BenchInput, RefusesABadSceneOrDriverFileAndWritesNothing) {
    const test::TemporaryDirectory directory;
    std::string bad = userScene;
    bad.replace(bad.find("Size = 9.0"), 10, "Size = -9.0");
    test::writeText(directory / "bad.txt", bad);
    const auto scene = test::runProgram(RT_BENCH_EXE, {"--plan", "smoke", "--out", directory.path().string(),
                                                       "--scene", (directory / "bad.txt").string()});
    EXPECT_EQ(scene.exitCode, 2);
    EXPECT_NE(scene.err.find("bad.txt:4: Sphere0: Size -9 is not a positive radius"), std::string::npos)
        << scene.err;
    const auto driver = test::runProgram(RT_BENCH_EXE, {"--plan", "smoke", "--out", directory.path().string(),
                                                        "--driver", (directory / "none.json").string()});
    EXPECT_EQ(driver.exitCode, 2);
    EXPECT_NE(driver.err.find("none.json: --driver: no such Vulkan driver manifest"), std::string::npos)
        << driver.err;
    EXPECT_FALSE(std::filesystem::exists(directory / "results.csv"));
}

// The targets plan (issues 12 and 13), as built: no rendering.
TEST(BenchPlan, TheTargetsPlanMeasuresWhatIssues12And13Name) {
    const std::filesystem::path scenes = RT_SOURCE_DIR "/scenes";
    const bench::Plan plan = bench::makePlan("targets", bench::defaultPeers(), scenes);
    EXPECT_EQ(plan.repeat.minRuns, 1);
    EXPECT_EQ(plan.repeat.maxRuns, 7);
    std::map<std::string, std::size_t> index;
    for (std::size_t i = 0; i < plan.scenes.size(); ++i) index[plan.scenes[i].name] = i;
    const std::vector<std::pair<std::string, int>> benchmarkScenes{{"codermind", 3}, {"spheres-512", 512}, {"spheres-4096", 4096}};
    for (const auto& [name, spheres] : benchmarkScenes) {
        ASSERT_TRUE(index.contains(name)) << name;
        const Scene& scene = plan.scenes[index[name]].scene;
        EXPECT_EQ(scene.width, 640) << name;
        EXPECT_EQ(scene.height, 480) << name;
        EXPECT_EQ(int(scene.spheres.size()), spheres) << name;
    }
    // The same random scenes as the full plan's of those names.
    const bench::Plan full = bench::makePlan("full", {"cpu"}, scenes);
    for (const char* name : {"spheres-512", "spheres-4096"})
        for (const bench::BenchScene& s : full.scenes)
            if (s.name == name) {
                ASSERT_EQ(s.scene.spheres.size(), plan.scenes[index[name]].scene.spheres.size());
                EXPECT_EQ(s.scene.spheres.front().center, plan.scenes[index[name]].scene.spheres.front().center);
            }
    std::size_t stressFiles = 0;
    for (const auto& file : std::filesystem::directory_iterator(scenes / "stress")) {
        ++stressFiles;
        const std::string name = file.path().stem().string();
        ASSERT_TRUE(index.contains(name)) << name;
        EXPECT_EQ(plan.scenes[index[name]].scene.width, loadScene(file.path()).width) << "its own size: " << name;
    }
    EXPECT_EQ(plan.scenes.size(), 3 + stressFiles);
    const auto count = [&](auto&& is) { return std::count_if(plan.cases.begin(), plan.cases.end(), is); };
    for (const bench::BenchScene& scene : plan.scenes)
        for (const char* peer : {"gpu", "cpu"})
            for (const MethodInfo& method : allMethods())
                EXPECT_EQ(count([&](const bench::BenchCase& c) {
                              return plan.scenes[c.scene].name == scene.name && c.peer == peer &&
                                     c.method == method.method && c.sampling == Sampling{} &&
                                     c.group != std::string(bench::groupOneThread);
                          }), 1)
                    << scene.name << " " << peer << " " << method.name;
    for (const char* peer : {"tutorial", "embree", "embree-single"})
        EXPECT_EQ(count([&](const bench::BenchCase& c) { return c.peer == peer; }), std::ptrdiff_t(plan.scenes.size()))
            << peer;
    // What samples cost: on the default scene, gpu and cpu, seed and auto, 16 spp and adaptive.
    for (const char* peer : {"gpu", "cpu"})
        for (const Method method : {Method::seed, Method::automatic})
            for (const Sampling& sampling : {Sampling{.gridSize = 4}, Sampling{.adaptive = true}})
                EXPECT_EQ(count([&](const bench::BenchCase& c) {
                              return c.group == bench::groupSamples && c.peer == peer && c.method == method &&
                                     c.sampling == sampling && plan.scenes[c.scene].name == "codermind";
                          }), 1);
    // The cpu on one thread, seed and auto, on the default and the random scenes; every other
    // case on the run's threads.
    for (const bench::BenchCase& c : plan.cases) {
        const bool alone = c.group == bench::groupOneThread;
        EXPECT_EQ(c.threads, alone ? 1u : 0u) << c.group;
        if (alone) {
            EXPECT_EQ(c.peer, "cpu");
            EXPECT_TRUE(c.method == Method::seed || c.method == Method::automatic);
        }
        // auto's 1-spp cases render in turn with seed on their own backend (issue 13's ratio,
        // side by side); the one-thread cases with the tutorial; no other case with anything.
        const bool againstSeed = !alone && c.method == Method::automatic && c.sampling == Sampling{} &&
                                 (c.peer == "gpu" || c.peer == "cpu");
        EXPECT_EQ(c.versus, alone ? "tutorial" : againstSeed ? c.peer : "") << plan.scenes[c.scene].name;
        if (againstSeed) {
            EXPECT_EQ(c.versusMethod, Method::seed);
        }
        // Errors against double on the stress scenes: their reference comes first.
        EXPECT_EQ(c.errors, c.group == bench::groupStress) << plan.scenes[c.scene].name;
        if (c.group == bench::groupStress && c.peer == "cpu" && c.method == bench::referenceMethod()) {
            EXPECT_EQ(&c, &*std::find_if(plan.cases.begin(), plan.cases.end(),
                                         [&](const bench::BenchCase& o) { return o.scene == c.scene; }));
        }
    }
    EXPECT_EQ(count([](const bench::BenchCase& c) { return c.group == bench::groupOneThread; }), 6);
}

// The targets plan's cases on tiny scenes, end to end.
TEST(BenchInput, TheTargetsSmokePlanRecordsThreadsAndRetracedPixels) {
    const test::TemporaryDirectory directory;
    const auto result = test::runProgram(RT_BENCH_EXE, {"--plan", "targets-smoke", "--validate", "--peers",
                                                        "gpu,cpu,tutorial", "--out", directory.path().string()});
    ASSERT_EQ(result.exitCode, 0) << result.err;
    std::vector<std::string> header;
    const Table rows = readCsv(test::readText(directory / "results.csv"), header);
    std::set<std::string> groups;
    std::map<std::tuple<std::string, std::string, std::string>, std::string> retraced;  // (scene, method, peer)
    std::size_t doubted = 0;
    for (const auto& row : rows) {
        groups.insert(row.at("group"));
        const bool alone = row.at("group") == bench::groupOneThread;
        if (row.at("peer") == "cpu") {
            EXPECT_EQ(number(row, "threads"), alone ? 1 : 2) << row.at("scene");
        }
        // The one-thread cases render in turn with the tutorial, render for render; `auto`'s
        // 1-spp cases with `seed` on their own backend.
        const bool againstSeed = !alone && row.at("method") == "auto" && row.at("spp") == "1" &&
                                 row.at("accel") == "auto" && row.at("peer") != "tutorial";
        EXPECT_EQ(row.at("versus_peer"), alone ? "tutorial" : againstSeed ? row.at("peer") : "")
            << row.at("scene") << " " << row.at("group") << " " << row.at("method");
        EXPECT_EQ(row.at("versus_method"), alone ? "own" : againstSeed ? "seed" : "") << row.at("scene");
        if (alone || againstSeed) {
            // A GPU render whose workgroups are all background dispatches nothing: 0 ms, and a
            // ratio of 0 (robust's and auto's far-small-spheres at 48 x 32; seed's boxes, grown
            // more, reach into the image).
            if (number(row, "median_ms") > 0) {
                EXPECT_GT(number(row, "versus_ratio"), 0) << row.at("scene");
            } else {
                EXPECT_EQ(number(row, "versus_ratio"), 0) << row.at("scene");
            }
        } else {
            EXPECT_EQ(row.at("versus_ratio"), "") << row.at("scene");
        }
        if (row.at("peer") == "tutorial") {
            EXPECT_EQ(row.at("retraced_pixels"), "");
            continue;
        }
        const double pixels = number(row, "width") * number(row, "height");
        if (row.at("method") == "auto") {
            EXPECT_LE(number(row, "retraced_pixels"), pixels * number(row, "rays_per_pixel"));
            doubted += number(row, "retraced_pixels") > 0;
        } else {
            EXPECT_EQ(number(row, "retraced_pixels"), 0) << row.at("method") << " traces nothing again";
        }
        if (row.at("spp") == "1" && !alone)
            retraced[{row.at("scene"), row.at("method"), row.at("peer")}] = row.at("retraced_pixels");
        // The stress scenes: errors against double at the same sample, no converged image.
        EXPECT_EQ(row.at("num_bad_fraction").empty(), row.at("group") != bench::groupStress) << row.at("scene");
        EXPECT_EQ(row.at("bad_fraction"), "");
        EXPECT_EQ(row.at("reference_spp"), "");
        if (row.at("group") == bench::groupStress && row.at("method") == "auto") {
            EXPECT_LE(number(row, "num_max_step"), 1) << "auto is exact: " << row.at("scene");
            EXPECT_EQ(number(row, "num_bad_fraction"), 0) << row.at("scene");
        }
    }
    EXPECT_EQ(groups, (std::set<std::string>{"default-scene", "spheres", "samples", "one-thread", "stress"}));
    EXPECT_GT(doubted, 0u) << "the stress scenes make auto doubt some pixels";
    if (!test::onHostCpu()) return;
    std::size_t compared = 0;
    for (const auto& [key, pixels] : retraced)
        if (std::get<2>(key) == "gpu") {
            ++compared;
            EXPECT_EQ(pixels, retraced.at({std::get<0>(key), std::get<1>(key), "cpu"})) << std::get<0>(key);
        }
    EXPECT_GT(compared, 0u);
}

// The peers through their own interface, in this process.
TEST(BenchPeers, TheTutorialPeerCountsItsSphereTests) {
    // Two spheres, no light, no reflection: each pixel's one ray tests both spheres and stops.
    Scene scene = randomScene({.seed = 4, .spheres = 2, .width = 40, .height = 30, .lights = 0});
    for (Material& m : scene.materials) m.reflection = 0;
    const bench::RenderRecord record = bench::peerNamed("tutorial").make({})->render(scene, {});
    EXPECT_EQ(record.sphereTests, 40u * 30u * 2u);
    EXPECT_EQ(record.primaryRays, 40u * 30u);
    EXPECT_EQ(record.image.width, 40);
    EXPECT_EQ(record.image.height, 30);
}

TEST(BenchPeers, TheProgramsBackendsAsPeersGiveTheirImagesAndCounts) {
    const Scene scene = randomScene({.seed = 5, .spheres = 12, .width = 64, .height = 48});
    const bench::RenderChoice choice{.method = Method::seed, .sampling = {.gridSize = 2}};
    const bench::RenderRecord cpu = bench::peerNamed("cpu").make({.threads = 2})->render(scene, choice);
    const bench::RenderRecord gpu = bench::peerNamed("gpu").make({.validation = true})->render(scene, choice);
    EXPECT_EQ(cpu.primaryRays, 64u * 48u * 4u);
    EXPECT_EQ(gpu.primaryRays, cpu.primaryRays);
    EXPECT_EQ(cpu.sphereTests, 0u) << "the backends do not count them";
    EXPECT_GE(gpu.wallMs, gpu.traceMs);
    if (test::onHostCpu()) {
        EXPECT_EQ(compareImages(gpu.image, cpu.image).differentPixels, 0u);
    }
}

#ifdef RT_HAVE_EMBREE
// The Embree peers trace the tutorial's algorithm. On the default scene they give its bytes
// but for a few pixels one step off, as Embree's kernels for the machine's ISA round its sphere
// test: measured 0 pixels differ on a Xeon (AVX-512), 7 of 307 200 on an AMD EPYC (AVX2), none
// by more than a step; the bound, 16, is twice that. With many small spheres they differ where
// the tutorial's own sphere test cancels (B * B - dist * dist + r * r at a distance of 1000):
// measured on this 64-sphere scene, 694 pixels of 23 751 (2.9 %) differ, 83 (0.35 %) by more
// than a step, and Embree is the one nearer the reference (100 bad pixels against the
// tutorial's 1717 at 512 spheres, 640 x 480). The bound on bad pixels, 0.5 %, is the measured
// 0.35 % with room for another ISA's rounding.
TEST(BenchPeers, EmbreeRendersTheTutorialsImage) {
    const Scene defaultScene = loadScene(RT_SOURCE_DIR "/scenes/codermind.txt");
    const Scene dense = randomScene({.seed = 6, .spheres = 64, .width = 203, .height = 117});
    const Image tutorialDefault = bench::peerNamed("tutorial").make({})->render(defaultScene, {}).image;
    const Image tutorialDense = bench::peerNamed("tutorial").make({})->render(dense, {}).image;
    const Image reference = bench::peerNamed("cpu").make({})->render(dense, {.method = Method::float64}).image;
    const std::size_t tutorialBad = compareImages(tutorialDense, reference).badPixels;
    for (const char* peer : {"embree", "embree-single"}) {
        const std::unique_ptr<bench::Renderer> embree = bench::peerNamed(peer).make({.threads = 2});
        const ImageError onDefault = compareImages(embree->render(defaultScene, {}).image, tutorialDefault);
        EXPECT_EQ(onDefault.badPixels, 0u) << peer;
        EXPECT_LE(onDefault.differentPixels, 16u) << peer;
        const bench::RenderRecord record = embree->render(dense, {});
        ASSERT_EQ(record.image.width, dense.width);
        ASSERT_EQ(record.image.height, dense.height);
        const ImageError error = compareImages(record.image, tutorialDense);
        EXPECT_GT(error.differentPixels, 0u) << peer << ": the tutorial's cancellation shows here";
        EXPECT_LE(error.badFraction, 0.005) << peer;
        EXPECT_LT(compareImages(record.image, reference).badPixels, tutorialBad) << peer;
        EXPECT_GT(record.buildMs, 0) << peer;
        EXPECT_GT(record.traceMs, 0) << peer;
        EXPECT_GE(record.wallMs, record.buildMs + record.traceMs) << peer;
        EXPECT_EQ(record.primaryRays, std::uint64_t(dense.width) * std::uint64_t(dense.height)) << peer;
    }
}
#endif

}  // namespace
}  // namespace rt
