#include "scene/prepare.h"

namespace rt {

SceneBuffers prepareSeed(const Scene& scene) {
    SceneBuffers buffers{.width = scene.width, .height = scene.height};
    for (const Sphere& s : scene.spheres)
        buffers.spheres.push_back({.center = glm::vec3(s.center),
                                   .radius = float(s.radius),
                                   .materialId = s.materialId});
    for (const Material& m : scene.materials)
        buffers.materials.push_back(
            {.diffuse = glm::vec3(m.diffuse), .reflection = float(m.reflection)});
    for (const Light& l : scene.lights)
        buffers.lights.push_back(
            {.position = glm::vec3(l.position), .intensity = glm::vec3(l.intensity)});
    return buffers;
}

}  // namespace rt
