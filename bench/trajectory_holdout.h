// Hold-out accuracy of trajectory interpolation, the computation behind bench/RESULTS.md's
// "Trajectories" table: drop all but every keep-th sample of a recorded object, predict
// the dropped ones at their recorded times from the rest, and collect the errors of a
// baseline (position linear in ECEF, each Euler angle lerped the shorter way round, as
// FlightGear's replay does) and of three TrajectoryInterpolator configurations. Position
// errors are ECEF metres (and their parts along and across the recorded track), attitude
// errors the angle of the rotation between predicted and recorded body attitude, degrees.
// Shared by bench/bench_trajectory_holdout.cpp (which prints the table) and
// tests/sim/test_trajectory_holdout.cpp (which holds the published figures).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <vector>

#include "sim/geodesy.h"
#include "sim/trajectory.h"
#include "sim/trajectory_interp.h"

namespace skylit::holdout {

using namespace skylit::sim;

inline double lerpAngleDeg(double a, double b, double u) {
    return a + std::remainder(b - a, 360.0) * u;
}

inline double rotationAngleDeg(const glm::dquat& a, const glm::dquat& b) {
    return 2.0 * std::acos(std::min(1.0, std::fabs(glm::dot(a, b)))) * 180.0 / M_PI;
}

// One method's errors over the held-out samples. Position also split into the part along
// the recorded track (where a sample's time error shows: at speed v, a time off by δ puts
// the sample v·δ along the track) and the part across it (which time errors do not touch,
// to first order: the interpolant's shape shows there).
struct Errors {
    std::vector<double> pos, along, across, att;
};

struct Stats {
    double mean, rms, p95, max;
};

inline Stats stats(std::vector<double> v) {
    if (v.empty()) return {0, 0, 0, 0};
    double sum = 0, sq = 0;
    for (double x : v) {
        sum += x;
        sq += x * x;
    }
    std::sort(v.begin(), v.end());
    auto n = static_cast<double>(v.size());
    return {sum / n, std::sqrt(sq / n), v[static_cast<std::size_t>(0.95 * (n - 1))], v.back()};
}

// The methods compared. 0 is the baseline; 1 the reference interpolator (Hermite with
// parabola slopes + slerp, referenceInterpOptions); 2 five-point slopes for the velocities
// and body rates, with the tangent-space Hermite attitude (the default options); 3 adds
// the time de-quantisation.
// Each sees only the kept samples.
inline constexpr int kMethods = 4;
inline const TrajectoryInterpOptions kOptions[3] = {
    referenceInterpOptions(),
    {.attitude = AttitudeInterp::TangentHermite, .slopePoints = 5},
    {.attitude = AttitudeInterp::TangentHermite, .dequantiseTimes = true, .slopePoints = 5},
};

struct Result {
    Errors e[kMethods];
    // Per held-out sample, what rounding its own time label alone puts along the track if
    // rounding errors were independent and uniform: |v| · q/√12 (q the file's time quantum,
    // |v| from the full recording's neighbours). No fit, no method: a scale for the
    // along-track column.
    std::vector<double> floorM;
    // Per held-out sample, the step between the two kept samples around it, seconds: what
    // "1 in keep" means in time for this recording.
    std::vector<double> stepS;
};

inline void addError(Errors& e, const glm::dvec3& p, const glm::dvec3& pTrue, const glm::dvec3& trackDir) {
    const glm::dvec3 d = p - pTrue;
    const double along = glm::dot(d, trackDir);
    e.pos.push_back(glm::length(d));
    e.along.push_back(along);
    e.across.push_back(glm::length(d - along * trackDir));
}

inline void holdOut(const TrajectoryObject& obj, std::size_t keep, Result& res) {
    const auto& s = obj.samples;
    if (s.size() < 2 * keep + 1) return;
    TrajectoryObject kept;
    kept.id = obj.id;
    bool pendingBreak = false;
    for (std::size_t i = 0; i < s.size(); ++i) {
        pendingBreak = pendingBreak || s[i].segmentBreakBefore;
        if (i % keep == 0) {
            kept.samples.push_back(s[i]);
            kept.samples.back().segmentBreakBefore = pendingBreak && i > 0;
            pendingBreak = false;
        }
    }
    const TrajectoryInterpolator ref(kept, kOptions[0]), better(kept, kOptions[1]), dequant(kept, kOptions[2]);
    const TrajectoryInterpolator* ours[3] = {&ref, &better, &dequant};
    std::vector<std::int64_t> labelsNs;
    for (const auto& k : s) labelsNs.push_back(k.t.nanosecondsSince(s.front().t));
    const double quantumS = static_cast<double>(sampleTimeQuantumNs(labelsNs)) * 1e-9;
    for (std::size_t i = 1; i + 1 < s.size(); ++i) {
        if (i % keep == 0) continue;
        std::size_t ia = i - i % keep, ib = ia + keep;
        if (ib >= s.size()) break;
        const TrajectorySample &a = s[ia], &b = s[ib], &truth = s[i];
        bool broken = false;
        for (std::size_t j = ia + 1; j <= ib; ++j) broken = broken || s[j].segmentBreakBefore;
        if (broken) continue;  // not bridged by either method
        std::optional<TrajectoryState> st[3];
        bool all = true;
        for (int m = 0; m < 3; ++m) {
            st[m] = ours[m]->at(truth.t);
            all = all && st[m].has_value();
        }
        if (!all) continue;
        glm::dvec3 pTrue = ecefFromGeodetic({truth.latDeg, truth.lonDeg, truth.heightM});
        glm::dvec3 pa = ecefFromGeodetic({a.latDeg, a.lonDeg, a.heightM});
        glm::dvec3 pb = ecefFromGeodetic({b.latDeg, b.lonDeg, b.heightM});
        double u = truth.t.secondsSince(a.t) / b.t.secondsSince(a.t);
        glm::dvec3 pLin = pa + (pb - pa) * u;
        // Track direction: the neighbours' chord in the full recording (not a method's).
        glm::dvec3 chord = ecefFromGeodetic({s[i + 1].latDeg, s[i + 1].lonDeg, s[i + 1].heightM}) -
                           ecefFromGeodetic({s[i - 1].latDeg, s[i - 1].lonDeg, s[i - 1].heightM});
        double chordT = s[i + 1].t.secondsSince(s[i - 1].t);
        glm::dvec3 dir = glm::length(chord) > 0 ? chord / glm::length(chord) : glm::dvec3(0.0);
        res.floorM.push_back(glm::length(chord) / chordT * quantumS / std::sqrt(12.0));
        res.stepS.push_back(b.t.secondsSince(a.t));
        addError(res.e[0], pLin, pTrue, dir);
        for (int m = 0; m < 3; ++m) addError(res.e[m + 1], st[m]->ecefM, pTrue, dir);
        bool att = truth.attitude == AttitudeSource::Recorded && a.attitude == AttitudeSource::Recorded &&
                   b.attitude == AttitudeSource::Recorded;
        if (!att) continue;
        Geodetic gTrue{truth.latDeg, truth.lonDeg, truth.heightM};
        glm::dquat qTrue = ecefFromBodyQuat(gTrue, {truth.headingDeg, truth.pitchDeg, truth.rollDeg});
        HeadingPitchRoll lerped{lerpAngleDeg(a.headingDeg, b.headingDeg, u), lerpAngleDeg(a.pitchDeg, b.pitchDeg, u),
                                lerpAngleDeg(a.rollDeg, b.rollDeg, u)};
        Geodetic gLin = geodeticFromEcef(pLin);
        res.e[0].att.push_back(rotationAngleDeg(ecefFromBodyQuat(gLin, lerped), qTrue));
        for (int m = 0; m < 3; ++m) res.e[m + 1].att.push_back(rotationAngleDeg(st[m]->ecefFromBody, qTrue));
    }
}

}  // namespace skylit::holdout
