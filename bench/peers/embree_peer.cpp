#include "peers/embree_peer.h"

#include "cpu/trace.h"
#include "base/errors.h"
#include "base/timer.h"

#include <embree3/rtcore.h>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>
#include <pmmintrin.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#include <xmmintrin.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace rt::peers {

struct EmbreePeer::State {
    State(const EmbreeOptions& o, std::string machineIsa)
        : options(o), isa(std::move(machineIsa)),
          limit(tbb::global_control::max_allowed_parallelism, options.threads), arena(int(options.threads)) {}
    EmbreeOptions options;
    std::string isa;
    // Embree builds with TBB and the tiles run in TBB: neither takes more than the threads.
    tbb::global_control limit;
    mutable tbb::task_arena arena;
    RTCDevice device = nullptr;
};

namespace {

// The tutorial's constants (bench/peers/tutorial_peer.cpp): where primary rays start, how far
// any ray looks, the nearest hit it accepts, its bounce cap.
constexpr float startZ = -1000.0f, farT = 2000.0f, nearT = 0.1f;
constexpr int maxLevels = 10;
constexpr int tileSize = 8;

// The widest ISA this CPU runs, spelled as rtcNewDevice's isa= takes it.
std::string machineIsa() {
    if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl") &&
        __builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("avx512dq"))
        return "avx512";
    if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma")) return "avx2";
    if (__builtin_cpu_supports("avx")) return "avx";
    if (__builtin_cpu_supports("sse4.2")) return "sse4.2";
    return "sse2";
}

// The tutorial's scene in its own floats.
struct FloatScene {
    int width = 0, height = 0;
    std::vector<glm::vec3> centres;
    std::vector<std::uint32_t> materialOf;
    std::vector<glm::vec3> diffuse;
    std::vector<float> reflection;
    std::vector<glm::vec3> lightPositions, lightColours;
};

FloatScene floatScene(const Scene& scene) {
    FloatScene f{.width = scene.width, .height = scene.height};
    for (const Sphere& s : scene.spheres) {
        f.centres.push_back(glm::vec3(s.center));
        f.materialOf.push_back(s.materialId);
    }
    for (const Material& m : scene.materials) {
        f.diffuse.push_back(glm::vec3(m.diffuse));
        f.reflection.push_back(float(m.reflection));
    }
    for (const Light& l : scene.lights) {
        f.lightPositions.push_back(glm::vec3(l.position));
        f.lightColours.push_back(glm::vec3(l.intensity));
    }
    return f;
}

struct SceneHandle {
    RTCScene scene;
    ~SceneHandle() { rtcReleaseScene(scene); }
};

void checkDevice(RTCDevice device, const char* what) {
    if (const RTCError error = rtcGetDeviceError(device); error != RTC_ERROR_NONE)
        throw RuntimeError(std::string("Embree: ") + what + " failed (RTCError " + std::to_string(int(error)) + ")");
}

// Up to K rays, in Embree's packet layout; a lane with valid[i] == 0 carries none.
template <int K>
struct Rays {
    alignas(64) RTCRayHitNt<K> rayHit;
    alignas(64) int valid[K];

    void set(int i, glm::vec3 origin, glm::vec3 dir, float tNear, float tFar) {
        RTCRayNt<K>& r = rayHit.ray;
        r.org_x[i] = origin.x, r.org_y[i] = origin.y, r.org_z[i] = origin.z;
        r.dir_x[i] = dir.x, r.dir_y[i] = dir.y, r.dir_z[i] = dir.z;
        r.tnear[i] = tNear, r.tfar[i] = tFar;
        r.mask[i] = ~0u;
        rayHit.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
        valid[i] = -1;
    }
    bool any() const { return std::any_of(valid, valid + K, [](int v) { return v != 0; }); }
    bool hit(int i) const { return rayHit.hit.geomID[i] != RTC_INVALID_GEOMETRY_ID; }
    bool blocked(int i) const { return rayHit.ray.tfar[i] < 0; }  // Embree's mark: tfar = -inf
};

template <int K>
void intersectPacket(const int* valid, RTCScene scene, RTCIntersectContext* context, RTCRayHitNt<K>* rays) {
    if constexpr (K == 4) rtcIntersect4(valid, scene, context, reinterpret_cast<RTCRayHit4*>(rays));
    if constexpr (K == 8) rtcIntersect8(valid, scene, context, reinterpret_cast<RTCRayHit8*>(rays));
    if constexpr (K == 16) rtcIntersect16(valid, scene, context, reinterpret_cast<RTCRayHit16*>(rays));
}

template <int K>
void occludedPacket(const int* valid, RTCScene scene, RTCIntersectContext* context, RTCRayNt<K>* rays) {
    if constexpr (K == 4) rtcOccluded4(valid, scene, context, reinterpret_cast<RTCRay4*>(rays));
    if constexpr (K == 8) rtcOccluded8(valid, scene, context, reinterpret_cast<RTCRay8*>(rays));
    if constexpr (K == 16) rtcOccluded16(valid, scene, context, reinterpret_cast<RTCRay16*>(rays));
}

RTCIntersectContext makeContext(bool coherent) {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    context.flags = coherent ? RTC_INTERSECT_CONTEXT_FLAG_COHERENT : RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT;
    return context;
}

// Closest hits (occlusion, when `occlusion`) of the valid lanes: as one packet, or ray by ray.
template <int K>
void query(RTCScene scene, Rays<K>& rays, bool packet, bool coherent, bool occlusion) {
    RTCIntersectContext context = makeContext(coherent);
    if (packet) {
        if (occlusion)
            occludedPacket<K>(rays.valid, scene, &context, &rays.rayHit.ray);
        else
            intersectPacket<K>(rays.valid, scene, &context, &rays.rayHit);
        return;
    }
    for (int i = 0; i < K; ++i) {
        if (!rays.valid[i]) continue;
        RTCRayHit one{};
        RTCRayNt<K>& r = rays.rayHit.ray;
        one.ray = {.org_x = r.org_x[i], .org_y = r.org_y[i], .org_z = r.org_z[i], .tnear = r.tnear[i],
                   .dir_x = r.dir_x[i], .dir_y = r.dir_y[i], .dir_z = r.dir_z[i], .time = 0,
                   .tfar = r.tfar[i], .mask = ~0u, .id = 0, .flags = 0};
        one.hit.geomID = RTC_INVALID_GEOMETRY_ID;
        if (occlusion) {
            rtcOccluded1(scene, &context, &one.ray);
        } else {
            rtcIntersect1(scene, &context, &one);
            rays.rayHit.hit.geomID[i] = one.hit.geomID;
            rays.rayHit.hit.primID[i] = one.hit.primID;
        }
        r.tfar[i] = one.ray.tfar;
    }
}

// The tutorial's pixel loop for K pixels at once: each level one query for the rays still
// going, then one shadow query per light for the lanes that light faces.
template <int K>
void tracePacket(const FloatScene& f, RTCScene scene, const EmbreeOptions& o, const int (&x)[K],
                 const int (&y)[K], glm::vec3 (&colour)[K]) {
    glm::vec3 origin[K], dir[K];
    float coef[K];
    bool alive[K];
    for (int i = 0; i < K; ++i) {
        origin[i] = {float(x[i]), float(y[i]), startZ};
        dir[i] = {0.0f, 0.0f, 1.0f};
        coef[i] = 1.0f;
        colour[i] = glm::vec3(0.0f);
        alive[i] = x[i] < f.width && y[i] < f.height;
    }
    for (int level = 0; level < maxLevels; ++level) {
        const bool packet = o.packets && (level == 0 || o.packetReflections);
        Rays<K> rays{};
        for (int i = 0; i < K; ++i)
            if (alive[i]) rays.set(i, origin[i], dir[i], nearT, farT);
        if (!rays.any()) return;
        query<K>(scene, rays, packet, level == 0, false);

        glm::vec3 point[K], normal[K];
        for (int i = 0; i < K; ++i) {
            if (!alive[i]) continue;
            if (!rays.hit(i)) {
                alive[i] = false;
                continue;
            }
            point[i] = origin[i] + rays.rayHit.ray.tfar[i] * dir[i];
            const glm::vec3 n = point[i] - f.centres[rays.rayHit.hit.primID[i]];
            const float length2 = glm::dot(n, n);
            if (length2 == 0.0f) {
                alive[i] = false;
                continue;
            }
            normal[i] = (1.0f / std::sqrt(length2)) * n;
        }
        for (std::size_t light = 0; light < f.lightPositions.size(); ++light) {
            Rays<K> shadows{};
            for (int i = 0; i < K; ++i) {
                if (!alive[i]) continue;
                const glm::vec3 toLight = f.lightPositions[light] - point[i];
                if (glm::dot(normal[i], toLight) <= 0.0f) continue;
                const float distance = std::sqrt(glm::dot(toLight, toLight));
                if (distance <= 0.0f) continue;
                shadows.set(i, point[i], (1.0f / distance) * toLight, nearT, distance);
            }
            if (!shadows.any()) continue;
            query<K>(scene, shadows, packet, level == 0, true);
            for (int i = 0; i < K; ++i) {
                if (!shadows.valid[i] || shadows.blocked(i)) continue;
                const RTCRayNt<K>& ray = shadows.rayHit.ray;  // an occlusion query sets only tfar
                const glm::vec3 lightDir(ray.dir_x[i], ray.dir_y[i], ray.dir_z[i]);
                const float lambert = glm::dot(lightDir, normal[i]) * coef[i];
                colour[i] += lambert * f.lightColours[light] * f.diffuse[f.materialOf[rays.rayHit.hit.primID[i]]];
            }
        }
        for (int i = 0; i < K; ++i) {
            if (!alive[i]) continue;
            coef[i] *= f.reflection[f.materialOf[rays.rayHit.hit.primID[i]]];
            const float reflet = 2.0f * glm::dot(dir[i], normal[i]);
            origin[i] = point[i];
            dir[i] = dir[i] - reflet * normal[i];
            alive[i] = coef[i] > 0.0f;
        }
    }
}

// The tutorial's (unsigned char)min(c * 255, 255); max(0) keeps it defined.
std::uint8_t toByte(float c) { return std::uint8_t(std::max(0.0f, std::min(c * 255.0f, 255.0f))); }

// One 8 x 8 tile in blocks of K pixels: 2 x 2, 4 x 2 or 4 x 4, square-ish for coherence.
template <int K>
void traceTile(const FloatScene& f, RTCScene scene, const EmbreeOptions& o, int tileX, int tileY, Image& image) {
    constexpr int blockWidth = K == 4 ? 2 : 4;
    constexpr int blockHeight = K / blockWidth;
    for (int by = 0; by < tileSize; by += blockHeight) {
        for (int bx = 0; bx < tileSize; bx += blockWidth) {
            int x[K], y[K];
            for (int i = 0; i < K; ++i) {
                x[i] = tileX + bx + i % blockWidth;
                y[i] = tileY + by + i / blockWidth;
            }
            glm::vec3 colour[K];
            tracePacket<K>(f, scene, o, x, y, colour);
            for (int i = 0; i < K; ++i)
                if (x[i] < f.width && y[i] < f.height)
                    image.at(x[i], y[i]) = {toByte(colour[i].r), toByte(colour[i].g), toByte(colour[i].b)};
        }
    }
}

// Denormals flushed to zero while a tile runs, on whichever thread runs it; the thread's own
// mode comes back after (the bench's other peers run on the calling thread).
class FlushDenormals {
public:
    FlushDenormals() : saved_(_mm_getcsr()) {
        _MM_SET_FLUSH_ZERO_MODE(_MM_FLUSH_ZERO_ON);
        _MM_SET_DENORMALS_ZERO_MODE(_MM_DENORMALS_ZERO_ON);
    }
    ~FlushDenormals() { _mm_setcsr(saved_); }
    FlushDenormals(const FlushDenormals&) = delete;
    FlushDenormals& operator=(const FlushDenormals&) = delete;

private:
    unsigned saved_;
};

}  // namespace

EmbreePeer::EmbreePeer(const EmbreeOptions& options)
    : state_(std::make_unique<State>(
          EmbreeOptions{.threads = std::max(1u, options.threads), .packets = options.packets,
                        .packetReflections = options.packetReflections, .packetWidth = options.packetWidth},
          machineIsa())) {
    State& s = *state_;
    const std::string config = "threads=" + std::to_string(s.options.threads) + ",isa=" + s.isa;
    s.device = rtcNewDevice(config.c_str());
    if (!s.device) throw RuntimeError("Embree: rtcNewDevice(\"" + config + "\") failed");
    const auto native = [&](RTCDeviceProperty p) { return rtcGetDeviceProperty(s.device, p) != 0; };
    // 8 where Embree runs 8 natively, AVX-512 included: measured on AVX-512, 16-wide packets
    // traced 1 to 9 % slower than 8-wide ones (docs/performance.md).
    int& width = s.options.packetWidth;
    if (width == 0) width = native(RTC_DEVICE_PROPERTY_NATIVE_RAY8_SUPPORTED) ? 8 : 4;
    if (width != 4 && width != 8 && width != 16)
        throw InputError("Embree: packets of " + std::to_string(width) + " rays (4, 8 or 16)");
    const RTCDeviceProperty nativeWidth = width == 16 ? RTC_DEVICE_PROPERTY_NATIVE_RAY16_SUPPORTED
                                          : width == 8 ? RTC_DEVICE_PROPERTY_NATIVE_RAY8_SUPPORTED
                                                       : RTC_DEVICE_PROPERTY_NATIVE_RAY4_SUPPORTED;
    if (s.options.packets && !native(nativeWidth))
        throw RuntimeError("Embree: this build or CPU has no native " + std::to_string(width) + "-wide packets");
}

EmbreePeer::~EmbreePeer() {
    if (state_->device) rtcReleaseDevice(state_->device);
}

std::string EmbreePeer::description() const {
    const State& s = *state_;
    return "Embree " RTC_VERSION_STRING ", " + s.isa + ", " +
           (s.options.packets ? std::to_string(s.options.packetWidth) + "-wide packets" +
                                    (s.options.packetReflections ? "" : ", single reflections")
                              : std::string("single rays"));
}

EmbreeRender EmbreePeer::render(const Scene& input) const {
    const State& s = *state_;
    const FloatScene f = floatScene(input);
    EmbreeRender result;

    const Timer build;
    const SceneHandle handle{rtcNewScene(s.device)};
    RTCScene scene = handle.scene;
    rtcSetSceneBuildQuality(scene, RTC_BUILD_QUALITY_HIGH);
    if (!f.centres.empty()) {
        RTCGeometry geometry = rtcNewGeometry(s.device, RTC_GEOMETRY_TYPE_SPHERE_POINT);
        rtcSetGeometryBuildQuality(geometry, RTC_BUILD_QUALITY_HIGH);
        auto* points = static_cast<float*>(rtcSetNewGeometryBuffer(
            geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4, 4 * sizeof(float), f.centres.size()));
        for (std::size_t i = 0; i < f.centres.size(); ++i) {
            points[4 * i + 0] = f.centres[i].x;
            points[4 * i + 1] = f.centres[i].y;
            points[4 * i + 2] = f.centres[i].z;
            points[4 * i + 3] = float(input.spheres[i].radius);
        }
        rtcCommitGeometry(geometry);
        rtcAttachGeometry(scene, geometry);
        rtcReleaseGeometry(geometry);
    }
    s.arena.execute([&] { rtcCommitScene(scene); });
    checkDevice(s.device, "building the scene");
    result.buildMs = build.milliseconds();

    const Timer trace;
    result.image = Image(f.width, f.height);
    const int tilesX = (f.width + tileSize - 1) / tileSize;
    const int tiles = tilesX * ((f.height + tileSize - 1) / tileSize);
    const auto traceTiles = [&]<int K>() {
        tbb::parallel_for(0, tiles, [&](int tile) {
            const FlushDenormals flush;
            traceTile<K>(f, scene, s.options, tile % tilesX * tileSize, tile / tilesX * tileSize, result.image);
        });
    };
    s.arena.execute([&] {
        switch (s.options.packetWidth) {
        case 4: traceTiles.operator()<4>(); break;
        case 8: traceTiles.operator()<8>(); break;
        default: traceTiles.operator()<16>(); break;
        }
    });
    checkDevice(s.device, "tracing");
    result.traceMs = trace.milliseconds();
    return result;
}

}  // namespace rt::peers
