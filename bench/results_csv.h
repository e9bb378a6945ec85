// raytrace-bench's results.csv: one row per measurement, every column named in one table
// (results_csv.cpp), so that adding a column is one line.
#pragma once

#include "measurement.h"
#include "plan.h"

#include <string>

namespace rt::bench {

// What is the same for every row of a run.
struct RunInfo {
    std::string plan, date, commit, hostCpu;
    unsigned hostThreads = 0;
    double fmaPerSecond = 0;  // the machine's ceiling (bench/fma_ceiling.h), all threads
};

RunInfo describeRun(const std::string& plan, double fmaPerSecond);

std::string csvHeader();
std::string csvRow(const RunInfo& run, const Plan& plan, const Measurement& m);

}  // namespace rt::bench
