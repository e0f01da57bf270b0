// Attitude from the track alone. Per segment: velocities by three-point parabola slopes
// of the ECEF positions (trajectory/slope.h), turned into the NED frame at
// each sample and smoothed by a centred moving average; heading = atan2(vE, vN) (the
// ground track), pitch = atan2(-vD, ground speed) (the flight-path angle), and roll from
// the coordinated-turn relation tan φ = V·ω/g with V the speed and ω the rate of the
// unwrapped heading, itself smoothed. Below minSpeedMps (hovering, parked) all three hold
// their last value; below minGroundSpeedMps (vertical flight) heading and roll hold. On
// the ground (OpenSky onground) pitch and roll are 0. This is a kinematic estimate: it
// ignores wind (heading is track, not true heading) and sideslip, so expect errors of a
// few degrees in heading and up to ~10° in roll in gusty or uncoordinated flight.
#include "trajectory/derive.h"

#include <cmath>

#include "sim/geodesy.h"
#include "trajectory/slope.h"

namespace skylit::sim::traj {
namespace {

constexpr double kDeg = 180.0 / M_PI;

template <class T>
std::vector<T> movingAverage(const std::vector<T>& v, int half) {
    std::vector<T> out(v.size());
    auto n = static_cast<long>(v.size());
    for (long i = 0; i < n; ++i) {
        long a = std::max(0L, i - half), b = std::min(n - 1, i + half);
        T sum{};
        for (long j = a; j <= b; ++j) sum += v[static_cast<std::size_t>(j)];
        out[static_cast<std::size_t>(i)] = sum / static_cast<double>(b - a + 1);
    }
    return out;
}

void deriveSegment(TrajectorySample* s, std::size_t n, bool onlyMissing, const DeriveOptions& o) {
    std::vector<double> t(n);
    std::vector<glm::dvec3> p(n), vNed(n);
    for (std::size_t i = 0; i < n; ++i) {
        t[i] = s[i].t.secondsSince(s[0].t);
        p[i] = ecefFromGeodetic({s[i].latDeg, s[i].lonDeg, s[i].heightM});
    }
    for (std::size_t i = 0; i < n; ++i) vNed[i] = nedFromEcef(s[i].latDeg, s[i].lonDeg) * parabolaSlope(p, t, i);
    vNed = movingAverage(vNed, o.smoothHalfWindow);

    // Heading and pitch, holding through slow or vertical stretches.
    std::vector<double> heading(n), pitch(n);
    std::vector<bool> headingKnown(n, false);
    double lastHeading = NAN, lastPitch = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        double vh = std::hypot(vNed[i].x, vNed[i].y), v = glm::length(vNed[i]);
        if (v >= o.minSpeedMps) lastPitch = std::atan2(-vNed[i].z, vh) * kDeg;
        if (vh >= o.minGroundSpeedMps) {
            double h = std::atan2(vNed[i].y, vNed[i].x) * kDeg;
            // Unwrap against the last value so the rate below never sees a 360° jump.
            if (!std::isnan(lastHeading)) h = lastHeading + std::remainder(h - lastHeading, 360.0);
            lastHeading = h;
            headingKnown[i] = true;
        }
        heading[i] = lastHeading;
        pitch[i] = s[i].onGround ? 0.0 : lastPitch;
    }
    // Before the first moving sample there is no "last" heading: take the first known.
    std::size_t first = 0;
    while (first < n && !headingKnown[first]) ++first;
    double fill = first < n ? heading[first] : 0.0;
    for (std::size_t i = 0; i < n && std::isnan(heading[i]); ++i) heading[i] = fill;

    std::vector<double> rate(n);
    for (std::size_t i = 0; i < n; ++i) rate[i] = parabolaSlope(heading, t, i) / kDeg;
    rate = movingAverage(rate, o.smoothHalfWindow);
    double lastRoll = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        double v = glm::length(vNed[i]), vh = std::hypot(vNed[i].x, vNed[i].y);
        if (v >= o.minSpeedMps && vh >= o.minGroundSpeedMps) lastRoll = std::atan(v * rate[i] / o.gravityMps2) * kDeg;
        double roll = s[i].onGround ? 0.0 : lastRoll;
        if (onlyMissing && s[i].attitude != AttitudeSource::None) continue;
        s[i].attitude = AttitudeSource::Derived;
        s[i].headingDeg = std::fmod(std::fmod(heading[i], 360.0) + 360.0, 360.0);
        s[i].pitchDeg = pitch[i];
        s[i].rollDeg = roll;
    }
}

}  // namespace

void deriveAttitude(std::vector<TrajectorySample>& samples, bool onlyMissing, const DeriveOptions& options) {
    std::size_t start = 0;
    for (std::size_t i = 1; i <= samples.size(); ++i) {
        if (i == samples.size() || samples[i].segmentBreakBefore) {
            deriveSegment(samples.data() + start, i - start, onlyMissing, options);
            start = i;
        }
    }
}

}  // namespace skylit::sim::traj
