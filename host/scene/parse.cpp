// The scene-file parser. Three steps, each linear in the text:
//   CompactText   drops comments and whitespace, remembering each kept character's line;
//   readSections  splits that into `Name { key = value; ... }` sections;
//   buildScene    reads the sections the Scene section asks for into rt::Scene.
#include "scene/parse.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <fstream>
#include <initializer_list>
#include <map>
#include <optional>
#include <system_error>
#include <utility>
#include <vector>

namespace rt {
namespace {

constexpr double maxCount = 1'000'000;  // per kind of section: far beyond a hand-made scene
constexpr double maxImageSize = 65535;  // a TGA header stores sizes in 16 bits
constexpr std::string_view delimiters = "{}=;";

// ---- Messages -------------------------------------------------------------------------

// A piece of the user's text for a message: a huge value is cut, not copied whole.
std::string clip(std::string_view text) {
    constexpr std::size_t limit = 40;
    if (text.size() <= limit) return std::string(text);
    std::size_t cut = limit;
    while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80) --cut;  // UTF-8
    return std::string(text.substr(0, cut)) + "...";
}

std::string quoted(std::string_view text) { return "'" + clip(text) + "'"; }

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

// ---- The text without comments and whitespace -----------------------------------------

class CompactText {
public:
    explicit CompactText(std::string_view text);
    std::string_view chars() const { return chars_; }
    int lineAt(std::size_t pos) const;  // the original line of chars()[pos]

private:
    std::string chars_;
    // (index in chars_, line) where each line's kept characters start: one entry per
    // line, not per character, so a long line costs nothing.
    std::vector<std::pair<std::size_t, int>> runs_;
};

CompactText::CompactText(std::string_view text) {
    chars_.reserve(text.size());
    int line = 1;
    for (std::size_t i = 0; i < text.size(); ++i) {
        char c = text[i];
        if (c == '\n') {
            ++line;
        } else if (c == '/' && i + 1 < text.size() && text[i + 1] == '/') {
            i = std::min(text.find('\n', i), text.size()) - 1;  // the '\n' is still counted
        } else if (c != ' ' && c != '\t' && c != '\r') {
            if (runs_.empty() || runs_.back().second != line) {
                runs_.emplace_back(chars_.size(), line);
            }
            chars_ += c;
        }
    }
}

int CompactText::lineAt(std::size_t pos) const {
    auto after = std::upper_bound(runs_.begin(), runs_.end(), pos,
                                  [](std::size_t p, const auto& run) { return p < run.first; });
    return after == runs_.begin() ? 1 : std::prev(after)->second;
}

// ---- Sections -------------------------------------------------------------------------

struct Entry {
    std::string_view key, value;
    std::size_t keyPos = 0, valuePos = 0;  // in the compact text
};

struct Section {
    std::string_view name;
    std::size_t pos = 0;  // of its name
    std::map<std::string_view, Entry> entries;
    bool used = false;  // read into the scene, so not warned about
};

// One kind of counted section, for the warning about those not read.
struct CountedKind {
    std::string_view prefix, countKey;
    std::size_t count;
};

class Parser {
public:
    Parser(std::string_view text, std::string source) : source_(std::move(source)), text_(text) {}
    Scene parse();

private:
    // Structure.
    void readSections();
    std::size_t readSection(Section& section, std::size_t pos);  // returns the pos after '}'
    std::size_t readEntry(Section& section, std::size_t keyPos, std::size_t equalsPos);

    // The scene.
    Scene buildScene(Section& header);
    void checkVersion(const Section& header) const;
    int imageSize(const Section& header, std::string_view key, int fallback) const;
    std::size_t count(const Section& header, const Entry& entry) const;
    Section& counted(std::string_view prefix, std::size_t index, const Entry& count);
    Material readMaterial(const Section& section);
    Sphere readSphere(const Section& section, std::size_t materialCount);
    Light readLight(const Section& section);
    std::uint32_t materialId(const Section& section, std::size_t materialCount) const;

    // Values.
    const Entry* find(const Section& section, std::string_view key) const;
    const Entry& require(const Section& section, std::string_view key) const;
    double number(const Section& section, const Entry& entry, std::string_view text,
                  std::size_t pos, std::size_t component = 0) const;
    double scalar(const Section& section, const Entry& entry) const;
    double whole(const Section& section, const Entry& entry) const;
    glm::dvec3 vector(const Section& section, std::string_view key,
                      std::optional<glm::dvec3> fallback, bool grey);

    // Messages: "source:line: message", or "source:line: Section: problem".
    void warnUnknownKeys(const Section& section, std::initializer_list<std::string_view> known);
    void warnUnusedSections(std::initializer_list<CountedKind> kinds);
    void warn(const Section& section, std::size_t pos, const std::string& problem);
    std::vector<std::string> sortedWarnings();
    [[noreturn]] void fail(const Section& section, std::size_t pos,
                           const std::string& problem) const;
    [[noreturn]] void fail(std::size_t pos, const std::string& message) const;
    [[noreturn]] void failAtLine(int line, const std::string& message) const;
    int lineAt(std::size_t pos) const { return text_.lineAt(pos); }

    std::string source_;
    CompactText text_;
    std::map<std::string_view, Section> sections_;
    std::vector<std::pair<int, std::string>> warnings_;  // with their line, to sort them
};

Scene Parser::parse() {
    readSections();
    auto header = sections_.find("Scene");
    if (header == sections_.end()) failAtLine(1, "Scene is missing");
    return buildScene(header->second);
}

void Parser::readSections() {
    std::string_view chars = text_.chars();
    std::size_t pos = 0;
    while (pos < chars.size()) {
        std::size_t brace = chars.find_first_of(delimiters, pos);
        std::string_view name = chars.substr(pos, brace - pos);
        if (brace == std::string_view::npos || chars[brace] != '{') {
            if (name.empty()) fail(brace, "unexpected '" + std::string(1, chars[brace]) + "'");
            fail(pos, "expected '{' after " + quoted(name));
        }
        if (name.empty()) fail(brace, "'{' without a section name");
        auto [it, added] = sections_.try_emplace(name);
        if (!added) {
            fail(pos, clip(name) + " is defined twice (first at line " +
                          std::to_string(lineAt(it->second.pos)) + ")");
        }
        it->second.name = name;
        it->second.pos = pos;
        pos = readSection(it->second, brace + 1);
    }
}

std::size_t Parser::readSection(Section& section, std::size_t pos) {
    std::string_view chars = text_.chars();
    for (;;) {
        std::size_t mark = chars.find_first_of(delimiters, pos);
        if (mark == std::string_view::npos) {
            fail(section, section.pos, "missing '}' (the section is never closed)");
        }
        std::string_view key = chars.substr(pos, mark - pos);
        char c = chars[mark];
        if (key.empty()) {
            if (c == '}') return mark + 1;
            if (c == '=') fail(section, mark, "missing key before '='");
            fail(section, mark, "unexpected '" + std::string(1, c) + "'");
        }
        if (c == '{') fail(section, pos, "missing '}' before section " + quoted(key));
        if (c != '=') fail(section, pos, "expected '=' after " + quoted(key));
        pos = readEntry(section, pos, mark);
    }
}

std::size_t Parser::readEntry(Section& section, std::size_t keyPos, std::size_t equalsPos) {
    std::string_view chars = text_.chars();
    std::string_view key = chars.substr(keyPos, equalsPos - keyPos);
    std::size_t valuePos = equalsPos + 1;
    std::size_t end = chars.find_first_of(delimiters, valuePos);
    if (end == std::string_view::npos || chars[end] != ';') {
        // The ';' belongs right after the value when the section or text ends there, and
        // on the key's line when another key or section follows (its value's end is lost).
        bool closes = end == std::string_view::npos || chars[end] == '}';
        fail(section, closes ? std::min(end, chars.size()) - 1 : keyPos,
             "missing ';' after the value of " + clip(key));
    }
    if (end == valuePos) fail(section, end, clip(key) + " has an empty value");
    Entry entry{key, chars.substr(valuePos, end - valuePos), keyPos, valuePos};
    auto [it, added] = section.entries.try_emplace(key, entry);
    if (!added) {
        fail(section, keyPos, clip(key) + " is set twice (first at line " +
                                  std::to_string(lineAt(it->second.keyPos)) + ")");
    }
    return end + 1;
}

// ---- The scene ------------------------------------------------------------------------

Scene Parser::buildScene(Section& header) {
    header.used = true;
    warnUnknownKeys(header, {"Version.Major", "Version.Minor", "Image.Width", "Image.Height",
                             "NumberOfMaterials", "NumberOfSpheres", "NumberOfLights"});
    checkVersion(header);
    Scene scene;
    scene.source = source_;
    scene.width = imageSize(header, "Image.Width", 640);
    scene.height = imageSize(header, "Image.Height", 480);
    const Entry& materials = require(header, "NumberOfMaterials");
    const Entry& spheres = require(header, "NumberOfSpheres");
    const Entry* lights = find(header, "NumberOfLights");
    std::size_t materialCount = count(header, materials);
    std::size_t sphereCount = count(header, spheres);
    std::size_t lightCount = lights ? count(header, *lights) : 0;

    for (std::size_t i = 0; i < materialCount; ++i)
        scene.materials.push_back(readMaterial(counted("Material", i, materials)));
    for (std::size_t i = 0; i < sphereCount; ++i)
        scene.spheres.push_back(readSphere(counted("Sphere", i, spheres), materialCount));
    for (std::size_t i = 0; i < lightCount; ++i)
        scene.lights.push_back(readLight(counted("Light", i, *lights)));

    warnUnusedSections({{"Material", "NumberOfMaterials", materialCount},
                        {"Sphere", "NumberOfSpheres", sphereCount},
                        {"Light", "NumberOfLights", lightCount}});
    scene.warnings = sortedWarnings();
    return scene;
}

void Parser::checkVersion(const Section& header) const {
    const Entry& majorEntry = require(header, "Version.Major");
    double major = whole(header, majorEntry);
    const Entry& minorEntry = require(header, "Version.Minor");
    double minor = whole(header, minorEntry);
    if (major != 1 || minor != 0) {
        fail(header, (major != 1 ? majorEntry : minorEntry).valuePos,
             "unsupported version " + numberText(major) + "." + numberText(minor) +
                 " (this program reads version 1.0)");
    }
}

int Parser::imageSize(const Section& header, std::string_view key, int fallback) const {
    const Entry* entry = find(header, key);
    if (!entry) return fallback;
    double size = whole(header, *entry);
    std::string what = std::string(key) + " " + numberText(size);
    if (size < 1) fail(header, entry->valuePos, what + " is not a positive size");
    if (size > maxImageSize) {
        fail(header, entry->valuePos,
             what + " is too large (at most 65535, the largest image a TGA file can hold)");
    }
    return static_cast<int>(size);
}

std::size_t Parser::count(const Section& header, const Entry& entry) const {
    double n = whole(header, entry);
    std::string what = std::string(entry.key) + " " + numberText(n);
    if (n < 0) fail(header, entry.valuePos, what + " is negative");
    if (n > maxCount) fail(header, entry.valuePos, what + " is too large (at most 1000000)");
    return static_cast<std::size_t>(n);
}

// Section `prefix``index`, which the `count` entry asks for.
Section& Parser::counted(std::string_view prefix, std::size_t index, const Entry& count) {
    std::string name = std::string(prefix) + std::to_string(index);
    auto it = sections_.find(name);
    if (it == sections_.end()) {
        fail(count.keyPos,
             name + " is missing (" + std::string(count.key) + " = " + clip(count.value) + ")");
    }
    it->second.used = true;
    return it->second;
}

Material Parser::readMaterial(const Section& section) {
    warnUnknownKeys(section, {"Diffuse", "Reflection"});
    Material material;
    material.line = lineAt(section.pos);
    material.diffuse = vector(section, "Diffuse", glm::dvec3(0.0), true);
    if (const Entry* reflection = find(section, "Reflection")) {
        material.reflection = scalar(section, *reflection);
    }
    return material;
}

Sphere Parser::readSphere(const Section& section, std::size_t materialCount) {
    warnUnknownKeys(section, {"Center", "Size", "Material.Id"});
    Sphere sphere;
    sphere.line = lineAt(section.pos);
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

Light Parser::readLight(const Section& section) {
    warnUnknownKeys(section, {"Position", "Intensity"});
    Light light;
    light.line = lineAt(section.pos);
    light.position = vector(section, "Position", std::nullopt, false);
    light.intensity = vector(section, "Intensity", std::nullopt, true);
    return light;
}

std::uint32_t Parser::materialId(const Section& section, std::size_t materialCount) const {
    const Entry* entry = find(section, "Material.Id");
    double id = entry ? whole(section, *entry) : 0;
    if (id < 0 || id >= static_cast<double>(materialCount)) {
        fail(section, entry ? entry->valuePos : section.pos,
             "Material.Id " + numberText(id) + (entry ? "" : " (the default)") +
                 " is out of range (" + plural(materialCount, "material") + ")");
    }
    return static_cast<std::uint32_t>(id);
}

// ---- Values ---------------------------------------------------------------------------

const Entry* Parser::find(const Section& section, std::string_view key) const {
    auto it = section.entries.find(key);
    return it == section.entries.end() ? nullptr : &it->second;
}

const Entry& Parser::require(const Section& section, std::string_view key) const {
    if (const Entry* entry = find(section, key)) return *entry;
    fail(section, section.pos, std::string(key) + " is missing");
}

// `text` at `pos` is the entry's value, or its component number `component` (from 1).
double Parser::number(const Section& section, const Entry& entry, std::string_view text,
                      std::size_t pos, std::size_t component) const {
    Number n = parseNumber(text);
    if (n.problem) {
        std::string which = component ? " component " + std::to_string(component) : "";
        fail(section, pos, std::string(entry.key) + which + " " + quoted(text) + " " + n.problem);
    }
    return n.value;
}

double Parser::scalar(const Section& section, const Entry& entry) const {
    return number(section, entry, entry.value, entry.valuePos);
}

// Any integral number, as atol would read it: 640, 640.0, 6.4e2.
double Parser::whole(const Section& section, const Entry& entry) const {
    double value = scalar(section, entry);
    if (std::trunc(value) != value) {
        fail(section, entry.valuePos,
             std::string(entry.key) + " " + quoted(entry.value) + " is not a whole number");
    }
    return value;
}

// x,y,z, or a single grey g where `grey` allows it. As in the tutorial, another count of
// components falls back to `fallback` (with a warning); a key without one must be right.
glm::dvec3 Parser::vector(const Section& section, std::string_view key,
                          std::optional<glm::dvec3> fallback, bool grey) {
    const Entry* entry = fallback ? find(section, key) : &require(section, key);
    if (!entry) return *fallback;
    std::string_view text = entry->value;
    glm::dvec3 v{0.0};
    std::size_t count = 0;  // counted, not stored: a huge value needs no huge vector
    for (std::size_t start = 0;;) {
        std::size_t comma = std::min(text.find(',', start), text.size());
        double x = number(section, *entry, text.substr(start, comma - start),
                          entry->valuePos + start, count + 1);
        if (count < 3) v[static_cast<glm::length_t>(count)] = x;
        ++count;
        if (comma == text.size()) break;
        start = comma + 1;
    }
    if (count == 3) return v;
    if (count == 1 && grey) return glm::dvec3(v.x);
    std::string what = std::string(key) + " has " + plural(count, "component");
    if (!fallback) {
        fail(section, entry->valuePos, what + (grey ? " (it needs 1 or 3)" : " (it needs 3)"));
    }
    warn(section, entry->valuePos, what + ", using the default");
    return *fallback;
}

// ---- Messages -------------------------------------------------------------------------

void Parser::warnUnknownKeys(const Section& section,
                             std::initializer_list<std::string_view> known) {
    for (const auto& [key, entry] : section.entries) {
        if (std::find(known.begin(), known.end(), key) != known.end()) continue;
        warn(section, entry.keyPos, "unknown key " + quoted(key) + " ignored");
    }
}

void Parser::warnUnusedSections(std::initializer_list<CountedKind> kinds) {
    auto isDigit = [](char c) { return c >= '0' && c <= '9'; };
    for (const auto& [name, section] : sections_) {
        if (section.used) continue;
        auto kind = std::find_if(kinds.begin(), kinds.end(), [&](const CountedKind& k) {
            std::string_view index = name.substr(std::min(k.prefix.size(), name.size()));
            return name.starts_with(k.prefix) && !index.empty() &&
                   std::all_of(index.begin(), index.end(), isDigit);
        });
        if (kind == kinds.end()) {
            warn(section, section.pos, "unknown section ignored");
        } else {
            warn(section, section.pos, "section ignored (" + std::string(kind->countKey) + " = " +
                                           std::to_string(kind->count) + ")");
        }
    }
}

void Parser::warn(const Section& section, std::size_t pos, const std::string& problem) {
    int line = lineAt(pos);
    warnings_.emplace_back(line, source_ + ":" + std::to_string(line) + ": " + clip(section.name) +
                                     ": " + problem);
}

std::vector<std::string> Parser::sortedWarnings() {
    std::stable_sort(warnings_.begin(), warnings_.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    std::vector<std::string> sorted;
    sorted.reserve(warnings_.size());
    for (auto& warning : warnings_) sorted.push_back(std::move(warning.second));
    return sorted;
}

void Parser::fail(const Section& section, std::size_t pos, const std::string& problem) const {
    fail(pos, clip(section.name) + ": " + problem);
}

void Parser::fail(std::size_t pos, const std::string& message) const {
    failAtLine(lineAt(pos), message);
}

void Parser::failAtLine(int line, const std::string& message) const {
    throw InputError(source_ + ":" + std::to_string(line) + ": " + message);
}

// ---- Files ----------------------------------------------------------------------------

// An image or an executable given by mistake would only give a baffling syntax error.
void refuseBinary(std::string_view text, const std::string& source) {
    auto isControl = [](char c) {
        auto u = static_cast<unsigned char>(c);
        return (u < 0x20 && c != '\t' && c != '\n' && c != '\r') || u == 0x7F;
    };
    auto bad = std::find_if(text.begin(), text.end(), isControl);
    if (bad == text.end()) return;
    long line = 1 + std::count(text.begin(), bad, '\n');
    const char* hex = "0123456789ABCDEF";
    auto u = static_cast<unsigned char>(*bad);
    std::string what =
        u == 0 ? "a NUL byte" : std::string("control character 0x") + hex[u >> 4] + hex[u & 15];
    throw InputError(source + ":" + std::to_string(line) + ": contains " + what +
                     ": not a scene text file");
}

std::string readFile(const std::filesystem::path& path, const std::string& source) {
    std::error_code ignored;  // a status we cannot get shows up as a failure to open
    auto type = std::filesystem::status(path, ignored).type();
    if (type == std::filesystem::file_type::not_found) throw InputError(source + ": no such file");
    if (type == std::filesystem::file_type::directory) {
        throw InputError(source + ": is a directory, not a scene file");
    }
    errno = 0;
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        std::string reason = errno ? ": " + std::generic_category().message(errno) : "";
        throw InputError(source + ": cannot be opened" + reason);
    }
    std::string text;
    char chunk[1 << 16];
    while (in.read(chunk, sizeof chunk) || in.gcount() > 0) {
        text.append(chunk, static_cast<std::size_t>(in.gcount()));
    }
    if (in.bad()) throw InputError(source + ": cannot be read");
    return text;
}

}  // namespace

Scene parseScene(std::string_view text, std::string source) {
    if (text.starts_with("\xEF\xBB\xBF")) text.remove_prefix(3);  // a UTF-8 byte-order mark
    return Parser(text, std::move(source)).parse();
}

Scene loadScene(const std::filesystem::path& path) {
    std::string source = path.string();
    std::string text = readFile(path, source);
    refuseBinary(text, source);
    return parseScene(text, std::move(source));
}

}  // namespace rt
