// The library API (include/skylit/skylit.h): the same pose given geodetically and as ECEF
// plus ecefFromBody draws the same image; the API's frames equal those of `skylit run` for
// the same scene and instant; the caller's buffer and stride; visibility; the governor's
// decisions; two Scene/Viewer pairs on two threads (no shared state); and bad input, which
// throws skylit::Error with a message naming what was wrong.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <numbers>
#include <thread>

#include "app/run.h"
#include "scene/scene_file.h"
#include "sim/time.h"
#include "skylit/skylit.h"

namespace skylit {
namespace {

constexpr double kPi = std::numbers::pi;
const std::filesystem::path kAirliner = std::filesystem::path(SKYLIT_SOURCE_DIR) / "models/airliner.obj";

// WGS84 by hand (not through sim/geodesy.h, which the API itself uses): ECEF of a geodetic
// point, and the ECEF axes of the local north, east and down directions there.
struct Local {
    double ecef[3];
    double ecefFromNed[3][3];  // columns north, east, down
};
Local localFrame(double latDeg, double lonDeg, double heightM) {
    const double a = 6378137.0, f = 1.0 / 298.257223563, e2 = f * (2.0 - f);
    const double lat = latDeg * kPi / 180.0, lon = lonDeg * kPi / 180.0;
    const double n = a / std::sqrt(1.0 - e2 * std::sin(lat) * std::sin(lat));
    Local l{};
    l.ecef[0] = (n + heightM) * std::cos(lat) * std::cos(lon);
    l.ecef[1] = (n + heightM) * std::cos(lat) * std::sin(lon);
    l.ecef[2] = (n * (1.0 - e2) + heightM) * std::sin(lat);
    const double north[3] = {-std::sin(lat) * std::cos(lon), -std::sin(lat) * std::sin(lon), std::cos(lat)};
    const double east[3] = {-std::sin(lon), std::cos(lon), 0.0};
    const double down[3] = {-std::cos(lat) * std::cos(lon), -std::cos(lat) * std::sin(lon), -std::sin(lat)};
    for (int r = 0; r < 3; ++r) {
        l.ecefFromNed[r][0] = north[r];
        l.ecefFromNed[r][1] = east[r];
        l.ecefFromNed[r][2] = down[r];
    }
    return l;
}

// The EcefPose of a GeodeticPose: ecefFromBody = ecefFromNed * Rz(yaw) Ry(pitch) Rx(roll),
// turned into a quaternion by Shepperd's method.
EcefPose ecefPoseOf(const GeodeticPose& g) {
    const Local l = localFrame(g.position.latitudeDeg, g.position.longitudeDeg, g.position.heightM);
    const double cr = std::cos(g.attitude.rollRad), sr = std::sin(g.attitude.rollRad);
    const double cp = std::cos(g.attitude.pitchRad), sp = std::sin(g.attitude.pitchRad);
    const double cy = std::cos(g.attitude.yawRad), sy = std::sin(g.attitude.yawRad);
    const double nedFromBody[3][3] = {{cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr},
                                      {sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr},
                                      {-sp, cp * sr, cp * cr}};
    double m[3][3] = {};
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
            for (int k = 0; k < 3; ++k) m[r][c] += l.ecefFromNed[r][k] * nedFromBody[k][c];
    Quaternion q;
    const double tr = m[0][0] + m[1][1] + m[2][2];
    if (tr > 0.0) {
        const double s = 2.0 * std::sqrt(1.0 + tr);
        q = {0.25 * s, (m[2][1] - m[1][2]) / s, (m[0][2] - m[2][0]) / s, (m[1][0] - m[0][1]) / s};
    } else if (m[0][0] > m[1][1] && m[0][0] > m[2][2]) {
        const double s = 2.0 * std::sqrt(1.0 + m[0][0] - m[1][1] - m[2][2]);
        q = {(m[2][1] - m[1][2]) / s, 0.25 * s, (m[0][1] + m[1][0]) / s, (m[0][2] + m[2][0]) / s};
    } else if (m[1][1] > m[2][2]) {
        const double s = 2.0 * std::sqrt(1.0 + m[1][1] - m[0][0] - m[2][2]);
        q = {(m[0][2] - m[2][0]) / s, (m[0][1] + m[1][0]) / s, 0.25 * s, (m[1][2] + m[2][1]) / s};
    } else {
        const double s = 2.0 * std::sqrt(1.0 + m[2][2] - m[0][0] - m[1][1]);
        q = {(m[1][0] - m[0][1]) / s, (m[0][2] + m[2][0]) / s, (m[1][2] + m[2][1]) / s, 0.25 * s};
    }
    return {l.ecef[0], l.ecef[1], l.ecef[2], q};
}

SceneSettings zurich() {
    SceneSettings s;
    s.origin = {47.458, 8.548, 420.0};
    s.time = {2024, 6, 21, 10, 30, 0.0};
    s.groundHeightM = 420.0;
    return s;
}

const GeodeticPose kJet{{47.458, 8.548, 1000.0}, {0.35, 0.05, 1.2}};
const GeodeticPose kEye{{47.458 - 80.0 / 111190.0, 8.548, 1010.0}, {0.0, -0.08, 0.0}};

ViewerOptions small(int threads = 2) {
    ViewerOptions o;
    o.width = 320;
    o.height = 180;
    o.threads = threads;
    return o;
}

std::vector<std::uint8_t> frameOf(Scene& scene, const ViewerOptions& o) {
    Viewer v(o);
    v.render(scene);
    const auto fb = v.framebuffer();
    return {fb.begin(), fb.end()};
}

// Pixels (of 4 bytes) whose largest channel difference exceeds `levels`.
std::size_t pixelsDiffering(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b, int levels) {
    std::size_t n = 0;
    for (std::size_t p = 0; p + 3 < a.size(); p += 4) {
        int d = 0;
        for (int c = 0; c < 4; ++c) d = std::max(d, std::abs(int(a[p + c]) - int(b[p + c])));
        if (d > levels) ++n;
    }
    return n;
}

TEST(EmbedApi, GeodeticAndEcefPosesDrawTheSameImage) {
    Scene geo(zurich()), ecef(zurich());
    const ObjectId a = geo.addObject("jet", kAirliner);
    const ObjectId b = ecef.addObject("jet", kAirliner);
    geo.setPose(a, kJet);
    geo.setCamera(kEye, 40.0);
    ecef.setPose(b, ecefPoseOf(kJet));
    ecef.setCamera(ecefPoseOf(kEye), 40.0);
    Viewer v(small());
    const FrameStats& s = v.render(geo);
    EXPECT_EQ(s.objectsPerTier[0], 1u);
    const auto fb = v.framebuffer();
    const std::vector<std::uint8_t> imageGeo(fb.begin(), fb.end());
    const std::vector<std::uint8_t> imageEcef = frameOf(ecef, small());
    ASSERT_EQ(imageGeo.size(), 320u * 180u * 4u);
    // The jet is in view and covers a good part of the frame (so equal is not trivially so).
    Scene empty(zurich());
    empty.setCamera(kEye, 40.0);
    const std::size_t jetPixels = pixelsDiffering(imageGeo, frameOf(empty, small()), 0);
    EXPECT_GT(jetPixels, 320u * 180u / 50) << "the jet should cover over 2 % of the frame";
    // Tolerance: the two paths round differently (degrees vs radians, matrix vs
    // quaternion), about 1e-15 rad, which may move an edge pixel; within 1 level of 255 on
    // 99.9 % of pixels.
    const std::size_t differing = pixelsDiffering(imageGeo, imageEcef, 1);
    EXPECT_LE(differing, 320u * 180u / 1000);
    // The tolerance can fail: 0.01 rad (0.6 degrees) more yaw moves the jet's outline.
    GeodeticPose turned = kJet;
    turned.attitude.yawRad += 0.01;
    Scene control(zurich());
    control.setPose(control.addObject("jet", kAirliner), ecefPoseOf(turned));
    control.setCamera(ecefPoseOf(kEye), 40.0);
    EXPECT_GT(pixelsDiffering(imageGeo, frameOf(control, small()), 1), 320u * 180u / 1000);
    std::printf("geodetic vs ECEF: %zu of %u pixels differ by more than 1 level (%zu cover the jet)\n", differing,
                320u * 180u, jetPixels);
}

// The library draws through the same frame loop as `skylit run` (embed/frame_loop.h): with
// the file's smoothed chase camera, whose lag is the World's fixed-step state, frame f set
// through setTimeUtc equals run's frame f byte for byte, every frame of the sequence.
app::RunResult runFrames(const std::vector<std::string>& overrides, int frames) {
    app::RunOptions o;
    o.embedded = true;
    o.embeddedBaseDir = SKYLIT_SOURCE_DIR;
    o.overrides = overrides;
    o.frames = frames;
    o.every = 0;
    o.threads = 2;
    o.writeProfile = false;
    o.keepFrames = true;
    o.keepRecords = false;
    return app::runScene(o);
}

TEST(EmbedApi, SmoothedChaseFramesEqualThoseOfSkylitRunByteForByte) {
    const std::vector<std::string> overrides = {"output.width=160", "output.height=90"};
    constexpr int kFrames = 40;
    const app::RunResult run = runFrames(overrides, kFrames);
    ASSERT_EQ(run.frames.size(), static_cast<std::size_t>(kFrames));

    Scene scene = Scene::fromToml(scene::embeddedDefaultScene(), "<embedded>", SKYLIT_SOURCE_DIR, overrides);
    const scene::SceneConfig cfg = scene::parseSceneText(scene::embeddedDefaultScene(), "<embedded>", SKYLIT_SOURCE_DIR,
                                                         overrides);
    ASSERT_EQ(cfg.camera.mode, scene::CameraMode::Chase);
    ASSERT_GT(cfg.camera.chaseTimeConstantS, 0.0) << "the camera must be smoothed for this test";
    ViewerOptions vo = scene.viewerOptions();
    vo.threads = 1;  // another thread count than run's: the frames do not depend on it
    Viewer viewer(vo);
    for (int f = 0; f < kFrames; ++f) {
        // run's instant of frame f, to the nanosecond (ISO 8601 with nine digits is exact).
        const sim::Instant t = cfg.time.startUtc.plusSeconds(f / cfg.output.frameRateHz * cfg.time.rate);
        scene.setTimeUtc(t.toIso8601Utc(9));
        ASSERT_EQ(sim::Instant::parseIso8601(t.toIso8601Utc(9)).taiNanoseconds(), t.taiNanoseconds());
        viewer.render(scene);
        const auto fb = viewer.framebuffer();
        ASSERT_EQ(fb.size(), run.frames[static_cast<std::size_t>(f)].size() * 4);
        ASSERT_EQ(std::memcmp(fb.data(), run.frames[static_cast<std::size_t>(f)].data(), fb.size()), 0)
            << "frame " << f;
    }
    // The equality is not that of a rigid camera: without the lag the frames differ.
    const app::RunResult rigid = runFrames({"output.width=160", "output.height=90", "camera.chase.time_constant_s=0"},
                                           kFrames);
    EXPECT_NE(rigid.frames.back(), run.frames.back()) << "the chase camera's lag shows in the frame";
    EXPECT_NE(run.frames.front(), run.frames.back()) << "the scene moves over the sequence";
}

TEST(EmbedApi, APosedFileObjectLeavesItsMotionAndTheFileCameraFollowsIt) {
    // The default scene with every object hidden but the chase camera's target, which is
    // posed at one fixed point: half a second apart (the file would have flown it 40 m
    // on), the frames are the same, so the camera follows the pose, not the file's motion.
    Scene scene = Scene::fromToml(scene::embeddedDefaultScene(), "<embedded>", SKYLIT_SOURCE_DIR,
                                  {"output.width=160", "output.height=90", "camera.chase.time_constant_s=0"});
    const ObjectId lead = scene.findObject("lead");
    for (ObjectId id = 0; id < scene.objectCount(); ++id) scene.setVisible(id, id == lead);
    Viewer viewer(scene.viewerOptions());
    auto frameAt = [&](double second) {
        scene.setTimeUtc(UtcTime{2024, 6, 21, 8, 0, second});
        viewer.render(scene);
        const auto fb = viewer.framebuffer();
        return std::vector<std::uint8_t>(fb.begin(), fb.end());
    };
    const std::vector<std::uint8_t> flown0 = frameAt(0.0);
    scene.setPose(lead, GeodeticPose{{46.8, 7.2, 1200.0}, {0.2, 0.0, 2.0}});
    const std::vector<std::uint8_t> posed0 = frameAt(0.0), posed1 = frameAt(0.5);
    EXPECT_LE(pixelsDiffering(posed0, posed1, 1), posed0.size() / 4 / 1000);
    EXPECT_GT(pixelsDiffering(posed0, flown0, 1), posed0.size() / 4 / 100) << "the pose changed nothing";
    scene.setVisible(lead, false);
    EXPECT_GT(pixelsDiffering(posed0, frameAt(0.0), 0), posed0.size() / 4 / 100) << "the target is not in view";
}

TEST(EmbedApi, RendersIntoTheCallersBufferAtItsStride) {
    Scene scene(zurich());
    scene.setPose(scene.addObject("jet", kAirliner), kJet);
    scene.setCamera(kEye, 40.0);
    Viewer v(small());
    const std::size_t stride = 4 * 320 + 12;
    std::vector<std::uint8_t> buffer(stride * 180, 0xAB);
    const FrameStats& s = v.render(scene, buffer, stride);
    EXPECT_GE(s.copyMs, 0.0);
    EXPECT_GE(s.totalMs, s.renderMs);
    const auto fb = v.framebuffer();
    for (std::size_t y = 0; y < 180; ++y) {
        ASSERT_EQ(std::memcmp(buffer.data() + y * stride, fb.data() + y * 4 * 320, 4 * 320), 0) << "row " << y;
        for (std::size_t x = 4 * 320; x < stride; ++x) ASSERT_EQ(buffer[y * stride + x], 0xAB) << "padding written";
    }
}

TEST(EmbedApi, AnAddedObjectIsHiddenUntilPosedAndSetVisibleHidesIt) {
    Scene scene(zurich());
    const ObjectId jet = scene.addObject("jet", kAirliner);
    scene.setCamera(kEye, 40.0);
    Viewer v(small());
    EXPECT_EQ(v.render(scene).objectsPerTier[0], 0u);
    scene.setPose(jet, kJet);
    EXPECT_EQ(v.render(scene).objectsPerTier[0], 1u);
    scene.setVisible(jet, false);
    EXPECT_EQ(v.render(scene).objectsPerTier[0], 0u);
    EXPECT_EQ(scene.findObject("jet"), jet);
    EXPECT_EQ(scene.objectName(jet), "jet");
}

TEST(EmbedApi, AMeshGivenInCodeIsDrawn) {
    Scene scene(zurich());
    // A 20 m square in the body y-z plane, wound counter-clockwise seen from -x: level and
    // facing south (yaw 0), it faces the eye, which looks north along its own body x.
    Mesh quad;
    quad.positions = {0, -10, -10, 0, 10, -10, 0, 10, 10, 0, -10, 10};
    quad.indices = {0, 2, 1, 0, 3, 2};
    const ObjectId id = scene.addObject("board", quad);
    scene.setPose(id, GeodeticPose{kJet.position, {}});
    scene.setCamera(kEye, 40.0);
    Viewer v(small());
    const FrameStats& s = v.render(scene);
    EXPECT_EQ(s.objectsPerTier[0], 1u);
    EXPECT_GT(s.pixelsShaded, 0u);
}

TEST(EmbedApi, TheGovernorReportsItsDecisions) {
    Scene scene(zurich());
    scene.setPose(scene.addObject("jet", kAirliner), kJet);
    scene.setCamera(kEye, 40.0);
    ViewerOptions o = small();
    o.governor = true;
    o.budgetMs = 1e-6;  // no frame fits: the jet goes down a tier per decision
    Viewer v(o);
    std::size_t decisions = 0;
    for (int f = 0; f < 4; ++f) {
        const FrameStats& s = v.render(scene);
        EXPECT_EQ(s.frame, f);
        decisions += s.decisions.size();
        for (const GovernorDecision& d : s.decisions) {
            EXPECT_EQ(d.object, 0u);
            EXPECT_EQ(d.toTier, d.fromTier + 1);
            EXPECT_EQ(d.reason, "over budget");
        }
    }
    EXPECT_GE(decisions, 1u);
    EXPECT_EQ(Viewer::tierName(3).rfind("flat", 0), 0u) << Viewer::tierName(3);
}

TEST(EmbedApi, PairsOnTwoThreadsShareNothing) {
    auto draw = [] {
        Scene scene(zurich());
        scene.setPose(scene.addObject("jet", kAirliner), kJet);
        scene.setCamera(kEye, 40.0);
        return frameOf(scene, small(1));
    };
    const std::vector<std::uint8_t> alone = draw();
    std::vector<std::uint8_t> a, b;
    std::thread ta([&] { a = draw(); }), tb([&] { b = draw(); });
    ta.join();
    tb.join();
    EXPECT_EQ(a, alone);
    EXPECT_EQ(b, alone);
}

// Runs f, expecting skylit::Error whose message contains `part`.
template <class F>
void expectError(F&& f, const std::string& part) {
    try {
        f();
        ADD_FAILURE() << "no skylit::Error; expected one mentioning \"" << part << "\"";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    }
}

TEST(EmbedApi, BadInputThrowsErrorWithAMessage) {
    Scene scene(zurich());
    const ObjectId jet = scene.addObject("jet", kAirliner);
    const double nan = std::nan("");
    expectError([&] { scene.setPose(jet, GeodeticPose{{nan, 8.0, 0.0}, {}}); }, "latitudeDeg is nan");
    expectError([&] { scene.setPose(jet, GeodeticPose{{91.0, 8.0, 0.0}, {}}); }, "[-90, 90]");
    expectError([&] { scene.setPose(jet, GeodeticPose{{47.0, 8.0, 0.0}, {0.0, INFINITY, 0.0}}); }, "pitchRad");
    expectError([&] { scene.setPose(jet, EcefPose{4e6, 6e5, 4.7e6, {0, 0, 0, 0}}); }, "non-zero quaternion");
    expectError([&] { scene.setPose(7, kJet); }, "object id 7: no such object");
    expectError([&] { scene.setVisible(99, true); }, "object id 99");
    expectError([&] { scene.findObject("nobody"); }, "nobody");
    expectError([&] { scene.addObject("jet", kAirliner); }, "already has an object");
    expectError([&] { scene.addObject("ghost", std::filesystem::path("/nonexistent/ghost.obj")); }, "ghost.obj");
    expectError([&] { scene.addObject("big", kAirliner, {}, 0.0); }, "scale");
    Mesh bad;
    bad.positions = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    bad.indices = {0, 1, 5};
    expectError([&] { scene.addObject("bad", bad); }, "index 2 is 5");
    expectError([&] { scene.setCamera(kEye, 0.5); }, "verticalFovDeg");
    expectError([&] { scene.setTimeUtc("2024-13-01T00:00:00Z"); }, "month");
    expectError([&] { scene.setTimeUtc(UtcTime{1900, 1, 1, 0, 0, 0.0}); }, "1950");
    expectError([] { Scene::fromFile("/nonexistent/scene.toml"); }, "/nonexistent/scene.toml");
    expectError([] { Scene::fromToml("[origin]\nlat_deg = 'north'\n", "bad.toml", "."); }, "bad.toml:");
    expectError([] { Viewer v(ViewerOptions{0, 100}); }, "width = 0");
    // The failed calls changed nothing: the scene still has its one hidden object.
    EXPECT_EQ(scene.objectCount(), 1u);
    Viewer v(small());
    std::vector<std::uint8_t> tooSmall(4 * 320 * 180 - 1);
    expectError([&] { v.render(scene, tooSmall, 4 * 320); }, "expected at least");
    expectError([&] { v.render(scene, tooSmall, 4 * 319); }, "strideBytes");
    EXPECT_EQ(v.lastStats().frame, 0) << "a rejected buffer renders nothing";
    EXPECT_TRUE(v.framebuffer().empty());
}

}  // namespace
}  // namespace skylit
