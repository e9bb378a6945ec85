// The reference semantics on the CPU: the twin of shaders/reference.glsl, function for function
// and name for name, for Real = float (`robust`) and Real = double (`double`, the reference).
// Built with -ffp-contract=off, so each operation rounds as the shader's `precise` ones do,
// the error bounds included: both backends flag the same pixels as uncertain. Defined and
// instantiated once, for float and double, in reference.cpp: one contraction mode each.
#pragma once

#include "layout.h"
#include "scene/prepare.h"
#include "cpu/traversal.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <cstdint>
#include <limits>

namespace rt::cpu {

template <class Real>
struct Reference {
    using Vec3 = glm::vec<3, Real>;
    using Sphere = typename GpuTypes<Real>::Sphere;
    using Material = typename GpuTypes<Real>::Material;
    using Light = typename GpuTypes<Real>::Light;
    using Buffers = SceneBuffersOf<Real>;

    static constexpr Real errorMargin = RT_ERROR_MARGIN;
    static constexpr Real roundoff = std::numeric_limits<Real>::epsilon() / 2;
    static constexpr Real realMax = std::numeric_limits<Real>::max();

    struct RayR {
        Vec3 origin;
        Vec3 dir;  // of unit length
        Real originError;  // bounds of the rounding error so far: of the origin (absolute) and
        Real dirError;     // of the direction
    };

    struct HitR {
        int sphere = -1;  // -1: nothing
        Real t = 0;
        Real tError = 0;
        bool inside = false;  // the ray left from inside this sphere: it meets only the far root
        Real low = 0;         // where the exact root may lie: at least low, at most reach
        Real reach = 0;
    };

    struct RootsR {
        Real tNear, tFar, tError;  // tError: of either root
        Real tErrorNear;   // of the near one: the line's displacement there, not at the far root
        Real axis;         // -b: how far along the ray the centre's foot lies
        Real spread;       // half the chord of the sphere grown by extentError: no exact root lies
        Real extentError;  // farther than spread from axis (nor, for the near one, beyond axis +
                           // extentError), however large tError is
        bool hit;      // the line meets the sphere (in this precision)
        bool grazing;  // so close to the silhouette that hit or miss could go either way
    };

    static Real dotR(Vec3 a, Vec3 b);
    static Vec3 normalizeR(Vec3 v);
    static Real sizeR(Vec3 v);
    // The twin's own: a line the kernel's sphereRoots would certainly call a miss, asked
    // without the square root (reference.cpp says why it is safe).
    static bool certainMiss(const RayR& ray, const Sphere& s);
    // r + 4 m, m that test's bound of the grazing margin: a line farther than this from the
    // centre is a certain miss (fSize: sizeR of the centre's offset from the origin).
    static Real missReach(Real originError, Real originSize, Real fSize, Real dirError,
                          Real radius);
    // sceneExtent: the scene's (scene.sceneExtent); the shader reads it from its push constants.
    static bool sphereRoots(const RayR& ray, const Sphere& s, RootsR& roots,
                            Real sceneExtent = realMax);
    static void surfaceAt(const RayR& ray, Real t, Real tError, const Sphere& s, Vec3& point,
                          Vec3& n, Real& pointError, Real& nError);
    static void considerHit(const Buffers& scene, const RayR& ray, int i, const Sphere& s,
                            int leaving, bool leavingInside, HitR& hit, std::uint32_t& hitOrder,
                            Real& nearestOther, bool& doubt);
    static BoxGrowth rayGrowth(const Buffers& scene, const RayR& ray, bool uncertain);
    static void closestHit(const Buffers& scene, const RayR& ray, bool primary, int leaving,
                           bool leavingInside, bool uncertain, bool doubtCounts,
                           bool untilUncertain, HitR& hit, bool& doubt);
    static bool considerBlocker(const Buffers& scene, const RayR& shadowRay, const Sphere& s,
                                Real lightDistance, Real distanceError, bool& blocked,
                                bool& doubt);
    static bool occluded(const Buffers& scene, const RayR& shadowRay, Real lightDistance,
                         Real distanceError, int leaving, std::uint32_t light,
                         glm::vec3 fromLight, bool uncertain, bool& doubt);
    static Real maxChannel(Vec3 c);
    static Vec3 directLight(const Buffers& scene, Vec3 point, Real pointError, Vec3 n,
                            Real nError, int sphere, const Material& m, Real coef,
                            Real& colourError, bool& uncertain);
    static bool settled(Vec3 colour, Vec3 remaining);
    // The ray from the start plane at `position`: (x, y, 0) along +z, exact.
    static RayR primaryRay(glm::vec2 position);
    // The twin's own: whether that ray is a certainMiss of every sphere its first query could
    // test (of a scene without a tree, every one; with primary cells, its cell's). Asked only
    // where that is a few spheres; false otherwise.
    static bool primaryMissesAll(const Buffers& scene, glm::vec2 position);
    // certainMiss of that ray, its terms worked out for it (originSize: |x| + |y|).
    static bool primaryCertainMiss(Vec3 origin, Real originSize, const Sphere& s);
    // Flattened: every call below inlines into the bounce loop, as traceSeed's do.
    // untilUncertain: the shader's RT_TRACE_UNTIL_UNCERTAIN.
    [[gnu::flatten]] static Vec3 traceReference(const Buffers& scene, glm::vec2 position,
                                                bool untilUncertain, unsigned& flags);
};

extern template struct Reference<float>;
extern template struct Reference<double>;

}  // namespace rt::cpu
