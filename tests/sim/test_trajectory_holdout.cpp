// The hold-out accuracy of trajectory interpolation as bench/RESULTS.md ("## Trajectories")
// publishes it, for the hold-out of every other sample (dropped and predicted from the rest)
// on the two real ACMI recordings in tests/data/trajectories/acmi: position RMS (m) and
// attitude RMS (deg) of the FlightGear-style baseline and of each method. The computation is
// bench/trajectory_holdout.h, the same code the bench that prints the table runs, so that
// the suite holds the published figures: each within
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
#include "trajectory_holdout.h"

using namespace skylit::sim;

namespace {

using namespace skylit::holdout;

struct Row {
    const char* file;
    bool airOnly;
    std::size_t n;
    double posRmsM[kMethods];  // baseline, reference, 5-point + tangent (the default), + de-quantised
    double attRmsDeg[kMethods];
};

// bench/RESULTS.md and bench/HISTORY.md ("Trajectories"), the "1 in 2" rows.
constexpr Row kPublished[] = {
    {"simple-acmi.txt.acmi", false, 3550, {0.367, 0.364, 0.368, 0.434}, {0.1724, 0.1723, 0.1000, 0.1013}},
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
        const Trajectory t = loadTrajectory(std::string(SKYLIT_TEST_DATA) + "/trajectories/acmi/" + p.file);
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
    const Trajectory f14 = loadTrajectory(std::string(SKYLIT_TEST_DATA) + "/trajectories/acmi/simple-acmi.txt.acmi");
    const Trajectory normandy = loadTrajectory(std::string(SKYLIT_TEST_DATA) + "/trajectories/acmi/sample.zip.acmi");
    const Result a = holdOutEveryOther(f14, false), b = holdOutEveryOther(normandy, false);
    // "met for Normandy position over all objects (0.14)"; "F-14 attitude (0.58)".
    EXPECT_NEAR(stats(b.e[2].pos).rms / stats(b.e[0].pos).rms, 0.14, 0.005);
    EXPECT_NEAR(stats(a.e[2].att).rms / stats(a.e[0].att).rms, 0.58, 0.005);
    // Across the track the reference is ten times better than linear on the F-14 (0.006 m
    // against 0.059 m).
    EXPECT_NEAR(stats(a.e[1].across).rms, 0.006, allowed(0.006));
    EXPECT_NEAR(stats(a.e[0].across).rms, 0.059, allowed(0.059));
}

}  // namespace
