// host/preview/preview.cpp end to end: the real program in a real X server (Xvfb), its window
// looked at and driven by ImageMagick's import and xdotool, on lavapipe with the validation
// layer on (--validate: any message makes the program exit 1).
#include "image/compare.h"
#include "image/read_image.h"
#include "image/write_image.h"
#include "scene/parse.h"
#include "scene/random_scene.h"
#include "scene/scene_text.h"
#include "support.h"
#include "xvfb.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <thread>
#include <unistd.h>

namespace rt {
namespace {

using test::runRaytrace;

const std::string defaultScene = (test::sourceDirectory() / "scenes/codermind.txt").string();

TEST(PreviewOptions, FramesNeedThePreviewAndStatsAreForHeadlessRuns) {
    const auto frames = runRaytrace({defaultScene, "out.tga", "--frames", "2"});
    EXPECT_EQ(frames.exitCode, 2);
    EXPECT_NE(frames.err.find("--frames requires --preview"), std::string::npos) << frames.err;
    for (const char* headlessOnly : {"--stats", "--validate-thorough"}) {
        const auto stats = runRaytrace({defaultScene, "--preview", headlessOnly});
        EXPECT_EQ(stats.exitCode, 2) << headlessOnly;
        EXPECT_NE(stats.err.find("excludes"), std::string::npos) << stats.err;
    }
    const auto memory = runRaytrace({defaultScene, "--preview", "--max-memory", "1G"});
    EXPECT_EQ(memory.exitCode, 2);
    EXPECT_NE(memory.err.find("excludes"), std::string::npos) << memory.err;
}

#if RT_HAS_PREVIEW

// The headless render, as `raytrace SCENE OUTPUT` writes it.
// What the window starts with: the CLI's default method, auto.
Image render(const Scene& scene) { return test::render(test::gpu(), scene, Method::automatic); }

// A 24-bit X server, a scene file, and the preview running on them.
class Preview : public testing::Test {
protected:
    // Written as editors often save: a new file renamed over the old one.
    void writeScene(const Scene& scene) {
        test::writeText(directory / "scene.txt.new", sceneText(scene));
        std::filesystem::rename(directory / "scene.txt.new", scenePath);
    }

    test::XWindow start(const std::vector<std::string>& options = {}) {
        std::vector<std::string> arguments{scenePath.string(), "--preview", "--validate"};
        arguments.insert(arguments.end(), options.begin(), options.end());
        preview = std::make_unique<test::Process>(test::raytraceCommand(arguments), x.environment());
        std::optional<test::XWindow> window;
        const bool found = test::waitUntil([&] {
            window = test::XWindow::find(x);
            return window || !preview->running();
        });
        if (!found || !window)
            throw std::runtime_error("the preview showed no window; it printed: " + preview->err());
        return *window;
    }

    // Writes the scene, starts the preview on it, and waits until the window shows its render.
    test::XWindow showing(const Scene& scene, const std::vector<std::string>& options = {}) {
        writeScene(scene);
        const test::XWindow window = start(options);
        if (const testing::AssertionResult shown = shows(window, render(scene)); !shown)
            throw std::runtime_error(shown.message());
        return window;
    }

    // Waits until the window holds exactly `expected`, which may take the time of a render.
    testing::AssertionResult shows(const test::XWindow& window, const Image& expected) {
        std::optional<Image> seen;
        if (test::waitUntil([&] {
                seen = window.screenshot();
                return (seen && *seen == expected) || !preview->running();
            }) &&
            preview->running())
            return testing::AssertionSuccess();
        auto failure = testing::AssertionFailure();
        if (!seen) return failure << "no screenshot; the preview printed: " << preview->err();
        failure << "the window (" << seen->width << "x" << seen->height << ", '" << window.title()
                << "') is not the expected " << expected.width << "x" << expected.height;
        if (seen->width == expected.width && seen->height == expected.height)
            failure << ": " << compareImages(*seen, expected).differentPixels << " pixels differ";
        return failure << "; the preview printed: " << preview->err();
    }

    testing::AssertionResult titleHas(const test::XWindow& window, const std::string& text) {
        if (test::waitUntil([&] { return window.title().find(text) != std::string::npos; }))
            return testing::AssertionSuccess();
        return testing::AssertionFailure() << "the title '" << window.title() << "' never had '"
                                           << text << "'";
    }

    testing::AssertionResult printed(const std::string& text) {
        if (test::waitUntil([&] { return preview->out().find(text) != std::string::npos; }))
            return testing::AssertionSuccess();
        return testing::AssertionFailure() << "it never printed '" << text << "'; it printed: "
                                           << preview->out();
    }

    // Asks it to quit as a user would, and checks it exits cleanly: exit code 0, nothing on
    // stderr (no validation message, no error).
    void quitWith(const test::XWindow& window, const std::string& key) {
        window.press(key);
        ASSERT_TRUE(test::waitUntil([&] { return !preview->running(); })) << "it did not quit";
        const test::ProcessResult result = preview->wait();
        EXPECT_EQ(result.exitCode, 0) << result.err;
        EXPECT_EQ(result.err, "");
    }

    // A failure that came as an exception (an xdotool refusal) says nothing of the preview
    // itself: whether it still runs, and what it printed, tell a crash from a slow window.
    void TearDown() override {
        if (!HasFailure() || !preview) return;
        const bool running = preview->running();
        ADD_FAILURE() << "the preview " << (running ? "still runs" : "has exited")
                      << "; it printed: " << preview->out() << "\nand on stderr: "
                      << preview->err();
    }

    test::Xvfb x;
    test::TemporaryDirectory directory;
    std::filesystem::path scenePath = directory / "scene.txt";
    std::unique_ptr<test::Process> preview;
};

TEST_F(Preview, TheWindowHoldsTheHeadlessRenderByteForByte) {
    const test::XWindow window =
        showing(randomScene({.seed = 11, .spheres = 24, .width = 400, .height = 300}));
    EXPECT_TRUE(titleHas(window, "scene.txt | auto | gpu | 1 spp | "));
    EXPECT_TRUE(titleHas(window, " ms"));
    // The README's screenshot: RT_SCREENSHOT_DIR=docs ctest -R TheWindowHolds
    if (const char* folder = std::getenv("RT_SCREENSHOT_DIR"))
        if (const auto screenshot = window.screenshot())
            writeImage(*screenshot, std::filesystem::path(folder) / "preview.png");
    quitWith(window, "q");
}

TEST_F(Preview, FollowsTheSceneFileAndKeepsTheLastGoodImageOnAnError) {
    const Scene first = randomScene({.seed = 1, .spheres = 8, .width = 320, .height = 240});
    const test::XWindow window = showing(first);

    // Written in place, the way `echo ... > scene.txt` does: a broken file.
    test::writeText(scenePath,
                    "Scene { Version.Major = 1; Version.Minor = 0;\nImage.Width = -5; }\n");
    EXPECT_TRUE(titleHas(window, "| error: "));
    EXPECT_TRUE(test::waitUntil(
        [&] { return preview->err().find("scene.txt:") != std::string::npos; }))
        << preview->err();
    EXPECT_TRUE(shows(window, render(first)));

    // Another size too: the window follows the image's size.
    const Scene second = randomScene({.seed = 2, .spheres = 8, .width = 400, .height = 200});
    writeScene(second);
    EXPECT_TRUE(shows(window, render(second)));
    EXPECT_EQ(window.title().find("error"), std::string::npos) << window.title();
    window.press("q");
    ASSERT_TRUE(test::waitUntil([&] { return !preview->running(); }));
    const test::ProcessResult result = preview->wait();
    EXPECT_EQ(result.exitCode, 0) << result.err;
    // The scene error (once or more, as the file's events came), and nothing else: no
    // validation message.
    std::istringstream lines(result.err);
    for (std::string line; std::getline(lines, line);)
        EXPECT_TRUE(line.starts_with("raytrace: " + scenePath.string() + ":2: ")) << line;
}

// Known answers for the blit: at a whole multiple of the image's size each pixel becomes a
// block; where one side fits 1:1, the image sits 1:1 in the middle between black bars.
Image scaled(const Image& image, int factor) {
    Image out(image.width * factor, image.height * factor);
    for (int y = 0; y < out.height; ++y)
        for (int x = 0; x < out.width; ++x) out.at(x, y) = image.at(x / factor, y / factor);
    return out;
}

Image between(const Image& image, int width, int height) {
    Image out(width, height);
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
            out.at(x + (width - image.width) / 2, y + (height - image.height) / 2) = image.at(x, y);
    return out;
}

TEST_F(Preview, ResizedShrunkAndHiddenItScalesWithAspectKeptAndValidationStaysSilent) {
    const Scene scene = randomScene({.seed = 4, .spheres = 16, .width = 320, .height = 240});
    const test::XWindow window = showing(scene);
    const Image image = render(scene);
    window.resize(640, 480);
    EXPECT_TRUE(shows(window, scaled(image, 2)));
    window.resize(640, 240);
    EXPECT_TRUE(shows(window, between(image, 640, 240)));
    window.resize(320, 600);
    EXPECT_TRUE(shows(window, between(image, 320, 600)));
    // Sizes with no exact answer, down to a single pixel: they must simply work.
    for (const auto& [width, height] : {std::pair{333, 77}, {1, 1}, {999, 1000}, {37, 500}}) {
        window.resize(width, height);
        EXPECT_TRUE(test::waitUntil([&] {
            const auto seen = window.screenshot();
            return seen && seen->width == width && seen->height == height;
        })) << width << "x" << height;
    }
    window.unmap();
    window.resize(320, 240);
    window.map();
    EXPECT_TRUE(shows(window, image));
    quitWith(window, "Escape");
}

TEST_F(Preview, KeysSwitchTheBackendSaveTheImageAndQuit) {
    const Scene scene = randomScene({.seed = 5, .spheres = 12, .width = 200, .height = 150});
    const auto saveAs = directory / "shot.tga";
    const test::XWindow window = showing(scene, {saveAs.string()});
    const Image image = render(scene);

    window.key("b");
    EXPECT_TRUE(titleHas(window, "| cpu |"));
    EXPECT_TRUE(shows(window, image));  // the CPU's image, uploaded: the same bytes
    window.key("b");
    EXPECT_TRUE(titleHas(window, "| gpu |"));

    window.key("s");
    EXPECT_TRUE(printed("saved " + saveAs.string()));
    window.key("s");
    EXPECT_TRUE(printed("saved " + (directory / "shot-2.tga").string()));
    EXPECT_EQ(readImage(saveAs), image);
    EXPECT_EQ(readImage(directory / "shot-2.tga"), image);

    window.key("m");
    EXPECT_TRUE(printed("method seed: "));
    window.key("plus");
    EXPECT_TRUE(titleHas(window, "| adaptive |"));
    window.key("minus");
    EXPECT_TRUE(titleHas(window, "| 1 spp |"));
    window.key("minus");
    EXPECT_TRUE(printed("already one sample per pixel"));
    window.key("F1");
    EXPECT_TRUE(printed("Esc, Q  quit"));
    quitWith(window, "Escape");
}

// CPU time (user + system, all threads) the process has used, from /proc.
double cpuSeconds(int pid) {
    std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
    std::string stat((std::istreambuf_iterator<char>(in)), {});
    std::istringstream fields(stat.substr(stat.rfind(')') + 2));  // after "pid (name) "
    std::string field;
    double ticks = 0;
    for (int i = 3; i <= 15 && fields >> field; ++i)
        if (i >= 14) ticks += std::stod(field);  // fields 14 and 15: utime, stime
    return ticks / double(::sysconf(_SC_CLK_TCK));
}

TEST_F(Preview, WaitsForEventsWithoutUsingTheCpu) {
    const test::XWindow window =
        showing(randomScene({.seed = 6, .spheres = 8, .width = 160, .height = 120}));
    const double before = cpuSeconds(preview->pid());
    std::this_thread::sleep_for(std::chrono::seconds(2));
    // A loop that polled instead of waiting would use most of the 2 s; measured idle: 0.00 s.
    // 0.2 s leaves room for stray events on a loaded machine.
    EXPECT_LT(cpuSeconds(preview->pid()) - before, 0.2);
    quitWith(window, "q");
}

TEST_F(Preview, QuitsCleanlyWhenAskedDuringALongRender) {
    // About 3 s on lavapipe (2 cores): the key comes while the first render runs, and takes
    // effect when it is done.
    const Scene scene = randomScene({.seed = 7, .spheres = 64, .width = 800, .height = 600});
    writeScene(scene);
    const test::XWindow window = start();
    EXPECT_TRUE(titleHas(window, "| rendering"));
    quitWith(window, "q");
}

TEST_F(Preview, FramesRendersThatManyFramesAndExits) {
    writeScene(randomScene({.seed = 8, .spheres = 8, .width = 160, .height = 120}));
    for (const char* backend : {"gpu", "cpu"}) {
        const auto result = runRaytrace(
            {scenePath.string(), "--preview", "--frames", "3", "--validate", "--backend", backend},
            x.environment());
        EXPECT_EQ(result.exitCode, 0) << backend << ": " << result.err;
        EXPECT_EQ(result.err, "") << backend;
    }
}

TEST(PreviewWithoutDisplay, FailsClearlyAndEverythingElseStillWorks) {
    const test::TemporaryDirectory directory;
    const std::vector<std::string> noDisplay{"DISPLAY", "WAYLAND_DISPLAY"};
    const auto preview = runRaytrace({defaultScene, "--preview"}, {}, noDisplay);
    EXPECT_EQ(preview.exitCode, 1);
    EXPECT_NE(preview.err.find("--preview cannot open a window"), std::string::npos) << preview.err;
    EXPECT_NE(preview.err.find("DISPLAY"), std::string::npos) << preview.err;
    const auto out = directory / "out.png";
    const auto render = runRaytrace({defaultScene, out.string(), "--validate"}, {}, noDisplay);
    EXPECT_EQ(render.exitCode, 0) << render.err;
    EXPECT_TRUE(std::filesystem::exists(out));
}

TEST(PreviewOfABadScene, FailsAsAHeadlessRunWouldBeforeAnyWindow) {
    const test::TemporaryDirectory directory;
    test::writeText(directory / "bad.txt", "Scene { Version.Major = 2; Version.Minor = 0; }\n");
    const auto result =
        runRaytrace({(directory / "bad.txt").string(), "--preview"}, {}, {"DISPLAY"});
    EXPECT_EQ(result.exitCode, 2);
    EXPECT_NE(result.err.find("bad.txt:1: Scene: unsupported version 2.0"), std::string::npos)
        << result.err;
}

#else

TEST(PreviewNotBuilt, SaysWhatIsMissing) {
    const auto result = runRaytrace({defaultScene, "--preview"});
    EXPECT_EQ(result.exitCode, 1);
    EXPECT_NE(result.err.find("this build has no preview window: install libglfw3-dev and rebuild"),
              std::string::npos)
        << result.err;
}

#endif

}  // namespace
}  // namespace rt
