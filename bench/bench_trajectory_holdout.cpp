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
#include "trajectory_holdout.h"

using namespace skylit::sim;

namespace {

std::string dataDir() {
    std::string f = __FILE__;
    return f.substr(0, f.rfind('/')) + "/../tests/data/trajectories/acmi/";
}

using namespace skylit::holdout;

const char* const kMethodNames[kMethods] = {"baseline (linear + Euler lerp)", "Hermite + slerp (default)",
                                            "5-point slopes + tangent Hermite", "... + de-quantised times"};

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
    std::printf(
        "| file, hold-out, objects | method | n | pos RMS (m) | along RMS (m) | across RMS (m) | pos ratio | n att | att RMS (deg) | att p95 (deg) | att ratio |\n");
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

// Every spacing from 1 in 2 up to where the kept samples are 2 s apart (median), each as
// the ratio to the baseline of the reference and of the default (5-point + tangent
// Hermite), over all objects and over aircraft alone.
void runSpacingSweep() {
    std::printf(
        "\n| file | 1 in | median step (s) | n | pos ratio ref | pos ratio default | att ratio ref | att ratio default | Air pos ratio default | Air att ratio default |\n");
    std::printf("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
    auto ratio = [](const std::vector<double>& a, const std::vector<double>& b) {
        const double rb = stats(b).rms;
        return rb > 0 ? stats(a).rms / rb : 0.0;
    };
    for (const char* name : {"simple-acmi.txt.acmi", "sample.zip.acmi"}) {
        Trajectory t = loadTrajectory(dataDir() + name);
        for (std::size_t keep = 2; keep <= 64; ++keep) {
            Result all, air;
            for (const auto& obj : t.objects) {
                holdOut(obj, keep, all);
                if (obj.type.find("Air") != std::string::npos) holdOut(obj, keep, air);
            }
            if (all.stepS.empty()) break;
            std::vector<double> steps = all.stepS;
            std::nth_element(steps.begin(), steps.begin() + static_cast<std::ptrdiff_t>(steps.size() / 2), steps.end());
            const double median = steps[steps.size() / 2];
            std::printf("| %s | %zu | %.2f | %zu | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f |\n", name, keep, median,
                        all.e[0].pos.size(), ratio(all.e[1].pos, all.e[0].pos), ratio(all.e[2].pos, all.e[0].pos),
                        ratio(all.e[1].att, all.e[0].att), ratio(all.e[2].att, all.e[0].att),
                        ratio(air.e[2].pos, air.e[0].pos), ratio(air.e[2].att, air.e[0].att));
            if (median > 2.0) break;
        }
    }
    std::fflush(stdout);
}

// One at() call on the longest track of simple-acmi; range(0) 1: the default options,
// 0: the reference (three-point slopes + slerp), timed in the same run.
void BM_InterpolatorAt(benchmark::State& state) {
    static Trajectory t = loadTrajectory(dataDir() + "simple-acmi.txt.acmi");
    const TrajectoryObject* best = &t.objects.front();
    for (const auto& o : t.objects)
        if (o.samples.size() > best->samples.size()) best = &o;
    TrajectoryInterpolator in(*best, state.range(0) ? TrajectoryInterpOptions{} : referenceInterpOptions());
    double span = in.end().secondsSince(in.start());
    double u = 0;
    for (auto _ : state) {
        u += 0.6180339887;
        if (u > 1) u -= 1;
        benchmark::DoNotOptimize(in.at(in.start().plusSeconds(u * span)));
    }
}
BENCHMARK(BM_InterpolatorAt)->Arg(0)->Arg(1);

}  // namespace

int main(int argc, char** argv) {
    runHoldOut();
    runSpacingSweep();
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
