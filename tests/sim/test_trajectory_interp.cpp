// Interpolation and derived attitude on synthetic tracks (labelled synthetic: written
// here from closed-form motion, so the expected state is known exactly): the antimeridian,
// a pole crossing, heading wrap, quaternion sign flips, pitch past 90°, gaps (hide and
// hold), C1 continuity at the knots, and the coordinated-turn roll of a derived attitude,
// including hovering and vertical flight.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/geodesy.h"
#include "sim/trajectory.h"
#include "sim/trajectory_interp.h"

using namespace skylit::sim;

namespace {

const Instant kT0 = Instant::parseIso8601("2021-06-01T12:00:00Z");

TrajectorySample sampleAt(double tS, const Geodetic& g) {
    TrajectorySample s;
    s.t = kT0.plusSeconds(tS);
    s.latDeg = g.latDeg;
    s.lonDeg = g.lonDeg;
    s.heightM = g.heightM;
    s.altRef = AltitudeRef::Ellipsoid;
    return s;
}

void setAttitude(TrajectorySample& s, double h, double p, double r) {
    s.attitude = AttitudeSource::Recorded;
    s.headingDeg = h;
    s.pitchDeg = p;
    s.rollDeg = r;
}

// Angle of the rotation between two unit quaternions, degrees.
double angleDeg(const glm::dquat& a, const glm::dquat& b) {
    double c = std::fabs(glm::dot(a, b));
    return 2.0 * std::acos(std::min(1.0, c)) * 180.0 / M_PI;
}

// SYNTHETIC: an equatorial circle at 10 km, 0.01°/s eastward, from lon 178°.
glm::dvec3 equatorEcef(double tS) {
    double r = kWgs84A + 10000.0, lon = (178.0 + 0.01 * tS) * M_PI / 180.0;
    return {r * std::cos(lon), r * std::sin(lon), 0.0};
}

}  // namespace

TEST(TrajectoryInterp, AntimeridianCrossingFollowsTheShortWay) {
    TrajectoryObject obj;
    for (int i = 0; i <= 40; ++i) obj.samples.push_back(sampleAt(10.0 * i, geodeticFromEcef(equatorEcef(10.0 * i))));
    TrajectoryInterpolator in(obj);
    for (double t = 0.5; t < 400.0; t += 3.7) {
        auto st = in.at(kT0.plusSeconds(t));
        ASSERT_TRUE(st);
        // Error bound: inside, r (ωh)^4 / 384 plus the centred slope's error, ~1e-6 m; in the
        // end intervals the one-sided slope is off by r ω³ h² / 3 = 1e-3 m/s, ~2 mm.
        ASSERT_LT(glm::length(st->ecefM - equatorEcef(t)), 5e-3) << t;
        ASSERT_LE(std::fabs(st->position.lonDeg), 180.0);
    }
}

TEST(TrajectoryInterp, PoleCrossingWithRecordedAttitude) {
    // SYNTHETIC: a great-circle meridian flight over the north pole at 1 km height, in
    // ECEF on the sphere of the polar radius: up lon 180 to the pole and down lon 0.
    double r = kWgs84A * (1.0 - kWgs84F) + 1000.0;
    auto pos = [&](double tS) {  // angle from the pole, rad; negative before it
        double a = (tS - 100.0) * 1e-4;
        return glm::dvec3(r * std::sin(a), 0.0, r * std::cos(a));
    };
    TrajectoryObject obj;
    for (int i = 0; i <= 20; ++i) {
        double t = 10.0 * i;
        Geodetic g = geodeticFromEcef(pos(t));
        TrajectorySample s = sampleAt(t, g);
        // Heading north on lon 180 (before), south on lon 0 (after): the same ECEF motion.
        // At the pole itself, north along lon 180 continues over the pole (geodesy.h).
        bool before = t < 100.0;
        setAttitude(s, before || t == 100.0 ? 0.0 : 180.0, 0.0, 0.0);
        if (t == 100.0) s.lonDeg = 180.0;
        obj.samples.push_back(s);
    }
    TrajectoryInterpolator in(obj);
    for (double t = 1.0; t < 200.0; t += 7.3) {
        auto st = in.at(kT0.plusSeconds(t));
        ASSERT_TRUE(st && st->hasAttitude);
        ASSERT_LE(st->position.latDeg, 90.0);
        ASSERT_LT(glm::length(st->ecefM - pos(t)), 0.05) << t;
        // Between two samples the true attitude turns uniformly about the east axis; the
        // slerp must match it, whatever side of the pole the samples sit on.
        int k = static_cast<int>(t / 10.0);
        glm::dquat qa = ecefFromBodyQuat(
            {obj.samples[static_cast<std::size_t>(k)].latDeg, obj.samples[static_cast<std::size_t>(k)].lonDeg, 0},
            {obj.samples[static_cast<std::size_t>(k)].headingDeg, 0, 0});
        glm::dquat qb = ecefFromBodyQuat({obj.samples[static_cast<std::size_t>(k + 1)].latDeg,
                                          obj.samples[static_cast<std::size_t>(k + 1)].lonDeg, 0},
                                         {obj.samples[static_cast<std::size_t>(k + 1)].headingDeg, 0, 0});
        ASSERT_LT(angleDeg(qa, qb), 0.1);  // consecutive samples 0.057° apart, not 180°
        ASSERT_LT(angleDeg(st->ecefFromBody, qa), angleDeg(qa, qb) + 1e-9) << t;
    }
}

TEST(TrajectoryInterp, HeadingWrapsThroughNorthNotSouth) {
    TrajectoryObject obj;
    for (int i = 0; i < 2; ++i) {
        TrajectorySample s = sampleAt(i, {45.0, 7.0 + 1e-5 * i, 1000.0});
        setAttitude(s, i == 0 ? 350.0 : 10.0, 0.0, 0.0);
        obj.samples.push_back(s);
    }
    auto st = TrajectoryInterpolator(obj).at(kT0.plusSeconds(0.5));
    ASSERT_TRUE(st);
    double h = st->nedFromBodyHpr.headingDeg;
    EXPECT_NEAR(std::remainder(h, 360.0), 0.0, 0.01);  // 1e-5° of longitude turns NED by <1e-5°
}

TEST(TrajectoryInterp, QuaternionSignFlipAndPitchPastNinety) {
    TrajectoryObject roll;
    for (int i = 0; i < 2; ++i) {
        TrajectorySample s = sampleAt(i, {10.0, 10.0, 500.0});
        setAttitude(s, 90.0, 0.0, i == 0 ? 179.0 : -179.0);
        roll.samples.push_back(s);
    }
    auto st = TrajectoryInterpolator(roll).at(kT0.plusSeconds(0.5));
    ASSERT_TRUE(st);
    EXPECT_NEAR(std::fabs(st->nedFromBodyHpr.rollDeg), 180.0, 1e-6);  // Euler lerp gives 0
    TrajectoryObject loop;
    for (int i = 0; i < 2; ++i) {
        TrajectorySample s = sampleAt(i, {10.0, 10.0, 500.0});
        setAttitude(s, 0.0, i == 0 ? 80.0 : 100.0, 0.0);  // 100° pitch as DCS writes it
        loop.samples.push_back(s);
    }
    st = TrajectoryInterpolator(loop).at(kT0.plusSeconds(0.5));
    ASSERT_TRUE(st);
    glm::dquat expect = ecefFromBodyQuat({10.0, 10.0, 500.0}, {0.0, 90.0, 0.0});
    EXPECT_LT(angleDeg(st->ecefFromBody, expect), 1e-6);
}

TEST(TrajectoryInterp, KnotsAreExactAndVelocityIsContinuous) {
    TrajectoryObject obj;
    // SYNTHETIC: uneven steps along an accelerating, climbing path.
    double ts[] = {0.0, 0.7, 2.0, 2.4, 4.0, 5.5};
    for (double t : ts) obj.samples.push_back(sampleAt(t, {40.0 + 1e-4 * t * t, 5.0 + 2e-4 * t, 100.0 + 3.0 * t}));
    TrajectoryInterpolator in(obj);
    for (std::size_t i = 0; i < 6; ++i) {
        auto st = in.at(obj.samples[i].t);
        ASSERT_TRUE(st);
        EXPECT_EQ(st->position.latDeg, obj.samples[i].latDeg);
    }
    for (std::size_t i = 1; i < 5; ++i) {
        auto l = in.at(obj.samples[i].t.plusSeconds(-1e-6)), r = in.at(obj.samples[i].t.plusSeconds(1e-6));
        ASSERT_TRUE(l && r);
        // C1: the Hermite slopes match at the knot; 2 µs of curvature changes v by < 1e-4 m/s.
        EXPECT_LT(glm::length(l->ecefVelocityMps - r->ecefVelocityMps), 1e-4) << i;
    }
    EXPECT_FALSE(in.at(obj.samples.front().t.plusSeconds(-0.001)));
    EXPECT_FALSE(in.at(obj.samples.back().t.plusSeconds(0.001)));
}

TEST(TrajectoryInterp, GapsAreHiddenOrHeldNeverBridged) {
    TrajectoryObject obj;
    for (int i = 0; i < 4; ++i) obj.samples.push_back(sampleAt(i < 2 ? i : 100 + i, {1.0 + 0.01 * i, 2.0, 300.0}));
    obj.samples[2].segmentBreakBefore = true;
    EXPECT_FALSE(TrajectoryInterpolator(obj, GapPolicy::Hide).at(kT0.plusSeconds(50)));
    auto held = TrajectoryInterpolator(obj, GapPolicy::Hold).at(kT0.plusSeconds(50));
    ASSERT_TRUE(held);
    EXPECT_TRUE(held->held);
    EXPECT_EQ(held->position.latDeg, obj.samples[1].latDeg);
}

TEST(TrajectoryDerived, CoordinatedTurnRollClimbPitchAndHover) {
    // SYNTHETIC: a level circle of radius 2 km at 100 m/s (roll atan(V²/(R g)) = 27.0°),
    // then a hover, written as an IGC-like CSV in skylit's format and loaded.
    const double R = 2000.0, V = 100.0, g = 9.80665;
    Geodetic centre{45.0, 10.0, 1000.0};
    std::string csv = "t_utc,lat_deg,lon_deg,h_m\n";
    auto row = [&](double t, const glm::dvec3& enu) {
        Geodetic p = geodeticFromEnu(centre, enu);
        char buf[160];
        std::snprintf(buf, sizeof buf, "%s,%.10f,%.10f,%.4f\n", kT0.plusSeconds(t).toIso8601Utc(3).c_str(), p.latDeg,
                      p.lonDeg, p.heightM);
        csv += buf;
    };
    for (int i = 0; i <= 60; ++i) {
        double a = V / R * i;  // counter-clockwise from east: a left turn
        row(i, {R * std::cos(a), R * std::sin(a), 0.0});
    }
    for (int i = 1; i <= 10; ++i) row(60 + i, {R * std::cos(V / R * 60), R * std::sin(V / R * 60), 0.0});
    for (int i = 1; i <= 10; ++i) row(70 + i, {R * std::cos(V / R * 60), R * std::sin(V / R * 60), 20.0 * i});
    Trajectory t = parseTrajectory(csv, "turn.csv");
    const auto& s = t.objects[0].samples;
    ASSERT_EQ(s.size(), 81u);
    double expectRoll = -std::atan(V * V / (R * g)) * 180.0 / M_PI;  // left turn: negative
    for (int i = 5; i <= 52; ++i) {  // away from the turn's ends, which the smoothing blurs
        const auto& x = s[static_cast<std::size_t>(i)];
        EXPECT_EQ(x.attitude, AttitudeSource::Derived);
        // Smoothing over 5 samples of a chord polygon: within 0.5° of the exact roll.
        EXPECT_NEAR(x.rollDeg, expectRoll, 0.5) << i;
        EXPECT_NEAR(x.pitchDeg, 0.0, 0.05) << i;
        // Heading: tangent of a counter-clockwise circle, 90° left of the radius.
        double a = V / R * i, vE = -std::sin(a), vN = std::cos(a);
        double h = std::atan2(vE, vN) * 180.0 / M_PI;
        EXPECT_NEAR(std::remainder(x.headingDeg - h, 360.0), 0.0, 0.3) << i;
    }
    // Hovering (63-70) and vertical climb (71-80): finite, heading and roll held.
    for (int i = 63; i <= 80; ++i) {
        const auto& x = s[static_cast<std::size_t>(i)];
        ASSERT_TRUE(std::isfinite(x.headingDeg) && std::isfinite(x.pitchDeg) && std::isfinite(x.rollDeg));
        EXPECT_EQ(x.headingDeg, s[63].headingDeg) << i;
        EXPECT_EQ(x.rollDeg, s[63].rollDeg) << i;
    }
    // The held heading is the turn's last, blurred by the smoothing: within 10°.
    EXPECT_NEAR(std::remainder(s[63].headingDeg - s[58].headingDeg, 360.0), 0.0, 10.0);
    EXPECT_NEAR(s[77].pitchDeg, 90.0, 0.5);  // straight up
}
