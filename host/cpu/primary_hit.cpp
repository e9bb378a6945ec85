#include "cpu/primary_hit.h"

namespace rt::cpu {

void closestPrimaryHit(const SceneBuffers& scene, glm::vec2 position, bool doubtCounts,
                       bool untilUncertain, Reference<float>::HitR& hit, bool& doubt,
                       glm::vec3& point, glm::vec3& n, float& pointError, float& nError) {
    using Exact = Reference<double>;
    using Float = Reference<float>;
    const double exactRoundoff = Exact::roundoff;
    const float u = Float::roundoff;
    const Exact::RayR ray{glm::dvec3(position.x, position.y, 0.0), glm::dvec3(0.0, 0.0, 1.0), 0.0,
                          0.0};
    Exact::HitR exact;
    Exact::closestHit(scene, std::span(scene.exactSpheres), ray, true, -1, false, false,
                      doubtCounts, untilUncertain, exact, doubt);
    hit = Float::HitR{exact.sphere, float(exact.t), 0.0f, exact.inside, float(exact.low),
                      float(exact.reach)};
    if (exact.sphere < 0) return;
    const gpu::GpuSphereF64& s = scene.exactSpheres[std::size_t(exact.sphere)];
    const glm::dvec3 exactPoint = ray.origin + exact.t * ray.dir;
    const glm::dvec3 exactNormal = Exact::normalizeR(exactPoint - s.center);
    // The double variant's bounds (reference.cpp's traceReference), then float's rounding of
    // each component: at most u of |p|, and of |n| <= |n.x| + |n.y| + |n.z| <= 2.
    const double exactPointError = exact.tError + exactRoundoff * Exact::sizeR(exactPoint);
    const double exactNError =
        (exactPointError + exactRoundoff * (Exact::sizeR(exactPoint) + Exact::sizeR(s.center))) /
            s.radius +
        2.0 * exactRoundoff;
    point = glm::vec3(exactPoint);
    n = glm::vec3(exactNormal);
    pointError = float(exactPointError) + u * Float::sizeR(point);
    nError = float(exactNError) + 2.0f * u;
}

}  // namespace rt::cpu
