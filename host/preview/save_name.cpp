#include "preview/save_name.h"

#include <string>

namespace rt {

std::filesystem::path nextFreeName(const std::filesystem::path& wanted) {
    std::filesystem::path candidate = wanted;
    for (int number = 2; std::filesystem::exists(std::filesystem::symlink_status(candidate));
         ++number)
        candidate = wanted.parent_path() /
                    (wanted.stem().string() + "-" + std::to_string(number) +
                     wanted.extension().string());
    return candidate;
}

}  // namespace rt
