// What --stats prints and --stats-json writes: the device and the milliseconds of each phase.
#pragma once

#include "render/backend.h"

#include <filesystem>
#include <iosfwd>
#include <string>

namespace rt {

struct RunStats {
    std::string device, driver, backend, method, spp;
    int width = 0, height = 0;
    std::size_t spheres = 0, lights = 0;
    double scene = 0, setup = 0;
    RenderReport report;
    double write = 0, total = 0;
    int bands = 1, bandRows = 0;      // host/render/band_render.h: how the image went out
    std::uint64_t peakRssBytes = 0;   // the process's peak resident memory, at the end
};

std::uint64_t peakResidentBytes();  // getrusage's ru_maxrss

void printStats(const RunStats& stats, std::ostream& out);
void writeStatsJson(const RunStats& stats, const std::filesystem::path& path);

}  // namespace rt
