// The reference semantics' rays and hits (reference.glsl): the ray with its error bounds, where
// it meets a sphere, and the nearest sphere it meets, in the precision that real.glsl's names
// give. No include guard: reference.glsl includes it in the kernel's own precision, and a robust
// kernel again in double, under names of its own, for its primary rays (primary_hit.glsl; GLSL
// tells the two apart by their parameters' types). The CPU twin is host/cpu/reference.cpp.

struct RayR {
    VEC3 origin;
    VEC3 dir;  // of unit length
    REAL originError;  // bounds of the rounding error so far: of the origin (absolute) and
    REAL dirError;     // of the direction
};

struct HitR {
    int sphere;  // -1: nothing
    REAL t;
    REAL tError;
    bool inside;  // the ray left from inside this sphere: it meets only the far root
    REAL low;     // where the exact root may lie: at least low, at most reach
    REAL reach;
};

struct RootsR {
    REAL tNear;
    REAL tFar;
    REAL tError;       // of either root
    REAL tErrorNear;   // of the near one: the line's displacement there, not at the far root
    REAL axis;         // -b: how far along the ray the centre's foot lies
    REAL spread;       // half the chord of the sphere grown by extentError: no exact root lies
    REAL extentError;  // farther than spread from axis (nor, for the near one, beyond axis +
                       // extentError), however large tError is
    bool hit;      // the line meets the sphere (in this precision)
    bool grazing;  // so close to the silhouette that hit or miss could go either way
};

REAL dotR(VEC3 a, VEC3 b) {
    precise REAL d = a.x * b.x + a.y * b.y + a.z * b.z;
    return d;
}

VEC3 normalizeR(VEC3 v) {
    precise VEC3 n = (REAL(1) / sqrt(dotR(v, v))) * v;
    return n;
}

// |x| + |y| + |z| >= |v|: a cheap bound of a length, for error bounds.
REAL sizeR(VEC3 v) {
    precise REAL size = abs(v.x) + abs(v.y) + abs(v.z);
    return size;
}

// Where the ray's line meets the sphere, as distances along the ray. The centre's offset from
// the line, l = f - (f.d) d, gives r^2 - |l|^2 as (r - |l|)(r + |l|) with no cancellation
// (Ray Tracing Gems, ch. 7); the root nearer zero comes from the other by Vieta's c / q.
// False for a certain miss; for a grazing miss both roots are the point nearest the centre.
// Error bounds, to first order: the line is displaced by the origin's error plus, at distance
// s along it, s times the direction's; where it meets the surface at incidence angle theta,
// the hit slides by that displacement / cos(theta), with cos(theta) = halfChord / r.
bool sphereRoots(RayR ray, SPHERE_T s, out RootsR roots) {
    const REAL u = REAL_ROUNDOFF;
    precise VEC3 f = ray.origin - s.center;
    precise REAL b = dotR(f, ray.dir);
    precise VEC3 l = f - b * ray.dir;
    precise REAL offAxis = sqrt(dotR(l, l));
    precise REAL fSize = sizeR(f);
    precise REAL fError = ray.originError + u * (sizeR(ray.origin) + sizeR(s.center));
    precise REAL offError = fError + abs(b) * ray.dirError + REAL(2) * u * (fSize + offAxis);
    roots.hit = offAxis <= s.radius;
    roots.grazing = abs(offAxis - s.radius) <= ERROR_MARGIN * (offError + u * s.radius);
    if (!roots.hit && !roots.grazing) return false;  // a certain miss: nothing more to bound
    // The exact line, at any t the sphere spans (|t| <= |f| + r, and within the scene), is
    // within this of the float line; b and offAxis round by less than the last term.
    roots.extentError = ERROR_MARGIN * (fError + min(fSize + s.radius, REAL(push.sceneExtent)) *
                                        ray.dirError + REAL(4) * u * (fSize + s.radius));
    precise REAL grown = s.radius + roots.extentError;
    roots.axis = -b;
    roots.spread = sqrt(max((grown - offAxis) * (grown + offAxis), REAL(0)));
    if (!roots.hit) {
        roots.tNear = -b;
        roots.tFar = -b;
        roots.tError = offError;
        roots.tErrorNear = offError;
        return roots.grazing;
    }
    precise REAL halfChord = sqrt((s.radius - offAxis) * (s.radius + offAxis));
    precise REAL distance = sqrt(dotR(f, f));
    precise REAL c = (distance - s.radius) * (distance + s.radius);
    if (b < REAL(0)) {
        roots.tFar = halfChord - b;
        roots.tNear = c / roots.tFar;
    } else {
        roots.tNear = -b - halfChord;
        roots.tFar = c / roots.tNear;
    }
    precise REAL reach = max(abs(roots.tNear), abs(roots.tFar));
    precise REAL displacement = fError + reach * ray.dirError + REAL(2) * u * (fSize + reach);
    precise REAL slope = s.radius / max(halfChord, u * s.radius);
    roots.tError = displacement * slope;
    precise REAL nearReach = abs(roots.tNear);
    roots.tErrorNear =
        (fError + nearReach * ray.dirError + REAL(2) * u * (fSize + nearReach)) * slope;
    return true;
}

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
    REAL leastReach = REAL_MAX;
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
    if (nearestOther < (hit.sphere < 0 ? REAL_MAX : hit.reach)) doubt = true;
}
