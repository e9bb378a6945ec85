// Where a failing Vulkan call (vk::raii throws a vk::SystemError) becomes a DeviceError that
// names the operation it broke and what the user can do: one message, exit 1
// (host/base/exit_code.h). Each call site that can fail says what it was doing.
#pragma once

#include "base/errors.h"
#include "vulkan/raii.h"

#include <string_view>

namespace rt::vulkan {

class Context;

// `operation` reads after "while": "allocating a band's buffers on the GPU".
// `smallerMayFit`: what failed was sized by the band (host/render/band_render.cpp retries it).
[[noreturn]] void throwDeviceError(std::string_view operation, const vk::SystemError& error,
                                   bool smallerMayFit = false);

// Waits until the device has finished all it was given, ignoring its failure: after a submit
// or wait failed, what the work uses must not be destroyed while it may still run. A lost
// device returns at once.
void settle(const Context& context) noexcept;

// Runs `work`, which submits to the queue or waits on it: a Vulkan failure in it settles the
// device, then becomes a DeviceError naming `operation`. (Objects made in constructors name
// theirs in a function-try-block: device_scene.h, trace_pipeline.cpp.)
template <class Work>
decltype(auto) duringWork(const Context& context, std::string_view operation, const Work& work) {
    try {
        return work();
    } catch (const vk::SystemError& error) {
        settle(context);
        throwDeviceError(operation, error);
    }
}

}  // namespace rt::vulkan
