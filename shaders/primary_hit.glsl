// Robust's primary rays, their hit again in double. A primary ray is exact in float ((x, y, 0)
// along +z), so on the sphere float found (certainly the nearest, or the pixel is in doubt) its
// hit in double is known to double's roundoff, where float's root error, which a glancing hit
// magnifies by r / halfChord, would set the bounds of every later bounce. The spheres come in
// double from exactSphereAt. Built into robust's RobustExact builds (RT_PRIMARY_IN_DOUBLE),
// which need shaderFloat64, for scenes of 8 spheres or more (host/scene/prepare.h's
// primaryInDoubleFrom). The CPU twin is host/cpu/primary_hit.cpp.
#ifndef RT_PRIMARY_HIT_GLSL
#define RT_PRIMARY_HIT_GLSL

// roots.glsl again, in double: RayR64 and RootsR64, and its functions over them (sphereRoots,
// surfaceAt).
#include "real_double.glsl"
#define RayR RayR64
#define RootsR RootsR64
#include "roots.glsl"
#undef RootsR
#undef RayR
#include "real_float.glsl"

// The hit of the primary ray at `position` on float's nearest sphere, in double: its point and
// normal rounded once to float, with their error bounds (double's own, and that one rounding:
// at most u of |p|, and of |n| <= |n.x| + |n.y| + |n.z| <= 2). False where double's line
// misses that sphere (float's hit was a graze its margin missed): the caller doubts it.
bool exactPrimarySurface(vec2 position, HitR hit, out vec3 point, out vec3 n,
                         out float pointError, out float nError) {
    const float u = REAL_ROUNDOFF;
    const RayR64 ray = RayR64(dvec3(position, 0.0lf), dvec3(0.0lf, 0.0lf, 1.0lf), 0.0lf, 0.0lf);
    const GpuSphereF64 s = exactSphereAt(uint(hit.sphere));
    RootsR64 roots;
    if (!sphereRoots(ray, s, roots) || !roots.hit) return false;
    dvec3 exactPoint, exactNormal;
    double exactPointError, exactNError;
    surfaceAt(ray, hit.inside ? roots.tFar : roots.tNear,
              hit.inside ? roots.tError : roots.tErrorNear, s, exactPoint, exactNormal,
              exactPointError, exactNError);
    point = vec3(exactPoint);
    n = vec3(exactNormal);
    precise float roundedPointError = float(exactPointError) + u * sizeR(point);
    precise float roundedNError = float(exactNError) + 2.0 * u;
    pointError = roundedPointError;
    nError = roundedNError;
    return true;
}

#endif
