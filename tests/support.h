// Helpers shared by the tests: one backend of each kind per test process, image comparison,
// temporary folders and running the raytrace program itself.
#pragma once

#include "backend.h"
#include "image/image.h"
#include "scene/scene.h"

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace rt::test {

// The GPU backend on the default device, validation layer on: a render that makes the layer
// print anything throws, so every test that renders on the GPU checks validation too.
Backend& gpu();
Backend& cpu();
bool onLavapipe();

Image render(Backend& backend, const Scene& scene, Method method = Method::seed);

struct Difference {
    std::size_t pixels = 0;  // pixels with any channel different
    int maxStep = 0;         // largest difference of one channel, in 8-bit steps
};
Difference compare(const Image& a, const Image& b);

// GPU against CPU: byte-identical on lavapipe (measured: the prototype and every scene here);
// elsewhere at most 0.1 % of pixels may differ (GPU sqrt and division need not round as the
// CPU's do), and the test prints what it saw.
void expectParity(const Image& gpuImage, const Image& cpuImage, const std::string& what);

class TemporaryDirectory {
public:
    TemporaryDirectory();
    ~TemporaryDirectory();
    const std::filesystem::path& path() const { return path_; }
    std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

private:
    std::filesystem::path path_;
};

void writeText(const std::filesystem::path& path, const std::string& text);
std::string readText(const std::filesystem::path& path);

struct ProcessResult {
    int exitCode = -1;  // 128 + signal when a signal ended it
    std::string out, err;
};
// Runs build/.../raytrace with these arguments; `environment` adds to or overrides ours.
ProcessResult runRaytrace(const std::vector<std::string>& arguments,
                          const std::map<std::string, std::string>& environment = {});

std::filesystem::path sourceDirectory();

}  // namespace rt::test
