// Interpolating a recorded trajectory at any instant. Position: cubic Hermite in ECEF
// (C1: position and velocity continuous), with each sample's velocity the slope of the
// parabola through it and its neighbours in the same segment (one-sided at segment ends,
// still second order).
// Attitude: the ecefFromBody quaternions of the samples, made sign-continuous (q and -q
// are one rotation; the shorter arc is always taken), then slerped. Working in ECEF means
// the antimeridian, the poles and heading wrap need no special case: no angle is ever
// interpolated. Euler angles are only read back at the end, in the NED frame at the
// interpolated position.
//
// Gaps: a sample with segmentBreakBefore is never bridged. GapPolicy::Hide (the default)
// hides the object inside the gap (at() returns nullopt), since drawing it anywhere there
// would be invented; GapPolicy::Hold holds the last state before the gap, for a display
// that must keep the object on screen. Outside [start, end] at() returns nullopt.
//
// Heights: the ECEF position uses heightM as if above the ellipsoid whatever its altRef,
// since the project carries no geoid model: an MSL track is then placed up to ±100 m
// (the geoid undulation) off, and a pressure altitude also by the day's pressure error.
// The state keeps the sample's altRef so that a caller can tell.
//
// Accuracy: for a smooth track sampled every h seconds the position error is O(h³ · jerk)
// (about 0.01 m for a 2 g turn at 300 m/s sampled at 1 Hz, from the Hermite error term);
// the attitude error of slerp is O(h² · angular acceleration). Domain: any track of
// finite samples, including a single sample (a state at that instant only).
#pragma once

#include <optional>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "sim/geodesy.h"
#include "sim/time.h"
#include "sim/trajectory.h"

namespace skylit::sim {

enum class GapPolicy { Hide, Hold };

struct TrajectoryState {
    Instant t;
    Geodetic position;                 // heightM in altRef (see the file comment)
    AltitudeRef altRef = AltitudeRef::Msl;
    glm::dvec3 ecefM{0.0};             // WGS84 ECEF, metres
    glm::dvec3 ecefVelocityMps{0.0};   // d(ecefM)/dt of the Hermite curve
    bool hasAttitude = false;
    glm::dquat ecefFromBody{1, 0, 0, 0};
    HeadingPitchRoll nedFromBodyHpr;   // in the NED frame at `position`
    bool held = false;                 // GapPolicy::Hold returned the state before a gap
};

class TrajectoryInterpolator {
public:
    explicit TrajectoryInterpolator(const TrajectoryObject& object, GapPolicy gaps = GapPolicy::Hide);

    std::optional<TrajectoryState> at(Instant t) const;
    Instant start() const { return samples_.front().t; }
    Instant end() const { return samples_.back().t; }
    std::size_t size() const { return samples_.size(); }

private:
    struct Node {
        Instant t;
        glm::dvec3 p, v;
        glm::dquat q;
        bool hasAttitude;
        bool breakBefore;
        AltitudeRef altRef;
    };
    TrajectoryState stateAtNode(std::size_t i) const;
    std::vector<TrajectorySample> samples_;
    std::vector<Node> nodes_;
    GapPolicy gaps_;
};

// Cubic Hermite between (p0, v0) at time 0 and (p1, v1) at time hS seconds, at u in
// [0, 1] (t = u·hS): the position and its time derivative. Units: metres and m/s in any
// fixed frame (ECEF here). Exact for cubics; C1 when consecutive intervals share their end
// values; error h⁴·max|p⁗|/384 against a smooth path whose velocities are given exactly.
struct HermitePoint {
    glm::dvec3 position, velocity;
};
HermitePoint hermite(const glm::dvec3& p0, const glm::dvec3& v0, const glm::dvec3& p1, const glm::dvec3& v1,
                     double hS, double u);

// Shortest-arc spherical interpolation from a to b (a and b unit), u in [0, 1]; falls back
// to normalised lerp when the angle is below 1e-6 rad, where both agree to 1e-12.
glm::dquat slerpShortest(const glm::dquat& a, const glm::dquat& b, double u);

}  // namespace skylit::sim
