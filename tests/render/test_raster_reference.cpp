// The fast rasterizer against the reference (reference_rasterizer.h) on seeded random
// triangles of every kind: tiny, small, large, slivers, exact degenerates, huge ones beyond
// the guard band, and ones behind the eye or through the near plane. Coverage (which
// triangle owns each pixel, and how many fragments each pixel got) must be identical,
// except within kClipBandPx of an edge that clipping made, where float and double clippers
// may legitimately round differently. Depth, Gouraud colours and per-pixel Phong must agree
// within the tolerances stated at each check, and perspective-correct interpolation must
// match the reference on a plane at a grazing angle while affine measurably does not.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "reference_rasterizer.h"
#include "render/renderer.h"
#include "render_test_util.h"

namespace skylit::test {
namespace {

using render::RenderOptions;
using render::RenderTarget;
using render::ShadingMode;

enum class Kind { Tiny, Small, Medium, Large, Sliver, Degenerate, Huge, ThroughNear, BehindEye, Count };

struct Generated {
    std::vector<RefTriangle> tris;
    std::vector<std::array<glm::vec3, 3>> normals;
};

// Random triangles in the view frustum (and outside it), described in view space and turned
// into the render frame by the camera's rotation. Attributes: 0..2 the vertex normal,
// 3..5 the render-frame position (so the phong reference can shade from them).
Generated randomTriangles(std::uint32_t seed, int count, const render::Camera& cam, int width, int height) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u01(0.0f, 1.0f);
    auto uni = [&](float a, float b) { return a + (b - a) * u01(rng); };
    const float tanY = std::tan(0.5f * cam.verticalFovRad);
    const float tanX = tanY * static_cast<float>(width) / static_cast<float>(height);
    const float pxPerM1 = 0.5f * static_cast<float>(height) / tanY;  // pixels per metre at 1 m
    const glm::mat3 renderFromView = glm::transpose(cam.viewFromRender);
    Generated g;
    for (int t = 0; t < count; ++t) {
        const Kind kind = static_cast<Kind>(rng() % static_cast<unsigned>(Kind::Count));
        const float depth = std::exp(uni(std::log(0.5f), std::log(40.0f)));
        const glm::vec3 centre(uni(-1.3f, 1.3f) * tanX * depth, uni(-1.3f, 1.3f) * tanY * depth, -depth);
        const float mPerPx = depth / pxPerM1;
        auto around = [&](float sizePx) {
            const float s = sizePx * mPerPx;
            return centre + glm::vec3(uni(-s, s), uni(-s, s), uni(-0.3f * s, 0.3f * s));
        };
        glm::vec3 v[3];
        // Kept from the formatter: one row per kind.
        // clang-format off
        switch (kind) {
            case Kind::Tiny: for (auto& p : v) p = around(uni(0.05f, 2.0f)); break;
            case Kind::Small: for (auto& p : v) p = around(uni(2.0f, 20.0f)); break;
            case Kind::Medium: for (auto& p : v) p = around(uni(20.0f, 150.0f)); break;
            case Kind::Large: for (auto& p : v) p = around(uni(150.0f, 700.0f)); break;
            case Kind::Sliver: {
                v[0] = around(uni(20.0f, 200.0f));
                v[1] = around(uni(20.0f, 200.0f));
                const glm::vec3 d = v[1] - v[0];
                const glm::vec3 perp = glm::normalize(glm::cross(d, glm::vec3(0, 0, 1)));
                v[2] = 0.5f * (v[0] + v[1]) + perp * (uni(0.0f, 0.3f) * mPerPx);
                break;
            }
            case Kind::Degenerate:
                v[0] = around(uni(5.0f, 100.0f));
                v[1] = around(uni(5.0f, 100.0f));
                v[2] = (rng() & 1u) ? v[0] : v[1];  // a repeated vertex: zero area exactly
                break;
            case Kind::Huge: for (auto& p : v) p = around(uni(2e4f, 2e5f)); break;
                // clang-format on
            case Kind::ThroughNear:
                for (auto& p : v) p = glm::vec3(uni(-3.0f, 3.0f), uni(-3.0f, 3.0f), uni(-6.0f, 1.0f));
                v[0].z = uni(-6.0f, -0.5f);  // at least one in front
                break;
            case Kind::BehindEye:
                for (auto& p : v) p = glm::vec3(uni(-3.0f, 3.0f), uni(-3.0f, 3.0f), uni(-0.09f, 3.0f));
                break;
            case Kind::Count: break;
        }
        RefTriangle tri;
        std::array<glm::vec3, 3> nrm;
        for (int k = 0; k < 3; ++k) {
            tri.p[k] = renderFromView * v[k];
            // Normals roughly toward the eye, so the highlight lands on many triangles.
            const glm::vec3 nView = glm::normalize(-glm::normalize(v[k]) +
                                                   0.6f * glm::vec3(uni(-1, 1), uni(-1, 1), uni(-1, 1)));
            nrm[static_cast<std::size_t>(k)] = renderFromView * nView;
            const glm::dvec3 nd(nrm[static_cast<std::size_t>(k)]);
            const glm::dvec3 pd(tri.p[k]);
            tri.attr[k] = {nd.x, nd.y, nd.z, pd.x, pd.y, pd.z};
        }
        g.tris.push_back(tri);
        g.normals.push_back(nrm);
    }
    return g;
}

render::Camera randomCamera(std::uint32_t seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    render::Camera cam;
    if (seed % 3 != 0) cam.viewFromRender = viewLookingAlong(glm::normalize(glm::vec3(u(rng), u(rng), u(rng))));
    cam.verticalFovRad = (seed % 2) ? 0.6981317f : 1.3f;
    cam.nearM = (seed % 4 == 1) ? 0.01f : 0.1f;
    return cam;
}

struct Sizes {
    int w, h;
};
constexpr Sizes kSizes[] = {{160, 120}, {197, 131}, {64, 200}};

// Identical coverage: owner and fragment count per pixel, culling on and off.
TEST(RasterReference, CoverageMatchesReferenceExactlyOnRandomTriangles) {
    int comparedPixels = 0, boundaryPixels = 0, clipped = 0;
    for (std::uint32_t seed = 1; seed <= 12; ++seed) {
        const Sizes sz = kSizes[seed % 3];
        const render::Camera cam = randomCamera(seed);
        const Generated g = randomTriangles(1000 + seed, 250, cam, sz.w, sz.h);
        for (bool cull : {true, false}) {
            RefOptions ro;
            ro.cullBackFaces = cull;
            ro.depthTest = false;
            const RefImage ref = referenceRasterize(cam, sz.w, sz.h, g.tris, ro);
            clipped += ref.clippedTriangles;
            RenderOptions opt;
            opt.threads = 2;
            opt.cullBackFaces = cull;
            opt.depthTest = false;
            opt.writeObjectId = true;
            opt.writeCoverageCount = true;
            render::Renderer r(opt);
            std::vector<scene::TriangleMesh> meshes;
            const render::FrameDesc frame = framePerTriangle(cam, g.tris, {}, ShadingMode::Flat, meshes);
            RenderTarget target;
            r.render(frame, sz.w, sz.h, target);
            int mismatches = 0;
            for (int y = 0; y < sz.h; ++y) {
                for (int x = 0; x < sz.w; ++x) {
                    const std::size_t i = static_cast<std::size_t>(y) * sz.w + x;
                    const std::uint32_t want = ref.owner[i] < 0 ? RenderTarget::kNoObject
                                                                : static_cast<std::uint32_t>(ref.owner[i]);
                    const bool same = target.objectId[i] == want && target.coverageCount[i] == ref.count[i];
                    if (ref.clipBoundary[i]) {
                        ++boundaryPixels;
                        continue;
                    }
                    ++comparedPixels;
                    if (!same && ++mismatches <= 5) {
                        ADD_FAILURE() << "seed " << seed << " cull " << cull << " pixel (" << x << ", " << y
                                      << "): fast id " << target.objectId[i] << " count "
                                      << int(target.coverageCount[i]) << ", reference id " << want << " count "
                                      << ref.count[i];
                    }
                }
            }
            EXPECT_EQ(mismatches, 0) << "seed " << seed << " cull " << cull;
        }
    }
    EXPECT_GT(clipped, 100);  // the generator does exercise the clipper
    // The tolerance band stays a band: well under 2 % of the compared pixels.
    EXPECT_LT(boundaryPixels, comparedPixels / 50);
}

// Unclipped triangles snap identically, so no pixel is excused: the band is empty.
TEST(RasterReference, UnclippedTrianglesHaveNoToleranceBand) {
    const render::Camera cam;
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    std::vector<RefTriangle> tris;
    for (int t = 0; t < 400; ++t) {
        RefTriangle tri;
        const glm::vec3 c(u(rng) * 1.5f, u(rng) * 1.1f, -3.0f + u(rng));
        const float s = 0.02f + 0.3f * (u(rng) + 1.0f);
        for (auto& p : tri.p) p = c + s * glm::vec3(u(rng), u(rng), 0.3f * u(rng));
        tris.push_back(tri);
    }
    const RefImage ref = referenceRasterize(cam, 123, 77, tris, {false, false, true});
    EXPECT_EQ(ref.clippedTriangles, 0);
    RenderOptions opt;
    opt.cullBackFaces = false;
    opt.depthTest = false;
    opt.writeCoverageCount = true;
    opt.writeObjectId = true;
    render::Renderer r(opt);
    std::vector<scene::TriangleMesh> meshes;
    RenderTarget target;
    r.render(framePerTriangle(cam, tris, {}, ShadingMode::Flat, meshes), 123, 77, target);
    for (std::size_t i = 0; i < ref.owner.size(); ++i) {
        ASSERT_EQ(ref.clipBoundary[i], 0);
        ASSERT_EQ(target.coverageCount[i], ref.count[i]) << "pixel " << i;
        ASSERT_EQ(target.objectId[i], ref.owner[i] < 0 ? RenderTarget::kNoObject : std::uint32_t(ref.owner[i]));
    }
}

// The view-space point at depth `depth` that projects to screen position (sx, sy) pixels,
// for an identity camera; float error is ~1e-5 px, far below the 1/256 px snap, so the
// snapped vertex lands exactly on (sx, sy) when that is a multiple of 1/256.
glm::vec3 unproject(const render::Camera& cam, int width, int height, double sx, double sy, double depth) {
    const double f = 1.0 / std::tan(0.5 * cam.verticalFovRad);
    const double aspect = double(width) / double(height);
    const double xn = sx / width * 2.0 - 1.0, yn = 1.0 - sy / height * 2.0;
    return glm::vec3(glm::dvec3(xn * aspect / f * depth, yn / f * depth, -depth));
}

// Vertices on the half-pixel lattice, so that edges run exactly through pixel centres
// (horizontal, vertical and diagonal): only the fill rule decides those pixels.
TEST(RasterReference, FillRuleMatchesReferenceOnPixelCentreLattice) {
    const render::Camera cam;
    const int w = 96, h = 80;
    std::mt19937 rng(11);
    std::vector<RefTriangle> tris;
    for (int t = 0; t < 600; ++t) {
        RefTriangle tri;
        const int cx = int(rng() % 192), cy = int(rng() % 160), span = 1 + int(rng() % 24);
        int d[3][2];
        for (auto& dk : d) {
            dk[0] = int(rng() % (2 * span + 1)) - span;
            dk[1] = int(rng() % (2 * span + 1)) - span;
        }
        if (t % 3 == 0) d[2][1] = d[0][1];  // a horizontal edge (top or bottom)
        if (t % 3 == 1) d[2][0] = d[0][0];  // a vertical edge (left or right)
        for (int k = 0; k < 3; ++k) {
            tri.p[k] = unproject(cam, w, h, 0.5 * (cx + d[k][0]), 0.5 * (cy + d[k][1]), 2.0 + 0.01 * t);
        }
        tris.push_back(tri);
    }
    // And a lattice mesh of squares split both ways: shared edges through pixel centres.
    for (int j = 0; j < 10; ++j)
        for (int i = 0; i < 12; ++i) {
            const double x0 = 10.5 + 6 * i, y0 = 5.5 + 6 * j;
            const glm::vec3 a = unproject(cam, w, h, x0, y0, 3), b = unproject(cam, w, h, x0 + 6, y0, 3);
            const glm::vec3 c = unproject(cam, w, h, x0 + 6, y0 + 6, 3), d = unproject(cam, w, h, x0, y0 + 6, 3);
            if ((i + j) % 2) {
                tris.push_back({{a, d, c}, {}});
                tris.push_back({{a, c, b}, {}});
            } else {
                tris.push_back({{a, d, b}, {}});
                tris.push_back({{b, d, c}, {}});
            }
        }
    for (bool cull : {false, true}) {
        const RefImage ref = referenceRasterize(cam, w, h, tris, {cull, false, true});
        RenderOptions opt;
        opt.cullBackFaces = cull;
        opt.depthTest = false;
        opt.writeCoverageCount = true;
        opt.writeObjectId = true;
        render::Renderer r(opt);
        std::vector<scene::TriangleMesh> meshes;
        RenderTarget target;
        r.render(framePerTriangle(cam, tris, {}, ShadingMode::Flat, meshes), w, h, target);
        int mismatches = 0;
        for (std::size_t i = 0; i < ref.owner.size(); ++i) {
            const std::uint32_t want = ref.owner[i] < 0 ? RenderTarget::kNoObject : std::uint32_t(ref.owner[i]);
            if (target.coverageCount[i] != ref.count[i] || target.objectId[i] != want) ++mismatches;
        }
        EXPECT_EQ(mismatches, 0) << "cull " << cull;
    }
}

std::uint32_t packRef(const glm::dvec3& c) {
    auto q = [](double v) {
        v = std::clamp(v, 0.0, 1.0);
        return static_cast<std::uint32_t>(std::floor(v * 255.0 + 0.5));
    };
    return q(c.r) | (q(c.g) << 8) | (q(c.b) << 16) | 0xFF000000u;
}

// The fast renderer on `tris` (one DrawItem each), depth test off, object ids on.
RenderTarget renderFast(const render::Camera& cam, const Generated& g, ShadingMode mode, const scene::Material& mat,
                        int w, int h) {
    RenderOptions opt;
    opt.depthTest = false;
    opt.writeObjectId = true;
    render::Renderer r(opt);
    std::vector<scene::TriangleMesh> meshes;
    render::FrameDesc frame = framePerTriangle(cam, g.tris, g.normals, mode, meshes);
    for (auto& item : frame.items) item.material = mat;
    RenderTarget target;
    r.render(frame, w, h, target);
    return target;
}

// Depth, Gouraud and Phong against the reference, on the same random triangles (depth test
// off, so each pixel's owner is known exactly and values are compared on the same triangle).
TEST(RasterReference, DepthGouraudAndPhongMatchReference) {
    const glm::dvec3 towardLight = glm::normalize(glm::dvec3(glm::normalize(glm::vec3(-1.0f, 1.0f, 2.0f))));
    int worstGouraud = 0, worstPhong = 0;
    double worstDepthRel = 0;
    std::uint64_t compared = 0;
    for (std::uint32_t seed = 21; seed <= 26; ++seed) {
        const Sizes sz = kSizes[seed % 3];
        const render::Camera cam = randomCamera(seed);
        const Generated g = randomTriangles(2000 + seed, 150, cam, sz.w, sz.h);
        RefOptions ro;
        ro.depthTest = false;
        const RefImage ref = referenceRasterize(cam, sz.w, sz.h, g.tris, ro);
        const scene::Material mat = benchMaterial();
        {
            const RenderTarget target = renderFast(cam, g, ShadingMode::Phong, mat, sz.w, sz.h);
            for (std::size_t i = 0; i < ref.owner.size(); ++i) {
                if (ref.owner[i] < 0 || ref.clipBoundary[i]) continue;
                ASSERT_EQ(target.objectId[i], std::uint32_t(ref.owner[i]));
                // Reversed-Z depth near/w: float planes in 1/w against double barycentrics.
                const double rel = std::abs(target.depth[i] - ref.depth[i]) / ref.depth[i];
                worstDepthRel = std::max(worstDepthRel, rel);
                // Per-pixel Blinn-Phong from the reference's perspective-correct normal and
                // position.
                const RefAttrs& a = ref.attr[i];
                const glm::dvec3 n = glm::normalize(glm::dvec3(a[0], a[1], a[2]));
                const glm::dvec3 p(a[3], a[4], a[5]);
                const glm::dvec3 want = blinnPhongRef(n, -glm::normalize(p), towardLight, glm::dvec3(1.0), mat, 1.0);
                const std::uint32_t w8 = packRef(want);
                for (int k = 0; k < 3; ++k)
                    worstPhong = std::max(worstPhong, std::abs(channel(w8, k) - channel(target.colour[i], k)));
                ++compared;
            }
        }
        // Gouraud: the reference interpolates the definition's vertex colours.
        std::vector<RefTriangle> coloured = g.tris;
        for (auto& tri : coloured) {
            for (int k = 0; k < 3; ++k) {
                const glm::dvec3 n = glm::normalize(glm::dvec3(tri.attr[k][0], tri.attr[k][1], tri.attr[k][2]));
                const glm::dvec3 p(tri.attr[k][3], tri.attr[k][4], tri.attr[k][5]);
                const glm::dvec3 c = blinnPhongRef(n, -glm::normalize(p), towardLight, glm::dvec3(1.0), mat, 1.0);
                tri.attr[k] = {c.r, c.g, c.b, 0, 0, 0};
            }
        }
        const RefImage refG = referenceRasterize(cam, sz.w, sz.h, coloured, ro);
        const RenderTarget target = renderFast(cam, g, ShadingMode::Gouraud, mat, sz.w, sz.h);
        for (std::size_t i = 0; i < refG.owner.size(); ++i) {
            if (refG.owner[i] < 0 || refG.clipBoundary[i]) continue;
            const RefAttrs& a = refG.attr[i];
            const std::uint32_t w8 = packRef({a[0], a[1], a[2]});
            for (int k = 0; k < 3; ++k)
                worstGouraud = std::max(worstGouraud, std::abs(channel(w8, k) - channel(target.colour[i], k)));
        }
    }
    EXPECT_GT(compared, 20000u);
    // Depth: relative error of near/w at most 1e-4 (float planes evaluated far from the
    // vertices lose a few bits; a wrong plane or w is off by far more).
    EXPECT_LT(worstDepthRel, 1e-4);
    // Colours in 0-255 units: at most 1 (rounding at a .5 boundary after float error).
    EXPECT_LE(worstGouraud, 1);
    EXPECT_LE(worstPhong, 1);
    std::printf("depth rel %.3g gouraud %d phong %d\n", worstDepthRel, worstGouraud, worstPhong);
}

// A floor seen at a grazing angle, bright at the near edge and dark at the far one (vertex
// colours from normals toward and away from the light, no specular, no clamping). In
// 0-255 units: perspective-correct Gouraud matches the reference's perspective-correct
// interpolation within 1, affine matches the reference's affine within 1, and the two
// differ by at least 40 somewhere (measured ~100): the test fails if either mode were the other.
TEST(RasterReference, PerspectiveMatchesReferenceAndAffineMeasurablyDiffers) {
    const render::Camera cam;
    const int w = 160, h = 120;
    const glm::vec3 light = glm::normalize(glm::vec3(-1.0f, 1.0f, 2.0f));
    const glm::vec3 p[4] = {{-3, -0.5f, -0.3f}, {3, -0.5f, -0.3f}, {3, -0.5f, -30}, {-3, -0.5f, -30}};
    const glm::vec3 n[4] = {light, light, -light, -light};
    scene::Material mat = benchMaterial();
    mat.specular = 0.0f;
    Generated g;
    for (auto idx : {std::array<int, 3>{0, 1, 2}, std::array<int, 3>{0, 2, 3}}) {
        RefTriangle tri;
        std::array<glm::vec3, 3> nrm;
        for (int k = 0; k < 3; ++k) {
            const int v = idx[static_cast<std::size_t>(k)];
            tri.p[k] = p[v];
            nrm[static_cast<std::size_t>(k)] = n[v];
            const glm::dvec3 c = blinnPhongRef(glm::dvec3(n[v]), -glm::normalize(glm::dvec3(p[v])), glm::dvec3(light),
                                               glm::dvec3(1.0), mat, 1.0);
            tri.attr[k] = {c.r, c.g, c.b, 0, 0, 0};
        }
        g.tris.push_back(tri);
        g.normals.push_back(nrm);
    }
    RefOptions persp, affine;
    affine.perspective = false;
    const RefImage refP = referenceRasterize(cam, w, h, g.tris, persp);
    const RefImage refA = referenceRasterize(cam, w, h, g.tris, affine);
    ASSERT_EQ(refP.clippedTriangles, 0);
    int worst[2] = {0, 0}, gap = 0, covered = 0;
    for (render::Interp interp : {render::Interp::Perspective, render::Interp::Affine}) {
        RenderOptions opt;
        opt.interp = interp;
        opt.writeObjectId = true;
        render::Renderer r(opt);
        std::vector<scene::TriangleMesh> meshes;
        render::FrameDesc frame = framePerTriangle(cam, g.tris, g.normals, ShadingMode::Gouraud, meshes);
        frame.lights[0].towardLight = light;
        for (auto& item : frame.items) item.material = mat;
        RenderTarget t;
        r.render(frame, w, h, t);
        const RefImage& ref = interp == render::Interp::Perspective ? refP : refA;
        const int k = interp == render::Interp::Perspective ? 0 : 1;
        for (std::size_t i = 0; i < ref.owner.size(); ++i) {
            if (ref.owner[i] < 0) continue;
            ASSERT_EQ(t.objectId[i], std::uint32_t(ref.owner[i]));
            covered += k == 0;
            const std::uint32_t want = packRef({ref.attr[i][0], ref.attr[i][1], ref.attr[i][2]});
            const std::uint32_t other = packRef({refP.attr[i][0], refP.attr[i][1], refP.attr[i][2]});
            for (int c = 0; c < 3; ++c) {
                worst[k] = std::max(worst[k], std::abs(channel(want, c) - channel(t.colour[i], c)));
                if (k == 1) gap = std::max(gap, std::abs(channel(other, c) - channel(t.colour[i], c)));
            }
        }
    }
    EXPECT_GT(covered, w * h / 4);
    EXPECT_LE(worst[0], 1);
    EXPECT_LE(worst[1], 1);
    EXPECT_GE(gap, 40) << gap;
}

}  // namespace
}  // namespace skylit::test
