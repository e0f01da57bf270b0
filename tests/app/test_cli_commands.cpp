// The `skylit sun`, `skylit trajectory` and `skylit bench` command lines end to end, as
// docs/sun.md, docs/trajectories.md and bench/RESULTS.md describe them: what each prints
// on good input (exit 0), and that bad values and bad files give exit 2 with a message
// naming the option, or the file and line, and what was expected. Runs the built binary;
// inputs are written to a temporary folder by the tests themselves.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "shell.h"

namespace {

namespace fs = std::filesystem;
using Outcome = skylit::testing::ShellResult;

Outcome run(const std::string& args) {
    return skylit::testing::shell(std::string(SKYLIT_BIN) + " " + args);
}

// A fresh folder per test, removed at the end.
class CliCommands : public ::testing::Test {
protected:
    void SetUp() override {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        dir_ = fs::temp_directory_path() /
               (std::string("skylit-cli-") + info->name() + "-" + std::to_string(::getpid()));
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    std::string write(const std::string& name, const std::string& text) const {
        const fs::path p = dir_ / name;
        std::ofstream(p, std::ios::binary) << text;
        return p.string();
    }
    std::string path(const std::string& name) const { return (dir_ / name).string(); }
    fs::path dir_;
};

std::string readFile(const std::string& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> out;
    std::stringstream ss(text);
    std::string l;
    while (std::getline(ss, l)) out.push_back(l);
    return out;
}

// The number after `key` on its line of `skylit sun`'s output, NaN if absent.
double field(const std::string& output, const std::string& key) {
    for (const std::string& l : lines(output))
        if (l.rfind(key + " ", 0) == 0) return std::strtod(l.c_str() + key.size(), nullptr);
    return NAN;
}

bool has(const Outcome& o, const std::string& text) {
    return o.output.find(text) != std::string::npos;
}

// --- skylit sun ----------------------------------------------------------------------

TEST_F(CliCommands, SunOnePointPrintsTheSpaWorkedExample) {
    // Reda & Andreas (2008), Table A4.1: azimuth 194.34024 deg; refraction leaves it alone.
    const Outcome o = run("sun --lat 39.742476 --lon -105.1786 --height 1830.14 --utc 2003-10-17T12:30:30-07:00");
    ASSERT_EQ(o.exitCode, 0) << o.output;
    EXPECT_NEAR(field(o.output, "azimuth_deg"), 194.34024, 0.0003) << o.output;     // degrees
    EXPECT_NEAR(90.0 - field(o.output, "elevation_deg"), 50.11, 0.05) << o.output;  // degrees, unrefracted
    EXPECT_TRUE(has(o, "utc                     2003-10-17T19:30:30.000000000Z")) << o.output;
    EXPECT_TRUE(has(o, "tier                    precise")) << o.output;
    EXPECT_TRUE(has(o, "enu ")) << o.output;
    EXPECT_TRUE(has(o, "ecef ")) << o.output;
}

TEST_F(CliCommands, SunBadValuesAreExit2NamingTheOption) {
    // Each case: arguments, then what the message must contain.
    const char* cases[][2] = {
        {"sun --lat 91 --lon 0 --utc 2020-01-01T00:00:00Z", "-90..90"},
        {"sun --lat -90.5 --lon 0 --utc 2020-01-01T00:00:00Z", "--lat"},
        {"sun --lat north --lon 0 --utc 2020-01-01T00:00:00Z", "--lat"},
        {"sun --lat 10 --lon east --utc 2020-01-01T00:00:00Z", "--lon"},
        {"sun --lat 10 --lon 0 --utc yesterday", "yesterday"},
        {"sun --lat 10 --lon 0 --utc 2020-13-01T00:00:00Z", "2020-13-01"},
        {"sun --lat 10 --lon 0", "give --lat, --lon and --utc"},
        {"sun --lat 10 --lon 0 --utc 2020-01-01T00:00:00Z --tier best", "--tier"},
        {"sun --csv in.csv", "--out"},
    };
    for (const auto& c : cases) {
        const Outcome o = run(c[0]);
        EXPECT_EQ(o.exitCode, 2) << c[0] << "\n" << o.output;
        EXPECT_TRUE(has(o, c[1])) << c[0] << "\n" << o.output;
    }
}

TEST_F(CliCommands, SunCsvWritesOneRowPerInputRowMatchingTheOnePointCommand) {
    const std::string in = write("in.csv",
                                 "height_m,utc_iso,lat_deg,lon_deg\n"  // any column order
                                 "1830.14,2003-10-17T19:30:30Z,39.742476,-105.1786\n"
                                 "\n"  // blank lines are skipped
                                 "0,2020-06-21T12:00:00Z,90,0\r\n");
    const std::string out = path("out.csv");
    const Outcome o = run("sun --csv " + in + " --out " + out);
    ASSERT_EQ(o.exitCode, 0) << o.output;
    const std::vector<std::string> rows = lines(readFile(out));
    ASSERT_EQ(rows.size(), 3u) << readFile(out);
    EXPECT_EQ(rows[0],
              "utc_iso,lat_deg,lon_deg,height_m,az_deg,el_deg,el_apparent_deg,enu_x,enu_y,enu_z,"
              "ecef_x,ecef_y,ecef_z");
    EXPECT_EQ(rows[1].rfind("2003-10-17T19:30:30Z,39.742476,-105.1786,1830.14,", 0), 0u) << rows[1];
    EXPECT_EQ(rows[2].rfind("2020-06-21T12:00:00Z,90,0,0,", 0), 0u) << rows[2];
    // The CSV's azimuth is the one-point command's, to all 17 digits.
    const Outcome one = run("sun --lat 39.742476 --lon -105.1786 --height 1830.14 --utc 2003-10-17T19:30:30Z");
    ASSERT_EQ(one.exitCode, 0) << one.output;
    std::vector<std::string> cells;
    std::stringstream ss(rows[1]);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    ASSERT_EQ(cells.size(), 13u);
    EXPECT_EQ(std::strtod(cells[4].c_str(), nullptr), field(one.output, "azimuth_deg"));
}

TEST_F(CliCommands, SunCsvBadLineIsExit2NamingFileLineAndColumnAndWritesNothing) {
    const std::string in = write("bad.csv",
                                 "utc_iso,lat_deg,lon_deg,height_m\n"
                                 "2020-01-01T00:00:00Z,10,20,0\n"
                                 "2020-01-01T00:00:00Z,ten,20,0\n");
    const std::string out = path("never.csv");
    const Outcome o = run("sun --csv " + in + " --out " + out);
    EXPECT_EQ(o.exitCode, 2) << o.output;
    EXPECT_TRUE(has(o, in + ":3")) << o.output;
    EXPECT_TRUE(has(o, "lat_deg")) << o.output;
    EXPECT_TRUE(has(o, "'ten'")) << o.output;
    EXPECT_FALSE(fs::exists(out)) << "a bad row must leave no partial output";

    const Outcome lat = run("sun --csv " +
                            write("lat.csv", "utc_iso,lat_deg,lon_deg,height_m\n2020-01-01T00:00:00Z,95,0,0\n") +
                            " --out " + out);
    EXPECT_EQ(lat.exitCode, 2) << lat.output;
    EXPECT_TRUE(has(lat, "lat.csv:2")) << lat.output;
    EXPECT_TRUE(has(lat, "-90..90")) << lat.output;

    const Outcome header = run("sun --csv " + write("hdr.csv", "utc_iso,lat_deg,height_m\n") + " --out " + out);
    EXPECT_EQ(header.exitCode, 2) << header.output;
    EXPECT_TRUE(has(header, "hdr.csv:1")) << header.output;
    EXPECT_TRUE(has(header, "lon_deg")) << header.output;

    const Outcome missing = run("sun --csv " + path("absent.csv") + " --out " + out);
    EXPECT_EQ(missing.exitCode, 2) << missing.output;
    EXPECT_TRUE(has(missing, "absent.csv")) << missing.output;
    EXPECT_FALSE(fs::exists(out));
}

// --- skylit trajectory -----------------------------------------------------------------

// skylit's own CSV: 4 fixes one second apart, moving north, with one malformed row (line 4).
const char* kTrack =
    "t_utc,lat_deg,lon_deg,h_m\n"
    "2020-01-01T00:00:00Z,47.0,8.0,500\n"
    "2020-01-01T00:00:01Z,47.0001,8.0,501\n"
    "2020-01-01T00:00:02Z,1.2.3,8.0,502\n"
    "2020-01-01T00:00:02Z,47.0002,8.0,502\n"
    "2020-01-01T00:00:03Z,47.0003,8.0,503\n";

TEST_F(CliCommands, TrajectoryInfoPrintsTheJsonSummary) {
    const Outcome o = run("trajectory info " + write("track.csv", kTrack));
    ASSERT_EQ(o.exitCode, 0) << o.output;
    for (const char* want :
         {"\"samples\": 4", "\"t_start\": \"2020-01-01T00:00:00.000Z\"", "\"t_end\": \"2020-01-01T00:00:03.000Z\"",
          "\"dropped\": 1", "\"malformed\": 1", "\"line\": 4", "\"alt_max\": 503", "\"segments\": 1"}) {
        EXPECT_TRUE(has(o, want)) << want << "\n" << o.output;
    }
}

TEST_F(CliCommands, TrajectoryInfoBadFilesAreExit2NamingThem) {
    const Outcome missing = run("trajectory info " + path("absent.igc"));
    EXPECT_EQ(missing.exitCode, 2) << missing.output;
    EXPECT_TRUE(has(missing, "absent.igc")) << missing.output;
    const Outcome empty = run("trajectory info " + write("nothing.csv", "t_utc,lat_deg,lon_deg,h_m\n"));
    EXPECT_EQ(empty.exitCode, 2) << empty.output;
    EXPECT_TRUE(has(empty, "nothing.csv")) << empty.output;
    const Outcome noFile = run("trajectory info");
    EXPECT_EQ(noFile.exitCode, 2) << noFile.output;
    EXPECT_TRUE(has(noFile, "FILE")) << noFile.output;
    const Outcome badFormat = run("trajectory info --format tacview " + write("t.csv", kTrack));
    EXPECT_EQ(badFormat.exitCode, 2) << badFormat.output;
    EXPECT_TRUE(has(badFormat, "--format")) << badFormat.output;
}

TEST_F(CliCommands, TrajectorySampleAtARateGivesOneRowPerTick) {
    const Outcome o = run("trajectory sample " + write("track.csv", kTrack) + " --rate 2");
    ASSERT_EQ(o.exitCode, 0) << o.output;
    const std::vector<std::string> rows = lines(o.output);
    // Header, then t = 0, 0.5, ..., 3 s: 7 rows.
    ASSERT_EQ(rows.size(), 8u) << o.output;
    EXPECT_NE(rows[0].find("lat_deg"), std::string::npos) << rows[0];
    EXPECT_EQ(rows[1].rfind("2020-01-01T00:00:00", 0), 0u) << rows[1];
    EXPECT_EQ(rows[2].rfind("2020-01-01T00:00:00.5", 0), 0u) << rows[2];
    EXPECT_EQ(rows[7].rfind("2020-01-01T00:00:03", 0), 0u) << rows[7];
}

TEST_F(CliCommands, TrajectorySampleAtGivenTimes) {
    const std::string times = write("times.txt", "# instants\n2020-01-01T00:00:01.5Z\n\n2020-01-01T00:00:02Z\n");
    const Outcome o = run("trajectory sample " + write("track.csv", kTrack) + " --times " + times);
    ASSERT_EQ(o.exitCode, 0) << o.output;
    const std::vector<std::string> rows = lines(o.output);
    ASSERT_EQ(rows.size(), 3u) << o.output;
    EXPECT_EQ(rows[1].rfind("2020-01-01T00:00:01.5", 0), 0u) << rows[1];
    EXPECT_EQ(rows[2].rfind("2020-01-01T00:00:02", 0), 0u) << rows[2];
}

TEST_F(CliCommands, TrajectorySampleBadOptionsAreExit2) {
    const std::string track = write("track.csv", kTrack);
    const std::string badTimes = write("bad_times.txt", "2020-01-01T00:00:01Z\nsoon\n");
    // Each case: arguments after the file, then what the message must contain.
    const std::string cases[][2] = {
        {"", "--rate or --times"},
        {"--rate 0", "--rate"},
        {"--rate -5", "--rate"},
        {"--rate 2e6", "(0, 1e6]"},
        {"--rate fast", "--rate"},
        {"--times " + badTimes, badTimes + ":2"},
        {"--times " + path("absent.txt"), "absent.txt"},
        {"--rate 1 --gaps skip", "--gaps"},
        {"--rate 1 --object 42", "no object with id '42'"},
    };
    for (const auto& c : cases) {
        const Outcome o = run("trajectory sample " + track + " " + c[0]);
        EXPECT_EQ(o.exitCode, 2) << c[0] << "\n" << o.output;
        EXPECT_TRUE(has(o, c[1])) << c[0] << "\n" << o.output;
        EXPECT_EQ(o.output.find("t_utc,"), std::string::npos) << "no CSV before the error: " << c[0] << "\n"
                                                              << o.output;
    }
}

// --- skylit bench ------------------------------------------------------------------------

TEST_F(CliCommands, BenchSunReportsBothTiersWithinTheirPublishedError) {
    const Outcome o = run("bench sun --vectors " + std::string(SKYLIT_TEST_DATA) +
                          "/sun/sun_vectors.csv --frames 1200");
    ASSERT_EQ(o.exitCode, 0) << o.output;
    // The table: tier, max_arcsec, rms_arcsec, cold_ns/eval, warm_ns/eval.
    double preciseMax = NAN, almanacMax = NAN;
    for (const std::string& l : lines(o.output)) {
        std::stringstream ss(l);
        std::string tier;
        double maxArcsec = NAN;
        ss >> tier >> maxArcsec;
        if (tier == "precise") preciseMax = maxArcsec;
        if (tier == "almanac") almanacMax = maxArcsec;
    }
    EXPECT_LE(preciseMax, 0.010) << o.output;  // arcsec; published 0.0075"
    EXPECT_LE(almanacMax, 50.0) << o.output;   // arcsec; published 48.3"
}

TEST_F(CliCommands, BenchShadingTinyRunWritesItsTables) {
    const std::string out = path("bench");
    const Outcome o = run(
        "bench shading --sphere 16 --size 32x18 --mode phong --mode lighttex --frames 1 --warmup 0 "
        "--threads 1 --no-texture-study --out " +
        out);
    ASSERT_EQ(o.exitCode, 0) << o.output;
    EXPECT_TRUE(fs::exists(fs::path(out) / "shading.csv")) << o.output;
    EXPECT_TRUE(fs::exists(fs::path(out) / "shading.md")) << o.output;
    const std::string csv = readFile((fs::path(out) / "shading.csv").string());
    EXPECT_NE(csv.find("lighttex"), std::string::npos) << csv;
}

TEST_F(CliCommands, BenchBadOptionsAreExit2NamingThem) {
    const std::string out = path("bench");
    const std::string cases[][2] = {
        {"bench", "subcommand"},
        {"bench sun --frames 0", "--frames"},
        {"bench sun --vectors " + path("absent.csv"), "absent.csv"},
        {"bench shading --size 0x18 --out " + out, "--size"},
        {"bench shading --size 32 --out " + out, "--size"},
        {"bench shading --mode shiny --out " + out, "--mode"},
        {"bench shading --sphere 17 --out " + out, "--sphere"},
        {"bench shading --frames 0 --out " + out, "--frames"},
        {"bench shading --texture-layout round --out " + out, "--texture-layout"},
    };
    for (const auto& c : cases) {
        const Outcome o = run(c[0]);
        EXPECT_EQ(o.exitCode, 2) << c[0] << "\n" << o.output;
        EXPECT_TRUE(has(o, c[1])) << c[0] << "\n" << o.output;
    }
    EXPECT_FALSE(fs::exists(fs::path(out) / "shading.csv")) << "a bad option must stop the run before any work";
}

}  // namespace
