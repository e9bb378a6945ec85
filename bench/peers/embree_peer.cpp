#include "peers/embree_peer.h"

#include "cpu/trace.h"
#include "base/errors.h"
#include "scene/prepare.h"

#include <embree3/rtcore.h>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <thread>
#include <vector>

namespace rt::peers {

struct EmbreePeer::State {
    RTCDevice device = nullptr;
    RTCScene scene = nullptr;
    SceneBuffers buffers;  // the reference's float data, in its rebased frame
    float epsilon = 0;     // how far a ray starts from the surface it leaves
};

namespace {

struct Hit {
    bool found = false;
    float t = 0;
    unsigned sphere = 0;
};

Hit intersect(RTCScene scene, glm::vec3 origin, glm::vec3 dir, float tNear) {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRayHit rayHit{};
    rayHit.ray.org_x = origin.x, rayHit.ray.org_y = origin.y, rayHit.ray.org_z = origin.z;
    rayHit.ray.dir_x = dir.x, rayHit.ray.dir_y = dir.y, rayHit.ray.dir_z = dir.z;
    rayHit.ray.tnear = tNear;
    rayHit.ray.tfar = std::numeric_limits<float>::infinity();
    rayHit.ray.mask = ~0u;
    rayHit.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(scene, &context, &rayHit);
    if (rayHit.hit.geomID == RTC_INVALID_GEOMETRY_ID) return {};
    return {true, rayHit.ray.tfar, rayHit.hit.primID};
}

bool occluded(RTCScene scene, glm::vec3 origin, glm::vec3 dir, float tNear, float tFar) {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRay ray{};
    ray.org_x = origin.x, ray.org_y = origin.y, ray.org_z = origin.z;
    ray.dir_x = dir.x, ray.dir_y = dir.y, ray.dir_z = dir.z;
    ray.tnear = tNear;
    ray.tfar = tFar;
    ray.mask = ~0u;
    rtcOccluded1(scene, &context, &ray);
    return ray.tfar < 0;  // Embree marks a blocked ray with tfar = -inf
}

// The reference's loop: Lambert from every unshadowed light, mirror bounces until what is
// left cannot change a byte, in Embree's float.
glm::vec3 trace(const EmbreePeer::State& s, glm::vec2 pixel) {
    glm::vec3 colour(0.0f), origin(pixel, 0.0f), dir(0, 0, 1);
    float coef = 1, tNear = 0;
    for (unsigned bounce = 0; bounce < s.buffers.maxBounces; ++bounce) {
        const Hit hit = intersect(s.scene, origin, dir, tNear);
        if (!hit.found) break;
        const gpu::GpuSphere& sphere = s.buffers.spheres[hit.sphere];
        const glm::vec3 point = origin + hit.t * dir;
        const glm::vec3 n = glm::normalize(point - sphere.center);
        const gpu::GpuMaterial& m = s.buffers.materials[sphere.materialId];
        for (const gpu::GpuLight& light : s.buffers.lights) {
            const glm::vec3 toLight = light.position - point;
            if (glm::dot(n, toLight) <= 0) continue;
            const float distance = glm::length(toLight);
            const glm::vec3 lightDir = toLight / distance;
            if (!occluded(s.scene, point, lightDir, s.epsilon, distance))
                colour += glm::dot(lightDir, n) * coef * light.intensity * m.diffuse;
        }
        coef *= m.reflection;
        if (coef <= 0) break;
        const glm::vec3 remaining = coef * s.buffers.remainingBound;
        if (cpu::toRgb8(colour) == cpu::toRgb8(colour + remaining)) break;
        dir = glm::normalize(dir - 2 * glm::dot(dir, n) * n);
        origin = point;
        tNear = s.epsilon;
    }
    return colour;
}

}  // namespace

EmbreePeer::EmbreePeer(const Scene& scene) : state_(std::make_unique<State>()) {
    State& s = *state_;
    s.buffers = prepareReference<float>(scene);
    s.device = rtcNewDevice(nullptr);
    if (!s.device) throw RuntimeError("Embree: rtcNewDevice failed");
    s.scene = rtcNewScene(s.device);
    RTCGeometry geometry = rtcNewGeometry(s.device, RTC_GEOMETRY_TYPE_SPHERE_POINT);
    auto* points = static_cast<float*>(rtcSetNewGeometryBuffer(
        geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4, 4 * sizeof(float),
        std::max<std::size_t>(1, s.buffers.spheres.size())));
    float extent = 1;
    for (std::size_t i = 0; i < s.buffers.spheres.size(); ++i) {
        const gpu::GpuSphere& sphere = s.buffers.spheres[i];
        points[4 * i + 0] = sphere.center.x;
        points[4 * i + 1] = sphere.center.y;
        points[4 * i + 2] = sphere.center.z;
        points[4 * i + 3] = sphere.radius;
        extent = std::max({extent, std::abs(sphere.center.x), std::abs(sphere.center.y),
                           std::abs(sphere.center.z), sphere.radius});
    }
    if (s.buffers.spheres.empty()) points[0] = points[1] = points[2] = points[3] = 0;
    rtcCommitGeometry(geometry);
    if (!s.buffers.spheres.empty()) rtcAttachGeometry(s.scene, geometry);
    rtcReleaseGeometry(geometry);
    rtcCommitScene(s.scene);
    // The usual choice: a few float steps of the scene's size.
    s.epsilon = 16 * std::numeric_limits<float>::epsilon() * extent;
}

EmbreePeer::~EmbreePeer() {
    if (state_->scene) rtcReleaseScene(state_->scene);
    if (state_->device) rtcReleaseDevice(state_->device);
}

Image EmbreePeer::render(unsigned threads) const {
    const State& s = *state_;
    Image image(s.buffers.width, s.buffers.height);
    std::atomic<int> nextRow{0};
    const auto worker = [&] {
        for (int y = nextRow++; y < image.height; y = nextRow++)
            for (int x = 0; x < image.width; ++x)
                image.at(x, y) = cpu::toRgb8(trace(s, glm::vec2(float(x), float(y))));
    };
    std::vector<std::jthread> pool;
    for (unsigned i = 1; i < std::max(1u, threads); ++i) pool.emplace_back(worker);
    worker();
    return image;
}

}  // namespace rt::peers
