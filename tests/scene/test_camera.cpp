// Cameras: each mode's eye and orientation against hand-worked cases in the scene ENU
// frame, the chase lag against its closed form, and "up" taken at the target, not at the
// scene origin, 300 km out.
#include <gtest/gtest.h>

#include <cmath>

#include "scene/camera.h"
#include "sim/geodesy.h"

namespace {

using namespace skylit::scene;
using skylit::sim::Geodetic;
using skylit::sim::HeadingPitchRoll;

constexpr double kDeg = 3.14159265358979323846 / 180.0;

BodyPose poseAt(const SceneFrame& frame, const Geodetic& at, const HeadingPitchRoll& hpr) {
    BodyPose p;
    p.ecefM = skylit::sim::ecefFromGeodetic(at);
    p.geodetic = at;
    p.enuFromBody = glm::quat_cast(frame.enuFromEcef) * skylit::sim::ecefFromBodyQuat(at, hpr);
    return p;
}

void expectNear(const glm::dvec3& a, const glm::dvec3& b, double tol) {
    EXPECT_NEAR(a.x, b.x, tol);
    EXPECT_NEAR(a.y, b.y, tol);
    EXPECT_NEAR(a.z, b.z, tol);
}

void expectRotation(const glm::dmat3& m) {
    const glm::dmat3 i = glm::transpose(m) * m;
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) EXPECT_NEAR(i[c][r], c == r ? 1.0 : 0.0, 1e-12);
    EXPECT_NEAR(glm::determinant(m), 1.0, 1e-12);
}

const Geodetic kOrigin{47.0, 8.0, 0.0};

TEST(Camera, LookingAlongIsARightHandedFrameEvenStraightDown) {
    const glm::dmat3 m = enuFromViewLookingAlong({1, 2, -0.5}, {0, 0, 1}, {0, 1, 0});
    expectRotation(m);
    expectNear(-m[2], glm::normalize(glm::dvec3(1, 2, -0.5)), 1e-15);
    EXPECT_GT(m[1].z, 0.0);  // view up has a positive up component
    const glm::dmat3 down = enuFromViewLookingAlong({0, 0, -1}, {0, 0, 1}, {0, 1, 0});
    expectRotation(down);
    expectNear(down[1], {0, 1, 0}, 1e-15);  // the fallback up: north at the top of the screen
}

TEST(Camera, CockpitLooksAlongTheNoseWithTheRoofUp) {
    const SceneFrame frame(kOrigin);
    const BodyPose east = poseAt(frame, kOrigin, {90.0, 0.0, 0.0});
    const CameraPose c = cockpitCamera(frame, east, {0.0, 0.0, 0.0});
    expectRotation(c.enuFromView);
    expectNear(-c.enuFromView[2], {1, 0, 0}, 1e-12);  // looking east
    expectNear(c.enuFromView[1], {0, 0, 1}, 1e-12);   // roof up
    // Rolled 90 degrees right while heading north: the right wing points down and the
    // roof points east.
    const BodyPose rolled = poseAt(frame, kOrigin, {0.0, 0.0, 90.0});
    const CameraPose r = cockpitCamera(frame, rolled, {18.0, 0.0, -1.5});
    expectNear(r.enuFromView[1], {1, 0, 0}, 1e-12);
    // The eye is 18 m ahead (north) and 1.5 m on the roof side (east).
    expectNear(frame.enuPointFromEcef(r.ecefM), {1.5, 18.0, 0.0}, 1e-6);
}

TEST(Camera, TowerKeepsTheTargetCentredAndItsOwnUp) {
    const SceneFrame frame(kOrigin);
    const Geodetic tower{47.01, 8.0, 30.0};
    const glm::dvec3 target = skylit::sim::ecefFromGeodetic({47.0, 8.02, 1500.0});
    const CameraPose c = towerCamera(frame, tower, target);
    expectRotation(c.enuFromView);
    const glm::dvec3 inView = glm::transpose(c.enuFromView) * (frame.enuFromEcef * (target - c.ecefM));
    EXPECT_NEAR(inView.x, 0.0, 1e-6);  // metres off the axis, at ~1.9 km
    EXPECT_NEAR(inView.y, 0.0, 1e-6);
    EXPECT_LT(inView.z, 0.0);
    // View x is horizontal at the tower: no roll of the horizon.
    const glm::dvec3 towerUp = frame.enuFromLocalEnu(tower.latDeg, tower.lonDeg)[2];
    EXPECT_NEAR(glm::dot(c.enuFromView[0], towerUp), 0.0, 1e-12);
}

TEST(Camera, OrbitPlacesTheEyeByAzimuthElevationDistance) {
    const SceneFrame frame(kOrigin);
    const BodyPose t = poseAt(frame, {47.0, 8.0, 1000.0}, {});
    const CameraPose north = orbitCamera(frame, t, 0.0, 0.0, 80.0);
    expectNear(frame.enuFromEcef * (north.ecefM - t.ecefM), {0.0, 80.0, 0.0}, 1e-6);
    // Looking south at the target. The direction comes from an 80 m difference of ECEF
    // coordinates (~1e-9 m rounding each), so it holds to about 1e-11, not 1e-16.
    expectNear(-north.enuFromView[2], {0, -1, 0}, 1e-10);
    const CameraPose se = orbitCamera(frame, t, 135.0, 30.0, 100.0);
    EXPECT_NEAR(glm::length(se.ecefM - t.ecefM), 100.0, 1e-6);
    const glm::dvec3 off = frame.enuFromEcef * (se.ecefM - t.ecefM);
    EXPECT_NEAR(off.z, 50.0, 1e-6);  // sin 30 * 100
    EXPECT_NEAR(std::atan2(off.x, off.y) / kDeg, 135.0, 1e-9);
    const CameraPose top = orbitCamera(frame, t, 0.0, 90.0, 50.0);
    expectRotation(top.enuFromView);  // straight down: defined by the fallback
}

TEST(Camera, ChaseSitsBehindAndAboveAlongTheHeading) {
    const SceneFrame frame(kOrigin);
    const BodyPose east = poseAt(frame, kOrigin, {90.0, 10.0, 30.0});  // pitch and roll do not move it
    expectNear(chaseOffsetEnu(frame, east, 60.0, 15.0), {-60.0, 0.0, 15.0}, 1e-9);
    // Nose straight up or down after flying north: still behind, south, as at pitch 89.9.
    for (double pitch : {90.0, 89.9, -90.0, -89.9}) {
        const BodyPose vertical = poseAt(frame, kOrigin, {0.0, pitch, 0.0});
        expectNear(chaseOffsetEnu(frame, vertical, 60.0, 15.0), {0.0, -60.0, 15.0}, 1e-6);
    }
}

TEST(Camera, ChaseLagIsAFirstOrderLagInSimulatedTime) {
    const SceneFrame frame(kOrigin);
    CameraConfig cfg;
    cfg.mode = CameraMode::Chase;
    cfg.chaseDistanceM = 60.0;
    cfg.chaseHeightM = 0.0;
    cfg.chaseTimeConstantS = 0.5;
    CameraRig one(cfg), two(cfg);
    const BodyPose east = poseAt(frame, kOrigin, {90.0, 0.0, 0.0});
    const BodyPose north = poseAt(frame, kOrigin, {0.0, 0.0, 0.0});
    one.update(frame, 0.0, east);
    two.update(frame, 0.0, east);
    // The heading snaps from east to north; after one time constant the offset has gone
    // 1 - 1/e of the way from (-60, 0) to (0, -60), whether in one step or in two.
    const CameraPose a = one.update(frame, 0.5, north);
    two.update(frame, 0.25, north);
    const CameraPose b = two.update(frame, 0.5, north);
    const double u = 1.0 - std::exp(-1.0);
    const glm::dvec3 expected = (1.0 - u) * glm::dvec3(-60, 0, 0) + u * glm::dvec3(0, -60, 0);
    expectNear(frame.enuFromEcef * (a.ecefM - north.ecefM), expected, 1e-6);
    expectNear(frame.enuFromEcef * (b.ecefM - north.ecefM), expected, 1e-6);
    // The camera always looks at the target.
    const glm::dvec3 dir = glm::normalize(frame.enuFromEcef * (north.ecefM - a.ecefM));
    expectNear(-a.enuFromView[2], dir, 1e-12);
    // A jump back in time restarts the lag at the desired offset.
    const CameraPose c = one.update(frame, 0.1, north);
    expectNear(frame.enuFromEcef * (c.ecefM - north.ecefM), {0, -60, 0}, 1e-6);
}

TEST(Camera, UpIsTheTargetsOwnLocalUp300kmOut) {
    const SceneFrame frame(kOrigin);
    const Geodetic far = skylit::sim::geodeticFromEnu(kOrigin, {300000.0, 0.0, 0.0});
    const BodyPose t = poseAt(frame, {far.latDeg, far.lonDeg, 1000.0}, {0.0, 0.0, 0.0});
    const glm::dvec3 localUp = frame.enuFromLocalEnu(far.latDeg, far.lonDeg)[2];
    const double tiltDeg = std::acos(glm::dot(localUp, glm::dvec3(0, 0, 1))) / kDeg;
    EXPECT_NEAR(tiltDeg, 2.7, 0.05);  // 300 km / 6 380 km of arc
    const glm::dvec3 off = chaseOffsetEnu(frame, t, 60.0, 15.0);
    EXPECT_NEAR(glm::dot(off, localUp), 15.0, 1e-9);
    CameraConfig cfg;
    cfg.mode = CameraMode::Chase;
    CameraRig rig(cfg);
    const CameraPose c = rig.update(frame, 0.0, t);
    // Looking straight back along a level heading: view x is horizontal in the target's frame.
    EXPECT_NEAR(glm::dot(c.enuFromView[0], localUp), 0.0, 1e-12);
    // ...and tilted 2.7 degrees in the origin's.
    EXPECT_GT(std::fabs(c.enuFromView[0].z), std::sin(2.5 * kDeg));
}

}  // namespace
