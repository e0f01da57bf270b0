// Bad and awkward input for the trajectory loaders: each failure names file:line and what
// was expected, each skipped record is counted with its line, and nothing crashes. Also
// the synthetic OpenSky fixture (labelled synthetic: no OpenSky data may be shipped) and a
// round trip through skylit's own CSV.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "base/error.h"
#include "sim/trajectory.h"

using namespace skylit::sim;

namespace {

// Runs the loader and returns the InputError's text, or "" when it did not throw.
std::string errorOf(const std::string& bytes, const std::string& name = "x.dat") {
    try {
        parseTrajectory(bytes, name);
    } catch (const skylit::InputError& e) {
        return e.what();
    }
    return "";
}

bool hasWarning(const Trajectory& t, long line, const std::string& text) {
    return std::any_of(t.warnings.begin(), t.warnings.end(), [&](const TrajectoryWarning& w) {
        return w.line == line && w.message.find(text) != std::string::npos;
    });
}

const std::string kAcmiHead = "FileType=text/acmi/tacview\nFileVersion=2.2\n0,ReferenceTime=2020-01-01T00:00:00Z\n";

}  // namespace

TEST(TrajectoryInput, EmptyAndUnknownFilesNameWhatWasSeen) {
    EXPECT_NE(errorOf("").find("empty"), std::string::npos);
    std::string e = errorOf("hello world\n1,2,3\n", "x.dat");
    EXPECT_NE(e.find("x.dat:1"), std::string::npos) << e;
    EXPECT_NE(e.find("'hello world'"), std::string::npos) << e;
    EXPECT_NE(e.find("supported"), std::string::npos) << e;
    EXPECT_NE(errorOf("7z\xBC\xAF\x27\x1C rest").find("7z"), std::string::npos);
    EXPECT_THROW(loadTrajectory("/nonexistent/dir/flight.igc"), skylit::InputError);
}

TEST(TrajectoryInput, AcmiHeaderErrors) {
    std::string e = errorOf("FileType=text/acmi/tacview\nFileVersion=1.1\n", "a.acmi");
    EXPECT_NE(e.find("a.acmi:2:"), std::string::npos) << e;
    EXPECT_NE(e.find("2.x only"), std::string::npos) << e;
    TrajectoryLoadOptions forced;
    forced.format = TrajectoryFormat::AcmiText;
    try {
        parseTrajectory("FileType=text/other\n", "b.acmi", forced);
        FAIL();
    } catch (const skylit::InputError& err) {
        EXPECT_EQ(err.line(), 1);
        EXPECT_NE(std::string(err.what()).find("expected 'FileType=text/acmi/tacview'"), std::string::npos);
    }
}

TEST(TrajectoryInput, AcmiBadRecordsAreSkippedWithTheirLines) {
    std::string text = kAcmiHead +
                       "#0\n"
                       "1,T=1|2|100,Type=Air\n"  // line 5
                       "#1.2.3\n"                // line 6: bad frame
                       "1,T=1.1|2|100\n"         // line 7: under the bad frame
                       "#2\n"
                       "1,T=1|2|3|4\n"            // line 9: 4 fields
                       "zz9,T=1|2|3\n"            // line 10: bad id
                       "1,T=1.2|abc|100\n"        // line 11: bad number
                       "1,T=1.003|2.001|100\r\n"  // line 12: CRLF is fine
                       "// a comment\n"
                       "-77\n";  // removal of an unknown id
    Trajectory t = parseTrajectory(text, "c.acmi");
    ASSERT_EQ(t.objects.size(), 1u);
    EXPECT_EQ(t.objects[0].samples.size(), 2u);
    EXPECT_EQ(t.count(RepairKind::Malformed), 5);
    EXPECT_TRUE(hasWarning(t, 6, "not a number"));
    EXPECT_TRUE(hasWarning(t, 9, "T has 4 fields; expected 3, 5, 6 or 9"));
    EXPECT_TRUE(hasWarning(t, 10, "not hexadecimal"));
    EXPECT_TRUE(hasWarning(t, 11, "T field 2 (latitude) 'abc' is not a number"));
    EXPECT_TRUE(hasWarning(t, 14, "unknown object"));
}

TEST(TrajectoryInput, AcmiRemovedObjectThatReturnsIsNotBridged) {
    std::string text = kAcmiHead +
                       "#0\n5,T=1|2|100\n#1\n5,T=1.01|2|100\n#2\n-5\n#50\n5,T=3|4|100\n#51\n5,T=3.01|4|100\n";
    Trajectory t = parseTrajectory(text, "d.acmi");
    ASSERT_EQ(t.objects.size(), 1u);
    const auto& s = t.objects[0].samples;
    ASSERT_EQ(s.size(), 4u);
    EXPECT_TRUE(s[2].segmentBreakBefore);
    EXPECT_EQ(t.count(RepairKind::Gap), 1);
}

TEST(TrajectoryInput, AcmiWithoutReferenceTimeIsRelative) {
    Trajectory t = parseTrajectory("FileType=text/acmi/tacview\nFileVersion=2.1\n#0\n1,T=1|2|3\n#1\n1,T=1|2|4\n",
                                   "e.acmi");
    EXPECT_TRUE(t.timeIsRelative);
    EXPECT_TRUE(hasWarning(t, 0, "no ReferenceTime"));
    EXPECT_TRUE(hasWarning(t, 0, "offsets may be missing"));
}

// Color= is kept per object (trimmed; an update replaces it), and a hostile value is kept
// as read, not interpreted: the scene's tint table (scene/model_map.h) ignores what it
// does not know.
TEST(TrajectoryInput, AcmiColourIsKeptAsWritten) {
    const std::string text =
        "FileType=text/acmi/tacview\nFileVersion=2.1\n#0\n"
        "1,T=1|2|3,Type=Air+FixedWing,Name=F-15C,Color= Red \n"
        "2,T=1|2|3,Color=Bl\\,ue\x01\n"
        "3,T=1|2|3\n#1\n1,T=1|2|4,Color=Blue\n";
    Trajectory t = parseTrajectory(text, "c.acmi");
    ASSERT_EQ(t.objects.size(), 3u);
    EXPECT_EQ(t.objects[0].colour, "Blue");  // the later value
    EXPECT_EQ(t.objects[0].type, "Air+FixedWing");
    EXPECT_EQ(t.objects[1].colour, "Bl,ue\x01");  // the escaped comma unescaped, the byte kept
    EXPECT_EQ(t.objects[2].colour, "");
}

TEST(TrajectoryInput, ZipThatIsNotAZipFails) {
    static const char kNotAZip[] = "PK\x03\x04garbage that is not an archive";
    std::string e = errorOf(std::string(kNotAZip, sizeof kNotAZip - 1), "z.zip.acmi");
    EXPECT_NE(e.find("z.zip.acmi"), std::string::npos) << e;
    EXPECT_NE(e.find("ZIP"), std::string::npos) << e;
}

TEST(TrajectoryInput, IgcErrorsAndRollover) {
    EXPECT_NE(errorOf("AXXX\nHFDTE010120\n", "f.igc").find("no B (fix) records"), std::string::npos);
    std::string igc =
        "AXXX\nHFDTE311216\n"
        "B2359504600000N00700000EA0100001000\n"   // 23:59:50
        "B2359X04600000N00700000EA0100001000\n"   // line 4: bad time
        "B0000104600100N00700000EA0100001000\n"   // 00:00:10 next day: rollover
        "B1200004600100N00700000EA0100001000\n"   // 12:00: no rollover, later
        "B0600004600100N00700000EA0100001000\n"   // line 7: back 6 h, not near midnight
        "B1200014600100N0070000XEA0100001000\n";  // line 8: bad hemisphere
    Trajectory t = parseTrajectory(igc, "g.igc");
    ASSERT_EQ(t.objects.size(), 1u);
    const auto& s = t.objects[0].samples;
    ASSERT_EQ(s.size(), 3u);
    // 2016-12-31 ends in a leap second: 00:00:10 on 2017-01-01 is 21 SI seconds later.
    EXPECT_EQ(s[1].t.toIso8601Utc(0), "2017-01-01T00:00:10Z");
    EXPECT_TRUE(hasWarning(t, 4, "bad time"));
    EXPECT_EQ(t.count(RepairKind::StepBack), 1);
    EXPECT_TRUE(hasWarning(t, 7, "time goes back"));
    EXPECT_TRUE(hasWarning(t, 8, "bad longitude"));
}

TEST(TrajectoryInput, GpxErrorsNameLineAndColumn) {
    std::string e = errorOf("<?xml version=\"1.0\"?>\n<gpx version=\"1.1\">\n<trk><trkseg>\n</trk>\n", "h.gpx");
    EXPECT_NE(e.find("h.gpx:4:"), std::string::npos) << e;
    EXPECT_NE(e.find("XML error"), std::string::npos) << e;
    TrajectoryLoadOptions gpx;
    gpx.format = TrajectoryFormat::Gpx;
    try {
        parseTrajectory("<kml></kml>", "k.gpx", gpx);
        FAIL();
    } catch (const skylit::InputError& err) {
        EXPECT_NE(std::string(err.what()).find("root element is <kml>, not <gpx>"), std::string::npos);
    }
    std::string untimed =
        "<gpx version=\"1.1\"><trk><trkseg><trkpt lat=\"1\" lon=\"2\"><ele>3</ele></trkpt></trkseg></trk></gpx>";
    EXPECT_NE(errorOf(untimed, "u.gpx").find("1 of 1 track points have no <time>"), std::string::npos);
    std::string routes = "<gpx version=\"1.1\"><rte><rtept lat=\"1\" lon=\"2\"/></rte></gpx>";
    EXPECT_NE(errorOf(routes, "r.gpx").find("routes/waypoints only"), std::string::npos);
}

TEST(TrajectoryInput, GpxSegmentsAreNotJoinedAndGeoidHeightIsApplied) {
    std::string gpx =
        "<gpx version=\"1.1\" xmlns=\"http://www.topografix.com/GPX/1/1\"><trk><name>t</name>"
        "<trkseg><trkpt lat=\"10\" lon=\"20\"><ele>100</ele><time>2020-01-01T00:00:00Z</time><geoidheight>-30</geoidheight></trkpt>"
        "<trkpt lat=\"10.0001\" lon=\"20\"><ele>100</ele><time>2020-01-01T00:00:01Z</time></trkpt></trkseg>"
        "<trkseg><trkpt lat=\"10.0002\" lon=\"20\"><ele>100</ele><time>2020-01-01T00:00:02Z</time></trkpt></trkseg>"
        "</trk></gpx>";
    Trajectory t = parseTrajectory(gpx, "s.gpx");
    ASSERT_EQ(t.objects.size(), 1u);
    const auto& s = t.objects[0].samples;
    ASSERT_EQ(s.size(), 3u);
    EXPECT_EQ(s[0].altRef, AltitudeRef::Ellipsoid);
    EXPECT_DOUBLE_EQ(s[0].heightM, 70.0);
    EXPECT_EQ(s[1].altRef, AltitudeRef::Msl);
    EXPECT_TRUE(s[2].segmentBreakBefore);
}

TEST(TrajectoryInput, CsvMissingColumnAndBadCells) {
    std::string e = errorOf("t_utc,lat_deg,lon_deg\n2020-01-01T00:00:00Z,1,2\n", "p.csv");
    EXPECT_NE(e.find("no height column (looked for: h_m)"), std::string::npos) << e;
    std::string csv =
        "t_utc,lat_deg,lon_deg,h_m\n"
        "2020-01-01T00:00:00Z,1,2,3\n"
        "2020-01-01T00:00:01Z,1.2.3,2,3\n"  // line 3
        "2020-01-01T00:00:02Z,1,2\n"        // line 4
        "yesterday,1,2,3\n"                 // line 5
        "2020-01-01T00:00:03Z,,2,3\n"       // line 6: empty required cell
        "2020-01-01T00:00:04Z,1,2,3\n";
    Trajectory t = parseTrajectory(csv, "p.csv");
    EXPECT_EQ(t.objects[0].samples.size(), 2u);
    EXPECT_TRUE(hasWarning(t, 3, "'lat_deg' value '1.2.3' is not a number"));
    EXPECT_TRUE(hasWarning(t, 4, "3 cells, header has 4"));
    EXPECT_TRUE(hasWarning(t, 5, "not ISO 8601"));
    EXPECT_TRUE(hasWarning(t, 6, "without a full position"));
    EXPECT_EQ(t.dropped(), 4);
}

TEST(TrajectoryInput, OpenSkySyntheticFixture) {
    Trajectory t = loadTrajectory(std::string(SKYLIT_TEST_DATA) +
                                  "/trajectories/synthetic/opensky_states_synthetic.csv");
    EXPECT_EQ(t.format, TrajectoryFormat::CsvOpenSky);
    ASSERT_EQ(t.objects.size(), 2u);  // split by icao24, case-folded
    const TrajectoryObject& a = t.objects[0];
    EXPECT_EQ(a.id, "abc123");
    EXPECT_EQ(a.name, "TEST1");  // callsign padding trimmed
    ASSERT_EQ(a.samples.size(), 3u);
    EXPECT_EQ(a.samples[0].latDeg, 0.0);  // 0.0 is a real latitude, kept
    EXPECT_EQ(a.samples[0].altRef, AltitudeRef::Ellipsoid);
    EXPECT_DOUBLE_EQ(a.samples[0].heightM, 10050.0);
    EXPECT_EQ(a.samples[0].t.toIso8601Utc(0), "2023-11-14T22:13:20Z");
    // Derived heading from the track: due east.
    EXPECT_NEAR(a.samples[1].headingDeg, 90.0, 0.01);
    const TrajectoryObject& b = t.objects[1];
    ASSERT_EQ(b.samples.size(), 2u);                           // null position and a stale vector dropped
    EXPECT_EQ(b.samples[0].altRef, AltitudeRef::PressureIsa);  // no geoaltitude
    EXPECT_TRUE(b.samples[0].onGround);
    EXPECT_EQ(b.samples[0].pitchDeg, 0.0);
    EXPECT_EQ(t.count(RepairKind::InvalidFix), 2);
    EXPECT_TRUE(hasWarning(t, 8, "stale position"));
}

// Pins the fuzz_detect crash: a frame time of 1e300 s reached Instant::plusSeconds' CHECK.
TEST(TrajectoryInput, AcmiFrameTimeOutOfRangeIsCountedNotACrash) {
    const std::string text =
        "FileType=text/acmi/tacview\nFileVersion=2.2\n0,ReferenceTime=1990-05-01T06:00:00Z\n"
        "#0\n1,T=1|2|3,Name=A\n#1e300\n1,T=1.1|2|3\n#1\n1,T=1.002|2|3\n";
    const auto t = skylit::sim::parseTrajectory(text, "big.acmi");
    ASSERT_EQ(t.objects.size(), 1u);
    EXPECT_EQ(t.objects[0].samples.size(), 2u);
    EXPECT_GE(t.count(skylit::sim::RepairKind::Malformed), 2);  // the frame line and its record
}
