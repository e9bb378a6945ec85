#include "preview/keys.h"

#include <array>

namespace rt {

namespace {

constexpr std::array bindings{
    KeyBinding{"M", U"mM", Action::cycleMethod, "next method"},
    KeyBinding{"B", U"bB", Action::switchBackend, "switch backend: GPU (Vulkan compute) / CPU"},
    KeyBinding{"R", U"rR", Action::retryGpu, "after the GPU was lost: try it again"},
    KeyBinding{"+", U"+=", Action::moreSamples, "more samples per pixel: 1, adaptive, 4, 16 ... 1024"},
    KeyBinding{"-", U"-_", Action::fewerSamples, "fewer samples per pixel"},
    KeyBinding{"S", U"sS", Action::save, "save the image shown (the next free file name)"},
    KeyBinding{"F1", U"", Action::help, "print this list"},
    KeyBinding{"Esc, Q", U"qQ", Action::quit, "quit"},
};

}  // namespace

std::span<const KeyBinding> keyBindings() { return bindings; }

std::optional<Action> actionForCharacter(char32_t character) {
    for (const KeyBinding& binding : bindings)
        if (binding.characters.find(character) != std::u32string_view::npos) return binding.action;
    return std::nullopt;
}

std::string keyList() {
    std::string list;
    for (const KeyBinding& binding : bindings) {
        std::string keys(binding.keys);
        keys.resize(8, ' ');
        list += "  " + keys + std::string(binding.meaning) + "\n";
    }
    return list;
}

}  // namespace rt
