// What the preview's keys do. Letters and + / - are read as typed characters (so they follow
// the keyboard layout, and the keypad's + and - work too); Esc and F1 are keys without one.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace rt {

enum class Action { cycleMethod, switchBackend, retryGpu, moreSamples, fewerSamples, save, help, quit };

struct KeyBinding {
    std::string_view keys;            // as the key list shows them
    std::u32string_view characters;  // the typed characters that mean this action
    Action action;
    std::string_view meaning;
};

std::span<const KeyBinding> keyBindings();
std::optional<Action> actionForCharacter(char32_t character);
std::string keyList();  // one line per binding, for F1 and the README

}  // namespace rt
