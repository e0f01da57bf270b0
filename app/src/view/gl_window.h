// A GLFW window with an OpenGL 3.3 core context, for `skylit view` (visible) and the GL
// column of `skylit bench shading --backend gl` (hidden). GLFW is initialised here and only
// here, when a GlWindow is made, so headless commands never touch it. With no display the
// constructor throws InputError saying to use `skylit run` or to run under Xvfb.
#pragma once

#include <string>

struct GLFWwindow;

namespace skylit::app {

class GlWindow {
public:
    // width x height in screen coordinates; `vsync` sets the swap interval (1 or 0).
    GlWindow(const std::string& title, int width, int height, bool visible, bool vsync);
    ~GlWindow();
    GlWindow(const GlWindow&) = delete;
    GlWindow& operator=(const GlWindow&) = delete;

    GLFWwindow* handle() const { return window_; }
    // The framebuffer's size in pixels (equal to the window's size unless the screen scales).
    void framebufferSize(int& width, int& height) const;

private:
    GLFWwindow* window_ = nullptr;
};

}  // namespace skylit::app
