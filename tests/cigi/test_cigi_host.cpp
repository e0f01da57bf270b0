// skylit driven by a CIGI host built on the CIGI Class Library (tests/cigi/ccl_host.cpp),
// over loopback: `skylit listen cigi:udp:0` records what a scripted host sends, with seeded
// loss and swapped datagrams, and the recording must match the host's truth (world poses
// computed by GeographicLib in the host, attached entities included) within 1 mm and
// 0.01 degrees at the host's frames; every Start of Frame datagram skylit sends back must
// parse in the CCL. Then a visual system of one IG per channel: two `skylit run --listen
// cigi:...,sync --channel N` processes fed the same host stream must show the same host frame
// at the same moment.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <GeographicLib/Geocentric.hpp>

#include "channel_scene.h"

#include <algorithm>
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

// One frame of a process's frames.csv: its start on the wall clock (us since 1970) and the
// host frame it shows.
struct ShownFrame {
    long long wallUs = 0;
    long hostFrame = -1;
};

std::vector<ShownFrame> shownFrames(const std::filesystem::path& framesCsv) {
    const Table t = readCsv(framesCsv);
    const int wall = t.column("wall_unix_us"), host = t.column("host_frame");
    std::vector<ShownFrame> out;
    if (wall < 0 || host < 0) return out;
    for (const auto& r : t.rows) out.push_back({std::stoll(r[wall]), std::stol(r[host])});
    return out;
}

// Two IGs, one channel each (view ids 0 and 1 of the host's two views), on one host stream at
// a steady 60 Hz, each in synchronous mode. Frames are paired by time: each frame of channel
// 0 that shows a host frame is paired with the frame of channel 1 that started nearest to it,
// when that is within half a host period (8.3 ms); a pair agrees when both show the same host
// frame. That is what a viewer sees across two displays at one moment. (Pairing by host frame
// number would agree whatever the IGs do, and pairing the k-th frames would go wrong for good
// after one frame either process misses.) Two free-running IGs (sync off) agree only when no
// host frame arrives between their two frame starts: about 1 - |phase| / period, so they
// may agree by chance when they happen to start in phase. What free-running IGs never do is
// what the synchronous mode is for: draw each host frame as soon as it arrives. So the age of
// the host frame a frame shows (the frame's start less the host's send of that host frame,
// both CLOCK_REALTIME on this machine) must have a median under half a host period and be
// under one host period in 90 % of frames (a process the scheduler holds back draws late);
// free-running, it is the render delay (50 ms) and more in every frame. Timing on a shared
// machine: test_cigi's tests run alone (RUN_SERIAL), not beside other tests under ctest -j.
TEST(CigiHost, TwoSynchronousIgsOneChannelEachShowTheSameHostFrame) {
    const auto dir = std::filesystem::temp_directory_path() / ("skylit_cigi_sync_" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    const auto scene = skylit::testing::writeSmallChannelScene(dir);
    // 240 frames each: at 60 Hz 4 s of the host's 5 s (300 frames), after a start-up of a few
    // frames of waiting (100 ms each) before the host's first frame.
    std::FILE* ig[2];
    std::string output[2], port[2];
    for (int c = 0; c < 2; ++c) {
        const std::string cmd = std::string(SKYLIT_BIN) + " run " + scene.string() +
                                " --listen cigi:udp:127.0.0.1:0,sync --channel " + std::to_string(c) +
                                " --frames 240 --every 0 --threads 1 --out " +
                                (dir / ("ch" + std::to_string(c))).string() + " 2>&1";
        ig[c] = popen(cmd.c_str(), "r");
        ASSERT_TRUE(ig[c]);
        port[c] = readUntil(ig[c], std::regex("listening on UDP port ([0-9]+)"), output[c]);
        ASSERT_FALSE(port[c].empty()) << output[c];
    }
    const ChildRun host = runCommand(std::string(SKYLIT_CCL_HOST) + " --ig 127.0.0.1:" + port[0] + " --ig 127.0.0.1:" +
                                     port[1] + " --frames 300 --rate 60 --sent " + (dir / "sent.csv").string());
    const ChildRun run0 = finish(ig[0], output[0]), run1 = finish(ig[1], output[1]);
    ASSERT_EQ(host.exitCode, 0) << host.output;
    ASSERT_EQ(run0.exitCode, 0) << run0.output;
    ASSERT_EQ(run1.exitCode, 0) << run1.output;
    EXPECT_NE(host.output.find("parse failures 0"), std::string::npos) << host.output;
    // Each process drew its own channel, placed by the host's view of its id.
    EXPECT_NE(run0.output.find("channels placed by the host's views in"), std::string::npos) << run0.output;
    EXPECT_NE(run1.output.find("host views with no channel drawn here: 0"), std::string::npos) << run1.output;

    std::vector<ShownFrame> a = shownFrames(dir / "ch0" / "profile" / "frames.csv");
    std::vector<ShownFrame> b = shownFrames(dir / "ch1" / "profile" / "frames.csv");
    ASSERT_EQ(a.size(), 240u);
    ASSERT_EQ(b.size(), 240u);
    const auto showing = [](const ShownFrame& f) { return f.hostFrame < 0; };
    a.erase(std::remove_if(a.begin(), a.end(), showing), a.end());
    b.erase(std::remove_if(b.begin(), b.end(), showing), b.end());
    constexpr long long kHalfPeriodUs = 8333;
    long pairs = 0, same = 0;
    std::size_t j = 0;
    for (const ShownFrame& f : a) {
        while (j + 1 < b.size() && std::llabs(b[j + 1].wallUs - f.wallUs) <= std::llabs(b[j].wallUs - f.wallUs)) ++j;
        if (b.empty() || std::llabs(b[j].wallUs - f.wallUs) > kHalfPeriodUs) continue;
        ++pairs;
        if (b[j].hostFrame == f.hostFrame) ++same;
    }
    const double percent = pairs > 0 ? 100.0 * static_cast<double>(same) / static_cast<double>(pairs) : 0.0;
    std::cout << "channels 0 and 1: " << a.size() << " and " << b.size() << " frames showing a host frame; " << pairs
              << " paired within 8.3 ms, " << same << " showing the same host frame (" << percent << " %)\n";
    // Most frames pair (a frame with no partner is one the other process drew late or not at
    // all); of those that pair, the goal is 99 %.
    EXPECT_GE(pairs, 180);
    EXPECT_GE(percent, 99.0);

    const Table sent = readCsv(dir / "sent.csv");
    std::map<long, long long> sentUs;
    for (const auto& r : sent.rows) sentUs[std::stol(r[0])] = std::stoll(r[1]);
    for (const auto* frames : {&a, &b}) {
        std::vector<long long> ages;
        for (const ShownFrame& f : *frames) {
            const auto it = sentUs.find(f.hostFrame);
            ASSERT_NE(it, sentUs.end()) << "a host frame the host never sent: " << f.hostFrame;
            ages.push_back(f.wallUs - it->second);
        }
        std::sort(ages.begin(), ages.end());
        const auto fresh = std::count_if(ages.begin(), ages.end(), [](long long us) { return us < 2 * kHalfPeriodUs; });
        const long long medianUs = ages[ages.size() / 2];
        std::cout << "  host frame's age at the frame's start: median " << static_cast<double>(medianUs) * 1e-3
                  << " ms, 99th percentile " << static_cast<double>(ages[ages.size() * 99 / 100]) * 1e-3
                  << " ms, under 16.7 ms in " << fresh << " of " << ages.size() << " frames\n";
        EXPECT_LT(medianUs, kHalfPeriodUs) << "us";
        EXPECT_GE(static_cast<double>(fresh), 0.9 * static_cast<double>(ages.size()));
    }
    std::filesystem::remove_all(dir);
}

}  // namespace
