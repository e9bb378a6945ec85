#include "preview/window.h"

#include "base/errors.h"

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

#include <utility>

namespace rt {

namespace {

// GLFW reports its errors to a callback; the last one explains the failure that follows.
std::string lastError;

void onError(int, const char* description) { lastError = description; }

Window& owner(GLFWwindow* window) { return *static_cast<Window*>(glfwGetWindowUserPointer(window)); }

}  // namespace

struct Window::Library {
    Library() {
        glfwSetErrorCallback(onError);
        if (!glfwInit())
            throw RuntimeError("--preview cannot open a window: " +
                               (lastError.empty() ? std::string("no window system") : lastError));
        if (!glfwVulkanSupported()) {
            glfwTerminate();
            throw RuntimeError("--preview: GLFW finds no Vulkan loader with window support");
        }
    }
    ~Library() { glfwTerminate(); }
};

Window::Window(int width, int height, const std::string& title)
    : library_(std::make_unique<Library>()) {
    glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);  // Vulkan presents, not OpenGL
    glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
    glfwWindowHintString(GLFW_X11_CLASS_NAME, "raytrace");
    glfwWindowHintString(GLFW_X11_INSTANCE_NAME, "raytrace");
    window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
    if (!window_) throw RuntimeError("--preview cannot create a window: " + lastError);
    glfwSetWindowUserPointer(window_, this);
    glfwSetKeyCallback(window_, [](GLFWwindow* window, int key, int, int action, int) {
        if (action != GLFW_PRESS) return;
        if (key == GLFW_KEY_ESCAPE) owner(window).actions_.push_back(Action::quit);
        if (key == GLFW_KEY_F1) owner(window).actions_.push_back(Action::help);
    });
    glfwSetCharCallback(window_, [](GLFWwindow* window, unsigned int character) {
        if (const auto action = actionForCharacter(char32_t(character)))
            owner(window).actions_.push_back(*action);
    });
    glfwSetFramebufferSizeCallback(window_, [](GLFWwindow* window, int, int) {
        owner(window).redraw_ = true;
    });
    glfwSetWindowRefreshCallback(window_, [](GLFWwindow* window) { owner(window).redraw_ = true; });
}

Window::~Window() { glfwDestroyWindow(window_); }

vulkan::WindowSurface Window::surface() const {
    std::uint32_t count = 0;
    const char** names = glfwGetRequiredInstanceExtensions(&count);
    if (!names)
        throw RuntimeError("--preview: Vulkan cannot present to this window system: " + lastError);
    return {
        .instanceExtensions = std::vector<std::string>(names, names + count),
        .create =
            [window = window_](VkInstance instance) {
                VkSurfaceKHR surface = VK_NULL_HANDLE;
                if (glfwCreateWindowSurface(instance, window, nullptr, &surface) != VK_SUCCESS)
                    throw RuntimeError("--preview cannot make a Vulkan surface for the window: " +
                                       lastError);
                return surface;
            },
    };
}

bool Window::closing() const { return glfwWindowShouldClose(window_); }
void Window::close() { glfwSetWindowShouldClose(window_, GLFW_TRUE); }
void Window::setTitle(const std::string& title) { glfwSetWindowTitle(window_, title.c_str()); }
void Window::resize(int width, int height) { glfwSetWindowSize(window_, width, height); }

Window::Size Window::framebufferSize() const {
    Size size;
    glfwGetFramebufferSize(window_, &size.width, &size.height);
    return size;
}

void Window::waitEvents() { glfwWaitEvents(); }
void Window::pollEvents() { glfwPollEvents(); }
void Window::wake() { glfwPostEmptyEvent(); }

std::vector<Action> Window::takeActions() { return std::exchange(actions_, {}); }
bool Window::takeRedraw() { return std::exchange(redraw_, false); }

}  // namespace rt
