// The reference semantics' rays, where they meet a sphere, and its surface there
// (reference.glsl), in the precision real.glsl's names give. No include guard: reference.glsl
// includes it in the kernel's own precision, and robust's kernels again in double, as RayR64 and
// RootsR64, for their primary rays (primary_hit.glsl; GLSL tells the functions apart by their
// parameters' types).
// The CPU twin is host/cpu/reference.cpp.

struct RayR {
    VEC3 origin;
    VEC3 dir;  // of unit length
    REAL originError;  // bounds of the rounding error so far: of the origin (absolute) and
    REAL dirError;     // of the direction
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
    // A certain miss: nothing more to bound. (The CPU twin asks a cheaper bound of it before the
    // square root; here lavapipe 22.3 would run both sides of that branch.)
    if (!roots.hit && !roots.grazing) return false;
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

// Where the ray meets sphere s at t (the root's bound tError): the point and the outward normal,
// with their bounds: the point is off by the root's error along the ray and its own rounding, the
// normal by that over the radius.
void surfaceAt(RayR ray, REAL t, REAL tError, SPHERE_T s, out VEC3 point, out VEC3 n,
               out REAL pointError, out REAL nError) {
    const REAL u = REAL_ROUNDOFF;
    precise VEC3 p = ray.origin + t * ray.dir;
    precise VEC3 normal = normalizeR(p - s.center);
    precise REAL pError = tError + u * sizeR(p);
    precise REAL normalError = (pError + u * (sizeR(p) + sizeR(s.center))) / s.radius + REAL(2) * u;
    point = p;
    n = normal;
    pointError = pError;
    nError = normalError;
}
