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

#include "roots.glsl"

struct HitR {
    int sphere;  // -1: nothing
    REAL t;
    REAL tError;
    bool inside;  // the ray left from inside this sphere: it meets only the far root
    REAL low;     // where the exact root may lie: at least low, at most reach
    REAL reach;
};

#ifdef RT_PRIMARY_IN_DOUBLE
#include "primary_hit.glsl"
#endif

// One sphere as a candidate for the nearest hit. The sphere the ray leaves is not met again,
// unless the ray left it from inside: then only its far root counts. An equal hit goes to the
// sphere first in the file. Candidates other than the nearest (and grazing ones) leave in
// nearestOther how near they could be; a root near 0 may lie on either side of the origin.
void considerHit(RayR ray, int i, SPHERE_T s, int leaving, bool leavingInside, inout HitR hit,
                 inout uint hitOrder, inout REAL nearestOther, inout bool doubt) {
    if (i == leaving && !leavingInside) return;
    RootsR roots;
    if (!sphereRoots(ray, s, roots)) return;
    precise REAL margin = ERROR_MARGIN * roots.tError;
    precise REAL nearMargin = ERROR_MARGIN * roots.tErrorNear;
    // Where the exact roots may lie: within the margin of the float ones, and within the
    // sphere's own extent along the ray (the near root no farther than the centre's foot).
    precise REAL nearLow = max(roots.tNear - nearMargin, roots.axis - roots.spread);
    precise REAL nearHigh = min(roots.tNear + nearMargin, roots.axis + roots.extentError);
    precise REAL farLow = max(roots.tFar - margin, roots.axis - roots.extentError);
    precise REAL farHigh = min(roots.tFar + margin, roots.axis + roots.spread);
    const bool inside = i == leaving || roots.tNear <= REAL(0);
    const REAL t = inside ? roots.tFar : roots.tNear;
    const REAL low = inside ? farLow : nearLow;
    const REAL high = inside ? farHigh : nearHigh;
    if (high <= REAL(0)) return;  // certainly behind the origin
    if (low <= REAL(0) || (i != leaving && nearLow <= REAL(0) && nearHigh >= REAL(0))) doubt = true;
    if (roots.grazing) nearestOther = min(nearestOther, low);
    if (!roots.hit || t <= REAL(0)) return;
    if (hit.sphere < 0 || t < hit.t || (t == hit.t && s.order < hitOrder)) {
        if (hit.sphere >= 0) nearestOther = min(nearestOther, hit.low);
        hit = HitR(i, t, inside ? roots.tError : roots.tErrorNear, inside, low, high);
        hitOrder = s.order;
    } else {
        nearestOther = min(nearestOther, low);
    }
}

// How far beyond a box a sphere the ray must meet may lie: the ray's own error bound as it
// grows along the line up to the box's far corner (the boxes already hold what rounding does to
// the spheres), and so at least the extentError of every sphere inside, which takes the same
// terms at |f| + r: a sphere whose box the walk passes by has no exact root there either, and
// the walk can stop at the hit's reach whatever its order. Once the pixel is uncertain its
// doubts no longer count, only float's answer: the boxes then hold float's own line, as a
// primary ray's do (a ray that left a grazing hit may not know its direction at all, and would
// otherwise test every sphere).
BoxGrowth rayGrowth(RayR ray, bool uncertain) {
    const REAL u = REAL_ROUNDOFF;
    const REAL extent = REAL(push.sceneExtent);
    const REAL rounding = REAL(16) * u * (sizeR(ray.origin) + extent);
    if (uncertain) return BoxGrowth(float(ERROR_MARGIN * rounding), 0.0, float(extent));
    const BoxGrowth growth = BoxGrowth(float(ERROR_MARGIN * (ray.originError + rounding)),
                                       float(ERROR_MARGIN * ray.dirError), float(extent));
    // Where the direction's share is no more than the rest (a primary ray's, most shadow rays'),
    // one margin for every box costs less than working each box's out.
    if (growth.slope * growth.cap <= growth.base) return BoxGrowth(widestMargin(growth), 0.0, 0.0);
    return growth;
}

// The nearest sphere at t > 0, and whether another could be nearer within the margins (a
// primary ray walks its cell's list where the scene has them, nearest box first). A
// sphere whose every exact root lies beyond the least reach of the hits so far cannot be
// nearer (or, if that hit is not the nearest, the doubt is raised by it), so the walk stops
// there; every sphere it passes by has its roots beyond, so the doubt is the same in any order.
// Where a doubt would not count (doubtCounts false: the pixel is uncertain already, or this
// path carries too little to move a byte), only float's answer matters, and the walk holds
// float's own line from the start; where one does, it does from the first doubt on (a doubt
// stays). With untilUncertain (auto's float pass, whose uncertain pixels are traced again) the
// walk ends at the first doubt instead, and no box beyond the nearest other candidate is
// entered: a hit there could not clear the doubt that candidate raises.
// (Out parameters, not a return value: glslang 12 crashes tracing `precise` back through it.)
void closestHit(RayR ray, bool primary, int leaving, bool leavingInside, bool uncertain,
                bool doubtCounts, bool untilUncertain, out HitR hit, out bool doubt) {
    doubt = false;
    hit = HitR(-1, REAL(0), REAL(0), false, REAL(0), REAL(0));
    uint hitOrder = 0u;
    REAL nearestOther = REAL_MAX;  // the least low of every other candidate
    bool narrowed = uncertain || !doubtCounts;
    BoxGrowth growth = rayGrowth(ray, narrowed);
    // A ray known only within a wide cone (a slope above RT_WIDE_SLOPE: convex mirrors widen a
    // direction's error at every bounce) could meet almost anything the cone holds, so its
    // doubt is all but certain, and its walk through a tree is the dearest of a dense scene
    // (docs/performance.md, section 3). It raises its doubt at once and, as after any doubt that
    // counts, holds float's own line; auto's float pass ends here (the pixel goes to double).
    if (!narrowed && growth.slope > RT_WIDE_SLOPE) {
        doubt = true;
        if (untilUncertain) return;
        growth.slope = 0.0;
        narrowed = true;
    }
#ifdef RT_WITHOUT_TREE
    // No tree: every sphere, as the walk's one leaf would give them (charged as that walk spends).
    if (!spendAll(SPHERE_COUNT + 3u)) return;
    [[dont_unroll]] for (uint k = 0u; k < SPHERE_COUNT; ++k)
        considerHit(ray, int(k), sphereShapeAt(k), leaving, leavingInside, hit, hitOrder,
                    nearestOther, doubt);
#else
    REAL leastReach = REAL_MAX;
    float margin = widestMargin(growth);
    const vec3 origin = vec3(ray.origin), inverseDir = walkInverse(vec3(ray.dir));
    float far = RT_FLOAT_MAX;
    const bool cells = primary && CELL_COLUMNS != 0u;
    uint node = 0u, end = 0u, first, count;
    if (cells) cellList(origin, node, end);
    while (spend() &&
           nextSpheres(cells, node, end, origin, inverseDir, -margin, far, growth, first, count)) {
        for (uint k = first; spend() && k < first + count; ++k)
            considerHit(ray, int(k), sphereAt(k), leaving, leavingInside, hit, hitOrder,
                        nearestOther, doubt);
        if (!narrowed && doubt) {
            if (untilUncertain) return;
            growth.slope = 0.0;
            margin = growth.base;
            narrowed = true;
        }
        if (!narrowed && untilUncertain && nearestOther < REAL_MAX)
            far = min(far, float(nearestOther) + growth.base);
        if (hit.sphere >= 0 && hit.reach < leastReach) {
            leastReach = hit.reach;
            far = min(far, float(leastReach) + margin);
        }
    }
#endif
    if (nearestOther < (hit.sphere < 0 ? REAL_MAX : hit.reach)) doubt = true;
}

// One sphere as a blocker of the shadow ray: true where it blocks the light clear of the
// margins, which settles it (no doubt left); a blocker within them, or one that could be,
// leaves the answer in doubt (whatever order the spheres come in).
bool considerBlocker(RayR shadowRay, SPHERE_T s, REAL lightDistance, REAL distanceError,
                     inout bool blocked, inout bool doubt) {
    RootsR roots;
    if (!sphereRoots(shadowRay, s, roots)) return false;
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
    return false;
}

// Any surface between the point and the light. The sphere the point lies on is left through
// its outside (the light is on the outer side of the normal), so it cannot be met again.
// The ray walks its light's list where the scene has them (lightList): as far as the boxes lie
// within the light's distance, its margins at both ends and a little for the rounding.
bool occluded(RayR shadowRay, REAL lightDistance, REAL distanceError, int leaving, uint light,
              vec3 fromLight, bool uncertain, out bool doubt) {
    doubt = false;
    bool blocked = false;
#ifdef RT_WITHOUT_TREE
    // No tree: every sphere, as the walk's one leaf would give them (charged as that walk spends).
    if (!spendAll(SPHERE_COUNT + 3u)) return blocked;
    [[dont_unroll]] for (uint k = 0u; k < SPHERE_COUNT; ++k) {
        if (int(k) == leaving) continue;
        if (considerBlocker(shadowRay, sphereShapeAt(k), lightDistance, distanceError, blocked, doubt))
            return true;
    }
#else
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
            if (considerBlocker(shadowRay, sphereAt(k), lightDistance, distanceError, blocked,
                                doubt))
                return true;
        }
    }
#endif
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
// RT_TRACE_UNTIL_UNCERTAIN, also once the pixel is uncertain (its colour is traced again).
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
    uint bounce;
    for (bounce = 0u; spend() && bounce < push.maxBounces; ++bounce) {
        HitR hit;
        bool doubt;
        // Another hit would change at most what this path still carries.
        const bool doubtCounts = coef * maxChannel(VEC3(push.remainingBound)) * REAL(255) >= REAL(1);
        closestHit(ray, bounce == 0u, leaving, leavingInside, uncertain, doubtCounts,
                   untilUncertain, hit, doubt);
        precise VEC3 point;
        precise VEC3 n;
        precise REAL pointError;
        precise REAL nError;
        bool surfaceKnown = false;
#ifdef RT_PRIMARY_IN_DOUBLE
        // Robust's primary hit again in double (primary_hit.glsl; the build for scenes of many
        // spheres): its point and normal.
        if (bounce == 0u && hit.sphere >= 0) {
            surfaceKnown = exactPrimarySurface(position, hit, point, n, pointError, nError);
            if (!surfaceKnown) doubt = true;
        }
#endif
        if (doubt && doubtCounts) uncertain = true;
        if (hit.sphere < 0 || (uncertain && untilUncertain)) break;

        const SPHERE_T s = sphereAt(uint(hit.sphere));
        if (!surfaceKnown) surfaceAt(ray, hit.t, hit.tError, s, point, n, pointError, nError);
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
    }
    flags = bounce == push.maxBounces ? RT_FLAG_BOUNCE_CAP : 0u;
    if (outOfBudget()) flags = RT_FLAG_LOOP_LIMIT;
    if (uncertain || ERROR_MARGIN * colourError * REAL(255) >= REAL(1)) flags |= RT_FLAG_UNCERTAIN;
    return colour;
}

#endif
