// The order of a pixel list the device traces (adaptive sampling's refine list): along a
// Z-order curve (Morton order) over the pixels' positions, not row by row. A list dispatch gives
// a subgroup's lanes consecutive entries (layout.h's listEntryOf); in row order the 8 lanes of
// a silhouette's list took pixels from several edges of a row, often of different spheres, and
// each lane waited, masked, on the others' bounces. Along the curve consecutive entries are
// neighbours in both axes. Each pixel's samples and sum are its own, so the bytes do not depend
// on the order (docs/performance.md, section 9).
#pragma once

#include <glm/vec2.hpp>

#include <algorithm>
#include <cstdint>
#include <vector>

namespace rt::vulkan {

// v's bits spread to the even bits of the result: bit k to bit 2k.
inline std::uint64_t spreadBits(std::uint32_t v) {
    std::uint64_t x = v;
    x = (x | (x << 16)) & 0x0000ffff0000ffffull;
    x = (x | (x << 8)) & 0x00ff00ff00ff00ffull;
    x = (x | (x << 4)) & 0x0f0f0f0f0f0f0f0full;
    x = (x | (x << 2)) & 0x3333333333333333ull;
    x = (x | (x << 1)) & 0x5555555555555555ull;
    return x;
}

// A position's place on the Z-order curve: x's and y's bits interleaved, x in the even bits.
inline std::uint64_t zOrderKey(glm::uvec2 p) { return spreadBits(p.x) | (spreadBits(p.y) << 1); }

// Sorts positions along the curve (each position once: a tie cannot happen). Each key is
// worked out once, not in every comparison: on a refine list of 16 000 pixels 1.6 against
// 8.2 ms, time adaptive sampling's trace counts.
inline void sortAlongZOrder(std::vector<glm::uvec2>& positions) {
    struct Keyed {
        std::uint64_t key;
        glm::uvec2 position;
    };
    std::vector<Keyed> keyed;
    keyed.reserve(positions.size());
    for (const glm::uvec2 p : positions) keyed.push_back({zOrderKey(p), p});
    std::ranges::sort(keyed, {}, &Keyed::key);
    std::ranges::transform(keyed, positions.begin(), &Keyed::position);
}

}  // namespace rt::vulkan
