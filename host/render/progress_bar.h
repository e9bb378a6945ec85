// A progress bar's text, shared by raytrace (a long render) and raytrace-bench (a long run):
// "[##########....................]  33%".
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace rt {

inline std::string progressBar(double fraction, int width = 30) {
    fraction = std::clamp(fraction, 0.0, 1.0);
    const int filled = int(fraction * width);
    char percent[8];
    std::snprintf(percent, sizeof percent, "%3d%%", int(100 * fraction));
    return "[" + std::string(std::size_t(filled), '#') + std::string(std::size_t(width - filled), '.') +
           "] " + percent;
}

inline std::string minutesAndSeconds(double seconds) {  // "12:05"
    const long whole = std::lround(std::max(0.0, seconds));
    char text[32];
    std::snprintf(text, sizeof text, "%ld:%02ld", whole / 60, whole % 60);
    return text;
}

// Clears the terminal line a bar was drawn on.
inline constexpr const char* clearLine = "\r\033[K";

}  // namespace rt
