// Tests of sim/geodesy.h against GeographicLib used directly (Geocentric's rotation matrix,
// LocalCartesian) and against rotations composed independently from glm::angleAxis. Hard
// cases: the poles, the antimeridian, heights -500 m .. 100 km, pitch +-90, heading wrap,
// and a quaternion against its negative.
#include <gtest/gtest.h>

#include <GeographicLib/Geocentric.hpp>
#include <GeographicLib/LocalCartesian.hpp>
#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "sim/geodesy.h"

namespace skylit::sim {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

double maxAbsDiff(const glm::dmat3& a, const glm::dmat3& b) {
    double m = 0;
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) m = std::max(m, std::fabs(a[c][r] - b[c][r]));
    return m;
}

// The angle of the rotation a^T b, in degrees.
double angleBetweenDeg(const glm::dmat3& a, const glm::dmat3& b) {
    const glm::dmat3 r = glm::transpose(a) * b;
    const double c = std::clamp((r[0][0] + r[1][1] + r[2][2] - 1.0) / 2.0, -1.0, 1.0);
    return std::acos(c) / kDeg;
}

std::vector<Geodetic> testPoints() {
    std::vector<Geodetic> pts = {{90, 0, 0},    {-90, 0, 0},     {90, 137, 100000},  {-90, -45, -500},
                                 {0, 180, 0},   {0, -180, 0},    {12, 179.9999, 0},  {12, -179.9999, 0},
                                 {45, 0, -500}, {45, 0, 100000}, {89.999999, 10, 0}, {0, 0, 0}};
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int i = 0; i < 500; ++i) pts.push_back({std::asin(u(rng)) / kDeg, 180 * u(rng), 50250 + 50250 * u(rng)});
    return pts;
}

TEST(Geodesy, LocalFramesMatchGeographicLib) {
    const auto& g = GeographicLib::Geocentric::WGS84();
    for (const Geodetic& p : testPoints()) {
        double x, y, z;
        std::vector<double> m(9);
        g.Forward(p.latDeg, p.lonDeg, p.heightM, x, y, z, m);
        glm::dmat3 ref;  // GeographicLib's M is row-major ECEF-from-ENU
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c) ref[c][r] = m[static_cast<std::size_t>(3 * r + c)];
        EXPECT_LT(maxAbsDiff(ecefFromEnu(p.latDeg, p.lonDeg), ref), 1e-15) << p.latDeg << " " << p.lonDeg;
        EXPECT_LT(maxAbsDiff(enuFromEcef(p.latDeg, p.lonDeg) * ref, glm::dmat3(1.0)), 1e-15);
        const glm::dvec3 ecef = ecefFromGeodetic(p);
        EXPECT_LT(glm::length(ecef - glm::dvec3(x, y, z)), 1e-9);  // metres
        // NED is ENU with the axes swapped and up negated.
        EXPECT_LT(maxAbsDiff(ecefFromNed(p.latDeg, p.lonDeg), ecefFromEnu(p.latDeg, p.lonDeg) * enuFromNed()), 1e-16);
    }
}

TEST(Geodesy, GeodeticRoundTripsThroughEcef) {
    for (const Geodetic& p : testPoints()) {
        const Geodetic back = geodeticFromEcef(ecefFromGeodetic(p));
        EXPECT_NEAR(back.latDeg, p.latDeg, 1e-11);  // 1e-11 deg = 1 um
        EXPECT_NEAR(back.heightM, p.heightM, 1e-8);
        if (std::fabs(p.latDeg) < 90) {
            const double dl = std::remainder(back.lonDeg - p.lonDeg, 360.0);
            EXPECT_NEAR(dl * std::cos(p.latDeg * kDeg), 0.0, 1e-11);
        }
    }
}

TEST(Geodesy, EnuPointsMatchLocalCartesian) {
    const Geodetic origin{47.3, 8.5, 400};
    GeographicLib::LocalCartesian lc(origin.latDeg, origin.lonDeg, origin.heightM);
    for (const Geodetic& p : testPoints()) {
        double x, y, z;
        lc.Forward(p.latDeg, p.lonDeg, p.heightM, x, y, z);
        const glm::dvec3 e = enuFromGeodetic(origin, p);
        EXPECT_LT(glm::length(e - glm::dvec3(x, y, z)), 1e-8 * (1 + glm::length(e) * 1e-6));  // metres
        const Geodetic back = geodeticFromEnu(origin, e);
        EXPECT_NEAR(back.heightM, p.heightM, 1e-6);
    }
}

TEST(Geodesy, FramesAreContinuousAtThePolesAlongTheGivenMeridian) {
    for (double lon : {0.0, 90.0, -135.0, 180.0}) {
        EXPECT_LT(maxAbsDiff(ecefFromNed(90.0, lon), ecefFromNed(90.0 - 1e-9, lon)), 1e-10);
        EXPECT_LT(maxAbsDiff(ecefFromNed(-90.0, lon), ecefFromNed(-90.0 + 1e-9, lon)), 1e-10);
        // Down is exactly -z at the north pole; north points along the meridian lon + 180.
        const glm::dmat3 m = ecefFromNed(90.0, lon);
        EXPECT_EQ(m[2], glm::dvec3(0, 0, -1));
        EXPECT_NEAR(m[0].x, -std::cos(lon * kDeg), 2.5e-16);
        EXPECT_NEAR(m[0].y, -std::sin(lon * kDeg), 2.5e-16);
    }
}

TEST(Geodesy, AntimeridianFramesAgree) {
    EXPECT_LT(maxAbsDiff(ecefFromNed(33.0, 180.0), ecefFromNed(33.0, -180.0)), 1e-16);
    // 0.0002 degrees of longitude apart across the antimeridian.
    EXPECT_NEAR(angleBetweenDeg(ecefFromNed(12.0, 179.9999), ecefFromNed(12.0, -179.9999)), 0.0002,
                2e-6);  // a turn of the frame by the longitude step about the axis
}

TEST(Geodesy, FramesOfTwoPointsDifferByTheAngleBetweenTheirNormals) {
    // On one meridian the rotation is exactly the latitude difference about east.
    const glm::dmat3 r = nedToFromNedFrom({47.0, 8.0, 0}, {44.3, 8.0, 0});
    EXPECT_NEAR(angleBetweenDeg(glm::dmat3(1.0), r), 2.7, 1e-10);
    // 300 km due east at 45N: the normals turn by about 2.7 degrees too (GeographicLib gives the
    // point; the rotation angle is at least the angle between the up vectors).
    GeographicLib::LocalCartesian lc(45.0, 0.0, 0.0);
    double lat, lon, h;
    lc.Reverse(300000.0, 0.0, 0.0, lat, lon, h);
    const glm::dmat3 r2 = nedToFromNedFrom({lat, lon, 0}, {45.0, 0.0, 0});
    const glm::dvec3 upA = ecefFromEnu(45, 0)[2], upB = ecefFromEnu(lat, lon)[2];
    const double normalsDeg = std::acos(glm::dot(upA, upB)) / kDeg;
    EXPECT_NEAR(normalsDeg, 2.7, 0.05);
    EXPECT_GE(angleBetweenDeg(glm::dmat3(1.0), r2) + 1e-12, normalsDeg);
    // And it maps the NED vector of a fixed ECEF direction at A to the one at B.
    const glm::dvec3 ecefDir = glm::normalize(glm::dvec3(0.3, -0.2, 0.9));
    const glm::dvec3 atA = nedFromEcef(45, 0) * ecefDir, atB = nedFromEcef(lat, lon) * ecefDir;
    EXPECT_LT(glm::length(r2 * atA - atB), 1e-15);
}

glm::dquat referenceQuat(const HeadingPitchRoll& a) {
    return glm::angleAxis(a.headingDeg * kDeg, glm::dvec3(0, 0, 1)) *
           glm::angleAxis(a.pitchDeg * kDeg, glm::dvec3(0, 1, 0)) *
           glm::angleAxis(a.rollDeg * kDeg, glm::dvec3(1, 0, 0));
}

TEST(Geodesy, AttitudeMatchesComposedAxisRotationsAndRoundTrips) {
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> h(-720, 720), p(-89.9999, 89.9999), r(-179.999, 180);
    for (int i = 0; i < 2000; ++i) {
        const HeadingPitchRoll a{h(rng), p(rng), r(rng)};
        const glm::dquat q = nedFromBodyQuat(a);
        EXPECT_NEAR(std::fabs(glm::dot(q, referenceQuat(a))), 1.0, 1e-14);
        EXPECT_LT(maxAbsDiff(nedFromBody(a), glm::mat3_cast(referenceQuat(a))), 1e-14);
        for (const glm::dquat& s : {q, -q}) {
            const HeadingPitchRoll b = headingPitchRollFromNedFromBody(s);
            EXPECT_NEAR(std::remainder(b.headingDeg - a.headingDeg, 360.0), 0.0, 1e-8);
            EXPECT_NEAR(b.pitchDeg, a.pitchDeg, 1e-8);
            EXPECT_NEAR(std::remainder(b.rollDeg - a.rollDeg, 360.0), 0.0, 1e-8);
            EXPECT_GE(b.headingDeg, 0.0);
            EXPECT_LT(b.headingDeg, 360.0);
            EXPECT_GT(b.rollDeg, -180.0);
            EXPECT_LE(b.rollDeg, 180.0);
        }
    }
}

TEST(Geodesy, HeadingWraps) {
    EXPECT_LT(maxAbsDiff(nedFromBody({360.0, 5, 5}), nedFromBody({0.0, 5, 5})), 1e-15);
    EXPECT_LT(maxAbsDiff(nedFromBody({-10.0, 5, 5}), nedFromBody({350.0, 5, 5})), 1e-15);
    EXPECT_NEAR(headingPitchRollFromNedFromBody(nedFromBodyQuat({-10.0, 0, 0})).headingDeg, 350.0, 1e-12);
    EXPECT_NEAR(headingPitchRollFromNedFromBody(nedFromBodyQuat({720.5, 0, 0})).headingDeg, 0.5, 1e-12);
    const double h = headingPitchRollFromNedFromBody(nedFromBodyQuat({-1e-13, 0, 0})).headingDeg;
    EXPECT_TRUE(h >= 0.0 && h < 360.0) << h;
}

TEST(Geodesy, GimbalLockIsDefinedAndKeepsTheRotation) {
    for (double pitch : {90.0, -90.0}) {
        for (const HeadingPitchRoll a : {HeadingPitchRoll{30, pitch, 10}, HeadingPitchRoll{300, pitch, -170}}) {
            const glm::dmat3 m = nedFromBody(a);
            const HeadingPitchRoll b = headingPitchRollFromNedFromBody(m);
            EXPECT_EQ(b.pitchDeg, pitch);
            EXPECT_EQ(b.rollDeg, 0.0);
            const double expected = pitch > 0 ? a.headingDeg - a.rollDeg : a.headingDeg + a.rollDeg;
            EXPECT_NEAR(std::remainder(b.headingDeg - expected, 360.0), 0.0, 1e-9);
            EXPECT_LT(maxAbsDiff(nedFromBody(b), m), 1e-12);
        }
    }
    // Just off the lock the angles may trade heading for roll, but the rotation survives.
    const HeadingPitchRoll near{40, 89.9999999, 25};
    EXPECT_LT(maxAbsDiff(nedFromBody(headingPitchRollFromNedFromBody(nedFromBodyQuat(near))), nedFromBody(near)),
              1e-12);
}

TEST(Geodesy, BodyAxesInEcefAndScene) {
    // Heading east, level, on the equator at lon 0: the nose points along ECEF +y.
    const glm::dquat q = ecefFromBodyQuat({0, 0, 0}, {90, 0, 0});
    EXPECT_LT(glm::length(q * glm::dvec3(1, 0, 0) - glm::dvec3(0, 1, 0)), 1e-15);
    // Nose up 90 at the north pole: the nose points along +z.
    EXPECT_LT(glm::length(ecefFromBodyQuat({90, 0, 0}, {0, 90, 0}) * glm::dvec3(1, 0, 0) - glm::dvec3(0, 0, 1)), 1e-15);
    // Round trip through ECEF at a point far from the origin.
    const Geodetic at{-33.9, 151.2, 3000};
    const HeadingPitchRoll a{123, -12, 33};
    const HeadingPitchRoll b = headingPitchRollFromEcefFromBody(at, ecefFromBodyQuat(at, a));
    EXPECT_NEAR(b.headingDeg, 123, 1e-9);
    EXPECT_NEAR(b.pitchDeg, -12, 1e-9);
    EXPECT_NEAR(b.rollDeg, 33, 1e-9);
    // In the scene frame of an origin 300 km away, level flight is tilted by ~2.7 degrees.
    const Geodetic origin{45.0, 0.0, 0.0};
    const Geodetic away{47.7, 0.0, 0.0};
    const glm::dvec3 noseEnu = enuFromBodyQuat(origin, away, {0, 0, 0}) * glm::dvec3(1, 0, 0);
    EXPECT_NEAR(std::asin(noseEnu.z) / kDeg, -2.7, 1e-9);
}

TEST(Geodesy, FusedEcefAndNedAxesEqualTheSeparateCallsBitForBit) {
    // World poses each scripted object through the fused forms; they must change no bit.
    std::mt19937_64 rng(15);
    std::uniform_real_distribution<double> lat(-90.0, 90.0), lon(-540.0, 540.0), h(-500.0, 1e5), ang(-720.0, 720.0);
    std::vector<Geodetic> points = {{90.0, 0.0, 0.0},   {-90.0, 180.0, 10.0}, {0.0, 180.0, 0.0},
                                    {0.0, -180.0, 0.0}, {45.0, 90.0, 1e5},    {-0.0, -0.0, -500.0}};
    for (int i = 0; i < 2000; ++i) points.push_back({lat(rng), lon(rng), h(rng)});
    for (const Geodetic& p : points) {
        glm::dmat3 ned(0.0);
        const glm::dvec3 fused = ecefFromGeodetic(p, ned);
        const glm::dvec3 ecef = ecefFromGeodetic(p);
        const glm::dmat3 ref = ecefFromNed(p.latDeg, p.lonDeg);
        ASSERT_EQ(std::memcmp(&fused, &ecef, sizeof ecef), 0) << p.latDeg << " " << p.lonDeg;
        ASSERT_EQ(std::memcmp(&ned, &ref, sizeof ref), 0) << p.latDeg << " " << p.lonDeg;
        const HeadingPitchRoll hpr{ang(rng), std::fmod(ang(rng), 90.0), ang(rng)};
        const glm::dquat q = nedFromBodyQuat(halfAngle(hpr.headingDeg), halfAngle(hpr.pitchDeg),
                                             halfAngle(hpr.rollDeg));
        const glm::dquat qRef = nedFromBodyQuat(hpr);
        ASSERT_EQ(std::memcmp(&q, &qRef, sizeof q), 0);
        const glm::dquat e = ecefFromBodyQuat(ned, q), eRef = ecefFromBodyQuat(p, hpr);
        ASSERT_EQ(std::memcmp(&e, &eRef, sizeof e), 0);
    }
}

}  // namespace
}  // namespace skylit::sim
