// The hold-out accuracy of trajectory interpolation as bench/RESULTS.md ("## Trajectories")
// publishes it, for the standard hold-out (every other sample dropped and predicted from the rest)
// on the two real ACMI recordings in tests/data/trajectories/acmi: position RMS (m) and
// attitude RMS (deg) of the FlightGear-style baseline and of each method. The computation is
// bench/bench_trajectory_holdout.cpp's (the table's source, which is built only with the
// benchmarks), repeated here so that the suite holds the published figures: each within
// 0.5% (+ 0.001 in the table's last digit), and the published conclusions (the 5-point +
// tangent method's 0.14 position ratio on Normandy and 0.58 attitude ratio on the F-14)
// follow from them. Accuracy does not depend on the machine (no -ffast-math,
// -ffp-contract=off).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "sim/geodesy.h"
#include "sim/trajectory.h"
#include "sim/trajectory_interp.h"

using namespace skylit::sim;

namespace {

double lerpAngleDeg(double a, double b, double u) {
    return a + std::remainder(b - a, 360.0) * u;
}

double rotationAngleDeg(const glm::dquat& a, const glm::dquat& b) {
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

Stats stats(std::vector<double> v) {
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
// parabola slopes + slerp, the default options); 2 five-point slopes for the velocities
// and body rates, with the tangent-space Hermite attitude; 3 adds the time de-quantisation.
// Each sees only the kept samples.
constexpr int kMethods = 4;
const TrajectoryInterpOptions kOptions[3] = {
    {},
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
};

void addError(Errors& e, const glm::dvec3& p, const glm::dvec3& pTrue, const glm::dvec3& trackDir) {
    const glm::dvec3 d = p - pTrue;
    const double along = glm::dot(d, trackDir);
    e.pos.push_back(glm::length(d));
    e.along.push_back(along);
    e.across.push_back(glm::length(d - along * trackDir));
}

void holdOut(const TrajectoryObject& obj, std::size_t keep, Result& res) {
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
    const TrajectoryInterpolator ref(kept, kOptions[0]), better(kept, kOptions[1]),
        dequant(kept, kOptions[2]);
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
        addError(res.e[0], pLin, pTrue, dir);
        for (int m = 0; m < 3; ++m) addError(res.e[m + 1], st[m]->ecefM, pTrue, dir);
        bool att = truth.attitude == AttitudeSource::Recorded &&
                   a.attitude == AttitudeSource::Recorded && b.attitude == AttitudeSource::Recorded;
        if (!att) continue;
        Geodetic gTrue{truth.latDeg, truth.lonDeg, truth.heightM};
        glm::dquat qTrue =
            ecefFromBodyQuat(gTrue, {truth.headingDeg, truth.pitchDeg, truth.rollDeg});
        HeadingPitchRoll lerped{lerpAngleDeg(a.headingDeg, b.headingDeg, u),
                                lerpAngleDeg(a.pitchDeg, b.pitchDeg, u),
                                lerpAngleDeg(a.rollDeg, b.rollDeg, u)};
        Geodetic gLin = geodeticFromEcef(pLin);
        res.e[0].att.push_back(rotationAngleDeg(ecefFromBodyQuat(gLin, lerped), qTrue));
        for (int m = 0; m < 3; ++m)
            res.e[m + 1].att.push_back(rotationAngleDeg(st[m]->ecefFromBody, qTrue));
    }
}

struct Row {
    const char* file;
    bool airOnly;
    std::size_t n;
    double posRmsM[kMethods];  // baseline, default, 5-point + tangent, + de-quantised
    double attRmsDeg[kMethods];
};

// bench/RESULTS.md and bench/HISTORY.md ("Trajectories"), the "1 in 2" rows.
constexpr Row kPublished[] = {
    {"simple-acmi.txt.acmi",
     false,
     3550,
     {0.367, 0.364, 0.368, 0.434},
     {0.1724, 0.1723, 0.1000, 0.1013}},
    {"sample.zip.acmi", false, 45762, {6.788, 2.434, 0.980, 0.999}, {0.838, 0.837, 0.744, 0.744}},
    {"sample.zip.acmi", true, 33388, {0.768, 0.667, 0.682, 0.572}, {0.843, 0.842, 0.748, 0.747}},
};

double allowed(double published) {
    return 0.005 * published + 0.001;
}

Result holdOutEveryOther(const Trajectory& t, bool airOnly) {
    Result r;
    for (const auto& obj : t.objects)
        if (!airOnly || obj.type.find("Air") != std::string::npos) holdOut(obj, 2, r);
    return r;
}

TEST(TrajectoryHoldout, EveryOtherSampleHeldOutGivesThePublishedErrors) {
    for (const Row& p : kPublished) {
        const Trajectory t =
            loadTrajectory(std::string(SKYLIT_TEST_DATA) + "/trajectories/acmi/" + p.file);
        const Result r = holdOutEveryOther(t, p.airOnly);
        const std::string what = std::string(p.file) + (p.airOnly ? ", Air" : ", all");
        EXPECT_EQ(r.e[0].pos.size(), p.n) << what << ": held-out samples";
        for (int m = 0; m < kMethods; ++m) {
            EXPECT_NEAR(stats(r.e[m].pos).rms, p.posRmsM[m], allowed(p.posRmsM[m]))
                << what << ", method " << m << ": position RMS, m";
            EXPECT_NEAR(stats(r.e[m].att).rms, p.attRmsDeg[m], allowed(p.attRmsDeg[m]))
                << what << ", method " << m << ": attitude RMS, deg";
        }
    }
}

TEST(TrajectoryHoldout, PublishedRatiosAgainstTheBaseline) {
    const Trajectory f14 =
        loadTrajectory(std::string(SKYLIT_TEST_DATA) + "/trajectories/acmi/simple-acmi.txt.acmi");
    const Trajectory normandy =
        loadTrajectory(std::string(SKYLIT_TEST_DATA) + "/trajectories/acmi/sample.zip.acmi");
    const Result a = holdOutEveryOther(f14, false), b = holdOutEveryOther(normandy, false);
    // "met for Normandy position over all objects (0.14)"; "F-14 attitude (0.58)".
    EXPECT_NEAR(stats(b.e[2].pos).rms / stats(b.e[0].pos).rms, 0.14, 0.005);
    EXPECT_NEAR(stats(a.e[2].att).rms / stats(a.e[0].att).rms, 0.58, 0.005);
    // Across the track the default is ten times better than linear on the F-14 (0.006 m
    // against 0.059 m).
    EXPECT_NEAR(stats(a.e[1].across).rms, 0.006, allowed(0.006));
    EXPECT_NEAR(stats(a.e[0].across).rms, 0.059, allowed(0.059));
}

}  // namespace
