#include "cpu/reference.h"

#include "cpu/primary_hit.h"
#include "cpu/ray_count.h"
#include "cpu/sampling.h"
#include "scene/acceleration.h"

#include <algorithm>
#include <cmath>
#include <type_traits>

namespace rt::cpu {

template <class Real>
auto Reference<Real>::dotR(Vec3 a, Vec3 b) -> Real { return a.x * b.x + a.y * b.y + a.z * b.z; }

template <class Real>
auto Reference<Real>::normalizeR(Vec3 v) -> Vec3 { return (Real(1) / std::sqrt(dotR(v, v))) * v; }

template <class Real>
auto Reference<Real>::sizeR(Vec3 v) -> Real {
    return std::abs(v.x) + std::abs(v.y) + std::abs(v.z);
}

// A certain miss asked before the square root and the error terms: the kernel's test in
// sphereRoots rejects whatever this one does (the same bytes), and only here does the early
// return pay (lavapipe 22.3 runs both sides of a branch: the kernel lost 8 to 14 % with it,
// docs/performance.md section 9). Why it is safe: with |b|, |l| and |f| at most fSize and
// sizeR(centre) at most sizeR(origin) + fSize, each to a few roundings,
// offError <= (originError + 2u sizeR(origin) + fSize (dirError + 5u)) (1 + 4u); so
// |l| > r + 4 (margin (that + u r) + u r) leaves |l| - r above the grazing margin
// below by more than every rounding of both tests.
template <class Real>
auto Reference<Real>::missReach(Real originError, Real originSize, Real fSize, Real dirError,
                                Real radius) -> Real {
    const Real u = roundoff;
    const Real missBound = errorMargin * (originError + Real(2) * u * originSize +
                                          fSize * (dirError + Real(5) * u) + u * radius) +
                           u * radius;
    return radius + Real(4) * missBound;
}

template <class Real>
bool Reference<Real>::certainMiss(const RayR& ray, const Sphere& s) {
    const Vec3 f = ray.origin - s.center;
    const Real b = dotR(f, ray.dir);
    const Vec3 l = f - b * ray.dir;
    const Real beyond =
        missReach(ray.originError, sizeR(ray.origin), sizeR(f), ray.dirError, s.radius);
    return dotR(l, l) > beyond * beyond;
}

template <class Real>
bool Reference<Real>::sphereRoots(const RayR& ray, const Sphere& s, RootsR& roots,
                                  Real sceneExtent) {
    const Real u = roundoff;
    if (certainMiss(ray, s)) {
        roots.hit = roots.grazing = false;
        return false;
    }
    const Vec3 f = ray.origin - s.center;
    const Real b = dotR(f, ray.dir);
    const Vec3 l = f - b * ray.dir;
    const Real offSquared = dotR(l, l);
    const Real fSize = sizeR(f);
    const Real originSize = sizeR(ray.origin);
    const Real offAxis = std::sqrt(offSquared);
    const Real fError = ray.originError + u * (originSize + sizeR(s.center));
    const Real offError = fError + std::abs(b) * ray.dirError + Real(2) * u * (fSize + offAxis);
    roots.hit = offAxis <= s.radius;
    roots.grazing = std::abs(offAxis - s.radius) <= errorMargin * (offError + u * s.radius);
    if (!roots.hit && !roots.grazing) return false;  // a certain miss: nothing more to bound
    roots.extentError =
        errorMargin * (fError + std::min(fSize + s.radius, sceneExtent) * ray.dirError +
                       Real(4) * u * (fSize + s.radius));
    const Real grown = s.radius + roots.extentError;
    roots.axis = -b;
    roots.spread = std::sqrt(std::max((grown - offAxis) * (grown + offAxis), Real(0)));
    if (!roots.hit) {
        roots.tNear = -b;
        roots.tFar = -b;
        roots.tError = offError;
        roots.tErrorNear = offError;
        return roots.grazing;
    }
    const Real halfChord = std::sqrt((s.radius - offAxis) * (s.radius + offAxis));
    const Real distance = std::sqrt(dotR(f, f));
    const Real c = (distance - s.radius) * (distance + s.radius);
    if (b < Real(0)) {
        roots.tFar = halfChord - b;
        roots.tNear = c / roots.tFar;
    } else {
        roots.tNear = -b - halfChord;
        roots.tFar = c / roots.tNear;
    }
    const Real reach = std::max(std::abs(roots.tNear), std::abs(roots.tFar));
    const Real displacement = fError + reach * ray.dirError + Real(2) * u * (fSize + reach);
    const Real slope = s.radius / std::max(halfChord, u * s.radius);
    roots.tError = displacement * slope;
    const Real nearReach = std::abs(roots.tNear);
    roots.tErrorNear =
        (fError + nearReach * ray.dirError + Real(2) * u * (fSize + nearReach)) * slope;
    return true;
}

template <class Real>
void Reference<Real>::surfaceAt(const RayR& ray, Real t, Real tError, const Sphere& s, Vec3& point,
                                Vec3& n, Real& pointError, Real& nError) {
    const Real u = roundoff;
    point = ray.origin + t * ray.dir;
    n = normalizeR(point - s.center);
    pointError = tError + u * sizeR(point);
    nError = (pointError + u * (sizeR(point) + sizeR(s.center))) / s.radius + Real(2) * u;
}

template <class Real>
void Reference<Real>::considerHit(const Buffers& scene, const RayR& ray, int i, const Sphere& s,
                                  int leaving, bool leavingInside, HitR& hit,
                                  std::uint32_t& hitOrder, Real& nearestOther, bool& doubt) {
    if (i == leaving && !leavingInside) return;
    RootsR roots;
    if (!sphereRoots(ray, s, roots, Real(scene.sceneExtent))) return;
    const Real margin = errorMargin * roots.tError;
    const Real nearMargin = errorMargin * roots.tErrorNear;
    const Real nearLow = std::max(roots.tNear - nearMargin, roots.axis - roots.spread);
    const Real nearHigh = std::min(roots.tNear + nearMargin, roots.axis + roots.extentError);
    const Real farLow = std::max(roots.tFar - margin, roots.axis - roots.extentError);
    const Real farHigh = std::min(roots.tFar + margin, roots.axis + roots.spread);
    const bool inside = i == leaving || roots.tNear <= Real(0);
    const Real t = inside ? roots.tFar : roots.tNear;
    const Real low = inside ? farLow : nearLow;
    const Real high = inside ? farHigh : nearHigh;
    if (high <= Real(0)) return;
    if (low <= Real(0) || (i != leaving && nearLow <= Real(0) && nearHigh >= Real(0)))
        doubt = true;
    if (roots.grazing) nearestOther = std::min(nearestOther, low);
    if (!roots.hit || t <= Real(0)) return;
    if (hit.sphere < 0 || t < hit.t || (t == hit.t && s.order < hitOrder)) {
        if (hit.sphere >= 0) nearestOther = std::min(nearestOther, hit.low);
        hit = HitR{i, t, inside ? roots.tError : roots.tErrorNear, inside, low, high};
        hitOrder = s.order;
    } else {
        nearestOther = std::min(nearestOther, low);
    }
}

template <class Real>
BoxGrowth Reference<Real>::rayGrowth(const Buffers& scene, const RayR& ray, bool uncertain) {
    const Real u = roundoff;
    const Real extent = Real(scene.sceneExtent);
    const Real rounding = Real(16) * u * (sizeR(ray.origin) + extent);
    if (uncertain) return {float(errorMargin * rounding), 0.0f, float(extent)};
    const BoxGrowth growth{float(errorMargin * (ray.originError + rounding)),
                           float(errorMargin * ray.dirError), float(extent)};
    if (growth.slope * growth.cap <= growth.base) return {widestMargin(growth), 0.0f, 0.0f};
    return growth;
}

template <class Real>
void Reference<Real>::closestHit(const Buffers& scene, const RayR& ray, bool primary, int leaving,
                                 bool leavingInside, bool uncertain, bool doubtCounts,
                                 bool untilUncertain, HitR& hit, bool& doubt) {
    countRay();
    doubt = false;
    hit = HitR{};
    std::uint32_t hitOrder = 0;
    Real nearestOther = realMax;
    Real leastReach = realMax;
    bool narrowed = uncertain || !doubtCounts;
    BoxGrowth growth = rayGrowth(scene, ray, narrowed);
    // A ray known only within a wide cone doubts at once (the kernel's reasons, reference.glsl).
    if (!narrowed && growth.slope > RT_WIDE_SLOPE) {
        doubt = true;
        if (untilUncertain) return;
        growth.slope = 0.0f;
        narrowed = true;
    }
    float margin = widestMargin(growth);
    const glm::vec3 origin(ray.origin), inverseDir = walkInverse(scene.nodeBoxes, glm::vec3(ray.dir));
    float far = RT_FLOAT_MAX;
    const bool cells = primary && scene.cellColumns != 0;
    std::uint32_t node = 0, end = 0, first, count;
    if (cells) cellList(scene, origin, node, end);
    while (nextSpheres(scene, cells, node, end, origin, inverseDir, -margin, far, growth, first,
                       count)) {
        for (std::uint32_t k = first; k < first + count; ++k)
            considerHit(scene, ray, int(k), scene.spheres[k], leaving, leavingInside, hit,
                        hitOrder, nearestOther, doubt);
        if (!narrowed && doubt) {
            if (untilUncertain) return;
            growth.slope = 0.0f;
            margin = growth.base;
            narrowed = true;
        }
        if (!narrowed && untilUncertain && nearestOther < realMax)
            far = std::min(far, float(nearestOther) + growth.base);
        if (hit.sphere >= 0 && hit.reach < leastReach) {
            leastReach = hit.reach;
            far = std::min(far, float(leastReach) + margin);
        }
    }
    if (nearestOther < (hit.sphere < 0 ? realMax : hit.reach)) doubt = true;
}

// One sphere as a blocker: true where it blocks the light clear of the margins, which settles
// it (no doubt left); one within them, or one that could be, leaves the answer in doubt.
template <class Real>
bool Reference<Real>::considerBlocker(const Buffers& scene, const RayR& shadowRay, const Sphere& s,
                                      Real lightDistance, Real distanceError, bool& blocked,
                                      bool& doubt) {
    RootsR roots;
    if (!sphereRoots(shadowRay, s, roots, Real(scene.sceneExtent))) return false;
    const Real rootMargin = errorMargin * (roots.tError + distanceError);
    const bool nearRoot = roots.tNear > Real(0) && roots.tNear < lightDistance;
    const bool farRoot = roots.tFar > Real(0) && roots.tFar < lightDistance;
    const bool close = roots.grazing || std::abs(roots.tNear) <= rootMargin ||
                       std::abs(roots.tFar) <= rootMargin ||
                       std::abs(roots.tNear - lightDistance) <= rootMargin ||
                       std::abs(roots.tFar - lightDistance) <= rootMargin;
    if (roots.hit && (nearRoot || farRoot)) {
        if (!close) {
            doubt = false;
            return true;
        }
        blocked = true;
        doubt = true;
    } else if (close && roots.tFar > -rootMargin && roots.tNear < lightDistance + rootMargin) {
        doubt = true;
    }
    return false;
}

template <class Real>
bool Reference<Real>::occluded(const Buffers& scene, const RayR& shadowRay, Real lightDistance,
                               Real distanceError, int leaving, std::uint32_t light,
                               glm::vec3 fromLight, bool uncertain, bool& doubt) {
    countRay();
    doubt = false;
    bool blocked = false;
    const BoxGrowth growth = rayGrowth(scene, shadowRay, uncertain);
    const float margin = widestMargin(growth);
    const glm::vec3 origin(shadowRay.origin), inverseDir = walkInverse(scene.nodeBoxes, glm::vec3(shadowRay.dir));
    std::uint32_t node = 0, end = 0, first, count;
    const bool lists = lightList(scene, light, fromLight, margin, node, end);
    const float reach = gpu::lightReach(float(lightDistance), margin);
    while (nextBlockers(scene, lists, node, end, reach, origin, inverseDir, -margin,
                        float(lightDistance) + margin, growth, first, count)) {
        for (std::uint32_t k = first; k < first + count; ++k) {
            if (int(k) == leaving) continue;
            if (considerBlocker(scene, shadowRay, scene.spheres[k], lightDistance, distanceError,
                                blocked, doubt))
                return true;
        }
    }
    return blocked;
}

template <class Real>
auto Reference<Real>::maxChannel(Vec3 c) -> Real {
    return std::max(std::max(std::abs(c.r), std::abs(c.g)), std::abs(c.b));
}

template <class Real>
auto Reference<Real>::directLight(const Buffers& scene, Vec3 point, Real pointError, Vec3 n,
                                  Real nError, int sphere, const Material& m, Real coef,
                                  Real& colourError, bool& uncertain) -> Vec3 {
    const Real u = roundoff;
    Vec3 colour(Real(0));
    for (std::uint32_t j = 0; j < scene.lights.size(); ++j) {
        const Light& light = scene.lights[j];
        const Vec3 toLight = light.position - point;
        if (dotR(n, toLight) <= Real(0)) continue;
        const Real lightDistance = std::sqrt(dotR(toLight, toLight));
        const Vec3 lightDir = (Real(1) / lightDistance) * toLight;
        const Real toLightError = pointError + u * (sizeR(light.position) + sizeR(point));
        const Real dirError = toLightError / lightDistance + Real(2) * u;
        const Real strongest = coef * maxChannel(light.intensity * m.diffuse);
        const RayR shadowRay{point, lightDir, pointError, dirError};
        bool doubt;
        const bool shadowed = occluded(scene, shadowRay, lightDistance,
                                       toLightError + u * lightDistance, sphere, j,
                                       -glm::vec3(toLight), uncertain, doubt);
        if (doubt && strongest * Real(255) >= Real(1)) uncertain = true;
        if (!shadowed) {
            const Real lambert = dotR(lightDir, n) * coef;
            colour += lambert * light.intensity * m.diffuse;
            colourError += strongest * (dirError + nError + Real(4) * u);
        }
    }
    return colour;
}

template <class Real>
bool Reference<Real>::settled(Vec3 colour, Vec3 remaining) {
    for (int c = 0; c < 3; ++c) {
        const Real upper = colour[c] + remaining[c];
        if (toByte(colour[c]) != toByte(upper)) return false;
    }
    return true;
}

template <class Real>
auto Reference<Real>::primaryRay(glm::vec2 position) -> RayR {
    return RayR{Vec3(Real(position.x), Real(position.y), Real(0)), Vec3(Real(0), Real(0), Real(1)),
                Real(0), Real(0)};
}

// certainMiss for primaryRay(position), its terms worked out for that ray: with d = (0, 0, 1)
// and no error, f.d is f.z exactly (the other products are zeros), so l is (f.x, f.y, 0) up to
// the signs of zeros and |l|^2 is f.x^2 + f.y^2; sizeR of the origin is |x| + |y|, and the zero
// errors add nothing (0 + x is x). The same roundings as certainMiss, in half the operations.
template <class Real>
bool Reference<Real>::primaryCertainMiss(Vec3 origin, Real originSize, const Sphere& s) {
    const Vec3 f = origin - s.center;
    const Real beyond = missReach(Real(0), originSize, sizeR(f), Real(0), s.radius);
    return f.x * f.x + f.y * f.y > beyond * beyond;
}

template <class Real>
bool Reference<Real>::primaryMissesAll(const Buffers& scene, glm::vec2 position) {
    const Vec3 origin = primaryRay(position).origin;
    const Real originSize = std::abs(origin.x) + std::abs(origin.y);
    std::uint32_t entry = 0, end = 0;
    if (scene.cellColumns != 0) {
        cellList(scene, glm::vec3(origin), entry, end);
        for (; entry < end; ++entry)
            if (!primaryCertainMiss(origin, originSize, scene.spheres[scene.cells[entry].sphere]))
                return false;
        return true;
    }
    if (!scene.nodes.empty() || scene.spheres.size() >= bvhCrossover) return false;
    for (const Sphere& s : scene.spheres)
        if (!primaryCertainMiss(origin, originSize, s)) return false;
    return true;
}

template <class Real>
auto Reference<Real>::traceReference(const Buffers& scene, glm::vec2 position,
                                     bool untilUncertain, unsigned& flags) -> Vec3 {
    const Real u = roundoff;
    Vec3 colour(Real(0));
    Real coef = Real(1);
    RayR ray = primaryRay(position);
    int leaving = -1;
    bool leavingInside = false;
    bool uncertain = false;
    Real colourError = Real(0);
    // The twin's shortcut for the background: a primary ray that certainly misses every sphere
    // its walk could test (as sphereRoots asks it first) meets nothing, doubts nothing, and
    // leaves the colour black without a flag, as the loop below would after its first query.
    if (scene.maxBounces > 0 && primaryMissesAll(scene, position)) {
        countRay();
        flags = 0;
        return colour;
    }
    unsigned bounce;
    for (bounce = 0; bounce < scene.maxBounces; ++bounce) {
        HitR hit;
        bool doubt;
        const bool doubtCounts =
            coef * maxChannel(Vec3(scene.remainingBound)) * Real(255) >= Real(1);
        closestHit(scene, ray, bounce == 0, leaving, leavingInside, uncertain, doubtCounts,
                   untilUncertain, hit, doubt);
        Vec3 point, n;
        Real pointError, nError;
        bool surfaceKnown = false;
        // Robust's primary hit again in double (cpu/primary_hit.h, the kernel's
        // RT_PRIMARY_IN_DOUBLE), in a scene of many spheres: its point and normal.
        if constexpr (std::is_same_v<Real, float>)
            if (bounce == 0 && hit.sphere >= 0 && !scene.exactSpheres.empty()) {
                surfaceKnown =
                    exactPrimarySurface(scene, position, hit, point, n, pointError, nError);
                if (!surfaceKnown) doubt = true;
            }
        if (doubt && doubtCounts) uncertain = true;
        if (hit.sphere < 0 || (uncertain && untilUncertain)) break;

        const Sphere& s = scene.spheres[std::size_t(hit.sphere)];
        if (!surfaceKnown) surfaceAt(ray, hit.t, hit.tError, s, point, n, pointError, nError);
        const Material& m = scene.materials[s.materialId];
        colour += directLight(scene, point, pointError, n, nError, hit.sphere, m, coef,
                              colourError, uncertain);

        coef *= m.reflection;
        if (coef <= Real(0) || (uncertain && untilUncertain) ||
            settled(colour, coef * Vec3(scene.remainingBound)))
            break;
        const Real reflet = Real(2) * dotR(ray.dir, n);
        const Real dirError = ray.dirError + Real(2) * nError + Real(6) * u;
        ray = RayR{point, normalizeR(ray.dir - reflet * n), pointError, dirError};
        leaving = hit.sphere;
        leavingInside = hit.inside;
    }
    flags = bounce == scene.maxBounces ? RT_FLAG_BOUNCE_CAP : 0u;
    if (uncertain || errorMargin * colourError * Real(255) >= Real(1)) flags |= RT_FLAG_UNCERTAIN;
    return colour;
}

template struct Reference<float>;
template struct Reference<double>;

}  // namespace rt::cpu
