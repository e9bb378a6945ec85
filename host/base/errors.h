// The two kinds of failure the program reports, and the exit codes main() gives them.
#pragma once

#include <stdexcept>
#include <string>

namespace rt {

// Bad input from the user: a scene file, a command-line option, an image size.
// main() exits with 2.
class InputError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Anything that goes wrong around correct input: no Vulkan device, out of memory,
// an output file that cannot be written. main() exits with 1.
class RuntimeError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

inline constexpr int exitInputError = 2;
inline constexpr int exitRuntimeError = 1;

}  // namespace rt
