#include "method_report.h"

#include <cstdio>
#include <string>

namespace rt {

namespace {

std::string share(std::size_t part, std::size_t whole) {
    char text[64];
    std::snprintf(text, sizeof text, "%zu pixels (%.3g %%)", part,
                  whole ? 100.0 * double(part) / double(whole) : 0.0);
    return text;
}

}  // namespace

void countPixels(const std::vector<std::uint8_t>& flags, PixelCounts& counts) {
    for (const std::uint8_t f : flags) {
        if (f & flagTracedInDouble)
            counts.addRetraced(f);
        else
            counts.add(f);
    }
}

void describeCounts(Method method, const PixelCounts& counts, const Image& image,
                    RenderReport& report) {
    const std::size_t pixels = image.pixels.size();
    if (method == Method::robust && counts.uncertain)
        report.notes.push_back("robust: float may be off by more than a step at " +
                               share(counts.uncertain, pixels) + "; --method auto traces them in double");
    if (method == Method::automatic)
        report.notes.push_back("auto: float for " + share(pixels - counts.traced64, pixels) +
                               ", double for " + share(counts.traced64, pixels) +
                               " where float could be off by more than a step");
    if (counts.capped)
        report.notes.push_back("reflections still mattered after " +
                               std::to_string(RT_MAX_BOUNCES) + " bounces at " +
                               share(counts.capped, pixels) + ": those pixels are cut there");
}

}  // namespace rt
