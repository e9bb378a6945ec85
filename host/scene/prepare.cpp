#include "scene/prepare.h"

#include "scene/acceleration.h"

#include <glm/common.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace rt {

SceneBuffers prepareSeed(const Scene& scene, Accel accel) {
    SceneBuffers buffers{.width = scene.width, .height = scene.height};
    for (const Sphere& s : scene.spheres)
        buffers.spheres.push_back({.center = glm::vec3(s.center),
                                   .radius = float(s.radius),
                                   .materialId = s.materialId,
                                   .order = std::uint32_t(buffers.spheres.size())});
    for (const Material& m : scene.materials)
        buffers.materials.push_back(
            {.diffuse = glm::vec3(m.diffuse), .reflection = float(m.reflection)});
    for (const Light& l : scene.lights)
        buffers.lights.push_back(
            {.position = glm::vec3(l.position), .intensity = glm::vec3(l.intensity)});
    accelerate(buffers, Variant::seed, accel);
    return buffers;
}

double startPlane(const Scene& scene) {
    // Primary rays leave pixel centres and, with supersampling, points up to half a pixel
    // beside them: the rectangle they cover.
    const double x0 = -0.5, y0 = -0.5, x1 = scene.width - 0.5, y1 = scene.height - 0.5;
    double front = std::numeric_limits<double>::infinity();
    double scale = 1;
    for (const Sphere& s : scene.spheres) {
        const double dx = std::max({x0 - s.center.x, 0.0, s.center.x - x1});
        const double dy = std::max({y0 - s.center.y, 0.0, s.center.y - y1});
        const double offAxis = dx * dx + dy * dy;  // squared distance from the rectangle
        if (offAxis >= s.radius * s.radius) continue;  // no primary ray meets this sphere
        front = std::min(front, s.center.z - std::sqrt(s.radius * s.radius - offAxis));
        scale = std::max(scale, std::abs(s.center.z) + s.radius);
    }
    if (!std::isfinite(front)) return 0;
    // A margin, so that no sphere's front touches the plane where t = 0.
    return front - 1e-6 * scale - 1;
}

namespace {

// Largest possible contribution of all bounces after the current one, per unit coefficient:
// each bounce adds at most sum(light) * brightest diffuse, and the coefficient shrinks by at
// least the largest reflection each bounce. Rounded up, so that it stays a bound in float.
glm::vec3 remainingBound(const Scene& scene) {
    double maxReflection = 0;
    glm::dvec3 maxDiffuse(0.0), light(0.0);
    for (const Material& m : scene.materials) {
        maxReflection = std::max(maxReflection, std::abs(m.reflection));
        maxDiffuse = glm::max(maxDiffuse, glm::abs(m.diffuse));
    }
    for (const Light& l : scene.lights) light += glm::abs(l.intensity);
    glm::vec3 bound;
    for (int c = 0; c < 3; ++c) {
        const double value = maxReflection >= 1 ? std::numeric_limits<double>::infinity()
                                                : light[c] * maxDiffuse[c] / (1 - maxReflection);
        bound[c] = std::nextafter(float(value), std::numeric_limits<float>::infinity());
    }
    return bound;
}

template <class V>
V rebase(const glm::dvec3& p, double plane) {
    return V(p.x, p.y, p.z - plane);
}

}  // namespace

template <class Real>
SceneBuffersOf<Real> prepareReference(const Scene& scene, Accel accel) {
    using Vec = glm::vec<3, Real>;
    SceneBuffersOf<Real> buffers{.width = scene.width, .height = scene.height};
    buffers.startPlane = startPlane(scene);
    buffers.remainingBound = remainingBound(scene);
    buffers.maxBounces = RT_MAX_BOUNCES;
    for (const Sphere& s : scene.spheres)
        buffers.spheres.push_back({.center = rebase<Vec>(s.center, buffers.startPlane),
                                   .radius = Real(s.radius),
                                   .materialId = s.materialId,
                                   .order = std::uint32_t(buffers.spheres.size())});
    for (const Material& m : scene.materials)
        buffers.materials.push_back({.diffuse = Vec(m.diffuse), .reflection = Real(m.reflection)});
    for (const Light& l : scene.lights)
        buffers.lights.push_back({.position = rebase<Vec>(l.position, buffers.startPlane),
                                  .intensity = Vec(l.intensity)});
    accelerate(buffers, std::is_same_v<Real, float> ? Variant::robust : Variant::float64, accel);
    // Robust finds its primary hits again in double in a scene of many spheres (prepare.h).
    if constexpr (std::is_same_v<Real, float>) {
        if (keepsExactSpheres(scene.spheres.size()))
            for (const auto& s : buffers.spheres) {
                const Sphere& exact = scene.spheres[s.order];
                buffers.exactSpheres.push_back(
                    {.center = rebase<glm::dvec3>(exact.center, buffers.startPlane),
                     .radius = exact.radius,
                     .materialId = s.materialId,
                     .order = s.order});
            }
    }
    return buffers;
}

template SceneBuffersOf<float> prepareReference<float>(const Scene&, Accel);
template SceneBuffersOf<double> prepareReference<double>(const Scene&, Accel);

SceneBuffers VariantRow<Variant::seed>::prepare(const Scene& scene, Accel accel) {
    return prepareSeed(scene, accel);
}
SceneBuffers VariantRow<Variant::robust>::prepare(const Scene& scene, Accel accel) {
    return prepareReference<float>(scene, accel);
}
SceneBuffers64 VariantRow<Variant::float64>::prepare(const Scene& scene, Accel accel) {
    return prepareReference<double>(scene, accel);
}

}  // namespace rt
