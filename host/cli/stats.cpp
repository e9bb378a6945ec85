#include "cli/stats.h"

#include "image/atomic_file.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <ostream>
#include <sys/resource.h>

namespace rt {

namespace {

std::string row(const char* phase, double ms) {
    char text[64];
    std::snprintf(text, sizeof text, "  %-9s %9.2f ms\n", phase, ms);
    return text;
}

}  // namespace

std::uint64_t peakResidentBytes() {
    rusage usage{};
    if (getrusage(RUSAGE_SELF, &usage) != 0) return 0;
    return std::uint64_t(usage.ru_maxrss) * 1024;  // Linux gives kilobytes
}

void printStats(const RunStats& s, std::ostream& out) {
    const double pixels = double(s.width) * double(s.height);
    out << "device    " << s.device << " (" << s.driver << ")\n"
        << "render    " << s.backend << ", method " << s.method << ", spp " << s.spp << ", "
        << s.width << " x " << s.height << ", " << s.spheres << " spheres, " << s.lights
        << " lights\n"
        << "rays      " << s.report.primaryRays << " primary ("
        << (pixels > 0 ? double(s.report.primaryRays) / pixels : 0) << " a pixel), ";
    if (s.report.raysTraced > 0)  // the CPU backend counts them; the kernel does not
        out << s.report.raysTraced << " in all (primary, reflected, shadow), ";
    out << s.report.refinedPixels << " pixels refined\n"
        << "bands     " << s.bands << " of at most " << s.bandRows << " rows; peak memory "
        << s.peakRssBytes / (1024 * 1024) << " MiB (RSS)\n"
        << row("scene", s.scene) << row("setup", s.setup) << row("pipeline", s.report.pipelineMs)
        << row("render", s.report.renderMs) << row("  trace", s.report.traceMs)
        << row("readback", s.report.readbackMs) << row("write", s.write) << row("total", s.total);
    for (const std::string& note : renderNotes(s.report)) out << "note      " << note << '\n';
}

void writeStatsJson(const RunStats& s, const std::filesystem::path& path) {
    const nlohmann::json json = {
        {"device", s.device},   {"driver", s.driver}, {"backend", s.backend},
        {"method", s.method},   {"width", s.width},   {"height", s.height},
        {"spheres", s.spheres}, {"lights", s.lights}, {"notes", renderNotes(s.report)},
        {"spp", s.spp},         {"primary_rays", s.report.primaryRays},
        {"refined_pixels", s.report.refinedPixels},
        {"rays_traced", s.report.raysTraced > 0 ? nlohmann::json(s.report.raysTraced) : nlohmann::json()},
        {"bands", s.bands},     {"band_rows", s.bandRows},
        {"peak_rss_bytes", s.peakRssBytes},
        {"ms",
         {{"scene", s.scene},
          {"setup", s.setup},
          {"pipeline", s.report.pipelineMs},
          {"render", s.report.renderMs},
          {"trace", s.report.traceMs},
          {"readback", s.report.readbackMs},
          {"write", s.write},
          {"total", s.total}}},
    };
    const std::string text = json.dump(2) + "\n";
    AtomicFile file(path);
    file.write(std::as_bytes(std::span(text)));
    file.commit();
}

}  // namespace rt
