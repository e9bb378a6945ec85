#include "accel/bvh.h"

#include <algorithm>
#include <array>
#include <limits>
#include <numeric>

#include <glm/common.hpp>

namespace rt {

namespace {

constexpr int binCount = 16;
// Relative cost of a box test against a sphere test in the SAH: measured kernels spend about as
// much on a node as on a sphere (both are one fetch and a handful of operations).
constexpr double traversalCost = 1.0;
constexpr double sphereCost = 1.0;

Box empty() {
    constexpr double inf = std::numeric_limits<double>::infinity();
    return {glm::dvec3(inf), glm::dvec3(-inf)};
}

Box merged(const Box& a, const Box& b) {
    return {glm::min(a.lo, b.lo), glm::max(a.hi, b.hi)};
}

double area(const Box& b) {
    if (b.lo.x > b.hi.x) return 0;
    const glm::dvec3 d = b.hi - b.lo;
    return 2 * (d.x * d.y + d.y * d.z + d.z * d.x);
}

glm::dvec3 centre(const Box& b) { return 0.5 * (b.lo + b.hi); }

struct Builder {
    std::span<const Box> boxes;
    Bvh bvh;

    struct Split {
        int axis = -1;
        double position = 0;
        double cost = std::numeric_limits<double>::infinity();
    };

    // Binned SAH over the centroids of order[first, last).
    Split bestSplit(std::uint32_t first, std::uint32_t last, const Box& bounds) const {
        Box centroids = empty();
        for (std::uint32_t i = first; i < last; ++i) {
            const glm::dvec3 c = centre(boxes[bvh.order[i]]);
            centroids = merged(centroids, {c, c});
        }
        Split best;
        for (int axis = 0; axis < 3; ++axis) {
            const double lo = centroids.lo[axis], hi = centroids.hi[axis];
            if (!(hi > lo)) continue;
            std::array<Box, binCount> binBounds;
            binBounds.fill(empty());
            std::array<std::uint32_t, binCount> binCounts{};
            const double scale = binCount / (hi - lo);
            for (std::uint32_t i = first; i < last; ++i) {
                const Box& b = boxes[bvh.order[i]];
                const int bin = std::min(binCount - 1, int((centre(b)[axis] - lo) * scale));
                binBounds[bin] = merged(binBounds[bin], b);
                ++binCounts[bin];
            }
            // Sweep from the right for the area and count of every suffix.
            std::array<double, binCount> rightArea{};
            std::array<std::uint32_t, binCount> rightCount{};
            Box right = empty();
            std::uint32_t count = 0;
            for (int bin = binCount - 1; bin > 0; --bin) {
                right = merged(right, binBounds[bin]);
                count += binCounts[bin];
                rightArea[bin] = area(right);
                rightCount[bin] = count;
            }
            Box left = empty();
            count = 0;
            for (int bin = 0; bin < binCount - 1; ++bin) {
                left = merged(left, binBounds[bin]);
                count += binCounts[bin];
                if (count == 0 || rightCount[bin + 1] == 0) continue;
                const double cost = traversalCost + sphereCost *
                                    (area(left) * count + rightArea[bin + 1] * rightCount[bin + 1]) /
                                    area(bounds);
                if (cost < best.cost) best = {axis, lo + (bin + 1) / scale, cost};
            }
        }
        return best;
    }

    // Builds the subtree of order[first, last) at the end of the node list.
    void build(std::uint32_t first, std::uint32_t last) {
        Box bounds = empty();
        for (std::uint32_t i = first; i < last; ++i) bounds = merged(bounds, boxes[bvh.order[i]]);
        const std::uint32_t index = std::uint32_t(bvh.nodes.size());
        bvh.nodes.push_back({.bounds = bounds});
        const std::uint32_t count = last - first;
        const Split split = count > 1 ? bestSplit(first, last, bounds) : Split{};
        const double leafCost = sphereCost * count;
        std::uint32_t middle = first;
        if (split.axis >= 0 && (count > bvhMaxLeafSize || split.cost < leafCost)) {
            const auto begin = bvh.order.begin() + first, end = bvh.order.begin() + last;
            middle = std::uint32_t(
                std::stable_partition(begin, end,
                                      [&](std::uint32_t p) {
                                          return centre(boxes[p])[split.axis] < split.position;
                                      }) -
                bvh.order.begin());
        }
        if (middle == first || middle == last) {
            if (count <= bvhMaxLeafSize) {  // a leaf: small enough, and no split pays
                bvh.nodes[index].first = first;
                bvh.nodes[index].count = count;
                bvh.nodes[index].skip = index + 1;
                return;
            }
            middle = first + count / 2;  // centres no plane separates (coincident spheres)
        }
        build(first, middle);
        build(middle, last);
        bvh.nodes[index].skip = std::uint32_t(bvh.nodes.size());
    }
};

}  // namespace

Bvh buildBvh(std::span<const Box> primitives) {
    Builder builder{primitives, {}};
    builder.bvh.order.resize(primitives.size());
    std::iota(builder.bvh.order.begin(), builder.bvh.order.end(), 0u);
    if (!primitives.empty()) builder.build(0, std::uint32_t(primitives.size()));
    return std::move(builder.bvh);
}

}  // namespace rt
