// VK_LAYER_RT_fault_injection: fails the Nth call of a Vulkan function with a chosen result,
// and counts the calls a run makes (fault_config.h says how to ask). Built with the tests
// (docs/reliability.md). Enabled by VK_INSTANCE_LAYERS, it sits between the application and
// the layers the application enables itself (the loader puts environment layers nearer the
// application): the validation layer below never sees a call this layer failed, just as a
// driver's failure leaves nothing created for it to track.
//
// A failed call is not passed down: nothing is created, and every output handle is
// VK_NULL_HANDLE. After a VK_ERROR_DEVICE_LOST (injected into any function) the device stays
// lost, as a real one does: vkQueueSubmit, vkWaitForFences, vkAcquireNextImageKHR and
// vkQueuePresentKHR return VK_ERROR_DEVICE_LOST without calling down, and vkDeviceWaitIdle
// and vkQueueWaitIdle call down (so the work really ends and the layers below see it end)
// and then return VK_ERROR_DEVICE_LOST. Creating and destroying objects goes on working,
// which the spec allows of a lost device.
#include "fault_config.h"

#include <vulkan/vk_layer.h>

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <mutex>
#include <unordered_map>

namespace rt::fault {
namespace {

using Key = void*;
Key keyOf(const void* dispatchable) { return *static_cast<void* const*>(dispatchable); }

struct InstanceData {
    VkInstance instance = VK_NULL_HANDLE;
    PFN_vkGetInstanceProcAddr next = nullptr;
    PFN_vkDestroyInstance destroyInstance = nullptr;
    PFN_vkGetPhysicalDeviceFeatures getPhysicalDeviceFeatures = nullptr;
};

struct DeviceData {
    PFN_vkGetDeviceProcAddr next = nullptr;
    PFN_vkDestroyDevice destroyDevice = nullptr;
    PFN_vkAllocateMemory allocateMemory = nullptr;
    PFN_vkCreateBuffer createBuffer = nullptr;
    PFN_vkMapMemory mapMemory = nullptr;
    PFN_vkCreateComputePipelines createComputePipelines = nullptr;
    PFN_vkCreateDescriptorPool createDescriptorPool = nullptr;
    PFN_vkAllocateDescriptorSets allocateDescriptorSets = nullptr;
    PFN_vkQueueSubmit queueSubmit = nullptr;
    PFN_vkWaitForFences waitForFences = nullptr;
    PFN_vkDeviceWaitIdle deviceWaitIdle = nullptr;
    PFN_vkQueueWaitIdle queueWaitIdle = nullptr;
    PFN_vkCreateSwapchainKHR createSwapchain = nullptr;
    PFN_vkAcquireNextImageKHR acquireNextImage = nullptr;
    PFN_vkQueuePresentKHR queuePresent = nullptr;
    bool lost = false;
};

std::mutex mutex;
// Never freed: the loader may call in while the process exits.
auto& instances = *new std::unordered_map<Key, InstanceData>;
auto& devices = *new std::unordered_map<Key, DeviceData>;

DeviceData& deviceOf(const void* dispatchable) {
    const std::lock_guard lock(mutex);
    return devices.at(keyOf(dispatchable));
}

std::size_t indexOf(std::string_view function) {
    std::size_t i = 0;
    while (faultable[i] != function) ++i;
    return i;
}

// Counts the call; the result to fail it with, if any. A lost device stays lost.
std::optional<VkResult> fault(std::string_view function, DeviceData& device) {
    const std::optional<VkResult> result = countCall(indexOf(function));
    if (result == VK_ERROR_DEVICE_LOST) device.lost = true;
    return result;
}

void writeCounts() {
    const char* path = std::getenv("RT_FAULT_COUNT");
    if (!path) return;
    std::ofstream(path, std::ios::trunc) << countReport();
}

template <class Link>
Link* linkInfo(const void* next, VkStructureType type) {
    for (auto* info = static_cast<Link*>(const_cast<void*>(next)); info;
         info = static_cast<Link*>(const_cast<void*>(info->pNext)))
        if (info->sType == type && info->function == VK_LAYER_LINK_INFO) return info;
    return nullptr;
}

// ---- the intercepted functions ------------------------------------------------------------

VKAPI_ATTR VkResult VKAPI_CALL AllocateMemory(VkDevice device, const VkMemoryAllocateInfo* info,
                                              const VkAllocationCallbacks* allocator,
                                              VkDeviceMemory* memory) {
    DeviceData& d = deviceOf(device);
    if (const auto failure = fault("vkAllocateMemory", d)) {
        *memory = VK_NULL_HANDLE;
        return *failure;
    }
    return d.allocateMemory(device, info, allocator, memory);
}

VKAPI_ATTR VkResult VKAPI_CALL CreateBuffer(VkDevice device, const VkBufferCreateInfo* info,
                                            const VkAllocationCallbacks* allocator, VkBuffer* buffer) {
    DeviceData& d = deviceOf(device);
    if (const auto failure = fault("vkCreateBuffer", d)) {
        *buffer = VK_NULL_HANDLE;
        return *failure;
    }
    return d.createBuffer(device, info, allocator, buffer);
}

VKAPI_ATTR VkResult VKAPI_CALL MapMemory(VkDevice device, VkDeviceMemory memory, VkDeviceSize offset,
                                         VkDeviceSize size, VkMemoryMapFlags flags, void** data) {
    DeviceData& d = deviceOf(device);
    if (const auto failure = fault("vkMapMemory", d)) {
        *data = nullptr;
        return *failure;
    }
    return d.mapMemory(device, memory, offset, size, flags, data);
}

VKAPI_ATTR VkResult VKAPI_CALL CreateComputePipelines(VkDevice device, VkPipelineCache cache,
                                                      std::uint32_t count,
                                                      const VkComputePipelineCreateInfo* infos,
                                                      const VkAllocationCallbacks* allocator,
                                                      VkPipeline* pipelines) {
    DeviceData& d = deviceOf(device);
    if (const auto failure = fault("vkCreateComputePipelines", d)) {
        for (std::uint32_t i = 0; i < count; ++i) pipelines[i] = VK_NULL_HANDLE;
        return *failure;
    }
    return d.createComputePipelines(device, cache, count, infos, allocator, pipelines);
}

VKAPI_ATTR VkResult VKAPI_CALL CreateDescriptorPool(VkDevice device,
                                                    const VkDescriptorPoolCreateInfo* info,
                                                    const VkAllocationCallbacks* allocator,
                                                    VkDescriptorPool* pool) {
    DeviceData& d = deviceOf(device);
    if (const auto failure = fault("vkCreateDescriptorPool", d)) {
        *pool = VK_NULL_HANDLE;
        return *failure;
    }
    return d.createDescriptorPool(device, info, allocator, pool);
}

VKAPI_ATTR VkResult VKAPI_CALL AllocateDescriptorSets(VkDevice device,
                                                      const VkDescriptorSetAllocateInfo* info,
                                                      VkDescriptorSet* sets) {
    DeviceData& d = deviceOf(device);
    if (const auto failure = fault("vkAllocateDescriptorSets", d)) {
        for (std::uint32_t i = 0; i < info->descriptorSetCount; ++i) sets[i] = VK_NULL_HANDLE;
        return *failure;
    }
    return d.allocateDescriptorSets(device, info, sets);
}

VKAPI_ATTR VkResult VKAPI_CALL QueueSubmit(VkQueue queue, std::uint32_t count,
                                           const VkSubmitInfo* submits, VkFence fence) {
    DeviceData& d = deviceOf(queue);
    if (const auto failure = fault("vkQueueSubmit", d)) return *failure;
    if (d.lost) return VK_ERROR_DEVICE_LOST;
    return d.queueSubmit(queue, count, submits, fence);
}

VKAPI_ATTR VkResult VKAPI_CALL WaitForFences(VkDevice device, std::uint32_t count,
                                             const VkFence* fences, VkBool32 all,
                                             std::uint64_t timeout) {
    DeviceData& d = deviceOf(device);
    if (const auto failure = fault("vkWaitForFences", d)) return *failure;
    if (d.lost) return VK_ERROR_DEVICE_LOST;
    return d.waitForFences(device, count, fences, all, timeout);
}

VKAPI_ATTR VkResult VKAPI_CALL DeviceWaitIdle(VkDevice device) {
    DeviceData& d = deviceOf(device);
    const VkResult result = d.deviceWaitIdle(device);
    return d.lost ? VK_ERROR_DEVICE_LOST : result;
}

VKAPI_ATTR VkResult VKAPI_CALL QueueWaitIdle(VkQueue queue) {
    DeviceData& d = deviceOf(queue);
    const VkResult result = d.queueWaitIdle(queue);
    return d.lost ? VK_ERROR_DEVICE_LOST : result;
}

VKAPI_ATTR VkResult VKAPI_CALL CreateSwapchainKHR(VkDevice device,
                                                  const VkSwapchainCreateInfoKHR* info,
                                                  const VkAllocationCallbacks* allocator,
                                                  VkSwapchainKHR* swapchain) {
    DeviceData& d = deviceOf(device);
    if (const auto failure = fault("vkCreateSwapchainKHR", d)) {
        *swapchain = VK_NULL_HANDLE;
        return *failure;
    }
    return d.createSwapchain(device, info, allocator, swapchain);
}

VKAPI_ATTR VkResult VKAPI_CALL AcquireNextImageKHR(VkDevice device, VkSwapchainKHR swapchain,
                                                   std::uint64_t timeout, VkSemaphore semaphore,
                                                   VkFence fence, std::uint32_t* index) {
    DeviceData& d = deviceOf(device);
    if (const auto failure = fault("vkAcquireNextImageKHR", d)) return *failure;
    if (d.lost) return VK_ERROR_DEVICE_LOST;
    return d.acquireNextImage(device, swapchain, timeout, semaphore, fence, index);
}

VKAPI_ATTR VkResult VKAPI_CALL QueuePresentKHR(VkQueue queue, const VkPresentInfoKHR* info) {
    DeviceData& d = deviceOf(queue);
    if (const auto failure = fault("vkQueuePresentKHR", d)) return *failure;
    if (d.lost) return VK_ERROR_DEVICE_LOST;
    return d.queuePresent(queue, info);
}

// ---- the chain: instance and device creation ----------------------------------------------

VKAPI_ATTR PFN_vkVoidFunction VKAPI_CALL GetInstanceProcAddr(VkInstance instance, const char* name);
VKAPI_ATTR PFN_vkVoidFunction VKAPI_CALL GetDeviceProcAddr(VkDevice device, const char* name);

VKAPI_ATTR VkResult VKAPI_CALL CreateInstance(const VkInstanceCreateInfo* info,
                                              const VkAllocationCallbacks* allocator,
                                              VkInstance* instance) {
    auto* link = linkInfo<VkLayerInstanceCreateInfo>(info->pNext, VK_STRUCTURE_TYPE_LOADER_INSTANCE_CREATE_INFO);
    if (!link) return VK_ERROR_INITIALIZATION_FAILED;
    const PFN_vkGetInstanceProcAddr next = link->u.pLayerInfo->pfnNextGetInstanceProcAddr;
    link->u.pLayerInfo = link->u.pLayerInfo->pNext;  // for the layer below
    const auto create = reinterpret_cast<PFN_vkCreateInstance>(next(VK_NULL_HANDLE, "vkCreateInstance"));
    const VkResult result = create(info, allocator, instance);
    if (result != VK_SUCCESS) return result;
    InstanceData data{.instance = *instance, .next = next,
                      .destroyInstance = reinterpret_cast<PFN_vkDestroyInstance>(next(*instance, "vkDestroyInstance")),
                      .getPhysicalDeviceFeatures = reinterpret_cast<PFN_vkGetPhysicalDeviceFeatures>(
                          next(*instance, "vkGetPhysicalDeviceFeatures"))};
    const std::lock_guard lock(mutex);
    instances[keyOf(*instance)] = data;
    return VK_SUCCESS;
}

VKAPI_ATTR void VKAPI_CALL DestroyInstance(VkInstance instance, const VkAllocationCallbacks* allocator) {
    if (!instance) return;
    InstanceData data;
    {
        const std::lock_guard lock(mutex);
        data = instances.at(keyOf(instance));
        instances.erase(keyOf(instance));
    }
    data.destroyInstance(instance, allocator);
    writeCounts();
}

VKAPI_ATTR VkResult VKAPI_CALL CreateDevice(VkPhysicalDevice physicalDevice,
                                            const VkDeviceCreateInfo* info,
                                            const VkAllocationCallbacks* allocator, VkDevice* device) {
    auto* link = linkInfo<VkLayerDeviceCreateInfo>(info->pNext, VK_STRUCTURE_TYPE_LOADER_DEVICE_CREATE_INFO);
    if (!link) return VK_ERROR_INITIALIZATION_FAILED;
    const PFN_vkGetInstanceProcAddr nextInstance = link->u.pLayerInfo->pfnNextGetInstanceProcAddr;
    const PFN_vkGetDeviceProcAddr next = link->u.pLayerInfo->pfnNextGetDeviceProcAddr;
    link->u.pLayerInfo = link->u.pLayerInfo->pNext;
    VkInstance instance = VK_NULL_HANDLE;
    {
        const std::lock_guard lock(mutex);
        instance = instances.at(keyOf(physicalDevice)).instance;
    }
    const auto create = reinterpret_cast<PFN_vkCreateDevice>(nextInstance(instance, "vkCreateDevice"));
    const VkResult result = create(physicalDevice, info, allocator, device);
    if (result != VK_SUCCESS) return result;
    const auto get = [&](const char* name) { return next(*device, name); };
    DeviceData data{
        .next = next,
        .destroyDevice = reinterpret_cast<PFN_vkDestroyDevice>(get("vkDestroyDevice")),
        .allocateMemory = reinterpret_cast<PFN_vkAllocateMemory>(get("vkAllocateMemory")),
        .createBuffer = reinterpret_cast<PFN_vkCreateBuffer>(get("vkCreateBuffer")),
        .mapMemory = reinterpret_cast<PFN_vkMapMemory>(get("vkMapMemory")),
        .createComputePipelines = reinterpret_cast<PFN_vkCreateComputePipelines>(get("vkCreateComputePipelines")),
        .createDescriptorPool = reinterpret_cast<PFN_vkCreateDescriptorPool>(get("vkCreateDescriptorPool")),
        .allocateDescriptorSets = reinterpret_cast<PFN_vkAllocateDescriptorSets>(get("vkAllocateDescriptorSets")),
        .queueSubmit = reinterpret_cast<PFN_vkQueueSubmit>(get("vkQueueSubmit")),
        .waitForFences = reinterpret_cast<PFN_vkWaitForFences>(get("vkWaitForFences")),
        .deviceWaitIdle = reinterpret_cast<PFN_vkDeviceWaitIdle>(get("vkDeviceWaitIdle")),
        .queueWaitIdle = reinterpret_cast<PFN_vkQueueWaitIdle>(get("vkQueueWaitIdle")),
        // Null on a device without VK_KHR_swapchain; then nothing asks for them either.
        .createSwapchain = reinterpret_cast<PFN_vkCreateSwapchainKHR>(get("vkCreateSwapchainKHR")),
        .acquireNextImage = reinterpret_cast<PFN_vkAcquireNextImageKHR>(get("vkAcquireNextImageKHR")),
        .queuePresent = reinterpret_cast<PFN_vkQueuePresentKHR>(get("vkQueuePresentKHR")),
    };
    const std::lock_guard lock(mutex);
    devices[keyOf(*device)] = data;
    return VK_SUCCESS;
}

VKAPI_ATTR void VKAPI_CALL DestroyDevice(VkDevice device, const VkAllocationCallbacks* allocator) {
    if (!device) return;
    PFN_vkDestroyDevice destroy = nullptr;
    {
        const std::lock_guard lock(mutex);
        destroy = devices.at(keyOf(device)).destroyDevice;
        devices.erase(keyOf(device));
    }
    destroy(device, allocator);
}

VKAPI_ATTR void VKAPI_CALL GetPhysicalDeviceFeatures(VkPhysicalDevice physicalDevice,
                                                     VkPhysicalDeviceFeatures* features) {
    PFN_vkGetPhysicalDeviceFeatures below = nullptr;
    {
        const std::lock_guard lock(mutex);
        below = instances.at(keyOf(physicalDevice)).getPhysicalDeviceFeatures;
    }
    below(physicalDevice, features);
    if (hideFloat64()) features->shaderFloat64 = VK_FALSE;
}

#define RT_INTERCEPT(name, function) \
    if (std::strcmp(requested, name) == 0) return reinterpret_cast<PFN_vkVoidFunction>(function)

// The device functions this layer wraps, by name; null for any other.
PFN_vkVoidFunction deviceFunction(const char* requested, bool swapchain) {
    RT_INTERCEPT("vkGetDeviceProcAddr", GetDeviceProcAddr);
    RT_INTERCEPT("vkDestroyDevice", DestroyDevice);
    RT_INTERCEPT("vkAllocateMemory", AllocateMemory);
    RT_INTERCEPT("vkCreateBuffer", CreateBuffer);
    RT_INTERCEPT("vkMapMemory", MapMemory);
    RT_INTERCEPT("vkCreateComputePipelines", CreateComputePipelines);
    RT_INTERCEPT("vkCreateDescriptorPool", CreateDescriptorPool);
    RT_INTERCEPT("vkAllocateDescriptorSets", AllocateDescriptorSets);
    RT_INTERCEPT("vkQueueSubmit", QueueSubmit);
    RT_INTERCEPT("vkWaitForFences", WaitForFences);
    RT_INTERCEPT("vkDeviceWaitIdle", DeviceWaitIdle);
    RT_INTERCEPT("vkQueueWaitIdle", QueueWaitIdle);
    if (!swapchain) return nullptr;
    RT_INTERCEPT("vkCreateSwapchainKHR", CreateSwapchainKHR);
    RT_INTERCEPT("vkAcquireNextImageKHR", AcquireNextImageKHR);
    RT_INTERCEPT("vkQueuePresentKHR", QueuePresentKHR);
    return nullptr;
}

VKAPI_ATTR PFN_vkVoidFunction VKAPI_CALL GetDeviceProcAddr(VkDevice device, const char* requested) {
    DeviceData& d = deviceOf(device);
    // A swapchain function is wrapped only where the device below has it.
    if (const PFN_vkVoidFunction own = deviceFunction(requested, d.createSwapchain != nullptr)) return own;
    return d.next(device, requested);
}

VKAPI_ATTR PFN_vkVoidFunction VKAPI_CALL GetInstanceProcAddr(VkInstance instance, const char* requested) {
    RT_INTERCEPT("vkGetInstanceProcAddr", GetInstanceProcAddr);
    RT_INTERCEPT("vkCreateInstance", CreateInstance);
    RT_INTERCEPT("vkDestroyInstance", DestroyInstance);
    RT_INTERCEPT("vkCreateDevice", CreateDevice);
    RT_INTERCEPT("vkGetPhysicalDeviceFeatures", GetPhysicalDeviceFeatures);
    if (!instance) return nullptr;
    PFN_vkGetInstanceProcAddr next = nullptr;
    {
        const std::lock_guard lock(mutex);
        next = instances.at(keyOf(instance)).next;
    }
    // Device functions asked of the instance: wrapped where the layers below have them.
    const PFN_vkVoidFunction below = next(instance, requested);
    if (below) {
        if (const PFN_vkVoidFunction own = deviceFunction(requested, true)) return own;
    }
    return below;
}

#undef RT_INTERCEPT

}  // namespace
}  // namespace rt::fault

extern "C" __attribute__((visibility("default"))) VKAPI_ATTR VkResult VKAPI_CALL
vkNegotiateLoaderLayerInterfaceVersion(VkNegotiateLayerInterface* version) {
    if (!version || version->sType != LAYER_NEGOTIATE_INTERFACE_STRUCT) return VK_ERROR_INITIALIZATION_FAILED;
    if (version->loaderLayerInterfaceVersion > 2) version->loaderLayerInterfaceVersion = 2;
    version->pfnGetInstanceProcAddr = rt::fault::GetInstanceProcAddr;
    version->pfnGetDeviceProcAddr = rt::fault::GetDeviceProcAddr;
    version->pfnGetPhysicalDeviceProcAddr = nullptr;
    return VK_SUCCESS;
}
