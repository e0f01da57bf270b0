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

// Screen position in pixels of normalised device coordinates (clip x / w, clip y / w) on a
// width x height target. Exact to float rounding (two roundings per axis); total domain.
inline glm::vec2 screenFromNdc(float ndcX, float ndcY, int width, int height) {
    return {(ndcX + 1.0f) * 0.5f * static_cast<float>(width), (1.0f - ndcY) * 0.5f * static_cast<float>(height)};
}

}  // namespace skylit::render
