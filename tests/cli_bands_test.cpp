// host/cli/main.cpp with host/render/band_render.h: a TGA streamed band by band is the image rendered
// whole, holds only a band in memory, and a long render shows a bar on a terminal only.
#include "image/read_image.h"
#include "support.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

namespace rt {
namespace {

using test::runRaytrace;

const std::string defaultScene = (test::sourceDirectory() / "scenes/codermind.txt").string();

nlohmann::json statsOf(const std::filesystem::path& json) {
    return nlohmann::json::parse(test::readText(json));
}

TEST(CliBands, AStreamedTgaIsTheImageRenderedWhole) {
    const test::TemporaryDirectory directory;
    for (const char* backend : {"gpu", "cpu"})
        for (const char* spp : {"1", "adaptive"}) {
            const auto whole = directory / "whole.tga", banded = directory / "banded.tga";
            ASSERT_EQ(runRaytrace({defaultScene, whole.string(), "--backend", backend, "--spp", spp,
                                   "--validate"}).exitCode, 0);
            // 37 rows: 12 bands and a short one of 36.
            const auto result = runRaytrace({defaultScene, banded.string(), "--backend", backend, "--spp",
                                             spp, "--band-rows", "37", "--stats-json",
                                             (directory / "stats.json").string(), "--validate"});
            ASSERT_EQ(result.exitCode, 0) << result.err;
            EXPECT_EQ(test::readText(banded), test::readText(whole)) << backend << " spp " << spp;
            EXPECT_EQ(statsOf(directory / "stats.json")["bands"], 13);
        }
}

TEST(CliBands, APngIsGatheredFromItsBands) {
    const test::TemporaryDirectory directory;
    ASSERT_EQ(runRaytrace({defaultScene, (directory / "a.png").string(), "--band-rows", "100"}).exitCode, 0);
    ASSERT_EQ(runRaytrace({defaultScene, (directory / "b.tga").string()}).exitCode, 0);
    EXPECT_EQ(readImage(directory / "a.png"), readImage(directory / "b.tga"));
}

// 4096 x 4096, one sphere: 48 MiB of pixels, 16 MiB of flags and a 16 MiB GPU tile in one
// band; bands of 128 rows hold 2 MiB. The peak resident memory (getrusage) says which it was.
TEST(CliBands, BandsBoundTheMemoryByTheBandNotTheImage) {
    const test::TemporaryDirectory directory;
    test::writeText(directory / "sized.txt",
                    "Scene { Version.Major = 1; Version.Minor = 0; Image.Width = 4096; Image.Height = 4096;\n"
                    "NumberOfMaterials = 1; NumberOfSpheres = 1; }\n"
                    "Material0 { Diffuse = 1.0; }\nSphere0 { Center = 2048, 2048, 0; Size = 1000; }\n");
    const auto scene = (directory / "sized.txt").string();
    std::map<std::string, double> peak;
    for (const char* rows : {"4096", "128"}) {
        const auto json = directory / (std::string(rows) + ".json");
        const auto result = runRaytrace({scene, (directory / (std::string(rows) + ".tga")).string(),
                                         "--band-rows", rows, "--stats-json", json.string()});
        ASSERT_EQ(result.exitCode, 0) << result.err;
        peak[rows] = double(statsOf(json)["peak_rss_bytes"]);
    }
    EXPECT_EQ(test::readText(directory / "128.tga"), test::readText(directory / "4096.tga"));
#if defined(__SANITIZE_ADDRESS__)
    // AddressSanitizer's shadow memory and its quarantine of freed blocks (2.7 GB resident in
    // both runs here) swamp the image: the default build measures the memory.
    return;
#endif
    // Measured 185 MB against 88 MB; at least the image's 48 MiB must be the difference.
    EXPECT_LT(peak["128"], peak["4096"] - 48.0 * 1024 * 1024) << peak["128"] << " " << peak["4096"];
}

// `script` (util-linux) runs the program on a pseudo-terminal; --progress-after 0 makes any
// render long enough for the bar.
test::ProcessResult runOnTerminal(const std::vector<std::string>& arguments) {
    std::string command = RT_RAYTRACE_EXE;
    for (const std::string& a : arguments) command += " '" + a + "'";
    return test::runProgram("script", {"-qec", command, "/dev/null"});
}

TEST(CliBands, ALongRenderShowsAProgressBarOnATerminalOnly) {
    const test::TemporaryDirectory directory;
    const auto out = (directory / "out.tga").string();
    const auto shown = runOnTerminal({defaultScene, out, "--progress-after", "0"});
    ASSERT_EQ(shown.exitCode, 0) << shown.out;
    EXPECT_NE(shown.out.find("raytrace [###"), std::string::npos) << shown.out;
    EXPECT_NE(shown.out.find("100%"), std::string::npos) << shown.out;
    EXPECT_NE(shown.out.find("left"), std::string::npos) << shown.out;
    const auto quiet = runOnTerminal({defaultScene, out, "--progress-after", "0", "--quiet"});
    ASSERT_EQ(quiet.exitCode, 0) << quiet.out;
    EXPECT_EQ(quiet.out.find("raytrace ["), std::string::npos) << quiet.out;
    // Not a terminal: nothing on stderr at all.
    const auto piped = runRaytrace({defaultScene, out, "--progress-after", "0"});
    ASSERT_EQ(piped.exitCode, 0) << piped.err;
    EXPECT_EQ(piped.err, "");
    // A short render on a terminal (64 x 48 pixels, one sphere): no bar either.
    test::writeText(directory / "tiny.txt",
                    "Scene { Version.Major = 1; Version.Minor = 0; Image.Width = 64; Image.Height = 48;\n"
                    "NumberOfMaterials = 1; NumberOfSpheres = 1; }\n"
                    "Material0 { Diffuse = 1.0; }\nSphere0 { Center = 32, 24, 0; Size = 10; }\n");
    const auto brief = runOnTerminal({(directory / "tiny.txt").string(), out});
    ASSERT_EQ(brief.exitCode, 0) << brief.out;
    EXPECT_EQ(brief.out.find("raytrace ["), std::string::npos) << brief.out;
}

}  // namespace
}  // namespace rt
