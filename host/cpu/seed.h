// The tutorial's method on the CPU: the twin of shaders/seed.glsl, function for function and
// name for name, so the two can be read side by side. Built with -ffp-contract=off, so each
// operation rounds exactly as the shader's `precise` ones do.
#pragma once

#include "scene/prepare.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace rt::cpu {

struct Ray {
    glm::vec3 start;
    glm::vec3 dir;
};

float dotSeed(glm::vec3 a, glm::vec3 b);
void seedRoot(const Ray& r, const gpu::GpuSphere& s, float& root);
bool hitSphere(const Ray& r, const gpu::GpuSphere& s, float& t);
void closestSphere(const SceneBuffers& scene, const Ray& r, bool primary, float& t, int& closest);
bool inShadow(const SceneBuffers& scene, const Ray& lightRay, float t, std::uint32_t light,
              glm::vec3 fromLight);
glm::vec3 traceSeed(const SceneBuffers& scene, glm::vec2 pixel);

}  // namespace rt::cpu
