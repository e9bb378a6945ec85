#include "fault_config.h"

#include <cstdlib>
#include <iostream>
#include <mutex>
#include <stdexcept>

namespace rt::fault {

namespace {

constexpr std::array<std::pair<std::string_view, VkResult>, 11> results{{
    {"VK_ERROR_OUT_OF_HOST_MEMORY", VK_ERROR_OUT_OF_HOST_MEMORY},
    {"VK_ERROR_OUT_OF_DEVICE_MEMORY", VK_ERROR_OUT_OF_DEVICE_MEMORY},
    {"VK_ERROR_INITIALIZATION_FAILED", VK_ERROR_INITIALIZATION_FAILED},
    {"VK_ERROR_DEVICE_LOST", VK_ERROR_DEVICE_LOST},
    {"VK_ERROR_MEMORY_MAP_FAILED", VK_ERROR_MEMORY_MAP_FAILED},
    {"VK_ERROR_FRAGMENTED_POOL", VK_ERROR_FRAGMENTED_POOL},
    {"VK_ERROR_OUT_OF_POOL_MEMORY", VK_ERROR_OUT_OF_POOL_MEMORY},
    {"VK_ERROR_FRAGMENTATION", VK_ERROR_FRAGMENTATION},
    {"VK_ERROR_SURFACE_LOST_KHR", VK_ERROR_SURFACE_LOST_KHR},
    {"VK_ERROR_OUT_OF_DATE_KHR", VK_ERROR_OUT_OF_DATE_KHR},
    {"VK_ERROR_NATIVE_WINDOW_IN_USE_KHR", VK_ERROR_NATIVE_WINDOW_IN_USE_KHR},
}};

struct State {
    std::mutex mutex;
    std::vector<Rule> rules;
    std::array<std::uint64_t, faultable.size()> calls{};
    std::string injected;  // one line a fault: "injected vkQueueSubmit 3 VK_ERROR_DEVICE_LOST"
};

State& state() {
    static State* s = [] {
        auto* made = new State;  // never freed: calls may come while the process exits
        if (const char* text = std::getenv("RT_FAULT")) {
            try {
                made->rules = parseRules(text);
            } catch (const std::invalid_argument& error) {
                // A layer cannot refuse to load; a rule that is not understood must not pass
                // unnoticed as "nothing failed", so the process ends here.
                std::cerr << "VK_LAYER_RT_fault_injection: RT_FAULT=" << text << ": "
                          << error.what() << '\n';
                std::abort();
            }
        }
        return made;
    }();
    return *s;
}

std::uint64_t parseCount(std::string_view digits) {
    if (digits.empty()) throw std::invalid_argument("no call number");
    std::uint64_t n = 0;
    for (const char c : digits) {
        if (c < '0' || c > '9') throw std::invalid_argument("call number is not a number");
        n = n * 10 + std::uint64_t(c - '0');
    }
    if (n == 0) throw std::invalid_argument("calls are counted from 1");
    return n;
}

}  // namespace

std::optional<VkResult> resultNamed(std::string_view name) {
    for (const auto& [n, r] : results)
        if (n == name) return r;
    return std::nullopt;
}

std::string_view nameOf(VkResult result) {
    for (const auto& [n, r] : results)
        if (r == result) return n;
    return "VK_RESULT_?";
}

std::vector<Rule> parseRules(std::string_view text) {
    std::vector<Rule> rules;
    while (!text.empty()) {
        const std::size_t comma = text.find(',');
        const std::string_view item = text.substr(0, comma);
        text = comma == std::string_view::npos ? std::string_view{} : text.substr(comma + 1);
        const std::size_t first = item.find(':');
        const std::size_t second = first == std::string_view::npos ? first : item.find(':', first + 1);
        if (second == std::string_view::npos)
            throw std::invalid_argument("give FUNCTION:N:RESULT (N+ for that call and later ones)");
        Rule rule{};
        const std::string_view function = item.substr(0, first);
        std::size_t index = 0;
        while (index < faultable.size() && faultable[index] != function) ++index;
        if (index == faultable.size())
            throw std::invalid_argument(std::string(function) + " is not a function this layer fails");
        rule.function = index;
        std::string_view count = item.substr(first + 1, second - first - 1);
        rule.andLater = !count.empty() && count.back() == '+';
        if (rule.andLater) count.remove_suffix(1);
        rule.call = parseCount(count);
        const auto result = resultNamed(item.substr(second + 1));
        if (!result) throw std::invalid_argument(std::string(item.substr(second + 1)) + " is not a result this layer knows");
        rule.result = *result;
        rules.push_back(rule);
    }
    return rules;
}

std::optional<VkResult> countCall(std::size_t function) {
    State& s = state();
    const std::lock_guard lock(s.mutex);
    const std::uint64_t call = ++s.calls[function];
    for (const Rule& rule : s.rules)
        if (rule.function == function && (call == rule.call || (rule.andLater && call > rule.call))) {
            s.injected += "injected " + std::string(faultable[function]) + " " +
                          std::to_string(call) + " " + std::string(nameOf(rule.result)) + "\n";
            return rule.result;
        }
    return std::nullopt;
}

std::string countReport() {
    State& s = state();
    const std::lock_guard lock(s.mutex);
    std::string report;
    for (std::size_t i = 0; i < faultable.size(); ++i)
        report += std::string(faultable[i]) + " " + std::to_string(s.calls[i]) + "\n";
    return report + s.injected;
}

bool hideFloat64() {
    static const bool hide = [] {
        const char* value = std::getenv("RT_FAULT_NO_FLOAT64");
        return value && std::string_view(value) == "1";
    }();
    return hide;
}

}  // namespace rt::fault
