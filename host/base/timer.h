// Wall-clock milliseconds since construction, for the --stats phases.
#pragma once

#include <chrono>

namespace rt {

class Timer {
public:
    double milliseconds() const {
        return std::chrono::duration<double, std::milli>(Clock::now() - start_).count();
    }

private:
    using Clock = std::chrono::steady_clock;
    Clock::time_point start_ = Clock::now();
};

}  // namespace rt
