#include "vulkan/context.h"

#include "errors.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstring>

#if defined(__SANITIZE_ADDRESS__)
#include <dlfcn.h>
#include <link.h>
#endif

namespace rt::vulkan {

namespace {

constexpr const char* validationLayer = "VK_LAYER_KHRONOS_validation";
constexpr const char* noDriver =
    "no Vulkan driver found (is mesa-vulkan-drivers installed? is VK_DRIVER_FILES right?); "
    "--backend cpu renders without one";

#if defined(__SANITIZE_ADDRESS__)
// LeakSanitizer looks for leaks at exit, after the loader has dlclose()d the driver and the
// layers: whatever they still hold from their globals then looks leaked (lavapipe: 128
// bytes). Keeping their libraries mapped keeps those globals, and real leaks are still seen.
void keepDriversMapped() {
    dl_iterate_phdr(
        [](dl_phdr_info* library, std::size_t, void*) {
            const char* name = library->dlpi_name;
            if (std::strstr(name, "libvulkan_") || std::strstr(name, "libVkLayer_"))
                dlopen(name, RTLD_NOW | RTLD_NOLOAD | RTLD_NODELETE);
            return 0;
        },
        nullptr);
}
#else
void keepDriversMapped() {}
#endif

bool hasLayer(const vk::raii::Context& loader, std::string_view name) {
    const auto layers = loader.enumerateInstanceLayerProperties();
    return std::ranges::any_of(layers, [&](const vk::LayerProperties& layer) {
        return name == layer.layerName.data();
    });
}

vk::raii::Instance createInstance(const vk::raii::Context& loader, ValidationLog* log) {
    const vk::ApplicationInfo application{
        .pApplicationName = "raytrace",
        .applicationVersion = 1,
        .pEngineName = "raytrace",
        .engineVersion = 1,
        .apiVersion = VK_API_VERSION_1_2,
    };
    std::vector<const char*> layers;
    std::vector<const char*> extensions;
    vk::DebugUtilsMessengerCreateInfoEXT messengerInfo;
    if (log) {
        if (!hasLayer(loader, validationLayer))
            throw RuntimeError("validation was asked for, but the Khronos validation layer is "
                               "not installed (Debian package vulkan-validationlayers)");
        layers.push_back(validationLayer);
        extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
        messengerInfo = log->messengerInfo();
    }
    const vk::InstanceCreateInfo info{
        .pNext = log ? &messengerInfo : nullptr,
        .pApplicationInfo = &application,
        .enabledLayerCount = std::uint32_t(layers.size()),
        .ppEnabledLayerNames = layers.data(),
        .enabledExtensionCount = std::uint32_t(extensions.size()),
        .ppEnabledExtensionNames = extensions.data(),
    };
    try {
        vk::raii::Instance instance(loader, info);
        keepDriversMapped();
        return instance;
    } catch (const vk::IncompatibleDriverError&) {
        throw RuntimeError(noDriver);
    }
}

std::string versionString(std::uint32_t version) {
    return std::to_string(VK_API_VERSION_MAJOR(version)) + "." +
           std::to_string(VK_API_VERSION_MINOR(version)) + "." +
           std::to_string(VK_API_VERSION_PATCH(version));
}

DeviceInfo describe(const vk::raii::PhysicalDevice& device, std::uint32_t index) {
    const vk::PhysicalDeviceProperties properties = device.getProperties();
    DeviceInfo info{
        .index = index,
        .name = properties.deviceName.data(),
        .type = vk::to_string(properties.deviceType),
        .driver = versionString(properties.driverVersion),
        .apiVersion = versionString(properties.apiVersion),
        .float64 = device.getFeatures().shaderFloat64 == VK_TRUE,
    };
    if (properties.apiVersion >= VK_API_VERSION_1_2) {
        const auto chain = device.getProperties2<vk::PhysicalDeviceProperties2,
                                                 vk::PhysicalDeviceDriverProperties>();
        const auto& driver = chain.get<vk::PhysicalDeviceDriverProperties>();
        info.driver = std::string(driver.driverName.data()) + " " + driver.driverInfo.data();
    }
    return info;
}

std::string lowercase(std::string text) {
    std::ranges::transform(text, text.begin(),
                           [](unsigned char c) { return char(std::tolower(c)); });
    return text;
}

std::uint32_t chooseDevice(const vk::raii::Instance& instance,
                           const std::optional<std::string>& choice) {
    const vk::raii::PhysicalDevices devices(instance);
    if (devices.empty()) throw RuntimeError(noDriver);
    if (!choice) {
        for (std::uint32_t i = 0; i < devices.size(); ++i)
            if (devices[i].getProperties().deviceType == vk::PhysicalDeviceType::eDiscreteGpu)
                return i;
        return 0;
    }
    std::uint32_t index = 0;
    const auto [end, error] = std::from_chars(choice->data(), choice->data() + choice->size(), index);
    if (error == std::errc() && end == choice->data() + choice->size()) {
        if (index < devices.size()) return index;
        throw InputError("--device " + *choice + ": there are only " +
                         std::to_string(devices.size()) + " devices (see --list-devices)");
    }
    for (std::uint32_t i = 0; i < devices.size(); ++i)
        if (lowercase(devices[i].getProperties().deviceName.data()).find(lowercase(*choice)) !=
            std::string::npos)
            return i;
    throw InputError("--device " + *choice + ": no device has that name (see --list-devices)");
}

std::uint32_t computeQueueFamily(const vk::raii::PhysicalDevice& device) {
    const auto families = device.getQueueFamilyProperties();
    for (std::uint32_t i = 0; i < families.size(); ++i)
        if (families[i].queueFlags & vk::QueueFlagBits::eCompute) return i;
    throw RuntimeError(std::string(device.getProperties().deviceName.data()) +
                       " has no compute queue");
}

vk::raii::Device createDevice(const vk::raii::PhysicalDevice& physicalDevice,
                              std::uint32_t queueFamily, bool float64) {
    const float priority = 1.0f;
    const vk::DeviceQueueCreateInfo queue{
        .queueFamilyIndex = queueFamily,
        .queueCount = 1,
        .pQueuePriorities = &priority,
    };
    const vk::PhysicalDeviceFeatures features{.shaderFloat64 = float64};
    return vk::raii::Device(physicalDevice, vk::DeviceCreateInfo{
                                                .queueCreateInfoCount = 1,
                                                .pQueueCreateInfos = &queue,
                                                .pEnabledFeatures = &features,
                                            });
}

}  // namespace

std::vector<DeviceInfo> listDevices() {
    const vk::raii::Context loader;
    const vk::raii::Instance instance = createInstance(loader, nullptr);
    const vk::raii::PhysicalDevices devices(instance);
    std::vector<DeviceInfo> infos;
    for (std::uint32_t i = 0; i < devices.size(); ++i) infos.push_back(describe(devices[i], i));
    return infos;
}

Context::Context(const std::optional<std::string>& choice, bool validation)
    : log(validation ? std::make_unique<ValidationLog>() : nullptr),
      instance(createInstance(loader, log.get())),
      messenger(log ? vk::raii::DebugUtilsMessengerEXT(instance, log->messengerInfo())
                    : vk::raii::DebugUtilsMessengerEXT(nullptr)),
      deviceIndex(chooseDevice(instance, choice)),
      physicalDevice(std::move(vk::raii::PhysicalDevices(instance)[deviceIndex])),
      info(describe(physicalDevice, deviceIndex)),
      queueFamily(computeQueueFamily(physicalDevice)),
      device(createDevice(physicalDevice, queueFamily, info.float64)),
      queue(device, queueFamily, 0) {}

void Context::checkValidation() {
    if (!log) return;
    const std::vector<std::string> messages = log->take();
    if (messages.empty()) return;
    throw RuntimeError("the Vulkan validation layer reported " + std::to_string(messages.size()) +
                       " message(s); the first: " + messages.front());
}

}  // namespace rt::vulkan
