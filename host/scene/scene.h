// The scene as the user wrote it: the tutorial's v1.0 model, in double precision.
// Each method converts it once into the buffers it traces (host/scene/prepare.h).
#pragma once

#include <glm/vec3.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace rt {

struct Material {
    glm::dvec3 diffuse{0.0};
    double reflection = 0.0;
    int line = 0;  // where its section starts in the scene file, for messages
};

struct Sphere {
    glm::dvec3 center{0.0};
    double radius = 0.0;
    std::uint32_t materialId = 0;
    int line = 0;
};

struct Light {
    glm::dvec3 position{0.0};
    glm::dvec3 intensity{0.0};
    int line = 0;
};

struct Scene {
    std::string source;  // the file name used in messages
    int width = 640;
    int height = 480;
    int sizeLine = 1;  // where Image.Width (else Image.Height, else Scene) is, for messages
    std::vector<Material> materials;
    std::vector<Sphere> spheres;
    std::vector<Light> lights;
    std::vector<std::string> warnings;  // "file:line: message", printed by the CLI
};

}  // namespace rt
