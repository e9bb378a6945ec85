#include "peers/tutorial_peer.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace rt::peers {

namespace {

// The tutorial's own types and operators, as its part 1 source has them.
struct vecteur {
    float x, y, z;
};
using point = vecteur;
vecteur operator+(const vecteur& a, const vecteur& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
vecteur operator-(const vecteur& a, const vecteur& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
float operator*(const vecteur& a, const vecteur& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
vecteur operator*(float c, const vecteur& v) { return {c * v.x, c * v.y, c * v.z}; }

struct ray {
    point start;
    vecteur dir;
};
struct material {
    float red, green, blue, reflection;
};
struct sphere {
    point pos;
    float size;
    int materialId;
};
struct light {
    point pos;
    float red, green, blue;
};

bool hitSphere(const ray& r, const sphere& s, float& t) {
    vecteur dist = s.pos - r.start;
    float B = r.dir * dist;
    float D = B * B - dist * dist + s.size * s.size;
    if (D < 0.0f) return false;
    float t0 = B - sqrtf(D);
    float t1 = B + sqrtf(D);
    bool retvalue = false;
    if ((t0 > 0.1f) && (t0 < t)) {
        t = t0;
        retvalue = true;
    }
    if ((t1 > 0.1f) && (t1 < t)) {
        t = t1;
        retvalue = true;
    }
    return retvalue;
}

}  // namespace

Image renderTutorial(const Scene& scene, std::uint64_t* sphereTests) {
    std::uint64_t tests = 0;  // hitSphere calls: the work the image takes without acceleration
    std::vector<material> materials;
    std::vector<sphere> spheres;
    std::vector<light> lights;
    for (const Material& m : scene.materials)
        materials.push_back({float(m.diffuse.r), float(m.diffuse.g), float(m.diffuse.b), float(m.reflection)});
    for (const Sphere& s : scene.spheres)
        spheres.push_back({{float(s.center.x), float(s.center.y), float(s.center.z)}, float(s.radius),
                           int(s.materialId)});
    for (const Light& l : scene.lights)
        lights.push_back({{float(l.position.x), float(l.position.y), float(l.position.z)},
                          float(l.intensity.r), float(l.intensity.g), float(l.intensity.b)});

    Image image(scene.width, scene.height);
    for (int y = 0; y < scene.height; ++y) {
        for (int x = 0; x < scene.width; ++x) {
            float red = 0, green = 0, blue = 0;
            float coef = 1.0f;
            int level = 0;
            ray viewRay = {{float(x), float(y), -1000.0f}, {0.0f, 0.0f, 1.0f}};
            do {
                float t = 2000.0f;
                int currentSphere = -1;
                tests += spheres.size();
                for (unsigned int i = 0; i < spheres.size(); ++i)
                    if (hitSphere(viewRay, spheres[i], t)) currentSphere = int(i);
                if (currentSphere == -1) break;
                point newStart = viewRay.start + t * viewRay.dir;
                vecteur n = newStart - spheres[currentSphere].pos;
                float temp = n * n;
                if (temp == 0.0f) break;
                temp = 1.0f / sqrtf(temp);
                n = temp * n;
                material currentMat = materials[spheres[currentSphere].materialId];
                for (unsigned int j = 0; j < lights.size(); ++j) {
                    light current = lights[j];
                    vecteur dist = current.pos - newStart;
                    if (n * dist <= 0.0f) continue;
                    float t = sqrtf(dist * dist);
                    if (t <= 0.0f) continue;
                    ray lightRay;
                    lightRay.start = newStart;
                    lightRay.dir = (1 / t) * dist;
                    bool inShadow = false;
                    for (unsigned int i = 0; i < spheres.size(); ++i) {
                        ++tests;
                        if (hitSphere(lightRay, spheres[i], t)) {
                            inShadow = true;
                            break;
                        }
                    }
                    if (!inShadow) {
                        float lambert = (lightRay.dir * n) * coef;
                        red += lambert * current.red * currentMat.red;
                        green += lambert * current.green * currentMat.green;
                        blue += lambert * current.blue * currentMat.blue;
                    }
                }
                coef *= currentMat.reflection;
                float reflet = 2.0f * (viewRay.dir * n);
                viewRay.start = newStart;
                viewRay.dir = viewRay.dir - reflet * n;
                level++;
            } while ((coef > 0.0f) && (level < 10));
            // The tutorial's (unsigned char)min(c * 255, 255); max(0) keeps it defined.
            const auto byte = [](float c) {
                return (unsigned char)std::max(0.0f, std::min(c * 255.0f, 255.0f));
            };
            image.at(x, y) = {byte(red), byte(green), byte(blue)};
        }
    }
    if (sphereTests) *sphereTests = tests;
    return image;
}

}  // namespace rt::peers
