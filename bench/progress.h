// The full benchmark runs for many minutes: a progress bar on stderr with the time left,
// estimated from the plan and corrected by how the estimates have held up so far. Without a
// terminal it prints one line a case instead.
#pragma once

#include <cstddef>
#include <iosfwd>
#include <string>

#include "render/progress_bar.h"

namespace rt::bench {

class Progress {
public:
    Progress(std::size_t cases, double estimatedSeconds, std::ostream& out, bool terminal);
    void begin(const std::string& label, double estimatedSeconds);
    void end(double actualSeconds);
    void finish();

private:
    void draw();

    std::ostream& out_;
    bool terminal_;
    std::size_t cases_, done_ = 0;
    double estimateLeft_, estimateDone_ = 0, actualDone_ = 0, current_ = 0;
    std::string label_;
};

using rt::minutesAndSeconds;  // host/render/progress_bar.h

}  // namespace rt::bench
