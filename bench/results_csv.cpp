#include "results_csv.h"

#include "bench_commit.h"
#include "peers.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <functional>
#include <thread>

namespace rt::bench {

namespace {

struct Row {
    const RunInfo& run;
    const Plan& plan;
    const Measurement& m;
    const Scene& scene() const { return plan.scenes[m.what.scene].scene; }
    bool ownArithmetic() const { return peerNamed(m.what.peer).ownArithmetic; }
};

std::string number(double value) {
    if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
    char text[32];
    std::snprintf(text, sizeof text, "%.6g", value);
    return text;
}

std::string integer(std::uint64_t value) { return std::to_string(value); }

// RFC 4180: a field with a comma, a quote or a line break goes in quotes, its quotes doubled.
std::string field(const std::string& text) {
    if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
    std::string quoted = "\"";
    for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
    return quoted + "\"";
}

template <class Get>
std::string ifError(const std::optional<ImageError>& error, Get get) {
    return error ? get(*error) : std::string();
}

struct Column {
    const char* name;
    std::function<std::string(const Row&)> value;
};

const std::vector<Column>& columns() {
    static const std::vector<Column> table{
        {"plan", [](const Row& r) { return r.run.plan; }},
        {"date", [](const Row& r) { return r.run.date; }},
        {"commit", [](const Row& r) { return r.run.commit; }},
        {"host_cpu", [](const Row& r) { return r.run.hostCpu; }},
        {"host_threads", [](const Row& r) { return integer(r.run.hostThreads); }},
        {"load_average", [](const Row& r) { return number(r.m.loadAverage); }},
        {"group", [](const Row& r) { return r.m.what.group; }},
        {"scene", [](const Row& r) { return r.plan.scenes[r.m.what.scene].name; }},
        {"width", [](const Row& r) { return integer(std::uint64_t(r.scene().width)); }},
        {"height", [](const Row& r) { return integer(std::uint64_t(r.scene().height)); }},
        {"spheres", [](const Row& r) { return integer(r.scene().spheres.size()); }},
        {"lights", [](const Row& r) { return integer(r.scene().lights.size()); }},
        {"peer", [](const Row& r) { return r.m.what.peer; }},
        {"device", [](const Row& r) { return r.m.device; }},
        {"driver", [](const Row& r) { return r.m.driver; }},
        {"threads", [](const Row& r) { return r.m.threads ? integer(r.m.threads) : std::string(); }},
        {"method", [](const Row& r) { return r.ownArithmetic() ? std::string("own") : std::string(methodInfo(r.m.what.method).name); }},
        {"accel", [](const Row& r) { return r.ownArithmetic() ? std::string("own") : std::string(accelName(r.m.what.accel)); }},
        {"reference_method", [](const Row&) { return std::string(methodInfo(referenceMethod()).name); }},
        {"spp", [](const Row& r) { return samplingName(r.m.what.sampling); }},
        {"threshold", [](const Row& r) {
             return r.m.what.sampling.adaptive ? number(r.m.what.sampling.threshold) : std::string();
         }},
        {"runs", [](const Row& r) { return integer(std::uint64_t(r.m.runs)); }},
        {"median_ms", [](const Row& r) { return number(r.m.medianMs); }},
        {"min_ms", [](const Row& r) { return number(r.m.minMs); }},
        {"max_ms", [](const Row& r) { return number(r.m.maxMs); }},
        {"wall_median_ms", [](const Row& r) { return number(r.m.wallMedianMs); }},
        {"build_ms", [](const Row& r) { return r.m.buildMedianMs ? number(r.m.buildMedianMs) : std::string(); }},
        {"setup_ms", [](const Row& r) { return number(r.m.setupMs); }},
        {"pipeline_ms", [](const Row& r) { return number(r.m.pipelineMs); }},
        {"first_dispatch_ms", [](const Row& r) { return number(r.m.firstDispatchMs); }},
        {"primary_rays", [](const Row& r) { return integer(r.m.primaryRays); }},
        {"rays_per_pixel", [](const Row& r) {
             return number(double(r.m.primaryRays) / (double(r.scene().width) * r.scene().height));
         }},
        {"refined_pixels", [](const Row& r) { return integer(r.m.refinedPixels); }},
        {"retraced_pixels", [](const Row& r) {
             return r.ownArithmetic() ? std::string() : integer(r.m.retracedPixels);
         }},
        {"sphere_tests", [](const Row& r) { return r.m.sphereTests ? integer(r.m.sphereTests) : std::string(); }},
        {"rays_traced", [](const Row& r) { return r.m.raysTraced ? integer(r.m.raysTraced) : std::string(); }},
        {"versus_peer", [](const Row& r) { return r.m.what.versus; }},
        {"versus_method", [](const Row& r) {
             if (r.m.what.versus.empty()) return std::string();
             return peerNamed(r.m.what.versus).ownArithmetic ? std::string("own")
                                                              : std::string(methodInfo(r.m.what.versusMethod).name);
         }},
        {"versus_ratio", [](const Row& r) { return r.m.what.versus.empty() ? std::string() : number(r.m.versusRatio); }},
        {"fma_per_s", [](const Row& r) { return number(r.run.fmaPerSecond); }},
        {"reference_spp", [](const Row& r) {
             return r.m.sampling ? integer(std::uint64_t(r.plan.referenceGrid * r.plan.referenceGrid))
                                 : std::string();
         }},
        {"num_bad_fraction", [](const Row& r) {
             return ifError(r.m.numerical, [](const ImageError& e) { return number(e.badFraction); });
         }},
        {"num_max_step", [](const Row& r) {
             return ifError(r.m.numerical, [](const ImageError& e) { return integer(std::uint64_t(e.maxStep)); });
         }},
        {"num_psnr_db", [](const Row& r) {
             return ifError(r.m.numerical, [](const ImageError& e) { return number(e.psnr); });
         }},
        {"bad_fraction", [](const Row& r) {
             return ifError(r.m.sampling, [](const ImageError& e) { return number(e.badFraction); });
         }},
        {"max_step", [](const Row& r) {
             return ifError(r.m.sampling, [](const ImageError& e) { return integer(std::uint64_t(e.maxStep)); });
         }},
        {"psnr_db", [](const Row& r) {
             return ifError(r.m.sampling, [](const ImageError& e) { return number(e.psnr); });
         }},
    };
    return table;
}

std::string cpuModel() {
    std::ifstream info("/proc/cpuinfo");
    for (std::string line; std::getline(info, line);)
        if (line.starts_with("model name")) {
            const auto colon = line.find(':');
            if (colon != std::string::npos) return line.substr(line.find_first_not_of(' ', colon + 1));
        }
    return "unknown CPU";
}

std::string utcNow() {
    const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
    std::tm utc{};
    gmtime_r(&now, &utc);
    char text[32];
    std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
    return text;
}

}  // namespace

RunInfo describeRun(const std::string& plan, double fmaPerSecond) {
    return {.plan = plan,
            .date = utcNow(),
            .commit = benchCommit,
            .hostCpu = cpuModel(),
            .hostThreads = std::max(1u, std::thread::hardware_concurrency()),
            .fmaPerSecond = fmaPerSecond};
}

std::string csvHeader() {
    std::string line;
    for (const Column& c : columns()) line += (line.empty() ? "" : ",") + std::string(c.name);
    return line + "\n";
}

std::string csvRow(const RunInfo& run, const Plan& plan, const Measurement& m) {
    const Row row{run, plan, m};
    std::string line;
    bool first = true;
    for (const Column& c : columns()) {
        if (!first) line += ",";
        line += field(c.value(row));
        first = false;
    }
    return line + "\n";
}

}  // namespace rt::bench
