// The scene-file parser: one small scene per rule of the format, and the exact message of
// every refusal (file, line, section, problem).
#include "scene/parse.h"
#include "support.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace {

using Strings = std::vector<std::string>;

// The minimal valid scene, one section a line, so that messages about it name these lines:
//   1 Scene, 2 Material0, 3 Sphere0, 4 Light0, 5... whatever append() adds.
// Each test changes only what it is about.
class SceneText {
public:
    // Sets `key` in `section` (added at the end if absent), replacing any earlier value.
    SceneText& set(const std::string& section, const std::string& key, const std::string& value) {
        auto& entries = sectionNamed(section);
        for (auto& entry : entries) {
            if (entry.first == key) {
                entry.second = value;
                return *this;
            }
        }
        entries.emplace_back(key, value);
        return *this;
    }
    SceneText& remove(const std::string& section, const std::string& key) {
        std::erase_if(sectionNamed(section), [&](const auto& entry) { return entry.first == key; });
        return *this;
    }
    SceneText& removeSection(const std::string& section) {
        std::erase_if(sections_, [&](const auto& s) { return s.first == section; });
        return *this;
    }
    SceneText& append(const std::string& text) {
        extra_ += text;
        return *this;
    }
    std::string str() const {
        std::string text;
        for (const auto& [name, entries] : sections_) {
            text += name + " {";
            for (const auto& [key, value] : entries) text += " " + key + " = " + value + ";";
            text += " }\n";
        }
        return text + extra_;
    }

private:
    using Entries = std::vector<std::pair<std::string, std::string>>;
    Entries& sectionNamed(const std::string& name) {
        for (auto& section : sections_) {
            if (section.first == name) return section.second;
        }
        return sections_.emplace_back(name, Entries{}).second;
    }

    std::vector<std::pair<std::string, Entries>> sections_ = {
        {"Scene",
         {{"Version.Major", "1"},
          {"Version.Minor", "0"},
          {"NumberOfMaterials", "1"},
          {"NumberOfSpheres", "1"},
          {"NumberOfLights", "1"}}},
        {"Material0", {{"Diffuse", "1, 0.5, 0"}, {"Reflection", "0.25"}}},
        {"Sphere0", {{"Center", "1, 2, 3"}, {"Size", "4"}, {"Material.Id", "0"}}},
        {"Light0", {{"Position", "5, 6, 7"}, {"Intensity", "1"}}},
    };
    std::string extra_;
};

rt::Scene parse(const std::string& text) {
    rt::test::addToFuzzCorpus(text);
    return rt::parseScene(text, "scene.txt");
}
rt::Scene parse(const SceneText& text) { return parse(text.str()); }

// The InputError message `run` throws, or "(accepted)".
template <class Run>
std::string refusalOf(Run run) {
    try {
        run();
    } catch (const rt::InputError& error) {
        return error.what();
    }
    return "(accepted)";
}

std::string refusal(const std::string& text) {
    return refusalOf([&] { parse(text); });
}
std::string refusal(const SceneText& text) { return refusal(text.str()); }

// `value` as the radius of Sphere0 (line 3), to try number syntax.
double radius(const std::string& value) {
    return parse(SceneText().set("Sphere0", "Size", value)).spheres[0].radius;
}
std::string radiusRefusal(const std::string& value) {
    return refusal(SceneText().set("Sphere0", "Size", value));
}

// A file in a fresh temporary folder, removed at the end of the test.
class TempFile {
public:
    explicit TempFile(const std::string& content, const std::string& name = "scene.txt") {
        const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
        std::string unique = test->name() + ("_" + std::to_string(std::random_device{}()));
        folder_ = std::filesystem::temp_directory_path() / ("parse_test_" + unique);
        std::filesystem::create_directories(folder_);
        path_ = folder_ / name;
        std::ofstream(path_, std::ios::binary) << content;
    }
    ~TempFile() { std::filesystem::remove_all(folder_); }
    const std::filesystem::path& path() const { return path_; }
    const std::filesystem::path& folder() const { return folder_; }

private:
    std::filesystem::path folder_, path_;
};

// ---- The default scene and the minimal one --------------------------------------------

TEST(ParseScene, ReadsTheDefaultScene) {
    rt::Scene scene = rt::loadScene(RT_SOURCE_DIR "/scenes/codermind.txt");
    EXPECT_EQ(scene.source, RT_SOURCE_DIR "/scenes/codermind.txt");
    EXPECT_EQ(scene.width, 640);
    EXPECT_EQ(scene.height, 480);
    ASSERT_EQ(scene.materials.size(), 3u);
    ASSERT_EQ(scene.spheres.size(), 3u);
    ASSERT_EQ(scene.lights.size(), 2u);
    EXPECT_EQ(scene.materials[0].diffuse, glm::dvec3(1, 1, 0));
    EXPECT_EQ(scene.materials[1].diffuse, glm::dvec3(0, 1, 1));
    EXPECT_EQ(scene.materials[2].diffuse, glm::dvec3(1, 0, 1));
    for (const rt::Material& material : scene.materials) EXPECT_EQ(material.reflection, 0.5);
    EXPECT_EQ(scene.spheres[0].center, glm::dvec3(233, 290, 0));
    EXPECT_EQ(scene.spheres[1].center, glm::dvec3(407, 290, 0));
    EXPECT_EQ(scene.spheres[2].center, glm::dvec3(320, 140, 0));
    for (std::uint32_t i = 0; i < 3; ++i) {
        EXPECT_EQ(scene.spheres[i].radius, 100.0);
        EXPECT_EQ(scene.spheres[i].materialId, i);
    }
    EXPECT_EQ(scene.lights[0].position, glm::dvec3(0, 240, -100));
    EXPECT_EQ(scene.lights[0].intensity, glm::dvec3(1, 1, 1));
    EXPECT_EQ(scene.lights[1].position, glm::dvec3(640, 240, -10000));
    EXPECT_EQ(scene.lights[1].intensity, glm::dvec3(0.6, 0.7, 1.0));
    EXPECT_EQ(scene.materials[0].line, 11);
    EXPECT_EQ(scene.spheres[2].line, 16);
    EXPECT_EQ(scene.lights[1].line, 18);
    EXPECT_EQ(scene.warnings, Strings{});
}

TEST(ParseScene, ReadsTheMinimalSceneWithItsDefaults) {
    rt::Scene scene = parse(SceneText().remove("Sphere0", "Material.Id"));
    EXPECT_EQ(scene.source, "scene.txt");
    EXPECT_EQ(scene.width, 640);
    EXPECT_EQ(scene.height, 480);
    ASSERT_EQ(scene.materials.size(), 1u);
    EXPECT_EQ(scene.materials[0].diffuse, glm::dvec3(1, 0.5, 0));
    EXPECT_EQ(scene.materials[0].reflection, 0.25);
    EXPECT_EQ(scene.materials[0].line, 2);
    ASSERT_EQ(scene.spheres.size(), 1u);
    EXPECT_EQ(scene.spheres[0].center, glm::dvec3(1, 2, 3));
    EXPECT_EQ(scene.spheres[0].radius, 4.0);
    EXPECT_EQ(scene.spheres[0].materialId, 0u);
    EXPECT_EQ(scene.spheres[0].line, 3);
    ASSERT_EQ(scene.lights.size(), 1u);
    EXPECT_EQ(scene.lights[0].position, glm::dvec3(5, 6, 7));
    EXPECT_EQ(scene.lights[0].intensity, glm::dvec3(1, 1, 1));
    EXPECT_EQ(scene.lights[0].line, 4);
    EXPECT_EQ(scene.warnings, Strings{});
}

// ---- Rule 1: comments, whitespace, original line numbers ------------------------------

TEST(ParseScene, RemovesWhitespaceInsideNumbersNamesAndKeys) {
    rt::Scene scene =
        parse(SceneText()
                  .removeSection("Sphere0")
                  .set("Scene", "Image.Width", "32 0")
                  .set("Scene", "Image . Height", "2\t4 0")
                  .append("Sph ere0 { Cen ter = 1 0, - 2, 3 . 5; Si ze = 1 e 2; }\n"));
    EXPECT_EQ(scene.width, 320);
    EXPECT_EQ(scene.height, 240);
    EXPECT_EQ(scene.spheres[0].center, glm::dvec3(10, -2, 3.5));
    EXPECT_EQ(scene.spheres[0].radius, 100.0);
    EXPECT_EQ(scene.spheres[0].line, 4);
}

TEST(ParseScene, SkipsCommentsAtLineEndsAndOnTheirOwnLines) {
    rt::Scene scene = parse(
        "// A scene with comments\n"
        "Scene { Version.Major = 1; Version.Minor = 0; // the version\n"
        "  NumberOfMaterials = 1; NumberOfSpheres = 1; } // no lights\n"
        "   // Material0 { Diffuse = 9; }\n"
        "Material0 { Diffuse = 1; } Sphere0 { Center = 1, 2, 3; Size = 4; // Size = 5;\n"
        "}// the end, without a newline");
    EXPECT_EQ(scene.materials[0].diffuse, glm::dvec3(1, 1, 1));
    EXPECT_EQ(scene.spheres[0].radius, 4.0);
    EXPECT_EQ(scene.materials[0].line, 5);
    EXPECT_EQ(scene.warnings, Strings{});
}

TEST(ParseScene, TakesASingleSlashAsText) {
    EXPECT_EQ(radiusRefusal("8 / 2"), "scene.txt:3: Sphere0: Size '8/2' is not a number");
    EXPECT_EQ(radiusRefusal("8 / / 2"), "scene.txt:3: Sphere0: Size '8//2' is not a number");
}

TEST(ParseScene, ReadsCrLfLineEndings) {
    std::string text = SceneText().set("Scene", "Image.Width", "320").str();
    std::string crlf;
    for (char c : text) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
    EXPECT_EQ(parse(crlf).width, 320);
    EXPECT_EQ(refusal(crlf + "Foo { a = 1 }\r\n"),
              "scene.txt:5: Foo: missing ';' after the value of a");
}

TEST(ParseScene, NamesOriginalLinesAfterCommentsAndBlankLines) {
    std::string text =
        "// comment\n"
        "\n"
        "Scene\n"
        "{\n"
        "  Version.Major = 1;  // comment\n"
        "\n"
        "  // comment\n"
        "  Version.Minor = 0; NumberOfMaterials = 1;\n"
        "  NumberOfSpheres = 1;\n"
        "}\n"
        "\n"
        "// Sphere0 { Size = 1; }\n"
        "Sphere0\n"
        "{\n"
        "  Center =\n"
        "    1, 2, 3;\n"
        "  Size =\n"
        "    -1;\n"
        "}\n"
        "Material0 { }\n";
    EXPECT_EQ(refusal(text), "scene.txt:18: Sphere0: Size -1 is not a positive radius");
    EXPECT_EQ(parse(text.replace(text.find("-1"), 2, "1")).spheres[0].line, 13);
}

TEST(ParseScene, SkipsAUtf8ByteOrderMark) {
    EXPECT_EQ(parse("\xEF\xBB\xBF" + SceneText().str()).spheres.size(), 1u);
}

// ---- Rule 2: sections, keys, values ---------------------------------------------------

TEST(ParseScene, ReadsSectionsInAnyOrder) {
    rt::Scene scene = parse(
        "Light0 { Intensity = 1; Position = 0, 0, 0; }\n"
        "Sphere1 { Size = 2; Center = 0, 0, 0; Material.Id = 1; }\n"
        "Material1 { Reflection = 1; }\n"
        "Sphere0 { Material.Id = 0; Size = 1; Center = 0, 0, 0; }\n"
        "Scene { NumberOfLights = 1; NumberOfSpheres = 2; NumberOfMaterials = 2;\n"
        "        Version.Minor = 0; Version.Major = 1; }\n"
        "Material0 { Reflection = 0; }\n");
    ASSERT_EQ(scene.spheres.size(), 2u);
    EXPECT_EQ(scene.spheres[0].radius, 1.0);
    EXPECT_EQ(scene.spheres[0].line, 4);
    EXPECT_EQ(scene.spheres[1].radius, 2.0);
    EXPECT_EQ(scene.spheres[1].materialId, 1u);
    EXPECT_EQ(scene.materials[1].reflection, 1.0);
}

TEST(ParseScene, TreatsSectionNamesAsExactStrings) {
    EXPECT_EQ(refusal(SceneText().set("Scene", "NumberOfMaterials", "2").append("Material01 { }")),
              "scene.txt:1: Material1 is missing (NumberOfMaterials = 2)");
}

TEST(ParseScene, RefusesADuplicateSection) {
    EXPECT_EQ(refusal(SceneText().append("\nSphere0 { Size = 1; }\n")),
              "scene.txt:6: Sphere0 is defined twice (first at line 3)");
    EXPECT_EQ(refusal(SceneText().append("Foo { }\nFoo { }\n")),
              "scene.txt:6: Foo is defined twice (first at line 5)");
}

TEST(ParseScene, RefusesADuplicateKey) {
    EXPECT_EQ(refusal(SceneText().append("Sphere1 { Size = 1;\n Si ze = 2; }")),
              "scene.txt:6: Sphere1: Size is set twice (first at line 5)");
}

TEST(ParseScene, RefusesAnUnterminatedSection) {
    EXPECT_EQ(refusal(SceneText().append("Foo {\n a = 1;\n")),
              "scene.txt:5: Foo: missing '}' (the section is never closed)");
    EXPECT_EQ(refusal(SceneText().append("Foo {\n a = 1;\nBar { }\n")),
              "scene.txt:7: Foo: missing '}' before section 'Bar'");
}

TEST(ParseScene, RefusesAKeyWithoutEquals) {
    EXPECT_EQ(refusal(SceneText().append("Foo { a = 1;\n b; }")),
              "scene.txt:6: Foo: expected '=' after 'b'");
    EXPECT_EQ(refusal(SceneText().append("Foo { a = 1;\n b }")),
              "scene.txt:6: Foo: expected '=' after 'b'");
    EXPECT_EQ(refusal(SceneText().append("Foo {\n = 1; }")),
              "scene.txt:6: Foo: missing key before '='");
}

TEST(ParseScene, RefusesAValueWithoutSemicolon) {
    EXPECT_EQ(refusal(SceneText().append("Foo { a =\n 1\n}")),
              "scene.txt:6: Foo: missing ';' after the value of a");
    EXPECT_EQ(refusal(SceneText().append("Foo { a = 1\n b = 2; }")),
              "scene.txt:5: Foo: missing ';' after the value of a");
    EXPECT_EQ(refusal(SceneText().append("Foo { a = 1\n Bar { }")),
              "scene.txt:5: Foo: missing ';' after the value of a");
    EXPECT_EQ(refusal(SceneText().append("Foo { a = 1")),
              "scene.txt:5: Foo: missing ';' after the value of a");
}

TEST(ParseScene, RefusesAnEmptyValue) {
    EXPECT_EQ(refusal(SceneText().set("Sphere0", "Size", "")),
              "scene.txt:3: Sphere0: Size has an empty value");
    EXPECT_EQ(refusal(SceneText().append("Foo { a =\n ; }")),
              "scene.txt:6: Foo: a has an empty value");
}

TEST(ParseScene, RefusesTextOutsideSections) {
    EXPECT_EQ(refusal(SceneText().append("\n}")), "scene.txt:6: unexpected '}'");
    EXPECT_EQ(refusal(SceneText().append("a = 1;")), "scene.txt:5: expected '{' after 'a'");
    EXPECT_EQ(refusal(SceneText().append("\nFoo")), "scene.txt:6: expected '{' after 'Foo'");
    EXPECT_EQ(refusal(SceneText().append("{ }")), "scene.txt:5: '{' without a section name");
    EXPECT_EQ(refusal(SceneText().append("Foo { ; }")), "scene.txt:5: Foo: unexpected ';'");
    EXPECT_EQ(refusal(SceneText().append("Foo { { }")), "scene.txt:5: Foo: unexpected '{'");
}

TEST(ParseScene, WarnsAboutUnknownKeys) {
    rt::Scene scene = parse(SceneText().set("Sphere0", "Colour", "1").set("Scene", "Camera", "x"));
    EXPECT_EQ(scene.warnings, (Strings{"scene.txt:1: Scene: unknown key 'Camera' ignored",
                                       "scene.txt:3: Sphere0: unknown key 'Colour' ignored"}));
}

TEST(ParseScene, WarnsAboutUnusedSectionsInLineOrder) {
    rt::Scene scene =
        parse(SceneText()
                  .removeSection("Light0")
                  .remove("Scene", "NumberOfLights")
                  .append("Sphere5 { Size = x; }\nCamera { }\nFoo { }\nLight0 { }\n"));
    EXPECT_EQ(scene.warnings,
              (Strings{"scene.txt:4: Sphere5: section ignored (NumberOfSpheres = 1)",
                       "scene.txt:5: Camera: unknown section ignored",
                       "scene.txt:6: Foo: unknown section ignored",
                       "scene.txt:7: Light0: section ignored (NumberOfLights = 0)"}));
    EXPECT_TRUE(scene.lights.empty());
}

TEST(ParseScene, RefusesADuplicateKeyInASectionOfManyKeys) {
    std::string keys;
    for (int i = 0; i < 100; ++i) keys += "k" + std::to_string(i) + " = 1;\n";
    EXPECT_EQ(refusal(SceneText().append("Foo {\n" + keys + "k42 = 2; }")),
              "scene.txt:106: Foo: k42 is set twice (first at line 48)");
}

TEST(ParseScene, KeepsTheFirstHundredWarningsByLineAndCountsTheRest) {
    std::string extra;
    for (int i = 0; i < 150; ++i) extra += "Extra" + std::to_string(i) + " { }\n";
    // Found last, but on the first line: it must be among those kept.
    rt::Scene scene = parse(SceneText().set("Scene", "Camera", "1").append(extra));
    ASSERT_EQ(scene.warnings.size(), 101u);
    EXPECT_EQ(scene.warnings[0], "scene.txt:1: Scene: unknown key 'Camera' ignored");
    EXPECT_EQ(scene.warnings[1], "scene.txt:5: Extra0: unknown section ignored");
    EXPECT_EQ(scene.warnings[99], "scene.txt:103: Extra98: unknown section ignored");
    EXPECT_EQ(scene.warnings[100], "scene.txt: 51 more warnings not shown (the first 100 by line are)");
}

// ---- Rule 3: the Scene section ---------------------------------------------------------

TEST(ParseScene, RefusesAMissingSceneSection) {
    EXPECT_EQ(refusal(SceneText().removeSection("Scene")), "scene.txt:1: Scene is missing");
    EXPECT_EQ(refusal(""), "scene.txt:1: Scene is missing");
}

TEST(ParseScene, RequiresVersionOneZero) {
    EXPECT_EQ(refusal(SceneText().remove("Scene", "Version.Major")),
              "scene.txt:1: Scene: Version.Major is missing");
    EXPECT_EQ(refusal(SceneText().remove("Scene", "Version.Minor")),
              "scene.txt:1: Scene: Version.Minor is missing");
    EXPECT_EQ(refusal(SceneText().set("Scene", "Version.Major", "2")),
              "scene.txt:1: Scene: unsupported version 2.0 (this program reads version 1.0)");
    EXPECT_EQ(refusal(SceneText()
                          .removeSection("Scene")
                          .append("Scene { Version.Major = 1; Version.Minor = 1; }")),
              "scene.txt:4: Scene: unsupported version 1.1 (this program reads version 1.0)");
    EXPECT_EQ(refusal(SceneText().set("Scene", "Version.Minor", "0.5")),
              "scene.txt:1: Scene: Version.Minor '0.5' is not a whole number");
    EXPECT_EQ(parse(SceneText().set("Scene", "Version.Major", "1.0")).spheres.size(), 1u);
}

TEST(ParseScene, ReadsTheImageSize) {
    rt::Scene scene = parse(
        SceneText().set("Scene", "Image.Width", "6.4e2").set("Scene", "Image.Height", "65535"));
    EXPECT_EQ(scene.width, 640);
    EXPECT_EQ(scene.height, 65535);
    EXPECT_EQ(parse(SceneText().set("Scene", "Image.Width", "1")).width, 1);
}

TEST(ParseScene, RefusesImageSizesATgaCannotHold) {
    EXPECT_EQ(refusal(SceneText().set("Scene", "Image.Width", "0")),
              "scene.txt:1: Scene: Image.Width 0 is not a positive size");
    EXPECT_EQ(refusal(SceneText().set("Scene", "Image.Height", "-480")),
              "scene.txt:1: Scene: Image.Height -480 is not a positive size");
    EXPECT_EQ(refusal(SceneText().set("Scene", "Image.Width", "65536")),
              "scene.txt:1: Scene: Image.Width 65536 is too large "
              "(at most 65535, the largest image a TGA file can hold)");
    EXPECT_EQ(refusal(SceneText().set("Scene", "Image.Width", "640.5")),
              "scene.txt:1: Scene: Image.Width '640.5' is not a whole number");
}

TEST(ParseScene, ReadsTheCounts) {
    rt::Scene scene = parse(SceneText()
                                .removeSection("Light0")
                                .remove("Scene", "NumberOfLights")
                                .set("Scene", "NumberOfSpheres", "0")
                                .set("Scene", "NumberOfMaterials", "0.0"));
    EXPECT_TRUE(scene.lights.empty());
    EXPECT_TRUE(scene.spheres.empty());
    EXPECT_TRUE(scene.materials.empty());
}

TEST(ParseScene, RefusesBadCounts) {
    EXPECT_EQ(refusal(SceneText().remove("Scene", "NumberOfMaterials")),
              "scene.txt:1: Scene: NumberOfMaterials is missing");
    EXPECT_EQ(refusal(SceneText().remove("Scene", "NumberOfSpheres")),
              "scene.txt:1: Scene: NumberOfSpheres is missing");
    EXPECT_EQ(refusal(SceneText().set("Scene", "NumberOfLights", "-1")),
              "scene.txt:1: Scene: NumberOfLights -1 is negative");
    EXPECT_EQ(refusal(SceneText().set("Scene", "NumberOfSpheres", "1000001")),
              "scene.txt:1: Scene: NumberOfSpheres 1000001 is too large (at most 1000000)");
    EXPECT_EQ(refusal(SceneText().set("Scene", "NumberOfSpheres", "1e30")),
              "scene.txt:1: Scene: NumberOfSpheres 1e+30 is too large (at most 1000000)");
    EXPECT_EQ(refusal(SceneText().set("Scene", "NumberOfSpheres", "1.5")),
              "scene.txt:1: Scene: NumberOfSpheres '1.5' is not a whole number");
}

// ---- Rules 4 to 7: materials, spheres, lights, missing sections and keys ---------------

TEST(ParseScene, ReadsMaterials) {
    rt::Scene scene = parse(SceneText()
                                .set("Scene", "NumberOfMaterials", "3")
                                .set("Material0", "Diffuse", "0.5")
                                .append("Material1 { Reflection = 1; }\n"
                                        "Material2 { Diffuse = 0.1, 0.2, 0.3; }\n"));
    EXPECT_EQ(scene.materials[0].diffuse, glm::dvec3(0.5, 0.5, 0.5));
    EXPECT_EQ(scene.materials[1].diffuse, glm::dvec3(0, 0, 0));
    EXPECT_EQ(scene.materials[1].reflection, 1.0);
    EXPECT_EQ(scene.materials[2].diffuse, glm::dvec3(0.1, 0.2, 0.3));
    EXPECT_EQ(scene.materials[2].reflection, 0.0);
    EXPECT_EQ(scene.materials[2].line, 6);
}

TEST(ParseScene, ReadsSpheres) {
    rt::Scene scene =
        parse(SceneText()
                  .set("Scene", "NumberOfMaterials", "2")
                  .set("Scene", "NumberOfSpheres", "2")
                  .append("Material1 { }\n"
                          "Sphere1 { Center = -1, 0, 1e3; Size = 0.5; Material.Id = 1.0; }"));
    EXPECT_EQ(scene.spheres[1].center, glm::dvec3(-1, 0, 1000));
    EXPECT_EQ(scene.spheres[1].radius, 0.5);
    EXPECT_EQ(scene.spheres[1].materialId, 1u);
    EXPECT_EQ(scene.spheres[1].line, 6);
}

TEST(ParseScene, RefusesBadSpheres) {
    EXPECT_EQ(refusal(SceneText().remove("Sphere0", "Center")),
              "scene.txt:3: Sphere0: Center is missing");
    EXPECT_EQ(refusal(SceneText().remove("Sphere0", "Size")),
              "scene.txt:3: Sphere0: Size is missing");
    EXPECT_EQ(radiusRefusal("0"), "scene.txt:3: Sphere0: Size 0 is not a positive radius");
    EXPECT_EQ(radiusRefusal("-2.5"), "scene.txt:3: Sphere0: Size -2.5 is not a positive radius");
    EXPECT_EQ(refusal(SceneText().set("Sphere0", "Material.Id", "1")),
              "scene.txt:3: Sphere0: Material.Id 1 is out of range (1 material)");
    EXPECT_EQ(refusal(SceneText().set("Sphere0", "Material.Id", "-1")),
              "scene.txt:3: Sphere0: Material.Id -1 is out of range (1 material)");
    EXPECT_EQ(refusal(SceneText().set("Sphere0", "Material.Id", "0.5")),
              "scene.txt:3: Sphere0: Material.Id '0.5' is not a whole number");
    EXPECT_EQ(refusal(SceneText()
                          .set("Scene", "NumberOfMaterials", "3")
                          .append("Material1 { }\nMaterial2 { }\n")
                          .set("Sphere0", "Material.Id", "7")),
              "scene.txt:3: Sphere0: Material.Id 7 is out of range (3 materials)");
    EXPECT_EQ(refusal(SceneText()
                          .removeSection("Material0")
                          .set("Scene", "NumberOfMaterials", "0")
                          .remove("Sphere0", "Material.Id")),
              "scene.txt:2: Sphere0: Material.Id 0 (the default) is out of range (0 materials)");
}

TEST(ParseScene, ReadsLights) {
    rt::Scene scene = parse(SceneText().set("Light0", "Intensity", "0.1, 0.2, 0.3"));
    EXPECT_EQ(scene.lights[0].intensity, glm::dvec3(0.1, 0.2, 0.3));
    EXPECT_EQ(parse(SceneText().set("Light0", "Intensity", "0.5")).lights[0].intensity,
              glm::dvec3(0.5));
}

TEST(ParseScene, RefusesBadLights) {
    EXPECT_EQ(refusal(SceneText().remove("Light0", "Position")),
              "scene.txt:4: Light0: Position is missing");
    EXPECT_EQ(refusal(SceneText().remove("Light0", "Intensity")),
              "scene.txt:4: Light0: Intensity is missing");
}

TEST(ParseScene, RefusesMissingCountedSections) {
    EXPECT_EQ(refusal(SceneText().removeSection("Material0")),
              "scene.txt:1: Material0 is missing (NumberOfMaterials = 1)");
    EXPECT_EQ(refusal(SceneText().removeSection("Light0")),
              "scene.txt:1: Light0 is missing (NumberOfLights = 1)");
    EXPECT_EQ(refusal("Scene {\n Version.Major = 1; Version.Minor = 0; NumberOfMaterials = 1;\n"
                      " NumberOfSpheres = 3;\n}\nMaterial0 { }\n"
                      "Sphere0 { Center = 0, 0, 0; Size = 1; }\n"
                      "Sphere1 { Center = 0, 0, 0; Size = 1; }\n"),
              "scene.txt:3: Sphere2 is missing (NumberOfSpheres = 3)");
}

// ---- Rule 8: numbers ------------------------------------------------------------------

TEST(ParseScene, ReadsNumbersLikeAtof) {
    EXPECT_EQ(radius("0.5f"), 0.5);
    EXPECT_EQ(radius("0.5F"), 0.5);
    EXPECT_EQ(radius("1e2"), 100.0);
    EXPECT_EQ(radius("1E+2f"), 100.0);
    EXPECT_EQ(radius("50"), 50.0);
    EXPECT_EQ(radius("+2"), 2.0);
    EXPECT_EQ(radius(".5"), 0.5);
    EXPECT_EQ(radius("5."), 5.0);
    EXPECT_EQ(radius("5.f"), 5.0);
    EXPECT_EQ(radius("007"), 7.0);
    EXPECT_EQ(parse(SceneText().set("Sphere0", "Center", "-3, -0.5f, 0")).spheres[0].center,
              glm::dvec3(-3, -0.5, 0));
}

TEST(ParseScene, RefusesTextThatIsNotANumber) {
    for (std::string text : {"abc", "10cm", "1ff", "f", "+", "-", ".", "1e", "0x10", "+-3", "++3",
                             "1,5f,", "1.2.3", "e5"}) {
        EXPECT_EQ(radiusRefusal(text), "scene.txt:3: Sphere0: Size '" + text + "' is not a number");
    }
}

TEST(ParseScene, RefusesNumbersAFloatCannotHold) {
    EXPECT_EQ(radiusRefusal("nan"), "scene.txt:3: Sphere0: Size 'nan' is not a finite number");
    EXPECT_EQ(radiusRefusal("-NaN"), "scene.txt:3: Sphere0: Size '-NaN' is not a finite number");
    EXPECT_EQ(radiusRefusal("inf"), "scene.txt:3: Sphere0: Size 'inf' is not a finite number");
    EXPECT_EQ(radiusRefusal("infinity"),
              "scene.txt:3: Sphere0: Size 'infinity' is not a finite number");
    EXPECT_EQ(radiusRefusal("1e39"), "scene.txt:3: Sphere0: Size '1e39' is too large for a float");
    EXPECT_EQ(radiusRefusal("-1e39"),
              "scene.txt:3: Sphere0: Size '-1e39' is too large for a float");
    EXPECT_EQ(radiusRefusal("1e400"),
              "scene.txt:3: Sphere0: Size '1e400' is too large for a float");
    EXPECT_EQ(radiusRefusal("0.001e-99999999999999999999999"),
              "scene.txt:3: Sphere0: Size '0.001e-99999999999999999999999' is a denormal float");
    EXPECT_EQ(radiusRefusal("1e99999999999999999999999"),
              "scene.txt:3: Sphere0: Size '1e99999999999999999999999' is too large for a float");
    EXPECT_EQ(radiusRefusal(std::string(400, '9') + "e-80"),  // 1e320, huge despite its "e-"
              "scene.txt:3: Sphere0: Size '" + std::string(40, '9') +
                  "...' is too large for a float");
    EXPECT_EQ(radiusRefusal("1e-40"), "scene.txt:3: Sphere0: Size '1e-40' is a denormal float");
    EXPECT_EQ(radiusRefusal("1e-400"), "scene.txt:3: Sphere0: Size '1e-400' is a denormal float");
    EXPECT_EQ(radiusRefusal("0.0000001e-300"),
              "scene.txt:3: Sphere0: Size '0.0000001e-300' is a denormal float");
    EXPECT_EQ(radiusRefusal("0.0000001e-320"),
              "scene.txt:3: Sphere0: Size '0.0000001e-320' is a denormal float");
    EXPECT_EQ(radiusRefusal("1.17549e-38"),
              "scene.txt:3: Sphere0: Size '1.17549e-38' is a denormal float");
}

TEST(ParseScene, AcceptsNumbersThatRoundToANormalFloat) {
    EXPECT_EQ(radius("3.4028234e38"), 3.4028234e38);
    EXPECT_EQ(radius("3.40282347e+38"), 3.40282347e38);  // FLT_MAX as printf shows it
    EXPECT_EQ(radius("1.17549435e-38"), 1.17549435e-38);  // FLT_MIN
    EXPECT_EQ(radius("1.1754943e-38"), 1.1754943e-38);    // rounds up to FLT_MIN
    EXPECT_EQ(parse(SceneText().set("Material0", "Reflection", "-0")).materials[0].reflection, 0.0);
}

// ---- Rules 9 and 10: vectors, and values as parsed ------------------------------------

TEST(ParseScene, FallsBackToTheDefaultForAVectorOfTheWrongLength) {
    rt::Scene scene = parse(SceneText().set("Material0", "Diffuse", "1, 2"));
    EXPECT_EQ(scene.materials[0].diffuse, glm::dvec3(0, 0, 0));
    EXPECT_EQ(scene.warnings,
              Strings{"scene.txt:2: Material0: Diffuse has 2 components, using the default"});
    EXPECT_EQ(parse(SceneText().set("Material0", "Diffuse", "1, 2, 3, 4")).warnings,
              Strings{"scene.txt:2: Material0: Diffuse has 4 components, using the default"});
}

TEST(ParseScene, RefusesARequiredVectorOfTheWrongLength) {
    EXPECT_EQ(refusal(SceneText().set("Sphere0", "Center", "1, 2")),
              "scene.txt:3: Sphere0: Center has 2 components (it needs 3)");
    EXPECT_EQ(refusal(SceneText().set("Light0", "Position", "1")),
              "scene.txt:4: Light0: Position has 1 component (it needs 3)");
    EXPECT_EQ(refusal(SceneText().set("Light0", "Intensity", "1, 1")),
              "scene.txt:4: Light0: Intensity has 2 components (it needs 1 or 3)");
}

TEST(ParseScene, RefusesABadVectorComponent) {
    EXPECT_EQ(refusal(SceneText().set("Sphere0", "Center", "1,, 2")),
              "scene.txt:3: Sphere0: Center component 2 '' is not a number");
    EXPECT_EQ(refusal(SceneText().set("Sphere0", "Center", "1, 2,")),
              "scene.txt:3: Sphere0: Center component 3 '' is not a number");
    EXPECT_EQ(refusal(SceneText().set("Material0", "Diffuse", "1, x")),
              "scene.txt:2: Material0: Diffuse component 2 'x' is not a number");
    EXPECT_EQ(refusal(SceneText()
                          .set("Scene", "NumberOfSpheres", "2")
                          .append("Sphere1 { Center = 1,\n 2,\n 1e39; }")),
              "scene.txt:7: Sphere1: Center component 3 '1e39' is too large for a float");
}

TEST(ParseScene, CutsLongTextInMessages) {
    std::string name(100, 'N');
    EXPECT_EQ(refusal(SceneText().append(name + " { }\n" + name + " { }\n")),
              "scene.txt:6: " + std::string(40, 'N') + "... is defined twice (first at line 5)");
    EXPECT_EQ(radiusRefusal(std::string(100, 'x')),
              "scene.txt:3: Sphere0: Size '" + std::string(40, 'x') + "...' is not a number");
}

TEST(ParseScene, ReadsALargeScene) {
    constexpr int count = 200000;
    std::string text = "Scene { Version.Major = 1; Version.Minor = 0; NumberOfMaterials = 1;\n"
                       "NumberOfSpheres = " + std::to_string(count) + "; }\n"
                       "Material0 { Diffuse = 1; }\n" + "// " + std::string(10'000'000, 'c') + "\n";
    for (int i = 0; i < count; ++i) {
        std::string n = std::to_string(i);
        text += "Sphere" + n + " { Center = " + n + ", 0, 0; Size = 1; }\n";
    }
    text += "Extra { Note = " + std::string(1'000'000, ' ') + "x; }\n";
    rt::Scene scene = parse(text);
    ASSERT_EQ(scene.spheres.size(), std::size_t{count});
    EXPECT_EQ(scene.spheres[count - 1].center.x, count - 1);
    EXPECT_EQ(scene.spheres[count - 1].line, count + 4);
    EXPECT_EQ(scene.warnings.size(), 1u);
}

// ---- loadScene ------------------------------------------------------------------------

TEST(LoadScene, ReadsAFile) {
    TempFile file(SceneText().str());
    rt::Scene scene = rt::loadScene(file.path());
    EXPECT_EQ(scene.source, file.path().string());
    EXPECT_EQ(scene.spheres.size(), 1u);
}

TEST(LoadScene, NamesTheFileInMessages) {
    TempFile file(SceneText().set("Sphere0", "Size", "0").str());
    EXPECT_EQ(refusalOf([&] { rt::loadScene(file.path()); }),
              file.path().string() + ":3: Sphere0: Size 0 is not a positive radius");
    TempFile empty("");
    EXPECT_EQ(refusalOf([&] { rt::loadScene(empty.path()); }),
              empty.path().string() + ":1: Scene is missing");
}

TEST(LoadScene, RefusesAMissingFile) {
    TempFile file("");
    std::filesystem::path missing = file.folder() / "missing.txt";
    EXPECT_EQ(refusalOf([&] { rt::loadScene(missing); }), missing.string() + ": no such file");
}

TEST(LoadScene, RefusesADirectory) {
    TempFile file("");
    EXPECT_EQ(refusalOf([&] { rt::loadScene(file.folder()); }),
              file.folder().string() + ": is a directory, not a scene file");
}

TEST(LoadScene, RefusesBinaryData) {
    TempFile nul(SceneText().str() + std::string("Foo {\n\0 }", 9));
    EXPECT_EQ(refusalOf([&] { rt::loadScene(nul.path()); }),
              nul.path().string() + ":6: contains a NUL byte: not a scene text file");
    TempFile escape("\n\x1b[0m");
    EXPECT_EQ(refusalOf([&] { rt::loadScene(escape.path()); }),
              escape.path().string() +
                  ":2: contains control character 0x1B: not a scene text file");
    TempFile text("Scene\t{\r\n}\n");  // tab, CR, LF are text
    EXPECT_EQ(refusalOf([&] { rt::loadScene(text.path()); }),
              text.path().string() + ":1: Scene: Version.Major is missing");
}

}  // namespace
