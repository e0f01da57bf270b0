// Attitude derived from the track, for formats that record none (IGC, GPX, OpenSky, ACMI
// weapons without angles). Private to sim; see derive.cpp for the method and its limits.
#pragma once

#include <vector>

#include "sim/trajectory.h"

namespace skylit::sim::traj {

// Tuning of the derivation. Speeds in m/s, times in s.
struct DeriveOptions {
    double minSpeedMps = 1.0;        // below: hovering or parked; hold the last angles
    double minGroundSpeedMps = 1.0;  // below (and moving): vertical; hold heading and roll
    int smoothHalfWindow = 2;        // centred moving average over 2k+1 samples
    double gravityMps2 = 9.80665;
};

// Fills heading, pitch and roll of the samples (all, or only those without an attitude)
// with AttitudeSource::Derived. Segments (segmentBreakBefore) are handled separately.
void deriveAttitude(std::vector<TrajectorySample>& samples, bool onlyMissing, const DeriveOptions& options = {});

}  // namespace skylit::sim::traj
