// Cameras: where the eye is and which way it looks, for the four modes a scene file can
// ask for (chase, tower, cockpit, orbit). Every camera gives its eye position in ECEF
// (WGS84, metres, double) and its orientation as enuFromView, a rotation whose columns
// are the view axes expressed in the scene ENU frame (the ENU frame at the scene origin):
// view +X right, +Y up, looking down -Z (render's convention, render/types.h). Render's
// camera-relative frame has the scene ENU axes with its origin at the eye, so render's
// viewFromRender is the transpose of enuFromView.
//
// "Up" is always the local up (the ellipsoid normal) at the target, or at the tower, not
// the scene origin's: 300 km from the origin the two differ by 2.7 degrees, and a horizon
// tilted by that much is plain to see.
//
// Accuracy: each pose is exact to double rounding (about 1e-9 m at ECEF magnitude, 1e-15
// rad) given its inputs; the chase camera's smoothing is the exact solution of a first-order
// lag for a desired offset held constant over each step.
#pragma once

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "scene/scene_file.h"
#include "sim/geodesy.h"
#include "sim/time.h"

namespace skylit::scene {

// The scene's frame: the ENU frame at the scene origin. Point conversions are exact to
// rounding; enuFromLocalEnu is the rotation from the ENU frame at another point to this one.
struct SceneFrame {
    sim::Geodetic origin;
    glm::dvec3 originEcefM{0.0};
    glm::dmat3 enuFromEcef{1.0};  // rotation (vector components)
    glm::dmat3 ecefFromEnu{1.0};

    SceneFrame() = default;
    explicit SceneFrame(const sim::Geodetic& sceneOrigin);
    glm::dvec3 enuPointFromEcef(const glm::dvec3& ecefM) const { return enuFromEcef * (ecefM - originEcefM); }
    glm::dvec3 ecefPointFromEnu(const glm::dvec3& enuM) const { return originEcefM + ecefFromEnu * enuM; }
    glm::dmat3 enuFromLocalEnu(double latDeg, double lonDeg) const;
};

// An object's pose as the cameras (and Snapshot) need it.
struct BodyPose {
    glm::dvec3 ecefM{0.0};               // WGS84 ECEF, metres
    sim::Geodetic geodetic;              // the same point
    glm::dquat enuFromBody{1, 0, 0, 0};  // body axes (x forward, y right, z down) in scene ENU,
                                         // built from the object's own local NED frame
};

struct CameraPose {
    glm::dvec3 ecefM{0.0};        // the eye, WGS84 ECEF, metres
    glm::dmat3 enuFromView{1.0};  // columns: view x (right), y (up), z (backward) in scene ENU
    double verticalFovRad = 0.6981317007977318;
    double nearM = 0.5;
};

// The rotation whose view -Z is `forwardEnu` and whose view +Y is as close to `upEnu` as
// a right-handed frame allows. Both in scene ENU, any non-zero length. Where forward is
// within 1e-6 rad of up (looking straight up or down) `fallbackUpEnu` replaces up, so the
// frame stays defined.
glm::dmat3 enuFromViewLookingAlong(const glm::dvec3& forwardEnu, const glm::dvec3& upEnu,
                                   const glm::dvec3& fallbackUpEnu);

// Tower: the eye at `tower` (geodetic), looking at targetEcefM, local up at the tower.
CameraPose towerCamera(const SceneFrame& frame, const sim::Geodetic& tower, const glm::dvec3& targetEcefM);

// Cockpit: the eye at offsetBodyM in the target's body frame, with the target's attitude:
// view -Z along body +X (forward), view +Y along body -Z (the roof), view +X along body +Y.
CameraPose cockpitCamera(const SceneFrame& frame, const BodyPose& target, const glm::dvec3& offsetBodyM);

// Orbit: the eye distanceM from the target at azimuthDeg (from north, clockwise) and
// elevationDeg above the target's local horizon, looking at the target, local up at it.
CameraPose orbitCamera(const SceneFrame& frame, const BodyPose& target, double azimuthDeg, double elevationDeg,
                       double distanceM);

// The desired chase offset, eye minus target in scene ENU axes: distanceM behind along the
// target's heading (its body x projected on its local horizontal plane; where the nose
// points within 1e-6 rad of vertical, the limit of that as pitch goes to +-90: the body z
// axis, or -z nose down, projected), heightM up along the target's local up.
glm::dvec3 chaseOffsetEnu(const SceneFrame& frame, const BodyPose& target, double distanceM, double heightM);

// A display channel's view axes in the camera's: the rotation viewFromChannel whose columns
// are the channel's view x (right), y (up), z (backward) in the camera's view frame, for
// heading about the camera's +Y (positive turns the line of sight right), then pitch about
// the turned +X (positive up), then roll about the turned line of sight (positive tips the
// channel's right side down): Ry(-heading) Rx(pitch) Rz(-roll). Degrees, any finite value;
// exact to double rounding (1e-16 per element); identity, exactly, for three zeros.
glm::dmat3 viewFromChannel(double headingDeg, double pitchDeg, double rollDeg);

// The camera of channel `channel`: the eye, near plane and vertical field of view of
// `camera`, turned by the channel's offsets (enuFromView * viewFromChannel, double). With
// no offset the pose is `camera`'s exactly, bit for bit. The frustum is render's to apply
// (render/snapshot.h: channelCamera).
CameraPose channelPose(const CameraPose& camera, const ChannelConfig& channel);

// The camera a scene's [camera] table asks for. Stateful only for the chase camera, whose
// offset follows the desired one through a first-order lag of time constant tau:
// offset += (desired - offset) * (1 - exp(-dt / tau)), dt in simulated seconds. The first
// update, a step back in time or a step over 10 s starts the lag afresh at the desired
// offset, so that seeking in a replay does not swing the camera in from far away.
class CameraRig {
public:
    CameraRig() = default;
    explicit CameraRig(const CameraConfig& config) : config_(config) {}
    const CameraConfig& config() const { return config_; }

    // sceneSeconds: simulated seconds since the scene's start (orbit rate, chase lag).
    CameraPose update(const SceneFrame& frame, double sceneSeconds, const BodyPose& target);

private:
    CameraConfig config_;
    bool chaseValid_ = false;
    double lastSeconds_ = 0.0;
    glm::dvec3 chaseOffsetEnu_{0.0};
};

}  // namespace skylit::scene
