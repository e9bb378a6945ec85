// The reference semantics: the tutorial's shading model (point lights, Lambert, hard shadows,
// perfect mirrors, min(c * 255, 255)) without its three artefacts. Primary rays start on a plane
// in front of every sphere (z = 0 in the host's rebased frame) with no far limit; no epsilon,
// the sphere a ray leaves is excluded exactly instead; reflections are followed until what is
// left cannot change the 8-bit result. Written once for float (`robust`) and double (`double`,
// the reference itself); the CPU twin is host/cpu/reference.h and reference.cpp.
//
// Alongside, every ray carries a first-order bound of its rounding error (of its origin and of
// its direction), and every root one of its own. Where a decision (hit or miss, which sphere is
// nearest, shadow or light) could go the other way within ERROR_MARGIN times those bounds, or
// the colour could be a step off, the pixel is flagged RT_FLAG_UNCERTAIN: method `auto`
// traces it again in double.
#ifndef RT_REFERENCE_GLSL
#define RT_REFERENCE_GLSL

#define ERROR_MARGIN REAL(RT_ERROR_MARGIN)

#include "hits.glsl"
#ifdef RT_PRIMARY_IN_DOUBLE
#include "primary_hit.glsl"
#endif

// Any surface between the point and the light. The sphere the point lies on is left through
// its outside (the light is on the outer side of the normal), so it cannot be met again.
// A blocker clear of the margins settles it; otherwise a blocker within them, or one that could
// be, leaves the answer in doubt (whatever order the spheres come in).
// The ray walks its light's list where the scene has them (lightList): as far as the boxes lie
// within the light's distance, its margins at both ends and a little for the rounding.
bool occluded(RayR shadowRay, REAL lightDistance, REAL distanceError, int leaving, uint light,
              vec3 fromLight, bool uncertain, out bool doubt) {
    doubt = false;
    bool blocked = false;
    const BoxGrowth growth = rayGrowth(shadowRay, uncertain);
    const float margin = widestMargin(growth);
    const vec3 origin = vec3(shadowRay.origin), inverseDir = walkInverse(vec3(shadowRay.dir));
    uint node = 0u, end = 0u, first, count;
    const bool lists = lightList(light, fromLight, margin, node, end);
    const float reach = lightReach(float(lightDistance), margin);
    while (spend() && nextBlockers(lists, node, end, reach, origin, inverseDir, -margin,
                                   float(lightDistance) + margin, growth, first, count)) {
        for (uint k = first; spend() && k < first + count; ++k) {
            if (int(k) == leaving) continue;
            RootsR roots;
            if (!sphereRoots(shadowRay, sphereAt(k), roots)) continue;
            precise REAL rootMargin = ERROR_MARGIN * (roots.tError + distanceError);
            const bool nearRoot = (roots.tNear > REAL(0) && roots.tNear < lightDistance);
            const bool farRoot = (roots.tFar > REAL(0) && roots.tFar < lightDistance);
            const bool close = roots.grazing || abs(roots.tNear) <= rootMargin ||
                               abs(roots.tFar) <= rootMargin ||
                               abs(roots.tNear - lightDistance) <= rootMargin ||
                               abs(roots.tFar - lightDistance) <= rootMargin;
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
        }
    }
    return blocked;
}

// The largest channel of a colour.
REAL maxChannel(VEC3 c) { return max(max(abs(c.r), abs(c.g)), abs(c.b)); }

// Lambert light from every unshadowed light at the hit, scaled by what the path kept so far.
// What rounding could change of it goes into colourError; a shadow in doubt makes the pixel
// uncertain when the light could change it by a step.
VEC3 directLight(VEC3 point, REAL pointError, VEC3 n, REAL nError, int sphere, MATERIAL_T m,
                 REAL coef, inout REAL colourError, inout bool uncertain) {
    const REAL u = REAL_ROUNDOFF;
    precise VEC3 colour = VEC3(REAL(0));
    for (uint j = 0u; spend() && j < LIGHT_COUNT; ++j) {
        const LIGHT_T light = lightAt(j);
        precise VEC3 toLight = light.position - point;
        if (dotR(n, toLight) <= REAL(0)) continue;
        precise REAL lightDistance = sqrt(dotR(toLight, toLight));
        precise VEC3 lightDir = (REAL(1) / lightDistance) * toLight;
        precise REAL toLightError = pointError + u * (sizeR(light.position) + sizeR(point));
        precise REAL dirError = toLightError / lightDistance + REAL(2) * u;
        precise REAL strongest = coef * maxChannel(light.intensity * m.diffuse);
        const RayR shadowRay = RayR(point, lightDir, pointError, dirError);
        bool doubt;
        const bool shadowed =
            occluded(shadowRay, lightDistance, toLightError + u * lightDistance, sphere, j,
                     -vec3(toLight), uncertain, doubt);
        if (doubt && strongest * REAL(255) >= REAL(1)) uncertain = true;
        if (!shadowed) {
            precise REAL lambert = dotR(lightDir, n) * coef;
            colour += lambert * light.intensity * m.diffuse;
            colourError += strongest * (dirError + nError + REAL(4) * u);
        }
    }
    return colour;
}

// True when nothing later bounces can add (at most `remaining`) changes any channel's byte.
bool settled(VEC3 colour, VEC3 remaining) {
    for (int c = 0; spend() && c < 3; ++c) {
        precise REAL upper = colour[c] + remaining[c];
        if (toByte(colour[c]) != toByte(upper)) return false;
    }
    return true;
}

// The path from the start plane: light at each hit, then the mirror direction, until the
// ray escapes, nothing is reflected, or what further bounces can add cannot change a byte; with
// RT_TRACE_UNTIL_UNCERTAIN, also once the pixel is uncertain (its colour is traced again). The
// primary ray's hit comes before the loop: lavapipe 22.3 runs both sides of a branch, and the
// loop's own walk then stays the only one in it.
VEC3 traceReference(vec2 position, out uint flags) {
    const bool untilUncertain = (push.sampleFlags & RT_TRACE_UNTIL_UNCERTAIN) != 0u;
    const REAL u = REAL_ROUNDOFF;
    precise VEC3 colour = VEC3(REAL(0));
    precise REAL coef = REAL(1);
    RayR ray = RayR(VEC3(REAL(position.x), REAL(position.y), REAL(0)),
                    VEC3(REAL(0), REAL(0), REAL(1)), REAL(0), REAL(0));
    int leaving = -1;
    bool leavingInside = false;
    bool uncertain = false;
    precise REAL colourError = REAL(0);
    HitR hit;
    bool doubt;
    // Another hit would change at most what this path still carries.
    bool doubtCounts = maxChannel(VEC3(push.remainingBound)) * REAL(255) >= REAL(1);
    precise VEC3 point;
    precise VEC3 n;
    precise REAL pointError;
    precise REAL nError;
#ifdef RT_PRIMARY_IN_DOUBLE
    // Robust meets it in double (primary_hit.glsl), with its point and normal.
    bool surfaceKnown = true;
    closestPrimaryHit(position, doubtCounts, untilUncertain, hit, doubt, point, n, pointError,
                      nError);
#else
    bool surfaceKnown = false;
    closestHit(ray, true, leaving, leavingInside, uncertain, doubtCounts, untilUncertain, hit,
               doubt);
#endif
    uint bounce = 0u;
    while (spend()) {
        if (doubt && doubtCounts) uncertain = true;
        if (hit.sphere < 0 || (uncertain && untilUncertain)) break;

        const SPHERE_T s = sphereAt(uint(hit.sphere));
        if (!surfaceKnown) {
            point = ray.origin + hit.t * ray.dir;
            n = normalizeR(point - s.center);
            pointError = hit.tError + u * sizeR(point);
            nError = (pointError + u * (sizeR(point) + sizeR(s.center))) / s.radius + REAL(2) * u;
        }
        surfaceKnown = false;
        const MATERIAL_T m = materialAt(s.materialId);
        colour += directLight(point, pointError, n, nError, hit.sphere, m, coef, colourError,
                              uncertain);

        coef *= m.reflection;
        if (coef <= REAL(0) || (uncertain && untilUncertain) ||
            settled(colour, coef * VEC3(push.remainingBound)))
            break;
        precise REAL reflet = REAL(2) * dotR(ray.dir, n);
        // A mirror turns the direction's error with it, and a normal off by e turns it by 2e.
        precise REAL dirError = ray.dirError + REAL(2) * nError + REAL(6) * u;
        ray = RayR(point, normalizeR(ray.dir - reflet * n), pointError, dirError);
        leaving = hit.sphere;
        leavingInside = hit.inside;
        if (++bounce == push.maxBounces) break;
        doubtCounts = coef * maxChannel(VEC3(push.remainingBound)) * REAL(255) >= REAL(1);
        closestHit(ray, false, leaving, leavingInside, uncertain, doubtCounts, untilUncertain, hit,
                   doubt);
    }
    flags = bounce == push.maxBounces ? RT_FLAG_BOUNCE_CAP : 0u;
    if (outOfBudget()) flags = RT_FLAG_LOOP_LIMIT;
    if (uncertain || ERROR_MARGIN * colourError * REAL(255) >= REAL(1)) flags |= RT_FLAG_UNCERTAIN;
    return colour;
}

#endif
