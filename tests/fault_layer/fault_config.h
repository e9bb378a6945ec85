// What the fault-injection layer is asked to do, read once from the environment:
//   RT_FAULT=FUNCTION:N:RESULT[,...]   fail the Nth call of FUNCTION (counted from 1, over the
//                                      whole process) with RESULT; N+ fails it and every later one
//   RT_FAULT_COUNT=FILE                at each vkDestroyInstance, write every intercepted
//                                      function's calls so far, and the faults injected, to FILE
//   RT_FAULT_NO_FLOAT64=1              vkGetPhysicalDeviceFeatures says no shaderFloat64, as on a
//                                      device without it
// Kept apart from the layer's Vulkan plumbing so that the rules are in one small file.
#pragma once

#include <vulkan/vulkan.h>

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace rt::fault {

// The functions the layer intercepts and may fail, in the order the count file lists them.
inline constexpr std::array<std::string_view, 11> faultable{
    "vkAllocateMemory",      "vkCreateBuffer",         "vkMapMemory",
    "vkCreateComputePipelines", "vkCreateDescriptorPool", "vkAllocateDescriptorSets",
    "vkQueueSubmit",         "vkWaitForFences",        "vkCreateSwapchainKHR",
    "vkAcquireNextImageKHR", "vkQueuePresentKHR"};

struct Rule {
    std::size_t function;  // index into faultable
    std::uint64_t call;    // 1-based
    bool andLater;         // N+: this call and every later one
    VkResult result;
};

std::vector<Rule> parseRules(std::string_view text);  // throws std::invalid_argument
std::optional<VkResult> resultNamed(std::string_view name);
std::string_view nameOf(VkResult result);

// Counts one call of faultable[function]; the result to fail it with, if a rule says so.
std::optional<VkResult> countCall(std::size_t function);
// Every function's count and the faults injected, as the count file holds them.
std::string countReport();
// RT_FAULT_NO_FLOAT64: the device is to seem to have no shaderFloat64.
bool hideFloat64();

}  // namespace rt::fault
