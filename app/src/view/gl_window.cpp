// GLFW set-up for the viewer and the GL bench (gl_window.h): a clear error where there is
// no display, an OpenGL 3.3 core context, and glfwTerminate when the window goes.
#include "gl_window.h"

#include <epoxy/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <cstdlib>
#include <string>

#include "base/error.h"

namespace skylit::app {

namespace {

std::string lastGlfwError() {
    const char* description = nullptr;
    glfwGetError(&description);
    return description ? description : "no reason given";
}

const char* kNoDisplayHint =
    "; for headless frames use `skylit run` (or `skylit profile`), or run the viewer under a "
    "virtual X server: xvfb-run -a skylit view ...";

}  // namespace

GlWindow::GlWindow(const std::string& title, int width, int height, bool visible, bool vsync) {
    const char* display = std::getenv("DISPLAY");
    const char* wayland = std::getenv("WAYLAND_DISPLAY");
    if ((!display || !*display) && (!wayland || !*wayland)) {
        throw InputError(std::string("no display: DISPLAY is not set, so no window can open") + kNoDisplayHint);
    }
    if (glfwInit() != GLFW_TRUE) {
        throw InputError("cannot open the display (" + lastGlfwError() + ")" + kNoDisplayHint);
    }
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_VISIBLE, visible ? GLFW_TRUE : GLFW_FALSE);
    glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
    glfwWindowHint(GLFW_SCALE_TO_MONITOR, GLFW_FALSE);
    window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
    if (!window_) {
        const std::string why = lastGlfwError();
        glfwTerminate();
        throw InputError("cannot create a window with an OpenGL 3.3 core context (" + why + ")" + kNoDisplayHint);
    }
    glfwMakeContextCurrent(window_);
    glfwSwapInterval(vsync ? 1 : 0);
}

GlWindow::~GlWindow() {
    glfwDestroyWindow(window_);
    glfwTerminate();
}

void GlWindow::framebufferSize(int& width, int& height) const {
    glfwGetFramebufferSize(window_, &width, &height);
}

}  // namespace skylit::app
