// The reference rasterizer of reference_rasterizer.h: per triangle, clip in double
// homogeneous space, snap, then visit every pixel centre of the bounding box and decide it
// from the definitions (edge signs, top-left rule), with barycentrics in double.
#include "reference_rasterizer.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "render/limits.h"

namespace skylit::test {

glm::mat4 clipFromRenderF(const render::Camera& camera, int width, int height) {
    const float f = 1.0f / std::tan(0.5f * camera.verticalFovRad);
    const float aspect = static_cast<float>(width) / static_cast<float>(height);
    const float nearM = std::max(camera.nearM, 1e-6f);
    glm::mat4 clipFromView(0.0f);
    clipFromView[0][0] = f / aspect;
    clipFromView[1][1] = f;
    clipFromView[3][2] = nearM;
    clipFromView[2][3] = -1.0f;
    return clipFromView * glm::mat4(camera.viewFromRender);
}

SnappedVertex vertexSnap(const glm::mat4& clipFromRender, const glm::vec3& p, int width, int height) {
    SnappedVertex s;
    s.clip = clipFromRender * glm::vec4(p, 1.0f);
    if (!(s.clip.w > 0.0f)) return s;  // behind the eye: never snapped unclipped
    const float invW = 1.0f / s.clip.w;
    const float sx = (s.clip.x * invW + 1.0f) * 0.5f * static_cast<float>(width);
    const float sy = (1.0f - s.clip.y * invW) * 0.5f * static_cast<float>(height);
    s.X = std::lrint(sx * static_cast<float>(render::kSubpixelOne));
    s.Y = std::lrint(sy * static_cast<float>(render::kSubpixelOne));
    return s;
}

namespace {

struct PolyVertex {
    double x, y, z, w;  // clip space
    RefAttrs a;
    int original;  // index 0..2 of the input vertex, or -1 if made by clipping
};

struct ScreenVertex {
    std::int64_t X, Y;  // 24.8 fixed point
    double w;
    RefAttrs a;
};

// cross(b - a, p - a) in y-down fixed-point screen space: exact in int64 for coordinates
// inside the guard band (|X| <= 2^22), and exact as a double too (< 2^53).
std::int64_t edge(const ScreenVertex& a, const ScreenVertex& b, std::int64_t px, std::int64_t py) {
    return (b.X - a.X) * (py - a.Y) - (b.Y - a.Y) * (px - a.X);
}

// Direct3D's definitions: a top edge is exactly horizontal with the triangle below it; a
// left edge is not horizontal and has the triangle's interior to its right (+x).
bool isTopOrLeft(const ScreenVertex& a, const ScreenVertex& b, const ScreenVertex& c) {
    const std::int64_t dy = b.Y - a.Y;
    if (dy == 0) return c.Y > a.Y;
    const std::int64_t s = (c.X - a.X) * dy - (c.Y - a.Y) * (b.X - a.X);  // c right of the line
    return dy > 0 ? s > 0 : s < 0;
}

// Sutherland-Hodgman against one plane, distance d(v) >= 0 inside; attributes are linear
// in clip space, so they interpolate with the same t.
template <class Dist>
std::vector<PolyVertex> clipPolygon(const std::vector<PolyVertex>& in, Dist dist) {
    std::vector<PolyVertex> out;
    for (std::size_t k = 0; k < in.size(); ++k) {
        const PolyVertex& a = in[k];
        const PolyVertex& b = in[(k + 1) % in.size()];
        const double da = dist(a), db = dist(b);
        if (da >= 0) out.push_back(a);
        if ((da >= 0) != (db >= 0)) {
            const double t = da / (da - db);
            PolyVertex r;
            r.x = a.x + t * (b.x - a.x);
            r.y = a.y + t * (b.y - a.y);
            r.z = a.z + t * (b.z - a.z);
            r.w = a.w + t * (b.w - a.w);
            for (int q = 0; q < kRefAttrs; ++q) r.a[q] = a.a[q] + t * (b.a[q] - a.a[q]);
            r.original = -1;
            out.push_back(r);
        }
    }
    return out;
}

}  // namespace

RefImage referenceRasterize(const render::Camera& camera, int width, int height,
                            const std::vector<RefTriangle>& triangles, const RefOptions& options) {
    RefImage img;
    img.width = width;
    img.height = height;
    const std::size_t npx = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
    img.owner.assign(npx, -1);
    img.count.assign(npx, 0);
    img.depth.assign(npx, 0.0);
    img.attr.assign(npx, RefAttrs{});
    img.clipBoundary.assign(npx, 0);

    const glm::mat4 clipFromRender = clipFromRenderF(camera, width, height);
    const double nearM = std::max(camera.nearM, 1e-6f);
    const double W = width, H = height, G = render::kGuardBandPx;
    const double one = static_cast<double>(render::kSubpixelOne);

    for (std::size_t t = 0; t < triangles.size(); ++t) {
        const RefTriangle& tri = triangles[t];
        SnappedVertex snapped[3];
        std::vector<PolyVertex> poly;
        bool needsClip = false;
        for (int k = 0; k < 3; ++k) {
            snapped[k] = vertexSnap(clipFromRender, tri.p[k], width, height);
            const glm::vec4& c = snapped[k].clip;
            poly.push_back({c.x, c.y, c.z, c.w, tri.attr[k], k});
            const double w = c.w;
            if (!(w >= nearM)) {
                needsClip = true;
                continue;
            }
            const double sx = (c.x / w + 1.0) * 0.5 * W, sy = (1.0 - c.y / w) * 0.5 * H;
            if (sx < -G || sx > G || sy < -G || sy > G) needsClip = true;
        }
        if (needsClip) {
            // Screen x >= -G  <=>  x/w >= -2G/W - 1, and so on: planes in clip space.
            poly = clipPolygon(poly, [&](const PolyVertex& v) { return v.w - nearM; });
            poly = clipPolygon(poly, [&](const PolyVertex& v) { return v.x + (2 * G / W + 1) * v.w; });
            poly = clipPolygon(poly, [&](const PolyVertex& v) { return (2 * G / W - 1) * v.w - v.x; });
            poly = clipPolygon(poly, [&](const PolyVertex& v) { return (2 * G / H - 1) * v.w + v.y; });
            poly = clipPolygon(poly, [&](const PolyVertex& v) { return (2 * G / H + 1) * v.w - v.y; });
            if (poly.size() < 3) continue;
            ++img.clippedTriangles;
        }
        std::vector<ScreenVertex> sv;
        for (const PolyVertex& v : poly) {
            ScreenVertex s;
            if (v.original >= 0) {
                s.X = snapped[v.original].X;
                s.Y = snapped[v.original].Y;
            } else {
                const double sx = std::clamp((v.x / v.w + 1.0) * 0.5 * W, -G, G);
                const double sy = std::clamp((1.0 - v.y / v.w) * 0.5 * H, -G, G);
                s.X = std::lrint(sx * one);
                s.Y = std::lrint(sy * one);
            }
            s.w = v.w;
            s.a = v.a;
            sv.push_back(s);
        }
        if (needsClip) {
            // Flag centres near any edge of the clipped polygon (see kClipBandPx).
            std::int64_t lo[2] = {sv[0].X, sv[0].Y}, hi[2] = {sv[0].X, sv[0].Y};
            for (const ScreenVertex& s : sv) {
                lo[0] = std::min(lo[0], s.X), lo[1] = std::min(lo[1], s.Y);
                hi[0] = std::max(hi[0], s.X), hi[1] = std::max(hi[1], s.Y);
            }
            const int x0 = std::max(0, static_cast<int>(std::floor(static_cast<double>(lo[0]) / one)) - 1);
            const int x1 = std::min(width - 1, static_cast<int>(std::ceil(static_cast<double>(hi[0]) / one)) + 1);
            const int y0 = std::max(0, static_cast<int>(std::floor(static_cast<double>(lo[1]) / one)) - 1);
            const int y1 = std::min(height - 1, static_cast<int>(std::ceil(static_cast<double>(hi[1]) / one)) + 1);
            for (std::size_t k = 0; k < sv.size(); ++k) {
                const ScreenVertex& a = sv[k];
                const ScreenVertex& b = sv[(k + 1) % sv.size()];
                const double len = std::hypot(static_cast<double>(b.X - a.X), static_cast<double>(b.Y - a.Y));
                if (len == 0) continue;
                for (int j = y0; j <= y1; ++j)
                    for (int i = x0; i <= x1; ++i) {
                        const std::int64_t px = i * render::kSubpixelOne + render::kSubpixelOne / 2;
                        const std::int64_t py = j * render::kSubpixelOne + render::kSubpixelOne / 2;
                        const double d = std::abs(static_cast<double>(edge(a, b, px, py))) / len / one;
                        if (d <= kClipBandPx) img.clipBoundary[static_cast<std::size_t>(j) * width + i] = 1;
                    }
            }
        }
        // A fan over the (convex) polygon; an unclipped triangle is its own fan.
        for (std::size_t k = 1; k + 1 < sv.size(); ++k) {
            const ScreenVertex v[3] = {sv[0], sv[k], sv[k + 1]};
            const std::int64_t area = edge(v[0], v[1], v[2].X, v[2].Y);  // y-down screen
            if (area == 0) continue;                                     // degenerate
            // NDC has y up, so counter-clockwise in NDC is a negative y-down area.
            const bool front = area < 0;
            if (!front && options.cullBackFaces) continue;
            const bool topLeft[3] = {isTopOrLeft(v[0], v[1], v[2]), isTopOrLeft(v[1], v[2], v[0]),
                                     isTopOrLeft(v[2], v[0], v[1])};
            const std::int64_t minX = std::min({v[0].X, v[1].X, v[2].X}), maxX = std::max({v[0].X, v[1].X, v[2].X});
            const std::int64_t minY = std::min({v[0].Y, v[1].Y, v[2].Y}), maxY = std::max({v[0].Y, v[1].Y, v[2].Y});
            const int i0 = std::max(0, static_cast<int>(std::floor(static_cast<double>(minX) / one)) - 1);
            const int i1 = std::min(width - 1, static_cast<int>(std::ceil(static_cast<double>(maxX) / one)));
            const int j0 = std::max(0, static_cast<int>(std::floor(static_cast<double>(minY) / one)) - 1);
            const int j1 = std::min(height - 1, static_cast<int>(std::ceil(static_cast<double>(maxY) / one)));
            for (int j = j0; j <= j1; ++j) {
                for (int i = i0; i <= i1; ++i) {
                    const std::int64_t px = i * render::kSubpixelOne + render::kSubpixelOne / 2;
                    const std::int64_t py = j * render::kSubpixelOne + render::kSubpixelOne / 2;
                    // e[k]: edge from vertex k to k+1; the barycentric of the opposite vertex.
                    std::int64_t e[3];
                    bool inside = true;
                    for (int q = 0; q < 3; ++q) {
                        e[q] = edge(v[q], v[(q + 1) % 3], px, py);
                        const bool strictlyIn = area > 0 ? e[q] > 0 : e[q] < 0;
                        if (!(strictlyIn || (e[q] == 0 && topLeft[q]))) inside = false;
                    }
                    if (!inside) continue;
                    const double l0 = static_cast<double>(e[1]) / static_cast<double>(area);
                    const double l1 = static_cast<double>(e[2]) / static_cast<double>(area);
                    const double l2 = static_cast<double>(e[0]) / static_cast<double>(area);
                    const double invW = l0 / v[0].w + l1 / v[1].w + l2 / v[2].w;
                    const double z = nearM * invW;
                    const std::size_t idx = static_cast<std::size_t>(j) * width + i;
                    if (options.depthTest && !(z > img.depth[idx])) continue;
                    ++img.count[idx];
                    img.owner[idx] = static_cast<int>(t);
                    img.depth[idx] = z;
                    for (int q = 0; q < kRefAttrs; ++q) {
                        img.attr[idx][q] =
                            options.perspective
                                ? (l0 * v[0].a[q] / v[0].w + l1 * v[1].a[q] / v[1].w + l2 * v[2].a[q] / v[2].w) / invW
                                : l0 * v[0].a[q] + l1 * v[1].a[q] + l2 * v[2].a[q];
                    }
                }
            }
        }
    }
    return img;
}

glm::dvec3 blinnPhongRef(const glm::dvec3& n, const glm::dvec3& towardEye, const glm::dvec3& towardLight,
                         const glm::dvec3& lightColour, const scene::Material& m, double ambient) {
    const glm::dvec3 c(m.colour);
    const double diffuse = m.ambient * ambient;
    const glm::dvec3 d = glm::dvec3(diffuse) +
                         double(m.diffuse) * std::max(glm::dot(n, towardLight), 0.0) * lightColour;
    const glm::dvec3 sum = towardLight + towardEye;
    const double len = glm::length(sum);
    glm::dvec3 spec(0.0);
    if (len > 0) {
        const double fade = std::min(len / 1e-3, 1.0);
        spec = double(m.specular) * fade * std::pow(std::max(glm::dot(n, sum / len), 0.0), double(m.shininess)) *
               lightColour;
    }
    return c * d + spec;
}

render::FrameDesc framePerTriangle(const render::Camera& camera, const std::vector<RefTriangle>& triangles,
                                   const std::vector<std::array<glm::vec3, 3>>& normals, render::ShadingMode mode,
                                   std::vector<scene::TriangleMesh>& meshes) {
    meshes.assign(triangles.size(), {});
    render::FrameDesc frame;
    frame.camera = camera;
    frame.lights.push_back({glm::normalize(glm::vec3(-1.0f, 1.0f, 2.0f)), glm::vec3(1.0f), 1.0f});
    for (std::size_t t = 0; t < triangles.size(); ++t) {
        scene::TriangleMesh& m = meshes[t];
        m.name = "tri" + std::to_string(t);
        for (int k = 0; k < 3; ++k) {
            m.positions.push_back(triangles[t].p[k]);
            m.normals.push_back(normals.empty() ? glm::vec3(0, 0, 1) : normals[t][static_cast<std::size_t>(k)]);
            m.indices.push_back(static_cast<std::uint32_t>(k));
        }
        render::DrawItem item;
        item.mesh = &m;
        item.mode = mode;
        item.id = static_cast<std::uint32_t>(t);
        frame.items.push_back(item);
    }
    return frame;
}

}  // namespace skylit::test
