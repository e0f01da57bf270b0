// Live native-FDM input in the app (app/live_input.h), end to end on loopback:
// `skylit listen` (runListen) recording a replayed flight to a CSV that the trajectory
// loader reads back, its errors, and `skylit run --listen` replacing the first object's pose
// and reporting its counters in summary.json; two streams at once (--listen given twice)
// driving two objects, each with its own counters; and the `skylit listen` command line
// (exit codes, messages, the counters printed), run as a user runs it.
#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <future>
#include <nlohmann/json.hpp>
#include <numbers>
#include <regex>
#include <thread>

#include "app/live_input.h"
#include "app/run.h"
#include "app/trajectory_csv.h"
#include "base/error.h"
#include "net_fdm_test_util.h"
#include "scene/world.h"
#include "shell.h"

namespace {

using namespace skylit;
using namespace skylit::sim;
using skylit::testing::angleBetweenDeg;
using skylit::testing::LoopbackSender;

std::filesystem::path tempDir(const std::string& name) {
    auto d = std::filesystem::temp_directory_path() / ("skylit_live_" + name + "_" + std::to_string(getpid()));
    std::filesystem::remove_all(d);
    std::filesystem::create_directories(d);
    return d;
}

TEST(Listen, RecordsTheStreamAsACsvTheLoaderReadsBack) {
    const TrajectoryInterpolator interp(skylit::testing::recordedFighter());
    std::vector<NetFdm> sent;
    for (std::uint32_t k = 0; k < 90; ++k)
        sent.push_back(skylit::testing::netFdmFromState(*interp.at(interp.start().plusSeconds(30.0 + k / 60.0)), k));

    const auto dir = tempDir("listen");
    app::ListenOptions o;
    o.spec = "native-fdm:udp:127.0.0.1:0";
    o.out = dir / "flight.csv";
    std::promise<std::uint16_t> bound;
    o.onBound = [&](std::uint16_t port) { bound.set_value(port); };
    std::atomic<bool> done{false};
    o.stop = [&] { return done.load(); };
    auto result = std::async(std::launch::async, [&] { return app::runListen(o); });
    const std::uint16_t port = bound.get_future().get();
    {
        LoopbackSender tx(port);
        const std::uint8_t garbage[50] = {};
        for (std::size_t k = 0; k < sent.size(); ++k) {
            ASSERT_TRUE(tx.send(sent[k]));
            if (k % 30 == 0) {
                ASSERT_TRUE(tx.send(sent[k]));  // duplicate
                ASSERT_TRUE(tx.send(std::span<const std::uint8_t>(garbage, sizeof garbage)));
            }
            // Distinct receive microseconds (the CSV's time resolution), and no overflow.
            std::this_thread::sleep_for(std::chrono::microseconds(400));
        }
    }
    done = true;
    const app::ListenResult r = result.get();
    EXPECT_EQ(r.counters.received, 96);
    EXPECT_EQ(r.counters.accepted, 90);
    EXPECT_EQ(r.counters.count(NetFdmDrop::Duplicate), 3);
    EXPECT_EQ(r.counters.count(NetFdmDrop::WrongSize), 3);
    EXPECT_EQ(r.rows, 90);

    const Trajectory back = loadTrajectory(o.out.string());
    EXPECT_EQ(back.format, TrajectoryFormat::CsvProject);
    ASSERT_EQ(back.objects.size(), 1u);
    const auto& samples = back.objects[0].samples;
    ASSERT_EQ(samples.size(), 90u);
    double maxPosM = 0, maxAttDeg = 0;
    for (std::size_t k = 0; k < samples.size(); ++k) {
        const auto& s = samples[k];
        const LivePacket want = skylit::testing::truthOf(sent[k]);
        const glm::dvec3 p = ecefFromGeodetic({s.latDeg, s.lonDeg, s.heightM});
        maxPosM = std::max(maxPosM, glm::length(p - want.ecefM));
        ASSERT_EQ(s.attitude, AttitudeSource::Recorded);
        const glm::dquat q = ecefFromBodyQuat({s.latDeg, s.lonDeg, s.heightM}, {s.headingDeg, s.pitchDeg, s.rollDeg});
        maxAttDeg = std::max(maxAttDeg, angleBetweenDeg(q, want.ecefFromBody));
        if (k > 0) {
            EXPECT_GT(s.t, samples[k - 1].t);
        }
    }
    std::printf("listen: %s; CSV round trip max error %.2e m, %.2e deg\n", describe(r.counters).c_str(), maxPosM,
                maxAttDeg);
    // The CSV's precision: 1e-9 deg (0.1 mm) in lat/lon, 1 mm in height, 1e-6 deg in angles.
    EXPECT_LT(maxPosM, 2e-3);
    EXPECT_LT(maxAttDeg, 1e-4);
    std::filesystem::remove_all(dir);
}

TEST(Listen, StopsAfterTheDurationAndRejectsBadInput) {
    const auto dir = tempDir("duration");
    app::ListenOptions o;
    o.spec = "native-fdm:udp:127.0.0.1:0";
    o.out = dir / "empty.csv";
    o.durationS = 0.2;
    const auto t0 = std::chrono::steady_clock::now();
    const app::ListenResult r = app::runListen(o);
    const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_GE(took, 0.2);
    EXPECT_LT(took, 3.0);
    EXPECT_EQ(r.rows, 0);
    std::ifstream f(o.out);
    std::string header;
    std::getline(f, header);
    EXPECT_EQ(header + "\n", std::string(app::kTrajectoryCsvHeader));

    app::ListenOptions bad = o;
    bad.durationS = -1;
    EXPECT_THROW(app::runListen(bad), InputError);
    bad = o;
    bad.spec = "native-fdm:udp:70000";
    EXPECT_THROW(app::runListen(bad), InputError);
    std::filesystem::remove_all(dir);
}

TEST(RunListen, TheStreamDrivesTheFirstObjectAndIsReported) {
    const auto dir = tempDir("run");
    app::RunOptions o;
    o.embedded = true;
    o.embeddedBaseDir = SKYLIT_SOURCE_DIR;
    o.overrides = {"output.width=64", "output.height=36"};
    o.frames = 12;
    o.every = 0;
    o.threads = 1;
    o.out = dir;
    app::LiveInputs live({"native-fdm:udp:127.0.0.1:0"});
    live.attach(o);
    EXPECT_TRUE(o.realtime);
    // A parked aircraft near the scene: the pose must be this one in every frame.
    NetFdm p;
    p.latitude = 46.9 * std::numbers::pi / 180;
    p.longitude = 7.4 * std::numbers::pi / 180;
    p.altitude = 1200;
    p.psi = 1.0f;
    const LivePacket want = skylit::testing::truthOf(p);
    {
        LoopbackSender tx(live.listener(0).port());
        for (std::uint32_t k = 0; k < 5; ++k) {
            p.visibility = static_cast<float>(k);  // distinct bytes, the same pose
            ASSERT_TRUE(tx.send(p));
        }
    }
    // On a loaded machine the kernel may hand loopback datagrams over late: wait until all
    // five are in the listener (not only sent), then past the render delay, so that no
    // frame can come before the first packet.
    for (int i = 0; i < 500 && live.listener(0).counters().received < 5; ++i) {
        live.listener(0).poll();
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    ASSERT_EQ(live.listener(0).counters().received, 5);
    std::this_thread::sleep_for(std::chrono::milliseconds(80));  // past the render delay
    double maxPosM = 0, maxAttDeg = 0;
    long frames = 0;
    o.snapshotObserver = [&](const scene::Snapshot& snap) {
        const auto& pose = snap.objects[0].pose;
        maxPosM = std::max(maxPosM, glm::length(pose.ecefM - want.ecefM));
        const glm::dquat ecefFromBody = glm::quat_cast(snap.frame.ecefFromEnu) * pose.enuFromBody;
        maxAttDeg = std::max(maxAttDeg, angleBetweenDeg(ecefFromBody, want.ecefFromBody));
        ++frames;
    };
    const app::RunResult r = app::runScene(o);
    EXPECT_EQ(frames, 12);
    EXPECT_LT(maxPosM, 1e-6);
    EXPECT_LT(maxAttDeg, 1e-6);
    ASSERT_EQ(r.liveInputs.size(), 1u);
    EXPECT_EQ(r.liveInputs[0].received, 5);
    EXPECT_EQ(r.liveInputs[0].accepted, 5);
    EXPECT_EQ(r.liveInputs[0].framesEarly + r.liveInputs[0].framesEmpty, 0);
    EXPECT_EQ(r.liveInputs[0].framesInterpolated + r.liveInputs[0].framesExtrapolated + r.liveInputs[0].framesHeld, 12);
    EXPECT_GE(r.liveInputs[0].latencyMeanMs, 50.0);
    std::ifstream f(dir / "profile" / "summary.json");
    const auto j = nlohmann::json::parse(f);
    ASSERT_TRUE(j.contains("live_input"));
    EXPECT_EQ(j["live_input"][0]["accepted"], 5);
    EXPECT_EQ(j["live_input"][0]["dropped"]["duplicate"], 0);
    std::filesystem::remove_all(dir);
}

// `skylit run --listen A --listen B` builds LiveInputs({A, B}) (cmd_run.cpp): two senders
// on two ports, each parked somewhere else, must drive objects 0 and 1, and each stream
// must be reported with its own counters (a stranger on the second port, foreign there).
TEST(RunListen, TwoStreamsDriveTwoObjectsWithTheirOwnCounters) {
    const auto dir = tempDir("run2");
    app::RunOptions o;
    o.embedded = true;
    o.embeddedBaseDir = SKYLIT_SOURCE_DIR;
    o.overrides = {"output.width=64", "output.height=36"};
    o.frames = 8;
    o.every = 0;
    o.threads = 1;
    o.out = dir;
    app::LiveInputs live({"native-fdm:udp:127.0.0.1:0", "native-fdm:udp:0"});
    live.attach(o);
    ASSERT_EQ(live.size(), 2u);
    NetFdm parked[2];
    parked[0].latitude = 46.9 * std::numbers::pi / 180;
    parked[0].longitude = 7.4 * std::numbers::pi / 180;
    parked[0].altitude = 1200;
    parked[1] = parked[0];
    parked[1].longitude = 7.41 * std::numbers::pi / 180;  // about 760 m east
    parked[1].altitude = 1500;
    parked[1].psi = 2.0f;
    const long sends[2] = {4, 6};
    std::uint16_t bPort = 0;
    {
        LoopbackSender a(live.listener(0).port()), b(live.listener(1).port()), stranger(live.listener(1).port());
        bPort = b.port();
        for (std::uint32_t k = 0; k < 6; ++k) {
            parked[0].visibility = parked[1].visibility = static_cast<float>(k);  // distinct bytes, the same pose
            if (k < 4) {
                ASSERT_TRUE(a.send(parked[0]));
            }
            ASSERT_TRUE(b.send(parked[1]));
            // Once b's first packet is in, the stranger's is foreign (the lock is b's).
            for (int i = 0; i < 500 && live.listener(1).counters().received < 1; ++i) {
                live.listener(1).poll();
                std::this_thread::sleep_for(std::chrono::milliseconds(2));
            }
            if (k == 2) {
                ASSERT_TRUE(stranger.send(parked[0]));
            }
        }
    }
    for (int i = 0; i < 500 && (live.listener(0).counters().received < 4 || live.listener(1).counters().received < 7);
         ++i) {
        live.listener(0).poll();
        live.listener(1).poll();
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    ASSERT_EQ(live.listener(0).counters().received, 4);
    ASSERT_EQ(live.listener(1).counters().received, 7);
    std::this_thread::sleep_for(std::chrono::milliseconds(80));  // past the render delay
    double maxPosM[2] = {0, 0};
    o.snapshotObserver = [&](const scene::Snapshot& snap) {
        for (int i = 0; i < 2; ++i) {
            const LivePacket want = skylit::testing::truthOf(parked[i]);
            maxPosM[i] = std::max(maxPosM[i],
                                  glm::length(snap.objects[static_cast<std::size_t>(i)].pose.ecefM - want.ecefM));
        }
    };
    const app::RunResult r = app::runScene(o);
    EXPECT_LT(maxPosM[0], 1e-6);  // m
    EXPECT_LT(maxPosM[1], 1e-6);
    ASSERT_EQ(r.liveInputs.size(), 2u);
    for (int i = 0; i < 2; ++i) {
        std::string dropped;  // the reasons, so that a failure under load says which
        for (const auto& [why, n] : r.liveInputs[static_cast<std::size_t>(i)].dropped)
            if (n) dropped += why + " " + std::to_string(n) + "; ";
        EXPECT_EQ(r.liveInputs[static_cast<std::size_t>(i)].accepted, sends[i]) << i << ": dropped " << dropped;
        EXPECT_EQ(r.liveInputs[static_cast<std::size_t>(i)].restarts, 0) << i;
    }
    EXPECT_EQ(r.liveInputs[1].received, 7);
    EXPECT_NE(r.liveInputs[0].object, r.liveInputs[1].object);
    std::ifstream f(dir / "profile" / "summary.json");
    const auto j = nlohmann::json::parse(f);
    ASSERT_EQ(j["live_input"].size(), 2u);
    EXPECT_EQ(j["live_input"][0]["dropped"]["foreign_sender"], 0);
    EXPECT_EQ(j["live_input"][1]["dropped"]["foreign_sender"], 1);
    EXPECT_EQ(j["live_input"][1]["accepted"], 6);
    EXPECT_EQ(j["live_input"][1]["restarts"], 0);
    EXPECT_EQ(j["live_input"][1]["sender"], "127.0.0.1:" + std::to_string(bPort));
    std::filesystem::remove_all(dir);
}

// `skylit listen` as a user runs it.
skylit::testing::ShellResult skylitCli(const std::string& args) {
    return skylit::testing::shell(std::string(SKYLIT_BIN) + " " + args);
}

TEST(ListenCli, ABadSpecIsExit2NamingItAndTheExpectedForm) {
    const auto dir = tempDir("cli_bad");
    const std::string out = " --out " + (dir / "x.csv").string();
    const char* cases[][2] = {
        {"native-fdm:udp:99999", "native-fdm:udp:99999: '99999' is not a port"},
        {"native-fdm:udp:5500,from=nobody", "native-fdm:udp:5500,from=nobody: 'nobody' is not an IPv4 address"},
        {"native-fdm:udp:5500,bind=0.0.0.0", "native-fdm:udp:5500,bind=0.0.0.0: unknown option 'bind=0.0.0.0'"},
        {"udp:5500", "udp:5500: unknown protocol"},
    };
    for (const auto& c : cases) {
        const auto o = skylitCli(std::string("listen ") + c[0] + out + " --duration 1");
        EXPECT_EQ(o.exitCode, 2) << c[0] << "\n" << o.output;
        EXPECT_NE(o.output.find(std::string("skylit: error: ") + c[1]), std::string::npos) << o.output;
        EXPECT_NE(o.output.find("expected native-fdm:udp:[HOST:]PORT[,from=ADDR[:PORT]]"), std::string::npos)
            << o.output;
    }
    const auto neg = skylitCli("listen native-fdm:udp:0" + out + " --duration -1");
    EXPECT_EQ(neg.exitCode, 2) << neg.output;
    EXPECT_NE(neg.output.find("--duration"), std::string::npos) << neg.output;
    EXPECT_FALSE(std::filesystem::exists(dir / "x.csv"));
    std::filesystem::remove_all(dir);
}

TEST(ListenCli, HelpExplainsTheSpec) {
    const auto o = skylitCli("listen --help");
    EXPECT_EQ(o.exitCode, 0) << o.output;
    for (const char* want : {"native-fdm:udp:[HOST:]PORT[,from=ADDR[:PORT]]", "127.0.0.1 by default", "--duration",
                             "foreign sender", "fgfs --native-fdm=socket,out,60,127.0.0.1,PORT,udp"})
        EXPECT_NE(o.output.find(want), std::string::npos) << want << "\n" << o.output;
}

// A short recording with a real sender and a stranger: exit 0, the rows and every counter
// printed. The port is read from what the command prints when it has bound.
TEST(ListenCli, AShortRunPrintsTheCountersAndExits0) {
    const auto dir = tempDir("cli_run");
    const std::string csv = (dir / "flight.csv").string();
    std::FILE* p = popen(
        (std::string(SKYLIT_BIN) + " listen native-fdm:udp:0 --out " + csv + " --duration 2 2>&1").c_str(), "r");
    ASSERT_TRUE(p);
    std::string output;
    char line[1024];
    std::uint16_t port = 0;
    while (port == 0 && std::fgets(line, sizeof line, p)) {
        output += line;
        std::cmatch m;
        if (std::regex_search(line, m, std::regex("listening on UDP port ([0-9]+)")))
            port = static_cast<std::uint16_t>(std::stoi(m[1].str()));
    }
    std::uint16_t realPort = 0;
    if (port != 0) {
        const TrajectoryInterpolator interp(skylit::testing::recordedFighter());
        LoopbackSender real(port), stranger(port);
        realPort = real.port();
        for (std::uint32_t k = 0; k < 30; ++k) {
            EXPECT_TRUE(real.send(
                skylit::testing::netFdmFromState(*interp.at(interp.start().plusSeconds(30.0 + k / 60.0)), k)));
            // The first packet locks the stream before the stranger's comes (2 s of run left).
            std::this_thread::sleep_for(std::chrono::milliseconds(k == 0 ? 50 : 1));
            if (k % 6 == 3) {
                EXPECT_TRUE(stranger.send(skylit::testing::netFdmFromState(*interp.at(interp.start()), 1000 + k)));
            }
        }
    }
    std::size_t n;
    while ((n = std::fread(line, 1, sizeof line, p)) > 0) output.append(line, n);
    const int status = pclose(p);
    ASSERT_NE(port, 0) << output;
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << output;
    EXPECT_NE(output.find("30 rows written to " + csv), std::string::npos) << output;
    EXPECT_NE(output.find("received 35, accepted 30, dropped 5 (foreign_sender 5), restarts 0; "
                          "sender 127.0.0.1:" +
                          std::to_string(realPort)),
              std::string::npos)
        << output;
    EXPECT_EQ(loadTrajectory(csv).objects.at(0).samples.size(), 30u);
    std::filesystem::remove_all(dir);
}

}  // namespace
