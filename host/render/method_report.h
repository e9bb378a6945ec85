// What the reference methods tell about a render, counted the same way by both backends: the
// pixels float flagged as uncertain, those traced again in double, those whose reflections
// reached the bounce cap. --stats prints them as notes.
#pragma once

#include "render/backend.h"
#include "layout.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace rt {

// The backends keep each pixel's final RT_FLAG_... bits, the flags of the samples that made
// it, and this one of their own where the pixel was traced again in double (method auto).
inline constexpr std::uint8_t flagTracedInDouble = 0x80;
// What a pixel the plan traced again carries: float was unsure of it, double traced it.
inline constexpr std::uint8_t flagsRetraced = RT_FLAG_UNCERTAIN | flagTracedInDouble;

// Sets report.method and report.tally from the pixels' final flags, in the rows `rows` keeps
// (not its margins): supersampling may trace a pixel more than once (adaptive sampling's
// refine pass), and only its last value counts. renderNotes() words the tally.
void tallyPixels(Method method, const std::vector<std::uint8_t>& flags, int width, const Rows& rows,
                 RenderReport& report);

// The notes of a tally: float's share and double's under auto, the pixels cut at the cap.
std::vector<std::string> countNotes(Method method, const PixelTally& tally);

}  // namespace rt
