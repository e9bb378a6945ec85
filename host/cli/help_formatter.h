// --help in words: an option shows the value it takes as its option_text says it
// (`--backend gpu|cpu`), a flag or a positional nothing more. CLI11's own type names, value
// mappings (`ENUM:value in {cpu->1,gpu->0}`) and Needs/Excludes lists never appear: the
// descriptions say what goes together. help2man turns this --help into the man page.
#pragma once

#include <CLI/CLI.hpp>

#include <string>

namespace rt {

class HelpFormatter : public CLI::Formatter {
public:
    std::string make_option_opts(const CLI::Option* option) const override {
        const std::string& text = option->get_option_text();
        return text.empty() ? "" : " " + text;
    }
};

}  // namespace rt
