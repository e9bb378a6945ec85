#include "scene/sections.h"

#include "scene/scene_file.h"

#include <algorithm>
#include <functional>
#include <optional>

namespace rt::scene {

namespace {

constexpr std::string_view delimiters = "{}=;";
// Up to this many keys a section checks for a repeated key by comparing them one by one;
// beyond, with a NameIndex of its own (so a section of a million keys stays linear and lean).
constexpr std::size_t fewKeys = 16;

std::uint32_t findFirst(std::string_view text, std::string_view what, std::uint32_t pos) {
    const std::size_t found = text.find_first_of(what, pos);
    return found == std::string_view::npos ? std::uint32_t(text.size()) : std::uint32_t(found);
}

}  // namespace

std::string clip(std::string_view text) {
    constexpr std::size_t limit = 40;
    if (text.size() <= limit) return std::string(text);
    std::size_t cut = limit;
    while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80) --cut;  // UTF-8
    return std::string(text.substr(0, cut)) + "...";
}

std::string quoted(std::string_view text) { return "'" + clip(text) + "'"; }

const Entry* Entries::find(std::string_view key) const {
    const auto it = std::find_if(list.begin(), list.end(), [&](const Entry& e) { return e.key == key; });
    return it == list.end() ? nullptr : &*it;
}

Sections::Sections(std::string text, std::string source)
    : source_(std::move(source)), text_(std::move(text)) {
    if (text_.size() > maxSceneBytes)
        throw InputError(source_ + ": is larger than a scene file may be (1 GiB)");
    compact();
    readSections();
}

// Drops comments and white space, writing each kept character over the text itself.
void Sections::compact() {
    std::uint32_t line = 1;
    std::size_t kept = 0;
    const std::size_t size = text_.size();
    for (std::size_t i = 0; i < size; ++i) {
        const char c = text_[i];
        if (c == '\n') {
            ++line;
        } else if (c == '/' && i + 1 < size && text_[i + 1] == '/') {
            i = std::min(text_.find('\n', i), size) - 1;  // the '\n' is still counted
        } else if (c != ' ' && c != '\t' && c != '\r') {
            if (lines_.empty() || lines_.back().line != line)
                lines_.push_back({std::uint32_t(kept), line});
            text_[kept++] = c;
        }
    }
    text_.resize(kept);
    text_.shrink_to_fit();
    lines_.shrink_to_fit();
}

int Sections::lineAt(std::uint32_t pos) const {
    const auto after = std::upper_bound(lines_.begin(), lines_.end(), pos,
                                        [](std::uint32_t p, const LineStart& l) { return p < l.pos; });
    return after == lines_.begin() ? 1 : int(std::prev(after)->line);
}

void Sections::readSections() {
    const std::string_view chars = text_;
    std::uint32_t pos = 0;
    while (pos < chars.size()) {
        const std::uint32_t brace = findFirst(chars, delimiters, pos);
        const std::string_view name = chars.substr(pos, brace - pos);
        if (brace == chars.size() || chars[brace] != '{') {
            if (name.empty()) fail(brace, "unexpected '" + std::string(1, chars[brace]) + "'");
            fail(pos, "expected '{' after " + quoted(name));
        }
        if (name.empty()) fail(brace, "'{' without a section name");
        if (const std::uint32_t* first = index_.find(name)) {
            fail(pos, clip(name) + " is defined twice (first at line " +
                          std::to_string(lineAt(sections_[*first].name.pos)) + ")");
        }
        Section section{.name = {pos, std::uint32_t(name.size())}};
        pos = readSection(section, brace + 1);
        sections_.push_back(section);
        index_.insert(name, std::uint32_t(sections_.size() - 1));
    }
    sections_.shrink_to_fit();
    std::vector<Entry>().swap(scratch_);
}

std::uint32_t Sections::readSection(Section& section, std::uint32_t pos) {
    const std::string_view chars = text_;
    section.body.pos = pos;
    scratch_.clear();
    const auto keyAt = [this](std::uint32_t p) { return this->keyAt(p); };
    std::optional<NameIndex<decltype(keyAt)>> manyKeys;  // of key positions, past fewKeys
    for (;;) {
        const std::uint32_t mark = findFirst(chars, delimiters, pos);
        if (mark == chars.size()) fail(section, section.name.pos, "missing '}' (the section is never closed)");
        const std::string_view key = chars.substr(pos, mark - pos);
        const char c = chars[mark];
        if (key.empty()) {
            if (c == '}') {
                section.body.size = mark - section.body.pos;
                return mark + 1;
            }
            if (c == '=') fail(section, mark, "missing key before '='");
            fail(section, mark, "unexpected '" + std::string(1, c) + "'");
        }
        if (c == '{') fail(section, pos, "missing '}' before section " + quoted(key));
        if (c != '=') fail(section, pos, "expected '=' after " + quoted(key));

        const std::uint32_t valuePos = mark + 1;
        const std::uint32_t end = findFirst(chars, delimiters, valuePos);
        if (end == chars.size() || chars[end] != ';') {
            // The ';' belongs right after the value when the section or text ends there, and
            // on the key's line when another key or section follows (its value's end is lost).
            const bool closes = end == chars.size() || chars[end] == '}';
            fail(section, closes ? end - 1 : pos, "missing ';' after the value of " + clip(key));
        }
        if (end == valuePos) fail(section, end, clip(key) + " has an empty value");

        std::uint32_t firstPos = pos;  // of the same key earlier in the section, if any
        if (scratch_.size() < fewKeys) {
            for (const Entry& e : scratch_)
                if (e.key == key) firstPos = e.keyPos;
            scratch_.push_back({.key = key, .keyPos = pos});
        } else {
            if (!manyKeys) {
                manyKeys.emplace(keyAt);
                for (const Entry& e : scratch_) manyKeys->insert(e.key, e.keyPos);
            }
            firstPos = manyKeys->insert(key, pos);
        }
        if (firstPos != pos) {
            fail(section, pos, clip(key) + " is set twice (first at line " +
                                   std::to_string(lineAt(firstPos)) + ")");
        }
        pos = end + 1;
    }
}

std::string_view Sections::keyAt(std::uint32_t pos) const {
    return std::string_view(text_).substr(pos, findFirst(text_, "=", pos) - pos);
}

Section* Sections::find(std::string_view name) {
    const std::uint32_t* index = index_.find(name);
    return index ? &sections_[*index] : nullptr;
}

// The body was checked when it was read: every entry is `key=value;`.
Entries Sections::entries(const Section& section) const {
    Entries entries{.section = &section};
    const std::string_view chars = text_;
    const std::uint32_t end = section.body.pos + section.body.size;
    for (std::uint32_t pos = section.body.pos; pos < end;) {
        const std::uint32_t equals = findFirst(chars, "=", pos);
        const std::uint32_t semicolon = findFirst(chars, ";", equals);
        entries.list.push_back({.key = chars.substr(pos, equals - pos),
                                .value = chars.substr(equals + 1, semicolon - equals - 1),
                                .keyPos = pos,
                                .valuePos = equals + 1});
        pos = semicolon + 1;
    }
    return entries;
}

void Sections::fail(const Section& section, std::uint32_t pos, const std::string& problem) const {
    fail(pos, clip(name(section)) + ": " + problem);
}

void Sections::fail(std::uint32_t pos, const std::string& message) const {
    failAtLine(lineAt(pos), message);
}

void Sections::failAtLine(int line, const std::string& message) const {
    throw InputError(source_ + ":" + std::to_string(line) + ": " + message);
}

}  // namespace rt::scene
