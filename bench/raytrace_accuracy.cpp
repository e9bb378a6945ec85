// raytrace-accuracy: every scene of a set, every method on every backend, against the
// reference (the `double` method on the CPU). Prints a table (bad-pixel fraction: any channel
// off by more than one step; largest step; PSNR; render time), writes a difference picture per
// scene, method and backend, and with --markdown the table docs/accuracy.md holds.
#include "render/backend.h"
#include "base/errors.h"
#include "base/exit_code.h"
#include "image/compare.h"
#include "image/write_image.h"
#include "render/method.h"
#include "scene/parse.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <iostream>
#include <map>
#include <sstream>

namespace {

using namespace rt;
namespace fs = std::filesystem;

struct Row {
    std::string scene, method, backend;
    ImageError error;
    double ms = 0;
    std::vector<std::string> notes;
};

std::vector<fs::path> sceneFiles(const std::vector<std::string>& arguments) {
    std::vector<fs::path> files;
    for (const std::string& argument : arguments) {
        if (!fs::is_directory(argument)) {
            files.emplace_back(argument);
            continue;
        }
        std::vector<fs::path> inDirectory;
        for (const auto& entry : fs::directory_iterator(argument))
            if (entry.is_regular_file() && entry.path().extension() == ".txt")
                inDirectory.push_back(entry.path());
        std::ranges::sort(inDirectory);
        files.insert(files.end(), inDirectory.begin(), inDirectory.end());
    }
    return files;
}

std::string percent(double fraction) {
    char text[32];
    std::snprintf(text, sizeof text, fraction == 0 ? "0" : "%.3g", 100 * fraction);
    return text;
}

std::string fixed(double value, int digits) {
    if (!std::isfinite(value)) return "inf";
    char text[32];
    std::snprintf(text, sizeof text, "%.*f", digits, value);
    return text;
}

void printRow(const Row& r, std::ostream& out) {
    char text[256];
    std::snprintf(text, sizeof text, "%-26s %-7s %-4s %9s %5d %8s %10s", r.scene.c_str(),
                  r.method.c_str(), r.backend.c_str(), percent(r.error.badFraction).c_str(),
                  r.error.maxStep, fixed(r.error.psnr, 1).c_str(), fixed(r.ms, 1).c_str());
    out << text << '\n';
}

void writeMarkdown(const std::vector<Row>& rows, const std::string& device, std::ostream& out) {
    out << "| scene | method | backend | bad pixels % | max step | PSNR dB | ms | notes |\n"
        << "|---|---|---|---:|---:|---:|---:|---|\n";
    for (const Row& r : rows) {
        std::string notes;
        for (const std::string& note : r.notes) notes += (notes.empty() ? "" : "; ") + note;
        out << "| " << r.scene << " | " << r.method << " | " << r.backend << " | "
            << percent(r.error.badFraction) << " | " << r.error.maxStep << " | "
            << fixed(r.error.psnr, 1) << " | " << fixed(r.ms, 1) << " | " << notes << " |\n";
    }
    out << "\nGPU device: " << device << ". Times are one render each (not a benchmark: see "
        << "docs/benchmarks.md), on a shared machine.\n";
}

// Puts the table between the markers of an existing page, keeping the prose around it; a file
// without them gets the table alone.
void spliceTable(const fs::path& path, const std::string& table) {
    const std::string begin = "<!-- accuracy table: begin -->\n", end = "<!-- accuracy table: end -->";
    std::string page;
    if (std::ifstream in{path}) page.assign(std::istreambuf_iterator<char>(in), {});
    const auto from = page.find(begin), to = page.find(end);
    if (from != std::string::npos && to != std::string::npos && from < to)
        page = page.substr(0, from + begin.size()) + table + page.substr(to);
    else
        page = table;
    std::ofstream(path) << page;
}

int run(int argc, char** argv) {
    CLI::App app{"Renders scenes with every method on every backend and compares each image "
                 "with the reference (method double on the CPU).",
                 "raytrace-accuracy"};
    std::vector<std::string> scenes{"scenes", "scenes/stress"};
    std::vector<std::string> methodNames;
    std::vector<std::string> backends{"gpu", "cpu"};
    std::string outDir, markdown;
    bool validate = false;
    app.add_option("scenes", scenes, "scene files or folders of them")->capture_default_str();
    app.add_option("--methods", methodNames, "methods to compare (default: all)");
    app.add_option("--backends", backends, "gpu and/or cpu")->capture_default_str();
    app.add_option("--out", outDir, "folder for the difference pictures");
    app.add_option("--markdown", markdown, "write the table as Markdown to this file");
    app.add_flag("--validate", validate, "Khronos validation layer on the GPU backend");
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& error) {
        return app.exit(error) == 0 ? 0 : exitInputError;
    }
    std::vector<Method> methods;
    if (methodNames.empty())
        for (const MethodInfo& info : allMethods()) methods.push_back(info.method);
    for (const std::string& name : methodNames) methods.push_back(methodFromName(name));

    const std::unique_ptr<Backend> reference = makeBackend({.kind = BackendKind::cpu});
    std::map<std::string, std::unique_ptr<Backend>> backendsByName;
    for (const std::string& name : backends) {
        if (name != "gpu" && name != "cpu") throw InputError("unknown backend '" + name + "'");
        backendsByName[name] =
            makeBackend({.kind = name == "gpu" ? BackendKind::gpu : BackendKind::cpu,
                         .validation = validate});
    }
    if (!outDir.empty()) fs::create_directories(outDir);

    std::vector<Row> rows;
    std::cout << "scene                      method  back  bad px %  max     PSNR    ms\n";
    for (const fs::path& file : sceneFiles(scenes)) {
        const Scene scene = loadScene(file);
        RenderReport referenceReport;
        const Image exact = reference->render(scene, {.method = Method::float64}, referenceReport);
        for (const Method method : methods)
            for (const std::string& backendName : backends) {
                Row row{file.stem().string(), std::string(methodInfo(method).name), backendName};
                RenderReport report;
                const Image image = backendsByName[backendName]->render(scene, {.method = method}, report);
                row.ms = report.renderMs;
                row.error = compareImages(image, exact);
                row.notes = renderNotes(report);
                printRow(row, std::cout);
                if (!outDir.empty())
                    writeImage(differenceImage(image, exact),
                               fs::path(outDir) / (row.scene + "-" + row.method + "-" + backendName + ".png"));
                rows.push_back(std::move(row));
            }
    }
    if (!markdown.empty()) {
        std::ostringstream table;
        writeMarkdown(rows, backendsByName.count("gpu") ? backendsByName["gpu"]->deviceName() : "none",
                      table);
        spliceTable(markdown, table.str());
    }
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    return rt::exitCodeOf("raytrace-accuracy", [&] { return run(argc, argv); });
}
