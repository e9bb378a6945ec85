#include "cpu/primary_hit.h"

namespace rt::cpu {

bool exactPrimarySurface(const SceneBuffers& scene, glm::vec2 position,
                         const Reference<float>::HitR& hit, glm::vec3& point, glm::vec3& n,
                         float& pointError, float& nError) {
    using Exact = Reference<double>;
    using Float = Reference<float>;
    const float u = Float::roundoff;
    const Exact::RayR ray{glm::dvec3(position.x, position.y, 0.0), glm::dvec3(0.0, 0.0, 1.0), 0.0,
                          0.0};
    const gpu::GpuSphereF64& s = scene.exactSpheres[std::size_t(hit.sphere)];
    Exact::RootsR roots;
    if (!Exact::sphereRoots(ray, s, roots, double(scene.sceneExtent)) || !roots.hit) return false;
    // The double variant's surface and bounds, then float's rounding of each component: at
    // most u of |p|, and of |n| <= |n.x| + |n.y| + |n.z| <= 2.
    glm::dvec3 exactPoint, exactNormal;
    double exactPointError, exactNError;
    Exact::surfaceAt(ray, hit.inside ? roots.tFar : roots.tNear,
                     hit.inside ? roots.tError : roots.tErrorNear, s, exactPoint, exactNormal,
                     exactPointError, exactNError);
    point = glm::vec3(exactPoint);
    n = glm::vec3(exactNormal);
    pointError = float(exactPointError) + u * Float::sizeR(point);
    nError = float(exactNError) + 2.0f * u;
    return true;
}

}  // namespace rt::cpu
