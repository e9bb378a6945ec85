#include "render/render_memory.h"

#include "accel/light_cells.h"
#include "accel/node_grid.h"
#include "accel/primary_cells.h"
#include "base/errors.h"
#include "layout.h"
#include "scene/acceleration.h"

#include <algorithm>
#include <cstdio>
#include <unistd.h>

namespace rt {

namespace {

// One variant's tree and primary rays' lists (host/scene/acceleration.cpp), at most: a tree of
// 2n - 1 nodes over n spheres (each as the kernel reads it and as the CPU twin does), its order
// of them and the two copies of their boxes it is built from (48 bytes each); the lists' table of at most maxCellEntries entries, and the counts and
// spans buildPrimaryCells keeps while it fills them, unless the table's heads alone are over;
// and the shadow rays' lists (lightCellsBytes), copied after the primary rays' into one array
// (so the primary table once more).
std::uint64_t accelerationBytes(const Scene& scene, Accel accel) {
    const std::uint64_t n = scene.spheres.size();
    if (!usesBvh(n, accel)) return 0;
    const std::uint64_t tree =
        (2 * n - 1) * (sizeof(gpu::GpuNode) + sizeof(NodeBox)) + 4 * n + 2 * 48 * n;
    if (accel == Accel::bvh) return tree;
    const std::uint64_t cells =
        std::uint64_t(cellsAcross(scene.width)) * cellsAcross(scene.height);
    const std::uint64_t shadows =
        usesLightCells(n, accel)
            ? lightCellsBytes(scene.lights.size(), n, lightCellsAcross(n), maxCellEntries)
            : 0;
    if (cells + 1 > maxCellEntries) return tree + shadows;
    const std::uint64_t table = std::min<std::uint64_t>(cells + 1 + n * cells, maxCellEntries);
    const std::uint64_t copies = shadows == 0 ? 1 : 2;
    return tree + copies * table * sizeof(gpu::GpuCellEntry) + 4 * cells + 16 * n + shadows;
}

// One variant's background cover (host/accel/primary_cells.h): a bit a cell, and the boxes it
// is made from, which a tree's count holds where there is one.
std::uint64_t coverBytes(const Scene& scene, Accel accel) {
    const std::uint64_t n = scene.spheres.size();
    const std::uint64_t cells = std::uint64_t(cellsAcross(scene.width)) * cellsAcross(scene.height);
    return (usesBvh(n, accel) ? 0 : 48 * n) + (cells <= maxCoverCells ? (cells + 7) / 8 : 0);
}

}  // namespace

std::uint64_t renderMemoryBytes(const Scene& scene, ImageFormat format, const Sampling& sampling,
                                int bandRows, Accel accel) {
    const std::uint64_t width = std::uint64_t(scene.width);
    const std::uint64_t pixels = width * std::uint64_t(scene.height);
    const int rows = bandRows > 0 ? std::min(bandRows, scene.height) : scene.height;
    const bool banded = rows < scene.height;
    const int margin = banded && sampling.adaptive ? 2 : 0;
    const std::uint64_t band = width * std::uint64_t(std::min(scene.height, rows + margin));
    const bool png = format == ImageFormat::png;
    const std::uint64_t image = 3 * band + (margin ? 3 * width * std::uint64_t(rows) : 0) +
                                (png && banded ? 3 * pixels : 0);
    const std::uint64_t writer = png ? 2 * 3 * pixels : std::uint64_t(1) << 20;
    const std::uint64_t gpuTile = 4 * std::min<std::uint64_t>(band, std::uint64_t(1) << 22);
    // A tile's list of workgroups (host/vulkan/tile_list.h), on the host and the
    // device: 8 bytes for each 64 pixels.
    const std::uint64_t tileList = gpuTile / 32;
    const std::uint64_t flags = band;
    const std::uint64_t sums = sampling.adaptive || sampling.gridSize > 1
                                   ? sizeof(gpu::GpuSampleSumF64) * std::min<std::uint64_t>(band, 1u << 20)
                                   : 0;
    // The refined copy of the band, and the list: a mark, a position and a packed position.
    const std::uint64_t refine = sampling.adaptive ? (3 + 1 + 8 + 4) * band : 0;
    // Robust keeps many spheres in double too, for its primary rays (host/scene/prepare.h).
    const std::uint64_t exact =
        keepsExactSpheres(scene.spheres.size()) ? sizeof(gpu::GpuSphereF64) : 0;
    const std::uint64_t sceneBytes =
        scene.spheres.size() * (sizeof(Sphere) + sizeof(gpu::GpuSphere) + exact) +
        scene.materials.size() * (sizeof(Material) + sizeof(gpu::GpuMaterial)) +
        scene.lights.size() * (sizeof(Light) + sizeof(gpu::GpuLight));
    // A plan prepares at most two variants (auto: its float pass and double).
    const std::uint64_t acceleration = 2 * (accelerationBytes(scene, accel) + coverBytes(scene, accel));
    return image + writer + gpuTile + tileList + flags + sums + refine + sceneBytes + acceleration;
}

std::uint64_t physicalMemoryBytes() {
    return std::uint64_t(::sysconf(_SC_PHYS_PAGES)) * std::uint64_t(::sysconf(_SC_PAGESIZE));
}

std::string byteText(std::uint64_t bytes) {
    const char* units[] = {"KiB", "MiB", "GiB", "TiB"};
    if (bytes < 1024) return std::to_string(bytes) + " bytes";
    double value = double(bytes) / 1024;
    int unit = 0;
    for (; value >= 1024 && unit < 3; ++unit) value /= 1024;
    char text[32];
    std::snprintf(text, sizeof text, value < 10 ? "%.1f %s" : "%.0f %s", value, units[unit]);
    return text;
}

void checkRenderMemory(const Scene& scene, ImageFormat format, std::uint64_t limit,
                       const Sampling& sampling, int bandRows, Accel accel) {
    const std::uint64_t needed = renderMemoryBytes(scene, format, sampling, bandRows, accel);
    if (needed <= limit) return;
    throw InputError(scene.source + ":" + std::to_string(scene.sizeLine) + ": the " +
                     std::to_string(scene.width) + " x " + std::to_string(scene.height) +
                     " image needs about " + byteText(needed) + " (" + std::to_string(needed) +
                     " bytes) to render and write as " +
                     (format == ImageFormat::png ? "PNG" : "TGA") + ", more than --max-memory " +
                     byteText(limit) + " allows; render it smaller" +
                     (format == ImageFormat::png ? ", write it as .tga (streamed in bands)" : "") +
                     " or raise --max-memory");
}

}  // namespace rt
