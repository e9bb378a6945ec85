#include "scene/scene_text.h"

#include <cstdio>

namespace rt {

namespace {

std::string number(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%.17g", value);
    return text;
}

std::string vector(const glm::dvec3& v) {
    return number(v.x) + ", " + number(v.y) + ", " + number(v.z);
}

}  // namespace

std::string sceneText(const Scene& scene) {
    std::string text = "Scene\n{\n  Version.Major = 1;\n  Version.Minor = 0;\n";
    text += "  Image.Width = " + std::to_string(scene.width) + ";\n";
    text += "  Image.Height = " + std::to_string(scene.height) + ";\n";
    text += "  NumberOfMaterials = " + std::to_string(scene.materials.size()) + ";\n";
    text += "  NumberOfSpheres = " + std::to_string(scene.spheres.size()) + ";\n";
    text += "  NumberOfLights = " + std::to_string(scene.lights.size()) + ";\n}\n";
    for (std::size_t i = 0; i < scene.materials.size(); ++i)
        text += "Material" + std::to_string(i) + " { Diffuse = " +
                vector(scene.materials[i].diffuse) +
                "; Reflection = " + number(scene.materials[i].reflection) + "; }\n";
    for (std::size_t i = 0; i < scene.spheres.size(); ++i)
        text += "Sphere" + std::to_string(i) + " { Center = " + vector(scene.spheres[i].center) +
                "; Size = " + number(scene.spheres[i].radius) +
                "; Material.Id = " + std::to_string(scene.spheres[i].materialId) + "; }\n";
    for (std::size_t i = 0; i < scene.lights.size(); ++i)
        text += "Light" + std::to_string(i) + " { Position = " + vector(scene.lights[i].position) +
                "; Intensity = " + vector(scene.lights[i].intensity) + "; }\n";
    return text;
}

}  // namespace rt
