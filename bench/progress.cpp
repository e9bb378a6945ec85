#include "progress.h"

#include <cmath>
#include <cstdio>
#include <ostream>

namespace rt::bench {

std::string minutesAndSeconds(double seconds) {
    const long whole = std::lround(std::max(0.0, seconds));
    char text[32];
    std::snprintf(text, sizeof text, "%ld:%02ld", whole / 60, whole % 60);
    return text;
}

Progress::Progress(std::size_t cases, double estimatedSeconds, std::ostream& out, bool terminal)
    : out_(out), terminal_(terminal), cases_(cases), estimateLeft_(estimatedSeconds) {}

void Progress::begin(const std::string& label, double estimatedSeconds) {
    label_ = label;
    current_ = estimatedSeconds;
    draw();
}

void Progress::end(double actualSeconds) {
    ++done_;
    estimateLeft_ -= current_;
    estimateDone_ += current_;
    actualDone_ += actualSeconds;
}

void Progress::finish() {
    if (terminal_) out_ << "\r\033[K";
    out_ << "done: " << done_ << " cases in " << minutesAndSeconds(actualDone_) << "\n" << std::flush;
}

void Progress::draw() {
    // Once some cases are done, the estimates are scaled by how far off they were.
    const double scale = estimateDone_ > 1 ? actualDone_ / estimateDone_ : 1;
    const double left = estimateLeft_ * scale;
    const double fraction = actualDone_ + left > 0 ? actualDone_ / (actualDone_ + left) : 0;
    char counts[32];
    std::snprintf(counts, sizeof counts, "%3d%%  %zu/%zu", int(100 * fraction), done_ + 1, cases_);
    const std::string times = minutesAndSeconds(actualDone_) + " elapsed, ~" + minutesAndSeconds(left) + " left";
    if (!terminal_) {
        out_ << "[" << counts << "] " << label_ << "  (" << times << ")\n" << std::flush;
        return;
    }
    constexpr int width = 30;
    const int filled = int(fraction * width);
    out_ << "\r\033[K[" << std::string(std::size_t(filled), '#') << std::string(std::size_t(width - filled), '.')
         << "] " << counts << "  " << times << "  " << label_ << std::flush;
}

}  // namespace rt::bench
