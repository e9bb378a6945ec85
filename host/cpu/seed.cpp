#include "cpu/seed.h"

#include <cmath>

namespace rt::cpu {

float dotSeed(glm::vec3 a, glm::vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

bool hitSphere(const Ray& r, const gpu::GpuSphere& s, float& t) {
    const glm::vec3 dist = s.center - r.start;
    const float B = dotSeed(r.dir, dist);
    const float D = B * B - dotSeed(dist, dist) + s.radius * s.radius;
    if (D < 0.0f) return false;
    const float t0 = B - std::sqrt(D);
    const float t1 = B + std::sqrt(D);
    bool hit = false;
    if (t0 > 0.1f && t0 < t) {
        t = t0;
        hit = true;
    }
    if (t1 > 0.1f && t1 < t) {
        t = t1;
        hit = true;
    }
    return hit;
}

int closestSphere(const SceneBuffers& scene, const Ray& r, float& t) {
    int closest = -1;
    for (std::size_t i = 0; i < scene.spheres.size(); ++i)
        if (hitSphere(r, scene.spheres[i], t)) closest = int(i);
    return closest;
}

bool inShadow(const SceneBuffers& scene, const Ray& lightRay, float t) {
    for (const gpu::GpuSphere& s : scene.spheres)
        if (hitSphere(lightRay, s, t)) return true;
    return false;
}

glm::vec3 traceSeed(const SceneBuffers& scene, glm::vec2 pixel) {
    glm::vec3 colour(0.0f);
    float coef = 1.0f;
    int level = 0;
    Ray viewRay{glm::vec3(pixel, -1000.0f), glm::vec3(0.0f, 0.0f, 1.0f)};
    do {
        float t = 2000.0f;
        const int currentSphere = closestSphere(scene, viewRay, t);
        if (currentSphere == -1) break;

        const glm::vec3 newStart = viewRay.start + t * viewRay.dir;
        glm::vec3 n = newStart - scene.spheres[std::size_t(currentSphere)].center;
        float temp = dotSeed(n, n);
        if (temp == 0.0f) break;
        temp = 1.0f / std::sqrt(temp);
        n = temp * n;

        const gpu::GpuMaterial& currentMat =
            scene.materials[scene.spheres[std::size_t(currentSphere)].materialId];
        for (const gpu::GpuLight& current : scene.lights) {
            const glm::vec3 dist = current.position - newStart;
            if (dotSeed(n, dist) <= 0.0f) continue;
            const float tLight = std::sqrt(dotSeed(dist, dist));
            if (tLight <= 0.0f) continue;
            const Ray lightRay{newStart, (1.0f / tLight) * dist};
            if (!inShadow(scene, lightRay, tLight)) {
                const float lambert = dotSeed(lightRay.dir, n) * coef;
                colour += lambert * current.intensity * currentMat.diffuse;
            }
        }

        coef *= currentMat.reflection;
        const float reflet = 2.0f * dotSeed(viewRay.dir, n);
        viewRay.start = newStart;
        viewRay.dir = viewRay.dir - reflet * n;
        level++;
    } while (coef > 0.0f && level < 10);
    return colour;
}

}  // namespace rt::cpu
