// The syntax of the v1.0 format, before any meaning: the text without comments and white space,
// cut into `Name { key = value; ... }` sections, with the original line of every character.
// Lean on huge files: the compact text is made in place in the file's own buffer, a section
// costs 20 bytes plus about 8 of index, and entries are not kept but read again from a
// section's body when the scene asks for them. Linear time throughout.
#pragma once

#include "base/errors.h"

#include <cstdint>
#include <functional>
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

// Names in the compact text, found by hashing: an open-addressing table of 32-bit values (a
// section's index, a key's position), each value's name read back from the text by `NameOf`
// when it is compared. 4 bytes a slot, between a quarter and half full, no node per name.
template <class NameOf>
class NameIndex {
public:
    explicit NameIndex(NameOf nameOf) : nameOf_(nameOf), slots_(16, empty) {}

    // The value already in under `name`, or `value`, which is then added.
    std::uint32_t insert(std::string_view name, std::uint32_t value) {
        if (2 * (count_ + 1) > slots_.size()) grow();
        std::uint32_t& slot = slots_[slotOf(name)];
        if (slot == empty) {
            slot = value;
            ++count_;
        }
        return slot;
    }

    const std::uint32_t* find(std::string_view name) const {
        const std::uint32_t& slot = slots_[slotOf(name)];
        return slot == empty ? nullptr : &slot;
    }

private:
    static constexpr std::uint32_t empty = ~std::uint32_t(0);

    std::size_t slotOf(std::string_view name) const {
        const std::size_t mask = slots_.size() - 1;
        std::size_t i = std::hash<std::string_view>{}(name) & mask;
        while (slots_[i] != empty && nameOf_(slots_[i]) != name) i = (i + 1) & mask;
        return i;
    }

    void grow() {
        std::vector<std::uint32_t> old(2 * slots_.size(), empty);
        old.swap(slots_);
        for (const std::uint32_t value : old)
            if (value != empty) slots_[slotOf(nameOf_(value))] = value;
    }

    NameOf nameOf_;
    std::vector<std::uint32_t> slots_;  // a power of two of them, for the mask
    std::size_t count_ = 0;
};

class Sections {
public:
    // Compacts `text` in place and reads its sections. Throws InputError
    // ("source:line: Section: problem") at the first syntax error.
    Sections(std::string text, std::string source);
    Sections(const Sections&) = delete;  // its index refers to it
    Sections& operator=(const Sections&) = delete;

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
    std::string_view keyAt(std::uint32_t pos) const;  // the key that starts at pos

    std::string source_;
    std::string text_;
    struct LineStart {
        std::uint32_t pos, line;  // compact text from pos on comes from line `line`
    };
    std::vector<LineStart> lines_;  // one per line that keeps a character, not per character
    std::vector<Section> sections_;
    struct SectionName {
        const Sections* sections;
        std::string_view operator()(std::uint32_t index) const {
            return sections->name(sections->sections_[index]);
        }
    };
    NameIndex<SectionName> index_{SectionName{this}};
    std::vector<Entry> scratch_;  // the entries of the section being read
};

// A piece of the user's text for a message: a huge value is cut, not copied whole.
std::string clip(std::string_view text);
std::string quoted(std::string_view text);

}  // namespace rt::scene
