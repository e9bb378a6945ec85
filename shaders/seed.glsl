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

// Naive discriminant; keeps a root only beyond 0.1 and nearer than t, which it then lowers.
bool hitSphere(Ray r, GpuSphere s, inout float t) {
    precise vec3 dist = s.center - r.start;
    precise float B = dotSeed(r.dir, dist);
    precise float D = B * B - dotSeed(dist, dist) + s.radius * s.radius;
    if (D < 0.0) return false;
    precise float t0 = B - sqrt(D);
    precise float t1 = B + sqrt(D);
    bool hit = false;
    if (t0 > 0.1 && t0 < t) {
        t = t0;
        hit = true;
    }
    if (t1 > 0.1 && t1 < t) {
        t = t1;
        hit = true;
    }
    return hit;
}

// The last sphere that lowers t is the closest; -1 when none is hit before t.
int closestSphere(Ray r, inout float t) {
    int closest = -1;
    for (uint i = 0u; i < push.sphereCount; ++i)
        if (hitSphere(r, spheres[i], t)) closest = int(i);
    return closest;
}

bool inShadow(Ray lightRay, float t) {
    for (uint i = 0u; i < push.sphereCount; ++i)
        if (hitSphere(lightRay, spheres[i], t)) return true;
    return false;
}

// Lambert light from every unshadowed light, then the next mirror bounce, at most 10 times.
vec3 traceSeed(vec2 pixel) {
    precise vec3 colour = vec3(0.0);
    precise float coef = 1.0;
    int level = 0;
    Ray viewRay = Ray(vec3(pixel, -1000.0), vec3(0.0, 0.0, 1.0));
    do {
        precise float t = 2000.0;
        const int currentSphere = closestSphere(viewRay, t);
        if (currentSphere == -1) break;

        precise vec3 newStart = viewRay.start + t * viewRay.dir;
        precise vec3 n = newStart - spheres[currentSphere].center;
        precise float temp = dotSeed(n, n);
        if (temp == 0.0) break;
        temp = 1.0 / sqrt(temp);
        n = temp * n;

        const GpuMaterial currentMat = materials[spheres[currentSphere].materialId];
        for (uint j = 0u; j < push.lightCount; ++j) {
            const GpuLight current = lights[j];
            precise vec3 dist = current.position - newStart;
            if (dotSeed(n, dist) <= 0.0) continue;
            precise float tLight = sqrt(dotSeed(dist, dist));
            if (tLight <= 0.0) continue;
            Ray lightRay = Ray(newStart, (1.0 / tLight) * dist);
            if (!inShadow(lightRay, tLight)) {
                precise float lambert = dotSeed(lightRay.dir, n) * coef;
                colour += lambert * current.intensity * currentMat.diffuse;
            }
        }

        coef *= currentMat.reflection;
        precise float reflet = 2.0 * dotSeed(viewRay.dir, n);
        viewRay.start = newStart;
        viewRay.dir = viewRay.dir - reflet * n;
        level++;
    } while (coef > 0.0 && level < 10);
    return colour;
}

#endif
