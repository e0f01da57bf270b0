// Large-world precision at render's entry (render/snapshot.h), against double-precision
// references:
// - ECEF scale: an aircraft 6 378 km from Earth's centre moving at 1 m/s, seen from 50 m:
//   its screen motion per frame through frameFromSnapshot and render's own float
//   projection (render/projection.h, as the renderer calls it) matches an independent
//   double-precision pinhole projection of the snapshot within 1e-4 px (published in
//   docs/scene.md: 7.1e-5 px); a naive float pipeline (float ECEF positions, float view
//   matrix) misses by far more (19 px) on the same scene.
// - Depth from 0.5 m to 100 km with reversed-Z float depth and an infinite far plane:
//   two surfaces 0.1% of the distance apart resolve at every distance, in the renderer
//   itself; a conventional [0, 1] float depth cannot tell them apart at 100 km.
// - The per-frame log figures: largest float magnitude handed to render and its spacing.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>

#include "render/projection.h"
#include "render/renderer.h"
#include "render/snapshot.h"
#include "scene/scene_file.h"
#include "scene/world.h"
#include "sim/geodesy.h"
#include "three_threads.h"

namespace {

using namespace skylit;
using render::FrameDesc;

constexpr int kWidth = 1280, kHeight = 720;
constexpr double kFrameS = 1.0 / 60.0;

// The scene: at 0 N 45 E on the ellipsoid (6 378 137 m from the centre, with both ECEF x
// and y near 4.5e6 m so every float coordinate there has 0.5 m spacing), an object flies
// east at 1 m/s; a fixed tower camera 50 m north of its start, at its height, watches it.
scene::SceneConfig ecefScaleScene() {
    const sim::Geodetic centre{0.0, 45.0, 0.0};
    const sim::Geodetic tower = sim::geodeticFromEnu(centre, {0.0, 50.0, 0.0});
    char camera[256];
    std::snprintf(camera, sizeof camera, "[camera.tower]\nlat_deg = %.17g\nlon_deg = %.17g\nheight_m = %.17g\n",
                  tower.latDeg, tower.lonDeg, tower.heightM);
    const std::string text = std::string(R"([origin]
lat_deg = 0.0
lon_deg = 45.0
[ground]
enabled = false
[[objects]]
name = "jet"
model = "models/sphere-1600.obj"
motion = { type = "line", centre_lat_deg = 0.0, centre_lon_deg = 45.0, altitude_m = 0.0, heading_deg = 90.0, length_m = 1000.0, speed_mps = 1.0, phase_deg = 180.0 }
# A fixed marker where the jet is at the start, for the tower to look at: the camera
# stays still and the jet crosses the screen.
[[objects]]
name = "marker"
model = "models/sphere-1600.obj"
motion = { type = "static", lat_deg = 0.0, lon_deg = 45.0, height_m = 0.0 }
[camera]
mode = "tower"
target = "marker"
)") + camera;
    return scene::parseSceneText(text, "precision.toml", SKYLIT_SOURCE_DIR);
}

constexpr float kAspect = static_cast<float>(kWidth) / static_cast<float>(kHeight);

// Render's own projection and viewport (render/projection.h), which setup.cpp and geometry.cpp use for
// every vertex: clip = clipFromView * viewFromRender * renderFromObject * p, all float.
glm::dvec2 screenFromClip(const glm::vec4& c) {
    const float invW = 1.0f / c.w;
    return glm::dvec2(render::screenFromNdc(c.x * invW, c.y * invW, kWidth, kHeight));
}

// The reference: the same point projected entirely in double.
glm::dvec2 screenDouble(const scene::Snapshot& s, const glm::dvec3& objectPoint) {
    const scene::ObjectState& o = s.objects[0];
    const glm::dvec3 pointEcef = o.pose.ecefM +
                                 s.frame.ecefFromEnu * (glm::mat3_cast(o.pose.enuFromBody) * objectPoint);
    const glm::dvec3 v = glm::transpose(s.camera.enuFromView) * (s.frame.enuFromEcef * (pointEcef - s.camera.ecefM));
    const double f = 1.0 / std::tan(0.5 * s.camera.verticalFovRad);
    const double aspect = static_cast<double>(kWidth) / kHeight;
    return {(f / aspect * v.x / -v.z + 1.0) * 0.5 * kWidth, (1.0 - f * v.y / -v.z) * 0.5 * kHeight};
}

// The pipeline under test: frameFromSnapshot, then render's float projection.
glm::dvec2 screenCameraRelative(const scene::Snapshot& s, const glm::vec3& objectPoint) {
    const FrameDesc f = render::frameFromSnapshot(s);
    const glm::mat4 clipFromRender = render::clipFromView(f.camera.verticalFovRad, f.camera.nearM, kAspect) *
                                     glm::mat4(f.camera.viewFromRender);
    return screenFromClip(clipFromRender * f.items.at(0).renderFromObject * glm::vec4(objectPoint, 1.0f));
}

// The naive pipeline: positions in float ECEF and a float view matrix with the eye's
// translation in it.
glm::dvec2 screenNaive(const scene::Snapshot& s, const glm::vec3& objectPoint) {
    const scene::ObjectState& o = s.objects[0];
    const glm::mat3 ecefFromBody(s.frame.ecefFromEnu * glm::mat3_cast(o.pose.enuFromBody));
    const glm::vec3 pointEcef = glm::vec3(o.pose.ecefM) + ecefFromBody * objectPoint;
    const glm::mat3 viewFromEcef(glm::transpose(s.camera.enuFromView) * s.frame.enuFromEcef);
    glm::mat4 viewFromEcef4(viewFromEcef);
    viewFromEcef4[3] = glm::vec4(-(viewFromEcef * glm::vec3(s.camera.ecefM)), 1.0f);
    const glm::mat4 clip = render::clipFromView(static_cast<float>(s.camera.verticalFovRad),
                                                static_cast<float>(s.camera.nearM), kAspect);
    return screenFromClip(clip * viewFromEcef4 * glm::vec4(pointEcef, 1.0f));
}

struct MotionError {
    double maxErrorPx = 0.0;     // largest |motion - reference motion| over frames and points
    double minMotionPx = 1e300;  // the reference motion per frame, smallest and largest
    double maxMotionPx = 0.0;
};

template <class Project>
MotionError motionError(Project project) {
    scene::World world(ecefScaleScene());
    const sim::Instant t0 = world.config().time.startUtc;
    const glm::dvec3 points[] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, -1}};
    MotionError e;
    scene::Snapshot prev = world.snapshot(t0);
    for (int k = 1; k <= 120; ++k) {
        scene::Snapshot cur = world.snapshot(t0.plusSeconds(k * kFrameS));
        for (const glm::dvec3& p : points) {
            const glm::dvec2 ref = screenDouble(cur, p) - screenDouble(prev, p);
            const glm::dvec2 got = project(cur, glm::vec3(p)) - project(prev, glm::vec3(p));
            e.maxErrorPx = std::max(e.maxErrorPx, glm::length(got - ref));
            e.minMotionPx = std::min(e.minMotionPx, glm::length(ref));
            e.maxMotionPx = std::max(e.maxMotionPx, glm::length(ref));
        }
        prev = cur;
    }
    return e;
}

TEST(Precision, EcefScaleSceneIsWhatTheTestClaims) {
    scene::World world(ecefScaleScene());
    const scene::Snapshot s = world.snapshot(world.config().time.startUtc);
    EXPECT_NEAR(glm::length(s.objects[0].pose.ecefM), 6378137.0, 1e-6);  // m from Earth's centre
    EXPECT_NEAR(glm::length(s.objects[0].pose.ecefM - s.camera.ecefM), 50.0, 1e-6);
    const scene::Snapshot later = world.snapshot(world.config().time.startUtc.plusSeconds(1.0));
    EXPECT_NEAR(glm::length(later.objects[0].pose.ecefM - s.objects[0].pose.ecefM), 1.0, 1e-6);  // 1 m/s
    // Float spacing at this magnitude: what the naive pipeline works with.
    const float x = static_cast<float>(s.objects[0].pose.ecefM.x);
    EXPECT_EQ(std::nextafter(x, std::numeric_limits<float>::infinity()) - x, 0.5f);
}

// The published figure (docs/scene.md) is 7.1e-5 px; the limit leaves 40% for another
// compiler's rounding (the arithmetic is float without contraction, so it is deterministic
// here). The 0.05 px this test once allowed would let a 700x regression through.
constexpr double kCameraRelativeMaxErrorPx = 1.0e-4;

TEST(Precision, CameraRelativeScreenMotionMatchesDoubleWithinPublishedFigure) {
    const MotionError e = motionError(screenCameraRelative);
    // The motion is real: 1/60 m at 50 m is about 0.33 px per frame at 1280x720, 40 degrees.
    EXPECT_GT(e.minMotionPx, 0.3);
    EXPECT_LT(e.maxMotionPx, 0.36);
    EXPECT_LT(e.maxErrorPx, kCameraRelativeMaxErrorPx) << "camera-relative float pipeline, px per frame";
    RecordProperty("camera_relative_max_error_px", std::to_string(e.maxErrorPx));
    std::printf("camera-relative: max per-frame motion error %.3g px (motion %.3f px/frame)\n", e.maxErrorPx,
                e.maxMotionPx);
}

// The positions themselves, not only their motion: render's projection of the
// camera-relative floats lands where the double pinhole puts the point, within the float
// spacing of a screen coordinate near 1000 px (6e-5 px) plus the 3.8 um rounding of the
// object's 50 m offset (about 1e-4 px at 50 m): 5e-4 px. A wrong aspect, field of view or
// y direction in either would be off by pixels.
TEST(Precision, CameraRelativeScreenPositionMatchesTheDoubleProjection) {
    scene::World world(ecefScaleScene());
    const sim::Instant t0 = world.config().time.startUtc;
    double worst = 0.0;
    for (int k = 0; k <= 120; k += 10) {
        const scene::Snapshot s = world.snapshot(t0.plusSeconds(k * kFrameS));
        for (const glm::dvec3& p : {glm::dvec3(0, 0, 0), glm::dvec3(1, 0, 0), glm::dvec3(0, 1, 0)}) {
            const glm::dvec2 ref = screenDouble(s, p);
            EXPECT_GT(ref.x, 0.0);
            EXPECT_LT(ref.x, kWidth);
            worst = std::max(worst, glm::length(screenCameraRelative(s, glm::vec3(p)) - ref));
        }
    }
    EXPECT_LT(worst, 5e-4) << "px";
    std::printf("camera-relative: max screen position error %.3g px\n", worst);
}

TEST(Precision, NaiveFloatEcefPipelineFailsTheSameTest) {
    const MotionError e = motionError(screenNaive);
    EXPECT_GT(e.maxErrorPx, 0.05) << "the naive pipeline should shake (px per frame)";
    // Half a metre of rounding at 50 m is about 10 px: it shakes, it does not drift.
    EXPECT_GT(e.maxErrorPx, 1.0);
    std::printf("naive float ECEF: max per-frame motion error %.3g px\n", e.maxErrorPx);
}

TEST(Precision, FrameLogReportsLargestFloatAndItsSpacing) {
    scene::World world(ecefScaleScene());
    const scene::Snapshot s = world.snapshot(world.config().time.startUtc);
    render::FramePrecision p;
    const FrameDesc f = render::frameFromSnapshot(s, {}, &p);
    ASSERT_EQ(f.items.size(), 2u);
    // The object is 50 m north of the eye: the largest component handed over is ~50 m,
    // whose float spacing is 2^-18 m (3.8 um), against 0.5 m for its ECEF coordinates.
    EXPECT_NEAR(p.maxMagnitudeM, 50.0f, 1e-3f);
    EXPECT_EQ(p.spacingM, std::ldexp(1.0f, -18));
    EXPECT_NE(render::describe(p).find("spacing 3.8e-06 m"), std::string::npos) << render::describe(p);
}

// Two camera-facing squares at distanceM and distanceM * 1.001; the far one is larger so
// it shows round the near one. Whichever is drawn first, the near one must win wherever
// both cover a pixel.
scene::TriangleMesh square(float half) {
    scene::TriangleMesh m;
    m.positions = {{-half, -half, 0}, {half, -half, 0}, {half, half, 0}, {-half, half, 0}};
    m.normals.assign(4, {0, 0, 1});
    m.indices = {0, 1, 2, 0, 2, 3};
    return m;
}

struct DepthResult {
    long nearPixels = 0, farPixels = 0, wrongPixels = 0;
};

DepthResult renderPair(double distanceM, bool farFirst) {
    const float d = static_cast<float>(distanceM);
    const scene::TriangleMesh nearSq = square(0.1f * d), farSq = square(0.15f * d);
    FrameDesc frame;
    frame.camera.nearM = 0.5f;  // the scene files' default near plane
    frame.lights.push_back({});
    render::DrawItem nearItem, farItem;
    nearItem.mesh = &nearSq;
    nearItem.renderFromObject[3] = glm::vec4(0.0f, 0.0f, -d, 1.0f);
    nearItem.id = 1;
    farItem.mesh = &farSq;
    farItem.renderFromObject[3] = glm::vec4(0.0f, 0.0f, -d * 1.001f, 1.0f);
    farItem.id = 2;
    if (farFirst) frame.items = {farItem, nearItem};
    else frame.items = {nearItem, farItem};
    render::RenderOptions opt;
    opt.threads = 1;
    opt.writeObjectId = true;
    render::Renderer r(opt);
    render::RenderTarget target;
    const int w = 96, h = 96;
    r.render(frame, w, h, target);
    // Pixels whose centre lies well inside the near square's footprint (0.1 / tan 20 deg
    // of the half-height = 27%), with one pixel of margin for the edge rule.
    const float f = 1.0f / std::tan(0.5f * frame.camera.verticalFovRad);
    const float nearHalfPx = 0.1f * f * 0.5f * h;
    DepthResult res;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const float cx = std::fabs(static_cast<float>(x) + 0.5f - 0.5f * w);
            const float cy = std::fabs(static_cast<float>(y) + 0.5f - 0.5f * h);
            const std::uint32_t id = target.objectId[static_cast<std::size_t>(y * w + x)];
            if (cx < nearHalfPx - 1.0f && cy < nearHalfPx - 1.0f) {
                if (id == 1u) ++res.nearPixels;
                else ++res.wrongPixels;
            } else if (cx > nearHalfPx + 1.0f || cy > nearHalfPx + 1.0f) {
                if (id == 2u) ++res.farPixels;
            }
        }
    return res;
}

TEST(Precision, AFrameConvertedOnLentWorkersEqualsTheSerialOneBitForBit) {
    // The traffic scene at a tenth (10 000 objects, ten chunks and more), on three threads
    // in reverse chunk order: the items, their order and the precision figures must be
    // those of the serial conversion. Some objects are hidden, so the chunks' counts differ.
    // The flat sky, so that the ground is an item (with the environment on it is the
    // background pass's sphere).
    scene::SceneConfig config = scene::loadSceneFile(
        std::filesystem::path(SKYLIT_SOURCE_DIR) / "config/traffic-100k.toml", {}, 0.1);
    config.sky.model = scene::SkyConfig::Model::Flat;
    scene::World w(config);
    for (std::uint32_t id = 0; id < 10000; id += 7) w.setHidden(id, true);
    const scene::Snapshot snap = w.snapshot(w.instantOfFrame(5));
    render::FramePrecision pa, pb;
    const FrameDesc a = render::frameFromSnapshot(snap, {}, &pa);
    const FrameDesc b = render::frameFromSnapshot(snap, {}, &pb, skylit::test::threeThreadsReversed);
    ASSERT_EQ(a.items.size(), b.items.size());
    ASSERT_EQ(a.items.size(), 10000u - 1429u + 1u) << "the hidden left out, the ground last";
    for (std::size_t i = 0; i < a.items.size(); ++i) {
        ASSERT_EQ(a.items[i].id, b.items[i].id) << i;
        ASSERT_EQ(a.items[i].mesh, b.items[i].mesh) << i;
        ASSERT_EQ(std::memcmp(&a.items[i].renderFromObject, &b.items[i].renderFromObject, sizeof(glm::mat4)), 0) << i;
    }
    EXPECT_EQ(a.items.back().id, render::kGroundObjectId);
    EXPECT_EQ(pa.maxMagnitudeM, pb.maxMagnitudeM);
    EXPECT_EQ(pa.itemId, pb.itemId);
    EXPECT_EQ(pa.spacingM, pb.spacingM);
}

TEST(Precision, ReversedZResolvesSurfaces01PercentApartFromHalfAMetreTo100km) {
    for (double distanceM : {0.51, 10.0, 1000.0, 100000.0}) {
        for (bool farFirst : {false, true}) {
            const DepthResult r = renderPair(distanceM, farFirst);
            EXPECT_GT(r.nearPixels, 300) << distanceM << " m";  // the squares were drawn
            EXPECT_GT(r.farPixels, 300) << distanceM << " m";
            EXPECT_EQ(r.wrongPixels, 0) << distanceM << " m, far drawn " << (farFirst ? "first" : "second");
        }
    }
}

TEST(Precision, ConventionalFloatDepthCannotSeparateThemAt100km) {
    // What reversed-Z avoids: depth = A + B / z mapping [near, far] to [0, 1] (near 0.5 m,
    // far 200 km), in float. At 100 km the 0.1% step changes depth by 5e-9, below the
    // float spacing near 1 (6e-8), so most pairs round to the same value or to the wrong
    // order. Reversed-Z (near / z) separates every one of them.
    const float nearM = 0.5f, farM = 200000.0f;
    const float a = farM / (farM - nearM), b = -farM * nearM / (farM - nearM);
    int conventionalFails = 0, reversedFails = 0, pairs = 0;
    for (int i = 0; i < 1000; ++i) {
        const float z = 99000.0f + static_cast<float>(i);
        const float z2 = z * 1.001f;
        if (!(a + b / z2 > a + b / z)) ++conventionalFails;
        if (!(nearM / z2 < nearM / z)) ++reversedFails;
        ++pairs;
    }
    EXPECT_GT(conventionalFails, pairs / 2);
    EXPECT_EQ(reversedFails, 0);
}

}  // namespace
