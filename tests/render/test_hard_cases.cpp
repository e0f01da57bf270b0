// Hard cases of the renderer (docs/architecture.md): the half vector along each axis and
// within 1e-7 of -Z; L = -V exactly and nearly (no NaN, and the highlight fades smoothly);
// zero, NaN and infinite normals in a mesh handed to render (taken as facing the viewer);
// degenerate and sliver triangles; triangles through the near plane; huge triangles;
// targets of 1x1 and 4096x4096; and the bad arguments render rejects.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <optional>

#include <glm/gtc/matrix_transform.hpp>

#include "base/error.h"
#include "render/limits.h"
#include "render/renderer.h"
#include "render_test_util.h"
#include "scene/mesh.h"

namespace skylit::test {
namespace {

using render::RenderOptions;
using render::RenderTarget;
using render::ShadingMode;

struct Shot {
    RenderTarget target;
    int covered = 0;
};

// One sphere (radius 1, docs/bench-scenes.md material) at `centre` in the render frame, seen by a
// camera looking at it, lit from `towardLight`.
Shot shootSphere(const scene::TriangleMesh& mesh, const glm::vec3& centre, const glm::vec3& towardLight,
                 ShadingMode mode, int w = 96, int h = 96, float ks = 0.6f) {
    RenderOptions opt;
    opt.threads = 2;
    opt.writeObjectId = true;
    render::Renderer r(opt);
    render::FrameDesc f;
    f.camera.viewFromRender = viewLookingAlong(glm::normalize(centre));
    f.lights.push_back({towardLight, glm::vec3(1.0f), 1.0f});
    render::DrawItem item;
    item.mesh = &mesh;
    item.renderFromObject = glm::translate(glm::mat4(1.0f), centre);
    item.material = benchMaterial();
    item.material.specular = ks;
    item.mode = mode;
    f.items.push_back(item);
    Shot s;
    r.render(f, w, h, s.target);
    for (std::size_t i = 0; i < s.target.depth.size(); ++i) {
        EXPECT_TRUE(std::isfinite(s.target.depth[i]) && s.target.depth[i] >= 0.0f && s.target.depth[i] <= 1.0f)
            << "pixel " << i << " depth " << s.target.depth[i];
        s.covered += s.target.objectId[i] != RenderTarget::kNoObject;
    }
    return s;
}

std::vector<std::uint8_t> coveredMask(const RenderTarget& t) {
    std::vector<std::uint8_t> m(t.objectId.size());
    for (std::size_t i = 0; i < m.size(); ++i) m[i] = t.objectId[i] != RenderTarget::kNoObject;
    return m;
}

// H along +-X, +-Y, +-Z and within 1e-7 of -Z: L and V at 40 degrees either side of H, the
// object placed along V. Every mode renders finite depth over the sphere, and the corrected
// light texture stays within 12 (0-255 units, max over covered pixels) of per-pixel Phong:
// a frame that failed to take H to the texture centre would move the highlight and miss by
// far more (the highlight peaks at ~150 above the body colour).
TEST(HardCases, HalfVectorAlongEachAxisAndNearMinusZ) {
    const scene::TriangleMesh mesh = scene::makeUvSphere(21, 40);
    const glm::vec3 hs[] = {{1, 0, 0},
                            {-1, 0, 0},
                            {0, 1, 0},
                            {0, -1, 0},
                            {0, 0, 1},
                            {0, 0, -1},
                            glm::normalize(glm::vec3(1e-7f, 0, -1)),
                            glm::normalize(glm::vec3(0, -1e-7f, -1))};
    const float theta = 0.6981317f;
    for (const glm::vec3& hh : hs) {
        const glm::vec3 perp = glm::normalize(
            glm::cross(hh, std::abs(hh.x) < 0.5f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0)));
        const glm::vec3 v = std::cos(theta) * hh + std::sin(theta) * perp;
        const glm::vec3 l = std::cos(theta) * hh - std::sin(theta) * perp;
        const glm::vec3 centre = -4.0f * v;
        const Shot phong = shootSphere(mesh, centre, l, ShadingMode::Phong);
        EXPECT_GT(phong.covered, 1500);
        for (ShadingMode mode : render::kAllModes) {
            const Shot s = shootSphere(mesh, centre, l, mode);
            EXPECT_EQ(s.covered, phong.covered) << render::toString(mode);  // one geometry path
            if (mode == ShadingMode::LightTexSplit) {
                EXPECT_LE(maxChannelDiff(phong.target.colour, s.target.colour, coveredMask(phong.target)), 12)
                    << "H " << hh.x << " " << hh.y << " " << hh.z;
            }
        }
    }
}

// L = -V exactly, then turned away from -V in steps of 2.5e-5 rad through the fade region
// (|L+V| < 1e-3). Nothing is NaN, at L = -V exactly the object-frame modes have no
// specular term at all, and successive images differ by at most 6 (0-255 units): the fade
// ramps the weight by 0.025 per step, 0.025 * ks * 255 = 3.8, plus rounding.
TEST(HardCases, LightOppositeViewFadesSmoothly) {
    const scene::TriangleMesh mesh = scene::makeUvSphere(21, 40);
    const glm::vec3 centre(0.0f, 0.0f, -4.0f);  // V = +Z at the object's centre
    for (ShadingMode mode : {ShadingMode::Phong, ShadingMode::LightTexSplit, ShadingMode::Gouraud}) {
        std::vector<std::uint32_t> prev;
        int worstStep = 0;
        for (int k = 0; k <= 80; ++k) {
            const float d = 2.5e-5f * static_cast<float>(k);
            const glm::vec3 l(0.0f, std::sin(d), -std::cos(d));
            const Shot s = shootSphere(mesh, centre, l, mode, 64, 64);
            if (k == 0 && mode == ShadingMode::LightTexSplit) {
                const Shot noSpec = shootSphere(mesh, centre, l, mode, 64, 64, 0.0f);
                EXPECT_LE(maxChannelDiff(s.target.colour, noSpec.target.colour), 1);
            }
            if (!prev.empty()) worstStep = std::max(worstStep, maxChannelDiff(prev, s.target.colour));
            prev = s.target.colour;
        }
        EXPECT_LE(worstStep, 6) << render::toString(mode);
    }
    // The faithful mode and flat too: finite depth (checked in shootSphere) at exactly -V.
    for (ShadingMode mode : {ShadingMode::LightTex, ShadingMode::Flat}) shootSphere(mesh, centre, {0, 0, -1}, mode);
}

// Zero, NaN and infinite normals (possible in meshes that do not come through scene's
// loaders, which repair them) are taken as facing the viewer: the image equals that of the
// same mesh with those normals replaced by the direction toward the eye, within 1 unit.
TEST(HardCases, ZeroNanAndInfiniteNormalsAreTakenAsFacingTheViewer) {
    const scene::TriangleMesh good = scene::makeUvSphere(21, 40);
    scene::TriangleMesh bad = good, fixed = good;
    const glm::vec3 centre(0.2f, -0.1f, -3.5f);
    const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
    int k = 0;
    for (std::size_t i = 100; i < 500; i += 7, ++k) {
        bad.normals[i] = k % 3 == 0 ? glm::vec3(0.0f) : (k % 3 == 1 ? glm::vec3(nan, 0, 0) : glm::vec3(0, inf, 0));
        fixed.normals[i] = glm::normalize(-(good.positions[i] + centre));
    }
    for (ShadingMode mode : render::kAllModes) {
        RenderOptions opt;
        opt.writeObjectId = true;
        render::Renderer r(opt);
        render::FrameDesc f = rowOfMeshes(bad, 1, mode);
        f.items[0].renderFromObject = glm::translate(glm::mat4(1.0f), centre);
        RenderTarget tb, tf;
        r.render(f, 96, 96, tb);
        f.items[0].mesh = &fixed;
        r.render(f, 96, 96, tf);
        EXPECT_LE(maxChannelDiff(tb.colour, tf.colour), 1) << render::toString(mode);
        EXPECT_TRUE(tb.objectId == tf.objectId);
    }
}

// Degenerate triangles (repeated vertices, exactly collinear) draw nothing in any mode;
// slivers thinner than a pixel draw at most a few pixels and nothing non-finite.
TEST(HardCases, DegenerateAndSliverTriangles) {
    scene::TriangleMesh m;
    m.name = "degenerate";
    const glm::vec3 a(-0.5f, -0.2f, -3.0f), b(0.6f, 0.3f, -3.5f);
    for (int i = 0; i < 20; ++i) {
        const float t = static_cast<float>(i) / 20.0f;
        const auto base = static_cast<std::uint32_t>(m.positions.size());
        m.positions.insert(m.positions.end(), {a, b, a + 0.5f * (b - a) * t, a, a, a});
        m.normals.insert(m.normals.end(), 6, glm::vec3(0, 0, 1));
        for (std::uint32_t q = 0; q < 6; ++q) m.indices.push_back(base + q);
    }
    for (ShadingMode mode : render::kAllModes) {
        for (bool cull : {true, false}) {
            RenderOptions opt;
            opt.cullBackFaces = cull;
            opt.writeCoverageCount = true;
            render::Renderer r(opt);
            render::FrameDesc f = rowOfMeshes(m, 1, mode);
            f.items[0].renderFromObject = glm::mat4(1.0f);
            RenderTarget t;
            r.render(f, 128, 96, t);
            EXPECT_EQ(r.lastStats().pixelsShaded, 0u) << render::toString(mode);
            for (auto c : t.coverageCount) ASSERT_EQ(c, 0);
        }
    }
    // Slivers: 1/100 px wide, 300 px long, in every mode.
    scene::TriangleMesh s;
    s.name = "slivers";
    for (int i = 0; i < 50; ++i) {
        const float y = -0.5f + 0.02f * static_cast<float>(i);
        const auto base = static_cast<std::uint32_t>(s.positions.size());
        s.positions.insert(s.positions.end(), {{-1.5f, y, -3.0f}, {1.5f, y + 0.0001f, -3.0f}, {1.5f, y, -3.0f}});
        s.normals.insert(s.normals.end(), {{0, 0, 1}, {0, 1, 0}, {1, 0, 0}});
        for (std::uint32_t q = 0; q < 3; ++q) s.indices.push_back(base + q);
    }
    for (ShadingMode mode : render::kAllModes) {
        RenderOptions opt;
        opt.cullBackFaces = false;
        render::Renderer r(opt);
        render::FrameDesc f = rowOfMeshes(s, 1, mode);
        f.items[0].renderFromObject = glm::mat4(1.0f);
        RenderTarget t;
        r.render(f, 128, 96, t);
        EXPECT_LT(r.lastStats().pixelsShaded, 50u * 130u) << render::toString(mode);
        for (float d : t.depth) ASSERT_TRUE(std::isfinite(d));
    }
}

// A quad 20 km across through (0, 0, -1) (vertices ~10^6 px off screen, far beyond the
// 16384 px guard band), tilted so that its top corners lie at z = zTop: in front, on the
// eye plane (w = 0), and behind the eye. Every view ray still meets it in front, so every
// pixel is covered exactly once, with finite depth in (0, 1] (reversed-Z), in every mode.
TEST(HardCases, HugeTrianglesAndTrianglesThroughTheNearPlane) {
    for (float zTop : {-1.0f, 0.0f, 0.5f}) {
        const float zBottom = -2.0f - zTop;
        scene::TriangleMesh q;
        q.name = "quad";
        q.positions = {{-1e4f, -1e4f, zBottom}, {1e4f, -1e4f, zBottom}, {1e4f, 1e4f, zTop}, {-1e4f, 1e4f, zTop}};
        q.normals.assign(4, glm::normalize(glm::vec3(0.1f, 0.2f, 1.0f)));
        q.indices = {0, 1, 2, 0, 2, 3};
        for (ShadingMode mode : render::kAllModes) {
            RenderOptions opt;
            opt.writeCoverageCount = true;
            render::Renderer r(opt);
            render::FrameDesc f = rowOfMeshes(q, 1, mode);
            f.items[0].renderFromObject = glm::mat4(1.0f);
            RenderTarget t;
            r.render(f, 160, 120, t);
            int wrong = 0;
            for (std::size_t i = 0; i < t.depth.size(); ++i) {
                wrong += t.coverageCount[i] != 1;
                ASSERT_TRUE(std::isfinite(t.depth[i]) && t.depth[i] > 0.0f && t.depth[i] <= 1.0f)
                    << t.depth[i] << " pixel " << i << " " << render::toString(mode) << " zTop " << zTop;
            }
            EXPECT_EQ(wrong, 0) << render::toString(mode) << " zTop " << zTop;
            EXPECT_GT(r.lastStats().trianglesClipped, 0u);
        }
    }
}

TEST(HardCases, OneByOneTarget) {
    const scene::TriangleMesh mesh = scene::makeUvSphere(21, 40);
    for (ShadingMode mode : render::kAllModes) {
        const Shot s = shootSphere(mesh, {0, 0, -4}, glm::normalize(glm::vec3(-1, 1, 2)), mode, 1, 1);
        EXPECT_EQ(s.covered, 1);
        EXPECT_GT(s.target.depth[0], 0.0f);
    }
}

// 4096 x 4096, one sphere, flat: the covered area equals the projected disc's (a sphere of
// radius 1 at distance D on the axis projects to a circle of radius f/sqrt(D^2-1) in NDC)
// within 1 % (the tessellation's polygon is slightly inside the circle).
TEST(HardCases, LargeTarget4096) {
    const scene::TriangleMesh mesh = scene::makeUvSphere(64, 127);
    RenderOptions opt;
    opt.writeCoverageCount = true;
    render::Renderer r(opt);
    render::FrameDesc f = rowOfMeshes(mesh, 1, ShadingMode::Flat);
    const float dist = 4.0f;
    f.items[0].renderFromObject = glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, -dist));
    RenderTarget t;
    r.render(f, 4096, 4096, t);
    std::uint64_t covered = 0;
    for (auto c : t.coverageCount) {
        ASSERT_LE(c, 1);
        covered += c;
    }
    const double fy = 1.0 / std::tan(0.5 * f.camera.verticalFovRad);
    const double rPx = fy / std::sqrt(dist * dist - 1.0) * 2048.0;
    const double want = 3.14159265358979 * rPx * rPx;
    EXPECT_NEAR(static_cast<double>(covered) / want, 1.0, 0.01);
}

TEST(HardCases, BadArgumentsThrow) {
    const scene::TriangleMesh mesh = scene::makeUvSphere(3, 4);
    render::Renderer r;
    RenderTarget t;
    const render::FrameDesc f = rowOfMeshes(mesh, 1, ShadingMode::Flat);
    for (auto [w, h] :
         {std::pair{0, 10}, {10, 0}, {-1, 10}, {render::kMaxTargetPx + 1, 10}, {10, render::kMaxTargetPx + 1}}) {
        EXPECT_THROW(r.render(f, w, h, t), skylit::InputError) << w << "x" << h;
    }
    EXPECT_NO_THROW(r.render(f, render::kMaxTargetPx, 1, t));
    render::FrameDesc lights = f;
    lights.lights.assign(render::kMaxLights + 1, f.lights[0]);
    EXPECT_THROW(r.render(lights, 8, 8, t), skylit::InputError);
    render::FrameDesc null = f;
    null.items[0].mesh = nullptr;
    EXPECT_THROW(r.render(null, 8, 8, t), skylit::InputError);
    scene::TriangleMesh broken = mesh;
    broken.normals.pop_back();
    render::FrameDesc inconsistent = f;
    inconsistent.items[0].mesh = &broken;
    EXPECT_THROW(r.render(inconsistent, 8, 8, t), skylit::InputError);
}

}  // namespace
}  // namespace skylit::test

namespace {
skylit::render::RenderOptions oneThread() {
    skylit::render::RenderOptions o;
    o.threads = 1;
    return o;
}
// One object at the render origin, lit from +Z, no ground.
skylit::render::FrameDesc oneItemFrame(const skylit::scene::TriangleMesh& mesh, skylit::render::ShadingMode mode) {
    skylit::render::FrameDesc f;
    f.lights.push_back({glm::vec3(0.0f, 0.0f, 1.0f), glm::vec3(1.0f), 1.0f});
    skylit::render::DrawItem item;
    item.mesh = &mesh;
    item.mode = mode;
    f.items.push_back(item);
    return f;
}
}  // namespace

// Pins the stale-bounds bug: the cull cached bounding spheres by mesh address only, so a
// mesh whose positions were replaced (moved from behind the eye to in front) stayed culled.
// The mesh has no id (0), so its sphere is measured every frame.
TEST(HardCases, ReplacedMeshPositionsAreCulledAfresh) {
    using namespace skylit;
    scene::TriangleMesh mesh = scene::makeUvSphere(6, 16);
    for (auto& p : mesh.positions) p.z += 10.0f;  // behind the eye (the camera looks down -Z)
    render::Renderer r(oneThread());
    render::FrameDesc f = oneItemFrame(mesh, render::ShadingMode::Gouraud);
    render::RenderTarget t;
    EXPECT_EQ(r.render(f, 64, 48, t).objectsCulled, 1u);
    std::vector<glm::vec3> moved = mesh.positions;
    for (auto& p : moved) p.z -= 20.0f;  // now 10 m in front
    mesh.positions = std::move(moved);
    EXPECT_EQ(r.render(f, 64, 48, t).objectsDrawn, 1u);
    // Id 0 is not cached at all, so even an edit in place is seen.
    for (auto& p : mesh.positions) p.z += 20.0f;
    EXPECT_EQ(r.render(f, 64, 48, t).objectsCulled, 1u);
}

// Two meshes made one after the other in the same storage, the second from the first's
// positions buffer: same address, same positions pointer, same count. A cache keyed by
// those drew the second with the first's bounding sphere (here: behind the eye, so culled);
// keyed by mesh id, the renderer measures the second afresh and draws it as a new renderer
// would.
TEST(HardCases, AMeshMadeWhereAnotherWasFreedIsDrawnAsItself) {
    using namespace skylit;
    std::optional<scene::TriangleMesh> slot(scene::makeUvSphere(6, 16));
    for (auto& p : slot->positions) p.z += 10.0f;  // behind the eye (the camera looks down -Z)
    scene::assignMeshId(*slot);
    render::Renderer r(oneThread());
    render::FrameDesc f = oneItemFrame(*slot, render::ShadingMode::LightTexSplit);
    render::RenderTarget t;
    ASSERT_EQ(r.render(f, 64, 48, t).objectsCulled, 1u);

    const scene::TriangleMesh* const address = &*slot;
    const std::uint64_t firstId = slot->id;
    std::vector<glm::vec3> positions = std::move(slot->positions);
    const glm::vec3* const buffer = positions.data();
    slot.reset();
    for (auto& p : positions) p.z -= 20.0f;  // 10 m in front
    scene::TriangleMesh second = scene::makeUvSphere(6, 16);
    second.positions = std::move(positions);
    slot.emplace(std::move(second));
    scene::assignMeshId(*slot);
    ASSERT_EQ(&*slot, address) << "the premise: the second mesh lives where the first did";
    ASSERT_EQ(slot->positions.data(), buffer) << "and its positions where the first's were";
    ASSERT_NE(slot->id, firstId);

    EXPECT_EQ(r.render(f, 64, 48, t).objectsDrawn, 1u);
    render::Renderer fresh(oneThread());
    render::RenderTarget expected;
    fresh.render(f, 64, 48, expected);
    EXPECT_EQ(t.colour, expected.colour) << "drawn as a renderer that never saw the first mesh draws it";
}
