// The CPU pixel functions of host/render/variant.h's rows.
#include "cpu/trace_pixel.h"

#include "render/variant.h"

namespace rt {

cpu::PixelResult VariantRow<Variant::seed>::pixel(const SceneBuffers& buffers, glm::uvec2 pixel,
                                                  const SampleLevels& levels, float threshold) {
    return cpu::seedPixel(buffers, pixel, levels, threshold);
}

cpu::PixelResult VariantRow<Variant::robust>::pixel(const SceneBuffers& buffers, glm::uvec2 pixel,
                                                    const SampleLevels& levels, float threshold) {
    return cpu::referencePixel(buffers, pixel, levels, threshold);
}

cpu::PixelResult VariantRow<Variant::float64>::pixel(const SceneBuffers64& buffers, glm::uvec2 pixel,
                                                     const SampleLevels& levels, float threshold) {
    return cpu::referencePixel(buffers, pixel, levels, threshold);
}

}  // namespace rt
