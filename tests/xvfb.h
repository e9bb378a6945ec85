// A real X server for the preview's tests, and the command-line tools that look at and drive
// its windows (xdotool, ImageMagick's import). Each test starts its own server: Xvfb picks a
// free display number itself (-displayfd), so tests may run side by side.
#pragma once

#include "image/image.h"
#include "support.h"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace rt::test {

class Xvfb {
public:
    Xvfb();  // a 24-bit screen; throws if the server does not come up
    ~Xvfb();  // SIGTERM, so that it removes its lock file
    Xvfb(const Xvfb&) = delete;
    Xvfb& operator=(const Xvfb&) = delete;
    const std::string& display() const { return display_; }  // ":N"
    Environment environment() const { return {{"DISPLAY", display_}}; }
    ProcessResult run(const std::vector<std::string>& argv) const;  // a tool, on this display
    std::filesystem::path scratch(const std::string& name) const { return scratch_ / name; }

private:
    TemporaryDirectory scratch_;
    std::unique_ptr<Process> server_;
    std::string display_;
};

// A top-level window of the preview (its X class is "raytrace"), as the tools see it.
class XWindow {
public:
    static std::optional<XWindow> find(const Xvfb& x);

    std::string title() const;
    // The window's pixels, row 0 = the bottom (as rt::Image); none while the tool fails (the
    // window changing under it).
    std::optional<Image> screenshot() const;
    void key(const std::string& keysym) const;  // xdotool's names: q, Escape, F1, plus
    // The press alone, for a key that closes the window: the preview acts on the press, so
    // a release would find no window and xdotool would fail (BadWindow) though all went well.
    void press(const std::string& keysym) const;
    void resize(int width, int height) const;
    void unmap() const;
    void map() const;

private:
    XWindow(const Xvfb& x, std::string id) : x_(&x), id_(std::move(id)) {}
    void xdotool(std::vector<std::string> arguments) const;

    const Xvfb* x_;
    std::string id_;
};

}  // namespace rt::test
