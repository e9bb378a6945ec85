// Robust's primary rays, met in double. A primary ray is exact in float ((x, y, 0) along +z),
// so in double its hit is known to double's roundoff, where float's root error, which a
// glancing hit magnifies by r / halfChord, would set the bounds of every later bounce. The walk
// takes the float tree and cells (their boxes, grown by float's rounding, hold the spheres in
// double too); the spheres come in double from exactSphereAt. Built into robust's kernels
// (RT_PRIMARY_IN_DOUBLE), which then need shaderFloat64. The CPU twin is
// host/cpu/primary_hit.cpp.
#ifndef RT_PRIMARY_HIT_GLSL
#define RT_PRIMARY_HIT_GLSL

// hits.glsl again, in double: RayR64, HitR64 and RootsR64, its functions over them, and a
// closestHit that reads exactSphereAt's spheres.
#include "real_double.glsl"
#define RayR RayR64
#define HitR HitR64
#define RootsR RootsR64
#define sphereAt exactSphereAt
#include "hits.glsl"
#undef sphereAt
#undef RootsR
#undef HitR
#undef RayR
#include "real_float.glsl"

#define EXACT_ROUNDOFF 1.1102230246251565e-16lf  // double's, as real_double.glsl's REAL_ROUNDOFF

// The nearest hit of the primary ray at `position`, and where the float bounces go on from:
// its point and normal, rounded once to float, with their error bounds (double's own, and that
// one rounding: at most u of |p|, and of |n| <= |n.x| + |n.y| + |n.z| <= 2). Its doubt as
// closestHit's.
void closestPrimaryHit(vec2 position, bool doubtCounts, bool untilUncertain, out HitR hit,
                       out bool doubt, out vec3 point, out vec3 n, out float pointError,
                       out float nError) {
    const float u = REAL_ROUNDOFF;
    const RayR64 ray = RayR64(dvec3(position, 0.0lf), dvec3(0.0lf, 0.0lf, 1.0lf), 0.0lf, 0.0lf);
    HitR64 exact;
    closestHit(ray, true, -1, false, false, doubtCounts, untilUncertain, exact, doubt);
    hit = HitR(exact.sphere, float(exact.t), 0.0, exact.inside, float(exact.low),
               float(exact.reach));
    if (exact.sphere < 0) return;
    const GpuSphereF64 s = exactSphereAt(uint(exact.sphere));
    precise dvec3 exactPoint = ray.origin + exact.t * ray.dir;
    precise dvec3 exactNormal = normalizeR(exactPoint - s.center);
    precise double exactPointError = exact.tError + EXACT_ROUNDOFF * sizeR(exactPoint);
    precise double exactNError =
        (exactPointError + EXACT_ROUNDOFF * (sizeR(exactPoint) + sizeR(s.center))) / s.radius +
        2.0lf * EXACT_ROUNDOFF;
    point = vec3(exactPoint);
    n = vec3(exactNormal);
    precise float roundedPointError = float(exactPointError) + u * sizeR(point);
    precise float roundedNError = float(exactNError) + 2.0 * u;
    pointError = roundedPointError;
    nError = roundedNError;
}

#endif
