// cmake/install.cmake: what `cmake --install` puts where, and the .deb cpack makes of it,
// done for real from this build folder into temporary ones.
#include "image/read_image.h"
#include "scene/parse.h"
#include "support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <sstream>

namespace rt {
namespace {

const std::filesystem::path buildDirectory = RT_BUILD_DIR;

std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> result;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) result.push_back(line);
    return result;
}

bool contains(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

TEST(Install, IntoAPrefixRendersAnInstalledSceneWithTheInstalledProgram) {
    const test::TemporaryDirectory prefix;
    const auto install = test::runProgram(
        RT_CMAKE_COMMAND, {"--install", buildDirectory.string(), "--prefix", prefix.path().string()});
    ASSERT_EQ(install.exitCode, 0) << install.out << install.err;
    for (const char* file :
         {"bin/raytrace", "bin/raytrace-accuracy", "bin/raytrace-bench",
          "share/raytrace/scenes/codermind.txt", "share/raytrace/scenes/stress/grazing.txt",
          "share/doc/raytrace/README.md", "share/doc/raytrace/docs/accuracy.md",
          "share/bash-completion/completions/raytrace"})
        EXPECT_TRUE(std::filesystem::exists(prefix / file)) << file;
    if (RT_HAS_MAN_PAGE) {  // a build without help2man makes none
        EXPECT_GT(std::filesystem::file_size(prefix / "share/man/man1/raytrace.1.gz"), 500u);
    }

    const auto scene = prefix / "share/raytrace/scenes/codermind.txt";
    const auto out = prefix / "out.png";
    const auto render = test::runProgram((prefix / "bin/raytrace").string(),
                                         {scene.string(), out.string(), "--validate"});
    ASSERT_EQ(render.exitCode, 0) << render.err;
    EXPECT_EQ(readImage(out), test::render(test::cpu(), loadScene(scene), Method::automatic));
}

// The installed completion script, in bash with bash-completion loaded, completes the words
// --backend takes and OUTPUT's image names.
TEST(Install, TheBashCompletionCompletesOptionValuesAndImageNames) {
    const test::TemporaryDirectory directory;
    test::writeText(directory / "a.png", "");
    test::writeText(directory / "b.tga", "");
    test::writeText(directory / "c.txt", "");
    const std::string script =
        "source /usr/share/bash-completion/bash_completion && source '" +
        (test::sourceDirectory() / "completions/raytrace.bash").string() + "' && cd '" +
        directory.path().string() +
        "' && complete() { COMP_WORDS=(\"$@\"); COMP_CWORD=$(($# - 1)); COMPREPLY=(); "
        "_raytrace; echo \"${COMPREPLY[*]}\"; } && complete raytrace --backend '' && "
        "complete raytrace --accel '' && complete raytrace '' && complete raytrace c.txt ''";
    const auto result = test::runProgram("/bin/bash", {"-c", script});
    ASSERT_EQ(result.exitCode, 0) << result.err;
    EXPECT_EQ(lines(result.out),
              (std::vector<std::string>{"gpu cpu", "auto none bvh cells", "c.txt", "a.png b.tga"}))
        << result.out;
}

// The .deb: its control fields, and files where Debian keeps them. raytrace-bench is left out
// (README: Installing).
TEST(Install, TheDebHasRuntimeDependsAndTheProgramsScenesDocsAndManPage) {
    const test::TemporaryDirectory directory;
    const auto pack = test::runProgram(
        RT_CPACK_COMMAND, {"--config", (buildDirectory / "CPackConfig.cmake").string(), "-G", "DEB",
                           "-B", directory.path().string()});
    ASSERT_EQ(pack.exitCode, 0) << pack.out << pack.err;
    const auto deb = directory / "raytrace_" RT_PROJECT_VERSION "_amd64.deb";
    ASSERT_TRUE(std::filesystem::exists(deb)) << pack.out;

    const auto info = test::runProgram("/usr/bin/dpkg-deb", {"-I", deb.string()});
    ASSERT_EQ(info.exitCode, 0) << info.err;
    std::map<std::string, std::string> fields;
    for (const std::string& line : lines(info.out)) {
        const std::size_t colon = line.find(": ");
        if (line.starts_with(" ") && !line.starts_with("  ") && colon != std::string::npos)
            fields[line.substr(1, colon - 1)] = line.substr(colon + 2);
    }
    EXPECT_EQ(fields["Package"], "raytrace");
    EXPECT_EQ(fields["Version"], RT_PROJECT_VERSION);
    EXPECT_EQ(fields["Architecture"], "amd64");
    EXPECT_EQ(fields["Recommends"], "mesa-vulkan-drivers");
    const std::string depends = fields["Depends"];
    for (const char* library : {"libvulkan1", "libc6", "libstdc++6", "libgcc-s1"})
        EXPECT_TRUE(contains(depends, library)) << library << " in " << depends;
    if (RT_HAS_PREVIEW) {
        EXPECT_TRUE(contains(depends, "libglfw3")) << depends;
    }
    // Run-time libraries only: no -dev package, and not the driver (a Recommends).
    EXPECT_FALSE(contains(depends, "-dev")) << depends;
    EXPECT_FALSE(contains(depends, "mesa")) << depends;
    EXPECT_FALSE(contains(depends, "embree")) << depends;

    const auto list = test::runProgram("/usr/bin/dpkg-deb", {"-c", deb.string()});
    ASSERT_EQ(list.exitCode, 0) << list.err;
    std::vector<std::string> paths;
    for (const std::string& line : lines(list.out)) paths.push_back(line.substr(line.rfind(' ') + 1));
    const auto has = [&](const std::string& path) {
        return std::ranges::find(paths, path) != paths.end();
    };
    for (const char* path :
         {"./usr/bin/raytrace", "./usr/bin/raytrace-accuracy",
          "./usr/share/raytrace/scenes/codermind.txt",
          "./usr/share/raytrace/scenes/stress/hall-of-mirrors-1.0.txt",
          "./usr/share/doc/raytrace/README.md", "./usr/share/bash-completion/completions/raytrace"})
        EXPECT_TRUE(has(path)) << path << "\n" << list.out;
    if (RT_HAS_MAN_PAGE) {
        EXPECT_TRUE(has("./usr/share/man/man1/raytrace.1.gz")) << list.out;
    }
    EXPECT_FALSE(has("./usr/bin/raytrace-bench")) << list.out;
}

}  // namespace
}  // namespace rt
