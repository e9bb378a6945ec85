// The tutorial's method as its text gives it, operation by operation. Every value is
// `precise` so no compiler fuses a multiply and an add: the CPU twin (host/cpu/seed.cpp),
// built with -ffp-contract=off, then computes the very same floats.
#ifndef RT_SEED_GLSL
#define RT_SEED_GLSL

struct Ray {
    vec3 start;
    vec3 dir;
};

// The tutorial's vector product, summed left to right.
float dotSeed(vec3 a, vec3 b) {
    precise float d = a.x * b.x + a.y * b.y + a.z * b.z;
    return d;
}

// The root the tutorial's hitSphere keeps, naive discriminant and all: t0 if it lies beyond
// RT_SEED_EPSILON, else t1 if that does, else RT_FLOAT_MAX; its `t0 < t` test is the caller's.
// (An out parameter, not a return value: glslang 12 crashes tracing `precise` back through a
// returned root.)
void seedRoot(Ray r, GpuSphere s, out float root) {
    precise vec3 dist = s.center - r.start;
    precise float B = dotSeed(r.dir, dist);
    precise float D = B * B - dotSeed(dist, dist) + s.radius * s.radius;
    root = RT_FLOAT_MAX;
    if (D < 0.0) return;
    precise float t0 = B - sqrt(D);
    precise float t1 = B + sqrt(D);
    if (t0 > RT_SEED_EPSILON) root = t0;
    else if (t1 > RT_SEED_EPSILON) root = t1;
}

// The tutorial's hitSphere: the root, if nearer than t, which it then lowers.
bool hitSphere(Ray r, GpuSphere s, inout float t) {
    float root;
    seedRoot(r, s, root);
    if (!(root < t)) return false;
    t = root;
    return true;
}

// The sphere that lowers t the most; -1 when none is hit before t. (Out parameters: glslang 12
// crashes tracing `precise` back through a return value here.) As the tutorial's loop in
// file order, an equal hit goes to the sphere first in the file. A primary ray walks its cell's
// list where the scene has them.
void closestSphere(Ray r, bool primary, inout float t, out int closest) {
    closest = -1;
    // Without a tree, the tutorial's own loop: every sphere in file order (so an equal hit keeps
    // the first), a constant trip count that lavapipe unrolls.
    if (NODE_COUNT == 0u) {
        for (uint k = 0u; spend() && k < SPHERE_COUNT; ++k) {
            float root;
            seedRoot(r, sphereAt(k), root);
            if (root < t) {
                t = root;
                closest = int(k);
            }
        }
        return;
    }
#ifndef RT_WITHOUT_TREE
    uint closestOrder = 0u;
    const vec3 inverseDir = walkInverse(r.dir);
    const bool cells = primary && CELL_COLUMNS != 0u;
    uint node = 0u, end = 0u, first, count;
    if (cells) cellList(r.start, node, end);
    while (spend() && nextSpheres(cells, node, end, r.start, inverseDir, RT_SEED_EPSILON, t,
                                  noGrowth(), first, count)) {
        for (uint k = first; spend() && k < first + count; ++k) {
            const GpuSphere s = sphereAt(k);
            float root;
            seedRoot(r, s, root);
            if (root <= t && (root < t || (closest >= 0 && s.order < closestOrder))) {
                t = root;
                closest = int(k);
                closestOrder = s.order;
            }
        }
    }
#endif
}

// Where the scene has shadow rays' lists, the ray walks its light's (light j's, seen from it
// along fromLight) as far as the boxes lie within t of the light.
bool inShadow(Ray lightRay, float t, uint light, vec3 fromLight) {
    if (NODE_COUNT == 0u) {  // as closestSphere's loop without a tree
        for (uint k = 0u; spend() && k < SPHERE_COUNT; ++k)
            if (hitSphere(lightRay, sphereAt(k), t)) return true;
        return false;
    }
#ifndef RT_WITHOUT_TREE
    const vec3 inverseDir = walkInverse(lightRay.dir);
    uint node = 0u, end = 0u, first, count;
    const bool lists = lightList(light, fromLight, 0.0, node, end);
    const float reach = lightReach(t, 0.0);
    while (spend() && nextBlockers(lists, node, end, reach, lightRay.start, inverseDir,
                                   RT_SEED_EPSILON, t, noGrowth(), first, count))
        for (uint k = first; spend() && k < first + count; ++k)
            if (hitSphere(lightRay, sphereAt(k), t)) return true;
#endif
    return false;
}

// Lambert light from every unshadowed light, then the next mirror bounce, at most 10 times.
vec3 traceSeed(vec2 pixel) {
    precise vec3 colour = vec3(0.0);
    precise float coef = 1.0;
    int level = 0;
    Ray viewRay = Ray(vec3(pixel, RT_SEED_START_Z), vec3(0.0, 0.0, 1.0));
    do {
        precise float t = RT_SEED_FAR;
        int currentSphere;
        closestSphere(viewRay, level == 0, t, currentSphere);
        if (currentSphere == -1) break;

        precise vec3 newStart = viewRay.start + t * viewRay.dir;
        const GpuSphere hit = sphereAt(uint(currentSphere));
        precise vec3 n = newStart - hit.center;
        precise float temp = dotSeed(n, n);
        if (temp == 0.0) break;
        temp = 1.0 / sqrt(temp);
        n = temp * n;

        const GpuMaterial currentMat = materialAt(hit.materialId);
        for (uint j = 0u; spend() && j < LIGHT_COUNT; ++j) {
            const GpuLight current = lightAt(j);
            precise vec3 dist = current.position - newStart;
            if (dotSeed(n, dist) <= 0.0) continue;
            precise float tLight = sqrt(dotSeed(dist, dist));
            if (tLight <= 0.0) continue;
            Ray lightRay = Ray(newStart, (1.0 / tLight) * dist);
            if (!inShadow(lightRay, tLight, j, -dist)) {
                precise float lambert = dotSeed(lightRay.dir, n) * coef;
                colour += lambert * current.intensity * currentMat.diffuse;
            }
        }

        coef *= currentMat.reflection;
        precise float reflet = 2.0 * dotSeed(viewRay.dir, n);
        viewRay.start = newStart;
        viewRay.dir = viewRay.dir - reflet * n;
        level++;
    } while (spend() && coef > 0.0 && level < RT_SEED_LEVELS);
    return colour;
}

#endif
