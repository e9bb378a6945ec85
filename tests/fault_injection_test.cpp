// The device failing under the program, for real: the fault-injection layer
// (tests/fault_layer/) fails the Nth call of a Vulkan function with a chosen result. A run in
// counting mode first learns how many calls of each function a render makes; then every one of
// those calls is failed, with each result the spec lets that function return, on the headless
// path with two kernels (seed; auto, which traces with the robust kernel) and in the preview.
// Each run must end in one of two ways (docs/reliability.md):
// - exit 1, one line on stderr naming the operation and what to do, no output and no
//   temporary file, no validation message (the runs pass --validate) and, in the asan build,
//   no leak (LeakSanitizer would print and change the exit code);
// - where the memory for a band's buffers ran out: the band rendered again in smaller bands,
//   exit 0, the very bytes of a render without the fault, and --stats saying so.
#include "scene/parse.h"
#include "scene/random_scene.h"
#include "scene/scene_text.h"
#include "support.h"
#include "xvfb.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <optional>
#include <set>
#include <sstream>

namespace rt {
namespace {

// 32 x 32 pixels: every run is short, and the sweep is a few hundred of them.
// The default scene at 32 x 32, its spheres scaled by 1/20 into the image (else the image is
// all background, which a GPU render does not dispatch: host/vulkan/tile_list.h).
std::string smallScene() {
    std::string text = test::readText(test::sourceDirectory() / "scenes/codermind.txt");
    for (const auto& [from, to] : {std::pair{"Image.Width = 640", "Image.Width = 32"},
                                   std::pair{"Image.Height = 480", "Image.Height = 32"},
                                   std::pair{"Center = 233.0, 290.0, 0.0; Size = 100.0", "Center = 11.65, 14.5, 0.0; Size = 5.0"},
                                   std::pair{"Center = 407.0, 290.0, 0.0; Size = 100.0", "Center = 20.35, 14.5, 0.0; Size = 5.0"},
                                   std::pair{"Center = 320.0, 140.0, 0.0; Size = 100.0", "Center = 16.0, 7.0, 0.0; Size = 5.0"}})
        text.replace(text.find(from), std::string_view(from).size(), to);
    return text;
}

// The results each function may return by the Vulkan spec, two a function.
const std::map<std::string, std::vector<std::string>> fittingResults{
    {"vkAllocateMemory", {"VK_ERROR_OUT_OF_DEVICE_MEMORY", "VK_ERROR_OUT_OF_HOST_MEMORY"}},
    {"vkCreateBuffer", {"VK_ERROR_OUT_OF_DEVICE_MEMORY", "VK_ERROR_OUT_OF_HOST_MEMORY"}},
    {"vkMapMemory", {"VK_ERROR_MEMORY_MAP_FAILED", "VK_ERROR_OUT_OF_HOST_MEMORY"}},
    {"vkCreateComputePipelines", {"VK_ERROR_OUT_OF_DEVICE_MEMORY", "VK_ERROR_OUT_OF_HOST_MEMORY"}},
    {"vkCreateDescriptorPool", {"VK_ERROR_OUT_OF_DEVICE_MEMORY", "VK_ERROR_FRAGMENTATION"}},
    {"vkAllocateDescriptorSets", {"VK_ERROR_OUT_OF_POOL_MEMORY", "VK_ERROR_FRAGMENTED_POOL"}},
    {"vkQueueSubmit", {"VK_ERROR_DEVICE_LOST", "VK_ERROR_OUT_OF_DEVICE_MEMORY"}},
    {"vkWaitForFences", {"VK_ERROR_DEVICE_LOST", "VK_ERROR_OUT_OF_HOST_MEMORY"}},
    {"vkCreateSwapchainKHR", {"VK_ERROR_SURFACE_LOST_KHR", "VK_ERROR_OUT_OF_DEVICE_MEMORY"}},
    {"vkAcquireNextImageKHR", {"VK_ERROR_DEVICE_LOST", "VK_ERROR_SURFACE_LOST_KHR"}},
    {"vkQueuePresentKHR", {"VK_ERROR_DEVICE_LOST", "VK_ERROR_OUT_OF_HOST_MEMORY"}},
};

bool outOfMemory(const std::string& result) {
    return result.find("OUT_OF") != std::string::npos || result.find("FRAGMENT") != std::string::npos;
}

// The calls that make a band's buffers and descriptor set (host/vulkan/device_scene.h): out of
// memory there, smaller bands are tried.
bool makesBandBuffers(const std::string& function) {
    return function != "vkCreateComputePipelines" && function != "vkQueueSubmit" &&
           function != "vkWaitForFences";
}

const std::string probing = "probing the device's loop limit";
const std::string sceneBuffers = "allocating the scene's buffers on the GPU";
const std::string bandBuffers = "allocating a band's buffers on the GPU";

// The operations a failure of `function` may name, after "while": the device's probe when it
// opens (host/vulkan/device_quirks.cpp) calls each function once first.
std::set<std::string> operationsOf(const std::string& function) {
    if (function == "vkCreateComputePipelines") return {probing, "compiling the trace kernel"};
    if (function == "vkQueueSubmit" || function == "vkWaitForFences")
        return {probing, "running the render on the GPU"};
    if (function == "vkCreateDescriptorPool" || function == "vkAllocateDescriptorSets")
        return {probing, bandBuffers};
    return {probing, sceneBuffers, bandBuffers};
}

// "raytrace: ... while OPERATION: advice" -> OPERATION.
std::string operationNamed(const std::string& message) {
    const std::size_t from = message.find(" while ");
    if (from == std::string::npos) return "(no operation)";
    return message.substr(from + 7, message.find(": ", from) - from - 7);
}

struct Layer {
    test::TemporaryDirectory directory;
    // The layer on, counting into a file here, failing `rule` if there is one; the pipeline
    // cache in a folder of its own. The loop-limit probe's remembered finding is removed, so
    // that every run probes and makes the very calls the counting run made.
    test::Environment environment(const std::string& rule = "") const {
        const std::filesystem::path cache = directory / "cache" / "raytrace";
        if (std::filesystem::exists(cache))
            for (const auto& entry : std::filesystem::directory_iterator(cache))
                if (entry.path().filename().string().starts_with("loop-probe-"))
                    std::filesystem::remove(entry.path());
        test::Environment environment{{"VK_ADD_LAYER_PATH", RT_FAULT_LAYER_DIR},
                                      {"VK_INSTANCE_LAYERS", "VK_LAYER_RT_fault_injection"},
                                      {"RT_FAULT_COUNT", (directory / "counts.txt").string()},
                                      {"XDG_CACHE_HOME", (directory / "cache").string()}};
        if (!rule.empty()) environment["RT_FAULT"] = rule;
        return environment;
    }
    // The count file: "vkQueueSubmit 1" a function, then "injected vkQueueSubmit 1 RESULT" a fault.
    std::map<std::string, int> counts() const {
        std::istringstream in(test::readText(directory / "counts.txt"));
        std::map<std::string, int> counted;
        std::string word, function;
        int calls = 0;
        while (in >> word)
            if (word == "injected") {
                std::string result;
                in >> function >> calls >> result;
                ++counted["injected " + function + " " + std::to_string(calls) + " " + result];
            } else if (in >> calls) {
                counted[word] = calls;
            }
        return counted;
    }
};

// A folder holding the small scene, where a run writes its output.
struct SceneFolder {
    SceneFolder() { test::writeText(scene(), smallScene()); }
    std::filesystem::path scene() const { return directory / "scene.txt"; }
    const std::filesystem::path& path() const { return directory.path(); }
    test::TemporaryDirectory directory;
};

std::vector<std::string> linesOf(const std::string& text) {
    std::vector<std::string> lines;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    return lines;
}

std::vector<std::string> filesIn(const std::filesystem::path& directory) {
    std::vector<std::string> names;
    for (const auto& entry : std::filesystem::directory_iterator(directory))
        names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

// A failed run: exit 1, one line naming the operation (and, through `advice`, what to do),
// nothing left beside the scene file.
void expectOneMessage(const test::ProcessResult& result, const std::string& what,
                      const std::string& operation, const std::string& advice,
                      const std::filesystem::path& folder) {
    EXPECT_EQ(result.exitCode, 1) << what << ": " << result.err;
    EXPECT_FALSE(result.signalled) << what;
    const std::vector<std::string> lines = linesOf(result.err);
    ASSERT_EQ(lines.size(), 1u) << what << ": " << result.err;
    EXPECT_TRUE(lines[0].starts_with("raytrace: ")) << what << ": " << lines[0];
    EXPECT_NE(lines[0].find(operation), std::string::npos) << what << ": " << lines[0];
    EXPECT_NE(lines[0].find(advice), std::string::npos) << what << ": " << lines[0];
    EXPECT_EQ(filesIn(folder), std::vector<std::string>{"scene.txt"}) << what;
}

struct HeadlessCase {
    std::string method;
    std::string function;
};

void PrintTo(const HeadlessCase& c, std::ostream* out) { *out << c.method << ", " << c.function; }

class FaultInjectionHeadless : public testing::TestWithParam<HeadlessCase> {};

TEST_P(FaultInjectionHeadless, EveryCallFailedEndsInOneMessageOrSmallerBands) {
    const auto& [method, function] = GetParam();
    const Layer layer;
    const SceneFolder reference;
    const std::vector<std::string> options{"--validate", "--stats", "--method", method};
    const auto run = [&](const std::filesystem::path& folder, const std::string& rule) {
        std::vector<std::string> arguments{(folder / "scene.txt").string(), (folder / "out.tga").string()};
        arguments.insert(arguments.end(), options.begin(), options.end());
        return test::runRaytrace(arguments, layer.environment(rule));
    };
    const test::ProcessResult counting = run(reference.path(), "");
    ASSERT_EQ(counting.exitCode, 0) << counting.err;
    ASSERT_EQ(counting.err, "");
    const std::string expected = test::readText(reference.path() / "out.tga");
    const int calls = layer.counts()[function];
    ASSERT_GT(calls, 0) << function << " is never called by a render";

    // What each fault ended in: "smaller bands", or the operation its one message named.
    std::map<std::string, int> outcomes;
    std::optional<int> firstBandCall;  // of `function`: the first that smaller bands got past
    for (const std::string& result : fittingResults.at(function))
        for (int n = 1; n <= calls; ++n) {
            const std::string rule = function + ":" + std::to_string(n) + ":" + result;
            const SceneFolder folder;
            const test::ProcessResult faulted = run(folder.path(), rule);
            EXPECT_EQ(layer.counts()["injected " + function + " " + std::to_string(n) + " " + result], 1)
                << rule << ": the layer did not fail that call";
            if (faulted.exitCode == 0) {
                ++outcomes["smaller bands"];
                if (!firstBandCall) firstBandCall = n;
                EXPECT_TRUE(outOfMemory(result) && makesBandBuffers(function)) << rule << " went unnoticed";
                EXPECT_EQ(faulted.err, "") << rule;
                EXPECT_NE(faulted.out.find("the device ran out of memory for a band of 32 rows: "
                                           "rendered on in bands of 16"),
                          std::string::npos) << rule << ": " << faulted.out;
                EXPECT_TRUE(test::readText(folder.path() / "out.tga") == expected) << rule << ": other bytes";
                continue;
            }
            expectOneMessage(faulted, rule, " while ", "--backend cpu", folder.path());
            const std::string operation = operationNamed(faulted.err);
            ++outcomes[operation];
            EXPECT_TRUE(operationsOf(function).contains(operation)) << rule << ": " << faulted.err;
            if (outOfMemory(result)) {
                EXPECT_NE(operation, bandBuffers) << rule << ": not tried in smaller bands";
            }
        }
    // Every operation that calls the function was reached (the probe's call, the scene's, ...).
    for (const std::string& operation : operationsOf(function))
        if (operation != bandBuffers || function == "vkMapMemory") {
            EXPECT_GT(outcomes[operation], 0) << function << ": no fault in " << operation;
        }
    if (makesBandBuffers(function)) {
        ASSERT_TRUE(firstBandCall) << function << ": no band got past a fault in smaller bands";
        // Memory that stays short from the band's first call on: every band size fails, down
        // to the smallest tried.
        for (const std::string& result : fittingResults.at(function)) {
            if (!outOfMemory(result)) continue;
            const std::string rule = function + ":" + std::to_string(*firstBandCall) + "+:" + result;
            const SceneFolder folder;
            expectOneMessage(run(folder.path(), rule), rule, bandBuffers + ", also in bands of 2 rows: ",
                             "--backend cpu", folder.path());
            ++outcomes["short from call " + std::to_string(*firstBandCall) + " on, bands down to 2 rows"];
        }
    }
    std::cout << method << ", " << function << ": " << calls << " calls;";
    for (const auto& [outcome, runs] : outcomes) std::cout << " " << outcome << ": " << runs << ";";
    std::cout << "\n";
}

std::vector<HeadlessCase> headlessCases() {
    std::vector<HeadlessCase> cases;
    for (const char* method : {"seed", "auto"})
        for (const char* function :
             {"vkAllocateMemory", "vkCreateBuffer", "vkMapMemory", "vkCreateComputePipelines",
              "vkCreateDescriptorPool", "vkAllocateDescriptorSets", "vkQueueSubmit", "vkWaitForFences"})
            cases.push_back({method, function});
    return cases;
}

INSTANTIATE_TEST_SUITE_P(Calls, FaultInjectionHeadless, testing::ValuesIn(headlessCases()),
                         [](const auto& info) { return info.param.method + "_" + info.param.function; });

// A band past the first runs short: the image goes on in smaller bands from there, and is
// still the very bytes of one render.
TEST(FaultInjectionBands, ABandShortOfMemoryMidImageGoesOnInSmallerBands) {
    const Layer layer;
    const SceneFolder folder;
    const auto run = [&](const std::string& output, const std::string& rule) {
        return test::runRaytrace({folder.scene().string(), (folder.path() / output).string(),
                                  "--validate", "--stats", "--band-rows", "8"},
                                 layer.environment(rule));
    };
    const test::ProcessResult counting = run("whole.tga", "");
    ASSERT_EQ(counting.exitCode, 0) << counting.err;
    ASSERT_NE(counting.out.find("bands     4 of at most 8 rows"), std::string::npos) << counting.out;
    // The last allocation is the last band's: 32 rows in bands of 8, the fourth one short.
    const std::string rule = "vkAllocateMemory:" + std::to_string(layer.counts()["vkAllocateMemory"]) +
                             ":VK_ERROR_OUT_OF_DEVICE_MEMORY";
    const test::ProcessResult faulted = run("banded.tga", rule);
    ASSERT_EQ(faulted.exitCode, 0) << faulted.err;
    EXPECT_EQ(faulted.err, "");
    EXPECT_NE(faulted.out.find("the device ran out of memory for a band of 8 rows: rendered on in "
                               "bands of 4"),
              std::string::npos) << faulted.out;
    EXPECT_NE(faulted.out.find("bands     5 of at most 8 rows"), std::string::npos) << faulted.out;
    EXPECT_TRUE(test::readText(folder.path() / "banded.tga") == test::readText(folder.path() / "whole.tga"));
}

// A device without shaderFloat64 (the layer hides it) cannot run robust's kernels that find
// primary hits again in double (a scene of 8 spheres or more): robust and auto trace every pixel
// of such a scene on the CPU twin instead, with a note and the CPU's very bytes, and no
// validation message (a kernel with Float64 on that device would raise one); the 3 spheres of
// the small scene stay on the device; double is refused; seed stays on the device.
TEST(FaultInjectionFeatures, WithoutFloat64RobustAndAutoRenderOnTheCpuTwin) {
    const Layer layer;
    const SceneFolder folder;
    const std::filesystem::path many = folder.path() / "many.txt";
    test::writeText(many, sceneText(randomScene({.seed = 5, .spheres = 12, .width = 32, .height = 24})));
    test::Environment environment = layer.environment();
    environment["RT_FAULT_NO_FLOAT64"] = "1";
    const std::string note = "robust's kernel (primary rays in double) needs shaderFloat64";
    for (const std::vector<std::string>& sampling : {std::vector<std::string>{"--spp", "1"},
                                                    std::vector<std::string>{"--spp", "adaptive"}})
        for (const std::string& method : {std::string("robust"), std::string("auto")}) {
            const std::string what = method + " " + sampling[1];
            const std::vector<std::string> options{"--method", method, sampling[0], sampling[1]};
            const auto run = [&](const std::string& output, const std::vector<std::string>& more,
                                 const test::Environment& env) {
                std::vector<std::string> arguments{many.string(), (folder.path() / output).string()};
                arguments.insert(arguments.end(), options.begin(), options.end());
                arguments.insert(arguments.end(), more.begin(), more.end());
                return test::runRaytrace(arguments, env);
            };
            const test::ProcessResult gpu = run("gpu.tga", {"--validate", "--stats"}, environment);
            ASSERT_EQ(gpu.exitCode, 0) << what << ": " << gpu.err;
            EXPECT_EQ(gpu.err, "") << what;
            EXPECT_NE(gpu.out.find(note), std::string::npos) << what << ": " << gpu.out;
            ASSERT_EQ(run("cpu.tga", {"--backend", "cpu"}, {}).exitCode, 0) << what;
            EXPECT_TRUE(test::readText(folder.path() / "gpu.tga") ==
                        test::readText(folder.path() / "cpu.tga"))
                << what << ": other bytes than the CPU's";
        }
    // The small scene: auto and seed on the device, robust's kernel without the work in double;
    // auto's few pixels in double go to the CPU for want of shaderFloat64 (13 of them), seed
    // says no word of it; double refused.
    const auto small = [&](const std::string& method) {
        return test::runRaytrace({folder.scene().string(), (folder.path() / "small.tga").string(),
                                  "--method", method, "--validate", "--stats"},
                                 environment);
    };
    for (const std::string& method : {std::string("auto"), std::string("seed")}) {
        const test::ProcessResult onDevice = small(method);
        EXPECT_EQ(onDevice.exitCode, 0) << method << ": " << onDevice.err;
        EXPECT_EQ(onDevice.err, "") << method;
        EXPECT_EQ(onDevice.out.find(note), std::string::npos) << method << ": " << onDevice.out;
        EXPECT_EQ(onDevice.out.find("shaderFloat64") != std::string::npos, method == "auto")
            << method << ": " << onDevice.out;
    }
    const test::ProcessResult refused = small("double");
    EXPECT_EQ(refused.exitCode, 2);  // bad input: host/base/exit_code.h
    EXPECT_NE(refused.err.find("--method double needs shaderFloat64"), std::string::npos)
        << refused.err;
}

#if RT_HAS_PREVIEW

// An X server, the layer and the small scene: what a preview under faults runs on.
struct PreviewRun {
    test::Environment environment(const std::string& rule) const {
        test::Environment environment = layer.environment(rule);
        environment.merge(x.environment());
        return environment;
    }
    const test::Xvfb x;
    const Layer layer;
    const SceneFolder folder;
};

// The preview's own calls: the swapchain's creation, each frame's acquire and present.
class FaultInjectionPreview : public testing::TestWithParam<std::string> {};

TEST_P(FaultInjectionPreview, EveryCallFailedEndsInOneMessage) {
    const std::string function = GetParam();
    const PreviewRun preview;
    const Layer& layer = preview.layer;
    const auto run = [&](const std::string& rule) {
        return test::runRaytrace(
            {preview.folder.scene().string(), "--preview", "--frames", "2", "--validate"},
            preview.environment(rule));
    };
    const test::ProcessResult counting = run("");
    ASSERT_EQ(counting.exitCode, 0) << counting.err;
    ASSERT_EQ(counting.err, "");
    const int calls = layer.counts()[function];
    ASSERT_GT(calls, 0) << function << " is never called by the preview";
    for (const std::string& result : fittingResults.at(function))
        for (int n = 1; n <= calls; ++n) {
            const std::string rule = function + ":" + std::to_string(n) + ":" + result;
            // --frames: no one to press a key, so a lost device fails the run too.
            expectOneMessage(run(rule), rule, "while presenting the preview: ", "--backend cpu",
                             preview.folder.path());
            EXPECT_EQ(layer.counts()["injected " + function + " " + std::to_string(n) + " " + result], 1)
                << rule;
        }
    std::cout << "preview, " << function << ": " << calls << " calls, "
              << calls * fittingResults.at(function).size() << " faults injected, each one message\n";
}

INSTANTIATE_TEST_SUITE_P(Calls, FaultInjectionPreview,
                         testing::Values("vkCreateSwapchainKHR", "vkAcquireNextImageKHR",
                                         "vkQueuePresentKHR"));

// A lost GPU in a preview someone is looking at: the window stays and says so; B renders on
// the CPU and R on the GPU again, each on a new device (the window presents through one), and
// the window then holds the render's bytes. The preview quits cleanly, with one message.
class FaultInjectionPreviewLost : public testing::TestWithParam<std::string> {};

TEST_P(FaultInjectionPreviewLost, TheWindowStaysAndBOrRRendersAgain) {
    const std::string key = GetParam();
    const PreviewRun run;
    const Image expected = test::render(test::gpu(), loadScene(run.folder.scene()), Method::automatic);
    test::Process preview(test::raytraceCommand({run.folder.scene().string(), "--preview", "--validate"}),
                          run.environment("vkQueuePresentKHR:1:VK_ERROR_DEVICE_LOST"));
    std::optional<test::XWindow> window;
    ASSERT_TRUE(test::waitUntil([&] { return (window = test::XWindow::find(run.x)) || !preview.running(); }));
    ASSERT_TRUE(window) << preview.err();
    EXPECT_TRUE(test::waitUntil([&] {
        return window->title().starts_with("scene.txt | GPU lost: B for the CPU, R to retry | auto | gpu | 1 spp");
    })) << window->title();
    window->key(key);
    const std::string after = key == "b" ? "scene.txt | auto | cpu | 1 spp | " : "scene.txt | auto | gpu | 1 spp | ";
    EXPECT_TRUE(test::waitUntil([&] {
        const std::string title = window->title();
        return title.starts_with(after) && title.ends_with(" ms");
    })) << window->title();
    EXPECT_TRUE(test::waitUntil([&] { return window->screenshot() == expected; }))
        << "the window does not hold the render";
    window->press("q");
    ASSERT_TRUE(test::waitUntil([&] { return !preview.running(); }));
    const test::ProcessResult result = preview.wait();
    EXPECT_EQ(result.exitCode, 0) << result.err;
    const std::vector<std::string> lines = linesOf(result.err);
    ASSERT_EQ(lines.size(), 1u) << result.err;
    EXPECT_EQ(lines[0], "raytrace: the GPU was lost (VK_ERROR_DEVICE_LOST) while presenting the "
                        "preview: the window stays; B renders on the CPU, R tries the GPU again");
    EXPECT_EQ(run.layer.counts()["injected vkQueuePresentKHR 1 VK_ERROR_DEVICE_LOST"], 1);
}

INSTANTIATE_TEST_SUITE_P(Keys, FaultInjectionPreviewLost, testing::Values("b", "r"));

#endif

}  // namespace
}  // namespace rt
