// What raytrace-bench prints when it is done: the medians side by side, with each peer's
// time as a ratio of the reference peer's on the same case, and the errors.
#pragma once

#include "measurement.h"
#include "plan.h"

#include <iosfwd>
#include <vector>

namespace rt::bench {

void printSummary(const Plan& plan, const std::vector<Measurement>& measurements, std::ostream& out);

}  // namespace rt::bench
