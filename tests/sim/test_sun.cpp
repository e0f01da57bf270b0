// Tests of sim/sun.h against ERFA's full IAU 2006/2000A topocentric sun
// (tests/data/sun/sun_vectors.csv, made by tests/data/sun/make_sun_data.py): every row, each
// tier held to its published max and rms error, the cached tracker against the isolated
// path, and the hard cases (the SPA worked example, poles, antimeridian, horizon
// and zenith, polar day and night, leap-second days, 2100-02-28 .. 03-01).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "sim/sun.h"

namespace skylit::sim {
namespace {

constexpr double kRadToArcsec = 206264.80624709636;
constexpr double kDeg = 3.14159265358979323846 / 180.0;

struct Row {
    std::string name, iso;
    Geodetic at;
    glm::dvec3 enu, ecef;
    double azDeg, elDeg;
};

const std::vector<Row>& vectors() {
    static const std::vector<Row> rows = [] {
        std::vector<Row> out;
        std::ifstream in(std::string(SKYLIT_TEST_DATA) + "/sun/sun_vectors.csv");
        std::string line;
        while (std::getline(in, line)) {
            if (line.empty() || line[0] == '#' || line.rfind("case,", 0) == 0) continue;
            std::vector<std::string> f;
            std::stringstream ss(line);
            std::string cell;
            while (std::getline(ss, cell, ',')) f.push_back(cell);
            if (f.size() != 13) continue;
            Row r;
            r.name = f[0];
            r.iso = f[1];
            r.at = {std::stod(f[2]), std::stod(f[3]), std::stod(f[4])};
            r.enu = {std::stod(f[5]), std::stod(f[6]), std::stod(f[7])};
            r.ecef = {std::stod(f[8]), std::stod(f[9]), std::stod(f[10])};
            r.azDeg = std::stod(f[11]);
            r.elDeg = std::stod(f[12]);
            out.push_back(r);
        }
        return out;
    }();
    return rows;
}

const Row& row(const std::string& name) {
    for (const Row& r : vectors())
        if (r.name == name) return r;
    ADD_FAILURE() << "no vector row " << name;
    static const Row none{};
    return none;
}

double arcsecBetween(const glm::dvec3& a, const glm::dvec3& b) {
    // atan2 of |a x b| and a.b: accurate for tiny angles, unlike acos.
    return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b)) * kRadToArcsec;
}

// The published accuracy (bench/RESULTS.md "## Sun", docs/sun.md, sim/sun.h), held with a
// stated margin so that a regression far below the 1" target still fails. The figures are
// deterministic (no -ffast-math, -ffp-contract=off), so the margins only absorb another
// compiler's or libm's last bits, not noise.
//   precise: published max 0.0075", rms 0.0018"; held to max 0.010" (+33%), rms 0.0025" (+39%)
//   almanac: published max 48.3",   rms 15.6";   held to max 50.0" (+3.5%), rms 17.0" (+9%)
constexpr double kPreciseMaxArcsec = 0.010;
constexpr double kPreciseRmsArcsec = 0.0025;
constexpr double kAlmanacMaxArcsec = 50.0;
constexpr double kAlmanacRmsArcsec = 17.0;

struct TierError {
    double maxArcsec = 0, rmsArcsec = 0;
    std::string worst;
};

TierError tierError(SunTier tier) {
    TierError e;
    double sumSq = 0;
    for (const Row& r : vectors()) {
        const SunDirection d = sunDirection(r.at, Instant::parseIso8601(r.iso), tier);
        const double a = arcsecBetween(d.enu, r.enu);
        sumSq += a * a;
        if (a > e.maxArcsec) e.maxArcsec = a, e.worst = r.name + " " + r.iso;
    }
    e.rmsArcsec = std::sqrt(sumSq / static_cast<double>(vectors().size()));
    return e;
}

TEST(Sun, PreciseTierHoldsItsPublishedErrorAgainstErfaOnEveryVector) {
    ASSERT_GT(vectors().size(), 3000u);
    for (const Row& r : vectors()) {
        const SunDirection d = sunDirection(r.at, Instant::parseIso8601(r.iso));
        EXPECT_LE(arcsecBetween(d.enu, r.enu), kPreciseMaxArcsec) << r.name << " " << r.iso << " (arcsec, ENU)";
        EXPECT_LE(arcsecBetween(d.ecef, r.ecef), kPreciseMaxArcsec) << r.name << " (arcsec, ECEF)";
        EXPECT_NEAR(glm::length(d.enu), 1.0, 1e-15);
    }
    const TierError e = tierError(SunTier::Precise);
    EXPECT_LE(e.maxArcsec, kPreciseMaxArcsec) << e.worst;
    EXPECT_LE(e.rmsArcsec, kPreciseRmsArcsec) << "rms over the vector rows, arcsec";
    std::printf("precise tier: max %.4f arcsec (%s), rms %.4f arcsec\n", e.maxArcsec, e.worst.c_str(), e.rmsArcsec);
}

TEST(Sun, AlmanacTierHoldsItsPublishedErrorAgainstErfaOnEveryVector) {
    const TierError e = tierError(SunTier::Almanac);
    EXPECT_LE(e.maxArcsec, kAlmanacMaxArcsec) << e.worst << " (arcsec)";
    EXPECT_LE(e.rmsArcsec, kAlmanacRmsArcsec) << "rms over the vector rows, arcsec";
    std::printf("almanac tier: max %.2f arcsec (%s), rms %.2f arcsec\n", e.maxArcsec, e.worst.c_str(), e.rmsArcsec);
}

TEST(Sun, TrackerMatchesTheIsolatedPathAcrossItsCacheWindow) {
    for (SunTier tier : {SunTier::Precise, SunTier::Almanac}) {
        SunTracker tracker(tier, 60.0);
        int i = 0;
        for (const Row& r : vectors()) {
            if (++i % 7 != 0) continue;
            const Instant t = Instant::parseIso8601(r.iso);
            // Prime the cache 59.9 s earlier with another observer, then move the observer.
            (void)tracker.direction({0, 0, 0}, t.plusSeconds(-59.9));
            const SunDirection fast = tracker.direction(r.at, t);
            const SunDirection slow = sunDirection(r.at, t, tier);
            EXPECT_LE(arcsecBetween(fast.enu, slow.enu), 1e-3) << r.name;
            if (tier == SunTier::Precise) {
                EXPECT_LE(arcsecBetween(fast.enu, r.enu), kPreciseMaxArcsec) << r.name;
            }
        }
    }
}

TEST(Sun, TrackerWorksInTheLastMinutesOfTheInstantRange) {
    // 2101-01-01 TAI is 2100-12-31T23:59:23 UTC: within 300 s of it the tracker's rate is a
    // one-sided difference. It must neither throw nor drift from the isolated path.
    SunTracker tracker(SunTier::Precise, 60.0);
    const Geodetic at{47.4, 8.5, 500};
    double worst = 0;
    for (double s = 0.0; s <= 22.0; s += 0.5) {
        const Instant t = Instant::fromUtc(2100, 12, 31, 23, 59, s);
        worst = std::max(worst, arcsecBetween(tracker.direction(at, t).enu, sunDirection(at, t).enu));
    }
    EXPECT_LE(worst, 1e-3);  // arcsec, as within the range
}

TEST(Sun, TrackerFollowsAMovingObserverFrameByFrame) {
    // 120 Hz for 10 minutes, flying east at 250 m/s from Zurich: the cache refreshes ten times.
    SunTracker tracker(SunTier::Precise, 60.0);
    const Instant t0 = Instant::parseIso8601("2021-07-01T15:00:00Z");
    double worst = 0;
    for (int k = 0; k < 120 * 600; k += 37) {
        const Instant t = t0.plusNanoseconds(static_cast<std::int64_t>(k) * 8'333'333);
        const Geodetic at{47.4, 8.5 + 250.0 * k / 120.0 / 75000.0, 11000};
        worst = std::max(worst, arcsecBetween(tracker.direction(at, t).enu, sunDirection(at, t).enu));
    }
    EXPECT_LE(worst, 1e-3);
}

TEST(Sun, TrackerResultsDependOnTheInstantAloneNotOnTheCallHistory) {
    // A run split into frame ranges asks its first instants in a different order than the
    // whole run; the bits must agree (the frames of `skylit run --frames A:B` are tested
    // identical to those of a full run).
    const Instant t0 = Instant::parseIso8601("2021-07-01T15:00:59.5Z");
    const Geodetic at{47.4, 8.5, 500};
    SunTracker whole(SunTier::Precise, 60.0), part(SunTier::Precise, 60.0);
    for (int k = 0; k < 240; ++k) (void)whole.direction(at, t0.plusSeconds(-10.0 + k * 0.05));
    for (const double dt : {0.0, 0.4, 0.6, 30.0, 61.0}) {
        const Instant t = t0.plusSeconds(dt);
        const SunDirection a = whole.direction(at, t), b = part.direction(at, t);
        EXPECT_EQ(a.enu.x, b.enu.x) << dt;
        EXPECT_EQ(a.enu.y, b.enu.y) << dt;
        EXPECT_EQ(a.enu.z, b.enu.z) << dt;
    }
}

TEST(Sun, SpaWorkedExample) {
    // Reda & Andreas (2008), NREL/TP-560-34302, Table A4.1: 2003-10-17 12:30:30 local time at
    // UTC-7, 820 hPa, 11 C: topocentric zenith 50.11162 deg (refracted), azimuth 194.34024.
    // SPA's own error is ~0.0003 deg and it used dUT1 = 0, dT = 67 s (we use TT - UT1 = 64.184 s).
    const Instant t = Instant::parseIso8601("2003-10-17T12:30:30-07:00");
    const SunDirection d = sunDirection({39.742476, -105.1786, 1830.14}, t, SunTier::Precise, {820.0, 11.0});
    EXPECT_NEAR(90.0 - d.apparentElevationDeg, 50.11162, 0.0003);
    EXPECT_NEAR(d.azimuthDeg, 194.34024, 0.0003);
    // And against ERFA, unrefracted.
    EXPECT_LE(arcsecBetween(d.enu, row("spa_example").enu), kPreciseMaxArcsec);
}

TEST(Sun, PolesUseTheGivenMeridianForNorth) {
    const Instant t = Instant::parseIso8601("2020-06-21T12:00:00Z");
    const SunDirection a = sunDirection({90, 0, 0}, t), b = sunDirection({90, 123, 0}, t);
    // The same sky, seen with north turned 123 degrees east: elevation equal, azimuth shifted.
    EXPECT_NEAR(a.elevationDeg, b.elevationDeg, 1e-12);
    EXPECT_NEAR(std::remainder(b.azimuthDeg - a.azimuthDeg - 123.0, 360.0), 0.0, 1e-9);
    EXPECT_LE(arcsecBetween(a.enu, row("north_pole").enu), kPreciseMaxArcsec);
    EXPECT_LE(arcsecBetween(b.enu, row("north_pole_lon").enu), kPreciseMaxArcsec);
    EXPECT_LE(arcsecBetween(sunDirection({-90, -45, 2835}, Instant::parseIso8601("2020-12-21T00:00:00Z")).enu,
                            row("south_pole_lon").enu),
              kPreciseMaxArcsec);
}

TEST(Sun, AntimeridianIsContinuous) {
    const Instant t = Instant::parseIso8601("2015-03-20T12:00:00Z");
    const SunDirection p = sunDirection({-17.5, 180.0, 10}, t), m = sunDirection({-17.5, -180.0, 10}, t);
    EXPECT_LE(arcsecBetween(p.enu, m.enu), 1e-9);
    // 0.0002 degree of longitude (21 m) moves the sun's hour angle by 0.72 arcseconds.
    const double step = arcsecBetween(sunDirection({-17.5, 179.9999, 10}, t).ecef,
                                      sunDirection({-17.5, -179.9999, 10}, t).ecef);
    EXPECT_LE(step, 0.01);
    for (const char* n : {"antimeridian_p180", "antimeridian_m180", "antimeridian_p179", "antimeridian_m179"}) {
        const Row& r = row(n);
        EXPECT_LE(arcsecBetween(sunDirection(r.at, Instant::parseIso8601(r.iso)).enu, r.enu), kPreciseMaxArcsec) << n;
    }
}

TEST(Sun, NearZenithAndHorizon) {
    for (int k = 0; k < 4; ++k) {
        const Row& z = row("near_zenith_" + std::to_string(k));
        const SunDirection d = sunDirection(z.at, Instant::parseIso8601(z.iso));
        EXPECT_GT(d.elevationDeg, 89.9);
        EXPECT_LE(arcsecBetween(d.enu, z.enu), kPreciseMaxArcsec);
        EXPECT_NEAR(d.apparentElevationDeg, d.elevationDeg, 1e-4);  // refraction ~0 at the zenith
        for (const char* off : {"-1.0", "-0.5", "+0.0", "+0.5", "+1.0"}) {
            const Row& h = row("near_horizon_" + std::to_string(k) + "_" + off);
            const SunDirection dh = sunDirection(h.at, Instant::parseIso8601(h.iso));
            EXPECT_LE(arcsecBetween(dh.enu, h.enu), kPreciseMaxArcsec) << h.name;
            EXPECT_NEAR(dh.elevationDeg, h.elDeg, 1.0 / 3600.0) << h.name;
            if (dh.elevationDeg >= -1.0) {
                EXPECT_GT(dh.apparentElevationDeg - dh.elevationDeg, 0.35) << h.name;  // ~0.5 deg at the horizon
            } else {
                EXPECT_EQ(dh.apparentElevationDeg, dh.elevationDeg) << h.name;
            }
        }
    }
}

TEST(Sun, RefractionAgreesWithBennettsInverseFormula) {
    // Bennett (1982) gives refraction from the apparent elevation: R = cot(ha + 7.31/(ha + 4.4))
    // arcminutes. Applying it to our apparent elevation must give back our refraction.
    for (double h = -1.0; h <= 90.0; h += 0.25) {
        const double r = refractionDeg(h);
        const double ha = h + r;
        const double bennettDeg = 1.0 / std::tan((ha + 7.31 / (ha + 4.4)) * kDeg) / 60.0;
        const double tolArcsec = h >= 15.0 ? 4.0 : (h >= 0.0 ? 10.0 : 40.0);
        EXPECT_NEAR(r * 3600.0, bennettDeg * 3600.0, tolArcsec) << h;
    }
    EXPECT_EQ(refractionDeg(-1.5), 0.0);
    EXPECT_NEAR(refractionDeg(10.0, {505.0, 10.0}), refractionDeg(10.0) / 2.0, 1e-15);
}

TEST(Sun, PolarDayAndNight) {
    // Tromso (69.65 N) and the South Pole station: the sun stays up, or down, all day.
    const Instant june = Instant::parseIso8601("2022-06-21T00:00:00Z");
    const Instant december = Instant::parseIso8601("2022-12-21T00:00:00Z");
    for (int hour = 0; hour < 24; ++hour) {
        EXPECT_GT(sunDirection({69.65, 18.96, 0}, june.plusSeconds(3600.0 * hour)).elevationDeg, 0.0);
        EXPECT_LT(sunDirection({69.65, 18.96, 0}, december.plusSeconds(3600.0 * hour)).elevationDeg, 0.0);
        EXPECT_LT(sunDirection({-90, 0, 2835}, june.plusSeconds(3600.0 * hour)).elevationDeg, 0.0);
        EXPECT_GT(sunDirection({-90, 0, 2835}, december.plusSeconds(3600.0 * hour)).elevationDeg, 0.0);
    }
    EXPECT_LE(arcsecBetween(sunDirection({90, 0, 0}, Instant::parseIso8601("2020-12-21T12:00:00Z")).enu,
                            row("north_pole_night").enu),
              kPreciseMaxArcsec);
}

TEST(Sun, LeapSecondDaysAndTheEndOf2100) {
    for (const Row& r : vectors()) {
        if (r.name.rfind("leap_", 0) != 0 && r.name.rfind("y2100", 0) != 0 && r.name != "y1950_start") continue;
        const SunDirection d = sunDirection(r.at, Instant::parseIso8601(r.iso));
        EXPECT_LE(arcsecBetween(d.enu, r.enu), kPreciseMaxArcsec) << r.name;
    }
    // Across 2100-02-28 .. 03-01 the sun moves on by one day, not two.
    const Geodetic at{10, 20, 0};
    const SunDirection a = sunDirection(at, Instant::parseIso8601("2100-02-28T12:00:00Z"));
    const SunDirection b = sunDirection(at, Instant::parseIso8601("2100-03-01T12:00:00Z"));
    EXPECT_LT(arcsecBetween(a.enu, b.enu), 3600.0);  // about 0.4 deg in declination, ~1 min of time
}

TEST(Sun, HeightsFromBelowSeaLevelTo100Km) {
    for (const char* n : {"high_100km", "low_m500"}) {
        const Row& r = row(n);
        EXPECT_LE(arcsecBetween(sunDirection(r.at, Instant::parseIso8601(r.iso)).enu, r.enu), kPreciseMaxArcsec) << n;
    }
}

TEST(Sun, OutsideTheTableOrTheLatitudeRangeIsNaN) {
    EXPECT_TRUE(
        std::isnan(sunDirection({0, 0, 0}, Instant::fromTaiNanoseconds(-1'600'000'000'000'000'000)).azimuthDeg));
    EXPECT_TRUE(std::isnan(sunDirection({91, 0, 0}, Instant::parseIso8601("2020-01-01T00:00:00Z")).elevationDeg));
}

}  // namespace
}  // namespace skylit::sim
