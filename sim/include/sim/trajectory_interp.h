// Interpolating a recorded trajectory at any instant. Position: cubic Hermite in ECEF
// (C1: position and velocity continuous), with each sample's velocity the slope of the
// parabola through it and its neighbours in the same segment (one-sided at segment ends,
// still second order).
// Attitude: the ecefFromBody quaternions of the samples, made sign-continuous (q and -q
// are one rotation; the shorter arc is always taken), then slerped. Working in ECEF means
// the antimeridian, the poles and heading wrap need no special case: no angle is ever
// interpolated. Euler angles are only read back at the end, in the NED frame at the
// interpolated position. TrajectoryInterpOptions adds a C1 tangent-space Hermite attitude,
// five-point slopes and the de-quantisation of coarsely written sample times; the method
// above is the simple reference (referenceInterpOptions), the defaults are the first two,
// which measured better on real recordings.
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

#include <cstdint>
#include <optional>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "sim/geodesy.h"
#include "sim/time.h"
#include "sim/trajectory.h"

namespace skylit::sim {

enum class GapPolicy { Hide, Hold };

// How attitude is interpolated between two samples.
enum class AttitudeInterp {
    // Shortest-arc slerp: the simple reference. C0; error O(h² · angular acceleration).
    Slerp,
    // Cubic Hermite in the tangent space of the rotation at the interval's first sample:
    // q(u) = q_a · exp(r(u)), r the Hermite from 0 to log(q_a⁻¹ q_b) whose end slopes are
    // the samples' body rates (each the three-point parabola slope of the log-map to its
    // neighbours), the far one carried into q_a's tangent space by the inverse right
    // Jacobian of SO(3), so the rate is continuous across samples (C1). Exact for a
    // constant body rate; error O(h³ · angular jerk) from the O(h²) rates.
    TangentHermite,
};

// The defaults are the configuration that measured best on real ACMI samples held out
// from their recordings, at every spacing measured (bench/RESULTS.md, "Trajectories"):
// five-point slopes and the tangent-space Hermite attitude. referenceInterpOptions() is
// the simple reference (three-point slopes, slerp) the tests hold them against.
struct TrajectoryInterpOptions {
    GapPolicy gaps = GapPolicy::Hide;
    AttitudeInterp attitude = AttitudeInterp::TangentHermite;
    // Estimate each sample's true time from its position when the file writes times
    // coarsely (e.g. ACMI to 10 ms): see dequantiseSampleTimes. Off by default: it moves
    // the knots off the recorded instants.
    bool dequantiseTimes = false;
    // Samples each slope (velocity, body rate) is fitted through: 3 (the parabola, O(h²))
    // or 5 (the quartic, O(h⁴), but it weighs the samples' noise more). Anything else
    // throws InputError (seven points amplify the noise: bench/RESULTS.md).
    std::size_t slopePoints = 5;
};

// The simple reference: parabola (three-point) slopes and shortest-arc slerp.
inline TrajectoryInterpOptions referenceInterpOptions(GapPolicy gaps = GapPolicy::Hide) {
    TrajectoryInterpOptions o;
    o.gaps = gaps;
    o.attitude = AttitudeInterp::Slerp;
    o.slopePoints = 3;
    return o;
}

struct TrajectoryState {
    Instant t;
    Geodetic position;  // heightM in altRef (see the file comment)
    AltitudeRef altRef = AltitudeRef::Msl;
    glm::dvec3 ecefM{0.0};            // WGS84 ECEF, metres
    glm::dvec3 ecefVelocityMps{0.0};  // d(ecefM)/dt of the Hermite curve
    bool hasAttitude = false;
    glm::dquat ecefFromBody{1, 0, 0, 0};
    HeadingPitchRoll nedFromBodyHpr;  // in the NED frame at `position`
    bool held = false;                // GapPolicy::Hold returned the state before a gap
};

class TrajectoryInterpolator {
public:
    explicit TrajectoryInterpolator(const TrajectoryObject& object, GapPolicy gaps = GapPolicy::Hide);
    TrajectoryInterpolator(const TrajectoryObject& object, const TrajectoryInterpOptions& options);

    std::optional<TrajectoryState> at(Instant t) const;
    Instant start() const { return samples_.front().t; }
    Instant end() const { return samples_.back().t; }
    std::size_t size() const { return samples_.size(); }

private:
    struct Node {
        Instant t;  // the sample's instant, or its estimate with dequantiseTimes
        glm::dvec3 p, v;
        glm::dquat q;
        glm::dvec3 w{0.0};  // body angular velocity, rad/s (TangentHermite only)
        bool hasAttitude;
        bool breakBefore;
        AltitudeRef altRef;
    };
    TrajectoryState stateAtNode(std::size_t i) const;
    std::vector<TrajectorySample> samples_;
    std::vector<Node> nodes_;
    GapPolicy gaps_;
    AttitudeInterp attitude_ = AttitudeInterp::Slerp;
};

// Estimated true times of samples whose times were written to a quantum (ACMI writes
// frame times to 10 ms, so at 250 m/s a sample's position is off its labelled time by up to
// ±1.25 m along the track). The quantum is the coarsest of 0.1 s, 10 ms, 1 ms that divides
// every step from the first sample; none found, the times are returned unchanged. Each
// sample with two neighbours on both sides in its segment is moved along the time axis
// to where the cubic through those four neighbours passes closest to it (the along-track
// part of its misfit, divided by the speed), within ±0.45 quantum of its label (0.45, not
// 0.5, keeps the times strictly increasing); twelve damped Jacobi passes let the
// neighbours settle. Only the sample-to-sample part of the time error is recovered: a
// smooth warp of the times is invisible in the positions (and harmless).
// Others keep their label, as does any sample slower than 1 m/s (there the time is not
// observable from the motion). Uses nothing but the samples given. Accuracy: on a smooth
// synthetic track at 250 m/s and 9 Hz, the sample-to-sample time error falls from 3.4 ms
// RMS (10 ms rounding) to the figure tests/sim/test_traj_interp_higher_order.cpp pins.
// positionsEcefM and times (seconds from any origin) are parallel; breaks (same length,
// true where a sample starts a new segment) are never crossed.
std::vector<double> dequantiseSampleTimes(const std::vector<glm::dvec3>& positionsEcefM,
                                          const std::vector<double>& timesS, const std::vector<bool>& breaks);
// The quantum that divides every step of `timesNs` (offsets from the first sample): 0.1 s,
// 10 ms or 1 ms, or 0 when none does.
std::int64_t sampleTimeQuantumNs(const std::vector<std::int64_t>& timesNs);

// Rotation vector (axis · angle, rad, angle in [0, π]) of a unit quaternion, and back.
// Accurate to a few ulps; small angles use the series, so log(exp(r)) = r to 1e-16 rad.
glm::dvec3 rotationVectorFromQuat(const glm::dquat& q);
glm::dquat quatFromRotationVector(const glm::dvec3& r);

// Cubic Hermite between (p0, v0) at time 0 and (p1, v1) at time hS seconds, at u in
// [0, 1] (t = u·hS): the position and its time derivative. Units: metres and m/s in any
// fixed frame (ECEF here). Exact for cubics; C1 when consecutive intervals share their end
// values; error h⁴·max|p⁗|/384 against a smooth path whose velocities are given exactly.
struct HermitePoint {
    glm::dvec3 position, velocity;
};
HermitePoint hermite(const glm::dvec3& p0, const glm::dvec3& v0, const glm::dvec3& p1, const glm::dvec3& v1, double hS,
                     double u);

// Shortest-arc spherical interpolation from a to b (a and b unit), u in [0, 1]; falls back
// to normalised lerp when the angle is below 1e-6 rad, where both agree to 1e-12.
glm::dquat slerpShortest(const glm::dquat& a, const glm::dquat& b, double u);

}  // namespace skylit::sim
