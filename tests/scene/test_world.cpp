// World and Snapshot: meshes loaded once and shared, scripted paths flown at their
// altitude, radius and speed with coordinated roll, attitudes in each object's own NED
// frame (the 2.7 degree case at 300 km), trajectories matching the interpolator, the sky
// and the sun by elevation, located errors for what cannot be loaded, and culling before
// posing (a position bound that holds, unposed objects out of view, the rest bit for bit).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <thread>

#include "base/error.h"
#include "scene/scene_file.h"
#include "scene/world.h"
#include "sim/geodesy.h"
#include "sim/trajectory.h"
#include "sim/trajectory_interp.h"

namespace {

using namespace skylit::scene;
using skylit::InputError;
using skylit::sim::Geodetic;
using skylit::sim::Instant;

constexpr double kDeg = 3.14159265358979323846 / 180.0;
const std::filesystem::path kRoot(SKYLIT_SOURCE_DIR);

SceneConfig sceneWith(const std::string& objects, const std::vector<std::string>& overrides = {}) {
    const std::string text = "[origin]\nlat_deg = 47.0\nlon_deg = 8.0\n[time]\nstart_utc = 2024-06-21T10:00:00Z\n" +
                             objects;
    return parseSceneText(text, "test.toml", kRoot, overrides);
}

double angleDeg(const glm::dvec3& a, const glm::dvec3& b) {
    return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b)) / kDeg;
}

TEST(World, DefaultSceneSharesOneMeshAcrossItsAircraft) {
    World w(loadSceneFile(kRoot / "config/default.toml"));
    EXPECT_EQ(w.names().size(), 111u);
    EXPECT_EQ(w.meshCount(), 3u);  // the airliner and its far level, once each, and the ground grid
    const Snapshot s = w.snapshot(w.instantOfFrame(30));
    ASSERT_EQ(s.objects.size(), 111u);
    EXPECT_EQ(s.objects[0].mesh, s.objects[110].mesh);
    EXPECT_EQ(w.names()[1], "ring#0");
    EXPECT_EQ(w.names()[w.cameraTarget()], "lead");
    EXPECT_NEAR(s.sceneSeconds, 0.5, 1e-9);
    EXPECT_TRUE(s.groundVisible);
    // 10:00 UTC in June over Switzerland: the sun is high, so it lights the scene.
    EXPECT_GT(s.sun.elevationDeg, 40.0);
    ASSERT_EQ(s.lights.size(), 1u);
    EXPECT_NEAR(glm::length(s.lights[0].towardLightEnu - s.sun.enu), 0.0, 1e-15);
}

void expectSameCamera(const CameraPose& a, const CameraPose& b, const char* what) {
    EXPECT_EQ(std::memcmp(&a.ecefM, &b.ecefM, sizeof a.ecefM), 0) << what;
    EXPECT_EQ(std::memcmp(&a.enuFromView, &b.enuFromView, sizeof a.enuFromView), 0) << what;
}

TEST(World, TheFixedStepsAreTheSameHoweverTheInstantsAreAskedFor) {
    // The chase camera (the World's one state) advances on the 120 Hz steps. A World asked
    // for a snapshot at every step, one advanced to every step, and one asked only for the
    // last instant must agree bit for bit: the steps are the World's, not the caller's.
    World a(loadSceneFile(kRoot / "config/default.toml")), b(loadSceneFile(kRoot / "config/default.toml")),
        c(loadSceneFile(kRoot / "config/default.toml"));
    for (int k = 0; k < 240; ++k) {
        (void)a.snapshot(a.instantOfStep(k));
        b.advanceTo(b.instantOfStep(k));
    }
    const skylit::sim::Instant t = a.instantOfFrame(0).plusSeconds(2.01);
    const Snapshot sa = a.snapshot(t), sb = b.snapshot(t), sc = c.snapshot(t);
    expectSameCamera(sa.camera, sb.camera, "snapshot vs advanceTo");
    expectSameCamera(sa.camera, sc.camera, "every step vs the last instant alone");
    EXPECT_EQ(c.stepsTaken(), 242);  // steps 0..241 are at or before 2.01 s, none on it
    // And the lag is real: another step rate gives another camera.
    World d(loadSceneFile(kRoot / "config/default.toml", {"time.step_hz=10"}));
    const Snapshot sd = d.snapshot(t);
    EXPECT_NE(sa.camera.ecefM.x, sd.camera.ecefM.x);
}

TEST(World, AJumpRestartsTheStepsAtTheInstantAndCostsNoCatchUp) {
    World w(loadSceneFile(kRoot / "config/default.toml"));
    const skylit::sim::Instant start = w.instantOfFrame(0);
    (void)w.snapshot(start.plusSeconds(1.0));
    const std::int64_t before = w.stepsTaken();
    EXPECT_EQ(before, 120);  // steps 0..119; step 120 is on the instant itself
    // An hour later is a jump (over kMaxCatchUpVirtualS): one step, not 432 000.
    (void)w.snapshot(start.plusSeconds(3601.0 + 0.5 / 120.0));
    EXPECT_EQ(w.stepsTaken() - before, 1);
    // Back in time is a jump too: the lag restarts there, so the camera depends on nothing
    // before the jump (a World that jumped back from the hour alone sees the same).
    const skylit::sim::Instant back = start.plusSeconds(5.0 + 0.25 / 120.0);
    const Snapshot s = w.snapshot(back);
    World other(loadSceneFile(kRoot / "config/default.toml"));
    (void)other.snapshot(start.plusSeconds(3601.0 + 0.5 / 120.0));
    expectSameCamera(s.camera, other.snapshot(back).camera, "a jump back");
}

TEST(World, HeldPosesReplaceTheMotionAndTheCameraFollowsThem) {
    World w(loadSceneFile(kRoot / "config/default.toml"));
    const std::uint32_t target = w.cameraTarget();
    const skylit::sim::Instant t0 = w.instantOfFrame(0);
    const Snapshot before = w.snapshot(t0);
    BodyPose p = before.objects[target].pose;
    p.geodetic.heightM += 500.0;
    p.ecefM = skylit::sim::ecefFromGeodetic(p.geodetic);
    w.setPose(target, p);
    const Snapshot s = w.snapshot(t0.plusSeconds(30.0));
    EXPECT_EQ(s.objects[target].pose.ecefM, p.ecefM);  // held whatever t
    EXPECT_TRUE(s.objects[target].visible);
    // 30 s of steps behind a target that stands still: the chase lag has converged, so the
    // eye is the chase offset from the held pose (within 1 mm).
    const glm::dvec3 want = p.ecefM + s.frame.ecefFromEnu * chaseOffsetEnu(s.frame, p, w.config().camera.chaseDistanceM,
                                                                           w.config().camera.chaseHeightM);
    EXPECT_LT(glm::length(s.camera.ecefM - want), 1e-3);  // m
    w.setHidden(target, true);
    EXPECT_FALSE(w.snapshot(t0.plusSeconds(31.0)).objects[target].visible);
}

TEST(World, AHiddenTargetIsNotDrawnButTheCameraStillFollowsIt) {
    // A cockpit or chase view with the own aircraft hidden: hiding stops the drawing only.
    World hidden(loadSceneFile(kRoot / "config/default.toml")), shown(loadSceneFile(kRoot / "config/default.toml"));
    hidden.setHidden(hidden.cameraTarget(), true);
    for (int f = 0; f < 120; f += 7) {
        const Snapshot a = hidden.snapshot(hidden.instantOfFrame(f)), b = shown.snapshot(shown.instantOfFrame(f));
        ASSERT_FALSE(a.objects[hidden.cameraTarget()].visible);
        expectSameCamera(a.camera, b.camera, "hidden target");
    }
}

TEST(World, StepsNearTheEndOfTimeAndAtAbsurdRatesNeitherThrowNorOverflow) {
    // One step every 1000 s of sim time, starting a minute before the end of 2100: the step
    // after the frame's instant lies past the Instant range and must count as "after t".
    SceneConfig late = loadSceneFile(kRoot / "config/default.toml");
    late.time.startUtc = Instant::fromUtc(2100, 12, 31, 23, 58, 0.0);
    late.time.rate = 1000.0;
    late.time.stepHz = 1.0;
    World a(late);
    EXPECT_NO_THROW((void)a.snapshot(late.time.startUtc.plusSeconds(80.0)));
    // 10 000 steps a second at a rate of 1e-9: 75 years on is 2.4e22 steps, beyond what a
    // step index holds; no step is taken (UBSan flags the overflowing cast this replaced).
    SceneConfig slow = loadSceneFile(kRoot / "config/default.toml");
    slow.time.rate = 1e-9;
    slow.time.stepHz = 10000.0;
    World b(slow);
    const Snapshot s = b.snapshot(Instant::fromUtc(2099, 6, 21, 12, 0, 0.0));
    EXPECT_TRUE(std::isfinite(s.camera.ecefM.x));
    EXPECT_EQ(b.stepsTaken(), 0);
}

TEST(World, ASnapshotPosedInParallelEqualsTheSerialOneBitForBit) {
    // The lent parallel-for runs the chunks on three threads, in reverse order, so a chunk
    // that wrote outside its objects or a shared cursor would show.
    World a(loadSceneFile(kRoot / "config/stress.toml")), b(loadSceneFile(kRoot / "config/stress.toml"));
    int chunks = 0;
    const World::ParallelFor threeThreads = [&chunks](int n, const std::function<void(int)>& fn) {
        chunks = n;
        std::vector<std::thread> ts;
        for (int k = 0; k < 3; ++k) {
            ts.emplace_back([&, k] {
                for (int i = n - 1 - k; i >= 0; i -= 3) fn(i);
            });
        }
        for (auto& t : ts) t.join();
    };
    for (int f : {0, 37, 600}) {
        const Snapshot sa = a.snapshot(a.instantOfFrame(f));
        const Snapshot sb = b.snapshot(b.instantOfFrame(f), threeThreads);
        ASSERT_GT(chunks, 1) << "stress.toml's 1100 objects must be split";
        ASSERT_EQ(sa.objects.size(), sb.objects.size());
        for (std::size_t i = 0; i < sa.objects.size(); ++i) {
            const ObjectState &x = sa.objects[i], &y = sb.objects[i];
            ASSERT_EQ(x.id, y.id);
            ASSERT_EQ(x.visible, y.visible);
            ASSERT_EQ(x.mesh == nullptr, y.mesh == nullptr);
            ASSERT_EQ(std::memcmp(&x.pose.ecefM, &y.pose.ecefM, sizeof x.pose.ecefM), 0) << "object " << i;
            ASSERT_EQ(std::memcmp(&x.pose.enuFromBody, &y.pose.enuFromBody, sizeof x.pose.enuFromBody), 0)
                << "object " << i;
        }
        EXPECT_EQ(sa.camera.ecefM, sb.camera.ecefM);
    }
}

// The slow reference for scripted poses: the path's formulas evaluated from the scene
// file's values alone, with nothing formed ahead and every frame built afresh (each
// geodetic conversion and local frame its own call), as World did before it cached the
// unchanging parts of a path. World must equal it bit for bit.
BodyPose referenceScriptedPose(const SceneFrame& frame, const ObjectConfig& o, int k, double sceneSeconds) {
    const MotionConfig& m = o.motion;
    const double pi = 3.14159265358979323846;
    const double length = m.kind == MotionKind::Circle        ? 2.0 * pi * m.radiusM
                          : m.kind == MotionKind::FigureEight ? 4.0 * pi * m.radiusM
                                                              : m.lengthM;
    const glm::dvec3 offset = o.offsetEnuM + static_cast<double>(k) * o.offsetStepEnuM;
    double s = std::fmod((m.phaseDeg + k * o.phaseStepDeg) / 360.0 * length + m.speedMps * sceneSeconds, length);
    if (s < 0.0) s += length;
    const double r = m.radiusM;
    double e = 0, n = 0, te = 0, tn = 0, curvature = 0;
    if (m.kind == MotionKind::Circle) {
        const double a = m.clockwise ? -s / r : s / r;
        e = r * std::cos(a), n = r * std::sin(a);
        te = m.clockwise ? std::sin(a) : -std::sin(a), tn = m.clockwise ? -std::cos(a) : std::cos(a);
        curvature = m.clockwise ? -1.0 / r : 1.0 / r;
    } else if (m.kind == MotionKind::FigureEight) {
        const double half = 2.0 * pi * r;
        const bool east = s < half;
        const double a = east ? pi + s / r : -(s - half) / r;
        e = (east ? r : -r) + r * std::cos(a), n = r * std::sin(a);
        te = east ? -std::sin(a) : std::sin(a), tn = east ? std::cos(a) : -std::cos(a);
        curvature = east ? 1.0 / r : -1.0 / r;
    } else {
        const double h = m.headingDeg * kDeg, d = s - 0.5 * m.lengthM;
        e = d * std::sin(h), n = d * std::cos(h), te = std::sin(h), tn = std::cos(h);
    }
    double heightM = m.altitudeM + offset.z;
    if (m.climbDeg != 0.0) heightM += (s - 0.5 * length) * std::tan(m.climbDeg * kDeg);
    const glm::dmat3 ecefFromCentreEnu = skylit::sim::ecefFromEnu(m.centreLatDeg, m.centreLonDeg);
    const glm::dvec3 onPlane = skylit::sim::ecefFromGeodetic({m.centreLatDeg, m.centreLonDeg, 0.0}) +
                               ecefFromCentreEnu * glm::dvec3(e + offset.x, n + offset.y, 0.0);
    Geodetic g = skylit::sim::geodeticFromEcef(onPlane);
    g.heightM = heightM;
    const glm::dvec3 tangentNed = skylit::sim::nedFromEcef(g.latDeg, g.lonDeg) *
                                  (ecefFromCentreEnu * glm::dvec3(te, tn, 0.0));
    skylit::sim::HeadingPitchRoll hpr;
    hpr.headingDeg = std::atan2(tangentNed.y, tangentNed.x) / kDeg;
    hpr.pitchDeg = m.climbDeg;
    hpr.rollDeg = -std::atan(m.speedMps * m.speedMps * curvature / kStandardGravity) / kDeg;
    BodyPose p;
    p.ecefM = skylit::sim::ecefFromGeodetic(g);
    p.geodetic = g;
    p.enuFromBody = glm::normalize(glm::quat_cast(frame.enuFromEcef) * skylit::sim::ecefFromBodyQuat(g, hpr));
    return p;
}

TEST(World, ScriptedPosesEqualTheUncachedReferenceBitForBit) {
    // The traffic scene at a hundredth: circles both ways, figure-eights, level, climbing
    // and descending legs, 1000 objects in nine groups.
    const SceneConfig cfg = loadSceneFile(kRoot / "config/traffic-100k.toml", {}, 0.01);
    World w(cfg);
    for (int f : {0, 1, 977, 60000}) {
        const Snapshot snap = w.snapshot(w.instantOfFrame(f));
        std::size_t i = 0;
        for (const ObjectConfig& o : cfg.objects) {
            for (int k = 0; k < o.count; ++k, ++i) {
                const BodyPose ref = referenceScriptedPose(w.frame(), o, k, snap.sceneSeconds);
                const BodyPose& got = snap.objects[i].pose;
                ASSERT_EQ(std::memcmp(&got.ecefM, &ref.ecefM, sizeof ref.ecefM), 0) << o.name << "#" << k;
                ASSERT_EQ(std::memcmp(&got.geodetic, &ref.geodetic, sizeof ref.geodetic), 0) << o.name << "#" << k;
                ASSERT_EQ(std::memcmp(&got.enuFromBody, &ref.enuFromBody, sizeof ref.enuFromBody), 0)
                    << o.name << "#" << k;
            }
        }
        ASSERT_EQ(i, snap.objects.size());
    }
}

TEST(World, AClimbingLegPassesItsAltitudeAtTheCentreNoseUpByItsAngle) {
    // 10 km east at 5 degrees from 1000 m at the centre: 1000 -+ 5000 tan 5 at the ends.
    World w(
        sceneWith("[[objects]]\nname = \"c\"\nmodel = \"models/airliner.obj\"\n"
                  "motion = { type = \"line\", centre_lat_deg = 47.0, centre_lon_deg = 8.0, altitude_m = 1000.0, "
                  "heading_deg = 90.0, length_m = 10000.0, speed_mps = 100.0, climb_deg = 5.0 }\n"));
    const double rise = 5000.0 * std::tan(5.0 * kDeg);
    const Instant t0 = w.instantOfFrame(0);
    EXPECT_NEAR(w.snapshot(t0).objects[0].pose.geodetic.heightM, 1000.0 - rise, 1e-6);                           // m
    EXPECT_NEAR(w.snapshot(t0.plusSeconds(50.0)).objects[0].pose.geodetic.heightM, 1000.0, 1e-6);                // m
    EXPECT_NEAR(w.snapshot(t0.plusSeconds(99.0)).objects[0].pose.geodetic.heightM, 1000.0 + 0.98 * rise, 1e-6);  // m
    const BodyPose p = w.snapshot(t0.plusSeconds(50.0)).objects[0].pose;
    const glm::dvec3 noseEnu = p.enuFromBody * glm::dvec3(1.0, 0.0, 0.0);
    EXPECT_NEAR(std::asin(noseEnu.z) / kDeg, 5.0, 1e-6);  // degrees (at the origin, ENU is the local frame)
    EXPECT_THROW(
        sceneWith("[[objects]]\nname = \"c\"\nmodel = \"models/airliner.obj\"\n"
                  "motion = { type = \"line\", centre_lat_deg = 47.0, centre_lon_deg = 8.0, altitude_m = 100.0, "
                  "length_m = 100000.0, climb_deg = 5.0 }\n"),
        InputError)
        << "the leg's low end would be 4 km under the ellipsoid";
}

TEST(World, CircleIsFlownAtItsAltitudeRadiusAndSpeedWithCoordinatedRoll) {
    World w(sceneWith(R"([[objects]]
model = "models/sphere-1600.obj"
motion = { type = "circle", centre_lat_deg = 47.0, centre_lon_deg = 8.0, altitude_m = 1500.0, radius_m = 3000.0, speed_mps = 120.0 }
)"));
    const Instant t0 = w.config().time.startUtc;
    const SceneFrame frame(w.config().origin);
    const Snapshot a = w.snapshot(t0);
    // Phase 0: east of the centre, flying north (counter-clockwise), left wing down.
    const glm::dvec3 enu = frame.enuPointFromEcef(a.objects[0].pose.ecefM);
    EXPECT_NEAR(std::hypot(enu.x, enu.y), 3000.0, 1.0);  // m: the plane's drop is put back as height
    EXPECT_NEAR(enu.y, 0.0, 1e-6);
    EXPECT_NEAR(a.objects[0].pose.geodetic.heightM, 1500.0, 1e-6);
    const glm::dquat nedFromBody = glm::quat_cast(skylit::sim::nedFromEcef(a.objects[0].pose.geodetic.latDeg,
                                                                           a.objects[0].pose.geodetic.lonDeg) *
                                                  frame.ecefFromEnu) *
                                   a.objects[0].pose.enuFromBody;
    const auto hpr = skylit::sim::headingPitchRollFromNedFromBody(nedFromBody);
    const double headingDeg = hpr.headingDeg > 180.0 ? hpr.headingDeg - 360.0 : hpr.headingDeg;
    EXPECT_NEAR(headingDeg, 0.0, 0.05);  // degrees; the frames at centre and aircraft differ by 0.027
    EXPECT_NEAR(hpr.pitchDeg, 0.0, 1e-9);
    EXPECT_NEAR(hpr.rollDeg, -std::atan(120.0 * 120.0 / (9.80665 * 3000.0)) / kDeg, 1e-9);
    // Speed over 10 ms, from the ECEF positions.
    const Snapshot b = w.snapshot(t0.plusSeconds(0.01));
    const double v = glm::length(b.objects[0].pose.ecefM - a.objects[0].pose.ecefM) / 0.01;
    EXPECT_NEAR(v, 120.0, 0.05);  // m/s: altitude scaling (1 + h/R) is 2.4e-4
    // Each snapshot depends on t alone.
    const Snapshot again = w.snapshot(t0);
    EXPECT_EQ(again.objects[0].pose.ecefM, a.objects[0].pose.ecefM);
}

TEST(World, FigureEightHeadingIsContinuousWhereTheCirclesMeet) {
    World w(sceneWith(R"([[objects]]
model = "models/sphere-1600.obj"
motion = { type = "figure-eight", centre_lat_deg = 47.0, centre_lon_deg = 8.0, altitude_m = 900.0, radius_m = 1000.0, speed_mps = 100.0 }
)"));
    const SceneFrame frame(w.config().origin);
    const double lap = 2.0 * 3.14159265358979323846 * 1000.0 / 100.0;  // s per circle
    const Instant t0 = w.config().time.startUtc;
    auto forward = [&](double s) {
        return glm::mat3_cast(w.snapshot(t0.plusSeconds(s)).objects[0].pose.enuFromBody)[0];
    };
    // Through the crossing (s = one lap) the nose turns 2 * 0.01 s * 0.1 rad/s at most.
    EXPECT_LT(angleDeg(forward(lap - 0.01), forward(lap + 0.01)), 0.12);
    // Both lobes head south at the centre.
    EXPECT_NEAR(angleDeg(forward(0.0), {0, -1, 0}), 0.0, 0.05);
    EXPECT_NEAR(angleDeg(forward(lap), {0, -1, 0}), 0.0, 0.05);
    const glm::dvec3 mid = frame.enuPointFromEcef(w.snapshot(t0.plusSeconds(0.5 * lap)).objects[0].pose.ecefM);
    EXPECT_NEAR(mid.x, 2000.0, 1.0);  // m: the far side of the east circle
}

TEST(World, AttitudeUsesTheObjectsOwnNedFrame300kmOut) {
    // Level, heading north, 300 km east of the origin: its body z must be the local down
    // there, which is 2.7 degrees from the origin's down.
    const Geodetic far = skylit::sim::geodeticFromEnu({47.0, 8.0, 0.0}, {300000.0, 0.0, 0.0});
    const std::string obj =
        "[[objects]]\nmodel = \"models/sphere-1600.obj\"\nmotion = { type = \"static\", lat_deg = " +
        std::to_string(far.latDeg) + ", lon_deg = " + std::to_string(far.lonDeg) + ", height_m = 1000.0 }\n";
    World w(sceneWith(obj));
    const Snapshot s = w.snapshot(w.config().time.startUtc);
    const glm::dmat3 enuFromBody = glm::mat3_cast(s.objects[0].pose.enuFromBody);
    const Geodetic& at = s.objects[0].pose.geodetic;
    const glm::dvec3 localDown = s.frame.enuFromLocalEnu(at.latDeg, at.lonDeg) * glm::dvec3(0, 0, -1);
    EXPECT_LT(angleDeg(enuFromBody[2], localDown), 1e-9);  // degrees
    const double offOrigin = angleDeg(enuFromBody[2], {0, 0, -1});
    EXPECT_NEAR(offOrigin, 2.7, 0.05);  // what a shared origin frame would get wrong
    // Its nose points at its own north: horizontal there.
    EXPECT_NEAR(glm::dot(enuFromBody[0], -localDown), 0.0, 1e-12);
}

TEST(World, TrajectoryObjectsMatchTheInterpolator) {
    World w(loadSceneFile(kRoot / "config/replay-acmi.toml"));
    EXPECT_EQ(w.names().size(), 11u);  // 14 recorded, less 3 bullseyes (not drawn)
    EXPECT_EQ(w.names()[w.cameraTarget()], "acmi#d01");
    const Instant t = Instant::parseIso8601("1990-05-01T06:01:00.25Z");
    const Snapshot s = w.snapshot(t);
    const auto rec = skylit::sim::loadTrajectory(
        (kRoot / "tests/data/trajectories/acmi/simple-acmi.txt.acmi").string());
    for (const auto& o : rec.objects) {
        if (o.id != "d01") continue;
        const auto state = skylit::sim::TrajectoryInterpolator(o).at(t);
        ASSERT_TRUE(state);
        const ObjectState& d01 = s.objects[w.cameraTarget()];
        ASSERT_TRUE(d01.visible);
        EXPECT_LT(glm::length(d01.pose.ecefM - state->ecefM), 1e-9);  // m
        const glm::dquat expected = glm::quat_cast(s.frame.enuFromEcef) * state->ecefFromBody;
        EXPECT_GT(std::fabs(glm::dot(expected, d01.pose.enuFromBody)), 1.0 - 1e-12);
    }
    // Before the recording starts (not aligned to the scene start) nothing is visible.
    const Snapshot before = w.snapshot(t.plusSeconds(-3600.0));
    for (const auto& o : before.objects) EXPECT_FALSE(o.visible);
}

TEST(World, NightIsAmbientOnly) {
    // Midnight in June over Switzerland: the sun is about 19 degrees down.
    World w(
        sceneWith("[[objects]]\nmodel = \"models/sphere-1600.obj\"\nmotion = { type = \"static\", lat_deg = 47.0, "
                  "lon_deg = 8.0 }\n",
                  {"time.start_utc=2024-06-21T23:30:00Z"}));
    const Snapshot s = w.snapshot(w.config().time.startUtc);
    EXPECT_LT(s.sun.elevationDeg, -6.0);
    EXPECT_TRUE(s.lights.empty());
    EXPECT_DOUBLE_EQ(s.ambient, w.config().sky.ambientNight);
    EXPECT_EQ(s.skyColour, w.config().sky.night);
}

TEST(World, SkyAndSunFollowElevationContinuously) {
    const SkyConfig sky;
    EXPECT_EQ(skyColourAt(sky, 30.0), sky.day);
    EXPECT_EQ(skyColourAt(sky, 0.0), sky.twilight);
    EXPECT_EQ(skyColourAt(sky, -10.0), sky.night);
    const glm::dvec3 a = skyColourAt(sky, sky.dayElevationDeg - 1e-9), b = skyColourAt(sky, sky.dayElevationDeg);
    EXPECT_LT(glm::length(a - b), 1e-9);
    EXPECT_NEAR(ambientAt(sky, -3.0), 0.5 * (sky.ambientDay + sky.ambientNight), 1e-12);
    EXPECT_EQ(sunLightFraction(-0.1), 0.0);
    EXPECT_EQ(sunLightFraction(1.0), 0.5);
    EXPECT_EQ(sunLightFraction(45.0), 1.0);
}

TEST(World, MissingModelNamesTheObject) {
    try {
        World w(
            sceneWith("[[objects]]\nname = \"jet\"\nmodel = \"models/nope.obj\"\nmotion = { type = \"static\", "
                      "lat_deg = 47.0, lon_deg = 8.0 }\n"));
        FAIL() << "no error";
    } catch (const InputError& e) {
        const std::string msg = e.what();
        EXPECT_NE(msg.find("test.toml: object \"jet\": model:"), std::string::npos) << msg;
        EXPECT_NE(msg.find("nope.obj"), std::string::npos) << msg;
    }
}

TEST(World, UnknownRecordedObjectListsTheIds) {
    try {
        World w(
            sceneWith("[[objects]]\nmodel = \"models/sphere-1600.obj\"\nmotion = { type = \"trajectory\", file = "
                      "\"tests/data/trajectories/acmi/simple-acmi.txt.acmi\", object = \"zz9\" }\n"));
        FAIL() << "no error";
    } catch (const InputError& e) {
        const std::string msg = e.what();
        EXPECT_NE(msg.find("has no object \"zz9\"; expected one of 40000001"), std::string::npos) << msg;
    }
}

TEST(World, GroundGridIsFlatAndFacesUp) {
    const TriangleMesh g = makeGroundGrid(1000.0, 4);
    EXPECT_EQ(g.vertexCount(), 25u);
    EXPECT_EQ(g.triangleCount(), 32u);
    for (std::size_t t = 0; t < g.triangleCount(); ++t) {
        const glm::vec3 a = g.positions[g.indices[3 * t]], b = g.positions[g.indices[3 * t + 1]],
                        c = g.positions[g.indices[3 * t + 2]];
        EXPECT_GT(glm::cross(b - a, c - a).z, 0.0f);  // counter-clockwise from +z
    }
}

}  // namespace

namespace {

// Is `p` (ECEF) inside the camera's view frustum (past the near plane, within both half
// angles at the output's aspect)? The renderer's frustum in double, from camera.h's
// conventions: enuFromView's columns are right, up and back.
bool inView(const Snapshot& s, const SceneConfig& c, const glm::dvec3& p) {
    const glm::dvec3 enu = s.frame.enuFromEcef * (p - s.camera.ecefM);
    const glm::dvec3 view = glm::transpose(s.camera.enuFromView) * enu;
    const double depth = -view.z;
    const double tanV = std::tan(0.5 * s.camera.verticalFovRad);
    const double tanH = tanV * c.output.width / c.output.height;
    return depth > s.camera.nearM && std::fabs(view.x) < tanH * depth && std::fabs(view.y) < tanV * depth;
}

// The replay scene showed an empty sky for its first frames: at its old start (06:00:00)
// the chased d01 had no sample yet (its first is at 06:00:00.01), so it was not drawn and
// the camera sat on the scene origin, 200 km away.
TEST(World, TheReplaysChasedObjectIsInViewFromFrameZero) {
    const SceneConfig c = loadSceneFile(kRoot / "config/replay-acmi.toml");
    World w(c);
    for (const std::int64_t frame : {0, 1, 60}) {
        const Snapshot s = w.snapshot(w.instantOfFrame(frame));
        const ObjectState& target = s.objects[w.cameraTarget()];
        EXPECT_TRUE(target.visible) << "frame " << frame;
        EXPECT_TRUE(inView(s, c, target.pose.ecefM)) << "frame " << frame;
        EXPECT_LT(glm::length(target.pose.ecefM - s.camera.ecefM), 100.0) << "frame " << frame;  // m
    }
}

// Before its target's recording starts, the chase camera waits where the target will
// first appear, not on the scene origin.
TEST(World, BeforeItsTargetAppearsTheCameraWaitsWhereItWillAppear) {
    SceneConfig c = loadSceneFile(kRoot / "config/replay-acmi.toml");
    c.time.startUtc = Instant::parseIso8601("1990-05-01T05:59:00Z");
    World w(c);
    const Snapshot s = w.snapshot(w.instantOfFrame(0));
    EXPECT_FALSE(s.objects[w.cameraTarget()].visible);
    const Snapshot later = w.snapshot(Instant::parseIso8601("1990-05-01T06:00:00.01Z"));
    const ObjectState& target = later.objects[w.cameraTarget()];
    ASSERT_TRUE(target.visible);
    EXPECT_LT(glm::length(target.pose.ecefM - s.camera.ecefM), 100.0);  // m: the chase distance
    EXPECT_TRUE(inView(s, c, target.pose.ecefM));
}

TEST(World, EveryShippedSceneBuildsAndGivesFinitePoses) {
    for (const char* file : {"default.toml", "formation.toml", "replay-acmi.toml", "stress.toml"}) {
        World w(loadSceneFile(kRoot / "config" / file));
        const Snapshot s = w.snapshot(w.instantOfFrame(60));
        long visible = 0;
        for (const auto& o : s.objects) {
            if (!o.visible) continue;
            ++visible;
            EXPECT_TRUE(std::isfinite(o.pose.ecefM.x) && std::isfinite(o.pose.enuFromBody.w)) << file;
        }
        EXPECT_GT(visible, 0) << file;
        EXPECT_TRUE(std::isfinite(s.camera.ecefM.x)) << file;
        EXPECT_NEAR(glm::determinant(s.camera.enuFromView), 1.0, 1e-12) << file;
    }
}

}  // namespace

namespace {

TEST(Environment, UpHeightRadiusAndTextureOffsetAtTheEye) {
    SceneConfig config;
    config.origin = {46.8, 7.4, 500.0};
    config.ground.heightM = 450.0;
    const SceneFrame frame(config.origin);
    // At the origin, 1500 m up: up is the ENU +Z, the eye is 1050 m above the ground.
    const Geodetic above{46.8, 7.4, 1500.0};
    const EnvironmentState e = environmentAt(config, frame, skylit::sim::ecefFromGeodetic(above), 8192.0);
    EXPECT_TRUE(e.enabled);
    EXPECT_NEAR(e.upEnu.z, 1.0, 1e-12);
    EXPECT_NEAR(e.eyeHeightM, 1050.0, 1e-6);  // metres
    // The Gaussian mean radius in its other closed form, a sqrt(1 - e^2) / (1 - e^2 sin^2 lat):
    // 6 379.5 km at 46.8 N, plus the ground's 450 m.
    const double lat = 46.8 * 3.14159265358979323846 / 180.0;
    const double e2 = skylit::sim::kWgs84F * (2.0 - skylit::sim::kWgs84F);
    const double expected = skylit::sim::kWgs84A * std::sqrt(1.0 - e2) / (1.0 - e2 * std::sin(lat) * std::sin(lat));
    EXPECT_NEAR(e.groundRadiusM, expected + 450.0, 1e-6);  // metres
    // 100 km east the vertical leans toward the east by 100 / 6376 rad (0.90 degrees).
    const glm::dvec3 east = frame.ecefPointFromEnu({100000.0, 0.0, 0.0});
    const Geodetic eastGeo = skylit::sim::geodeticFromEcef(east);
    const EnvironmentState f = environmentAt(
        config, frame, skylit::sim::ecefFromGeodetic({eastGeo.latDeg, eastGeo.lonDeg, 2000.0}), 8192.0);
    EXPECT_NEAR(std::atan2(f.upEnu.x, f.upEnu.z), 100000.0 / 6376.0e3, 2e-4);  // radians
    // The texture offset is the eye's east and north modulo the period, non-negative.
    EXPECT_GE(f.eyeTextureM.x, 0.0);
    EXPECT_LT(f.eyeTextureM.x, 8192.0);
    const glm::dvec3 enu = frame.enuPointFromEcef(
        skylit::sim::ecefFromGeodetic({eastGeo.latDeg, eastGeo.lonDeg, 2000.0}));
    EXPECT_NEAR(f.eyeTextureM.x, std::fmod(enu.x, 8192.0), 1e-6);
    EXPECT_NEAR(f.eyeTextureM.y, std::fmod(enu.y, 8192.0) + (enu.y < 0 ? 8192.0 : 0.0), 1e-6);
    // The flat sky has no environment.
    config.sky.model = SkyConfig::Model::Flat;
    EXPECT_FALSE(environmentAt(config, frame, skylit::sim::ecefFromGeodetic(above), 8192.0).enabled);
}

}  // namespace

// --- Culling before posing (World::positionBound, ViewBound) ---

// Scripted groups spread over up to 1000 km from their centres, at heights from -500 m to
// 100 km, climbing and turning, so that the bound's error term meets its whole domain.
SceneConfig boundScene() {
    return sceneWith(R"(
[[objects]]
name = "far-line"
model = "models/airliner.obj"
count = 40
offset_step_enu_m = [12000.0, -9000.0, 1000.0]
phase_step_deg = 9.1
motion = { type = "line", centre_lat_deg = 47.5, centre_lon_deg = 8.5, altitude_m = 5000.0, heading_deg = 63.0, length_m = 900000.0, speed_mps = 300.0, climb_deg = 0.5 }
[[objects]]
name = "circle"
model = "models/airliner.obj"
count = 40
offset_step_enu_m = [-7000.0, 11000.0, 2500.0]
motion = { type = "circle", centre_lat_deg = 46.0, centre_lon_deg = 7.0, altitude_m = -500.0, radius_m = 20000.0, speed_mps = 200.0, clockwise = true }
[[objects]]
name = "eight"
model = "models/airliner.obj"
count = 20
offset_step_enu_m = [1500.0, 1500.0, 50.0]
motion = { type = "figure-eight", centre_lat_deg = 47.0, centre_lon_deg = 8.0, altitude_m = 1000.0, radius_m = 4000.0, speed_mps = 90.0 }
[[objects]]
name = "parked"
model = "models/airliner.obj"
count = 10
offset_step_enu_m = [300.0, 0.0, 0.0]
motion = { type = "static", lat_deg = 47.01, lon_deg = 8.02 }
)");
}

TEST(WorldViewBound, PositionBoundHoldsTheExactPositionWithinItsError) {
    World w(boundScene());
    std::size_t bounded = 0;
    for (int frame : {0, 377, 5000, 123456}) {
        const Instant t = w.instantOfFrame(frame);
        const Snapshot s = w.snapshot(t);
        for (const ObjectState& o : s.objects) {
            const auto b = w.positionBound(o.id, t);
            if (!b) continue;  // beyond 1000 km of the centre: none
            ++bounded;
            const double missM = glm::length(b->ecefM - o.pose.ecefM);
            // The bound's own margin is a factor of 1.5 and 1 m: the true error stays within
            // 1 / 1.2 of it, so a bound without that margin would fail here.
            EXPECT_LE(missM, std::max(0.0, (b->errorM - 1.0) / 1.2) + 1e-6) << w.names()[o.id] << " frame " << frame;
        }
    }
    EXPECT_GT(bounded, 400u);  // most copies of the 110 objects, at the four instants
}

double coneGapM(const CameraPose& camera, const SceneFrame& frame, const glm::dvec3& ecefM, double aspect) {
    // The renderer's symmetric frustum: the sphere is outside when it is outside one of
    // its four side planes or behind the near plane; the largest such excess, metres
    // (negative: the point is inside by that much).
    const glm::dvec3 v = glm::transpose(camera.enuFromView) * (frame.enuFromEcef * (ecefM - camera.ecefM));
    const double ty = std::tan(0.5 * camera.verticalFovRad), tx = aspect * ty;
    const double cy = 1.0 / std::sqrt(1.0 + ty * ty), sy = ty * cy, cx = 1.0 / std::sqrt(1.0 + tx * tx), sx = tx * cx;
    return std::max(
        {camera.nearM + v.z, v.y * cy + v.z * sy, -v.y * cy + v.z * sy, v.x * cx + v.z * sx, -v.x * cx + v.z * sx});
}

TEST(WorldViewBound, UnposedObjectsLieOutsideTheViewAndTheRestArePosedBitForBit) {
    // The traffic scene at a tenth: most aircraft are out of the chase camera's view.
    World full(loadSceneFile(kRoot / "config/traffic-100k.toml", {}, 0.1));
    World bounded(loadSceneFile(kRoot / "config/traffic-100k.toml", {}, 0.1));
    const double aspect = 1280.0 / 720.0;
    ViewBound view;
    view.aspect = aspect;
    std::size_t unposed = 0, total = 0;
    for (int frame : {0, 1, 2, 600}) {
        const Instant t = full.instantOfFrame(frame);
        const Snapshot a = full.snapshot(t);
        const Snapshot b = bounded.snapshot(t, {}, &view);
        expectSameCamera(a.camera, b.camera, "camera");
        ASSERT_EQ(a.objects.size(), b.objects.size());
        const std::size_t unposedBefore = unposed;
        for (std::size_t i = 0; i < a.objects.size(); ++i) {
            const ObjectState &x = a.objects[i], &y = b.objects[i];
            ++total;
            if (!y.posed) {
                ++unposed;
                EXPECT_FALSE(y.visible);
                // Outside the frustum by more than the airliner's bounding diameter (its
                // origin radius is about 33 m), so no sphere about it meets the view.
                EXPECT_GT(coneGapM(a.camera, a.frame, x.pose.ecefM, aspect), 70.0) << i;
                continue;
            }
            EXPECT_EQ(x.visible, y.visible) << i;
            EXPECT_EQ(std::memcmp(&x.pose.ecefM, &y.pose.ecefM, sizeof x.pose.ecefM), 0) << i;
            EXPECT_EQ(std::memcmp(&x.pose.enuFromBody, &y.pose.enuFromBody, sizeof x.pose.enuFromBody), 0) << i;
        }
        EXPECT_EQ(b.objectsUnposed, unposed - unposedBefore);
        EXPECT_EQ(a.objectsUnposed, 0u);
    }
    EXPECT_GT(unposed, total * 6 / 10);  // of use: most of the region is out of view (69 % here)
}
