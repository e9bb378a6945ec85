#include "vulkan/context.h"

#include "base/errors.h"
#include "vulkan/driver_select.h"

#include <algorithm>
#include <array>
#include <array>
#include <charconv>
#include <cstdlib>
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

// The one leak suppressed, read by LeakSanitizer at exit in every ASan build of the program and
// the tests. The Khronos validation layer 1.3.239 with synchronisation validation
// (--validate-thorough) leaves 3844 bytes in 14 allocations: all "indirect" (a cycle of the
// layer's own objects that nothing points to after vkDestroyInstance), every frame inside the
// layer. Measured by enabling each feature alone through VK_LAYER_ENABLES: GPU-assisted and
// best-practices validation leak nothing.
extern "C" const char* __lsan_default_suppressions() {
    return "leak:libVkLayer_khronos_validation.so\n";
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

bool layerHasExtension(const vk::raii::Context& loader, std::string_view extension) {
    const auto extensions = loader.enumerateInstanceExtensionProperties(std::string(validationLayer));
    return std::ranges::any_of(extensions, [&](const vk::ExtensionProperties& e) {
        return extension == e.extensionName.data();
    });
}

// The checks beyond the default ones. GPU-assisted validation takes a descriptor set slot
// for itself; the reserve flag hides it from the device's limits, so nothing else takes it.
constexpr std::array thoroughChecks{
    vk::ValidationFeatureEnableEXT::eSynchronizationValidation,
    vk::ValidationFeatureEnableEXT::eGpuAssisted,
    vk::ValidationFeatureEnableEXT::eGpuAssistedReserveBindingSlot,
    vk::ValidationFeatureEnableEXT::eBestPractices,
};

vk::raii::Instance createInstance(const vk::raii::Context& loader, ValidationLog* log,
                                  ValidationLevel level,
                                  const std::vector<std::string>& windowExtensions = {}) {
    const vk::ApplicationInfo application{
        .pApplicationName = "raytrace",
        .applicationVersion = 1,
        .pEngineName = "raytrace",
        .engineVersion = 1,
        .apiVersion = VK_API_VERSION_1_2,
    };
    std::vector<const char*> layers;
    std::vector<const char*> extensions;
    for (const std::string& name : windowExtensions) extensions.push_back(name.c_str());
    vk::DebugUtilsMessengerCreateInfoEXT messengerInfo;
    if (log) {
        if (!hasLayer(loader, validationLayer))
            throw RuntimeError("validation was asked for, but the Khronos validation layer is "
                               "not installed (Debian package vulkan-validationlayers)");
        layers.push_back(validationLayer);
        extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
        messengerInfo = log->messengerInfo();
    }
    const vk::ValidationFeaturesEXT features{
        .pNext = &messengerInfo,
        .enabledValidationFeatureCount = std::uint32_t(thoroughChecks.size()),
        .pEnabledValidationFeatures = thoroughChecks.data(),
    };
    if (level == ValidationLevel::thorough) {
        if (!layerHasExtension(loader, VK_EXT_VALIDATION_FEATURES_EXTENSION_NAME))
            throw RuntimeError("thorough validation needs VK_EXT_validation_features, which "
                               "this validation layer does not offer");
        extensions.push_back(VK_EXT_VALIDATION_FEATURES_EXTENSION_NAME);
    }
    const void* chain = level == ValidationLevel::thorough ? static_cast<const void*>(&features)
                        : log                              ? &messengerInfo
                                                           : nullptr;
    const vk::InstanceCreateInfo info{
        .pNext = chain,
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
    } catch (const vk::OutOfHostMemoryError&) {
        // Measured with the loader 1.3.239: a driver manifest that is not JSON gives this.
        throw RuntimeError("cannot create a Vulkan instance: out of host memory, which the Vulkan "
                           "loader also reports for a driver manifest it cannot parse (is "
                           "VK_DRIVER_FILES right?); --backend cpu renders without Vulkan");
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


vk::raii::SurfaceKHR createSurface(const vk::raii::Instance& instance,
                                   const std::optional<WindowSurface>& window) {
    if (!window) return vk::raii::SurfaceKHR(nullptr);
    return vk::raii::SurfaceKHR(instance, window->create(*instance));
}

// The queue family the context uses: one that computes and, for a window, also blits
// (a graphics queue) and presents to its surface.
std::optional<std::uint32_t> usableQueueFamily(const vk::raii::PhysicalDevice& device,
                                               const vk::raii::SurfaceKHR& surface) {
    const auto families = device.getQueueFamilyProperties();
    for (std::uint32_t i = 0; i < families.size(); ++i) {
        const vk::QueueFlags flags = families[i].queueFlags;
        if (!(flags & vk::QueueFlagBits::eCompute)) continue;
        if (!*surface) return i;
        if ((flags & vk::QueueFlagBits::eGraphics) && device.getSurfaceSupportKHR(i, *surface))
            return i;
    }
    return std::nullopt;
}

std::uint32_t chooseDevice(const vk::raii::Instance& instance,
                           const std::optional<std::string>& choice,
                           const vk::raii::SurfaceKHR& surface) {
    const vk::raii::PhysicalDevices devices(instance);
    if (devices.empty()) throw RuntimeError(noDriver);
    if (!choice) {
        std::optional<std::uint32_t> first;
        for (std::uint32_t i = 0; i < devices.size(); ++i) {
            if (!usableQueueFamily(devices[i], surface)) continue;
            if (devices[i].getProperties().deviceType == vk::PhysicalDeviceType::eDiscreteGpu)
                return i;
            if (!first) first = i;
        }
        if (first) return *first;
        throw RuntimeError(*surface ? "no Vulkan device can present to this window"
                                    : "no Vulkan device has a compute queue");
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

std::uint32_t chooseQueueFamily(const vk::raii::PhysicalDevice& device,
                               const vk::raii::SurfaceKHR& surface) {
    if (const auto family = usableQueueFamily(device, surface)) return *family;
    throw RuntimeError(std::string(device.getProperties().deviceName.data()) +
                       (*surface ? " has no queue that can compute, blit and present to this window"
                                 : " has no compute queue"));
}

vk::raii::Device createDevice(const vk::raii::PhysicalDevice& physicalDevice,
                              std::uint32_t queueFamily, bool float64, bool presents) {
    const float priority = 1.0f;
    const vk::DeviceQueueCreateInfo queue{
        .queueFamilyIndex = queueFamily,
        .queueCount = 1,
        .pQueuePriorities = &priority,
    };
    const vk::PhysicalDeviceFeatures features{.shaderFloat64 = float64};
    const std::array<const char*, 1> swapchain{VK_KHR_SWAPCHAIN_EXTENSION_NAME};
    return vk::raii::Device(
        physicalDevice, vk::DeviceCreateInfo{
                            .queueCreateInfoCount = 1,
                            .pQueueCreateInfos = &queue,
                            .enabledExtensionCount = presents ? std::uint32_t(swapchain.size()) : 0,
                            .ppEnabledExtensionNames = swapchain.data(),
                            .pEnabledFeatures = &features,
                        });
}

}  // namespace

std::vector<DeviceInfo> listDevices() {
    const vk::raii::Context loader;
    const vk::raii::Instance instance = createInstance(loader, nullptr, ValidationLevel::off);
    const vk::raii::PhysicalDevices devices(instance);
    std::vector<DeviceInfo> infos;
    for (std::uint32_t i = 0; i < devices.size(); ++i) infos.push_back(describe(devices[i], i));
    return infos;
}

std::string loaderVersion() {
    const vk::raii::Context loader;
    return versionString(loader.enumerateInstanceVersion());
}

DeviceInfo chosenDevice(const std::optional<std::string>& choice) {
    selectDrivers(choice);
    const vk::raii::Context loader;
    const vk::raii::Instance instance = createInstance(loader, nullptr, ValidationLevel::off);
    const std::uint32_t index = chooseDevice(instance, choice, vk::raii::SurfaceKHR(nullptr));
    return describe(vk::raii::PhysicalDevices(instance)[index], index);
}

Context::Context(const ContextOptions& options)
    : log((selectDrivers(options.device),
           options.validation != ValidationLevel::off ? std::make_unique<ValidationLog>() : nullptr)),
      instance(createInstance(loader, log.get(), options.validation,
                              options.window ? options.window->instanceExtensions
                                             : std::vector<std::string>{})),
      messenger(log ? vk::raii::DebugUtilsMessengerEXT(instance, log->messengerInfo())
                    : vk::raii::DebugUtilsMessengerEXT(nullptr)),
      surface(createSurface(instance, options.window)),
      deviceIndex(chooseDevice(instance, options.device, surface)),
      physicalDevice(std::move(vk::raii::PhysicalDevices(instance)[deviceIndex])),
      info(describe(physicalDevice, deviceIndex)),
      limits(physicalDevice.getProperties().limits),
      queueFamily(chooseQueueFamily(physicalDevice, surface)),
      device(createDevice(physicalDevice, queueFamily, info.float64, bool(*surface))),
      queue(device, queueFamily, 0) {}

void Context::checkValidation() {
    if (!log) return;
    const std::vector<std::string> messages = log->take();
    if (messages.empty()) return;
    throw RuntimeError("the Vulkan validation layer reported " + std::to_string(messages.size()) +
                       " message(s); the first: " + messages.front());
}

}  // namespace rt::vulkan
