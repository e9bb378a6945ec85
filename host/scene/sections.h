// The syntax of the v1.0 format, before any meaning: the text without comments and white space,
// cut into `Name { key = value; ... }` sections, with the original line of every character.
// Lean on huge files: the compact text is made in place in the file's own buffer, a section
// costs 20 bytes plus about 8 of index, and entries are not kept but read again from a
// section's body when the scene asks for them. Linear time throughout.
#pragma once

#include "errors.h"

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace rt::scene {

// A piece of the compact text. A scene text is at most maxSceneBytes (1 GiB), so 32 bits hold
// any position in it.
struct Span {
    std::uint32_t pos = 0, size = 0;
};

struct Section {
    Span name;
    Span body;  // between '{' and '}'
    bool used = false;  // read into the scene, so not warned about
};

struct Entry {
    std::string_view key, value;
    std::uint32_t keyPos = 0, valuePos = 0;
};

// A section's entries, in the order written; a key appears once.
struct Entries {
    const Section* section = nullptr;
    std::vector<Entry> list;
    const Entry* find(std::string_view key) const;
};

class Sections {
public:
    // Compacts `text` in place and reads its sections. Throws InputError
    // ("source:line: Section: problem") at the first syntax error.
    Sections(std::string text, std::string source);

    const std::string& source() const { return source_; }
    std::string_view text(Span span) const { return std::string_view(text_).substr(span.pos, span.size); }
    std::string_view name(const Section& section) const { return text(section.name); }
    int lineAt(std::uint32_t pos) const;  // the original line of the compact text's pos

    std::vector<Section>& all() { return sections_; }  // in the order of the file
    Section* find(std::string_view name);
    Entries entries(const Section& section) const;

    [[noreturn]] void fail(const Section& section, std::uint32_t pos, const std::string& problem) const;
    [[noreturn]] void fail(std::uint32_t pos, const std::string& message) const;
    [[noreturn]] void failAtLine(int line, const std::string& message) const;

private:
    void compact();
    void readSections();
    std::uint32_t readSection(Section& section, std::uint32_t pos);  // returns the pos after '}'
    void index(const Section& section);
    std::uint32_t& slotFor(std::string_view name);

    std::string source_;
    std::string text_;
    struct LineStart {
        std::uint32_t pos, line;  // compact text from pos on comes from line `line`
    };
    std::vector<LineStart> lines_;  // one per line that keeps a character, not per character
    std::vector<Section> sections_;
    std::vector<std::uint32_t> slots_;  // open addressing by name: index + 1, or 0 when empty
    std::vector<Entry> scratch_;        // the entries of the section being read
};

// A piece of the user's text for a message: a huge value is cut, not copied whole.
std::string clip(std::string_view text);
std::string quoted(std::string_view text);

}  // namespace rt::scene
