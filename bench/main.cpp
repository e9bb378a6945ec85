// raytrace-bench: renders scenes x peers x methods x samplings in this process and writes
// DIR/results.csv for bench/plot.py. Where exceptions become exit codes.
#include "base/errors.h"
#include "base/exit_code.h"
#include "base/heap_pages.h"
#include "fma_ceiling.h"
#include "image/atomic_file.h"
#include "image/temporary_files.h"
#include "peers.h"
#include "plan.h"
#include "progress.h"
#include "results_csv.h"
#include "runner.h"
#include "summary.h"

#include <CLI/CLI.hpp>

#include <cstdlib>
#include <iostream>
#include <optional>
#include <thread>
#include <unistd.h>

namespace {

using namespace rt;
using namespace rt::bench;

struct Options {
    std::filesystem::path out;
    std::string plan = "full";
    bool quick = false;
    std::vector<std::string> peers = defaultPeers();
    PeerOptions peer;
    double maxCaseMinutes = 6;
    std::filesystem::path scenes = RT_SOURCE_DIR "/scenes";
    std::vector<std::filesystem::path> userScenes;
    std::optional<std::filesystem::path> driver;
};

// The Vulkan loader reads VK_DRIVER_FILES when the first instance is created: set before any
// peer is made, it is the only driver this process loads.
void useDriver(const std::filesystem::path& manifest) {
    std::error_code error;
    if (!std::filesystem::is_regular_file(manifest, error))
        throw InputError(manifest.string() + ": --driver: no such Vulkan driver manifest (a JSON file, "
                         "e.g. /usr/share/vulkan/icd.d/lvp_icd.x86_64.json or .local-lavapipe/lvp_icd.json)");
    const std::string path = std::filesystem::absolute(manifest).string();
    setenv("VK_DRIVER_FILES", path.c_str(), 1);
}

std::string label(const Plan& plan, const BenchCase& c) {
    if (peerNamed(c.peer).ownArithmetic) return plan.scenes[c.scene].name + " " + c.peer;
    return plan.scenes[c.scene].name + " " + c.peer + " " + std::string(methodInfo(c.method).name) +
           (c.accel == Accel::automatic ? "" : std::string(" accel ") + accelName(c.accel)) +
           " spp " + samplingName(c.sampling) +
           (c.sampling.adaptive ? " @" + std::to_string(int(c.sampling.threshold)) : "") +
           (c.threads ? " on " + std::to_string(c.threads) + " thread" + (c.threads == 1 ? "" : "s") : "");
}

int run(Options options) {
    if (options.quick) options.plan = "quick";
    if (options.driver) useDriver(*options.driver);
    const Plan plan = makePlan(options.plan, options.peers, options.scenes, options.userScenes);
    std::error_code error;
    std::filesystem::create_directories(options.out, error);
    if (error) throw InputError(options.out.string() + ": cannot create the folder: " + error.message());
    AtomicFile csv(options.out / "results.csv");  // an unwritable folder fails now, not at the end

    Runner runner(plan, options.peer);
    std::cerr << "raytrace-bench: plan " << plan.name << ", calibrating on a probe scene...\n";
    runner.calibrate();
    std::vector<BenchCase> cases;
    std::vector<double> estimates;
    double total = 0;
    for (const BenchCase& c : plan.cases) {
        const double estimate = runner.estimateSeconds(c);
        // The references are never skipped: every error depends on them.
        if (estimate > options.maxCaseMinutes * 60 && c.group != std::string(groupReference) &&
            !(c.peer == referencePeer && c.method == referenceMethod())) {
            std::cerr << "skipping " << label(plan, c) << ": estimated " << minutesAndSeconds(estimate)
                      << " > --max-case-minutes " << options.maxCaseMinutes << "\n";
            continue;
        }
        cases.push_back(c);
        estimates.push_back(estimate);
        total += estimate;
    }
    std::cerr << "raytrace-bench: " << cases.size() << " cases, estimated " << minutesAndSeconds(total)
              << " (minutes:seconds)\n";

    // Before the cases, on an idle machine as far as this run goes: the ceiling they are put
    // against.
    const FmaCeiling ceiling = measureFmaCeiling(std::max(1u, std::thread::hardware_concurrency()));
    std::cerr << "raytrace-bench: FMA ceiling " << ceiling.perSecond / 1e9 << " G/s on "
              << ceiling.threads << " threads (" << ceiling.kind << ")\n";
    const RunInfo info = describeRun(plan.name, ceiling.perSecond);
    const std::string header = csvHeader();
    csv.write(std::as_bytes(std::span(header)));
    Progress progress(cases.size(), total, std::cerr, isatty(STDERR_FILENO));
    std::vector<Measurement> measurements;
    for (std::size_t i = 0; i < cases.size(); ++i) {
        progress.begin(label(plan, cases[i]), estimates[i]);
        const auto start = std::chrono::steady_clock::now();
        measurements.push_back(runner.run(cases[i]));
        progress.end(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
        const std::string row = csvRow(info, plan, measurements.back());
        csv.write(std::as_bytes(std::span(row)));
    }
    progress.finish();
    csv.commit();
    printSummary(plan, measurements, std::cout);
    std::cout << "wrote " << (options.out / "results.csv").string() << "\n";
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    // Before anything loads a driver, so that its compiler's blocks land on huge pages.
    preferHugeHeapPages();
    installSignalCleanup();
    CLI::App app{"Measures render time against accuracy for every peer, method and sampling, "
                 "and writes DIR/results.csv for bench/plot.py.",
                 "raytrace-bench"};
    app.footer("Exit codes: 0 done, 1 runtime failure, 2 bad input.");
    Options options;
    app.add_option("--out", options.out, "folder for results.csv")->required();
    app.add_flag("--quick", options.quick, "a small subset that finishes in under a minute");
    app.add_option("--plan", options.plan, "full, quick, smoke (seconds: what the tests run), targets (issues 12 and 13's "
                   "figures: scripts/bench-lavapipes) or targets-smoke (the same on tiny scenes)")
        ->capture_default_str();
    std::string peerNames;
    for (const std::string& name : defaultPeers()) peerNames += (peerNames.empty() ? "" : ", ") + name;
    app.add_option("--peers", options.peers, "what to compare (" + peerNames + ")")->delimiter(',')
        ->capture_default_str();
    app.add_option("--device", options.peer.device, "GPU, as raytrace --device takes it");
    app.add_option("--threads", options.peer.threads, "CPU backend threads (default: all cores)");
    app.add_flag("--validate", options.peer.validation, "Khronos validation layer on the GPU");
    app.add_option("--max-case-minutes", options.maxCaseMinutes,
                   "skip a case estimated to take longer (never a reference)")
        ->capture_default_str();
    app.add_option("--scenes", options.scenes, "the folder holding codermind.txt")
        ->capture_default_str();
    app.add_option("--scene", options.userScenes,
                   "scene files of your own: measured instead of the plan's scenes, each against every "
                   "peer, method and the plan's samplings");
    app.add_option("--driver", options.driver,
                   "the Vulkan driver manifest to load (sets VK_DRIVER_FILES), e.g. .local-lavapipe/lvp_icd.json "
                   "from scripts/local-lavapipe; the CSV's driver column names it");
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int code = app.exit(e);
        return code == 0 ? 0 : exitInputError;
    }
    return exitCodeOf("raytrace-bench", [&] { return run(options); });
}
