// The GL backend: the renderer's five shading modes in GLSL 3.30 core, drawing the same
// FrameDesc as render::Renderer into an offscreen framebuffer, and the small pieces a window
// needs around it (presenting a software frame 1:1, reading the window back). GL types stay
// in the .cpp: this header is plain C++, so callers need neither GL nor GLFW headers.
//
// What matches the CPU renderer and what does not (docs/view.md has the measured PSNR):
//   - same camera (clipFromView with z_clip = near, w = -z_view), reversed-Z with an
//     infinite far plane, depth test GREATER against a cleared 0, into a 32-bit float depth
//     buffer; with GL_ARB_clip_control (or GL 4.5) depth is near / w as on the CPU, without
//     it 0.5 * near / w + 0.5, which has the same order but far less precision far away;
//   - the same per-object constants: texFromObject = frame(H) * normalMatrix(renderFromObject)
//     per light, built in double on the CPU as render does, passed as one uniform per light;
//     one shared sampler holds every lobe's light texture (a row per lobe, the renderer's
//     own radial tables texel for texel), fetched nearest by the same index floor(r2 * side);
//   - flat takes the mean of the three vertex colours (a geometry shader), gouraud
//     interpolates colours, phong normalises per pixel, lighttex applies the paper's colour
//     rules per pixel (render uses a palette: same arithmetic), lighttex-split adds the
//     texture's specular to the per-vertex diffuse with the per-vertex view rotation;
//   - with the frame's environment on, the sky, sun disc, ground (with its depth) and haze
//     of render's background pass, per pixel from render::prepareBackground's constants and
//     render's sky table and ground textures (render/background_frame.h), filtered in the
//     shader as render filters them: render's image with RenderOptions::backgroundPerPixel
//     (the software default interpolates the background over 4-pixel cells instead);
//   - it differs in rasterization (GL's own fill rule and sub-pixel precision, no guard
//     band, the driver's float arithmetic and its rounding to 8 bits), so edges and a few
//     texels move: the images agree within a PSNR, not bit for bit. Only the radial light
//     texture layout is supported (the renderer's default).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "render/light_texture.h"
#include "render/types.h"

namespace skylit::app {

// Draws FrameDescs with OpenGL. Needs a current OpenGL 3.3 core context on the calling
// thread for its whole life (GlWindow provides one). Throws std::runtime_error when a shader
// does not compile or the framebuffer cannot be made, and InputError for a light-texture
// layout other than radial and, as render::Renderer does, for a frame it cannot draw (a
// size outside [1, kMaxTargetPx], a null mesh or one with inconsistent arrays, too many
// lights).
class GlRenderer {
public:
    explicit GlRenderer(render::Interp interp = render::Interp::Perspective,
                        const render::LightTextureDesc& texture = {});
    ~GlRenderer();
    GlRenderer(const GlRenderer&) = delete;
    GlRenderer& operator=(const GlRenderer&) = delete;

    // Renders `frame` into the offscreen framebuffer, resized to width x height. Returns
    // after glFinish, so the wall time around it is the driver's time for the frame.
    void render(const render::FrameDesc& frame, int width, int height);
    // Copies the last frame 1:1 (nearest) to the bottom-left of the window's framebuffer.
    void blitToWindow() const;
    // The last frame as RGBA8, row 0 at the top (as render::RenderTarget::colour).
    std::vector<std::uint32_t> readFrame() const;

    int width() const;
    int height() const;
    bool reversedZExact() const;  // true when clip control gives depth = near / w
    // "GL 4.5 (Core Profile) Mesa 22.3.6, llvmpipe (LLVM 15.0.6, 256 bits)"
    static std::string driverDescription();

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

// Presents a software frame in the window: uploads it to a texture and draws a full-screen
// triangle that fetches texel (x, H-1-y) for window pixel (x, y), so the window shows the
// frame 1:1 with row 0 at the top and no filtering. Needs a current GL 3.3 core context.
class FramePresenter {
public:
    FramePresenter();
    ~FramePresenter();
    FramePresenter(const FramePresenter&) = delete;
    FramePresenter& operator=(const FramePresenter&) = delete;
    void present(const std::uint32_t* rgba, int width, int height);

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

// The window's default framebuffer (the back buffer, before the swap) as RGBA8 with row 0 at
// the top: glReadPixels reads bottom-up, so rows are flipped here.
std::vector<std::uint32_t> readWindowPixels(int width, int height);

}  // namespace skylit::app
