// A slow, obviously correct reference rasterizer (tinyrenderer-shaped) that the fast
// renderer is held to. It follows the conventions of render/ (types.h, limits.h) and
// nothing else of its code: a pinhole camera at the render-frame origin looking down -Z of
// viewFromRender, vertical field of view, pixel centres at (i + 1/2, j + 1/2) with row 0 at
// the top, counter-clockwise-in-NDC front faces, the top-left fill rule, reversed-Z depth
// near/w, and vertices snapped to 1/256 px. Per pixel it loops over every triangle, tests
// the pixel centre against the three edges and computes barycentrics in double.
//
// The one place it follows the fast path's arithmetic is the vertex snap: a triangle *is*
// its snapped vertices (limits.h), so to compare coverage exactly both rasterizers must
// start from the same ones; vertexSnap() computes clip coordinates and the 24.8 fixed-point
// position with the same float operations as Renderer's finishVertex. Everything after the
// snap (clipping, edge tests, fill rule, barycentrics, perspective division, depth) is
// double, written from the definitions.
//
// Clipping: triangles with a vertex behind the near plane or beyond the guard band are
// clipped in homogeneous space in double (the fast path clips in float), so the vertices
// that clipping makes can differ from the fast path's by rounding. Pixels whose centre lies
// within kClipBandPx of an edge of a clipped polygon are flagged in `clipBoundary`; the
// tests compare those with that tolerance and every other pixel exactly.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "render/renderer.h"
#include "render/types.h"

namespace skylit::test {

inline constexpr int kRefAttrs = 6;
using RefAttrs = std::array<double, kRefAttrs>;

// Pixels whose centre is this close (in pixels) to an edge of a clipped polygon may be
// decided differently by the float clipper: float clip points are off by ~1e-7 of their
// coordinate (< 0.002 px at the 16384 px guard band) plus one 1/256 px snap step, so 1/16
// px is a generous bound that a real hole (a missed or doubled span) still exceeds.
inline constexpr double kClipBandPx = 1.0 / 16.0;

struct RefTriangle {
    glm::vec3 p[3];  // render frame (the fast path gets them with renderFromObject = I)
    RefAttrs attr[3]{};
};

struct RefOptions {
    bool cullBackFaces = true;
    bool depthTest = false;   // false: the last triangle in submission order wins
    bool perspective = true;  // perspective-correct attributes, else affine in screen space
};

struct RefImage {
    int width = 0, height = 0;
    std::vector<int> owner;                  // index of the triangle that wrote the pixel, -1 if none
    std::vector<int> count;                  // fragments written (every covering front/allowed face)
    std::vector<double> depth;               // near/w of the owner's fragment, 0 if none
    std::vector<RefAttrs> attr;              // the owner's interpolated attributes
    std::vector<std::uint8_t> clipBoundary;  // 1: within kClipBandPx of a clipped polygon's edge
    int clippedTriangles = 0;
};

// clipFromRender as the renderer builds it (float): x_clip = f/aspect x, y_clip = f y,
// z_clip = near, w = -z_view, with f = 1/tan(fov/2).
glm::mat4 clipFromRenderF(const render::Camera& camera, int width, int height);

struct SnappedVertex {
    glm::vec4 clip;             // float clip coordinates, as the fast path computes them
    std::int64_t X = 0, Y = 0;  // 24.8 fixed point (valid when w >= near)
};
SnappedVertex vertexSnap(const glm::mat4& clipFromRender, const glm::vec3& p, int width, int height);

RefImage referenceRasterize(const render::Camera& camera, int width, int height,
                            const std::vector<RefTriangle>& triangles, const RefOptions& options);

// Blinn-Phong in double from the definition in docs/bench-scenes.md (one light, white unless
// given): C*(ka*A + kd*max(n.L,0)*Ic) + ks*w*max(n.H,0)^s*Ic, H = normalize(L + V), with the
// renderer's documented fade w = min(|L+V| / 1e-3, 1) where L = -V.
glm::dvec3 blinnPhongRef(const glm::dvec3& n, const glm::dvec3& towardEye, const glm::dvec3& towardLight,
                         const glm::dvec3& lightColour, const scene::Material& m, double ambient);

// Renders `triangles` with the fast renderer, one DrawItem (and one 3-vertex mesh) per
// triangle with id = its index and renderFromObject = I, all in `mode`, with vertex
// normals from `normals` (or +Z if empty). `meshes` keeps the meshes alive.
render::FrameDesc framePerTriangle(const render::Camera& camera, const std::vector<RefTriangle>& triangles,
                                   const std::vector<std::array<glm::vec3, 3>>& normals, render::ShadingMode mode,
                                   std::vector<scene::TriangleMesh>& meshes);

}  // namespace skylit::test
