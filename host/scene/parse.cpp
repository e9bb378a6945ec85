// The scene-file parser, in two steps, each linear in the text:
//   Sections    (sections.h) drops comments and white space and cuts the text into sections;
//   buildScene  reads the sections the Scene section asks for into rt::Scene.
#include "scene/parse.h"

#include "scene/scene_file.h"
#include "scene/sections.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <initializer_list>
#include <optional>
#include <queue>
#include <system_error>
#include <tuple>
#include <utility>
#include <vector>

namespace rt {
namespace {

using scene::Entries;
using scene::Entry;
using scene::Section;
using scene::clip;
using scene::quoted;

constexpr double maxCount = 1'000'000;  // per kind of section: far beyond a hand-made scene
constexpr double maxImageSize = 65535;  // a TGA header stores sizes in 16 bits
// Warnings kept and printed: the first ones by line. A file of a million unknown sections
// must not hold, nor print, a million messages.
constexpr std::size_t maxWarnings = 100;

// ---- Messages -------------------------------------------------------------------------

// The shortest text that reads back as `value`: 640, 0.5, 1e+30.
std::string numberText(double value) {
    char buffer[32];
    return std::string(buffer, std::to_chars(buffer, buffer + sizeof buffer, value).ptr);
}

std::string plural(std::size_t count, std::string_view word) {
    return std::to_string(count) + " " + std::string(word) + (count == 1 ? "" : "s");
}

// ---- Numbers: C's atof syntax, read strictly and locale-independently -----------------

// from_chars leaves the value unset for a number beyond double's range; tell a huge one
// from a tiny one by the decimal exponent of its first significant digit.
bool isHuge(std::string_view number) {
    std::size_t e = number.find_first_of("eE");
    std::string_view mantissa = number.substr(0, e);
    auto point = static_cast<long long>(std::min(mantissa.find('.'), mantissa.size()));
    auto first = static_cast<long long>(mantissa.find_first_of("123456789"));  // nonzero
    long long magnitude = first < point ? point - first - 1 : point - first;
    if (e == std::string_view::npos) return magnitude > 0;
    std::string_view exponentText = number.substr(e + 1);
    bool negative = exponentText.starts_with('-');
    if (negative || exponentText.starts_with('+')) exponentText.remove_prefix(1);
    long long exponent = 0;
    auto end = exponentText.data() + exponentText.size();
    if (std::from_chars(exponentText.data(), end, exponent).ec != std::errc{}) return !negative;
    return negative ? exponent < magnitude : exponent > -magnitude;
}

struct Number {
    double value = 0;
    const char* problem = nullptr;  // why the text is refused; null when it is fine
};

// The renderer computes in float, so a value must become a finite, normal float (or 0).
// These bounds are where a double stops rounding to one (ties round to even).
constexpr double floatOverflow = 0x1.ffffffp127;   // FLT_MAX plus half its ulp
constexpr double floatDenormal = 0x1.fffffep-127;  // FLT_MIN minus half a denormal ulp

Number parseNumber(std::string_view text) {
    const Number notANumber{0, "is not a number"};
    std::string_view body = text;
    if (body.starts_with('+')) {  // from_chars refuses a '+' that atof accepts
        body.remove_prefix(1);
        if (body.starts_with('-')) return notANumber;
    }
    double value = 0;
    auto [end, ec] = std::from_chars(body.data(), body.data() + body.size(), value);
    std::string_view rest(end, static_cast<std::size_t>(body.data() + body.size() - end));
    if (ec == std::errc::invalid_argument || !(rest.empty() || rest == "f" || rest == "F")) {
        return notANumber;
    }
    if (ec == std::errc::result_out_of_range) {
        bool huge = isHuge(body.substr(0, static_cast<std::size_t>(end - body.data())));
        return {0, huge ? "is too large for a float" : "is a denormal float"};
    }
    if (!std::isfinite(value)) return {0, "is not a finite number"};
    if (std::fabs(value) >= floatOverflow) return {0, "is too large for a float"};
    if (value != 0 && std::fabs(value) < floatDenormal) return {0, "is a denormal float"};
    return {value, nullptr};
}

// ---- Warnings -------------------------------------------------------------------------

// The first maxWarnings warnings by line (in the order they were found within a line), and a
// count of the others. Linear: a heap of at most maxWarnings, and a message is only formatted
// when it is kept.
class Warnings {
public:
    template <class Message>
    void add(int line, const Message& message) {
        const Key key{line, next_++};
        if (kept_.size() == maxWarnings) {
            if (!(key < kept_.top().key)) {
                ++dropped_;
                return;
            }
            kept_.pop();
            ++dropped_;
        }
        kept_.push({key, message()});
    }

    std::vector<std::string> sorted(const std::string& source) {
        std::vector<Warning> warnings;
        for (; !kept_.empty(); kept_.pop()) warnings.push_back(kept_.top());
        std::vector<std::string> messages;
        for (auto it = warnings.rbegin(); it != warnings.rend(); ++it) messages.push_back(it->message);
        if (dropped_ > 0)
            messages.push_back(source + ": " + std::to_string(dropped_) + " more warning" +
                               (dropped_ == 1 ? "" : "s") + " not shown (the first " +
                               std::to_string(maxWarnings) + " by line are)");
        return messages;
    }

private:
    using Key = std::pair<int, std::size_t>;  // line, order found
    struct Warning {
        Key key;
        std::string message;
        bool operator<(const Warning& other) const { return key < other.key; }
    };
    std::priority_queue<Warning> kept_;  // the largest key on top: the one to drop first
    std::size_t next_ = 0;
    std::size_t dropped_ = 0;
};

// One kind of counted section, for the warning about those not read.
struct CountedKind {
    std::string_view prefix, countKey;
    std::size_t count;
};

// ---- The scene ------------------------------------------------------------------------

class Parser {
public:
    Parser(std::string text, std::string source) : sections_(std::move(text), std::move(source)) {}
    Scene parse();

private:
    Scene buildScene(Section& header);
    void checkVersion(const Entries& header) const;
    int imageSize(const Entries& header, std::string_view key, int fallback) const;
    std::size_t count(const Entries& header, const Entry& entry) const;
    Entries counted(std::string_view prefix, std::size_t index, const Entry& count);
    Material readMaterial(const Entries& section);
    Sphere readSphere(const Entries& section, std::size_t materialCount);
    Light readLight(const Entries& section);
    std::uint32_t materialId(const Entries& section, std::size_t materialCount) const;

    // Values.
    const Entry& require(const Entries& section, std::string_view key) const;
    double number(const Entries& section, const Entry& entry, std::string_view text,
                  std::uint32_t pos, std::size_t component = 0) const;
    double scalar(const Entries& section, const Entry& entry) const;
    double whole(const Entries& section, const Entry& entry) const;
    glm::dvec3 vector(const Entries& section, std::string_view key,
                      std::optional<glm::dvec3> fallback, bool grey);

    // Messages: "source:line: message", or "source:line: Section: problem".
    void warnUnknownKeys(const Entries& section, std::initializer_list<std::string_view> known);
    void warnUnusedSections(std::initializer_list<CountedKind> kinds);
    void warn(const Section& section, std::uint32_t pos, std::string_view problem);
    [[noreturn]] void fail(const Entries& section, std::uint32_t pos,
                           const std::string& problem) const {
        sections_.fail(*section.section, pos, problem);
    }
    int lineAt(std::uint32_t pos) const { return sections_.lineAt(pos); }

    scene::Sections sections_;
    Warnings warnings_;
};

Scene Parser::parse() {
    Section* header = sections_.find("Scene");
    if (!header) sections_.failAtLine(1, "Scene is missing");
    return buildScene(*header);
}

Scene Parser::buildScene(Section& headerSection) {
    headerSection.used = true;
    const Entries header = sections_.entries(headerSection);
    warnUnknownKeys(header, {"Version.Major", "Version.Minor", "Image.Width", "Image.Height",
                             "NumberOfMaterials", "NumberOfSpheres", "NumberOfLights"});
    checkVersion(header);
    Scene scene;
    scene.source = sections_.source();
    scene.width = imageSize(header, "Image.Width", 640);
    scene.height = imageSize(header, "Image.Height", 480);
    const Entry* width = header.find("Image.Width");
    const Entry* sized = width ? width : header.find("Image.Height");
    scene.sizeLine = lineAt(sized ? sized->keyPos : headerSection.name.pos);
    const Entry& materials = require(header, "NumberOfMaterials");
    const Entry& spheres = require(header, "NumberOfSpheres");
    const Entry* lights = header.find("NumberOfLights");
    const std::size_t materialCount = count(header, materials);
    const std::size_t sphereCount = count(header, spheres);
    const std::size_t lightCount = lights ? count(header, *lights) : 0;

    for (std::size_t i = 0; i < materialCount; ++i)
        scene.materials.push_back(readMaterial(counted("Material", i, materials)));
    for (std::size_t i = 0; i < sphereCount; ++i)
        scene.spheres.push_back(readSphere(counted("Sphere", i, spheres), materialCount));
    for (std::size_t i = 0; i < lightCount; ++i)
        scene.lights.push_back(readLight(counted("Light", i, *lights)));

    warnUnusedSections({{"Material", "NumberOfMaterials", materialCount},
                        {"Sphere", "NumberOfSpheres", sphereCount},
                        {"Light", "NumberOfLights", lightCount}});
    scene.warnings = warnings_.sorted(sections_.source());
    return scene;
}

void Parser::checkVersion(const Entries& header) const {
    const Entry& majorEntry = require(header, "Version.Major");
    const double major = whole(header, majorEntry);
    const Entry& minorEntry = require(header, "Version.Minor");
    const double minor = whole(header, minorEntry);
    if (major != 1 || minor != 0) {
        fail(header, (major != 1 ? majorEntry : minorEntry).valuePos,
             "unsupported version " + numberText(major) + "." + numberText(minor) +
                 " (this program reads version 1.0)");
    }
}

int Parser::imageSize(const Entries& header, std::string_view key, int fallback) const {
    const Entry* entry = header.find(key);
    if (!entry) return fallback;
    const double size = whole(header, *entry);
    const std::string what = std::string(key) + " " + numberText(size);
    if (size < 1) fail(header, entry->valuePos, what + " is not a positive size");
    if (size > maxImageSize) {
        fail(header, entry->valuePos,
             what + " is too large (at most 65535, the largest image a TGA file can hold)");
    }
    return static_cast<int>(size);
}

std::size_t Parser::count(const Entries& header, const Entry& entry) const {
    const double n = whole(header, entry);
    const std::string what = std::string(entry.key) + " " + numberText(n);
    if (n < 0) fail(header, entry.valuePos, what + " is negative");
    if (n > maxCount) fail(header, entry.valuePos, what + " is too large (at most 1000000)");
    return static_cast<std::size_t>(n);
}

// Section `prefix``index`, which the `count` entry asks for.
Entries Parser::counted(std::string_view prefix, std::size_t index, const Entry& count) {
    const std::string name = std::string(prefix) + std::to_string(index);
    Section* section = sections_.find(name);
    if (!section) {
        sections_.fail(count.keyPos, name + " is missing (" + std::string(count.key) + " = " +
                                         clip(count.value) + ")");
    }
    section->used = true;
    return sections_.entries(*section);
}

Material Parser::readMaterial(const Entries& section) {
    warnUnknownKeys(section, {"Diffuse", "Reflection"});
    Material material;
    material.line = lineAt(section.section->name.pos);
    material.diffuse = vector(section, "Diffuse", glm::dvec3(0.0), true);
    if (const Entry* reflection = section.find("Reflection")) {
        material.reflection = scalar(section, *reflection);
    }
    return material;
}

Sphere Parser::readSphere(const Entries& section, std::size_t materialCount) {
    warnUnknownKeys(section, {"Center", "Size", "Material.Id"});
    Sphere sphere;
    sphere.line = lineAt(section.section->name.pos);
    sphere.center = vector(section, "Center", std::nullopt, false);
    const Entry& size = require(section, "Size");
    sphere.radius = scalar(section, size);
    if (sphere.radius <= 0) {
        fail(section, size.valuePos,
             "Size " + numberText(sphere.radius) + " is not a positive radius");
    }
    sphere.materialId = materialId(section, materialCount);
    return sphere;
}

Light Parser::readLight(const Entries& section) {
    warnUnknownKeys(section, {"Position", "Intensity"});
    Light light;
    light.line = lineAt(section.section->name.pos);
    light.position = vector(section, "Position", std::nullopt, false);
    light.intensity = vector(section, "Intensity", std::nullopt, true);
    return light;
}

std::uint32_t Parser::materialId(const Entries& section, std::size_t materialCount) const {
    const Entry* entry = section.find("Material.Id");
    const double id = entry ? whole(section, *entry) : 0;
    if (id < 0 || id >= static_cast<double>(materialCount)) {
        fail(section, entry ? entry->valuePos : section.section->name.pos,
             "Material.Id " + numberText(id) + (entry ? "" : " (the default)") +
                 " is out of range (" + plural(materialCount, "material") + ")");
    }
    return static_cast<std::uint32_t>(id);
}

// ---- Values ---------------------------------------------------------------------------

const Entry& Parser::require(const Entries& section, std::string_view key) const {
    if (const Entry* entry = section.find(key)) return *entry;
    fail(section, section.section->name.pos, std::string(key) + " is missing");
}

// `text` at `pos` is the entry's value, or its component number `component` (from 1).
double Parser::number(const Entries& section, const Entry& entry, std::string_view text,
                      std::uint32_t pos, std::size_t component) const {
    const Number n = parseNumber(text);
    if (n.problem) {
        const std::string which = component ? " component " + std::to_string(component) : "";
        fail(section, pos, std::string(entry.key) + which + " " + quoted(text) + " " + n.problem);
    }
    return n.value;
}

double Parser::scalar(const Entries& section, const Entry& entry) const {
    return number(section, entry, entry.value, entry.valuePos);
}

// Any integral number, as atol would read it: 640, 640.0, 6.4e2.
double Parser::whole(const Entries& section, const Entry& entry) const {
    const double value = scalar(section, entry);
    if (std::trunc(value) != value) {
        fail(section, entry.valuePos,
             std::string(entry.key) + " " + quoted(entry.value) + " is not a whole number");
    }
    return value;
}

// x,y,z, or a single grey g where `grey` allows it. As in the tutorial, another count of
// components falls back to `fallback` (with a warning); a key without one must be right.
glm::dvec3 Parser::vector(const Entries& section, std::string_view key,
                          std::optional<glm::dvec3> fallback, bool grey) {
    const Entry* entry = fallback ? section.find(key) : &require(section, key);
    if (!entry) return *fallback;
    const std::string_view text = entry->value;
    glm::dvec3 v{0.0};
    std::size_t count = 0;  // counted, not stored: a huge value needs no huge vector
    for (std::size_t start = 0;;) {
        const std::size_t comma = std::min(text.find(',', start), text.size());
        const double x = number(section, *entry, text.substr(start, comma - start),
                                entry->valuePos + std::uint32_t(start), count + 1);
        if (count < 3) v[static_cast<glm::length_t>(count)] = x;
        ++count;
        if (comma == text.size()) break;
        start = comma + 1;
    }
    if (count == 3) return v;
    if (count == 1 && grey) return glm::dvec3(v.x);
    const std::string what = std::string(key) + " has " + plural(count, "component");
    if (!fallback) {
        fail(section, entry->valuePos, what + (grey ? " (it needs 1 or 3)" : " (it needs 3)"));
    }
    warn(*section.section, entry->valuePos, what + ", using the default");
    return *fallback;
}

// ---- Warnings -------------------------------------------------------------------------

void Parser::warnUnknownKeys(const Entries& section,
                             std::initializer_list<std::string_view> known) {
    for (const Entry& entry : section.list) {
        if (std::find(known.begin(), known.end(), entry.key) != known.end()) continue;
        warn(*section.section, entry.keyPos, "unknown key " + quoted(entry.key) + " ignored");
    }
}

void Parser::warnUnusedSections(std::initializer_list<CountedKind> kinds) {
    auto isDigit = [](char c) { return c >= '0' && c <= '9'; };
    for (const Section& section : sections_.all()) {
        if (section.used) continue;
        const std::string_view name = sections_.name(section);
        auto kind = std::find_if(kinds.begin(), kinds.end(), [&](const CountedKind& k) {
            std::string_view index = name.substr(std::min(k.prefix.size(), name.size()));
            return name.starts_with(k.prefix) && !index.empty() &&
                   std::all_of(index.begin(), index.end(), isDigit);
        });
        if (kind == kinds.end()) {
            warn(section, section.name.pos, "unknown section ignored");
        } else {
            warn(section, section.name.pos, "section ignored (" + std::string(kind->countKey) +
                                                " = " + std::to_string(kind->count) + ")");
        }
    }
}

void Parser::warn(const Section& section, std::uint32_t pos, std::string_view problem) {
    const int line = lineAt(pos);
    warnings_.add(line, [&] {
        return sections_.source() + ":" + std::to_string(line) + ": " +
               clip(sections_.name(section)) + ": " + std::string(problem);
    });
}

}  // namespace

Scene parseScene(std::string_view text, std::string source) {
    if (text.starts_with("\xEF\xBB\xBF")) text.remove_prefix(3);  // a UTF-8 byte-order mark
    return Parser(std::string(text), std::move(source)).parse();
}

Scene loadScene(const std::filesystem::path& path) {
    std::string text = readSceneFile(path);
    if (text.starts_with("\xEF\xBB\xBF")) text.erase(0, 3);
    return Parser(std::move(text), sceneSourceName(path)).parse();  // compacted in place: no copy
}

}  // namespace rt
