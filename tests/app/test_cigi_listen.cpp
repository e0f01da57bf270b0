// `skylit listen cigi:` (app::runListenCigi) end to end on loopback: a host sending 30
// frames of three entities (one attached) with malformed and unsupported packets in
// between, Start of Frame coming back at the IG rate, the CSV read back by the trajectory
// loader as one object per entity with the poses sent, `skylit trajectory info` on it, and
// the command line's errors. Then `skylit run --listen cigi:` (LiveInputs): two parked
// entities driving the scene's first two objects, a Start of Frame per rendered frame, and
// the report in summary.json; entity types picking the models through the scene's
// cigi_type rules (a type change, Inactive hidden, a Destroyed entity's object reused),
// and the shipped config/cigi-ig.toml drawing an entity by its type; the host's views as
// the scene's channels (each channel's eye and frustum from the view of its id, a view
// with no channel counted); and the synchronous mode's frame per host frame with
// frames.csv's host_frame.
#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <future>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <thread>

#include "app/live_input.h"
#include "app/run.h"
#include "app/trajectory_csv.h"
#include "base/error.h"
#include "channel_scene.h"
#include "cigi_bytes.h"
#include "net_fdm_test_util.h"
#include "scene/mesh_io.h"
#include "scene/world.h"
#include "shell.h"
#include "sim/cigi.h"
#include "sim/geodesy.h"
#include "sim/sun.h"
#include "sim/trajectory.h"

namespace {

using namespace skylit;
using namespace skylit::sim;
using skylit::sim::cigi::decodeStartOfFrame;
using skylit::test::cigi::Bytes;
using LoopbackHost = skylit::testing::LoopbackSender;

std::filesystem::path tempDir(const std::string& name) {
    auto d = std::filesystem::temp_directory_path() / ("skylit_cigi_" + name + "_" + std::to_string(getpid()));
    std::filesystem::remove_all(d);
    std::filesystem::create_directories(d);
    return d;
}

Geodetic ownshipAt(std::uint32_t f) {
    return Geodetic{47.0 + f * 2e-5, 8.0 + f * 1e-5, 1200.0 + f * 0.5};
}

TEST(CigiListen, RecordsEveryEntityAtEveryHostFrameAndRepliesStartOfFrame) {
    const auto dir = tempDir("listen");
    app::ListenOptions o;
    o.spec = "cigi:udp:127.0.0.1:0";
    o.out = dir / "ig.csv";
    o.igRateHz = 200;
    std::promise<std::uint16_t> bound;
    o.onBound = [&](std::uint16_t port) { bound.set_value(port); };
    std::atomic<bool> done{false};
    o.stop = [&] { return done.load(); };
    auto result = std::async(std::launch::async, [&] { return app::runListenCigi(o); });
    const std::uint16_t port = bound.get_future().get();
    long sofs = 0;
    {
        LoopbackHost host(port);
        for (std::uint32_t f = 1; f <= 30; ++f) {
            Bytes b;
            b.igControl(f, f * 1667);
            const Geodetic g = ownshipAt(f);
            b.entity(0, g.latDeg, g.lonDeg, g.heightM, 1.0F, 2.0F, 45.0F);
            b.entity(3, 46.5, 7.5, 800.0, 0, 0, 180.0F);
            b.entity(7, 5.0, 0.0, 0.0, 0, 0, 0, 1, true, 0);  // 5 m ahead of the ownship
            b.packet(4, 32);                                  // Component Control: counted, skipped
            ASSERT_TRUE(host.send(b.data));
            if (f % 10 == 0) {
                ASSERT_TRUE(host.send(std::vector<std::uint8_t>{1, 24, 3}));  // too short
            }
            std::this_thread::sleep_for(std::chrono::milliseconds(5));
            while (auto sof = host.receive(0))
                if (decodeStartOfFrame(*sof)) ++sofs;
        }
        // Start of Frame keeps coming at the IG rate while the host is silent.
        for (int k = 0; k < 50 && sofs < 30; ++k)
            if (auto sof = host.receive(20); sof && decodeStartOfFrame(*sof)) ++sofs;
    }
    done = true;
    const app::CigiListenResult r = result.get();
    EXPECT_EQ(r.hostFrames, 30);
    EXPECT_EQ(r.rows, 90);
    EXPECT_EQ(r.entities, (std::vector<std::uint16_t>{0, 3, 7}));
    EXPECT_GE(sofs, 30);
    EXPECT_NE(r.summary.find("id 4 30"), std::string::npos) << r.summary;
    EXPECT_NE(r.summary.find("datagram_too_short 3"), std::string::npos) << r.summary;

    const Trajectory back = loadTrajectory(o.out.string());
    EXPECT_EQ(back.format, TrajectoryFormat::CsvProject);
    ASSERT_EQ(back.objects.size(), 3U);
    const TrajectoryObject* own = nullptr;
    const TrajectoryObject* boom = nullptr;
    for (const auto& obj : back.objects) {
        EXPECT_EQ(obj.samples.size(), 30U) << obj.id;
        if (obj.id == "0") own = &obj;
        if (obj.id == "7") boom = &obj;
    }
    ASSERT_TRUE(own && boom);
    double worstM = 0;
    for (std::size_t k = 0; k < own->samples.size(); ++k) {
        const auto& s = own->samples[k];
        const glm::dvec3 p = ecefFromGeodetic({s.latDeg, s.lonDeg, s.heightM});
        worstM = std::max(worstM, glm::length(p - ecefFromGeodetic(ownshipAt(static_cast<std::uint32_t>(k + 1)))));
        EXPECT_NEAR(s.headingDeg, 45.0, 1e-5);
        EXPECT_NEAR(s.pitchDeg, 2.0, 1e-5);
        EXPECT_NEAR(s.rollDeg, 1.0, 1e-5);
        if (k > 0) {
            EXPECT_GT(s.t, own->samples[k - 1].t);
        }
        // The attached entity: 5 m along the ownship's nose.
        const auto& b = boom->samples[k];
        const double apartM = glm::length(ecefFromGeodetic({b.latDeg, b.lonDeg, b.heightM}) - p);
        EXPECT_NEAR(apartM, 5.0, 2e-3);
    }
    EXPECT_LT(worstM, 2e-3) << "metres (the CSV's precision)";

    const auto info = skylit::testing::shell(std::string(SKYLIT_BIN) + " trajectory info " + o.out.string());
    EXPECT_EQ(info.exitCode, 0) << info.output;
    for (const char* id : {"\"id\": \"0\"", "\"id\": \"3\"", "\"id\": \"7\""})
        EXPECT_NE(info.output.find(id), std::string::npos) << id << "\n" << info.output;
    std::filesystem::remove_all(dir);
}

TEST(CigiListen, BadInputIsAnInputErrorAndExit2) {
    const auto dir = tempDir("bad");
    app::ListenOptions o;
    o.spec = "cigi:udp:127.0.0.1:0";
    o.out = dir / "x.csv";
    o.durationS = 0.1;
    app::ListenOptions bad = o;
    bad.igRateHz = 0;
    EXPECT_THROW(app::runListenCigi(bad), InputError);
    bad = o;
    bad.spec = "cigi:udp:0,reply=10.0.0.1";
    EXPECT_THROW(app::runListenCigi(bad), InputError);
    const app::CigiListenResult r = app::runListenCigi(o);
    EXPECT_EQ(r.rows, 0);
    std::ifstream f(o.out);
    std::string header;
    std::getline(f, header);
    EXPECT_EQ(header + "\n", std::string(app::kTrajectoryCsvCigiHeader));

    const std::string out = " --out " + (dir / "y.csv").string() + " --duration 0.2";
    const auto port = skylit::testing::shell(std::string(SKYLIT_BIN) + " listen cigi:udp:99999" + out);
    EXPECT_EQ(port.exitCode, 2) << port.output;
    EXPECT_NE(port.output.find("cigi:udp:99999: '99999' is not a port; expected cigi:udp:[HOST:]PORT"),
              std::string::npos)
        << port.output;
    const auto rate = skylit::testing::shell(std::string(SKYLIT_BIN) + " listen native-fdm:udp:0 --ig-rate 30" + out);
    EXPECT_EQ(rate.exitCode, 2) << rate.output;
    EXPECT_NE(rate.output.find("--ig-rate: only for a cigi: spec"), std::string::npos) << rate.output;
    const auto ok = skylit::testing::shell(std::string(SKYLIT_BIN) + " listen cigi:udp:0" + out);
    EXPECT_EQ(ok.exitCode, 0) << ok.output;
    EXPECT_NE(ok.output.find("0 rows (0 host frames)"), std::string::npos) << ok.output;
    EXPECT_NE(ok.output.find("start of frame sent"), std::string::npos) << ok.output;
    std::filesystem::remove_all(dir);
}

// A short embedded run of the default scene, 64x36, one thread, no frames written.
app::RunOptions smallRun(const std::filesystem::path& dir, int frames) {
    app::RunOptions o;
    o.embedded = true;
    o.embeddedBaseDir = SKYLIT_SOURCE_DIR;
    o.overrides = {"output.width=64", "output.height=36"};
    o.frames = frames;
    o.every = 0;
    o.threads = 1;
    o.out = dir;
    return o;
}

// Polls the first CIGI listener until it has received n datagrams, for at most 5 s; returns
// how many it has.
long receivedWithin5s(app::LiveInputs& live, long n) {
    for (int i = 0; i < 500 && live.cigiListener(0).counters().received < n; ++i) {
        live.cigiListener(0).poll();
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return live.cigiListener(0).counters().received;
}

TEST(RunListenCigi, EntitiesDriveTheFirstObjectsAndEachFrameSendsStartOfFrame) {
    const auto dir = tempDir("run");
    app::RunOptions o = smallRun(dir, 12);
    app::LiveInputs live({"cigi:udp:127.0.0.1:0"});
    live.attach(o);
    ASSERT_EQ(live.cigiSize(), 1U);
    const Geodetic a{46.9, 7.4, 1200.0}, b{46.95, 7.45, 1500.0};
    LoopbackHost host(live.cigiListener(0).port());
    for (std::uint32_t f = 1; f <= 5; ++f) {
        Bytes d;
        d.igControl(f, f * 1667);
        d.entity(9, b.latDeg, b.lonDeg, b.heightM, 0, 0, 270.0F);
        d.entity(0, a.latDeg, a.lonDeg, a.heightM, 0, 0, 57.3F);
        ASSERT_TRUE(host.send(d.data));
    }
    ASSERT_EQ(receivedWithin5s(live, 5), 5);
    std::this_thread::sleep_for(std::chrono::milliseconds(80));  // past the render delay
    double maxPosM = 0;
    long frames = 0;
    o.snapshotObserver = [&](const scene::Snapshot& snap) {
        // Both entities appear in the first sample, in id order: 0 takes object 0, 9 object 1.
        maxPosM = std::max(maxPosM, glm::length(snap.objects[0].pose.ecefM - ecefFromGeodetic(a)));
        maxPosM = std::max(maxPosM, glm::length(snap.objects[1].pose.ecefM - ecefFromGeodetic(b)));
        ++frames;
    };
    const app::RunResult r = app::runScene(o);
    EXPECT_EQ(frames, 12);
    EXPECT_LT(maxPosM, 1e-6) << "metres";
    EXPECT_EQ(live.objectOfEntity(0, 0), std::optional<std::uint32_t>(0));
    EXPECT_EQ(live.objectOfEntity(0, 9), std::optional<std::uint32_t>(1));
    long sofs = 0;
    while (auto sof = host.receive(50))
        if (decodeStartOfFrame(*sof)) ++sofs;
    EXPECT_GE(sofs, 12);  // one per rendered frame (the warm-up may add one)
    ASSERT_EQ(r.liveInputs.size(), 1U);
    EXPECT_EQ(r.liveInputs[0].received, 5);
    EXPECT_EQ(r.liveInputs[0].accepted, 5);
    EXPECT_NE(r.liveInputs[0].object.find("entity 9 -> "), std::string::npos) << r.liveInputs[0].object;
    std::ifstream f(dir / "profile" / "summary.json");
    const auto j = nlohmann::json::parse(f);
    ASSERT_TRUE(j.contains("live_input"));
    EXPECT_EQ(j["live_input"][0]["accepted"], 5);
    EXPECT_EQ(j["live_input"][0]["dropped"]["late"], 0);
    std::filesystem::remove_all(dir);
}

// The host's Celestial Sphere Control sets the sun's instant, its Atmosphere Control the
// haze's visibility, and the first view's View Control puts the camera on its entity with
// the body-frame offsets, looking along the entity's axes turned by the view's angles.
TEST(RunListenCigi, TheHostsTimeOfDayVisibilityAndViewDriveTheSunHazeAndCamera) {
    const auto dir = tempDir("run_env");
    app::RunOptions o = smallRun(dir, 6);
    app::LiveInputs live({"cigi:udp:127.0.0.1:0"});
    live.attach(o);
    const Geodetic a{46.9, 7.4, 1200.0};
    LoopbackHost host(live.cigiListener(0).port());
    for (std::uint32_t f = 1; f <= 3; ++f) {
        Bytes d;
        d.igControl(f, f * 1667);
        d.entity(0, a.latDeg, a.lonDeg, a.heightM, 0, 0, 90.0F);  // heading east, level
        d.celestial(10, 30, 6212026);                             // 2026-06-21 10:30 UTC
        d.atmosphere(25000.0F);
        d.viewControl(0, 0, 10.0F, 0.0F, -2.0F, 0.0F, 0.0F, 270.0F);  // 10 m ahead, 2 m up, looking north
        ASSERT_TRUE(host.send(d.data));
    }
    ASSERT_EQ(receivedWithin5s(live, 3), 3);
    std::this_thread::sleep_for(std::chrono::milliseconds(80));  // past the render delay
    const double kDeg = 3.14159265358979323846 / 180.0;
    const double lat = a.latDeg * kDeg, lon = a.lonDeg * kDeg;
    // East, north and up at the entity, ECEF, written out (the ellipsoid normal for up).
    const glm::dvec3 east(-std::sin(lon), std::cos(lon), 0.0);
    const glm::dvec3 north(-std::sin(lat) * std::cos(lon), -std::sin(lat) * std::sin(lon), std::cos(lat));
    const glm::dvec3 up(std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon), std::sin(lat));
    const glm::dvec3 eye = ecefFromGeodetic(a) + 10.0 * east + 2.0 * up;
    const sim::Instant sunAt = sim::Instant::fromUtc(2026, 6, 21, 10, 30, 0.0);
    double maxEyeM = 0, maxForward = 0, maxUp = 0, maxSunDeg = 0;
    std::vector<double> visibility;
    o.snapshotObserver = [&](const scene::Snapshot& snap) {
        maxEyeM = std::max(maxEyeM, glm::length(snap.camera.ecefM - eye));
        const glm::dmat3& ecefFromEnu = snap.frame.ecefFromEnu;
        maxForward = std::max(maxForward, glm::length(ecefFromEnu * -snap.camera.enuFromView[2] - north));
        maxUp = std::max(maxUp, glm::length(ecefFromEnu * snap.camera.enuFromView[1] - up));
        // The sun at the host's 10:30, run on by the wall clock since: under a minute here,
        // so within 0.25 degrees of the sun at 10:30 (it moves 0.25 degrees a minute).
        const sim::SunDirection ref = sim::sunDirection(snap.frame.origin, sunAt);
        maxSunDeg = std::max(maxSunDeg, std::acos(std::min(1.0, glm::dot(ref.enu, snap.sun.enu))) / kDeg);
        visibility.push_back(snap.environment.visibilityM);
    };
    app::runScene(o);
    ASSERT_EQ(visibility.size(), 6U);
    EXPECT_LT(maxEyeM, 1e-6) << "metres";
    EXPECT_LT(maxForward, 1e-9) << "the camera looks north (the view's yaw 270 from the entity's east)";
    EXPECT_LT(maxUp, 1e-9) << "the camera's up is the ellipsoid normal";
    EXPECT_LT(maxSunDeg, 0.25) << "degrees";
    for (double v : visibility) EXPECT_EQ(v, 25000.0) << "metres";
    std::filesystem::remove_all(dir);
}

// A date the calendar does not have (June 31) passes the codec's field check but not the
// calendar: the run goes on with the frame clock's sun and counts the refusal.
TEST(RunListenCigi, AHostsImpossibleDateIsRefusedAndCountedNotFatal) {
    const auto dir = tempDir("run_bad_date");
    app::RunOptions o = smallRun(dir, 4);
    app::LiveInputs live({"cigi:udp:127.0.0.1:0"});
    live.attach(o);
    LoopbackHost host(live.cigiListener(0).port());
    Bytes d;
    d.igControl(1, 1667);
    d.entity(0, 46.9, 7.4, 1200.0);
    d.celestial(10, 30, 6312026);  // 2026-06-31
    ASSERT_TRUE(host.send(d.data));
    ASSERT_EQ(receivedWithin5s(live, 1), 1);
    long frames = 0;
    o.snapshotObserver = [&](const scene::Snapshot&) { ++frames; };
    app::RunResult r;
    ASSERT_NO_THROW(r = app::runScene(o));
    EXPECT_EQ(frames, 4);
    ASSERT_EQ(r.liveInputs.size(), 1U);
    EXPECT_NE(r.liveInputs[0].object.find("frames with the host's date refused"), std::string::npos)
        << r.liveInputs[0].object;
    std::filesystem::remove_all(dir);
}

// Entity types drive the models (the scene's [[models.map]] cigi_type rules): two mapped
// types and one unknown one (the object's own model), a type change mid-run, an Inactive
// entity hidden, a Destroyed one's object given to the next new entity, and an entity past
// the last object counted. LiveInputs::apply is called directly, at chosen instants.
TEST(RunListenCigi, EntityTypesPickTheModelsAndARemovedEntitysObjectIsReused) {
    const std::string root = SKYLIT_SOURCE_DIR;
    const std::string text = R"([origin]
lat_deg = 46.9
lon_deg = 7.4
[[models.map]]
cigi_type = [1001, "1100-1199"]
model = "models/fighter.obj"
[[models.map]]
cigi_type = "2000-2099"
model = "models/ship.obj"
scale = 2.0
[[objects]]
name = "slot"
model = "models/airliner.obj"
scale = 1.5
count = 3
offset_step_enu_m = [100.0, 0.0, 0.0]
motion = { type = "static", lat_deg = 46.9, lon_deg = 7.4, height_m = 500.0 }
)";
    scene::World world(scene::parseSceneText(text, "cigi.toml", root));
    const scene::TriangleMesh* airliner = world.snapshot(world.instantOfFrame(0)).objects[0].mesh;
    const scene::TriangleMesh* fighter = world.ruleMesh(0);
    const scene::TriangleMesh* ship = world.ruleMesh(1);
    ASSERT_TRUE(airliner && fighter && ship);
    ASSERT_NE(fighter, airliner);
    ASSERT_NE(ship, airliner);

    app::LiveInputs live({"cigi:udp:127.0.0.1:0"});
    LoopbackHost host(live.cigiListener(0).port());
    std::uint32_t frame = 0;
    long sent = 0;
    // One host frame; each entity is {id, type, state}.
    struct E {
        std::uint16_t id, type;
        std::uint8_t state = 1;
    };
    const auto send = [&](std::initializer_list<E> entities) {
        ++frame;
        Bytes d;
        d.igControl(frame, frame * 1667);
        for (const E& e : entities) {
            const std::size_t p = d.entity(e.id, 46.9 + e.id * 1e-3, 7.4, 800.0, 0, 0, 90.0F, e.state);
            d.u16(p + 8, e.type);  // the entity type field
        }
        ASSERT_TRUE(host.send(d.data));
        ++sent;
    };
    // Polls until the host's frames are in, waits past the render delay, applies, and
    // returns the snapshot.
    const auto step = [&] {
        EXPECT_EQ(receivedWithin5s(live, sent), sent);
        std::this_thread::sleep_for(std::chrono::milliseconds(80));
        live.apply(world, sim::NetFdmListener::nowNs());
        return world.snapshot(world.instantOfFrame(frame));
    };

    for (int k = 0; k < 3; ++k) send({{0, 1001}, {4, 2001}, {6, 777}});
    scene::Snapshot s = step();
    ASSERT_EQ(live.objectOfEntity(0, 0), std::optional<std::uint32_t>(0));
    ASSERT_EQ(live.objectOfEntity(0, 4), std::optional<std::uint32_t>(1));
    ASSERT_EQ(live.objectOfEntity(0, 6), std::optional<std::uint32_t>(2));
    EXPECT_EQ(s.objects[0].mesh, fighter);
    EXPECT_DOUBLE_EQ(s.objects[0].scale, 1.0);
    EXPECT_EQ(s.objects[1].mesh, ship);
    EXPECT_DOUBLE_EQ(s.objects[1].scale, 2.0);
    EXPECT_EQ(s.objects[2].mesh, airliner) << "an unknown type keeps the object's own model";
    EXPECT_DOUBLE_EQ(s.objects[2].scale, 1.5);
    for (int i = 0; i < 3; ++i) EXPECT_TRUE(s.objects[static_cast<std::size_t>(i)].visible) << i;

    // Entity 4's type changes to another fighter type: its object switches model.
    for (int k = 0; k < 3; ++k) send({{0, 1001}, {4, 1150}, {6, 777}});
    s = step();
    EXPECT_EQ(s.objects[1].mesh, fighter);
    EXPECT_DOUBLE_EQ(s.objects[1].scale, 1.0);
    EXPECT_EQ(s.objects[2].mesh, airliner);

    // Entity 6 is destroyed and entity 8 (a ship) created in the same host frame: 8 takes
    // 6's object. Entity 0 goes Inactive: hidden, keeping its object. Entity 9 finds no
    // free object.
    send({{0, 1001, 0}, {4, 1150}, {6, 777, 2}, {8, 2001}, {9, 2001}});
    for (int k = 0; k < 2; ++k) send({{4, 1150}, {8, 2001}, {9, 2001}});
    s = step();
    EXPECT_EQ(live.objectOfEntity(0, 6), std::nullopt);
    EXPECT_EQ(live.objectOfEntity(0, 8), std::optional<std::uint32_t>(2));
    EXPECT_EQ(live.objectOfEntity(0, 9), std::nullopt);
    EXPECT_EQ(live.objectOfEntity(0, 0), std::optional<std::uint32_t>(0));
    EXPECT_FALSE(s.objects[0].visible) << "an Inactive entity's object is not drawn";
    EXPECT_TRUE(s.objects[1].visible);
    EXPECT_TRUE(s.objects[2].visible);
    EXPECT_EQ(s.objects[2].mesh, ship);
    EXPECT_DOUBLE_EQ(s.objects[2].scale, 2.0);
    EXPECT_NEAR(s.objects[2].pose.geodetic.latDeg, 46.9 + 8e-3, 1e-9) << "degrees: entity 8's pose";

    // Entities 4 and 9 destroyed: 4's object stops being drawn. Entity 0 comes back
    // Active with its fighter. Then a new entity 9 takes 4's object.
    send({{0, 1001}, {4, 1150, 2}, {8, 2001}, {9, 2001, 2}});
    s = step();
    EXPECT_FALSE(s.objects[1].visible) << "a Destroyed entity's object is not drawn";
    EXPECT_EQ(live.objectOfEntity(0, 4), std::nullopt);
    for (int k = 0; k < 3; ++k) send({{0, 1001}, {8, 2001}, {9, 2001}});
    s = step();
    EXPECT_EQ(live.objectOfEntity(0, 9), std::optional<std::uint32_t>(1));
    EXPECT_TRUE(s.objects[0].visible);
    EXPECT_EQ(s.objects[0].mesh, fighter);
    EXPECT_TRUE(s.objects[1].visible);
    EXPECT_EQ(s.objects[1].mesh, ship);

    const auto reports = live.report(&world);
    ASSERT_EQ(reports.size(), 1U);
    const std::string& r = reports[0].object;
    EXPECT_NE(r.find("entity 0 -> slot#0 (type 1001: fighter)"), std::string::npos) << r;
    EXPECT_NE(r.find("entity 8 -> slot#2 (type 2001: ship)"), std::string::npos) << r;
    EXPECT_NE(r.find("entities with no free object: 1 ("), std::string::npos) << r;
    EXPECT_NE(r.find("objects given back by removed entities: 2"), std::string::npos) << r;
    EXPECT_NE(r.find("entity type changes: 1"), std::string::npos) << r;
}

// `skylit run config/cigi-ig.toml --listen cigi:` end to end: the shipped IG scene draws
// the ownship (type 1300) as its helicopter and an unknown type as the slot's airliner, and
// the report names the models.
TEST(RunListenCigi, TheShippedIgSceneDrawsEachEntityByItsType) {
    const auto dir = tempDir("run_types");
    app::RunOptions o = smallRun(dir, 4);
    o.embedded = false;
    o.config = std::filesystem::path(SKYLIT_SOURCE_DIR) / "config/cigi-ig.toml";
    app::LiveInputs live({"cigi:udp:127.0.0.1:0"});
    live.attach(o);
    LoopbackHost host(live.cigiListener(0).port());
    for (std::uint32_t f = 1; f <= 3; ++f) {
        Bytes d;
        d.igControl(f, f * 1667);
        d.u16(d.entity(0, 47.0, 8.0, 1200.0) + 8, 1300);
        d.u16(d.entity(2, 47.01, 8.0, 1200.0) + 8, 777);
        ASSERT_TRUE(host.send(d.data));
    }
    ASSERT_EQ(receivedWithin5s(live, 3), 3);
    std::this_thread::sleep_for(std::chrono::milliseconds(80));  // past the render delay
    const std::size_t helicopter =
        scene::loadMesh(std::filesystem::path(SKYLIT_SOURCE_DIR) / "models/helicopter.obj").triangleCount();
    const std::size_t airliner =
        scene::loadMesh(std::filesystem::path(SKYLIT_SOURCE_DIR) / "models/airliner.obj").triangleCount();
    ASSERT_NE(helicopter, airliner);
    long frames = 0, right = 0;
    o.snapshotObserver = [&](const scene::Snapshot& snap) {
        ++frames;
        if (snap.objects[0].mesh->triangleCount() == helicopter && snap.objects[1].mesh->triangleCount() == airliner)
            ++right;
    };
    const app::RunResult r = app::runScene(o);
    EXPECT_EQ(frames, 4);
    EXPECT_EQ(right, 4);
    ASSERT_EQ(r.liveInputs.size(), 1U);
    EXPECT_NE(r.liveInputs[0].object.find("entity 0 -> slot#0 (type 1300: helicopter)"), std::string::npos)
        << r.liveInputs[0].object;
    EXPECT_NE(r.liveInputs[0].object.find("entity 2 -> slot#1 (type 777: its own model)"), std::string::npos)
        << r.liveInputs[0].object;
    std::filesystem::remove_all(dir);
}

// Two host views on two entities, each with its own offsets, angles and off-axis frustum,
// place the scene's channels of their ids: the snapshot's channel views have the eye at the
// entity's body-frame offsets (within 1e-6 m), the line of sight the entity's axes turned by
// the view's yaw and pitch (within 1e-9, unit vectors), and the half-angles sent (within
// 1e-5 degrees: float32 on the wire). Channel 2, which no host view names, is not placed; the
// host's view 5, which no channel has, is counted in the report.
TEST(RunListenCigi, EachHostViewPlacesTheChannelOfItsIdWithItsEyeAndFrustum) {
    const auto dir = tempDir("run_views");
    app::RunOptions o = smallRun(dir, 5);
    o.embedded = false;
    o.config = skylit::testing::writeSmallChannelScene(dir);
    o.overrides.clear();
    app::LiveInputs live({"cigi:udp:127.0.0.1:0"});
    live.attach(o);
    const Geodetic a{46.9, 7.4, 1200.0}, b{46.91, 7.41, 1300.0};
    LoopbackHost host(live.cigiListener(0).port());
    for (std::uint32_t f = 1; f <= 3; ++f) {
        Bytes d;
        d.igControl(f, f * 1667);
        d.entity(0, a.latDeg, a.lonDeg, a.heightM, 0, 0, 90.0F);      // heading east, level
        d.entity(3, b.latDeg, b.lonDeg, b.heightM, 0, 0, 0.0F);       // heading north, level
        d.viewControl(0, 0, 10.0F, 0.0F, -2.0F, 0.0F, 0.0F, 270.0F);  // 10 m ahead, 2 m up, looking north
        d.viewDefinition(0, 0.7F, -25.0F, 25.0F, 12.0F, -17.33F);
        d.viewControl(1, 3, 0.0F, 5.0F, 0.0F, 0.0F, 10.0F, 90.0F);  // 5 m right (east), looking east, 10 up
        d.viewDefinition(1, 1.5F, -20.0F, 30.0F, 15.0F, -10.0F);
        d.viewControl(5, 3, 0.0F, 0.0F, 0.0F);
        ASSERT_TRUE(host.send(d.data));
    }
    ASSERT_EQ(receivedWithin5s(live, 3), 3);
    std::this_thread::sleep_for(std::chrono::milliseconds(80));  // past the render delay
    const double kDeg = 3.14159265358979323846 / 180.0;
    struct Axes {
        glm::dvec3 east, north, up;
    };
    const auto axesAt = [&](const Geodetic& g) {
        const double lat = g.latDeg * kDeg, lon = g.lonDeg * kDeg;
        return Axes{glm::dvec3(-std::sin(lon), std::cos(lon), 0.0),
                    glm::dvec3(-std::sin(lat) * std::cos(lon), -std::sin(lat) * std::sin(lon), std::cos(lat)),
                    glm::dvec3(std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon), std::sin(lat))};
    };
    const Axes A = axesAt(a), B = axesAt(b);
    struct Expected {
        int id;
        glm::dvec3 eye, forward, up;
        double left, right, bottom, top, nearM;
    };
    const double p10 = 10.0 * kDeg;
    const Expected want[] = {
        {0, ecefFromGeodetic(a) + 10.0 * A.east + 2.0 * A.up, A.north, A.up, 25.0, 25.0, 17.33, 12.0, 0.7},
        {1, ecefFromGeodetic(b) + 5.0 * B.east, std::cos(p10) * B.east + std::sin(p10) * B.up,
         -std::sin(p10) * B.east + std::cos(p10) * B.up, 20.0, 30.0, 10.0, 15.0, 1.5},
    };
    double maxEyeM = 0, maxAxis = 0, maxDeg = 0, maxNearM = 0;
    long frames = 0, placedBoth = 0;
    o.snapshotObserver = [&](const scene::Snapshot& snap) {
        ++frames;
        if (snap.channelViews.size() != 2) return;
        ++placedBoth;
        for (std::size_t k = 0; k < 2; ++k) {
            const scene::ChannelView& v = snap.channelViews[k];
            const Expected& e = want[k];
            EXPECT_EQ(v.id, e.id);
            ASSERT_TRUE(v.camera && v.frustumGiven);
            const glm::dmat3& ecefFromEnu = snap.frame.ecefFromEnu;
            maxEyeM = std::max(maxEyeM, glm::length(v.camera->ecefM - e.eye));
            maxAxis = std::max(maxAxis, glm::length(ecefFromEnu * -v.camera->enuFromView[2] - e.forward));
            maxAxis = std::max(maxAxis, glm::length(ecefFromEnu * v.camera->enuFromView[1] - e.up));
            for (const auto& [got, sent] : {std::pair{v.leftDeg, e.left}, std::pair{v.rightDeg, e.right},
                                            std::pair{v.bottomDeg, e.bottom}, std::pair{v.topDeg, e.top}})
                maxDeg = std::max(maxDeg, std::abs(got - sent));
            maxNearM = std::max(maxNearM, std::abs(v.camera->nearM - e.nearM));
        }
    };
    const app::RunResult r = app::runScene(o);
    EXPECT_EQ(frames, 5);
    EXPECT_EQ(placedBoth, 5);
    EXPECT_LT(maxEyeM, 1e-6) << "metres";
    EXPECT_LT(maxAxis, 1e-9);
    EXPECT_LT(maxDeg, 1e-5) << "degrees";
    EXPECT_LT(maxNearM, 1e-6) << "metres";
    ASSERT_EQ(r.liveInputs.size(), 1U);
    const std::string& report = r.liveInputs[0].object;
    EXPECT_NE(report.find("channels placed by the host's views in 5 frames"), std::string::npos) << report;
    EXPECT_NE(report.find("host views with no channel drawn here: 5 (in 5 frames)"), std::string::npos) << report;
    std::filesystem::remove_all(dir);
}

// Synchronous mode (the spec's `sync`): each frame waits for a host frame newer than the last
// one drawn and shows the newest host frame's own state: the ownship exactly where that frame
// put it (within 1e-6 m: no interpolation, no render delay), and frames.csv's host_frame
// rising frame by frame. Frames before the host's first frame and after it stops wait
// 100 ms each and are counted (before the first, late).
TEST(RunListenCigi, SyncDrawsOneFramePerHostFrameAtTheNewestHostFramesState) {
    const auto dir = tempDir("run_sync");
    app::RunOptions o = smallRun(dir, 16);
    app::LiveInputs live({"cigi:udp:127.0.0.1:0,sync"});
    live.attach(o);
    EXPECT_FALSE(o.realtime) << "the host paces a synchronous run";
    ASSERT_TRUE(o.beforeFrame && o.hostFrame);
    constexpr std::uint32_t kHostFrames = 10;
    std::atomic<bool> hostDone{false};
    std::thread hostThread([&, port = live.cigiListener(0).port()] {
        LoopbackHost host(port);
        std::this_thread::sleep_for(std::chrono::milliseconds(250));  // the run waits first
        for (std::uint32_t f = 1; f <= kHostFrames; ++f) {
            Bytes d;
            d.igControl(f, f * 1667);
            const Geodetic g = ownshipAt(f);
            d.entity(0, g.latDeg, g.lonDeg, g.heightM, 0, 0, 45.0F);
            host.send(d.data);
            std::this_thread::sleep_for(std::chrono::milliseconds(30));
        }
        hostDone = true;
    });
    double worstM = 0;
    long shown = 0;
    o.snapshotObserver = [&](const scene::Snapshot& snap) {
        const std::int64_t h = live.hostFrameShown();
        if (h < 1) return;
        ++shown;
        const Geodetic g = ownshipAt(static_cast<std::uint32_t>(h));
        worstM = std::max(worstM, glm::length(snap.objects[0].pose.ecefM - ecefFromGeodetic(g)));
    };
    const app::RunResult r = app::runScene(o);
    hostThread.join();
    EXPECT_TRUE(hostDone);
    EXPECT_LT(worstM, 1e-6) << "metres: the newest host frame's own pose";
    ASSERT_EQ(r.records.size(), 16U);
    std::vector<std::int64_t> hostFrames;
    for (const auto& rec : r.records) hostFrames.push_back(rec.hostFrame);
    // Before the host: -1. Then each frame a newer host frame, to the last one sent; then
    // the last one again, late.
    std::size_t k = 0;
    while (k < hostFrames.size() && hostFrames[k] == -1) ++k;
    EXPECT_GE(k, 1U) << "frames before the host's first";
    ASSERT_LT(k, hostFrames.size());
    std::size_t rising = 0;
    for (std::size_t i = k + 1; i < hostFrames.size() && hostFrames[i] > hostFrames[i - 1]; ++i) ++rising;
    EXPECT_GE(rising + 1, 5U) << "a new host frame in each frame while the host sends";
    EXPECT_EQ(hostFrames.back(), kHostFrames);
    EXPECT_EQ(shown, static_cast<long>(hostFrames.size() - k));
    ASSERT_EQ(r.liveInputs.size(), 1U);
    const std::string& report = r.liveInputs[0].object;
    std::smatch m;
    ASSERT_TRUE(std::regex_search(report, m,
                                  std::regex("sync: host late ([0-9]+) frames .* before the first host "
                                             "frame ([0-9]+)")))
        << report;
    EXPECT_GE(std::stol(m[1].str()), 1) << report;  // after the host's last frame
    EXPECT_EQ(static_cast<std::size_t>(std::stol(m[2].str())), k) << report;
    // frames.csv has the column.
    std::ifstream csv(dir / "profile" / "frames.csv");
    std::string header;
    std::getline(csv, header);
    EXPECT_NE(header.find(",host_frame,wall_unix_us"), std::string::npos) << header;
    std::filesystem::remove_all(dir);
}

}  // namespace
