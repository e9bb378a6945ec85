// bench/plot.py, run by Debian's python3 as the README says, on a small results.csv that
// raytrace-bench wrote (tests/data/bench_results.csv, from `raytrace-bench --quick`).
#include "support.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace rt {
namespace {

const std::string python = "/usr/bin/python3";
const std::string plot = (test::sourceDirectory() / "bench/plot.py").string();
const std::string results = (test::sourceDirectory() / "tests/data/bench_results.csv").string();

TEST(Plot, DrawsTheThreeChartsAsPngAndSvgAndWritesTheTables) {
    const test::TemporaryDirectory directory;
    const auto result = test::runProgram(python, {plot, results, "--out", directory.path().string()});
    ASSERT_EQ(result.exitCode, 0) << result.err;
    for (const char* chart : {"speed_accuracy", "scaling", "peer_ratio"})
        for (const char* extension : {".png", ".svg"}) {
            const auto path = directory / (std::string(chart) + extension);
            ASSERT_TRUE(std::filesystem::exists(path)) << path;
            EXPECT_GT(std::filesystem::file_size(path), 10000u) << path;
        }
    EXPECT_TRUE(test::readText(directory / "speed_accuracy.png").starts_with("\x89PNG"));
    const std::string tables = test::readText(directory / "tables.md");
    for (const char* heading : {"### Speed against accuracy", "### Adaptive sampling's threshold",
                                "### Time against sphere count", "### One-off costs"})
        EXPECT_NE(tables.find(heading), std::string::npos) << heading;
}

TEST(Plot, PutsTheTablesBetweenTheMarkersOfAMarkdownFile) {
    const test::TemporaryDirectory directory;
    const auto page = directory / "page.md";
    test::writeText(page, "# Title\n<!-- tables:begin -->\nstale tables\n<!-- tables:end -->\nprose\n");
    const auto result = test::runProgram(
        python, {plot, results, "--out", directory.path().string(), "--markdown", page.string()});
    ASSERT_EQ(result.exitCode, 0) << result.err;
    const std::string text = test::readText(page);
    EXPECT_TRUE(text.starts_with("# Title\n<!-- tables:begin -->\n")) << text;
    EXPECT_EQ(text.find("stale tables"), std::string::npos);
    EXPECT_NE(text.find("| scene | peer |"), std::string::npos);
    EXPECT_TRUE(text.ends_with("<!-- tables:end -->\nprose\n"));
    EXPECT_FALSE(std::filesystem::exists(directory / "tables.md"));  // they went into the page
}

// Two runs on two drivers (raytrace-bench --driver): the gpu peer once for each driver, side by
// side; the peers that ran alike in both (cpu, tutorial, embree) once, from the first file.
TEST(Plot, ChartsTwoDriversSideBySide) {
    const test::TemporaryDirectory directory;
    const std::string csv = test::readText(results);
    const std::string from = "llvmpipe Mesa 22.3.6 (LLVM 15.0.6)";
    std::string other = csv;
    std::size_t gpuRows = 0;
    for (std::size_t at = other.find(from); at != std::string::npos; at = other.find(from, at), ++gpuRows)
        other.replace(at, from.size(), "llvmpipe Mesa 25.0.7-2~bpo12+1 (LLVM 15.0.6)");
    ASSERT_GT(gpuRows, 0u);
    test::writeText(directory / "mesa25.csv", other);
    const auto result = test::runProgram(
        python, {plot, results, (directory / "mesa25.csv").string(), "--out", directory.path().string()});
    ASSERT_EQ(result.exitCode, 0) << result.err;
    const std::string tables = test::readText(directory / "tables.md");
    const auto count = [&](const std::string& text) {
        std::size_t n = 0;
        for (std::size_t at = tables.find(text); at != std::string::npos; at = tables.find(text, at + 1)) ++n;
        return n;
    };
    EXPECT_GT(count("| gpu (Mesa 22.3.6) |"), 0u) << tables;
    EXPECT_EQ(count("| gpu (Mesa 22.3.6) |"), count("| gpu (Mesa 25.0.7) |"));
    EXPECT_EQ(count("| gpu |"), 0u) << "with two drivers no gpu row is left unnamed";
    const test::TemporaryDirectory single;
    ASSERT_EQ(test::runProgram(python, {plot, results, "--out", single.path().string()}).exitCode, 0);
    const std::string one = test::readText(single / "tables.md");
    std::size_t cpuRows = 0;
    for (std::size_t at = one.find("| cpu |"); at != std::string::npos; at = one.find("| cpu |", at + 1)) ++cpuRows;
    EXPECT_EQ(count("| cpu |"), cpuRows) << "the cpu rows of the second file are the first's again";
}

TEST(Plot, NamesTheFileAndLineOfBadInput) {
    const test::TemporaryDirectory directory;
    const std::string csv = test::readText(results);
    const std::string header = csv.substr(0, csv.find('\n'));
    const std::string firstRow = csv.substr(header.size() + 1, csv.find('\n', header.size() + 1) - header.size() - 1);
    const std::vector<std::string> names = test::splitCsvLine(header);
    std::vector<std::string> fields = test::splitCsvLine(firstRow);
    ASSERT_EQ(fields.size(), names.size());
    fields[std::size_t(std::find(names.begin(), names.end(), "median_ms") - names.begin())] = "fast";
    test::writeText(directory / "missing.csv", "plan,date\nsmoke,today\n");
    test::writeText(directory / "word.csv", header + "\n" + firstRow + "\n" + test::joinCsvLine(fields) + "\n");
    const auto missing = test::runProgram(python, {plot, (directory / "missing.csv").string(), "--out",
                                                   directory.path().string()});
    EXPECT_EQ(missing.exitCode, 2);
    EXPECT_NE(missing.err.find("missing.csv:1: missing column(s)"), std::string::npos) << missing.err;
    const auto word = test::runProgram(python, {plot, (directory / "word.csv").string(), "--out",
                                                directory.path().string()});
    EXPECT_EQ(word.exitCode, 2);
    EXPECT_NE(word.err.find("word.csv:3: median_ms 'fast' is not a number"), std::string::npos) << word.err;
}

}  // namespace
}  // namespace rt
