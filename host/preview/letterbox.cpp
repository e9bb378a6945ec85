#include "preview/letterbox.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace rt {

Placement letterbox(int imageWidth, int imageHeight, int windowWidth, int windowHeight) {
    if (windowWidth <= 0 || windowHeight <= 0) return {};
    // Compared as integers, so that an exact fit (1:1, 2:1, ...) has no rounding at all.
    const bool widthLimits =
        std::int64_t(windowWidth) * imageHeight <= std::int64_t(windowHeight) * imageWidth;
    const double scale = widthLimits ? double(windowWidth) / imageWidth
                                     : double(windowHeight) / imageHeight;
    const int width = widthLimits ? windowWidth
                                  : std::clamp(int(std::lround(imageWidth * scale)), 1, windowWidth);
    const int height = widthLimits
                           ? std::clamp(int(std::lround(imageHeight * scale)), 1, windowHeight)
                           : windowHeight;
    return {(windowWidth - width) / 2, (windowHeight - height) / 2, width, height};
}

}  // namespace rt
