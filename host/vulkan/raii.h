// The one include of vulkan_raii.hpp, precompiled for host/vulkan/ (it costs seconds per
// translation unit). VULKAN_HPP_NO_CONSTRUCTORS comes from CMake: structs are aggregates,
// filled with designated initialisers.
#pragma once

#include <vulkan/vulkan_raii.hpp>
