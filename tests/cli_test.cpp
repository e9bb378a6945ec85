// host/cli/main.cpp end to end: the real program, real files, real exit codes.
#include "image/read_image.h"
#include "scene/parse.h"
#include "support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>

namespace rt {
namespace {

using test::runRaytrace;

const std::string defaultScene = (test::sourceDirectory() / "scenes/codermind.txt").string();

// Every GPU run here has the validation layer on: any message makes the program fail.
TEST(Cli, RendersTheDefaultSceneToTgaOnTheGpu) {
    const test::TemporaryDirectory directory;
    const auto out = directory / "out.tga";
    const auto result = runRaytrace({defaultScene, out.string(), "--validate"});
    EXPECT_EQ(result.exitCode, 0) << result.err;
    EXPECT_EQ(result.err, "");
    const Image image = readImage(out);
    EXPECT_EQ(image.width, 640);
    EXPECT_EQ(image.height, 480);
    EXPECT_EQ(image, test::render(test::cpu(), loadScene(defaultScene), Method::automatic));
}

TEST(Cli, TheTutorialsOwnCommandLineWorks) {
    const test::TemporaryDirectory directory;
    test::writeText(directory / "Scene.txt", test::readText(defaultScene));
    const auto result =
        runRaytrace({(directory / "Scene.txt").string(), (directory / "Output.tga").string()});
    EXPECT_EQ(result.exitCode, 0) << result.err;
    EXPECT_TRUE(std::filesystem::exists(directory / "Output.tga"));
}

TEST(Cli, RendersPngOnTheCpuBackend) {
    const test::TemporaryDirectory directory;
    const auto png = directory / "out.png";
    const auto tga = directory / "out.tga";
    ASSERT_EQ(runRaytrace({defaultScene, png.string(), "--backend", "cpu"}).exitCode, 0);
    ASSERT_EQ(runRaytrace({defaultScene, tga.string(), "--validate"}).exitCode, 0);
    EXPECT_EQ(readImage(png), readImage(tga));
}

TEST(Cli, ListsLavapipe) {
    const auto result = runRaytrace({"--list-devices"});
    EXPECT_EQ(result.exitCode, 0) << result.err;
    EXPECT_NE(result.out.find("0: llvmpipe"), std::string::npos) << result.out;
}

TEST(Cli, HelpNamesTheOptionsAndExitsZero) {
    const auto result = runRaytrace({"--help"});
    EXPECT_EQ(result.exitCode, 0);
    for (const char* option : {"--backend", "--method", "--spp", "--adaptive-threshold", "--device",
                               "--list-devices", "--stats", "--stats-json", "--threads",
                               "--validate", "--preview", "--frames", "--validate-thorough",
                               "--max-memory"})
        EXPECT_NE(result.out.find(option), std::string::npos) << option;
}

// Words, not CLI11's mappings (`ENUM:value in {cpu->1,gpu->0}`) or its type names.
TEST(Cli, HelpShowsTheWordsAnOptionTakes) {
    const auto result = runRaytrace({"--help"});
    EXPECT_EQ(result.exitCode, 0);
    for (const char* words : {"--backend gpu|cpu", "--accel auto|none|bvh", "--format tga|png",
                              "--spp N|adaptive", "--device N|NAME", "--max-memory SIZE"})
        EXPECT_NE(result.out.find(words), std::string::npos) << words << "\n" << result.out;
    // --method's word is the methods' names, in the order of their table.
    const std::size_t method = result.out.find("--method ");
    ASSERT_NE(method, std::string::npos);
    const std::size_t from = method + 9;
    std::string names = result.out.substr(from, result.out.find_first_of(" \n", from) - from);
    std::vector<std::string> words;
    for (std::size_t at = 0; at <= names.size();) {
        const std::size_t bar = std::min(names.find('|', at), names.size());
        words.push_back(names.substr(at, bar - at));
        at = bar + 1;
    }
    std::ranges::sort(words);
    EXPECT_EQ(words, (std::vector<std::string>{"auto", "double", "robust", "seed"})) << names;
    for (const char* jargon : {"ENUM", "value in", "->", "TEXT", "UINT", "FLOAT", "Excludes:", "Needs:"})
        EXPECT_EQ(result.out.find(jargon), std::string::npos) << jargon << "\n" << result.out;
}

TEST(Cli, StatsPrintEveryPhaseAndTheJsonHoldsTheSameKeys) {
    const test::TemporaryDirectory directory;
    const auto json = directory / "stats.json";
    const auto result = runRaytrace({defaultScene, (directory / "out.tga").string(), "--stats",
                                     "--stats-json", json.string(), "--validate"});
    ASSERT_EQ(result.exitCode, 0) << result.err;
    for (const char* phase : {"scene", "setup", "pipeline", "render", "readback", "write", "total"})
        EXPECT_NE(result.out.find(phase), std::string::npos) << phase;
    const auto stats = nlohmann::json::parse(test::readText(json));
    EXPECT_EQ(stats["backend"], "gpu");
    EXPECT_EQ(stats["method"], "auto");
    // What the render chose: the pipeline cache it read, no BVH for 3 spheres, float and
    // double for some pixels (and, on some devices, where those ran).
    std::vector<std::string> notes;
    for (const auto& note : stats["notes"]) notes.push_back(note);
    const auto has = [&](const std::string& start) {
        return std::ranges::any_of(notes, [&](const std::string& n) { return n.starts_with(start); });
    };
    EXPECT_TRUE(has("pipeline cache: "));
    EXPECT_TRUE(has("accel: none, every ray tests all 3 spheres"));
    EXPECT_TRUE(has("auto: float for "));
    EXPECT_EQ(stats["width"], 640);
    EXPECT_EQ(stats["height"], 480);
    EXPECT_EQ(stats["spheres"], 3);
    EXPECT_EQ(stats["lights"], 2);
    EXPECT_TRUE(std::string(stats["device"]).starts_with("llvmpipe"));
    EXPECT_FALSE(std::string(stats["driver"]).empty());
    double sum = 0;
    for (const char* phase : {"scene", "setup", "pipeline", "render", "readback", "write"}) {
        ASSERT_TRUE(stats["ms"][phase].is_number()) << phase;
        EXPECT_GE(double(stats["ms"][phase]), 0.0) << phase;
        sum += double(stats["ms"][phase]);
    }
    EXPECT_GT(double(stats["ms"]["render"]), 0.0);
    EXPECT_GE(double(stats["ms"]["total"]), sum * 0.999);  // the phases fit inside the total
}

TEST(Cli, OneSampleIsByteIdenticalToNoSamplingOptionAndTheStatsCountTheRays) {
    const test::TemporaryDirectory directory;
    const auto plain = directory / "plain.tga", one = directory / "one.tga";
    const auto json = directory / "stats.json";
    ASSERT_EQ(runRaytrace({defaultScene, plain.string(), "--validate"}).exitCode, 0);
    const auto result = runRaytrace({defaultScene, one.string(), "--spp", "1", "--validate",
                                     "--stats-json", json.string()});
    ASSERT_EQ(result.exitCode, 0) << result.err;
    EXPECT_EQ(test::readText(plain), test::readText(one));
    const auto stats = nlohmann::json::parse(test::readText(json));
    EXPECT_EQ(stats["spp"], "1");
    // auto (the default method) traces again in double where float is unsure: a few more.
    EXPECT_GE(std::uint64_t(stats["primary_rays"]), 640u * 480u);
    EXPECT_LT(std::uint64_t(stats["primary_rays"]), 640u * 480u * 2);
    EXPECT_EQ(stats["refined_pixels"], 0);
    EXPECT_TRUE(stats["rays_traced"].is_null()) << "the kernel counts primary rays alone";
    EXPECT_GT(double(stats["ms"]["trace"]), 0.0);
}

TEST(Cli, AdaptiveSamplingTakesAThresholdAndSaysWhatItRefined) {
    const test::TemporaryDirectory directory;
    const auto json = directory / "stats.json";
    const auto result =
        runRaytrace({defaultScene, (directory / "out.png").string(), "--backend", "cpu", "--spp",
                     "adaptive", "--adaptive-threshold", "2", "--stats", "--stats-json", json.string()});
    ASSERT_EQ(result.exitCode, 0) << result.err;
    EXPECT_NE(result.out.find("spp adaptive"), std::string::npos) << result.out;
    EXPECT_NE(result.out.find("pixels refined"), std::string::npos) << result.out;
    const auto stats = nlohmann::json::parse(test::readText(json));
    EXPECT_GT(std::uint64_t(stats["refined_pixels"]), 0u);
    EXPECT_GT(std::uint64_t(stats["primary_rays"]), 640u * 480u);
    // The CPU backend counts every ray: the spheres' shadow and reflected rays besides.
    EXPECT_NE(result.out.find(" in all (primary, reflected, shadow)"), std::string::npos) << result.out;
    EXPECT_GT(std::uint64_t(stats["rays_traced"]), std::uint64_t(stats["primary_rays"]));
}

struct Refusal {
    std::vector<std::string> arguments;  // {out} stands for the output path
    int exitCode;
    std::string message;
    friend void PrintTo(const Refusal& r, std::ostream* out) {
        for (const std::string& a : r.arguments) *out << a << ' ';
        *out << "-> " << r.exitCode;
    }
};

class CliRefuses : public testing::TestWithParam<Refusal> {};

TEST_P(CliRefuses, WithItsExitCodeAndMessageAndWritesNothing) {
    const test::TemporaryDirectory directory;
    test::writeText(directory / "bad.txt", "Scene { Version.Major = 2; Version.Minor = 0;\n"
                                           "NumberOfMaterials = 0; NumberOfSpheres = 0; }\n");
    std::vector<std::string> arguments;
    for (std::string a : GetParam().arguments) {
        if (a == "{out}") a = (directory / "out.tga").string();
        if (a.starts_with("{dir}")) a.replace(0, 5, directory.path().string());
        arguments.push_back(a);
    }
    const auto result = runRaytrace(arguments);
    EXPECT_EQ(result.exitCode, GetParam().exitCode) << result.err;
    EXPECT_NE(result.err.find(GetParam().message), std::string::npos) << result.err;
    EXPECT_FALSE(std::filesystem::exists(directory / "out.tga"));
    // Only the scene file this test wrote is left: no temporary file either.
    EXPECT_EQ(std::distance(std::filesystem::directory_iterator(directory.path()), {}), 1);
}

INSTANTIATE_TEST_SUITE_P(
    Cases, CliRefuses,
    testing::Values(
        Refusal{{"--no-such-option"}, 2, "--no-such-option"},
        Refusal{{defaultScene}, 2, "give a scene file and an output image"},
        Refusal{{"{dir}/missing.txt", "{out}"}, 2, "missing.txt"},
        Refusal{{"{dir}/bad.txt", "{out}"}, 2, "bad.txt:1: Scene: unsupported version 2.0"},
        Refusal{{defaultScene, "{out}", "--method", "magic"}, 2, "unknown method 'magic'"},
        Refusal{{defaultScene, "{out}", "--spp", "5"}, 2, "--spp 5: not a square"},
        Refusal{{defaultScene, "{out}", "--spp", "4096"}, 2, "at most 1024"},
        Refusal{{defaultScene, "{out}", "--adaptive-threshold", "3"}, 2, "goes with --spp adaptive"},
        Refusal{{defaultScene, "{out}", "--spp", "adaptive", "--adaptive-threshold", "-1"}, 2,
                "0 ... 255"},
        Refusal{{defaultScene, "{out}", "--backend", "fpga"}, 2, "fpga"},
        Refusal{{defaultScene, "{dir}/out.jpg"}, 2, "write .tga or .png"},
        Refusal{{defaultScene, "{out}", "--device", "9"}, 2, "--device 9"},
        Refusal{{defaultScene, "{out}", "--threads", "100000"}, 2, "--threads"},
        Refusal{{defaultScene, "{out}", "--max-memory", "lots"}, 2, "--max-memory"},
        Refusal{{defaultScene, "{out}", "--device", "no-such-gpu"}, 2, "no device has that name"},
        Refusal{{"-", "--preview"}, 2, "--preview watches a scene file"},
        Refusal{{defaultScene, "-", "--preview"}, 2, "it takes no `-`"},
        Refusal{{defaultScene, "{out}", "--format", "jpeg"}, 2, "--format"},
        Refusal{{defaultScene, "--preview", "--format", "png"}, 2, "--format"}),
    [](const testing::TestParamInfo<Refusal>& info) { return "case" + std::to_string(info.index); });

TEST(Cli, AFailedRunLeavesAnExistingOutputUntouched) {
    const test::TemporaryDirectory directory;
    const auto out = directory / "out.tga";
    test::writeText(out, "a good old image");
    const auto result = runRaytrace({defaultScene, out.string(), "--method", "magic"});
    EXPECT_EQ(result.exitCode, 2);
    EXPECT_EQ(test::readText(out), "a good old image");
}

}  // namespace
}  // namespace rt

namespace rt {
namespace {

TEST(Cli, ASecondRunReadsThePipelineCacheAndADamagedOneIsIgnored) {
    const test::TemporaryDirectory directory;
    const std::map<std::string, std::string> cache{{"XDG_CACHE_HOME", directory.path().string()}};
    const auto out = (directory / "out.tga").string();
    const auto first = test::runRaytrace({defaultScene, out, "--stats", "--validate"}, cache);
    ASSERT_EQ(first.exitCode, 0) << first.err;
    EXPECT_NE(first.out.find("pipeline cache: new, " + directory.path().string()), std::string::npos)
        << first.out;
    const auto second = test::runRaytrace({defaultScene, out, "--stats", "--validate"}, cache);
    ASSERT_EQ(second.exitCode, 0) << second.err;
    EXPECT_NE(second.out.find("pipeline cache: read "), std::string::npos) << second.out;

    for (const auto& entry : std::filesystem::directory_iterator(directory / "raytrace"))
        test::writeText(entry.path(), "not a pipeline cache at all, but long enough to look like one");
    const auto damaged = test::runRaytrace({defaultScene, out, "--stats", "--validate"}, cache);
    EXPECT_EQ(damaged.exitCode, 0) << damaged.err;
    EXPECT_NE(damaged.err.find("not a pipeline cache of this device and driver; ignored"),
              std::string::npos)
        << damaged.err;
    EXPECT_EQ(readImage(out), test::render(test::cpu(), loadScene(defaultScene), Method::automatic));
}

}  // namespace
}  // namespace rt
