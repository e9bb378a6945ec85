// What the reference methods tell about a render, counted the same way by both backends: the
// pixels float flagged as uncertain, those traced again in double, those whose reflections
// reached the bounce cap. --stats prints them as notes.
#pragma once

#include "backend.h"
#include "layout.h"

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace rt {

struct PixelCounts {
    std::atomic<std::size_t> uncertain{0};  // flagged by float
    std::atomic<std::size_t> traced64{0};   // traced (again) in double
    std::atomic<std::size_t> capped{0};     // reflections cut at the bounce cap

    void add(unsigned flags) {
        if (flags & RT_FLAG_UNCERTAIN) ++uncertain;
        if (flags & RT_FLAG_BOUNCE_CAP) ++capped;
    }
    // A pixel float flagged, traced again in double: the double trace's cap flag counts.
    void addRetraced(unsigned flags64) {
        ++uncertain;
        ++traced64;
        if (flags64 & RT_FLAG_BOUNCE_CAP) ++capped;
    }
};

// The backends keep each pixel's final RT_FLAG_... bits, the flags of the samples that made
// it, and this one of their own where the pixel was traced again in double (method auto).
inline constexpr std::uint8_t flagTracedInDouble = 0x80;

// Counts the pixels' final flags: supersampling may trace a pixel more than once (adaptive
// sampling's refine pass), and only its last value counts.
// Only the rows `rows` keeps: not its margins.
void countPixels(const std::vector<std::uint8_t>& flags, int width, const Rows& rows,
                 PixelCounts& counts);

// Sets report.method and report.tally (of `pixels` pixels); renderNotes() words them.
void describeCounts(Method method, const PixelCounts& counts, std::uint64_t pixels,
                    RenderReport& report);

// The notes of a tally: float's share and double's under auto, the pixels cut at the cap.
std::vector<std::string> countNotes(Method method, const PixelTally& tally);

}  // namespace rt
