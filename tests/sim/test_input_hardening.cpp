// Hostile input for the time arithmetic and the trajectory loaders: times that overflow or
// leave the range an instant may hold, implausible heights and speeds, counts past the
// documented limits, zip bombs, paths that are not regular files, and control bytes in
// messages. Each case once aborted, wrapped, hung or passed garbage on; now each is a
// located error or a counted drop. Also holds docs/limits.md to sim/input_limits.h.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>

#include "base/error.h"
#include "sim/input_file.h"
#include "sim/input_limits.h"
#include "sim/time.h"
#include "sim/trajectory.h"
#include "zip_util.h"

using namespace skylit::sim;
namespace limits = skylit::limits;

namespace {

std::string errorOf(const std::string& bytes, const std::string& name) {
    try {
        parseTrajectory(bytes, name);
    } catch (const skylit::InputError& e) {
        return e.what();
    }
    return "";
}

bool hasWarning(const Trajectory& t, const std::string& text) {
    return std::any_of(t.warnings.begin(), t.warnings.end(),
                       [&](const TrajectoryWarning& w) { return w.message.find(text) != std::string::npos; });
}

bool anySampleAfterYear(const Trajectory& t, int year) {
    for (const auto& o : t.objects)
        for (const auto& s : o.samples)
            if (s.t.utc().year > year) return true;
    return false;
}

// A JSBSim CSV with the given sim times (s) at a fixed position.
std::string jsbsimCsv(const std::vector<std::string>& times) {
    std::string s = "Time,Latitude Geodetic (deg),Longitude (deg),Altitude ASL (ft)\n";
    for (std::size_t i = 0; i < times.size(); ++i)
        s += times[i] + ",47.0," + std::to_string(8.0 + 1e-5 * static_cast<double>(i)) + ",3000\n";
    return s;
}

std::filesystem::path tempPath(const std::string& name) {
    return std::filesystem::temp_directory_path() / ("skylit-hardening-" + std::to_string(::getpid()) + "-" + name);
}

}  // namespace

// Instant::plusSeconds aborted (SKYLIT_CHECK) for offsets past 9e9 s; now arithmetic on an
// instant either lands in [1800, 2101) or reports it, and never overflows int64.
TEST(TimeArithmetic, OffsetsThatLeaveTheRangeAreReportedNotAborted) {
    const Instant t0 = Instant::fromUtc(2020, 1, 1, 0, 0, 0.0);
    EXPECT_FALSE(t0.tryPlusSeconds(1e10).has_value());
    EXPECT_FALSE(t0.tryPlusSeconds(-1e10).has_value());
    EXPECT_FALSE(t0.tryPlusSeconds(std::nan("")).has_value());
    EXPECT_FALSE(t0.tryPlusSeconds(HUGE_VAL).has_value());
    EXPECT_FALSE(t0.tryPlusSeconds(2.6e9).has_value());  // 2102: past 2101-01-01
    EXPECT_THROW(t0.plusSeconds(1e10), skylit::InputError);
    // Inside: exact to the nanosecond.
    ASSERT_TRUE(t0.tryPlusSeconds(86400.0).has_value());
    EXPECT_EQ(t0.tryPlusSeconds(86400.0)->nanosecondsSince(t0), 86'400'000'000'000LL);
    // The edges: 1800-01-01T00:00:00 TAI is the earliest instant, inclusive.
    const Instant earliest = Instant::fromTaiNanoseconds(Instant::kEarliestTaiNs);
    EXPECT_TRUE(earliest.tryPlusSeconds(0.0).has_value());
    EXPECT_FALSE(earliest.tryPlusSeconds(-1e-9).has_value());
    EXPECT_FALSE(earliest.tryPlusSeconds(-8.9e9).has_value());  // would wrap near INT64_MIN
}

// A JSBSim CSV time near 1e10 s reached the CHECK (SIGABRT); now the row is dropped with
// its line and counted.
TEST(TrajectoryHardening, JsbsimTimeNear1e10IsDroppedWithItsLine) {
    const Trajectory t = parseTrajectory(jsbsimCsv({"0", "1", "9.99e9", "2"}), "ball.csv");
    ASSERT_EQ(t.objects.size(), 1u);
    EXPECT_EQ(t.objects[0].samples.size(), 3u);
    EXPECT_EQ(t.count(RepairKind::InvalidFix), 1);
    bool located = false;
    for (const auto& w : t.warnings)
        located |= w.line == 4 && w.message.find("outside 1800..2100") != std::string::npos;
    EXPECT_TRUE(located);
}

// An IGC file with no date line and more than 10^5 midnight rollovers walked the relative
// clock past the CHECK; now the fixes past 2101 are dropped and counted, none is kept with
// a wrapped time.
TEST(TrajectoryHardening, IgcWithoutDateAndManyRolloversDropsTheFixesPastTheRange) {
    std::string igc = "AXXX\n";
    const int days = 110'000;
    igc.reserve(static_cast<std::size_t>(days) * 72);
    for (int d = 0; d < days; ++d) {
        igc += "B2359504600000N00700000EA0100001000\n";
        igc += "B0000104600000N00700000EA0100001000\n";
    }
    const Trajectory t = parseTrajectory(igc, "rollovers.igc");
    ASSERT_EQ(t.objects.size(), 1u);
    // 2000-01-01 + 110 000 days is in 2301: every fix after 2101-01-01 (36 890 days) is dropped.
    EXPECT_GT(t.count(RepairKind::InvalidFix), 2 * (days - 36'891));
    EXPECT_FALSE(anySampleAfterYear(t, 2100));
}

// ReferenceTime 1800 with a frame at -3e9 s overflowed int64 and landed in 2289; now the
// sample is dropped and counted.
TEST(TrajectoryHardening, AcmiTimeBeforeTheRangeIsDroppedNotWrapped) {
    const std::string text =
        "FileType=text/acmi/tacview\nFileVersion=2.2\n0,ReferenceTime=1800-01-01T00:00:00Z\n"
        "#-3000000000\n1,T=1|2|300,Name=A\n#10\n1,T=1|2|300\n#11\n1,T=1.0001|2|300\n";
    const Trajectory t = parseTrajectory(text, "old.acmi");
    ASSERT_EQ(t.objects.size(), 1u);
    EXPECT_EQ(t.objects[0].samples.size(), 2u);
    EXPECT_EQ(t.count(RepairKind::InvalidFix), 1);
    EXPECT_FALSE(anySampleAfterYear(t, 1800));
    // The real 1944 mission dates stay accepted.
    const Trajectory w = parseTrajectory(
        "FileType=text/acmi/tacview\nFileVersion=2.2\n0,ReferenceTime=1944-06-06T06:30:00Z\n"
        "#0\n1,T=1|2|300\n#1\n1,T=1.0001|2|300\n",
        "d-day.acmi");
    ASSERT_EQ(w.objects.size(), 1u);
    EXPECT_EQ(w.objects[0].samples.size(), 2u);
    EXPECT_EQ(w.objects[0].samples[0].t.utc().year, 1944);
}

// Heights of +-1e308 passed through, and the derived attitude became NaN; now a height
// outside [kMinPlausibleHeightM, kMaxPlausibleHeightM] is dropped and counted.
TEST(TrajectoryHardening, ImplausibleHeightsAreDroppedAndCounted) {
    const std::string acmi =
        "FileType=text/acmi/tacview\nFileVersion=2.2\n0,ReferenceTime=2020-01-01T00:00:00Z\n"
        "#0\n1,T=1|2|300\n#1\n1,T=1.0001|2|1e308\n#2\n1,T=1.0002|2|-1e308\n#3\n1,T=1.0003|2|310\n";
    const Trajectory a = parseTrajectory(acmi, "h.acmi");
    ASSERT_EQ(a.objects.size(), 1u);
    // ACMI carries state: the two lines give the height, the kept samples keep 300 and 310.
    for (const auto& s : a.objects[0].samples) {
        EXPECT_TRUE(s.heightM >= 0 && s.heightM <= 1000) << s.heightM;
        EXPECT_TRUE(std::isfinite(s.headingDeg) && std::isfinite(s.pitchDeg) && std::isfinite(s.rollDeg));
    }
    EXPECT_EQ(a.count(RepairKind::InvalidFix), 2);
    EXPECT_TRUE(hasWarning(a, "plausible range"));

    // GPX: ele + geoidheight overflow to +inf.
    const std::string gpx =
        "<gpx version=\"1.1\"><trk><trkseg>"
        // First, so that no speed check from an earlier fix can catch it.
        "<trkpt lat=\"10\" lon=\"20.0001\"><ele>1.7e308</ele><time>2020-01-01T00:00:00Z</time>"
        "<geoidheight>1.7e308</geoidheight></trkpt>"
        "<trkpt lat=\"10\" lon=\"20\"><ele>100</ele><time>2020-01-01T00:00:01Z</time></trkpt>"
        "<trkpt lat=\"10\" lon=\"20.0002\"><ele>101</ele><time>2020-01-01T00:00:02Z</time></trkpt>"
        "</trkseg></trk></gpx>";
    const Trajectory g = parseTrajectory(gpx, "h.gpx");
    ASSERT_EQ(g.objects.size(), 1u);
    EXPECT_EQ(g.objects[0].samples.size(), 2u);
    EXPECT_EQ(g.count(RepairKind::InvalidFix), 1);
    // The real case the range must keep: JSBSim's ball orbits at 244 km.
    const Trajectory orbit = parseTrajectory(
        "Time,Latitude Geodetic (deg),Longitude (deg),Altitude ASL (ft)\n"
        "0,0,0,800525\n1,0,0.06,800525\n2,0,0.12,800525\n",
        "orbit.csv");
    ASSERT_EQ(orbit.objects.size(), 1u);
    EXPECT_EQ(orbit.objects[0].samples.size(), 3u);  // 244 km up, 6.7 km/s: plausible
    EXPECT_EQ(orbit.dropped(), 0);
}

// A jump faster than kMaxPlausibleSpeedMps from the last kept sample is dropped in every
// format (IGC and GPX have their own, lower, option on top).
TEST(TrajectoryHardening, ImplausibleSpeedIsDroppedInEveryFormat) {
    const std::string acmi =
        "FileType=text/acmi/tacview\nFileVersion=2.2\n0,ReferenceTime=2020-01-01T00:00:00Z\n"
        "#0\n1,T=1|2|300\n#1\n1,T=2|2|300\n#2\n1,T=1.0001|2|300\n";  // 111 km in 1 s
    const Trajectory t = parseTrajectory(acmi, "fast.acmi");
    ASSERT_EQ(t.objects.size(), 1u);
    EXPECT_EQ(t.objects[0].samples.size(), 2u);
    EXPECT_EQ(t.count(RepairKind::InvalidFix), 1);
    EXPECT_TRUE(hasWarning(t, "plausible 12000 m/s"));
}

// 400 000 fixes of validity V made the backward scan for a valid fix quadratic (over 20 s);
// the scan is now O(1) a fix. Speed is not asserted here (ctest's timeout and the hostile
// corpus' 20 s limit catch a regression); the counts must be exact.
TEST(TrajectoryHardening, ManyInvalidFixesLoadWithExactCounts) {
    std::string igc = "AXXX\nHFDTE010120\nB1000004600000N00700000EA0100001000\n";
    const int n = 400'000;
    igc.reserve(static_cast<std::size_t>(n) * 36 + 64);
    char line[64];
    for (int k = 1; k <= n; ++k) {
        const int s = (36000 + k) % 86400;  // one a second for 4.6 days, through midnights
        std::snprintf(line, sizeof line, "B%02d%02d%02d4600000N00700000EV0100001000\n", s / 3600, s / 60 % 60, s % 60);
        igc += line;
    }
    const Trajectory t = parseTrajectory(igc, "v.igc");
    ASSERT_EQ(t.objects.size(), 1u);
    EXPECT_EQ(t.count(RepairKind::Flagged), n);
    EXPECT_EQ(t.objects[0].samples.size(), static_cast<std::size_t>(n) + 1);
    EXPECT_EQ(t.dropped(), 0);
}

// Objects past kMaxTrajectoryObjects: a located error naming the limit, before the loader
// holds them all.
TEST(TrajectoryHardening, ObjectsPastTheLimitFailNamingIt) {
    std::string text = "FileType=text/acmi/tacview\nFileVersion=2.2\n0,ReferenceTime=2020-01-01T00:00:00Z\n#0\n";
    char line[48];
    for (std::size_t k = 1; k <= limits::kMaxTrajectoryObjects + 1; ++k) {
        std::snprintf(line, sizeof line, "%zx,T=1|2|300\n", k);
        text += line;
    }
    const std::string e = errorOf(text, "many.acmi");
    EXPECT_NE(e.find("kMaxTrajectoryObjects = 100000"), std::string::npos) << e;
    // Line: the header's 4 lines, then object k on line 4 + k.
    EXPECT_NE(e.find("many.acmi:" + std::to_string(4 + limits::kMaxTrajectoryObjects + 1) + ":"), std::string::npos)
        << e;
}

// A zipped ACMI that inflates past the cap fails naming the limit and how to get round it;
// the default cap is the documented one.
TEST(TrajectoryHardening, ZipBombFailsNamingTheInflateLimit) {
    EXPECT_EQ(TrajectoryLoadOptions{}.maxInflatedBytes, limits::kMaxAcmiInflatedBytes);
    std::string text = "FileType=text/acmi/tacview\nFileVersion=2.2\n0,ReferenceTime=2020-01-01T00:00:00Z\n";
    text.append(std::size_t{3} << 20, '\n');  // 3 MiB of empty lines: deflates about 1000:1
    text += "#0\n1,T=1|2|300\n";
    const std::string zip = skylit::testing::zipOf("bomb.txt.acmi", text);
    EXPECT_LT(zip.size(), 20'000u);
    TrajectoryLoadOptions o;
    o.maxInflatedBytes = std::size_t{1} << 20;
    try {
        parseTrajectory(zip, "bomb.zip.acmi", o);
        FAIL() << "a 3 MiB entry loaded under a 1 MiB cap";
    } catch (const skylit::InputError& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("bomb.zip.acmi"), std::string::npos) << m;
        EXPECT_NE(m.find("kMaxAcmiInflatedBytes"), std::string::npos) << m;
        EXPECT_NE(m.find("unzip the archive"), std::string::npos) << m;
    }
    // A cap above the documented one is clamped to it.
    o.maxInflatedBytes = std::size_t{1} << 40;
    EXPECT_EQ(parseTrajectory(zip, "bomb.zip.acmi", o).objects.size(), 1u);
}

// /dev/zero was read until the first line (unbounded), a FIFO would block; both, and a
// directory, are refused before a byte is read.
TEST(TrajectoryHardening, PathsThatAreNotRegularFilesAreRefused) {
    auto message = [](const std::string& path) {
        try {
            loadTrajectory(path);
        } catch (const skylit::InputError& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    EXPECT_NE(message("/dev/zero").find("/dev/zero: is a character device, not a regular file"), std::string::npos)
        << message("/dev/zero");
    EXPECT_NE(message("/tmp").find("is a directory"), std::string::npos);
    const auto fifo = tempPath("fifo.acmi");
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    EXPECT_NE(message(fifo.string()).find("is a FIFO"), std::string::npos);  // returns: no open() blocks
    std::filesystem::remove(fifo);
}

// Raw bytes from a file reached the terminal in messages (an escape sequence could
// recolour or retitle it); every InputError now escapes control bytes (the rule itself:
// tests/base/test_error.cpp).
TEST(TrajectoryHardening, ControlBytesInMessagesAreEscaped) {
    const std::string e = errorOf(std::string("FileType=\x1b]0;owned\x07\x1b[2J\n", 22), "esc\x1b[31m.acmi");
    ASSERT_FALSE(e.empty());
    EXPECT_EQ(e.find('\x1b'), std::string::npos) << e;
    EXPECT_EQ(e.find('\x07'), std::string::npos) << e;
    EXPECT_NE(e.find("esc\\x1B[31m.acmi"), std::string::npos) << e;
}

// A file larger than its limit is refused from its size, before it is read.
TEST(TrajectoryHardening, FileOverItsLimitIsRefusedBeforeReading) {
    const auto p = tempPath("big.txt");
    {
        std::ofstream f(p, std::ios::binary);
        f << std::string(4096, 'x');
    }
    try {
        readInputFile(p, 1000, "kTestLimit", "a test file");
        FAIL();
    } catch (const skylit::InputError& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("is 4096 bytes, over the limit kTestLimit = 1000"), std::string::npos) << m;
    }
    EXPECT_EQ(readInputFile(p, 4096, "kTestLimit", "a test file").size(), 4096u);
    std::filesystem::remove(p);
}

// docs/limits.md's table and sim/input_limits.h name the same limits with the same values.
TEST(LimitsDoc, TableMatchesTheHeader) {
    std::ifstream f(std::string(SKYLIT_SOURCE_DIR) + "/docs/limits.md");
    ASSERT_TRUE(f) << "docs/limits.md";
    std::map<std::string, double> doc;
    const std::regex row(R"(^\| (k[A-Za-z]+) \| (-?[0-9.e+]+) \|)");
    std::string line;
    while (std::getline(f, line)) {
        std::smatch m;
        if (std::regex_search(line, m, row)) doc[m[1]] = std::stod(m[2]);
    }
    EXPECT_EQ(doc.size(), std::size(limits::kAllLimits));
    for (const auto& l : limits::kAllLimits) {
        auto it = doc.find(std::string(l.name));
        ASSERT_NE(it, doc.end()) << l.name << " is not in docs/limits.md";
        EXPECT_EQ(it->second, l.value) << l.name;
    }
}
