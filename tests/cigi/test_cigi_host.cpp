// skylit driven by a CIGI host built on the CIGI Class Library (tests/cigi/ccl_host.cpp),
// over loopback: `skylit listen cigi:udp:0` records what a scripted host sends, with seeded
// loss and swapped datagrams, and the recording must match the host's truth (world poses
// computed by GeographicLib in the host, attached entities included) within 1 mm and
// 0.01 degrees at the host's frames; every Start of Frame datagram skylit sends back must
// parse in the CCL.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <GeographicLib/Geocentric.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

struct Table {
    std::vector<std::string> header;
    std::vector<std::vector<std::string>> rows;
    int column(const std::string& name) const {
        for (std::size_t i = 0; i < header.size(); ++i)
            if (header[i] == name) return static_cast<int>(i);
        ADD_FAILURE() << "no column " << name;
        return -1;
    }
};

std::vector<std::string> splitCsv(const std::string& line) {
    std::vector<std::string> out;
    std::stringstream s(line);
    std::string cell;
    while (std::getline(s, cell, ',')) out.push_back(cell);
    return out;
}

Table readCsv(const std::filesystem::path& path) {
    Table t;
    std::ifstream f(path);
    std::string line;
    while (std::getline(f, line)) {
        if (line.empty() || line[0] == '#') continue;
        if (t.header.empty()) t.header = splitCsv(line);
        else t.rows.push_back(splitCsv(line));
    }
    return t;
}

struct ChildRun {
    int exitCode = -1;
    std::string output;
};

// Reads a child's output up to the line that matches `re`, returning its first group.
std::string readUntil(std::FILE* p, const std::regex& re, std::string& output) {
    char line[1024];
    while (std::fgets(line, sizeof line, p)) {
        output += line;
        std::cmatch m;
        if (std::regex_search(line, m, re)) return m[1].str();
    }
    return {};
}

ChildRun finish(std::FILE* p, std::string output) {
    char buf[1024];
    std::size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) output.append(buf, n);
    const int status = pclose(p);
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, output};
}

ChildRun runCommand(const std::string& cmd) {
    return finish(popen((cmd + " 2>&1").c_str(), "r"), {});
}

double angleDiffDeg(double a, double b) {
    double d = std::fmod(a - b, 360.0);
    if (d > 180.0) d -= 360.0;
    if (d < -180.0) d += 360.0;
    return std::abs(d);
}

TEST(CigiHost, ListenRecordsWhatTheLibrarysHostSentWithin1mmAnd0p01Degree) {
    const auto dir = std::filesystem::temp_directory_path() / ("skylit_cigi_host_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    const auto rec = dir / "rec.csv", truth = dir / "truth.csv", sof = dir / "sof.csv";

    // 300 host frames at 60 Hz take 5 s; the IG listens for 8.
    std::FILE* ig = popen(
        (std::string(SKYLIT_BIN) + " listen cigi:udp:0 --out " + rec.string() + " --duration 8 2>&1").c_str(), "r");
    ASSERT_TRUE(ig);
    std::string igOutput;
    const std::string port = readUntil(ig, std::regex("listening on UDP port ([0-9]+)"), igOutput);
    ASSERT_FALSE(port.empty()) << igOutput;
    const ChildRun host = runCommand(std::string(SKYLIT_CCL_HOST) + " --ig 127.0.0.1:" + port +
                                     " --frames 300 --rate 60 --loss 0.05 --reorder 0.05 --seed 7 --truth " +
                                     truth.string() + " --sof " + sof.string());
    const ChildRun listen = finish(ig, igOutput);
    ASSERT_EQ(host.exitCode, 0) << host.output;
    ASSERT_EQ(listen.exitCode, 0) << listen.output;

    // Every Start of Frame that came back parsed in the CCL; at 60 Hz over the host's 5 s
    // nearly every IG frame's reply arrives (loopback loses none).
    std::smatch m;
    ASSERT_TRUE(std::regex_search(host.output, m,
                                  std::regex("replies received ([0-9]+), start of frame parsed ([0-9]+), "
                                             "parse failures ([0-9]+), other packets ([0-9]+)")))
        << host.output;
    const long replies = std::stol(m[1].str()), parsed = std::stol(m[2].str());
    EXPECT_GT(replies, 200) << host.output;
    EXPECT_EQ(parsed, replies) << host.output;
    EXPECT_EQ(m[3].str(), "0") << host.output;
    EXPECT_EQ(m[4].str(), "0") << host.output;
    const Table sofs = readCsv(sof);
    ASSERT_FALSE(sofs.rows.empty());
    const int lastHost = sofs.column("last_host_frame"), igFrame = sofs.column("ig_frame");
    long prevIg = -1;
    for (const auto& r : sofs.rows) {
        EXPECT_LE(std::stol(r[lastHost]), 299);
        EXPECT_GT(std::stol(r[igFrame]), prevIg) << "IG frame numbers must increase";
        prevIg = std::stol(r[igFrame]);
    }

    // The truth, by (host frame, entity); `sent` 0 for the lost datagrams.
    const Table t = readCsv(truth);
    const int tf = t.column("host_frame"), te = t.column("entity_id"), tlat = t.column("lat_deg"),
              tlon = t.column("lon_deg"), th = t.column("h_m"), tyaw = t.column("yaw_deg"),
              tpitch = t.column("pitch_deg"), troll = t.column("roll_deg"), tsent = t.column("sent");
    std::map<std::pair<long, long>, std::vector<std::string>> expected;
    std::set<long> sentFrames, lostFrames;
    for (const auto& r : t.rows) {
        expected[{std::stol(r[tf]), std::stol(r[te])}] = r;
        (r[tsent] == "1" ? sentFrames : lostFrames).insert(std::stol(r[tf]));
    }
    ASSERT_FALSE(lostFrames.empty()) << "the scenario loses datagrams";

    const Table got = readCsv(rec);
    const int gf = got.column("host_frame"), ge = got.column("entity_id"), glat = got.column("lat_deg"),
              glon = got.column("lon_deg"), gh = got.column("h_m"), gyaw = got.column("heading_deg"),
              gpitch = got.column("pitch_deg"), groll = got.column("roll_deg");
    ASSERT_GE(gf, 0);
    const GeographicLib::Geocentric& earth = GeographicLib::Geocentric::WGS84();
    std::set<long> recordedFrames;
    std::map<long, long> rowsPerEntity;
    double worstM = 0, worstDeg = 0;
    for (const auto& r : got.rows) {
        const long frame = std::stol(r[gf]), id = std::stol(r[ge]);
        const auto it = expected.find({frame, id});
        ASSERT_NE(it, expected.end()) << "recorded a pose the host never sent: frame " << frame << " entity " << id;
        const auto& e = it->second;
        EXPECT_EQ(e[tsent], "1") << "recorded frame " << frame << ", which the host lost";
        recordedFrames.insert(frame);
        ++rowsPerEntity[id];
        double ax, ay, az, bx, by, bz;
        earth.Forward(std::stod(r[glat]), std::stod(r[glon]), std::stod(r[gh]), ax, ay, az);
        earth.Forward(std::stod(e[tlat]), std::stod(e[tlon]), std::stod(e[th]), bx, by, bz);
        const double dM = std::hypot(ax - bx, ay - by, az - bz);
        const double dDeg = std::max({angleDiffDeg(std::stod(r[gyaw]), std::stod(e[tyaw])),
                                      angleDiffDeg(std::stod(r[gpitch]), std::stod(e[tpitch])),
                                      angleDiffDeg(std::stod(r[groll]), std::stod(e[troll]))});
        worstM = std::max(worstM, dM);
        worstDeg = std::max(worstDeg, dDeg);
        EXPECT_LE(dM, 1e-3) << "frame " << frame << " entity " << id;
        EXPECT_LE(dDeg, 0.01) << "frame " << frame << " entity " << id;
    }
    std::cout << "recorded " << got.rows.size() << " rows over " << recordedFrames.size() << " host frames of "
              << sentFrames.size() << " sent; worst position error " << worstM << " m, worst angle " << worstDeg
              << " deg\n";
    // A swapped datagram comes after its successor; the IG may refuse it as stale, but no
    // more datagrams than the host swapped (5 % of 300, seeded) go missing.
    EXPECT_GE(recordedFrames.size() + 30, sentFrames.size());
    EXPECT_GT(rowsPerEntity[0], 200);
    EXPECT_EQ(rowsPerEntity[0], rowsPerEntity[1]);
    EXPECT_EQ(rowsPerEntity[0], rowsPerEntity[2]) << "the attached entity is recorded in every frame";
    EXPECT_GT(rowsPerEntity[3], 50) << "the entity created at frame 60 and removed at 150";
    EXPECT_LT(rowsPerEntity[3], 91);
    std::filesystem::remove_all(dir);
}

}  // namespace
