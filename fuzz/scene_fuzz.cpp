// libFuzzer on the scene parser and on what the renderer does with a scene it accepts. Any text
// must either be refused with an InputError that names the file and a line, or give a Scene
// that keeps every promise of parse.h: sizes and counts in range, every number a finite,
// normal float (or 0), positive radii, material ids in range, at most 101 warnings, and the
// same scene again when written out by sceneText() and read back. A few pixels of it are then
// traced on the CPU. Built with ASan and UBSan (fuzz/CMakeLists.txt), so an overflow, a leak
// or undefined behaviour anywhere on the way is a finding too.
#include "cpu/trace.h"
#include "cpu/seed.h"
#include "base/errors.h"
#include "scene/parse.h"
#include "scene/prepare.h"
#include "scene/scene_text.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

namespace {

void check(bool ok, const char* promise) {
    if (ok) return;
    std::fprintf(stderr, "scene-fuzz: broken promise: %s\n", promise);
    std::abort();
}

// What prepareSeed() will make of it: a finite float that is 0 or normal.
bool isRenderable(double value) {
    const auto f = static_cast<float>(value);
    return std::isfinite(value) && std::isfinite(f) && (f == 0.0f || std::fabs(f) >= FLT_MIN);
}

bool isRenderable(const glm::dvec3& v) {
    return isRenderable(v.x) && isRenderable(v.y) && isRenderable(v.z);
}

void checkLine(int line, int lines) { check(line >= 1 && line <= lines, "a line in the text"); }

void checkScene(const rt::Scene& scene, int lines) {
    check(scene.width >= 1 && scene.width <= 65535, "1 <= width <= 65535");
    check(scene.height >= 1 && scene.height <= 65535, "1 <= height <= 65535");
    for (auto count : {scene.materials.size(), scene.spheres.size(), scene.lights.size()})
        check(count <= 1'000'000, "at most a million of each");
    check(scene.warnings.size() <= 101, "at most 100 warnings and a count of the rest");
    for (const rt::Material& m : scene.materials) {
        check(isRenderable(m.diffuse) && isRenderable(m.reflection), "material as floats");
        checkLine(m.line, lines);
    }
    for (const rt::Sphere& s : scene.spheres) {
        check(isRenderable(s.center) && isRenderable(s.radius), "sphere as floats");
        check(s.radius > 0, "a positive radius");
        check(s.materialId < scene.materials.size(), "a material that exists");
        checkLine(s.line, lines);
    }
    for (const rt::Light& l : scene.lights) {
        check(isRenderable(l.position) && isRenderable(l.intensity), "light as floats");
        checkLine(l.line, lines);
    }
}

void checkRoundTrip(const rt::Scene& scene) {
    const rt::Scene again = rt::parseScene(rt::sceneText(scene), "again.txt");
    check(again.width == scene.width && again.height == scene.height, "size read back");
    check(again.materials.size() == scene.materials.size() &&
              again.spheres.size() == scene.spheres.size() &&
              again.lights.size() == scene.lights.size(),
          "counts read back");
    for (std::size_t i = 0; i < scene.materials.size(); ++i)
        check(again.materials[i].diffuse == scene.materials[i].diffuse &&
                  again.materials[i].reflection == scene.materials[i].reflection,
              "material read back");
    for (std::size_t i = 0; i < scene.spheres.size(); ++i)
        check(again.spheres[i].center == scene.spheres[i].center &&
                  again.spheres[i].radius == scene.spheres[i].radius &&
                  again.spheres[i].materialId == scene.spheres[i].materialId,
              "sphere read back");
    for (std::size_t i = 0; i < scene.lights.size(); ++i)
        check(again.lights[i].position == scene.lights[i].position &&
                  again.lights[i].intensity == scene.lights[i].intensity,
              "light read back");
}

// The image's corners and middle, and the middle of the first spheres (where rays hit and
// shading and reflection run); only for scenes small enough to keep each input fast.
void tracePixels(const rt::Scene& scene) {
    if (scene.spheres.size() * (scene.lights.size() + 1) > 4096) return;
    const rt::SceneBuffers buffers = rt::prepareSeed(scene);
    const float w = float(scene.width - 1), h = float(scene.height - 1);
    std::vector<glm::vec2> pixels{{0, 0}, {w, h}, {w / 2, h / 2}};
    for (std::size_t i = 0; i < std::min<std::size_t>(8, buffers.spheres.size()); ++i)
        pixels.emplace_back(buffers.spheres[i].center.x, buffers.spheres[i].center.y);
    // No promise on the colour: the point is that no arithmetic on the way is undefined
    // (UBSan checks the float-to-byte conversion in toRgb8, for one).
    for (const glm::vec2 pixel : pixels) (void)rt::cpu::toRgb8(rt::cpu::traceSeed(buffers, pixel));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    const int lines = 1 + int(std::count(text.begin(), text.end(), '\n'));
    rt::Scene scene;
    try {
        scene = rt::parseScene(text, "fuzz.txt");
    } catch (const rt::InputError& error) {
        const std::string_view message = error.what();
        check(message.starts_with("fuzz.txt:"), "a refusal names the file");
        const int line = std::atoi(message.data() + 9);
        checkLine(line, lines);
        return 0;
    }
    checkScene(scene, lines);
    checkRoundTrip(scene);
    tracePixels(scene);
    return 0;
}
