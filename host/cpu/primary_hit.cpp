#include "cpu/primary_hit.h"

namespace rt::cpu {

bool exactPrimarySurface(const SceneBuffers& scene, glm::vec2 position,
                         const Reference<float>::HitR& hit, glm::vec3& point, glm::vec3& n,
                         float& pointError, float& nError) {
    using Exact = Reference<double>;
    using Float = Reference<float>;
    const double exactRoundoff = Exact::roundoff;
    const float u = Float::roundoff;
    const Exact::RayR ray{glm::dvec3(position.x, position.y, 0.0), glm::dvec3(0.0, 0.0, 1.0), 0.0,
                          0.0};
    const gpu::GpuSphereF64& s = scene.exactSpheres[std::size_t(hit.sphere)];
    Exact::RootsR roots;
    if (!Exact::sphereRoots(ray, s, roots, double(scene.sceneExtent)) || !roots.hit) return false;
    const double t = hit.inside ? roots.tFar : roots.tNear;
    const double tError = hit.inside ? roots.tError : roots.tErrorNear;
    const glm::dvec3 exactPoint = ray.origin + t * ray.dir;
    const glm::dvec3 exactNormal = Exact::normalizeR(exactPoint - s.center);
    // The double variant's bounds (reference.cpp's traceReference), then float's rounding of
    // each component: at most u of |p|, and of |n| <= |n.x| + |n.y| + |n.z| <= 2.
    const double exactPointError = tError + exactRoundoff * Exact::sizeR(exactPoint);
    const double exactNError =
        (exactPointError + exactRoundoff * (Exact::sizeR(exactPoint) + Exact::sizeR(s.center))) /
            s.radius +
        2.0 * exactRoundoff;
    point = glm::vec3(exactPoint);
    n = glm::vec3(exactNormal);
    pointError = float(exactPointError) + u * Float::sizeR(point);
    nError = float(exactNError) + 2.0f * u;
    return true;
}

}  // namespace rt::cpu
