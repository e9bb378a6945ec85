// The preview's window, through GLFW: the one file that sees GLFW. It hands the Vulkan
// context what the window system needs (extensions, surface), turns key presses into
// Actions, and says when the window must be drawn again (resized, uncovered).
#pragma once

#include "preview/keys.h"
#include "vulkan/context_options.h"

#include <memory>
#include <string>
#include <vector>

struct GLFWwindow;

namespace rt {

class Window {
public:
    // RuntimeError when there is no window system (DISPLAY unset, no X server) or no Vulkan.
    Window(int width, int height, const std::string& title);
    ~Window();
    Window(const Window&) = delete;
    Window& operator=(const Window&) = delete;

    vulkan::WindowSurface surface() const;

    bool closing() const;
    void close();
    void setTitle(const std::string& title);
    void resize(int width, int height);
    struct Size {
        int width = 0, height = 0;
    };
    Size framebufferSize() const;

    void waitEvents();  // sleeps until an event or wake()
    void pollEvents();
    static void wake();  // from any thread: ends a waitEvents()

    std::vector<Action> takeActions();  // the keys pressed since the last call, as actions
    bool takeRedraw();                  // resized or uncovered since the last call

private:
    struct Library;  // glfwInit() ... glfwTerminate(): first in, last out
    std::unique_ptr<Library> library_;
    GLFWwindow* window_;
    std::vector<Action> actions_;
    bool redraw_ = true;
};

}  // namespace rt
