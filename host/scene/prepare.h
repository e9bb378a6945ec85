// Converts the scene as written (double) into the std430 buffers a method traces. Both
// backends consume the very same SceneBuffers, so they start from identical bits.
#pragma once

#include "layout.h"
#include "scene/scene.h"

#include <vector>

namespace rt {

struct SceneBuffers {
    int width = 0;
    int height = 0;
    std::vector<gpu::GpuSphere> spheres;
    std::vector<gpu::GpuMaterial> materials;
    std::vector<gpu::GpuLight> lights;
};

// The tutorial's data: every value rounded once from the double it was written as to the
// float the tutorial stores, as its (float)atof() does.
SceneBuffers prepareSeed(const Scene& scene);

}  // namespace rt
