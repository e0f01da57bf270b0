// The off-axis frustum of a display channel (render/types.h Camera, render/projection.h):
// a symmetric camera keeps its matrix bit for bit; an off-axis one puts a view-space point
// where the slow, obvious double formula puts it (its ray's tangents mapped linearly from
// [-tanLeft, tanRight] onto [0, width) and from [tanTop, -tanBottom] onto [0, height)); the
// cull planes, the background's per-pixel rays and a rendered square follow the same
// frustum; and render::channelCamera builds it from a scene channel.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "render/background_frame.h"
#include "render/projection.h"
#include "render/renderer.h"
#include "render/snapshot.h"
#include "render_test_util.h"
#include "setup.h"

namespace {

using namespace skylit::render;

Camera offAxisCamera(float l, float r, float b, float t) {
    Camera c;
    c.offAxis = true;
    c.tanLeft = l;
    c.tanRight = r;
    c.tanBottom = b;
    c.tanTop = t;
    c.verticalFovRad = std::atan(b) + std::atan(t);
    c.nearM = 0.1f;
    return c;
}

// The reference: pixel coordinates (x right, y down, pixel centres at i + 1/2) of the
// view-space point p (in front of the eye) for the frustum with these tangents, in double.
glm::dvec2 referencePixel(const glm::dvec3& p, double l, double r, double b, double t, int w, int h) {
    const double u = p.x / -p.z, v = p.y / -p.z;  // the ray's tangents
    return {(u + l) / (l + r) * w, (t - v) / (b + t) * h};
}

glm::vec2 projected(const Camera& cam, const glm::vec3& p, int w, int h) {
    const glm::vec4 clip = clipFromView(cam, cam.nearM, w, h) * glm::vec4(p, 1.0f);
    return screenFromNdc(clip.x / clip.w, clip.y / clip.w, w, h);
}

TEST(OffAxis, SymmetricCameraKeepsItsMatrixBitForBit) {
    Camera c;
    c.verticalFovRad = 0.6981317f;
    const glm::mat4 a = clipFromView(c, 0.5f, 1280, 720);
    const glm::mat4 b = clipFromView(c.verticalFovRad, 0.5f, 1280.0f / 720.0f);
    EXPECT_EQ(std::memcmp(&a, &b, sizeof a), 0);
    const ViewFrustum v = viewFrustum(c, 1280, 720);
    EXPECT_EQ(v.xShift, 0.0f);
    EXPECT_EQ(v.yShift, 0.0f);
    EXPECT_EQ(v.tanLeft, v.tanRight);
    EXPECT_EQ(v.tanBottom, v.tanTop);
}

// Points across (and beyond) an asymmetric frustum: within 2e-3 px of the reference on a
// 1280 x 720 target (a float ndc is good to about 1e-7 of the coordinate, 1e-3 px here).
TEST(OffAxis, ProjectionMatchesTheDoubleReference) {
    struct Frustum {
        double l, r, b, t;
    };
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> uni(-1.2, 1.2), depth(0.5, 500.0);
    for (const Frustum f :
         {Frustum{0.2, 0.9, 0.5, 0.1}, Frustum{0.4663, 0.4663, 0.3120, 0.2126}, Frustum{-0.3, 1.1, 0.05, 0.6}}) {
        const Camera cam = offAxisCamera(float(f.l), float(f.r), float(f.b), float(f.t));
        for (int i = 0; i < 2000; ++i) {
            const double z = -depth(rng);
            // A ray inside a box a little larger than the frustum.
            const double u = -f.l + (f.l + f.r) * (0.5 + 0.6 * uni(rng));
            const double v = -f.b + (f.b + f.t) * (0.5 + 0.6 * uni(rng));
            const glm::dvec3 p(u * -z, v * -z, z);
            const glm::dvec2 want = referencePixel(p, f.l, f.r, f.b, f.t, 1280, 720);
            const glm::vec2 got = projected(cam, glm::vec3(p), 1280, 720);
            ASSERT_NEAR(got.x, want.x, 2e-3) << "frustum " << f.l << " " << f.r << ", point " << u << " " << v;
            ASSERT_NEAR(got.y, want.y, 2e-3) << "frustum " << f.b << " " << f.t << ", point " << u << " " << v;
        }
    }
}

// The cull's planes pass through the frustum's edges: a unit sphere 1.01 radii outside a
// side is culled, one 0.99 radii outside (so overlapping it) is kept.
TEST(OffAxis, CullPlanesFollowTheFrustum) {
    using skylit::render::detail::frustumPlanes;
    using skylit::render::detail::sphereOutsideFrustum;
    const double l = 0.2, r = 0.9, b = 0.5, t = 0.1;
    const auto planes = frustumPlanes(float(l), float(r), float(b), float(t), 0.1f);
    const double d = 100.0;  // along the axis
    struct Edge {
        double u, v;        // the tangents of the edge's ray
        glm::dvec3 normal;  // outward, unnormalised
    };
    for (const Edge e : {Edge{-l, 0.0, {-1.0, 0.0, l}}, Edge{r, 0.0, {1.0, 0.0, r}}, Edge{0.0, -b, {0.0, -1.0, b}},
                         Edge{0.0, t, {0.0, 1.0, t}}}) {
        const glm::dvec3 onEdge(e.u * d, e.v * d, -d);
        const glm::dvec3 n = glm::normalize(e.normal);
        EXPECT_TRUE(sphereOutsideFrustum(planes, glm::vec3(onEdge + 1.01 * n), 1.0f)) << e.u << " " << e.v;
        EXPECT_FALSE(sphereOutsideFrustum(planes, glm::vec3(onEdge + 0.99 * n), 1.0f)) << e.u << " " << e.v;
    }
}

// The background's ray through pixel (i, j) is the reference ray of that pixel's centre,
// turned into the render frame: direction within 1e-6 rad.
TEST(OffAxis, BackgroundRaysAreThePixelsRays) {
    FrameDesc f;
    f.camera = offAxisCamera(0.2f, 0.9f, 0.5f, 0.1f);
    f.camera.viewFromRender = skylit::test::viewLookingAlong(glm::normalize(glm::vec3(0.3f, 0.2f, -1.0f)));
    f.environment.enabled = true;
    const int w = 640, h = 360;
    BackgroundFrame bg;
    prepareBackground(f, w, h, bg);
    const glm::dmat3 renderFromView = glm::transpose(glm::dmat3(f.camera.viewFromRender));
    for (const auto& [i, j] :
         {std::pair{0, 0}, std::pair{639, 0}, std::pair{0, 359}, std::pair{639, 359}, std::pair{320, 100}}) {
        const double u = -0.2 + 1.1 * (i + 0.5) / w, v = 0.1 - 0.6 * (j + 0.5) / h;
        const glm::dvec3 want = glm::normalize(renderFromView * glm::dvec3(u, v, -1.0));
        const glm::dvec3 got = glm::normalize(glm::dvec3(bg.rayOrigin + float(i) * bg.rayDx + float(j) * bg.rayDy));
        EXPECT_LT(glm::length(got - want), 1e-6) << i << " " << j;
    }
}

// A 0.2 m square 20 m away drawn through an off-axis camera covers the pixels the
// reference puts it on: its covered box is the reference's box to within one pixel.
TEST(OffAxis, RenderedSquareLandsWhereTheReferenceSaysIt) {
    skylit::scene::TriangleMesh quad;
    quad.positions = {{-0.1f, -0.1f, 0.0f}, {0.1f, -0.1f, 0.0f}, {0.1f, 0.1f, 0.0f}, {-0.1f, 0.1f, 0.0f}};
    quad.normals.assign(4, glm::vec3(0, 0, 1));
    quad.indices = {0, 1, 2, 0, 2, 3};
    const int w = 400, h = 300;
    const double l = -0.1, r = 0.7, b = 0.45, t = 0.15;  // rays 0.1..0.7 right: the axis is out of view
    for (const glm::dvec2 uv : {glm::dvec2(0.3, 0.0), glm::dvec2(0.15, -0.3), glm::dvec2(0.6, 0.1)}) {
        FrameDesc f;
        f.camera = offAxisCamera(float(l), float(r), float(b), float(t));
        f.lights.push_back({glm::vec3(0, 0, 1), glm::vec3(1), 1.0f});
        const glm::dvec3 centre(uv.x * 20.0, uv.y * 20.0, -20.0);
        DrawItem item;
        item.mesh = &quad;
        item.renderFromObject = glm::translate(glm::mat4(1.0f), glm::vec3(centre));
        item.material = skylit::test::benchMaterial();
        item.mode = ShadingMode::Gouraud;
        item.id = 5;
        f.items.push_back(item);
        RenderOptions o;
        o.threads = 1;
        o.writeObjectId = true;
        Renderer renderer(o);
        RenderTarget target;
        renderer.render(f, w, h, target);
        int x0 = w, x1 = -1, y0 = h, y1 = -1;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x)
                if (target.objectId[std::size_t(y) * w + x] == 5u) {
                    x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
                }
        ASSERT_GE(x1, 0) << "not drawn at " << uv.x << " " << uv.y;
        const glm::dvec2 lo = referencePixel(centre + glm::dvec3(-0.1, 0.1, 0.0), l, r, b, t, w, h);
        const glm::dvec2 hi = referencePixel(centre + glm::dvec3(0.1, -0.1, 0.0), l, r, b, t, w, h);
        // Covered pixel centres lie inside [lo, hi]: the first and last covered ones within a
        // pixel (plus 0.01 px: a centre exactly on an edge goes to one side by the fill rule).
        EXPECT_NEAR(x0 + 0.5, lo.x, 1.01);
        EXPECT_NEAR(x1 + 0.5, hi.x, 1.01);
        EXPECT_NEAR(y0 + 0.5, lo.y, 1.01);
        EXPECT_NEAR(y1 + 0.5, hi.y, 1.01);
    }
}

TEST(OffAxis, ChannelCameraOfTheDefaultChannelIsTheSnapshotsCamera) {
    skylit::scene::CameraPose pose;
    pose.enuFromView = glm::dmat3(0.6, 0.8, 0.0, -0.8, 0.6, 0.0, 0.0, 0.0, 1.0);
    pose.verticalFovRad = 0.7;
    pose.nearM = 0.5;
    const Camera a = cameraFromPose(pose);
    const Camera b = channelCamera(pose, skylit::scene::ChannelConfig{});
    EXPECT_EQ(std::memcmp(&a.viewFromRender, &b.viewFromRender, sizeof a.viewFromRender), 0);
    EXPECT_EQ(a.verticalFovRad, b.verticalFovRad);
    EXPECT_EQ(a.nearM, b.nearM);
    EXPECT_FALSE(b.offAxis);

    skylit::scene::ChannelConfig ch;
    ch.frustumGiven = true;
    ch.leftDeg = 25.0;
    ch.rightDeg = 25.0;
    ch.bottomDeg = 17.33;
    ch.topDeg = 12.0;
    const Camera c = channelCamera(pose, ch);
    EXPECT_TRUE(c.offAxis);
    EXPECT_FLOAT_EQ(c.tanLeft, float(std::tan(25.0 * M_PI / 180.0)));
    EXPECT_FLOAT_EQ(c.tanBottom, float(std::tan(17.33 * M_PI / 180.0)));
    EXPECT_FLOAT_EQ(c.tanTop, float(std::tan(12.0 * M_PI / 180.0)));
    EXPECT_FLOAT_EQ(c.verticalFovRad, float(29.33 * M_PI / 180.0));
}

}  // namespace
