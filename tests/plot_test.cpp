// bench/plot.py, run by Debian's python3 as the README says, on small results.csv files that
// raytrace-bench wrote: tests/data/bench_results.csv, from `raytrace-bench --quick`, and
// tests/data/bench_targets.csv, from `raytrace-bench --plan targets-smoke` with two of its
// stress scenes kept (grazing-rows, huge-floor-1e7).
#include "support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <sstream>
#include <tuple>

namespace rt {
namespace {

const std::string python = "/usr/bin/python3";
const std::string plot = (test::sourceDirectory() / "bench/plot.py").string();
const std::string results = (test::sourceDirectory() / "tests/data/bench_results.csv").string();
const std::string targets = (test::sourceDirectory() / "tests/data/bench_targets.csv").string();

// The cells of the Markdown table row that starts with `start` ("| 12.1 |"), trimmed; empty
// where there is none.
std::vector<std::string> tableRow(const std::string& tables, const std::string& start) {
    const std::size_t at = tables.find("\n" + start);
    if (at == std::string::npos) return {};
    const std::string line = tables.substr(at + 1, tables.find('\n', at + 1) - at - 1);
    std::vector<std::string> cells;
    std::istringstream in(line.substr(1));
    for (std::string cell; std::getline(in, cell, '|');) {
        const std::size_t first = cell.find_first_not_of(' ');
        cells.push_back(first == std::string::npos ? "" : cell.substr(first, cell.find_last_not_of(' ') - first + 1));
    }
    return cells;
}

using CsvRow = std::map<std::string, std::string>;

std::vector<CsvRow> readRows(const std::string& csv) {
    std::istringstream in(csv);
    std::string line;
    std::getline(in, line);
    const std::vector<std::string> header = test::splitCsvLine(line);
    std::vector<CsvRow> rows;
    while (std::getline(in, line)) {
        const std::vector<std::string> fields = test::splitCsvLine(line);
        CsvRow row;
        for (std::size_t i = 0; i < header.size() && i < fields.size(); ++i) row[header[i]] = fields[i];
        rows.push_back(row);
    }
    return rows;
}

// The same CSV with every gpu row on another driver and `speedUp` times faster.
std::string fasterGpuOnMesa25(const std::string& csv, double speedUp) {
    std::istringstream in(csv);
    std::string line, out;
    std::getline(in, line);
    const std::vector<std::string> header = test::splitCsvLine(line);
    out = line + "\n";
    const auto column = [&](const char* name) {
        return std::size_t(std::find(header.begin(), header.end(), name) - header.begin());
    };
    while (std::getline(in, line)) {
        std::vector<std::string> fields = test::splitCsvLine(line);
        if (fields[column("peer")] == "gpu") {
            fields[column("driver")] = "llvmpipe Mesa 25.0.7-2~bpo12+1 (LLVM 15.0.6)";
            for (const char* time : {"median_ms", "min_ms", "max_ms"})
                fields[column(time)] = std::to_string(std::stod(fields[column(time)]) / speedUp);
        }
        out += test::joinCsvLine(fields) + "\n";
    }
    return out;
}

// The targets table's row that starts with `start` ("| 12.4 |"), plotted from the fixture
// (one driver); empty where plot.py failed or has no such row.
std::vector<std::string> plottedTargetRow(const std::string& start) {
    const test::TemporaryDirectory directory;
    const auto result = test::runProgram(python, {plot, targets, "--out", directory.path().string()});
    EXPECT_EQ(result.exitCode, 0) << result.err;
    return tableRow(test::readText(directory / "tables.md"), start);
}

std::string twoDecimals(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%.2f", value);
    return text;
}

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

// Each target is judged per results file: the same run with the gpu 1000 times faster meets
// the targets about the gpu's speed, and leaves those that do not depend on it as they were.
TEST(PlotTargets, JudgesEachTargetPerDriverFromTheData) {
    const test::TemporaryDirectory directory;
    test::writeText(directory / "mesa25.csv", fasterGpuOnMesa25(test::readText(targets), 1000));
    const auto result = test::runProgram(
        python, {plot, targets, (directory / "mesa25.csv").string(), "--out", directory.path().string()});
    ASSERT_EQ(result.exitCode, 0) << result.err;
    const std::string tables = test::readText(directory / "tables.md");
    EXPECT_NE(tables.find("| target | asks | Mesa 22.3.6, 256 bits | met? | Mesa 25.0.7, 256 bits | met? |"),
              std::string::npos) << tables;
    for (const char* target : {"12.1", "12.2", "12.3", "12.4", "12.5", "12.6", "12.7", "13 time", "13 doubt"})
        EXPECT_EQ(tableRow(tables, std::string("| ") + target + " |").size(), 6u) << target << "\n" << tables;
    // The fixture's gpu is slower than its cpu and than Embree; 1000 times faster it is not.
    for (const char* target : {"| 12.1 |", "| 12.2 |"}) {
        const std::vector<std::string> row = tableRow(tables, target);
        ASSERT_EQ(row.size(), 6u) << target;
        EXPECT_EQ(row[3], "**not met**") << target << ": " << row[2];
        EXPECT_EQ(row[5], "**met**") << target << ": " << row[4];
    }
    // auto against seed, its worst case worked out here from the fixture: beyond 1.3 on both
    // (a gpu 1000 times faster keeps each ratio of its own times).
    std::map<std::pair<std::string, std::string>, std::map<std::string, double>> oneSample;  // (scene, peer)
    for (const CsvRow& r : readRows(test::readText(targets)))
        if (r.at("spp") == "1" && r.at("group") != "one-thread" && (r.at("peer") == "gpu" || r.at("peer") == "cpu") &&
            r.at("accel") == "auto")
            oneSample[{r.at("scene"), r.at("peer")}][r.at("method")] = std::stod(r.at("median_ms"));
    double worst = 0;
    std::string where;
    for (const auto& [at, times] : oneSample) {
        if (!times.contains("seed") || !times.contains("auto")) continue;
        if (times.at("auto") / times.at("seed") > worst)
            worst = times.at("auto") / times.at("seed"), where = at.first + " " + at.second;
    }
    ASSERT_GT(worst, 1.3) << "the fixture's auto costs more than 1.3 times its seed somewhere";
    const std::vector<std::string> time = tableRow(tables, "| 13 time |");
    ASSERT_EQ(time.size(), 6u);
    EXPECT_EQ(time[3], "**not met**");
    EXPECT_EQ(time[5], "**not met**");
    EXPECT_NE(time[2].find("worst " + twoDecimals(worst) + " (" + where + ")"), std::string::npos) << time[2];
    // The faster copy's times keep six decimals (std::to_string): its ratio may differ in the last digit.
    EXPECT_NE(time[4].find(" (" + where + ")"), std::string::npos) << time[4];
    EXPECT_NE(tableRow(tables, "| 12.6 |")[2].find("scripts/measure-startup"), std::string::npos);
}

// 12.4's adaptive cost: its time over its rays (primary, reflected and shadow, the cpu twin's
// rays_traced, which the gpu traces alike) times the 1-spp time, each a sample beside it, and
// the gpu's cost set beside the cpu twin's; worked out here from the CSV. The verdict: every gpu
// row of the group within the limits, adaptive's against its rays.
TEST(PlotTargets, WeighsAdaptiveByItsRaysAndSetsTheGpuBesideTheCpuTwin) {
    const std::vector<std::string> row = plottedTargetRow("| 12.4 |");
    ASSERT_EQ(row.size(), 4u);
    const std::vector<CsvRow> rows = readRows(test::readText(targets));
    std::map<std::pair<std::string, std::string>, CsvRow> one, adaptive;  // (peer, method)
    for (const CsvRow& r : rows) {
        if (r.at("scene") != "codermind" || r.at("accel") != "auto") continue;
        if (r.at("group") == "samples" && r.at("spp") == "adaptive") adaptive[{r.at("peer"), r.at("method")}] = r;
        if (r.at("group") == "default-scene" && r.at("spp") == "1") one[{r.at("peer"), r.at("method")}] = r;
    }
    const auto ms = [](const CsvRow& r) { return std::stod(r.at("median_ms")); };
    const auto perSample = [&](const std::string& peer, const std::string& method) {
        const CsvRow& a = adaptive.at({peer, method});
        const CsvRow& o = one.at({peer, method});
        return ms(a) / (std::stod(a.at("rays_per_pixel")) / std::stod(o.at("rays_per_pixel")) * ms(o));
    };
    const auto perRay = [&](const std::string& peer, const std::string& method) {
        const double rays = std::stod(adaptive.at({"cpu", method}).at("rays_traced")) /
                            std::stod(one.at({"cpu", method}).at("rays_traced"));
        return ms(adaptive.at({peer, method})) / (rays * ms(one.at({peer, method})));
    };
    for (const char* peer : {"gpu", "cpu"})
        for (const char* method : {"seed", "auto"}) {
            const std::string figure = std::string(peer) + " " + method + " adaptive " + twoDecimals(perRay(peer, method)) +
                                       " (" + twoDecimals(perSample(peer, method)) + " a sample)";
            EXPECT_NE(row[2].find(figure), std::string::npos) << figure << "\n" << row[2];
            // A sample's rays bounce and cast shadows more on the edges adaptive refines.
            EXPECT_LT(perRay(peer, method), perSample(peer, method)) << peer << " " << method;
        }
    const std::string beside = "gpu adaptive ÷ cpu twin's (the same rays): seed " +
                               twoDecimals(perRay("gpu", "seed") / perRay("cpu", "seed")) + ", auto " +
                               twoDecimals(perRay("gpu", "auto") / perRay("cpu", "auto"));
    EXPECT_NE(row[2].find(beside), std::string::npos) << row[2];
    bool gpuWithin = true;
    for (const CsvRow& r : rows) {
        if (r.at("group") != "samples" || r.at("peer") != "gpu") continue;
        gpuWithin &= r.at("spp") == "adaptive"
                         ? perRay("gpu", r.at("method")) <= 1.5
                         : ms(r) / (std::stod(r.at("spp")) * ms(one.at({"gpu", r.at("method")}))) <= 1.0;
    }
    EXPECT_EQ(row[3], gpuWithin ? "**met**" : "**not met**") << row[2];
}

// 12.5's one-thread half, each method apart: the twin's own per-ray cost (seed) must not hide
// behind the default method's (auto), nor auto's behind seed's. Worked out here from the CSV:
// each method's largest one-thread ratio to the tutorial, measured render for render in turn
// with it (versus_ratio), not the ratio of two cases' medians taken seconds apart.
TEST(PlotTargets, GivesEachMethodsOneThreadRatioToTheTutorial) {
    const std::vector<std::string> row = plottedTargetRow("| 12.5 |");
    ASSERT_EQ(row.size(), 4u);
    const std::vector<CsvRow> rows = readRows(test::readText(targets));
    std::string expected = "cpu on 1 thread ÷ tutorial (rendered in turn), worst:";
    for (const char* method : {"seed", "auto"}) {
        double most = 0;
        std::string where;
        for (const CsvRow& r : rows) {
            if (r.at("group") != "one-thread" || r.at("method") != method) continue;
            EXPECT_EQ(r.at("versus_peer"), "tutorial") << r.at("scene");
            const double value = std::stod(r.at("versus_ratio"));
            if (value > most) most = value, where = r.at("scene");
        }
        ASSERT_FALSE(where.empty()) << method;
        expected += std::string(method == std::string("seed") ? " " : ", ") + method + " " +
                    twoDecimals(most) + " (" + where + ")";
    }
    EXPECT_NE(row[2].find(expected), std::string::npos) << expected << "\n" << row[2];
}

TEST(PlotTargets, TablesAutoAgainstSeedAndRobustOnEveryScene) {
    const test::TemporaryDirectory directory;
    const auto result = test::runProgram(python, {plot, targets, "--out", directory.path().string()});
    ASSERT_EQ(result.exitCode, 0) << result.err;
    const std::string all = test::readText(directory / "tables.md");
    ASSERT_NE(all.find("### auto against seed and robust (1 spp)"), std::string::npos) << all;
    const std::string tables = all.substr(all.find("### auto against seed and robust (1 spp)"));
    std::map<std::pair<std::string, std::string>, CsvRow> cpu;  // (scene, method): the cpu's 1-spp row
    for (const CsvRow& row : readRows(test::readText(targets)))
        if (row.at("peer") == "cpu" && row.at("spp") == "1" && row.at("group") != "one-thread")
            cpu[{row.at("scene"), row.at("method")}] = row;
    for (const char* scene : {"codermind", "spheres-8", "spheres-64", "grazing-rows", "huge-floor-1e7"}) {
        const std::vector<std::string> row = tableRow(tables, std::string("| ") + scene + " | cpu |");
        ASSERT_EQ(row.size(), 10u) << scene << "\n" << tables;
        const CsvRow& autoRow = cpu.at({scene, "auto"});
        const double autoMs = std::stod(autoRow.at("median_ms"));
        EXPECT_EQ(row[6], twoDecimals(autoMs / std::stod(cpu.at({scene, "seed"}).at("median_ms")))) << scene;
        EXPECT_EQ(row[7], twoDecimals(autoMs / std::stod(cpu.at({scene, "robust"}).at("median_ms")))) << scene;
        const double pixels = std::stod(autoRow.at("width")) * std::stod(autoRow.at("height"));
        EXPECT_EQ(row[8], twoDecimals(100 * std::stod(autoRow.at("retraced_pixels")) / pixels)) << scene;
        // Errors against double are measured on the stress scenes only.
        EXPECT_EQ(row[9].empty(), autoRow.at("num_bad_fraction").empty()) << scene;
    }
    // The one-thread cases are not another cpu row.
    std::size_t cpuRows = 0;
    for (std::size_t at = tables.find("| codermind | cpu |"); at != std::string::npos;
         at = tables.find("| codermind | cpu |", at + 1))
        ++cpuRows;
    EXPECT_EQ(cpuRows, 1u);
}

// The fixture as a newer raytrace-bench writes it: each backend's auto case at 1 spp rendered
// in turn with seed on that backend (versus_peer, versus_method, versus_ratio), its ratio
// `factor` times the ratio of the two cases' medians, so that which one a table shows is plain.
std::string autoInTurnWithSeed(const std::string& csv, double factor) {
    const std::vector<CsvRow> rows = readRows(csv);
    std::map<std::tuple<std::string, std::string, std::string>, double> seedMs;  // (group, scene, peer)
    for (const CsvRow& r : rows)
        if (r.at("method") == "seed" && r.at("spp") == "1" && r.at("accel") == "auto")
            seedMs[{r.at("group"), r.at("scene"), r.at("peer")}] = std::stod(r.at("median_ms"));
    std::istringstream in(csv);
    std::string line;
    std::getline(in, line);
    std::vector<std::string> header = test::splitCsvLine(line);
    const auto at = std::find(header.begin(), header.end(), "versus_ratio");
    const std::size_t ratioColumn = std::size_t(at - header.begin());
    header.insert(at, "versus_method");
    std::string out = test::joinCsvLine(header) + "\n";
    for (CsvRow r : rows) {
        const auto seed = seedMs.find({r.at("group"), r.at("scene"), r.at("peer")});
        const bool paired = r.at("method") == "auto" && r.at("spp") == "1" && r.at("accel") == "auto" &&
                            r.at("group") != "one-thread" && seed != seedMs.end();
        r["versus_method"] = r.at("group") == "one-thread" ? "own" : "";
        if (paired) {
            r["versus_peer"] = r.at("peer");
            r["versus_method"] = "seed";
            r["versus_ratio"] = std::to_string(factor * std::stod(r.at("median_ms")) / seed->second);
        }
        std::vector<std::string> fields;
        for (const std::string& name : header) fields.push_back(r[name]);
        out += test::joinCsvLine(fields) + "\n";
    }
    EXPECT_LT(ratioColumn, header.size());
    return out;
}

// Issue 13's auto ÷ seed, where the results file has it measured render for render: the
// targets row and the auto table give that ratio, not the ratio of the two cases' medians.
TEST(PlotTargets, TakesAutoOverSeedRenderedInTurnWhereTheFileHasIt) {
    const test::TemporaryDirectory directory;
    const auto paired = directory / "paired.csv";
    test::writeText(paired, autoInTurnWithSeed(test::readText(targets), 1.5));
    const auto result = test::runProgram(python, {plot, paired.string(), "--out", directory.path().string()});
    ASSERT_EQ(result.exitCode, 0) << result.err;
    const std::string all = test::readText(directory / "tables.md");
    const std::string autoTables = all.substr(all.find("### auto against seed and robust (1 spp)"));
    EXPECT_NE(autoTables.find("auto ÷ seed: render for render"), std::string::npos) << autoTables;
    double most = 0;
    std::string where;
    std::size_t checked = 0;
    for (const CsvRow& r : readRows(test::readText(paired))) {
        if (r.at("versus_method") != "seed") continue;
        const double value = std::stod(r.at("versus_ratio"));
        if (value > most) most = value, where = r.at("scene") + " " + r.at("peer");
        const std::vector<std::string> row = tableRow(autoTables, "| " + r.at("scene") + " | " + r.at("peer") + " |");
        ASSERT_EQ(row.size(), 10u) << r.at("scene");
        EXPECT_EQ(row[6], twoDecimals(value)) << r.at("scene") << " " << r.at("peer");
        ++checked;
    }
    EXPECT_GE(checked, 4u);
    const std::string targetsTable = all.substr(0, all.find("### auto against seed and robust (1 spp)"));
    const std::vector<std::string> row = tableRow(targetsTable, "| 13 time |");
    ASSERT_EQ(row.size(), 4u) << targetsTable;
    EXPECT_NE(row[2].find("auto ÷ seed (rendered in turn): worst " + twoDecimals(most) + " (" + where + ")"),
              std::string::npos)
        << row[2];
}

TEST(PlotTargets, ReplacesOnlyTheMarkedSectionsNamed) {
    const test::TemporaryDirectory directory;
    const auto page = directory / "page.md";
    test::writeText(page, "# Title\n<!-- tables:begin -->\nfull plan\n<!-- tables:end -->\n"
                          "<!-- targets:begin -->\nstale targets\n<!-- targets:end -->\nprose\n");
    const auto result = test::runProgram(python, {plot, targets, "--out", directory.path().string(),
                                                  "--markdown", page.string(), "--blocks", "targets"});
    ASSERT_EQ(result.exitCode, 0) << result.err;
    const std::string text = test::readText(page);
    EXPECT_NE(text.find("<!-- tables:begin -->\nfull plan\n<!-- tables:end -->"), std::string::npos) << text;
    EXPECT_EQ(text.find("stale targets"), std::string::npos);
    EXPECT_NE(text.find("<!-- targets:begin -->\n### Targets (issues 12 and 13)"), std::string::npos) << text;
    EXPECT_NE(text.find("### auto against seed and robust"), std::string::npos);
    EXPECT_TRUE(text.ends_with("<!-- targets:end -->\nprose\n"));

    test::writeText(page, "# Title\n<!-- tables:begin -->\n<!-- tables:end -->\n");
    const auto none = test::runProgram(python, {plot, targets, "--out", directory.path().string(),
                                                "--markdown", page.string(), "--blocks", "targets"});
    EXPECT_EQ(none.exitCode, 2);
    EXPECT_NE(none.err.find("page.md: no <!-- targets:begin --> ... <!-- targets:end --> markers"), std::string::npos)
        << none.err;
    EXPECT_EQ(test::readText(page), "# Title\n<!-- tables:begin -->\n<!-- tables:end -->\n");
}

}  // namespace
}  // namespace rt
