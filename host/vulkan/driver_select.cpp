#include "vulkan/driver_select.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <system_error>
#include <utility>

namespace rt::vulkan {

std::string lowercase(std::string text) {
    std::ranges::transform(text, text.begin(),
                           [](unsigned char c) { return char(std::tolower(c)); });
    return text;
}

namespace {

// The manifests of Mesa's and AMD's Vulkan drivers for hardware: each opens a DRM device.
constexpr const char* drmDrivers =
    "*intel*,*radeon*,*amd_icd*,*nouveau*,*freedreno*,*broadcom*,*panfrost*,*asahi*,"
    "*powervr*,*virtio*";

}  // namespace

DriverSelection driverSelection(const std::optional<std::string>& choice, bool userChose,
                                bool drmNodes) {
    if (userChose) return {};
    if (choice) {
        const std::string name = lowercase(*choice);
        const std::pair<const char*, const char*> drivers[] = {
            {"llvmpipe", "*lvp*"}, {"lavapipe", "*lvp*"}, {"radv", "*radeon*"},
            {"amd", "*radeon*"},   {"intel", "*intel*"},  {"nvidia", "*nvidia*"}};
        for (const auto& [part, files] : drivers)
            if (name.find(part) != std::string::npos) return {"VK_LOADER_DRIVERS_SELECT", files};
    }
    if (!drmNodes) return {"VK_LOADER_DRIVERS_DISABLE", drmDrivers};
    return {};
}

bool hasDrmNodes(const std::filesystem::path& dri) {
    std::error_code error;
    for (std::filesystem::directory_iterator it(dri, error), end; !error && it != end;
         it.increment(error)) {
        const std::string name = it->path().filename().string();
        if (name.starts_with("card") || name.starts_with("renderD")) return true;
    }
    return false;
}

bool userChoseDrivers() {
    for (const char* variable : {"VK_DRIVER_FILES", "VK_ICD_FILENAMES", "VK_ADD_DRIVER_FILES",
                                 "VK_LOADER_DRIVERS_SELECT", "VK_LOADER_DRIVERS_DISABLE"})
        if (std::getenv(variable)) return true;
    return false;
}

void selectDrivers(const std::optional<std::string>& choice) {
    const DriverSelection selection = driverSelection(choice, userChoseDrivers(), hasDrmNodes());
    if (!selection.variable.empty())
        ::setenv(selection.variable.c_str(), selection.files.c_str(), 0);
}

}  // namespace rt::vulkan
