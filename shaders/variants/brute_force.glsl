// The inner loop every variant shares: the tutorial's sphere test over all spheres for a primary
// ray, then a shadow ray towards a fixed direction. Only how `sphereAt(i)` reads the data, and
// whether the count is a specialisation constant, differ (bench/kernel_variants.cpp).
#include "layout.h"  // the tutorial's constants: RT_SEED_...
layout(local_size_x = 8, local_size_y = 8) in;
layout(std430, binding = 1) writeonly buffer Pixels { uint pixels[]; };
layout(push_constant) uniform Push { uint width, height, count; } push;
#ifdef SPEC_COUNT
layout(constant_id = 0) const uint sphereCount = 1u;
#define COUNT sphereCount
#else
#define COUNT push.count
#endif

struct Ray { vec3 start; vec3 dir; };

float dotSeed(vec3 a, vec3 b) { precise float d = a.x * b.x + a.y * b.y + a.z * b.z; return d; }

bool hitSphere(Ray r, vec4 s, inout float t) {
    precise vec3 dist = s.xyz - r.start;
    precise float B = dotSeed(r.dir, dist);
    precise float D = B * B - dotSeed(dist, dist) + s.w * s.w;
    if (D < 0.0) return false;
    precise float t0 = B - sqrt(D);
    precise float t1 = B + sqrt(D);
    bool hit = false;
    if (t0 > RT_SEED_EPSILON && t0 < t) { t = t0; hit = true; }
    if (t1 > RT_SEED_EPSILON && t1 < t) { t = t1; hit = true; }
    return hit;
}

void main() {
    const uvec2 p = gl_GlobalInvocationID.xy;
    if (p.x >= push.width || p.y >= push.height) return;
    const Ray ray = Ray(vec3(vec2(p), RT_SEED_START_Z), vec3(0, 0, 1));
    float t = RT_SEED_FAR;
    int closest = -1;
    for (uint i = 0u; i < COUNT; ++i)
        if (hitSphere(ray, sphereAt(i), t)) closest = int(i);
    uint shade = 0u;
    if (closest >= 0) {
        const Ray shadow = Ray(ray.start + t * ray.dir, normalize(vec3(-1, 1, -1)));
        float far = 1e30;
        bool inShadow = false;
        for (uint i = 0u; i < COUNT; ++i)
            if (uint(closest) != i && hitSphere(shadow, sphereAt(i), far)) {
                inShadow = true;
                break;
            }
        shade = inShadow ? 100u : 255u;
    }
    pixels[p.y * push.width + p.x] = shade | (uint(closest + 1) << 8);
}
