// Faults around the renderer, each made for real and each checked the same way: the exit code,
// a message that says what went wrong, and nothing left behind: no output, no temporary file,
// and an existing output exactly as it was (host/cli/main.cpp, host/image/atomic_file.cpp,
// host/image/temporary_files.cpp). The tests run as root here, where permissions stop
// nothing; how each fault is made despite that is said where it is made.
#include "scene/random_scene.h"
#include "scene/scene_text.h"
#include "support.h"

#include <gtest/gtest.h>

#include <csignal>
#include <fstream>
#include <unistd.h>

namespace rt {
namespace {

using test::runRaytrace;
using test::runRaytraceThrough;

const std::string defaultScene = (test::sourceDirectory() / "scenes/codermind.txt").string();
const std::string goodOldImage = "a good old image";

std::map<std::string, std::string> contents(const std::filesystem::path& directory) {
    std::map<std::string, std::string> files;
    for (const auto& entry : std::filesystem::directory_iterator(directory))
        files[entry.path().filename().string()] =
            entry.is_regular_file() ? test::readText(entry.path()) : "(not a file)";
    return files;
}

// A folder with an existing output in it, to check that a failed run leaves it as it was.
class OutputFolder {
public:
    OutputFolder() { test::writeText(output(), goodOldImage); }
    std::filesystem::path output(const std::string& extension = ".tga") const {
        return directory_ / ("out" + extension);
    }
    const std::filesystem::path& path() const { return directory_.path(); }
    std::filesystem::path operator/(const std::string& name) const { return directory_ / name; }
    // The same files with the same bytes as at the start: the old output, no temporary.
    void expectUntouched(const std::map<std::string, std::string>& others = {}) const {
        std::map<std::string, std::string> expected = others;
        expected["out.tga"] = goodOldImage;
        EXPECT_EQ(contents(path()), expected);
    }

private:
    test::TemporaryDirectory directory_;
};

void expectFailure(const test::ProcessResult& result, int exitCode, const std::string& message) {
    EXPECT_EQ(result.exitCode, exitCode) << result.err;
    EXPECT_FALSE(result.signalled);
    EXPECT_NE(result.err.find(message), std::string::npos) << result.err;
}

bool isRoot() { return ::geteuid() == 0; }

// Runs the program as user nobody: for root, the one way to be refused by permissions.
const std::vector<std::string> asNobody{"setpriv", "--reuid=65534", "--regid=65534",
                                        "--clear-groups"};

// ---- The output path -------------------------------------------------------------------

TEST(CliFaults, OutputDirectoryMissing) {
    const OutputFolder folder;
    const auto out = folder / "no/such/folder/out.tga";
    expectFailure(runRaytrace({defaultScene, out.string(), "--backend", "cpu"}), 1,
                  out.string() + ": cannot create a file in its directory: No such file or directory");
    folder.expectUntouched();
}

TEST(CliFaults, OutputDirectoryIsAFile) {
    const OutputFolder folder;
    test::writeText(folder / "file", "text");
    const auto out = folder / "file/out.tga";
    expectFailure(runRaytrace({defaultScene, out.string(), "--backend", "cpu"}), 1,
                  ": cannot create a file in its directory: Not a directory");
    folder.expectUntouched({{"file", "text"}});
}

// Not writable: for root, a folder of root's that the program, run as nobody, may not write
// in; for anyone else, a folder without write permission.
TEST(CliFaults, OutputDirectoryNotWritable) {
    const OutputFolder folder;
    std::filesystem::permissions(folder.path(), std::filesystem::perms(0755));
    std::vector<std::string> wrapper;
    if (isRoot())
        wrapper = asNobody;
    else
        std::filesystem::permissions(folder.path(), std::filesystem::perms(0555));
    const auto result =
        runRaytraceThrough(wrapper, {defaultScene, folder.output().string(), "--backend", "cpu"});
    std::filesystem::permissions(folder.path(), std::filesystem::perms(0700));
    expectFailure(result, 1, ": cannot create a file in its directory: Permission denied");
    folder.expectUntouched();
}

// A folder in which the kernel lets no one, root included, create a file.
TEST(CliFaults, OutputDirectoryWhereNoFileCanBeCreated) {
    expectFailure(runRaytrace({defaultScene, "/proc/out.tga", "--backend", "cpu"}), 1,
                  "/proc/out.tga: cannot create a file in its directory");
    EXPECT_FALSE(std::filesystem::exists("/proc/out.tga"));
}

// A file system mounted read-only, in a mount namespace of the program's own (unshare needs
// CAP_SYS_ADMIN, which root has here; elsewhere this one fault cannot be made and says so).
TEST(CliFaults, OutputOnAReadOnlyFileSystem) {
    const OutputFolder folder;
    const std::string mount = "mount -t tmpfs -o ro none " + folder.path().string() +
                              " && exec \"$0\" \"$@\"";
    const std::vector<std::string> wrapper{"unshare", "--mount", "/bin/sh", "-c", mount};
    const auto probe = runRaytraceThrough(wrapper, {"--help"});
    if (probe.exitCode != 0) GTEST_SKIP() << "no mount namespace can be made here: " << probe.err;
    expectFailure(
        runRaytraceThrough(wrapper, {defaultScene, folder.output().string(), "--backend", "cpu"}), 1,
        ": cannot create a file in its directory: Read-only file system");
    folder.expectUntouched();
}

TEST(CliFaults, OutputPathIsADirectory) {
    const OutputFolder folder;
    std::filesystem::create_directory(folder / "image.tga");
    expectFailure(runRaytrace({defaultScene, (folder / "image.tga").string(), "--backend", "cpu"}),
                  1, "image.tga: is a directory, cannot write the image there");
    folder.expectUntouched({{"image.tga", "(not a file)"}});
}

// ---- The disk fills during the write -----------------------------------------------------

// `ulimit -f 100` (dash counts 512-byte blocks: 51 200 bytes) is far below a 640 x 480 image,
// so write() fails with EFBIG part of the way through (the program ignores SIGXFSZ).
class CliDiskFull : public testing::TestWithParam<std::vector<std::string>> {};

TEST_P(CliDiskFull, FailsWithoutOutputOrTemporaryFile) {
    const OutputFolder folder;
    const std::string extension = GetParam()[0];
    std::vector<std::string> arguments{defaultScene, folder.output(extension).string()};
    arguments.insert(arguments.end(), GetParam().begin() + 1, GetParam().end());
    expectFailure(runRaytraceThrough({"/bin/sh", "-c", "ulimit -f 100 && exec \"$0\" \"$@\""},
                                     arguments),
                  1, ": cannot write: File too large");
    folder.expectUntouched();
}

INSTANTIATE_TEST_SUITE_P(Writers, CliDiskFull,
                         testing::Values(std::vector<std::string>{".tga", "--backend", "cpu"},
                                         std::vector<std::string>{".png", "--backend", "cpu"},
                                         std::vector<std::string>{".tga", "--validate"}),
                         [](const auto& info) {
                             return std::string(info.param[0] == ".tga" ? "tga" : "png") +
                                    (info.param[1] == "--validate" ? "Gpu" : "Cpu");
                         });

// ---- Signals during a long render --------------------------------------------------------

// Renders for many seconds on lavapipe or the CPU: 2048 x 2048 pixels, 400 spheres.
std::filesystem::path writeLongScene(const std::filesystem::path& directory) {
    const auto path = directory / "long.txt";
    test::writeText(path, sceneText(randomScene({.seed = 7, .spheres = 400, .width = 2048,
                                                 .height = 2048, .lights = 3})));
    return path;
}

// Waits until the run has created its temporary file and is rendering: more than one thread
// (lavapipe's or the CPU backend's workers).
void waitUntilRendering(const test::Process& process, const std::filesystem::path& directory,
                        std::size_t filesBefore) {
    const std::filesystem::path tasks = "/proc/" + std::to_string(process.pid()) + "/task";
    ASSERT_TRUE(test::waitUntil([&] {
        std::error_code ignored;
        return contents(directory).size() > filesBefore &&
               std::distance(std::filesystem::directory_iterator(tasks, ignored), {}) > 1;
    })) << "the render did not start";
}

struct SignalCase {
    int signal;
    std::string backend;
};

class CliSignal : public testing::TestWithParam<SignalCase> {};

TEST_P(CliSignal, LeavesNoOutputNoTemporaryAndExitsWith128PlusTheSignal) {
    const OutputFolder folder;
    const auto scene = writeLongScene(folder.path());
    const std::string sceneText = test::readText(scene);
    test::Process process(test::raytraceCommand(
        {scene.string(), folder.output().string(), "--backend", GetParam().backend}));
    waitUntilRendering(process, folder.path(), 2);
    ASSERT_EQ(::kill(process.pid(), GetParam().signal), 0);
    const auto result = process.wait();
    EXPECT_EQ(result.exitCode, 128 + GetParam().signal) << result.err;
    EXPECT_FALSE(result.signalled) << "the handler did not run";
    folder.expectUntouched({{"long.txt", sceneText}});
}

INSTANTIATE_TEST_SUITE_P(Signals, CliSignal,
                         testing::Values(SignalCase{SIGINT, "gpu"}, SignalCase{SIGTERM, "gpu"},
                                         SignalCase{SIGINT, "cpu"}, SignalCase{SIGTERM, "cpu"},
                                         SignalCase{SIGHUP, "cpu"}),
                         [](const auto& info) {
                             return std::string(sigabbrev_np(info.param.signal)) + info.param.backend;
                         });

// ---- Memory --------------------------------------------------------------------------------

std::filesystem::path writeSizedScene(const std::filesystem::path& directory, int width, int height) {
    const auto path = directory / "sized.txt";
    test::writeText(path, "Scene { Version.Major = 1; Version.Minor = 0;\n"
                          "Image.Width = " + std::to_string(width) + "; Image.Height = " +
                              std::to_string(height) + ";\n"
                          "NumberOfMaterials = 1; NumberOfSpheres = 1; }\n"
                          "Material0 { Diffuse = 1; }\nSphere0 { Center = 100, 100, 0; Size = 50; }\n");
    return path;
}

// The limit is checked before anything is rendered: refused at once, as bad input.
TEST(CliFaults, RefusesARenderLargerThanTheMemoryAllowed) {
    const OutputFolder folder;
    const auto scene = writeSizedScene(folder.path(), 65535, 65535);
    const std::string text = test::readText(scene);
    // In one band: 65535 * 65535 * 3 image bytes and as many flag bytes, 1 MiB of TGA chunk,
    // 16 MiB of GPU tile and 512 KiB of its list of workgroups, 128 bytes of scene and 96 of
    // its boxes (too many cells for a cover of the background).
    expectFailure(runRaytrace({scene.string(), folder.output().string(), "--max-memory", "4G",
                               "--band-rows", "65535"}),
                  2,
                  "sized.txt:2: the 65535 x 65535 image needs about 16 GiB (17197695204 bytes) to "
                  "render and write as TGA, more than --max-memory 4.0 GiB allows");
    // Streamed in its default bands of 256 rows (16 Mi pixels) it needs a band's worth: 4 bytes a
    // pixel of the band, the 16 MiB tile and its list, and the 1 MiB chunk.
    expectFailure(runRaytrace({scene.string(), folder.output().string(), "--max-memory", "64M"}), 2,
                  "sized.txt:2: the 65535 x 65535 image needs about 81 MiB (85458144 bytes) to "
                  "render and write as TGA, more than --max-memory 64 MiB allows");
    folder.expectUntouched({{"sized.txt", text}});
    expectFailure(runRaytrace({defaultScene, folder.output().string(), "--max-memory", "1M"}), 2,
                  "codermind.txt:5: the 640 x 480 image needs about 3.4 MiB");
    // Adaptive sampling also keeps the GPU's running sums and the refine pass's copy and list.
    expectFailure(runRaytrace({defaultScene, folder.output().string(), "--max-memory", "20M",
                               "--spp", "adaptive"}),
                  2, "codermind.txt:5: the 640 x 480 image needs about 36 MiB");
    folder.expectUntouched({{"sized.txt", text}});
}

// Out of memory for real: `ulimit -v` 2 GiB of address space, a 30000 x 30000 image (2.7 GB)
// in one band, and --max-memory raised so that the program tries. AddressSanitizer reserves terabytes of
// address space at start and aborts instead of throwing std::bad_alloc, so under the asan
// preset this runs only in the default build.
class CliOutOfMemory : public testing::TestWithParam<std::string> {};

TEST_P(CliOutOfMemory, SaysHowMuchItAskedFor) {
#if defined(__SANITIZE_ADDRESS__)
    GTEST_SKIP() << "ulimit -v cannot run an ASan build; the default build runs this test";
#endif
    const OutputFolder folder;
    const auto scene = writeSizedScene(folder.path(), 30000, 30000);
    const std::string text = test::readText(scene);
    expectFailure(runRaytraceThrough({"/bin/sh", "-c", "ulimit -v 2097152 && exec \"$0\" \"$@\""},
                                     {scene.string(), folder.output().string(), "--backend",
                                      GetParam(), "--max-memory", "1T", "--band-rows", "30000"}),
                  1, "out of memory: the 30000 x 30000 image needs 2700000000 bytes");
    folder.expectUntouched({{"sized.txt", text}});
}

INSTANTIATE_TEST_SUITE_P(Backends, CliOutOfMemory, testing::Values("cpu", "gpu"));

// ---- No Vulkan driver ----------------------------------------------------------------------

class CliNoDriver : public testing::TestWithParam<std::string> {};

// VK_DRIVER_FILES naming a file that is missing, or one that is not a driver manifest (for
// which the loader says "out of host memory").
TEST_P(CliNoDriver, TheGpuFailsClearlyAndTheCpuStillWorks) {
    const OutputFolder folder;
    test::writeText(folder / "not-a-driver.json", "{ this is not json");
    const bool missing = GetParam() == "missing";
    const std::string driverFiles =
        missing ? "/nonexistent.json" : (folder / "not-a-driver.json").string();
    const std::map<std::string, std::string> noDriver{{"VK_DRIVER_FILES", driverFiles}};
    for (const std::vector<std::string>& arguments :
         {std::vector<std::string>{defaultScene, folder.output().string()},
          std::vector<std::string>{"--list-devices"}}) {
        const auto gpu = runRaytrace(arguments, noDriver);
        expectFailure(gpu, 1,
                      missing ? "no Vulkan driver found"
                              : "which the Vulkan loader also reports for a driver manifest it "
                                "cannot parse (is VK_DRIVER_FILES right?)");
        EXPECT_NE(gpu.err.find("--backend cpu"), std::string::npos) << gpu.err;
    }
    folder.expectUntouched({{"not-a-driver.json", "{ this is not json"}});
    const auto cpu =
        runRaytrace({defaultScene, folder.output().string(), "--backend", "cpu"}, noDriver);
    EXPECT_EQ(cpu.exitCode, 0) << cpu.err;
    EXPECT_NE(test::readText(folder.output()), goodOldImage);
}

INSTANTIATE_TEST_SUITE_P(Manifests, CliNoDriver, testing::Values("missing", "garbage"));

// ---- The scene path ------------------------------------------------------------------------

TEST(CliFaults, RefusesASceneThatIsADirectoryUnreadableOrBinary) {
    const std::string pngSignature("\x89PNG\r\n\x1A\n\0\0\0\rIHDR", 16);
    const OutputFolder folder;
    std::filesystem::create_directory(folder / "dir.txt");
    test::writeText(folder / "binary.txt", pngSignature);
    test::writeText(folder / "secret.txt", test::readText(defaultScene));
    std::filesystem::permissions(folder / "secret.txt", std::filesystem::perms(0600));
    const std::string out = folder.output().string();
    expectFailure(runRaytrace({(folder / "dir.txt").string(), out}), 2,
                  "dir.txt: is a directory, not a scene file");
    expectFailure(runRaytrace({(folder / "binary.txt").string(), out}), 2,
                  "binary.txt:2: contains control character 0x1A");
    expectFailure(runRaytrace({"/dev/zero", out}), 2,
                  "/dev/zero:1: contains a NUL byte: not a scene text file");
    // Unreadable: nobody may not read root's 0600 file (for anyone else: a 0000 file).
    std::vector<std::string> wrapper;
    if (isRoot()) {
        wrapper = asNobody;
        std::filesystem::permissions(folder.path(), std::filesystem::perms(0777));
    } else {
        std::filesystem::permissions(folder / "secret.txt", std::filesystem::perms(0));
    }
    expectFailure(
        runRaytraceThrough(wrapper, {(folder / "secret.txt").string(), out, "--backend", "cpu"}), 2, "secret.txt: cannot be opened: Permission denied");
    std::filesystem::permissions(folder.path(), std::filesystem::perms(0700));
    std::filesystem::permissions(folder / "secret.txt", std::filesystem::perms(0600));
    folder.expectUntouched({{"dir.txt", "(not a file)"},
                            {"binary.txt", pngSignature},
                            {"secret.txt", test::readText(defaultScene)}});
}

}  // namespace
}  // namespace rt
