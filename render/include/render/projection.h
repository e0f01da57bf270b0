// The one perspective projection of render, shared by the CPU renderer and app's GL backend
// so that both put a vertex at the same clip position: a pinhole looking down -Z (view
// space, +Y up), x_clip = f/aspect x, y_clip = f y, z_clip = near, w = -z_view, with
// f = 1 / tan(fov/2). So z_ndc = near / w: reversed-Z with an infinite far plane (1 at the
// near plane, toward 0 at infinity; render/types.h). Then the viewport: pixels with x right,
// y down and row 0 at the top, pixel centres at (i + 1/2, j + 1/2). Float, as the renderer
// uses it.
#pragma once

#include <cmath>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>

#include "render/types.h"

namespace skylit::render {

// Domain: 0 < verticalFovRad < pi, nearM > 0, aspect = width / height > 0.
inline glm::mat4 clipFromView(float verticalFovRad, float nearM, float aspect) {
    const float f = 1.0f / std::tan(0.5f * verticalFovRad);
    glm::mat4 m(0.0f);
    m[0][0] = f / aspect;
    m[1][1] = f;
    m[3][2] = nearM;
    m[2][3] = -1.0f;
    return m;
}

// A camera's frustum on a width x height target as what projects a view-space point: its
// normalised device coordinates are ndcX = xScale * x / w + xShift and ndcY = yScale * y /
// w + yShift with w = -z_view, and the tangents of its four half-angles (render/types.h).
// Symmetric (camera.offAxis false): xScale = f / aspect, yScale = f, no shift, tanLeft =
// tanRight = aspect / f, tanBottom = tanTop = 1 / f, f = 1 / tan(fov / 2), the float
// operations of clipFromView above. Off axis: xScale = 2 / (tanLeft + tanRight) and xShift
// = (tanLeft - tanRight) / (tanLeft + tanRight), so that x / w = -tanLeft maps to -1 and
// tanRight to +1; likewise y. Float, about 2 roundings per figure. Domain: as clipFromView,
// or an off-axis camera as render/types.h requires.
struct ViewFrustum {
    float xScale = 1.0f, yScale = 1.0f, xShift = 0.0f, yShift = 0.0f;
    float tanLeft = 1.0f, tanRight = 1.0f, tanBottom = 1.0f, tanTop = 1.0f;
};
inline ViewFrustum viewFrustum(const Camera& camera, int width, int height) {
    ViewFrustum v;
    if (!camera.offAxis) {
        const float f = 1.0f / std::tan(0.5f * camera.verticalFovRad);
        const float aspect = static_cast<float>(width) / static_cast<float>(height);
        v.xScale = f / aspect;
        v.yScale = f;
        v.tanLeft = v.tanRight = aspect / f;
        v.tanBottom = v.tanTop = 1.0f / f;
        return v;
    }
    const float sx = camera.tanLeft + camera.tanRight, sy = camera.tanBottom + camera.tanTop;
    v.xScale = 2.0f / sx;
    v.yScale = 2.0f / sy;
    v.xShift = (camera.tanLeft - camera.tanRight) / sx;
    v.yShift = (camera.tanBottom - camera.tanTop) / sy;
    v.tanLeft = camera.tanLeft;
    v.tanRight = camera.tanRight;
    v.tanBottom = camera.tanBottom;
    v.tanTop = camera.tanTop;
    return v;
}

// clipFromView of `camera` on a width x height target: clipFromView(fov, near, aspect)
// above, the same bits, when it is symmetric; off axis the same matrix with the shifts in
// its third column (x_clip = xScale x - xShift z, so x_clip / w = xScale x / w + xShift).
inline glm::mat4 clipFromView(const Camera& camera, float nearM, int width, int height) {
    if (!camera.offAxis)
        return clipFromView(camera.verticalFovRad, nearM, static_cast<float>(width) / static_cast<float>(height));
    const ViewFrustum v = viewFrustum(camera, width, height);
    glm::mat4 m(0.0f);
    m[0][0] = v.xScale;
    m[1][1] = v.yScale;
    m[2][0] = -v.xShift;
    m[2][1] = -v.yShift;
    m[3][2] = nearM;
    m[2][3] = -1.0f;
    return m;
}

// Screen position in pixels of normalised device coordinates (clip x / w, clip y / w) on a
// width x height target. Exact to float rounding (two roundings per axis); total domain.
inline glm::vec2 screenFromNdc(float ndcX, float ndcY, int width, int height) {
    return {(ndcX + 1.0f) * 0.5f * static_cast<float>(width), (1.0f - ndcY) * 0.5f * static_cast<float>(height)};
}

}  // namespace skylit::render
