// host/vulkan/device_quirks.cpp: the loop-limit probe, and its finding kept per driver build.
#include "support.h"
#include "vulkan/device_quirks.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace rt {
namespace {

std::unique_ptr<Backend> gpuWithCacheIn(const std::filesystem::path& folder) {
    // Each ctest test is a process of its own: the variable changes nothing beyond this test.
    ::setenv("XDG_CACHE_HOME", folder.c_str(), 1);
    return makeBackend({.kind = BackendKind::gpu, .validation = true});
}

std::filesystem::path probeFileIn(const std::filesystem::path& folder) {
    for (const auto& entry : std::filesystem::directory_iterator(folder / "raytrace"))
        if (entry.path().filename().string().starts_with("loop-probe-")) return entry.path();
    return {};
}

// The probe's finding is the test process's own GPU backend's (a probe of its own, in its own
// cache folder), and it is written down for the next run.
TEST(DeviceQuirks, TheProbeIsRememberedForTheNextRun) {
    const test::TemporaryDirectory cache;
    const auto backend = gpuWithCacheIn(cache.path());
    const vulkan::DeviceQuirks& quirks = *backend->quirks();
    const std::filesystem::path file = probeFileIn(cache.path());
    ASSERT_FALSE(file.empty());
    std::ifstream in(file);
    std::string word;
    std::uint32_t ran = 0;
    ASSERT_TRUE(in >> word >> ran);
    EXPECT_EQ(word, "loops");
    if (quirks.loopLimit) {
        EXPECT_EQ(*quirks.loopLimit, ran);
        EXPECT_LT(ran, 80000u);
    } else {
        EXPECT_EQ(ran, 80000u);  // both loops of 40000 ran to their end
    }
    EXPECT_GE(quirks.subgroupSize, 1u);
}

// A remembered finding is what the next run believes (here a made-up limit of 1000, which no
// probe gives), and one that cannot be read is probed again and written anew.
TEST(DeviceQuirks, ARememberedFindingIsReadAndABrokenOneProbedAgain) {
    const test::TemporaryDirectory cache;
    const std::filesystem::path file = probeFileIn((gpuWithCacheIn(cache.path()), cache.path()));
    const std::optional<std::uint32_t> probed = test::gpu().quirks()->loopLimit;
    test::writeText(file, "loops 1000\n");
    const auto remembered = gpuWithCacheIn(cache.path());
    EXPECT_EQ(remembered->quirks()->loopLimit, std::optional<std::uint32_t>(1000));
    EXPECT_EQ(remembered->quirks()->loopBudget(), (1000 - 16 * remembered->quirks()->subgroupSize) /
                                                      remembered->quirks()->subgroupSize);
    test::writeText(file, "not a finding");
    EXPECT_EQ(gpuWithCacheIn(cache.path())->quirks()->loopLimit, probed);
    EXPECT_NE(test::readText(file), "not a finding");
}

}  // namespace
}  // namespace rt
