// Watertightness: closed meshes rendered with the fragment-count plane. Along any ray a
// closed surface is entered as often as it is left, so with culling and depth test off
// every pixel gets an even count, and with back faces culled (depth test off) exactly half
// of it; for a convex mesh that is 0 or 2, and 0 or 1. A hole shows up as an odd count, a
// double hit on a shared edge as a count too high. Cases: the docs/bench-scenes.md UV sphere, a
// randomly rotated and radially jittered (non-convex) one, one at many random sub-pixel
// offsets, a camera inside a closed box whose walls cross the near plane and reach far
// beyond the guard band, and a sphere cut by the near plane (against the reference).
#include <gtest/gtest.h>

#include <random>

#include <glm/gtc/matrix_transform.hpp>

#include "reference_rasterizer.h"
#include "render/renderer.h"
#include "render_test_util.h"
#include "scene/mesh.h"

namespace skylit::test {
namespace {

using render::RenderOptions;
using render::RenderTarget;

std::uint64_t gLastClipped = 0;  // triangles the last counts() call clipped

std::vector<std::uint8_t> counts(const scene::TriangleMesh& mesh, const glm::mat4& renderFromObject, bool cull, int w,
                                 int h, const render::Camera& cam = {}) {
    RenderOptions opt;
    opt.threads = 2;
    opt.cullBackFaces = cull;
    opt.depthTest = false;
    opt.writeCoverageCount = true;
    render::Renderer r(opt);
    render::FrameDesc f;
    f.camera = cam;
    render::DrawItem item;
    item.mesh = &mesh;
    item.renderFromObject = renderFromObject;
    item.mode = render::ShadingMode::Flat;
    f.items.push_back(item);
    RenderTarget t;
    gLastClipped = r.render(f, w, h, t).trianglesClipped;
    return t.coverageCount;
}

// Every pixel: count without culling is even, and culling keeps exactly half of it.
// Returns the number of pixels covered (count > 0).
int expectClosed(const scene::TriangleMesh& mesh, const glm::mat4& m, int w, int h, int maxOff,
                 const render::Camera& cam = {}) {
    const auto all = counts(mesh, m, false, w, h, cam);
    const auto front = counts(mesh, m, true, w, h, cam);
    int covered = 0, bad = 0;
    for (std::size_t i = 0; i < all.size(); ++i) {
        const bool ok = all[i] % 2 == 0 && front[i] * 2 == all[i] && all[i] <= maxOff;
        if (!ok && ++bad <= 5) {
            ADD_FAILURE() << "pixel (" << i % static_cast<std::size_t>(w) << ", " << i / static_cast<std::size_t>(w)
                          << "): " << int(all[i]) << " fragments without culling, " << int(front[i]) << " with";
        }
        covered += all[i] > 0;
    }
    return covered;
}

TEST(Watertight, UvSphereCoversEachPixelOnceFrontAndOnceBack) {
    for (auto [stacks, slices] : {std::pair{3, 4}, {6, 16}, {21, 40}, {64, 127}}) {
        const scene::TriangleMesh sphere = scene::makeUvSphere(stacks, slices);
        const glm::mat4 m = glm::translate(glm::mat4(1.0f), glm::vec3(0.1f, -0.05f, -3.0f));
        const int covered = expectClosed(sphere, m, 200, 150, 2);
        EXPECT_GT(covered, 3000) << stacks << "x" << slices;  // the sphere is on screen
    }
}

TEST(Watertight, RotatedJitteredSphereAtSubpixelOffsets) {
    scene::TriangleMesh sphere = scene::makeUvSphere(21, 40);
    std::mt19937 rng(42);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    // Radial jitter keeps the mesh closed (shared vertices move together) but non-convex.
    for (auto& p : sphere.positions) p *= 1.0f + 0.08f * u(rng);
    for (int k = 0; k < 40; ++k) {
        // Offsets of a fraction of a pixel at 3 m (one pixel is ~9 mm here).
        const glm::vec3 offset(0.009f * u(rng), 0.009f * u(rng), -3.0f + 0.01f * u(rng));
        glm::mat4 m = glm::translate(glm::mat4(1.0f), offset);
        m = glm::rotate(m, 3.0f * u(rng), glm::normalize(glm::vec3(u(rng), u(rng), u(rng)) + glm::vec3(0.01f)));
        expectClosed(sphere, m, 160, 120, 16);  // spiky: up to ~10 crossings
    }
}

// A closed box made of n x n quads per face, wound so that its faces point inward.
scene::TriangleMesh inwardBox(float half, int n) {
    scene::TriangleMesh m;
    m.name = "box";
    for (int axis = 0; axis < 3; ++axis) {
        for (float side : {-1.0f, 1.0f}) {
            const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
            const auto base = static_cast<std::uint32_t>(m.positions.size());
            for (int j = 0; j <= n; ++j)
                for (int i = 0; i <= n; ++i) {
                    glm::vec3 p(0.0f);
                    p[axis] = side * half;
                    p[a1] = half * (2.0f * static_cast<float>(i) / static_cast<float>(n) - 1.0f);
                    p[a2] = half * (2.0f * static_cast<float>(j) / static_cast<float>(n) - 1.0f);
                    m.positions.push_back(p);
                    glm::vec3 nrm(0.0f);
                    nrm[axis] = -side;
                    m.normals.push_back(nrm);
                }
            auto at = [&](int i, int j) { return base + static_cast<std::uint32_t>(j * (n + 1) + i); };
            for (int j = 0; j < n; ++j)
                for (int i = 0; i < n; ++i) {
                    std::uint32_t q[4] = {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)};
                    // (a1, a2, axis) is right-handed, so (i, j) counter-clockwise faces
                    // +axis; the inward face of the +side wall needs the other winding.
                    if (side > 0) std::swap(q[1], q[3]);
                    for (std::uint32_t k : {q[0], q[1], q[2], q[0], q[2], q[3]}) m.indices.push_back(k);
                }
        }
    }
    return m;
}

// The eye inside a closed box, close to walls and corners: every ray leaves the box exactly
// once. The walls near the eye cross the near plane and project far beyond the guard band,
// so this holds the clipper's shared-edge rule to watertightness.
TEST(Watertight, InsideClosedBoxEveryPixelExactlyOnceThroughNearPlaneAndGuardBand) {
    const scene::TriangleMesh box = inwardBox(50.0f, 6);
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    std::uint64_t clipped = 0;
    for (int k = 0; k < 24; ++k) {
        render::Camera cam;
        cam.viewFromRender = viewLookingAlong(glm::normalize(glm::vec3(u(rng), u(rng), u(rng))));
        cam.nearM = k % 2 ? 0.001f : 0.1f;
        // Eye inside the box, close to a wall (and a corner on k % 4 == 1), but farther
        // than 1.2 near from it: nearer, the near plane would rightly cut the wall away
        // (the frustum's near corners are 1.14 near from the eye at this field of view).
        glm::vec3 eye(u(rng) * 40.0f, u(rng) * 40.0f, u(rng) * 40.0f);
        const float gap = 1.2f * cam.nearM + 0.5f * (u(rng) + 1.0f) * (k % 3 ? 0.05f : 1.0f);
        eye[k % 3] = (k % 2 ? -1.0f : 1.0f) * (50.0f - gap);
        if (k % 4 == 1) eye[(k + 1) % 3] = 49.5f;
        const glm::mat4 m = glm::translate(glm::mat4(1.0f), -eye);
        for (bool cull : {false, true}) {
            const auto c = counts(box, m, cull, 96, 72, cam);
            clipped += gLastClipped;
            int bad = 0;
            for (std::size_t i = 0; i < c.size(); ++i) {
                if (c[i] != 1 && ++bad <= 3) {
                    ADD_FAILURE() << "view " << k << " cull " << cull << " pixel " << i << ": " << int(c[i]);
                }
            }
        }
    }
    EXPECT_GT(clipped, 48u);  // walls behind the eye and beyond the band were clipped
}

// A sphere cut by the near plane is no longer closed on screen: inside the cut the front is
// gone and the count is 1. The reference decides which pixels; they must match exactly away
// from the clipped edges (kClipBandPx), and no pixel may exceed 2.
TEST(Watertight, SphereThroughNearPlaneMatchesReference) {
    const scene::TriangleMesh sphere = scene::makeUvSphere(21, 40);
    render::Camera cam;
    cam.nearM = 1.45f;
    cam.verticalFovRad = 1.2f;
    const glm::mat4 m = glm::translate(glm::mat4(1.0f), glm::vec3(0.6f, 0.3f, -2.2f));
    std::vector<RefTriangle> tris;
    for (std::size_t t = 0; t < sphere.triangleCount(); ++t) {
        RefTriangle tri;
        for (int k = 0; k < 3; ++k)
            tri.p[k] = glm::vec3(
                m * glm::vec4(sphere.positions[sphere.indices[3 * t + static_cast<std::size_t>(k)]], 1.0f));
        tris.push_back(tri);
    }
    const int w = 120, h = 90;
    for (bool cull : {false, true}) {
        const RefImage ref = referenceRasterize(cam, w, h, tris, {cull, false, true});
        // The fast path gets the same float render-frame positions (identity transform).
        scene::TriangleMesh placed = sphere;
        for (auto& p : placed.positions) p = glm::vec3(m * glm::vec4(p, 1.0f));
        const auto c = counts(placed, glm::mat4(1.0f), cull, w, h, cam);
        int ones = 0, mismatches = 0;
        for (std::size_t i = 0; i < c.size(); ++i) {
            EXPECT_LE(c[i], 2);
            ones += c[i] == 1;
            if (!ref.clipBoundary[i] && c[i] != ref.count[i]) ++mismatches;
        }
        EXPECT_EQ(mismatches, 0) << "cull " << cull;
        EXPECT_GT(ones, 100);
        EXPECT_GT(ref.clippedTriangles, 10);
    }
}

}  // namespace
}  // namespace skylit::test
