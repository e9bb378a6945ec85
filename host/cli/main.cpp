// raytrace: scene file in, image file out. The one place where exceptions become exit codes.
#include "render/backend.h"
#include "render/band_render.h"
#include "cli/help_formatter.h"
#include "cli/stats.h"
#include "cli/version.h"
#include "base/errors.h"
#include "base/exit_code.h"
#include "base/heap_pages.h"
#include "image/atomic_file.h"
#include "image/standard_output.h"
#include "image/temporary_files.h"
#include "image/tga.h"
#include "image/write_image.h"
#include "render/method.h"
#include "preview/preview.h"
#include "render/progress_bar.h"
#include "render/render_memory.h"
#include "scene/acceleration.h"
#include "scene/parse.h"
#include "render/supersampling.h"
#include "base/timer.h"
#include "vulkan/devices.h"

#include <CLI/CLI.hpp>

#include <csignal>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <unistd.h>

namespace {

using namespace rt;

struct Options {
    std::string scene;
    std::string output;
    std::optional<ImageFormat> format;
    bool version = false;
    BackendOptions backend;
    std::string method = "auto";
    Accel accel = Accel::automatic;
    std::string spp = "1";
    std::optional<float> threshold;
    bool listDevices = false;
    bool stats = false;
    std::string statsJson;
    bool preview = false;
    std::optional<int> frames;
    std::uint64_t maxMemory = 0;  // 0: this machine's physical memory
    int bandRows = 0;             // 0: as many rows as bandPixels
    bool quiet = false;
    double progressAfter = 1;  // seconds a render must be estimated at to show the bar
};

// A band of up to 16 Mi pixels (48 MiB of RGB): a 16384 x 16384 image goes out in 16 of them.
constexpr std::uint64_t bandPixels = std::uint64_t(1) << 24;

// The bar drawn on stderr while a long render runs (host/render/band_render.h decides when).
void drawProgress(double done, double seconds) {
    const double left = done > 0 ? seconds * (1 - done) / done : 0;
    std::cerr << clearLine << "raytrace " << progressBar(done) << "  " << minutesAndSeconds(seconds)
              << " elapsed, ~" << minutesAndSeconds(left) << " left" << std::flush;
}

void listDevicesTo(std::ostream& out) {
    for (const vulkan::DeviceInfo& d : vulkan::listDevices())
        out << d.index << ": " << d.name << " (" << d.type << ", Vulkan " << d.apiVersion
            << ", " << d.driver << (d.float64 ? ", float64" : "") << ")\n";
}

Sampling samplingOf(const Options& options) {
    Sampling sampling = samplingFromName(options.spp);
    if (options.threshold) {
        if (!sampling.adaptive) throw InputError("--adaptive-threshold goes with --spp adaptive");
        if (!(*options.threshold >= 0 && *options.threshold <= 255))
            throw InputError("--adaptive-threshold: give 0 ... 255 steps");
        sampling.threshold = *options.threshold;
    }
    return sampling;
}

// OUTPUT, if given, is where the S key saves (and chooses the format); else SCENE's name as
// a PNG in the current folder.
void runPreviewOf(const Options& options) {
    if (options.scene.empty())
        throw InputError("give a scene file: raytrace SCENE --preview (see --help)");
    if (options.scene == "-" || isStandardOutput(options.output))
        throw InputError("--preview watches a scene file and saves to files: it takes no `-`");
    const std::filesystem::path saveAs =
        options.output.empty() ? std::filesystem::path(options.scene).stem().concat(".png")
                               : std::filesystem::path(options.output);
    imageFormatFor(saveAs);  // an unknown extension is refused now, not at the first S
    runPreview({.scene = options.scene,
                .saveAs = saveAs,
                .settings = {.method = methodFromName(options.method),
                             .accel = options.accel,
                             .sampling = samplingOf(options)},
                .backend = options.backend,
                .frames = options.frames});
}

// OUTPUT `-` is standard output, which takes no temporary file and cannot be taken back.
std::unique_ptr<ByteSink> openOutput(const std::string& output) {
    if (isStandardOutput(output)) return std::make_unique<StandardOutput>();
    return std::make_unique<AtomicFile>(output);
}

int run(const Options& options) {
    if (options.version) {
        printVersion(std::cout, options.backend.device);
        return 0;
    }
    if (options.listDevices) {
        listDevicesTo(std::cout);
        return 0;
    }
    if (options.preview) {
        runPreviewOf(options);
        return 0;
    }
    if (options.scene.empty() || options.output.empty())
        throw InputError("give a scene file and an output image: raytrace SCENE OUTPUT "
                         "(see --help)");
    const Timer total;
    RunStats stats;
    const Method method = methodFromName(options.method);
    const Sampling sampling = samplingOf(options);
    const ImageFormat format = outputFormat(options.output, options.format);
    // With the image on stdout, everything else goes to stderr.
    std::ostream& report = isStandardOutput(options.output) ? std::cerr : std::cout;

    const Timer sceneTimer;
    const Scene scene = loadScene(options.scene);
    for (const std::string& warning : scene.warnings) std::cerr << "warning: " << warning << '\n';
    checkImageFits(format, scene.width, scene.height);
    // TGA streams out band by band; a PNG is gathered whole for its encoder, so its bands are
    // only for the progress bar.
    const int bandRows = options.bandRows > 0 ? options.bandRows
                         : format == ImageFormat::tga ? rowsHolding(bandPixels, scene.width)
                                                      : scene.height;
    checkRenderMemory(scene, format, options.maxMemory ? options.maxMemory : physicalMemoryBytes(),
                      sampling, bandRows, options.accel);
    stats.scene = sceneTimer.milliseconds();

    // Opened before the render: an unwritable destination fails now, not after it.
    const std::unique_ptr<ByteSink> output = openOutput(options.output);
    ByteSink& file = *output;

    const Timer setupTimer;
    const std::unique_ptr<Backend> backend = makeBackend(options.backend);
    stats.setup = setupTimer.milliseconds();

    std::optional<TgaWriter> tga;
    if (format == ImageFormat::tga) tga.emplace(file, scene.width, scene.height);
    Image whole;  // a PNG's bands, gathered
    const bool bar = !options.quiet && isatty(STDERR_FILENO);
    const BandOptions bands{.maxRows = bandRows,
                            .progress = bar ? drawProgress : nullptr,
                            .progressAfterSeconds = options.progressAfter};
    stats.bandRows = std::min(bandRows, scene.height);
    stats.bands = 0;
    renderInBands(*backend, scene, {.method = method, .accel = options.accel, .sampling = sampling},
                  bands, stats.report, [&](const Image& band, int firstRow) {
                      const Timer writeTimer;
                      ++stats.bands;
                      if (tga) {
                          tga->writeRows(band);
                      } else if (band.height == scene.height) {
                          writeImage(band, format, file);
                      } else {
                          if (whole.pixels.empty()) whole = Image(scene.width, scene.height);
                          whole.copyRows(band, 0, band.height, firstRow);
                      }
                      stats.write += writeTimer.milliseconds();
                  });
    if (bar) std::cerr << clearLine << std::flush;
    const Timer writeTimer;
    if (!whole.pixels.empty()) writeImage(whole, format, file);
    file.commit();
    stats.write += writeTimer.milliseconds();
    stats.peakRssBytes = peakResidentBytes();
    stats.total = total.milliseconds();

    stats.device = backend->deviceName();
    stats.driver = backend->driverName();
    stats.backend = backend->name();
    stats.method = std::string(methodInfo(method).name);
    stats.spp = samplingName(sampling);
    stats.width = scene.width;
    stats.height = scene.height;
    stats.spheres = scene.spheres.size();
    stats.lights = scene.lights.size();
    if (options.stats) printStats(stats, report);
    if (!options.statsJson.empty()) writeStatsJson(stats, options.statsJson);
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    // Before anything loads a driver, so that its compiler's blocks land on huge pages.
    preferHugeHeapPages();
    installSignalCleanup();
    // A reader of OUTPUT - that goes away would kill us silently with SIGPIPE; ignored, the
    // write fails with EPIPE and the program says so once and exits with 1.
    std::signal(SIGPIPE, SIG_IGN);
    CLI::App app{"Renders a scene of the Codermind ray tracing tutorial (v1.0 format) with a "
                 "Vulkan compute shader, or on the CPU.",
                 "raytrace"};
    app.footer("Exit codes: 0 done, 1 runtime failure (device, memory, file system), "
               "2 bad input (options, scene file).");
    Options options;
    // Option texts are words (`gpu|cpu`), not CLI11's type names and value mappings.
    app.formatter(std::make_shared<HelpFormatter>());
    app.add_option("SCENE", options.scene,
                   "scene file in the tutorial's v1.0 format; - reads standard input");
    app.add_option("OUTPUT", options.output,
                   "image to write: .tga (24-bit, as the tutorial) or .png; - writes it to "
                   "standard output (with --format); with --preview, where the S key saves");
    app.add_flag("--version", options.version,
                 "print the version, the Vulkan loader's and the device's, and exit");
    const std::map<std::string, ImageFormat> formats{{"tga", ImageFormat::tga},
                                                     {"png", ImageFormat::png}};
    app.add_option("--format", options.format,
                   "the image format: needed for OUTPUT -; with a file name it must agree "
                   "with the extension; not with --preview")
        ->transform(CLI::CheckedTransformer(formats))
        ->option_text("tga|png");
    const std::map<std::string, BackendKind> backends{{"gpu", BackendKind::gpu},
                                                      {"cpu", BackendKind::cpu}};
    app.add_option("--backend", options.backend.kind, "gpu (Vulkan compute, default) or cpu")
        ->transform(CLI::CheckedTransformer(backends))
        ->option_text("gpu|cpu");
    app.add_option("--method", options.method, "how to trace (default auto)")
        ->option_text(methodNames());
    const std::map<std::string, Accel> accels{
        {"auto", Accel::automatic}, {"none", Accel::none}, {"bvh", Accel::bvh},
        {"cells", Accel::cells}};
    app.add_option("--accel", options.accel,
                   "auto (a BVH and primary rays' cells from " + std::to_string(bvhCrossover) +
                       " spheres on, shadow rays' from " + std::to_string(lightCellsCrossover) +
                       ", the default), none (test every sphere), bvh (a BVH for every ray) or "
                       "cells (a BVH, and candidate lists for primary and shadow rays); the image "
                       "is the same")
        ->transform(CLI::CheckedTransformer(accels))
        ->option_text("auto|none|bvh|cells");
    app.add_option("--spp", options.spp,
                   "samples per pixel: a square (1, 4, 16 ... 1024) on a stratified grid, or "
                   "adaptive (default 1)")
        ->option_text("N|adaptive");
    app.add_option("--adaptive-threshold", options.threshold,
                   "--spp adaptive: steps neighbours may differ by before a pixel gets more "
                   "samples (default " + std::to_string(int(Sampling{}.threshold)) + ")")
        ->option_text("STEPS");
    app.add_option("--device", options.backend.device,
                   "GPU to use: an index or part of a name from --list-devices")
        ->option_text("N|NAME");
    app.add_flag("--list-devices", options.listDevices, "list the Vulkan devices and exit");
    // Refused rather than hit: a hundred thousand threads would fail half-way through starting.
    app.add_option("--threads", options.backend.threads, "CPU backend threads (default: all cores)")
        ->check(CLI::Range(1u, 1024u))
        ->option_text("N");
    app.add_flag("--validate", options.backend.validation,
                 "enable the Khronos validation layer; any message fails the run");
    app.add_flag("--validate-thorough", options.backend.thoroughValidation,
                 "--validate with synchronisation, GPU-assisted and best-practices checks too "
                 "(slow: the layer instruments the shader); not with --preview");
    app.add_flag("--stats", options.stats,
                 "print the device and each phase's time in ms (on stderr with OUTPUT -); not with "
                 "--preview");
    app.add_option("--stats-json", options.statsJson,
                   "write the --stats figures as JSON; not with --preview")
        ->option_text("FILE");
    CLI::Option* preview = app.add_flag(
        "--preview", options.preview,
        "show the render in a window that follows the scene file as it changes (F1: keys); "
        "not with --stats, --stats-json, --max-memory, --band-rows, --validate-thorough or "
        "--format");
    app.add_option("--frames", options.frames,
                   "with --preview: render and present N frames, then quit (for tests)")
        ->check(CLI::PositiveNumber)
        ->needs(preview)
        ->option_text("N");
    app.add_option("--max-memory", options.maxMemory,
                   "refuse a render that needs more memory than this (bytes, or 512M, 4G, ...; "
                   "default: this machine's physical memory); not with --preview")
        ->transform(CLI::AsSizeValue(false))
        ->option_text("SIZE");
    app.add_option("--band-rows", options.bandRows,
                   "render and write the image in bands of at most N rows (default: 16 Mi "
                   "pixels a band for TGA, streamed to the file; the whole image for PNG); not with "
                   "--preview")
        ->check(CLI::PositiveNumber)
        ->option_text("N");
    app.add_flag("--quiet", options.quiet, "no progress bar on stderr");
    app.add_option("--progress-after", options.progressAfter,
                   "show the progress bar (on a terminal) for renders estimated at more than this "
                   "many seconds (default 1)")
        ->option_text("SECONDS");
    // --max-memory guards the image written to a file; --validate-thorough has been run over
    // the headless render paths only (tests/validation_test.cpp), not the preview's swapchain;
    // the preview saves in the format OUTPUT's extension names.
    for (const char* headlessOnly :
         {"--stats", "--stats-json", "--max-memory", "--validate-thorough", "--band-rows",
          "--format"})
        app.get_option(headlessOnly)->excludes(preview);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& error) {
        const int code = app.exit(error);
        return code == 0 ? 0 : exitInputError;
    }
    return exitCodeOf("raytrace", [&] { return run(options); });
}
