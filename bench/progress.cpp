#include "progress.h"

#include "render/progress_bar.h"

#include <cstdio>
#include <ostream>

namespace rt::bench {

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
    if (terminal_) out_ << clearLine;
    out_ << "done: " << done_ << " cases in " << minutesAndSeconds(actualDone_) << "\n" << std::flush;
}

void Progress::draw() {
    // Once some cases are done, the estimates are scaled by how far off they were.
    const double scale = estimateDone_ > 1 ? actualDone_ / estimateDone_ : 1;
    const double left = estimateLeft_ * scale;
    const double fraction = actualDone_ + left > 0 ? actualDone_ / (actualDone_ + left) : 0;
    char counts[32];
    std::snprintf(counts, sizeof counts, "%zu/%zu", done_ + 1, cases_);
    const std::string times = minutesAndSeconds(actualDone_) + " elapsed, ~" + minutesAndSeconds(left) + " left";
    if (!terminal_) {
        char percent[8];
        std::snprintf(percent, sizeof percent, "%3d%%", int(100 * fraction));
        out_ << "[" << percent << "  " << counts << "] " << label_ << "  (" << times << ")\n" << std::flush;
        return;
    }
    out_ << clearLine << progressBar(fraction) << "  " << counts << "  " << times << "  " << label_ << std::flush;
}

}  // namespace rt::bench
