#include "cpu/seed.h"

#include "cpu/ray_count.h"
#include "cpu/traversal.h"

#include <cmath>

namespace rt::cpu {

float dotSeed(glm::vec3 a, glm::vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

void seedRoot(const Ray& r, const gpu::GpuSphere& s, float& root) {
    const glm::vec3 dist = s.center - r.start;
    const float B = dotSeed(r.dir, dist);
    const float D = B * B - dotSeed(dist, dist) + s.radius * s.radius;
    root = RT_FLOAT_MAX;
    if (D < 0.0f) return;
    const float t0 = B - std::sqrt(D);
    const float t1 = B + std::sqrt(D);
    if (t0 > RT_SEED_EPSILON)
        root = t0;
    else if (t1 > RT_SEED_EPSILON)
        root = t1;
}

bool hitSphere(const Ray& r, const gpu::GpuSphere& s, float& t) {
    float root;
    seedRoot(r, s, root);
    if (!(root < t)) return false;
    t = root;
    return true;
}

void closestSphere(const SceneBuffers& scene, const Ray& r, bool primary, float& t, int& closest) {
    countRay();
    closest = -1;
    // Without a tree, the tutorial's own loop: every sphere in file order (so an equal hit keeps
    // the first), as the kernel's constant trip count.
    if (scene.nodes.empty()) {
        for (std::uint32_t k = 0; k < scene.spheres.size(); ++k) {
            float root;
            seedRoot(r, scene.spheres[k], root);
            if (root < t) {
                t = root;
                closest = int(k);
            }
        }
        return;
    }
    std::uint32_t closestOrder = 0;
    const glm::vec3 inverseDir = walkInverse(scene.nodeBoxes, r.dir);
    const bool cells = primary && scene.cellColumns != 0;
    std::uint32_t node = 0, end = 0, first, count;
    if (cells) cellList(scene, r.start, node, end);
    while (nextSpheres(scene, cells, node, end, r.start, inverseDir, RT_SEED_EPSILON, t, noGrowth(),
                       first, count)) {
        for (std::uint32_t k = first; k < first + count; ++k) {
            const gpu::GpuSphere& s = scene.spheres[k];
            float root;
            seedRoot(r, s, root);
            if (root <= t && (root < t || (closest >= 0 && s.order < closestOrder))) {
                t = root;
                closest = int(k);
                closestOrder = s.order;
            }
        }
    }
}

bool inShadow(const SceneBuffers& scene, const Ray& lightRay, float t, std::uint32_t light,
              glm::vec3 fromLight) {
    countRay();
    if (scene.nodes.empty()) {  // as closestSphere's loop without a tree
        for (const gpu::GpuSphere& s : scene.spheres)
            if (hitSphere(lightRay, s, t)) return true;
        return false;
    }
    const glm::vec3 inverseDir = walkInverse(scene.nodeBoxes, lightRay.dir);
    std::uint32_t node = 0, end = 0, first, count;
    const bool lists = lightList(scene, light, fromLight, 0.0f, node, end);
    const float reach = gpu::lightReach(t, 0.0f);
    while (nextBlockers(scene, lists, node, end, reach, lightRay.start, inverseDir, RT_SEED_EPSILON,
                        t, noGrowth(), first, count))
        for (std::uint32_t k = first; k < first + count; ++k)
            if (hitSphere(lightRay, scene.spheres[k], t)) return true;
    return false;
}

[[gnu::flatten]] glm::vec3 traceSeed(const SceneBuffers& scene, glm::vec2 pixel) {
    glm::vec3 colour(0.0f);
    float coef = 1.0f;
    int level = 0;
    Ray viewRay{glm::vec3(pixel, RT_SEED_START_Z), glm::vec3(0.0f, 0.0f, 1.0f)};
    do {
        float t = RT_SEED_FAR;
        int currentSphere;
        closestSphere(scene, viewRay, level == 0, t, currentSphere);
        if (currentSphere == -1) break;

        const glm::vec3 newStart = viewRay.start + t * viewRay.dir;
        const gpu::GpuSphere& hit = scene.spheres[std::size_t(currentSphere)];
        glm::vec3 n = newStart - hit.center;
        float temp = dotSeed(n, n);
        if (temp == 0.0f) break;
        temp = 1.0f / std::sqrt(temp);
        n = temp * n;

        const gpu::GpuMaterial& currentMat = scene.materials[hit.materialId];
        for (std::uint32_t j = 0; j < scene.lights.size(); ++j) {
            const gpu::GpuLight& current = scene.lights[j];
            const glm::vec3 dist = current.position - newStart;
            if (dotSeed(n, dist) <= 0.0f) continue;
            const float tLight = std::sqrt(dotSeed(dist, dist));
            if (tLight <= 0.0f) continue;
            const Ray lightRay{newStart, (1.0f / tLight) * dist};
            if (!inShadow(scene, lightRay, tLight, j, -dist)) {
                const float lambert = dotSeed(lightRay.dir, n) * coef;
                colour += lambert * current.intensity * currentMat.diffuse;
            }
        }

        coef *= currentMat.reflection;
        const float reflet = 2.0f * dotSeed(viewRay.dir, n);
        viewRay.start = newStart;
        viewRay.dir = viewRay.dir - reflet * n;
        level++;
    } while (coef > 0.0f && level < RT_SEED_LEVELS);
    return colour;
}

}  // namespace rt::cpu
