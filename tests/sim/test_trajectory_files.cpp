// Pins what each recording in tests/data/trajectories holds, from facts stated
// independently of this loader (tests/data/trajectories/NOTICE.md for the third-party
// copies, make_synthetic.py for the synthetic ones): object and fix counts, time spans,
// areas, and each quirk handled (BOM, mixed T forms, pre-1970 reference time, pitch past
// 90°, midnight rollover, joined logs, 0/0 V fixes, CR CR LF, LAD/LOD, duplicates, G1000
// local time, GPX baro <ele>, JSBSim geocentric latitude and the antimeridian).
//
// The G1000, GPX and JSBSim files are synthetic: the real ones (GPSBabel's and JSBSim's
// reference files) are GPL/LGPL and stay out of the repository. The same checks run on the
// real files too when the build finds them (SKYLIT_SHARED_DIR in tests/CMakeLists.txt, an
// optional extra-data folder); a clone without it runs the synthetic ones alone.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

#include "base/error.h"
#include "sim/geodesy.h"
#include "sim/trajectory.h"

using namespace skylit::sim;

namespace {

std::string mitFile(const std::string& rel) {
    return std::string(SKYLIT_TEST_DATA) + "/trajectories/" + rel;
}
std::string syntheticFile(const std::string& rel) {
    return std::string(SKYLIT_TEST_DATA) + "/trajectories/synthetic/" + rel;
}
#ifdef SKYLIT_HAVE_EXTRA_RECORDINGS
std::string extraFile(const std::string& rel) {
    return std::string(SKYLIT_SHARED_DIR) + "/data/trajectories/" + rel;
}
#endif

const TrajectoryObject* findObject(const Trajectory& t, const std::string& id) {
    for (const auto& o : t.objects)
        if (o.id == id) return &o;
    return nullptr;
}

bool anyWarningContains(const Trajectory& t, const std::string& text) {
    return std::any_of(t.warnings.begin(), t.warnings.end(),
                       [&](const TrajectoryWarning& w) { return w.message.find(text) != std::string::npos; });
}

long totalSamples(const Trajectory& t) {
    long n = 0;
    for (const auto& o : t.objects) n += static_cast<long>(o.samples.size());
    return n;
}

void expectIncreasing(const Trajectory& t) {
    for (const auto& o : t.objects)
        for (std::size_t i = 1; i < o.samples.size(); ++i) ASSERT_LT(o.samples[i - 1].t, o.samples[i].t) << o.id;
}

}  // namespace

TEST(TrajectoryFiles, AcmiF14TextBomOffsetsAndAllThreeTForms) {
    Trajectory t = loadTrajectory(mitFile("acmi/simple-acmi.txt.acmi"));
    EXPECT_EQ(t.format, TrajectoryFormat::AcmiText);
    EXPECT_FALSE(t.timeIsRelative);
    EXPECT_EQ(t.objects.size(), 14u);  // README: 14 objects
    expectIncreasing(t);
    Instant ref = Instant::parseIso8601("1990-05-01T06:00:00Z");
    Instant first = t.objects.front().samples.front().t, last = first;
    double latMin = 90, latMax = -90, lonMin = 180, lonMax = -180;
    for (const auto& o : t.objects) {
        for (const auto& s : o.samples) {
            first = std::min(first, s.t);
            last = std::max(last, s.t);
            latMin = std::min(latMin, s.latDeg);
            latMax = std::max(latMax, s.latDeg);
            lonMin = std::min(lonMin, s.lonDeg);
            lonMax = std::max(lonMax, s.lonDeg);
            EXPECT_EQ(s.altRef, AltitudeRef::Msl);
        }
    }
    EXPECT_GE(first.secondsSince(ref), 0.0);
    EXPECT_NEAR(last.secondsSince(ref), 221.0, 1.0);  // README: lasts 221 s
    // README: lat 42.2-45.1 N, lon 34.3-41.7 E (0.05° slack for the README's rounding).
    EXPECT_NEAR(latMin, 42.2, 0.05);
    EXPECT_NEAR(latMax, 45.1, 0.05);
    EXPECT_NEAR(lonMin, 34.3, 0.05);
    EXPECT_NEAR(lonMax, 41.7, 0.05);
    // README: roll of the aircraft ranges from -93° to +82°.
    double rollMin = 0, rollMax = 0;
    for (const auto& o : t.objects)
        for (const auto& s : o.samples)
            if (s.attitude == AttitudeSource::Recorded) {
                rollMin = std::min(rollMin, s.rollDeg);
                rollMax = std::max(rollMax, s.rollDeg);
            }
    EXPECT_NEAR(rollMin, -93.0, 1.0);
    EXPECT_NEAR(rollMax, 82.0, 1.0);
    // The escaped commas and the continued Briefing line must not read as objects.
    EXPECT_EQ(t.count(RepairKind::Malformed), 0);
    EXPECT_TRUE(anyWarningContains(t, "5:3318"));
    EXPECT_TRUE(anyWarningContains(t, "9:3808"));
    EXPECT_TRUE(anyWarningContains(t, "3:1,"));
    // Bullseyes use the 5-field flat-world form: position only, no recorded attitude.
    const TrajectoryObject* bull = findObject(t, "40000001");
    ASSERT_NE(bull, nullptr);
    EXPECT_FALSE(bull->hasRecordedAttitude());
    EXPECT_EQ(bull->type, "Navaid+Static+Bullseye");
    // Offsets applied: 33 + 8.6789343 E, 39 + 3.1865487 N.
    EXPECT_NEAR(bull->samples.front().lonDeg, 41.6789343, 1e-9);
    EXPECT_NEAR(bull->samples.front().latDeg, 42.1865487, 1e-9);
}

TEST(TrajectoryFiles, AcmiZipNormandyPre1970MixedFormsAndPitchPast90) {
    Trajectory t = loadTrajectory(mitFile("acmi/sample.zip.acmi"));
    EXPECT_EQ(t.format, TrajectoryFormat::AcmiZip);
    expectIncreasing(t);
    EXPECT_EQ(t.objects.size(), 760u);  // README: 760 objects
    EXPECT_EQ(t.dropped(), 0);
    Instant first = t.objects.front().samples.front().t, last = first;
    for (const auto& o : t.objects)
        for (const auto& s : o.samples) {
            first = std::min(first, s.t);
            last = std::max(last, s.t);
            EXPECT_GE(s.latDeg, 48.5);
            EXPECT_LE(s.latDeg, 49.6);
        }
    // README: ReferenceTime 1944-06-06T06:30:00Z (before 1970), lasts 49.7 min.
    EXPECT_EQ(first.toIso8601Utc(0).substr(0, 10), "1944-06-06");
    EXPECT_NEAR(last.secondsSince(first) / 60.0, 49.7, 0.1);
    // README: pitch goes past 90° (up to 104.4°) in 69 samples, first in the Su-27's
    // (object 401) vertical climb. Counted over the file's raw T lines, the 69 are spread
    // over objects 101, 401, 501, 601 and 701; none is clamped or dropped.
    long past90 = 0, past90Su27 = 0;
    double pitchMax = -180;
    for (const auto& o : t.objects)
        for (const auto& s : o.samples) {
            if (s.attitude != AttitudeSource::Recorded) continue;
            past90 += s.pitchDeg > 90.0;
            if (o.id == "401") past90Su27 += s.pitchDeg > 90.0;
            pitchMax = std::max(pitchMax, s.pitchDeg);
        }
    EXPECT_EQ(past90, 69);
    EXPECT_GT(past90Su27, 0);
    EXPECT_NEAR(pitchMax, 104.4, 1e-9);
    ASSERT_NE(findObject(t, "401"), nullptr);
    // Object 101 mixes 9- and 5-field T: the 5-field U must not be read as roll.
    const TrajectoryObject* o101 = findObject(t, "101");
    ASSERT_NE(o101, nullptr);
    for (const auto& s : o101->samples) ASSERT_LT(std::fabs(s.rollDeg), 180.0 + 1e-9) << s.line;
    // 750 `-id` removals: objects that come back start a new, unbridged lifespan.
    EXPECT_TRUE(anyWarningContains(t, "mix forms"));
}

TEST(TrajectoryFiles, IgcMidnightRolloverSouthernHemisphere) {
    Trajectory t = loadTrajectory(mitFile("igc/2016-11-08-xcs-aaa-02.igc"));
    EXPECT_EQ(t.format, TrajectoryFormat::Igc);
    ASSERT_EQ(t.objects.size(), 1u);
    const auto& s = t.objects[0].samples;
    EXPECT_EQ(s.size(), 6752u);  // README: 6,752 fixes, none dropped
    EXPECT_EQ(t.dropped(), 0);
    EXPECT_EQ(s.front().t.toIso8601Utc(0), "2016-11-08T22:43:17Z");
    EXPECT_EQ(s.back().t.toIso8601Utc(0), "2016-11-09T04:43:01Z");
    expectIncreasing(t);
    EXPECT_TRUE(anyWarningContains(t, "midnight rollover"));
    for (const auto& x : s) {
        EXPECT_LT(x.latDeg, -43.8);
        EXPECT_GT(x.lonDeg, 169.2);
    }
}

TEST(TrajectoryFiles, IgcPingFifteenJoinedLogs) {
    Trajectory t = loadTrajectory(mitFile("igc/PING.IGC"));
    // README: 15 A records, 953 fixes, 29 V fixes, gaps up to 9,965 s, dates that run
    // backwards at the end (separate flights, so nothing is dropped for it).
    EXPECT_EQ(t.objects.size(), 15u);
    EXPECT_EQ(totalSamples(t), 953);  // nothing dropped: a helicopter, not a jump
    EXPECT_EQ(t.count(RepairKind::StepBack), 0);
    EXPECT_EQ(t.count(RepairKind::Flagged), 29);
    long invalid = 0;
    for (const auto& o : t.objects)
        for (const auto& s : o.samples) invalid += !s.valid;
    EXPECT_EQ(invalid, 29);
    EXPECT_TRUE(anyWarningContains(t, "separate flights"));
    EXPECT_EQ(t.objects.back().samples.front().t.toIso8601Utc(0).substr(0, 10), "2014-07-02");
}

TEST(TrajectoryFiles, IgcNullIslandFixesDroppedAndNoStepBackLeft) {
    Trajectory t = loadTrajectory(mitFile("igc/0026.igc"));
    ASSERT_EQ(t.objects.size(), 1u);
    EXPECT_EQ(t.count(RepairKind::InvalidFix), 8);  // README: 8 fixes at 0°N 0°E, V
    EXPECT_EQ(t.objects[0].samples.size(), 876u - 8u);
    for (const auto& s : t.objects[0].samples) EXPECT_GT(s.latDeg, 45.0);
    expectIncreasing(t);
    EXPECT_EQ(t.objects[0].samples.front().altRef, AltitudeRef::Msl);  // HFALGALTGPS:GEO
    EXPECT_FALSE(anyWarningContains(t, "not declared"));
}

TEST(TrajectoryFiles, IgcCorruptFileReportsLinesAndKeepsOnlyPlausibleFixes) {
    Trajectory t = loadTrajectory(mitFile("igc/igc-PkwnUq.igc"));
    // README: 276 records are 45 or 46 characters instead of 44.
    EXPECT_GE(t.count(RepairKind::Malformed), 276);
    bool located = std::any_of(t.warnings.begin(), t.warnings.end(), [](const TrajectoryWarning& w) {
        return w.line > 0 && w.message.find("I record needs 44") != std::string::npos;
    });
    EXPECT_TRUE(located);
    EXPECT_TRUE(anyWarningContains(t, "jump of"));
    // Only the plausible first minute, in the Swiss Alps, is left to draw.
    for (const auto& o : t.objects)
        for (const auto& s : o.samples) {
            EXPECT_NEAR(s.latDeg, 46.05, 0.2);
            EXPECT_NEAR(s.lonDeg, 7.14, 0.2);
        }
}

TEST(TrajectoryFiles, IgcCrCrLfAndHeaderDateOverFileName) {
    Trajectory t = loadTrajectory(mitFile("igc/2017_08_31_00_14_21_88GGB291.IGC"));
    ASSERT_EQ(t.objects.size(), 1u);
    const auto& s = t.objects[0].samples;
    EXPECT_EQ(s.size() + static_cast<std::size_t>(t.dropped()), 5912u);
    EXPECT_EQ(s.front().t.toIso8601Utc(0).substr(0, 10), "2008-08-16");  // HFDTE160808
    EXPECT_EQ(s.front().t.toIso8601Utc(0).substr(11, 5), "10:11");
    EXPECT_EQ(s.back().t.toIso8601Utc(0).substr(11, 5), "16:49");
    EXPECT_EQ(t.count(RepairKind::Malformed), 0);  // CR CR LF read as one line end
    long pressure = 0;
    for (const auto& x : s) pressure += x.altRef == AltitudeRef::PressureIsa;
    EXPECT_EQ(pressure, 4);  // README: 4 fixes with GNSS altitude 0
}

TEST(TrajectoryFiles, IgcLadLodAndDuplicates) {
    Trajectory t = loadTrajectory(mitFile("igc/0049.igc"));
    ASSERT_EQ(t.objects.size(), 1u);
    EXPECT_EQ(t.count(RepairKind::Duplicate), 6);  // README: 6 duplicate timestamps
    EXPECT_EQ(t.objects[0].samples.size(), 1131u - 6u);
    // LAD/LOD add a fourth decimal of minutes: some latitude is not on the 0.001' grid.
    bool finer = false;
    for (const auto& s : t.objects[0].samples) {
        double thousandths = (s.latDeg - std::floor(s.latDeg)) * 60000.0;
        if (std::fabs(thousandths - std::round(thousandths)) > 0.05) finer = true;
        EXPECT_NEAR(s.latDeg, 47.55, 0.1);
        EXPECT_NEAR(s.lonDeg, 13.35, 0.2);
    }
    EXPECT_TRUE(finer);
}

namespace {

// What a G1000 log is known to hold; the checks below hold it to these.
struct G1000Facts {
    std::string file;
    std::size_t rows;
    std::string firstUtc, lastUtc;
    double utcOffsetS;  // UTCOfst: local = UTC + offset
    double pitchMin, pitchMax, rollMin, rollMax;
    long headingLine;                   // a row with this HDG (magnetic) ...
    double headingMagDeg, magVarDeg;    // ... and this MagVar (east)
    double firstAltBFt, firstAltMslFt;  // AltB and AltMSL of the first row
};

void checkG1000(const G1000Facts& f) {
    Trajectory t = loadTrajectory(f.file);
    EXPECT_EQ(t.format, TrajectoryFormat::CsvG1000);
    ASSERT_EQ(t.objects.size(), 1u);
    const auto& s = t.objects[0].samples;
    EXPECT_EQ(s.size(), f.rows);
    EXPECT_EQ(s.front().t.toIso8601Utc(0), f.firstUtc);  // local time minus UTCOfst
    EXPECT_EQ(s.back().t.toIso8601Utc(0), f.lastUtc);
    // Attitude is empty in the first 3 rows (AHRS aligning): derived there, counted.
    EXPECT_EQ(t.count(RepairKind::AttitudeFilled), 3);
    for (int i = 0; i < 3; ++i) EXPECT_EQ(s[static_cast<std::size_t>(i)].attitude, AttitudeSource::Derived);
    EXPECT_EQ(s[3].attitude, AttitudeSource::Recorded);
    double pMin = 90, pMax = -90, rMin = 180, rMax = -180;
    for (const auto& x : s)
        if (x.attitude == AttitudeSource::Recorded) {
            pMin = std::min(pMin, x.pitchDeg);
            pMax = std::max(pMax, x.pitchDeg);
            rMin = std::min(rMin, x.rollDeg);
            rMax = std::max(rMax, x.rollDeg);
            EXPECT_EQ(x.altRef, AltitudeRef::Ellipsoid);  // AltGPS, "ft wgs"
        }
    EXPECT_NEAR(pMin, f.pitchMin, 0.6);
    EXPECT_NEAR(pMax, f.pitchMax, 0.6);
    EXPECT_NEAR(rMin, f.rollMin, 1.0);
    EXPECT_NEAR(rMax, f.rollMax, 1.0);
    // HDG is magnetic; +MagVar gives true.
    auto row = std::find_if(s.begin(), s.end(), [&](const TrajectorySample& x) { return x.line == f.headingLine; });
    ASSERT_NE(row, s.end());
    EXPECT_NEAR(std::fmod(row->headingDeg, 360.0), std::fmod(f.headingMagDeg + f.magVarDeg, 360.0), 1e-9);
}

// GPSBabel's GPX of the same log: the same fixes, <ele> the baro-corrected AltB in metres,
// and the local time written with a Z (GPSBabel ignores UTCOfst).
void checkGpxOfG1000(const std::string& gpxFile, const G1000Facts& f) {
    Trajectory g = loadTrajectory(gpxFile);
    Trajectory c = loadTrajectory(f.file);
    EXPECT_EQ(g.format, TrajectoryFormat::Gpx);
    ASSERT_EQ(g.objects.size(), 1u);
    const auto& gs = g.objects[0].samples;
    const auto& cs = c.objects[0].samples;
    ASSERT_EQ(gs.size(), f.rows);
    ASSERT_EQ(gs.size(), cs.size());
    EXPECT_EQ(gs.front().altRef, AltitudeRef::Msl);  // tagged by the schema unless told
    EXPECT_FALSE(g.objects[0].hasRecordedAttitude());
    EXPECT_TRUE(g.objects[0].hasAttitude());  // derived
    // Same positions (GPSBabel prints 9 decimals; the CSV 7): within 1e-6°.
    for (std::size_t i = 0; i < gs.size(); ++i) {
        ASSERT_NEAR(gs[i].latDeg, cs[i].latDeg, 1e-6) << i;
        ASSERT_NEAR(gs[i].lonDeg, cs[i].lonDeg, 1e-6) << i;
        ASSERT_DOUBLE_EQ(gs[i].t.secondsSince(cs[i].t), f.utcOffsetS) << i;
    }
    // <ele> is AltB in metres, not AltMSL.
    EXPECT_NEAR(gs.front().heightM, f.firstAltBFt * 0.3048, 0.001);
    EXPECT_GT(std::fabs(gs.front().heightM - f.firstAltMslFt * 0.3048), 3.0);
    TrajectoryLoadOptions baro;
    baro.gpxElevationRef = AltitudeRef::BaroCorrected;
    EXPECT_EQ(loadTrajectory(gpxFile, baro).objects[0].samples[0].altRef, AltitudeRef::BaroCorrected);
}

// A JSBSim take-off near Ellington Field (29.59 N, 95.16 W) with only the geocentric
// 'Latitude (deg)': 21 rows every 10 s.
void checkJsbsimC172(const std::string& file) {
    Trajectory t = loadTrajectory(file);
    EXPECT_EQ(t.format, TrajectoryFormat::CsvJsbsim);
    EXPECT_TRUE(t.timeIsRelative);
    ASSERT_EQ(t.objects.size(), 1u);
    const auto& s = t.objects[0].samples;
    EXPECT_EQ(s.size(), 21u);
    EXPECT_DOUBLE_EQ(s.back().t.secondsSince(s.front().t), 200.0);
    // Geodetic exceeds geocentric latitude by about 0.19° sin(2φ) at φ = 29.6° (0.166°).
    EXPECT_NEAR(s.front().latDeg, 29.59 + 0.166, 0.02);
    EXPECT_NEAR(s.front().lonDeg, -95.16, 0.02);
    EXPECT_TRUE(t.objects[0].hasRecordedAttitude());
}

// A JSBSim ball in a circular orbit at 800,000 ft: 11 rows every 1000 s, the longitude
// crossing the antimeridian twice, and both latitude columns.
void checkJsbsimOrbit(const std::string& file) {
    Trajectory t = loadTrajectory(file);
    ASSERT_EQ(t.objects.size(), 1u);
    const auto& s = t.objects[0].samples;
    EXPECT_EQ(s.size(), 11u);
    EXPECT_EQ(t.count(RepairKind::Gap), 0);  // 1000 s steps are this file's rate, not gaps
    long crossings = 0;
    for (std::size_t i = 1; i < s.size(); ++i) crossings += (s[i - 1].lonDeg > 90 && s[i].lonDeg < -90);
    EXPECT_EQ(crossings, 2);
    // The conversion from geocentric latitude agreed with 'Latitude Geodetic (deg)'.
    EXPECT_FALSE(anyWarningContains(t, "differs from 'Latitude Geodetic'"));
    // 800,000 ft orbit: ellipsoid height near 243.8 km.
    EXPECT_NEAR(s.front().heightM, 800000 * 0.3048, 2000.0);
}

// make_synthetic.py: 16:50:22-16:57:46 local at UTCOfst -06:00, three seconds missing,
// HDG 359.2 magnetic while taxiing, AltB 13.9 ft above AltMSL.
// Kept from the formatter: the values grouped as G1000Facts groups them.
// clang-format off
const G1000Facts kSyntheticG1000{syntheticFile("g1000_synthetic.csv"),
                                 442,
                                 "2014-03-29T22:50:22Z",
                                 "2014-03-29T22:57:46Z",
                                 -6 * 3600.0,
                                 0.51, 10.07, -26.15, 2.15,
                                 101, 359.2, 11.7,
                                 4517.8, 4503.9};
// clang-format on

}  // namespace

TEST(TrajectoryFiles, G1000LocalTimeAttitudeAndEllipsoidAltitude) {
    checkG1000(kSyntheticG1000);
}

TEST(TrajectoryFiles, G1000MissingSecondsAreStepsNotGaps) {
    const Trajectory t = loadTrajectory(kSyntheticG1000.file);
    const auto& s = t.objects[0].samples;
    int twoSecondSteps = 0;
    for (std::size_t i = 1; i < s.size(); ++i) twoSecondSteps += s[i].t.secondsSince(s[i - 1].t) == 2.0;
    EXPECT_EQ(twoSecondSteps, 3);
    expectIncreasing(t);
}

TEST(TrajectoryFiles, GpxIsTheSameFlightWithBaroElevation) {
    checkGpxOfG1000(syntheticFile("g1000_synthetic_gpx.gpx"), kSyntheticG1000);
}

TEST(TrajectoryFiles, JsbsimC172GeocentricLatitudeConverted) {
    checkJsbsimC172(syntheticFile("jsbsim_c172_synthetic.csv"));
}

TEST(TrajectoryFiles, JsbsimOrbitCrossesTheAntimeridianAndAgreesWithGeodeticColumn) {
    checkJsbsimOrbit(syntheticFile("jsbsim_orbit_synthetic.csv"));
}

#ifdef SKYLIT_HAVE_EXTRA_RECORDINGS
// The real files these synthetic ones stand in for, from the optional extra-data folder.
// The G1000 log: Cessna T182T at Provo, Utah, 2014-03-29, UTCOfst +00:00; row 100 is
// taxiing north with HDG 359.2 and MagVar 11.7° E.
// Kept from the formatter: the values grouped as G1000Facts groups them.
// clang-format off
const G1000Facts kRealG1000{extraFile("g1000-csv/garmin_g1000.csv"),
                            442,
                            "2014-03-29T22:50:22Z",
                            "2014-03-29T22:57:57Z",
                            0.0,
                            0.4, 10.0, -26.0, 2.0,
                            100, 359.2, 11.7,
                            4517.8, 4503.9};
// clang-format on

TEST(TrajectoryFilesExtra, G1000LocalTimeAttitudeAndEllipsoidAltitude) {
    checkG1000(kRealG1000);
}

TEST(TrajectoryFilesExtra, GpxIsTheSameFlightWithBaroElevation) {
    checkGpxOfG1000(extraFile("gpx/garmin_g1000_gpsbabel.gpx"), kRealG1000);
}

TEST(TrajectoryFilesExtra, JsbsimC172GeocentricLatitudeConverted) {
    checkJsbsimC172(extraFile("jsbsim-csv/JSBout172B.csv"));
}

TEST(TrajectoryFilesExtra, JsbsimOrbitCrossesTheAntimeridianAndAgreesWithGeodeticColumn) {
    checkJsbsimOrbit(extraFile("jsbsim-csv/BallOut.csv"));
}
#endif
