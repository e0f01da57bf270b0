// The higher-order interpolation options of TrajectoryInterpolator on synthetic tracks
// (labelled synthetic: closed-form motion written here, so the truth is known): the
// tangent-space Hermite attitude against slerp (exact for constant angular acceleration,
// C1 across samples), five-point slopes, the rotation-vector maps, and the de-quantisation
// of sample times written to 10 ms.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "base/error.h"
#include "sim/geodesy.h"
#include "sim/trajectory.h"
#include "sim/trajectory_interp.h"

using namespace skylit::sim;

namespace {

const Instant kT0 = Instant::parseIso8601("2021-06-01T12:00:00Z");

// Angle of the rotation between two unit quaternions, degrees, from the vector part
// (2 asin |v|): accurate near zero, where acos of the dot product loses half the digits.
double angleDeg(const glm::dquat& a, const glm::dquat& b) {
    glm::dquat d = glm::conjugate(a) * b;
    double s = std::min(1.0, glm::length(glm::dvec3(d.x, d.y, d.z)));
    return 2.0 * std::asin(s) * 180.0 / M_PI;
}

// SYNTHETIC: an aircraft at a fixed point (so the NED frame does not turn) whose roll
// accelerates uniformly, roll = 0.5 α t², while its heading turns at a constant rate:
// the two rotations do not commute, so the body rate changes direction too.
constexpr double kRollAccelDegS2 = 40.0, kHeadingRateDegS = 10.0;
const Geodetic kWhere{45.0, 7.0, 3000.0};
HeadingPitchRoll attitudeAt(double tS) {
    return {30.0 + kHeadingRateDegS * tS, 5.0, 0.5 * kRollAccelDegS2 * tS * tS};
}

TrajectoryObject rollingTrack(double stepS, int n) {
    TrajectoryObject o;
    for (int i = 0; i < n; ++i) {
        TrajectorySample s;
        s.t = kT0.plusSeconds(stepS * i);
        s.latDeg = kWhere.latDeg;
        s.lonDeg = kWhere.lonDeg;
        s.heightM = kWhere.heightM;
        s.altRef = AltitudeRef::Ellipsoid;
        s.attitude = AttitudeSource::Recorded;
        HeadingPitchRoll a = attitudeAt(stepS * i);
        s.headingDeg = a.headingDeg;
        s.pitchDeg = a.pitchDeg;
        s.rollDeg = a.rollDeg;
        o.samples.push_back(s);
    }
    return o;
}

}  // namespace

TEST(TrajectoryInterpHigherOrder, RotationVectorMapsRoundTrip) {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int k = 0; k < 1000; ++k) {
        glm::dvec3 axis = glm::normalize(glm::dvec3(u(rng), u(rng), u(rng)));
        // Angles from 1e-12 rad to just short of π, where the short way is still unique.
        double angle = k == 0 ? 1e-12 : (k == 1 ? M_PI - 1e-9 : std::fabs(u(rng)) * (M_PI - 1e-6));
        glm::dvec3 r = axis * angle;
        glm::dvec3 back = rotationVectorFromQuat(quatFromRotationVector(r));
        ASSERT_LT(glm::length(back - r), 1e-14 + 4e-16 * angle) << angle;
    }
    // q and -q are one rotation: the map takes the short way for both.
    glm::dquat q = quatFromRotationVector({0.3, -0.2, 0.1});
    EXPECT_LT(glm::length(rotationVectorFromQuat(-q) - glm::dvec3(0.3, -0.2, 0.1)), 1e-15);
    EXPECT_EQ(rotationVectorFromQuat(glm::dquat(1, 0, 0, 0)), glm::dvec3(0.0));
}

TEST(TrajectoryInterpHigherOrder, TangentHermiteBeatsSlerpUnderAngularAcceleration) {
    // 4 Hz samples. Slerp's midpoint error is about α h²/8 = 0.31° for the roll alone; the
    // tangent Hermite with parabola rates is exact for a rotation vector quadratic in time,
    // and here off only by the heading turn's cross-coupling (third order in h).
    const double h = 0.25;
    TrajectoryObject obj = rollingTrack(h, 13);
    TrajectoryInterpolator slerp(obj, referenceInterpOptions()),
        tangent(obj, {.attitude = AttitudeInterp::TangentHermite, .slopePoints = 3});
    double worstSlerp = 0, worstTangent = 0;
    for (double t = 0.5; t < 2.5; t += 0.01) {
        glm::dquat truth = ecefFromBodyQuat(kWhere, attitudeAt(t));
        worstSlerp = std::max(worstSlerp, angleDeg(slerp.at(kT0.plusSeconds(t))->ecefFromBody, truth));
        worstTangent = std::max(worstTangent, angleDeg(tangent.at(kT0.plusSeconds(t))->ecefFromBody, truth));
    }
    EXPECT_GT(worstSlerp, 0.25);
    EXPECT_LT(worstTangent, 0.02);  // measured 0.004°; the bound leaves room, not a factor 12
    // At the samples both return the sample itself (to the quaternion rounding, 1e-12°).
    glm::dquat atKnot = tangent.at(kT0.plusSeconds(1.0))->ecefFromBody;
    EXPECT_LT(angleDeg(atKnot, ecefFromBodyQuat(kWhere, attitudeAt(1.0))), 1e-9);
}

TEST(TrajectoryInterpHigherOrder, TangentHermiteIsExactForAConstantBodyRate) {
    // A constant body rate is a straight line in the tangent space: the parabola rate is
    // exact and so is the Hermite, so the error is rounding (1e-9° allows 2e-11 rad).
    TrajectoryObject obj;
    const glm::dquat q0 = ecefFromBodyQuat(kWhere, {10, 20, 30});
    const glm::dvec3 w(0.4, -0.3, 0.9);  // rad/s, body frame
    for (int i = 0; i < 8; ++i) {
        glm::dquat q = q0 * quatFromRotationVector(w * (0.3 * i));
        TrajectorySample s;
        s.t = kT0.plusSeconds(0.3 * i);
        s.latDeg = kWhere.latDeg;
        s.lonDeg = kWhere.lonDeg;
        s.heightM = kWhere.heightM;
        s.altRef = AltitudeRef::Ellipsoid;
        s.attitude = AttitudeSource::Recorded;
        HeadingPitchRoll a = headingPitchRollFromEcefFromBody(kWhere, q);
        s.headingDeg = a.headingDeg;
        s.pitchDeg = a.pitchDeg;
        s.rollDeg = a.rollDeg;
        obj.samples.push_back(s);
    }
    TrajectoryInterpolator tangent(obj, {.attitude = AttitudeInterp::TangentHermite, .slopePoints = 3});
    for (double t = 0.05; t < 2.1; t += 0.07) {
        glm::dquat truth = q0 * quatFromRotationVector(w * t);
        ASSERT_LT(angleDeg(tangent.at(kT0.plusSeconds(t))->ecefFromBody, truth), 1e-9) << t;
    }
}

TEST(TrajectoryInterpHigherOrder, TangentHermiteBodyRateIsContinuousAtSamples) {
    // C1: the body rate from a 1 µs finite difference just before and just after a sample
    // agrees for the tangent Hermite (within 1e-4 rad/s: the difference's own O(δt) bias),
    // and jumps for slerp, whose rate is the chord's on each side (here 0.17 rad/s apart).
    TrajectoryObject obj = rollingTrack(0.25, 9);
    auto rate = [&](const TrajectoryInterpolator& in, double tS) {
        const double d = 1e-6;
        glm::dquat a = in.at(kT0.plusSeconds(tS))->ecefFromBody, b = in.at(kT0.plusSeconds(tS + d))->ecefFromBody;
        return rotationVectorFromQuat(glm::conjugate(a) * b) / d;
    };
    TrajectoryInterpolator slerp(obj, referenceInterpOptions()),
        tangent(obj, {.attitude = AttitudeInterp::TangentHermite, .slopePoints = 3});
    const double knot = 1.0;
    EXPECT_LT(glm::length(rate(tangent, knot - 2e-6) - rate(tangent, knot + 1e-6)), 1e-4);
    EXPECT_GT(glm::length(rate(slerp, knot - 2e-6) - rate(slerp, knot + 1e-6)), 0.1);
}

TEST(TrajectoryInterpHigherOrder, TheReferenceIsSlerp) {
    TrajectoryObject obj = rollingTrack(0.25, 5);
    TrajectoryInterpolator def(obj, referenceInterpOptions());
    auto st = def.at(kT0.plusSeconds(0.375));
    glm::dquat a = ecefFromBodyQuat(kWhere, attitudeAt(0.25)), b = ecefFromBodyQuat(kWhere, attitudeAt(0.5));
    EXPECT_LT(angleDeg(st->ecefFromBody, slerpShortest(a, b, 0.5)), 1e-9);
}

// The defaults are what measured best on the real recordings (bench/RESULTS.md): the
// tangent Hermite with five-point slopes; the plain constructor takes them.
TEST(TrajectoryInterpHigherOrder, TheDefaultIsTheTangentHermiteWithFivePointSlopes) {
    const TrajectoryInterpOptions o;
    EXPECT_EQ(o.attitude, AttitudeInterp::TangentHermite);
    EXPECT_EQ(o.slopePoints, 5u);
    EXPECT_FALSE(o.dequantiseTimes);
    TrajectoryObject obj = rollingTrack(0.25, 13);
    TrajectoryInterpolator plain(obj), best(obj, TrajectoryInterpOptions{}), ref(obj, referenceInterpOptions());
    const Instant t = kT0.plusSeconds(1.375);
    EXPECT_EQ(angleDeg(plain.at(t)->ecefFromBody, best.at(t)->ecefFromBody), 0.0);
    EXPECT_GT(angleDeg(plain.at(t)->ecefFromBody, ref.at(t)->ecefFromBody), 0.01);  // degrees apart
}

TEST(TrajectoryInterpHigherOrder, FivePointSlopesReduceThePositionError) {
    // SYNTHETIC: a 300 m/s, 6 g level turn sampled at 2 Hz (ωh = 0.098 rad). Three-point
    // slopes are off by v (ωh)²/6 = 0.48 m/s, five-point by O(v (ωh)⁴): the position error
    // between samples falls accordingly (measured 0.023 m to 0.00037 m).
    const double v = 300.0, w = 6 * 9.80665 / v, h = 0.5;
    const glm::dvec3 c = ecefFromGeodetic(kWhere);
    const glm::dmat3 ned = glm::transpose(nedFromEcef(kWhere.latDeg, kWhere.lonDeg));  // ecefFromNed
    auto pos = [&](double t) {
        return c + ned * glm::dvec3(v / w * std::sin(w * t), v / w * (1 - std::cos(w * t)), 0.0);
    };
    TrajectoryObject obj;
    for (int i = 0; i < 21; ++i) {
        TrajectorySample s;
        s.t = kT0.plusSeconds(h * i);
        Geodetic g = geodeticFromEcef(pos(h * i));
        s.latDeg = g.latDeg;
        s.lonDeg = g.lonDeg;
        s.heightM = g.heightM;
        s.altRef = AltitudeRef::Ellipsoid;
        obj.samples.push_back(s);
    }
    TrajectoryInterpolator three(obj, referenceInterpOptions()),
        five(obj, {.attitude = AttitudeInterp::Slerp, .slopePoints = 5});
    double e3 = 0, e5 = 0;
    for (double t = 2.0; t < 8.0; t += 0.05) {  // inside, where both are centred
        e3 = std::max(e3, glm::length(three.at(kT0.plusSeconds(t))->ecefM - pos(t)));
        e5 = std::max(e5, glm::length(five.at(kT0.plusSeconds(t))->ecefM - pos(t)));
    }
    EXPECT_GT(e3, 0.015);
    EXPECT_LT(e5, 0.1 * e3);
    EXPECT_THROW((TrajectoryInterpolator(obj, {.slopePoints = 7})), skylit::InputError);
    EXPECT_THROW((TrajectoryInterpolator(obj, {.slopePoints = 0})), skylit::InputError);
}

TEST(TrajectoryInterpHigherOrder, SampleTimeQuantum) {
    EXPECT_EQ(sampleTimeQuantumNs({5, 5 + 110'000'000, 5 + 230'000'000}), 10'000'000);
    EXPECT_EQ(sampleTimeQuantumNs({0, 200'000'000, 1'300'000'000}), 100'000'000);
    EXPECT_EQ(sampleTimeQuantumNs({0, 1'000'000, 3'000'000}), 1'000'000);
    EXPECT_EQ(sampleTimeQuantumNs({0, 1'000'001}), 0);
}

TEST(TrajectoryInterpHigherOrder, DequantisationRecoversTrueTimesFromTheMotion) {
    // SYNTHETIC: 250 m/s with a gentle pull-up (so the speed along the track varies),
    // true sample times 0.1111 s apart with ±3 ms jitter, written to 10 ms as ACMI does.
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> jitter(-0.003, 0.003);
    auto pos = [](double t) { return glm::dvec3(250.0 * t + 3.0 * t * t, 0.5 * t * t * t, 4e6); };
    std::vector<glm::dvec3> p;
    std::vector<double> label, truth;
    std::vector<bool> breaks;
    for (int i = 0; i < 200; ++i) {
        double tau = 0.1111 * i + jitter(rng);
        truth.push_back(tau);
        label.push_back(std::round(tau * 100.0) / 100.0);
        p.push_back(pos(tau));
        breaks.push_back(false);
    }
    std::vector<double> est = dequantiseSampleTimes(p, label, breaks);
    // Only the sample-to-sample part of a time error is observable (a smooth warp of the
    // times fits the positions with a smoothly different speed), so compare that part:
    // each error less the mean of its neighbours' errors.
    double before = 0, after = 0;
    for (std::size_t i = 3; i + 3 < p.size(); ++i) {
        auto hf = [&](const std::vector<double>& e, std::size_t k) {
            return (e[k] - truth[k]) - 0.5 * ((e[k - 1] - truth[k - 1]) + (e[k + 1] - truth[k + 1]));
        };
        before += hf(label, i) * hf(label, i);
        after += hf(est, i) * hf(est, i);
        ASSERT_LE(std::fabs(est[i] - label[i]), 0.0045 + 1e-12);  // never beyond 0.45 quantum
    }
    // Measured: 3.4 ms RMS in the labels, 0.28 ms in the estimates.
    EXPECT_GT(std::sqrt(before / 194), 2e-3);
    EXPECT_LT(std::sqrt(after / 194), 0.15 * std::sqrt(before / 194));
    // The two samples at each end keep their labels.
    EXPECT_EQ(est[0], label[0]);
    EXPECT_EQ(est[199], label[199]);
    // Hovering: the time is not observable from the motion, so the labels stay.
    std::vector<glm::dvec3> still(p.size(), glm::dvec3(4e6, 0, 0));
    EXPECT_EQ(dequantiseSampleTimes(still, label, breaks), label);
    // Times with no common quantum are left as they are.
    std::vector<double> fine = truth;
    EXPECT_EQ(dequantiseSampleTimes(p, fine, breaks), fine);
}
