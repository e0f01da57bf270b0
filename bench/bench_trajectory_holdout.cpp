// Hold-out accuracy of trajectory interpolation on the real ACMI recordings:
// drop every other sample, predict the dropped ones from the rest at their recorded times,
// and compare with the recorded state. Methods: the default TrajectoryInterpolator (cubic
// Hermite in ECEF with three-point velocities + quaternion slerp), five-point slopes with
// the tangent-space Hermite attitude, and that with de-quantised sample times. Baseline:
// what FlightGear's replay does — position linear in time (here in ECEF, which already
// spares it the antimeridian), each Euler angle lerped on its own (the shorter way round,
// as FlightGear's "angular" properties are). Position error: ECEF distance, metres, and
// its parts along and across the track; attitude error: angle of the rotation between
// predicted and recorded body attitude, degrees. The printed table is what
// bench/RESULTS.md records; Google Benchmark then times TrajectoryInterpolator::at().
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "sim/geodesy.h"
#include "sim/trajectory.h"
#include "sim/trajectory_interp.h"

using namespace skylit::sim;

namespace {

std::string dataDir() {
    std::string f = __FILE__;
    return f.substr(0, f.rfind('/')) + "/../tests/data/trajectories/acmi/";
}

double lerpAngleDeg(double a, double b, double u) { return a + std::remainder(b - a, 360.0) * u; }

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
const char* const kMethodNames[kMethods] = {"baseline (linear + Euler lerp)", "Hermite + slerp (default)",
                                            "5-point slopes + tangent Hermite", "... + de-quantised times"};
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

void report(const std::string& label, const Result& r) {
    const Stats pb = stats(r.e[0].pos), ab = stats(r.e[0].att), fl = stats(r.floorM);
    for (int m = 0; m < kMethods; ++m) {
        const Stats po = stats(r.e[m].pos), al = stats(r.e[m].along), ac = stats(r.e[m].across), ao = stats(r.e[m].att);
        std::printf("| %s | %s | %zu | %.3f | %.3f | %.3f | %.2f | %zu | %.4f | %.4f | %.2f |\n", label.c_str(),
                    kMethodNames[m], r.e[m].pos.size(), po.rms, al.rms, ac.rms, pb.rms > 0 ? po.rms / pb.rms : 0.0,
                    r.e[m].att.size(), ao.rms, ao.p95, ab.rms > 0 ? ao.rms / ab.rms : 0.0);
    }
    std::printf("| %s | one label's rounding, RMS of \\|v\\|·q/√12 | %zu | %.3f | | | %.2f | | | | |\n", label.c_str(),
                r.floorM.size(), fl.rms, pb.rms > 0 ? fl.rms / pb.rms : 0.0);
}

void runHoldOut() {
    std::printf("| file, hold-out, objects | method | n | pos RMS (m) | along RMS (m) | across RMS (m) | pos ratio | n att | att RMS (deg) | att p95 (deg) | att ratio |\n");
    std::printf("|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
    for (const char* name : {"simple-acmi.txt.acmi", "sample.zip.acmi"}) {
        Trajectory t = loadTrajectory(dataDir() + name);
        // keep = 2 is the published hold-out (every other sample dropped); 4 and 8 show how
        // the methods part as the step grows past the recording's own noise.
        for (std::size_t keep : {2u, 4u, 8u}) {
            Result all, air;
            for (const auto& obj : t.objects) {
                holdOut(obj, keep, all);
                if (obj.type.find("Air") != std::string::npos) holdOut(obj, keep, air);
            }
            std::string label = std::string(name) + ", 1 in " + std::to_string(keep);
            report(label + ", all", all);
            report(label + ", Air", air);
        }
    }
    std::fflush(stdout);
}

void BM_InterpolatorAt(benchmark::State& state) {
    static Trajectory t = loadTrajectory(dataDir() + "simple-acmi.txt.acmi");
    const TrajectoryObject* best = &t.objects.front();
    for (const auto& o : t.objects)
        if (o.samples.size() > best->samples.size()) best = &o;
    TrajectoryInterpolator in(*best);
    double span = in.end().secondsSince(in.start());
    double u = 0;
    for (auto _ : state) {
        u += 0.6180339887;
        if (u > 1) u -= 1;
        benchmark::DoNotOptimize(in.at(in.start().plusSeconds(u * span)));
    }
}
BENCHMARK(BM_InterpolatorAt);

}  // namespace

int main(int argc, char** argv) {
    runHoldOut();
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
