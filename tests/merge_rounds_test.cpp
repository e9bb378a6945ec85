// bench/merge_rounds.py, run by Debian's python3, on rounds made from tests/data/bench_targets.csv
// (a `raytrace-bench --plan targets-smoke` run) with their times scaled: each case must keep the
// whole row of its median round, in the first round's order, and rounds that are not one plan
// from one build on one driver must be refused with the file named and nothing written.
#include "support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <sstream>

namespace rt {
namespace {

const std::string python = "/usr/bin/python3";
const std::string merge = (test::sourceDirectory() / "bench/merge_rounds.py").string();
const std::string targets = (test::sourceDirectory() / "tests/data/bench_targets.csv").string();

using Rows = std::vector<std::vector<std::string>>;

struct Csv {
    std::vector<std::string> header;
    Rows rows;

    std::size_t column(const std::string& name) const {
        return std::size_t(std::find(header.begin(), header.end(), name) - header.begin());
    }
    std::string text() const {
        std::string out = test::joinCsvLine(header) + "\n";
        for (const auto& row : rows) out += test::joinCsvLine(row) + "\n";
        return out;
    }
};

Csv parse(const std::string& text) {
    std::istringstream in(text);
    std::string line;
    Csv csv;
    std::getline(in, line);
    csv.header = test::splitCsvLine(line);
    while (std::getline(in, line)) csv.rows.push_back(test::splitCsvLine(line));
    return csv;
}

// The measured run with every time of row i scaled by factor(i).
Csv scaled(const Csv& run, const std::function<double(std::size_t)>& factor) {
    Csv out = run;
    for (std::size_t i = 0; i < out.rows.size(); ++i)
        for (const char* time : {"median_ms", "min_ms", "max_ms"}) {
            std::string& cell = out.rows[i][out.column(time)];
            cell = std::to_string(std::stod(cell) * factor(i));
        }
    return out;
}

class MergeRounds : public ::testing::Test {
protected:
    const Csv run = parse(test::readText(targets));
    const test::TemporaryDirectory directory;

    std::string write(const std::string& name, const Csv& csv) const {
        test::writeText(directory / name, csv.text());
        return (directory / name).string();
    }
    test::ProcessResult mergeInto(const std::string& out, const std::vector<std::string>& rounds) const {
        std::vector<std::string> arguments{merge, out};
        arguments.insert(arguments.end(), rounds.begin(), rounds.end());
        return test::runProgram(python, arguments);
    }
};

TEST_F(MergeRounds, EachCaseKeepsTheWholeRowOfItsMedianRoundInTheFirstRoundsOrder) {
    ASSERT_GT(run.rows.size(), 10u);
    // Round 2 is three times slower but for row 3, which a slow spell hit in round 3 instead;
    // row 5 ran in round 1 only (skipped by --max-case-minutes in the others).
    const Csv one = scaled(run, [](std::size_t) { return 1.0; });
    const Csv two = scaled(run, [](std::size_t i) { return i == 3 ? 0.5 : 3.0; });
    Csv three = scaled(run, [](std::size_t i) { return i == 3 ? 9.0 : 2.0; });
    Csv withoutFive = two;
    withoutFive.rows.erase(withoutFive.rows.begin() + 5);
    three.rows.erase(three.rows.begin() + 5);
    const std::string out = (directory / "results.csv").string();
    const auto result = mergeInto(out, {write("1.csv", one), write("2.csv", withoutFive), write("3.csv", three)});
    ASSERT_EQ(result.exitCode, 0) << result.err;
    const Csv merged = parse(test::readText(out));
    ASSERT_EQ(merged.header, run.header);
    ASSERT_EQ(merged.rows.size(), run.rows.size());
    for (std::size_t i = 0; i < run.rows.size(); ++i) {
        // Medians: 1, 3, 2 -> round 3's row; row 3: 1, 0.5, 9 -> round 1's; row 5: round 1's.
        const std::vector<std::string>& expected = i == 3 || i == 5 ? one.rows[i] : three.rows[i < 5 ? i : i - 1];
        EXPECT_EQ(merged.rows[i], expected) << "row " << i;
    }
}

TEST_F(MergeRounds, RefusesRoundsOfAnotherBuildAndWritesNothing) {
    Csv other = run;
    for (auto& row : other.rows) row[other.column("commit")] = "0123456789ab";
    const std::string out = (directory / "results.csv").string();
    const std::string second = write("2.csv", other);
    const auto result = mergeInto(out, {write("1.csv", run), second});
    EXPECT_EQ(result.exitCode, 2);
    EXPECT_NE(result.err.find(second), std::string::npos) << result.err;
    EXPECT_NE(result.err.find("0123456789ab"), std::string::npos) << result.err;
    EXPECT_FALSE(std::filesystem::exists(out));
}

TEST_F(MergeRounds, RefusesRoundsOfAnotherDriver) {
    Csv other = run;
    for (auto& row : other.rows)
        if (row[other.column("peer")] == "gpu") row[other.column("driver")] = "llvmpipe Mesa 25.0.7";
    const std::string second = write("2.csv", other);
    const auto result = mergeInto((directory / "results.csv").string(), {write("1.csv", run), second});
    EXPECT_EQ(result.exitCode, 2);
    EXPECT_NE(result.err.find(second + ": driver llvmpipe Mesa 25.0.7"), std::string::npos) << result.err;
}

TEST_F(MergeRounds, NamesTheFileAndLineOfATimeThatIsNoNumber) {
    Csv bad = run;
    bad.rows[4][bad.column("median_ms")] = "fast";
    const std::string second = write("2.csv", bad);
    const auto result = mergeInto((directory / "results.csv").string(), {write("1.csv", run), second});
    EXPECT_EQ(result.exitCode, 2);
    // Line 1 is the header: row 4 is line 6.
    EXPECT_NE(result.err.find(second + ":6: median_ms is 'fast'"), std::string::npos) << result.err;
}

}  // namespace
}  // namespace rt
