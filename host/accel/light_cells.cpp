#include "accel/light_cells.h"

#include "accel/float_bounds.h"

#include <glm/common.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace rt {

namespace {

// The cells of one face (lightCellOf's numbering: +x, -x, +y, -y, +z, -z) a box, relative to the
// light, is seen through: the face's other two axes, in lightCellOf's order, are its columns
// and rows.
struct FaceSpan {
    std::uint32_t x0 = 1, x1 = 0, y0 = 1, y1 = 0;  // empty unless the face sees the box
    bool empty() const { return x0 > x1; }
};

// Where the directions to a box [lo, hi] along one of the face's other axes cross the plane at
// distance 1 (a / m, for a in [lo, hi] and m in [m0, m1], m1 > 0 and m0 >= 0): at its corners,
// and unbounded where the box reaches the plane through the light (m0 = 0).
void planeSpan(double lo, double hi, double m0, double m1, double& a, double& b) {
    constexpr double infinity = std::numeric_limits<double>::infinity();
    a = lo >= 0 ? lo / m1 : m0 > 0 ? lo / m0 : -infinity;
    b = hi <= 0 ? hi / m1 : m0 > 0 ? hi / m0 : infinity;
}

// The cells [first, last] of `across` a span [a, b] of the plane covers, with the slack; false
// if it covers none.
bool cellSpan(double a, double b, std::uint32_t across, std::uint32_t& first, std::uint32_t& last) {
    a -= lightCellSlack;
    b += lightCellSlack;
    if (b < -1 || a > 1) return false;
    const double scale = 0.5 * across;
    first = std::uint32_t(std::clamp(std::floor((a + 1) * scale), 0.0, double(across - 1)));
    last = std::uint32_t(std::clamp(std::floor((b + 1) * scale), 0.0, double(across - 1)));
    return true;
}

FaceSpan faceSpan(const Box& box, int face, std::uint32_t across) {
    // lightCellOf's axes: the face's own, then its columns' and its rows'.
    constexpr int axes[3][3] = {{0, 1, 2}, {1, 2, 0}, {2, 0, 1}};
    const int* axis = axes[face / 2];
    const bool negative = face % 2 == 1;
    const double m0 = negative ? -box.hi[axis[0]] : box.lo[axis[0]];
    const double m1 = negative ? -box.lo[axis[0]] : box.hi[axis[0]];
    if (m1 <= 0) return {};  // wholly behind the face
    double a0, a1, b0, b1;
    planeSpan(box.lo[axis[1]], box.hi[axis[1]], std::max(m0, 0.0), m1, a0, a1);
    planeSpan(box.lo[axis[2]], box.hi[axis[2]], std::max(m0, 0.0), m1, b0, b1);
    FaceSpan span;
    if (!cellSpan(a0, a1, across, span.x0, span.x1) || !cellSpan(b0, b1, across, span.y0, span.y1))
        return {};
    return span;
}

// The distance from the origin to the nearest point of a box: 0 inside it.
double nearestDistance(const Box& box) {
    const glm::dvec3 gap = glm::max(glm::max(box.lo, -box.hi), glm::dvec3(0.0));
    return std::sqrt(gap.x * gap.x + gap.y * gap.y + gap.z * gap.z);
}

// A box a face of a light's cube sees, and through which cells.
struct Seen {
    std::size_t light;
    int face;
    std::uint32_t sphere;
    FaceSpan span;
    float near;
};
static_assert(sizeof(Seen) == lightCellsSpanBytes);

}  // namespace

std::uint32_t lightCellsAcross(std::size_t spheres) {
    const auto across = std::uint32_t(std::ceil(std::sqrt(8.0 * double(spheres))));
    return std::clamp<std::uint32_t>(across, 8, 128);
}

std::uint64_t lightCellsBytes(std::size_t lights, std::size_t spheres, std::uint32_t across,
                              std::size_t maxEntries) {
    std::uint64_t most = 0;  // of every try: fewer cells a face after one that was too many
    if (lights == 0 || spheres == 0) return 0;
    for (; across >= 8; across /= 2) {
        const std::uint64_t cells = std::uint64_t(lights) * 6 * across * across;
        if (cells + 1 > maxEntries) continue;
        const std::uint64_t entries = std::min<std::uint64_t>(cells + 1 + cells * spheres, maxEntries);
        const std::uint64_t seen = std::min<std::uint64_t>(std::uint64_t(lights) * 6 * spheres, maxEntries);
        most = std::max(most, 2 * entries * sizeof(gpu::GpuCellEntry) + 2 * 4 * cells + seen * lightCellsSpanBytes);
    }
    return most;
}

LightCells buildLightCells(std::span<const Box> boxes, std::span<const glm::dvec3> lights,
                           double pad, std::uint32_t across, std::size_t first,
                           std::size_t maxEntries) {
    LightCells cells;
    if (boxes.empty() || lights.empty() || across == 0) return cells;
    const std::size_t perLight = 6 * std::size_t(across) * across;
    const std::size_t tableSize = lights.size() * perLight;
    std::size_t total = tableSize + 1;
    if (total > maxEntries) return cells;
    // The table's entry of light j's face and cell (x, y): lightCellOf's numbering.
    const auto cellOf = [&](std::size_t j, int face, std::uint32_t x, std::uint32_t y) {
        return j * perLight + (std::size_t(face) * across + y) * across + x;
    };
    std::vector<std::uint32_t> counts(tableSize, 0);
    std::vector<Seen> seen;
    for (std::size_t j = 0; j < lights.size(); ++j)
        for (std::uint32_t k = 0; k < boxes.size(); ++k) {
            const Box box{boxes[k].lo - pad - lights[j], boxes[k].hi + pad - lights[j]};
            const float near = floatBelow(nearestDistance(box));
            for (int face = 0; face < 6; ++face) {
                const FaceSpan span = faceSpan(box, face, across);
                if (span.empty()) continue;
                total += std::size_t(span.x1 - span.x0 + 1) * (span.y1 - span.y0 + 1);
                if (total > maxEntries) return {};
                seen.push_back({j, face, k, span, near});
                for (std::uint32_t y = span.y0; y <= span.y1; ++y)
                    for (std::uint32_t x = span.x0; x <= span.x1; ++x)
                        ++counts[cellOf(j, face, x, y)];
            }
        }
    cells.across = across;
    cells.entries.resize(total);
    std::size_t start = first + tableSize + 1;
    for (std::size_t c = 0; c < tableSize; ++c) {
        cells.entries[c] = {.sphere = std::uint32_t(start), .nearZ = 0.0f};
        start += counts[c];
    }
    cells.entries[tableSize] = {.sphere = std::uint32_t(start), .nearZ = 0.0f};
    std::vector<std::uint32_t> filled(tableSize, 0);
    for (const Seen& s : seen)
        for (std::uint32_t y = s.span.y0; y <= s.span.y1; ++y)
            for (std::uint32_t x = s.span.x0; x <= s.span.x1; ++x) {
                const std::size_t c = cellOf(s.light, s.face, x, y);
                cells.entries[cells.entries[c].sphere - first + filled[c]++] = {.sphere = s.sphere,
                                                                               .nearZ = s.near};
            }
    // Nearest box first; an equal distance by sphere index, so the lists are the same everywhere.
    for (std::size_t c = 0; c < tableSize; ++c)
        std::sort(cells.entries.begin() + std::ptrdiff_t(cells.entries[c].sphere - first),
                  cells.entries.begin() + std::ptrdiff_t(cells.entries[c + 1].sphere - first),
                  [](const gpu::GpuCellEntry& a, const gpu::GpuCellEntry& b) {
                      return a.nearZ < b.nearZ || (a.nearZ == b.nearZ && a.sphere < b.sphere);
                  });
    return cells;
}

}  // namespace rt
