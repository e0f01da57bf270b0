// Hold-out accuracy of trajectory interpolation on the real ACMI recordings (issue 4):
// drop every other sample, predict the dropped ones from the rest, and compare with the
// recorded state. Ours: cubic Hermite in ECEF + quaternion slerp (sim/trajectory_interp.h).
// Baseline: what FlightGear's replay does — position linear in time (here in ECEF, which
// already spares it the antimeridian), each Euler angle lerped on its own (the shorter way
// round, as FlightGear's "angular" properties are). Position error: ECEF distance, metres.
// Attitude error: angle of the rotation between predicted and recorded body attitude,
// degrees. The printed table is what bench/RESULTS.md records; Google Benchmark then times
// TrajectoryInterpolator::at().
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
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

struct Errors {
    std::vector<double> pos, att;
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

void holdOut(const TrajectoryObject& obj, std::size_t keep, Errors& ours, Errors& base) {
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
    TrajectoryInterpolator in(kept);
    for (std::size_t i = 1; i + 1 < s.size(); ++i) {
        if (i % keep == 0) continue;
        std::size_t ia = i - i % keep, ib = ia + keep;
        if (ib >= s.size()) break;
        const TrajectorySample &a = s[ia], &b = s[ib], &truth = s[i];
        bool broken = false;
        for (std::size_t j = ia + 1; j <= ib; ++j) broken = broken || s[j].segmentBreakBefore;
        if (broken) continue;  // not bridged by either method
        auto st = in.at(truth.t);
        if (!st) continue;
        glm::dvec3 pTrue = ecefFromGeodetic({truth.latDeg, truth.lonDeg, truth.heightM});
        glm::dvec3 pa = ecefFromGeodetic({a.latDeg, a.lonDeg, a.heightM});
        glm::dvec3 pb = ecefFromGeodetic({b.latDeg, b.lonDeg, b.heightM});
        double u = truth.t.secondsSince(a.t) / b.t.secondsSince(a.t);
        glm::dvec3 pLin = pa + (pb - pa) * u;
        ours.pos.push_back(glm::length(st->ecefM - pTrue));
        base.pos.push_back(glm::length(pLin - pTrue));
        bool att = truth.attitude == AttitudeSource::Recorded && a.attitude == AttitudeSource::Recorded &&
                   b.attitude == AttitudeSource::Recorded;
        if (!att) continue;
        Geodetic gTrue{truth.latDeg, truth.lonDeg, truth.heightM};
        glm::dquat qTrue = ecefFromBodyQuat(gTrue, {truth.headingDeg, truth.pitchDeg, truth.rollDeg});
        ours.att.push_back(rotationAngleDeg(st->ecefFromBody, qTrue));
        HeadingPitchRoll lerped{lerpAngleDeg(a.headingDeg, b.headingDeg, u), lerpAngleDeg(a.pitchDeg, b.pitchDeg, u),
                                lerpAngleDeg(a.rollDeg, b.rollDeg, u)};
        Geodetic gLin = geodeticFromEcef(pLin);
        base.att.push_back(rotationAngleDeg(ecefFromBodyQuat(gLin, lerped), qTrue));
    }
}

void report(const std::string& label, const Errors& ours, const Errors& base) {
    Stats po = stats(ours.pos), pb = stats(base.pos), ao = stats(ours.att), ab = stats(base.att);
    std::printf("| %s | position (m) | %zu | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f | %.2f |\n", label.c_str(), ours.pos.size(),
                po.mean, pb.mean, po.rms, pb.rms, po.p95, pb.p95, pb.rms > 0 ? po.rms / pb.rms : 0.0);
    std::printf("| %s | attitude (deg) | %zu | %.4f | %.4f | %.4f | %.4f | %.4f | %.4f | %.2f |\n", label.c_str(),
                ours.att.size(), ao.mean, ab.mean, ao.rms, ab.rms, ao.p95, ab.p95, ab.rms > 0 ? ao.rms / ab.rms : 0.0);
}

void runHoldOut() {
    std::printf("| file | quantity | n | mean ours | mean baseline | RMS ours | RMS baseline | p95 ours | p95 baseline | RMS ratio |\n");
    std::printf("|---|---|---:|---:|---:|---:|---:|---:|---:|---:|\n");
    for (const char* name : {"simple-acmi.txt.acmi", "sample.zip.acmi"}) {
        Trajectory t = loadTrajectory(dataDir() + name);
        // keep = 2 is the hold-out (every other sample dropped); 4 and 8 show how
        // the two methods part as the step grows past the recording's own noise.
        for (std::size_t keep : {2u, 4u, 8u}) {
            Errors ours, base, oursAir, baseAir;
            for (const auto& obj : t.objects) {
                holdOut(obj, keep, ours, base);
                if (obj.type.find("Air") != std::string::npos) holdOut(obj, keep, oursAir, baseAir);
            }
            std::string label = std::string(name) + ", keep 1 in " + std::to_string(keep);
            report(label + ", all objects", ours, base);
            report(label + ", Air only", oursAir, baseAir);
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
