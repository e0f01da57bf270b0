// The four camera modes and the chase camera's lag. All geometry in double, in the scene
// ENU frame; eye positions in ECEF.
#include "scene/camera.h"

#include <cmath>

#include "base/error.h"

namespace skylit::scene {

namespace {
constexpr double kDegToRad = 0.017453292519943295;

glm::dvec3 localUpEnu(const SceneFrame& frame, const sim::Geodetic& at) {
    return frame.enuFromLocalEnu(at.latDeg, at.lonDeg) * glm::dvec3(0.0, 0.0, 1.0);
}
glm::dvec3 localNorthEnu(const SceneFrame& frame, const sim::Geodetic& at) {
    return frame.enuFromLocalEnu(at.latDeg, at.lonDeg) * glm::dvec3(0.0, 1.0, 0.0);
}

CameraPose lookingAt(const SceneFrame& frame, const glm::dvec3& eyeEcefM, const glm::dvec3& targetEcefM,
                     const glm::dvec3& upEnu, const glm::dvec3& fallbackUpEnu) {
    CameraPose pose;
    pose.ecefM = eyeEcefM;
    glm::dvec3 forward = frame.enuFromEcef * (targetEcefM - eyeEcefM);
    if (glm::length(forward) == 0.0) forward = glm::cross(upEnu, fallbackUpEnu);  // eye on the target
    pose.enuFromView = enuFromViewLookingAlong(forward, upEnu, fallbackUpEnu);
    return pose;
}
}  // namespace

SceneFrame::SceneFrame(const sim::Geodetic& sceneOrigin)
    : origin(sceneOrigin),
      originEcefM(sim::ecefFromGeodetic(sceneOrigin)),
      enuFromEcef(sim::enuFromEcef(sceneOrigin.latDeg, sceneOrigin.lonDeg)),
      ecefFromEnu(sim::ecefFromEnu(sceneOrigin.latDeg, sceneOrigin.lonDeg)) {}

glm::dmat3 viewFromChannel(double headingDeg, double pitchDeg, double rollDeg) {
    if (headingDeg == 0.0 && pitchDeg == 0.0 && rollDeg == 0.0) return glm::dmat3(1.0);
    const double h = -headingDeg * kDegToRad, p = pitchDeg * kDegToRad, r = -rollDeg * kDegToRad;
    // glm is column-major: m[c][r]. Ry(h): x' = (cos h, 0, -sin h), z' = (sin h, 0, cos h).
    glm::dmat3 ry(1.0), rx(1.0), rz(1.0);
    ry[0] = {std::cos(h), 0.0, -std::sin(h)};
    ry[2] = {std::sin(h), 0.0, std::cos(h)};
    rx[1] = {0.0, std::cos(p), std::sin(p)};
    rx[2] = {0.0, -std::sin(p), std::cos(p)};
    rz[0] = {std::cos(r), std::sin(r), 0.0};
    rz[1] = {-std::sin(r), std::cos(r), 0.0};
    return ry * rx * rz;
}

CameraPose channelPose(const CameraPose& camera, const ChannelConfig& channel) {
    CameraPose pose = camera;
    if (channel.headingDeg != 0.0 || channel.pitchDeg != 0.0 || channel.rollDeg != 0.0)
        pose.enuFromView = camera.enuFromView * viewFromChannel(channel.headingDeg, channel.pitchDeg, channel.rollDeg);
    return pose;
}

glm::dmat3 SceneFrame::enuFromLocalEnu(double latDeg, double lonDeg) const {
    return enuFromEcef * sim::ecefFromEnu(latDeg, lonDeg);
}

glm::dmat3 enuFromViewLookingAlong(const glm::dvec3& forwardEnu, const glm::dvec3& upEnu,
                                   const glm::dvec3& fallbackUpEnu) {
    const glm::dvec3 back = -glm::normalize(forwardEnu);
    glm::dvec3 right = glm::cross(upEnu, back);
    // |up x back| = sin(angle): below 1e-6 the right axis is noise.
    if (glm::length(right) < 1e-6 * glm::length(upEnu)) right = glm::cross(fallbackUpEnu, back);
    right = glm::normalize(right);
    const glm::dvec3 up = glm::cross(back, right);
    return glm::dmat3(right, up, back);
}

CameraPose towerCamera(const SceneFrame& frame, const sim::Geodetic& tower, const glm::dvec3& targetEcefM) {
    return lookingAt(frame, sim::ecefFromGeodetic(tower), targetEcefM, localUpEnu(frame, tower),
                     localNorthEnu(frame, tower));
}

CameraPose cockpitCamera(const SceneFrame& frame, const BodyPose& target, const glm::dvec3& offsetBodyM) {
    const glm::dmat3 enuFromBody = glm::mat3_cast(target.enuFromBody);
    // Columns: the view axes in body axes (x right = body +y, y up = body -z, z back = body -x).
    const glm::dmat3 bodyFromView(glm::dvec3(0, 1, 0), glm::dvec3(0, 0, -1), glm::dvec3(-1, 0, 0));
    CameraPose pose;
    pose.ecefM = target.ecefM + frame.ecefFromEnu * (enuFromBody * offsetBodyM);
    pose.enuFromView = enuFromBody * bodyFromView;
    return pose;
}

CameraPose orbitCamera(const SceneFrame& frame, const BodyPose& target, double azimuthDeg, double elevationDeg,
                       double distanceM) {
    const double az = azimuthDeg * kDegToRad, el = elevationDeg * kDegToRad;
    const glm::dvec3 offsetLocal(distanceM * std::cos(el) * std::sin(az), distanceM * std::cos(el) * std::cos(az),
                                 distanceM * std::sin(el));
    const glm::dmat3 enuFromLocal = frame.enuFromLocalEnu(target.geodetic.latDeg, target.geodetic.lonDeg);
    const glm::dvec3 eyeEcef = target.ecefM + frame.ecefFromEnu * (enuFromLocal * offsetLocal);
    // Straight above or below, "up" on screen is the direction away from the azimuth.
    const glm::dvec3 fallback = enuFromLocal * glm::dvec3(-std::sin(az), -std::cos(az), 0.0);
    return lookingAt(frame, eyeEcef, target.ecefM, enuFromLocal[2], fallback);
}

glm::dvec3 chaseOffsetEnu(const SceneFrame& frame, const BodyPose& target, double distanceM, double heightM) {
    const glm::dvec3 up = localUpEnu(frame, target.geodetic);
    const glm::dmat3 enuFromBody = glm::mat3_cast(target.enuFromBody);
    glm::dvec3 ahead = enuFromBody[0] - glm::dot(enuFromBody[0], up) * up;
    if (glm::length(ahead) < 1e-6) {
        // Nose vertical: the heading is the limit of body x's horizontal part as pitch goes
        // to +-90, which is the belly's direction (pitch up) or the roof's (pitch down).
        const glm::dvec3 belly = glm::dot(enuFromBody[0], up) >= 0.0 ? enuFromBody[2] : -enuFromBody[2];
        ahead = belly - glm::dot(belly, up) * up;
    }
    return -distanceM * glm::normalize(ahead) + heightM * up;
}

CameraPose CameraRig::update(const SceneFrame& frame, double sceneSeconds, const BodyPose& target) {
    CameraPose pose;
    switch (config_.mode) {
        case CameraMode::Tower: pose = towerCamera(frame, config_.tower, target.ecefM); break;
        case CameraMode::Cockpit: pose = cockpitCamera(frame, target, config_.cockpitOffsetBodyM); break;
        case CameraMode::Orbit:
            pose = orbitCamera(frame, target, config_.orbitAzimuthDeg + config_.orbitRateDegPerS * sceneSeconds,
                               config_.orbitElevationDeg, config_.orbitDistanceM);
            break;
        case CameraMode::Chase: {
            const glm::dvec3 desired = chaseOffsetEnu(frame, target, config_.chaseDistanceM, config_.chaseHeightM);
            const double dt = sceneSeconds - lastSeconds_;
            if (!chaseValid_ || dt < 0.0 || dt > 10.0 || config_.chaseTimeConstantS <= 0.0) {
                chaseOffsetEnu_ = desired;
            } else {
                chaseOffsetEnu_ += (desired - chaseOffsetEnu_) * -std::expm1(-dt / config_.chaseTimeConstantS);
            }
            chaseValid_ = true;
            lastSeconds_ = sceneSeconds;
            const glm::dvec3 eyeEcef = target.ecefM + frame.ecefFromEnu * chaseOffsetEnu_;
            pose = lookingAt(frame, eyeEcef, target.ecefM, localUpEnu(frame, target.geodetic),
                             localNorthEnu(frame, target.geodetic));
            break;
        }
    }
    pose.verticalFovRad = config_.verticalFovDeg * kDegToRad;
    pose.nearM = config_.nearM;
    return pose;
}

}  // namespace skylit::scene
