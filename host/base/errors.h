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

// A Vulkan device that failed under the program: out of memory, lost, or another error of
// its driver (host/vulkan/device_errors.h words them). Exit 1 like any RuntimeError; the kind
// lets the render layer try smaller bands and the preview offer the CPU backend.
class DeviceError : public RuntimeError {
public:
    enum class Kind { outOfMemory, lost, other };
    // The message is "problem: advice". `smallerMayFit`: the failure came from allocating what
    // a band needs, which fewer rows shrink.
    DeviceError(Kind kind, bool smallerMayFit, const std::string& problem, const std::string& advice)
        : RuntimeError(problem + ": " + advice), kind_(kind), smallerMayFit_(smallerMayFit),
          problem_(problem) {}
    Kind kind() const { return kind_; }
    bool smallerMayFit() const { return smallerMayFit_; }
    // What failed, without the advice: "the GPU was lost (VK_ERROR_DEVICE_LOST) while ...".
    const std::string& problem() const { return problem_; }

private:
    Kind kind_;
    bool smallerMayFit_;
    std::string problem_;
};

inline constexpr int exitInputError = 2;
inline constexpr int exitRuntimeError = 1;

}  // namespace rt
