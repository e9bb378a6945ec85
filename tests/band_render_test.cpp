// host/render/band_render.cpp: an image rendered band by band is the image rendered whole, byte for
// byte, on both backends, with band heights that do not divide the image.
#include "render/band_render.h"

#include "render/method.h"
#include "scene/random_scene.h"
#include "support.h"

#include <gtest/gtest.h>

namespace rt {
namespace {

// The bands as renderInBands hands them on, put back together.
struct Gathered {
    Image image;
    std::vector<int> firstRows;
};

Gathered renderBanded(Backend& backend, const Scene& scene, const RenderSettings& settings,
                      const BandOptions& options, RenderReport& report) {
    Gathered g{Image(scene.width, scene.height), {}};
    renderInBands(backend, scene, settings, options, report, [&](const Image& band, int first) {
        EXPECT_EQ(band.width, scene.width);
        EXPECT_EQ(first, g.firstRows.empty() ? 0 : g.firstRows.back() + options.maxRows)
            << "bands come in order, each maxRows tall but the last";
        g.firstRows.push_back(first);
        for (int y = 0; y < band.height; ++y)
            for (int x = 0; x < band.width; ++x) g.image.at(x, first + y) = band.at(x, y);
    });
    return g;
}

struct BandCase {
    bool gpu;
    const char* method;
    const char* spp;
    int rows;
    friend void PrintTo(const BandCase& c, std::ostream* out) {
        *out << (c.gpu ? "gpu " : "cpu ") << c.method << " spp " << c.spp << ", bands of " << c.rows;
    }
};

class Bands : public testing::TestWithParam<BandCase> {};

TEST_P(Bands, GiveTheImageOfOneRender) {
    const BandCase c = GetParam();
    Backend& backend = c.gpu ? test::gpu() : test::cpu();
    // 61 rows: 7 and 13 leave a short last band; adaptive sampling decides at the bands' edges.
    const Scene scene = randomScene({.seed = 21, .spheres = 24, .width = 83, .height = 61});
    const RenderSettings settings{.method = methodFromName(c.method), .sampling = samplingFromName(c.spp)};
    RenderReport wholeReport, bandReport;
    const Image whole = backend.render(scene, settings, wholeReport);
    const Gathered banded = renderBanded(backend, scene, settings, {.maxRows = c.rows}, bandReport);
    EXPECT_EQ(banded.image, whole);
    EXPECT_EQ(banded.firstRows.size(), std::size_t((61 + c.rows - 1) / c.rows));
    EXPECT_EQ(bandReport.tally, wholeReport.tally);
    if (!settings.sampling.adaptive) {
        EXPECT_EQ(bandReport.primaryRays, wholeReport.primaryRays);
        // The CPU twin's count of every ray adds up over the bands too (none on the GPU).
        EXPECT_EQ(bandReport.raysTraced, wholeReport.raysTraced);
        EXPECT_EQ(wholeReport.raysTraced > wholeReport.primaryRays, !c.gpu);
    }
}

INSTANTIATE_TEST_SUITE_P(, Bands,
                         testing::Values(BandCase{true, "seed", "1", 7}, BandCase{false, "seed", "1", 7},
                                         BandCase{true, "auto", "4", 13}, BandCase{false, "auto", "4", 13},
                                         BandCase{true, "auto", "adaptive", 7},
                                         BandCase{false, "auto", "adaptive", 13},
                                         BandCase{true, "robust", "adaptive", 1},
                                         BandCase{true, "seed", "1", 61}));

TEST(BandRender, ShowsProgressBandBySixteenthsWhenTheRenderIsLong) {
    const Scene scene = randomScene({.seed = 3, .spheres = 4, .width = 40, .height = 64});
    std::vector<double> done;
    RenderReport report;
    // Any render counts as long when the threshold is below zero.
    const Gathered g = renderBanded(test::cpu(), scene, {},
                                    {.maxRows = 4,
                                     .progress = [&](double fraction, double) { done.push_back(fraction); },
                                     .progressAfterSeconds = -1},
                                    report);
    EXPECT_EQ(g.firstRows.size(), 16u);
    ASSERT_EQ(done.size(), 16u);
    for (std::size_t i = 0; i < done.size(); ++i) EXPECT_DOUBLE_EQ(done[i], double(i + 1) / 16);
    RenderReport wholeReport;
    EXPECT_EQ(g.image, test::cpu().render(scene, {}, wholeReport));
}

TEST(BandRender, AShortRenderGoesOnInTheLargestBandsWithoutProgress) {
    const Scene scene = randomScene({.seed = 3, .spheres = 4, .width = 40, .height = 64});
    int calls = 0;
    RenderReport report;
    std::vector<int> firstRows;
    renderInBands(test::cpu(), scene, {},
                  {.maxRows = 0, .progress = [&](double, double) { ++calls; }, .progressAfterSeconds = 1e9},
                  report, [&](const Image&, int first) { firstRows.push_back(first); });
    EXPECT_EQ(calls, 0);
    EXPECT_EQ(firstRows, (std::vector<int>{0, 4}));  // the timed sixteenth, then the rest
}

TEST(BandRender, RefusesRowsOutsideTheImage) {
    const Scene scene = randomScene({.seed = 3, .spheres = 1, .width = 8, .height = 8});
    RenderReport report;
    EXPECT_THROW(test::cpu().render(scene, {.rows = {6, 3}}, report), InputError);
    EXPECT_THROW(test::gpu().render(scene, {.rows = {-1, 2}}, report), InputError);
    EXPECT_EQ(test::cpu().render(scene, {.rows = {6, 2}}, report).height, 2);
}

}  // namespace
}  // namespace rt
