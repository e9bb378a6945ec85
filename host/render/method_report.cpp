#include "render/method_report.h"

#include <cstdio>
#include <string>

namespace rt {

namespace {

std::string share(std::uint64_t part, std::uint64_t whole) {
    char text[64];
    std::snprintf(text, sizeof text, "%llu pixels (%.3g %%)", static_cast<unsigned long long>(part),
                  whole ? 100.0 * double(part) / double(whole) : 0.0);
    return text;
}

// "float" or "double": what a variant computes in, as --stats words it.
std::string arithmeticOf(Variant v) {
    return visitVariant(v, [](auto row) { return needsFloat64<decltype(row)> ? "double" : "float"; });
}

}  // namespace

void tallyPixels(Method method, const std::vector<std::uint8_t>& flags, int width, const Rows& rows,
                 RenderReport& report) {
    const auto begin = flags.begin() + std::ptrdiff_t(rows.marginBelow) * width;
    const auto end = flags.end() - std::ptrdiff_t(rows.marginAbove) * width;
    PixelTally tally{.pixels = std::uint64_t(end - begin)};
    for (auto f = begin; f < end; ++f) {
        // A pixel float flagged and traced again in double: the double trace's cap flag counts.
        const bool retraced = *f & flagTracedInDouble;
        tally.uncertain += retraced || (*f & RT_FLAG_UNCERTAIN);
        tally.traced64 += retraced;
        tally.capped += (*f & RT_FLAG_BOUNCE_CAP) != 0;
    }
    report.method = method;
    report.tally = tally;
}

std::vector<std::string> countNotes(Method method, const PixelTally& t) {
    std::vector<std::string> notes;
    const MethodInfo& info = methodInfo(method);
    // Double is the reference: its own bounds reaching a step send nothing anywhere finer.
    if (!info.plan.whereUncertain && t.uncertain)
        notes.push_back(std::string(info.name) +
                        (arithmeticOf(info.plan.trace) == "double"
                             ? ": its own error bounds reach a step at " +
                                   share(t.uncertain, t.pixels) + " (nothing finer traces them)"
                             : ": float may be off by more than a step at " +
                                   share(t.uncertain, t.pixels) +
                                   "; --method auto traces them in double"));
    if (info.plan.whereUncertain)
        notes.push_back(std::string(info.name) + ": " + arithmeticOf(info.plan.trace) +
                        " for " + share(t.pixels - t.traced64, t.pixels) + ", " +
                        arithmeticOf(*info.plan.whereUncertain) + " for " +
                        share(t.traced64, t.pixels) + " where float could be off by more than a step");
    if (t.capped)
        notes.push_back("reflections still mattered after " + std::to_string(RT_MAX_BOUNCES) +
                        " bounces at " + share(t.capped, t.pixels) + ": those pixels are cut there");
    return notes;
}

std::vector<std::string> renderNotes(const RenderReport& report) {
    std::vector<std::string> notes = report.notes;
    for (const auto& [why, pixels] : report.pixelsOnCpu)
        notes.push_back(why + ": " + std::to_string(pixels) + " pixels traced on the CPU");
    if (report.backgroundWorkgroups > 0)
        notes.push_back("device: " + std::to_string(report.backgroundWorkgroups) + " of " +
                        std::to_string(report.tileWorkgroups) +
                        " workgroups of 8 x 8 pixels left out as background (no sphere within "
                        "reach of their primary rays)");
    for (std::string& note : countNotes(report.method, report.tally)) notes.push_back(std::move(note));
    return notes;
}

}  // namespace rt
