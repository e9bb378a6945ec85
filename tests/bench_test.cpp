// raytrace-bench (bench/) end to end: the real program on lavapipe, a CSV that bench/plot.py
// can read, with plausible numbers and the errors the references must have.
#include "support.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <sstream>

namespace rt {
namespace {

using Table = std::vector<std::map<std::string, std::string>>;

Table readCsv(const std::string& text, std::vector<std::string>& header) {
    std::istringstream in(text);
    std::string line;
    std::getline(in, line);
    header = test::splitCsvLine(line);
    Table rows;
    while (std::getline(in, line)) {
        const std::vector<std::string> fields = test::splitCsvLine(line);
        EXPECT_EQ(fields.size(), header.size()) << line;
        std::map<std::string, std::string> row;
        for (std::size_t i = 0; i < header.size() && i < fields.size(); ++i) row[header[i]] = fields[i];
        rows.push_back(row);
    }
    return rows;
}

double number(const std::map<std::string, std::string>& row, const std::string& column) {
    return std::stod(row.at(column));  // "inf" reads as infinity
}

class Bench : public testing::Test {
protected:
    static void SetUpTestSuite() {
        directory_ = new test::TemporaryDirectory;
        result_ = new test::ProcessResult(test::runProgram(
            RT_BENCH_EXE, {"--plan", "smoke", "--out", directory_->path().string(), "--validate"}));
    }
    static void TearDownTestSuite() {
        delete result_;
        delete directory_;
    }
    static test::TemporaryDirectory* directory_;
    static test::ProcessResult* result_;
};

test::TemporaryDirectory* Bench::directory_ = nullptr;
test::ProcessResult* Bench::result_ = nullptr;

TEST_F(Bench, WritesAWellFormedCsvWithEveryColumn) {
    ASSERT_EQ(result_->exitCode, 0) << result_->err;
    std::vector<std::string> header;
    const Table rows = readCsv(test::readText(*directory_ / "results.csv"), header);
    for (const char* column :
         {"plan", "date", "commit", "host_cpu", "host_threads", "load_average", "group", "scene", "width", "height",
          "spheres", "lights", "peer", "device", "driver", "threads", "method", "accel", "reference_method",
          "spp", "threshold", "runs", "median_ms", "min_ms", "max_ms", "wall_median_ms", "setup_ms",
          "pipeline_ms", "first_dispatch_ms", "primary_rays", "rays_per_pixel", "refined_pixels",
          "sphere_tests", "fma_per_s",
          "reference_spp", "num_bad_fraction", "num_max_step", "num_psnr_db", "bad_fraction",
          "max_step", "psnr_db"})
        EXPECT_NE(std::find(header.begin(), header.end(), column), header.end()) << column;
    std::set<std::string> groups, peers;
    for (const auto& row : rows) {
        groups.insert(row.at("group"));
        peers.insert(row.at("peer"));
        EXPECT_EQ(row.at("plan"), "smoke");
        EXPECT_GT(number(row, "fma_per_s"), 1e8) << "any core does more than this";
        const bool own = row.at("peer") == "tutorial" || row.at("peer") == "embree";
        EXPECT_EQ(row.at("method") == "own", own) << row.at("peer");
        EXPECT_EQ(row.at("accel") == "own", own) << row.at("peer");
        if (row.at("peer") == "tutorial") {
            // Every primary ray tests every sphere; shadow rays and bounces add more.
            EXPECT_GT(number(row, "sphere_tests"),
                      number(row, "width") * number(row, "height") * number(row, "spheres"));
        } else {
            EXPECT_EQ(row.at("sphere_tests"), "") << row.at("peer") << " does not count them";
        }
        EXPECT_FALSE(row.at("commit").empty());
        EXPECT_FALSE(row.at("device").empty());
        EXPECT_FALSE(row.at("driver").empty());
        EXPECT_GT(number(row, "threads"), 0) << "cpu and lavapipe both know their threads";
        EXPECT_EQ(number(row, "runs"), 2);
        EXPECT_GT(number(row, "median_ms"), 0);
        EXPECT_LE(number(row, "min_ms"), number(row, "median_ms"));
        EXPECT_LE(number(row, "median_ms"), number(row, "max_ms"));
        EXPECT_GE(number(row, "wall_median_ms"), number(row, "median_ms") * 0.99);
        const double pixels = number(row, "width") * number(row, "height");
        EXPECT_GE(number(row, "primary_rays"), pixels);
        // The CSV prints 6 significant digits.
        EXPECT_NEAR(number(row, "rays_per_pixel"), number(row, "primary_rays") / pixels,
                    1e-5 * number(row, "rays_per_pixel"));
        // auto traces the pixels float is unsure of again in double: more rays than samples.
        if (row.at("spp") != "adaptive" && row.at("method") != "auto") {
            EXPECT_EQ(number(row, "primary_rays"), pixels * std::stod(row.at("spp")));
        }
    }
    EXPECT_EQ(groups, (std::set<std::string>{"reference", "accuracy", "threshold", "spheres", "pixels"}));
    for (const char* peer : {"gpu", "cpu", "tutorial"}) EXPECT_TRUE(peers.contains(peer)) << peer;
}

TEST_F(Bench, TheReferenceHasNoErrorAgainstItselfAndTheScalingCasesNone) {
    ASSERT_EQ(result_->exitCode, 0) << result_->err;
    std::vector<std::string> header;
    const Table rows = readCsv(test::readText(*directory_ / "results.csv"), header);
    int references = 0;
    for (const auto& row : rows) {
        const std::string group = row.at("group");
        if (group == "spheres" || group == "pixels") {
            EXPECT_EQ(row.at("bad_fraction"), "");
            EXPECT_EQ(row.at("num_psnr_db"), "");
            continue;
        }
        const bool referenceMethodOnCpu = row.at("peer") == "cpu" && row.at("method") == row.at("reference_method");
        if (referenceMethodOnCpu) {
            EXPECT_EQ(number(row, "num_bad_fraction"), 0);
            EXPECT_EQ(number(row, "num_max_step"), 0);
            EXPECT_TRUE(std::isinf(number(row, "num_psnr_db")));
        }
        if (group == "reference") {
            ++references;
            EXPECT_EQ(row.at("spp"), row.at("reference_spp"));
            EXPECT_EQ(number(row, "bad_fraction"), 0);
            EXPECT_EQ(number(row, "max_step"), 0);
            EXPECT_EQ(row.at("psnr_db"), "inf");
        } else {
            // One ray a pixel is not the converged image: the sampling error is there to see.
            if (row.at("spp") == "1") {
                EXPECT_GT(number(row, "bad_fraction"), 0) << row.at("peer");
            }
            EXPECT_LT(number(row, "psnr_db"), 1e9);
        }
    }
    EXPECT_EQ(references, 1);
    // The tutorial peer is the seed method's algorithm: its image is the seed image, so it is as
    // far from the reference as seed at one sample.
    int tutorials = 0;
    for (const auto& tutorial : rows) {
        if (tutorial.at("peer") != "tutorial" || tutorial.at("group") != "accuracy") continue;
        for (const auto& seed : rows)
            if (seed.at("peer") == "cpu" && seed.at("method") == "seed" && seed.at("spp") == "1" &&
                seed.at("group") == "accuracy" && seed.at("scene") == tutorial.at("scene")) {
                ++tutorials;
                for (const char* column : {"num_bad_fraction", "num_max_step", "num_psnr_db"})
                    EXPECT_EQ(tutorial.at(column), seed.at(column)) << column;
            }
    }
    EXPECT_GT(tutorials, 0);
    // GPU and CPU are byte-identical on lavapipe: the same errors, case by case.
    if (!test::onHostCpu()) return;
    int compared = 0;
    for (const auto& gpu : rows) {
        if (gpu.at("peer") != "gpu" || gpu.at("group") != "accuracy") continue;
        for (const auto& cpu : rows)
            if (cpu.at("peer") == "cpu" && cpu.at("group") == "accuracy" &&
                cpu.at("scene") == gpu.at("scene") && cpu.at("method") == gpu.at("method") &&
                cpu.at("spp") == gpu.at("spp")) {
                ++compared;
                for (const char* column : {"num_bad_fraction", "num_max_step", "bad_fraction", "max_step", "psnr_db"})
                    EXPECT_EQ(gpu.at(column), cpu.at(column)) << column << " " << gpu.at("method");
            }
    }
    EXPECT_GT(compared, 0);
}

TEST(BenchInput, RefusesAnUnknownPeerOrPlanAndWritesNothing) {
    const test::TemporaryDirectory directory;
    const auto peer = test::runProgram(RT_BENCH_EXE, {"--plan", "smoke", "--peers", "fpga", "--out",
                                                      directory.path().string()});
    EXPECT_EQ(peer.exitCode, 2);
    EXPECT_NE(peer.err.find("unknown peer 'fpga'"), std::string::npos) << peer.err;
    const auto plan = test::runProgram(RT_BENCH_EXE, {"--plan", "huge", "--out", directory.path().string()});
    EXPECT_EQ(plan.exitCode, 2);
    EXPECT_NE(plan.err.find("unknown plan 'huge'"), std::string::npos) << plan.err;
    EXPECT_FALSE(std::filesystem::exists(directory / "results.csv"));
}

}  // namespace
}  // namespace rt
