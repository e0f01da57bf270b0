// The CIGI IG session (sim/cigi_session.h): the entity table's life cycle and its bound,
// host time from timestamps and frame numbers (wraps, reordering, restarts), interpolation
// on the host's clock under arrival jitter, attach chains, Rate Control extrapolation, IG
// reset, and the environment and views, each driven by hand-built datagrams.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "cigi_bytes.h"
#include "sim/cigi_session.h"
#include "sim/geodesy.h"

namespace {

using namespace skylit::sim;
using namespace skylit::sim::cigi;
using skylit::test::cigi::Bytes;
namespace limits = skylit::limits;

constexpr std::int64_t kMs = 1'000'000;
constexpr std::int64_t kBaseNs = 1'700'000'000'000'000'000;  // a receive clock near 2023
constexpr std::uint32_t kTicksPerFrame = 1667;               // 60 Hz in 10 us ticks (16.67 ms)

const EntityPose* find(const std::vector<EntityPose>& poses, std::uint16_t id) {
    for (const auto& p : poses)
        if (p.entityId == id) return &p;
    return nullptr;
}

// One frame: IG Control then what `body` adds.
template <class Body>
std::vector<std::uint8_t> frame(std::uint32_t n, std::uint32_t ticks, Body body, bool timestampValid = true) {
    Bytes b;
    b.igControl(n, ticks, timestampValid);
    body(b);
    return b.data;
}

TEST(CigiSession, EntityLifeCycle) {
    Session s;
    s.ingest(frame(1, 0,
                   [](Bytes& b) {
                       b.entity(0, 47, 8, 500);
                       b.entity(5, 47.1, 8, 900);
                       b.entity(9, 1, 1, 1, 0, 0, 0, 0);
                   }),
             kBaseNs);
    EXPECT_TRUE(s.hasEntity(0));
    EXPECT_TRUE(s.hasEntity(5));
    EXPECT_FALSE(s.hasEntity(9));  // Inactive for an unknown id creates nothing
    EXPECT_EQ(s.stats().entitiesCreated, 2);
    // Inactive hides but keeps; Active shows again.
    s.ingest(frame(2, kTicksPerFrame, [](Bytes& b) { b.entity(5, 47.1, 8, 900, 0, 0, 0, 0); }), kBaseNs + 17 * kMs);
    EXPECT_TRUE(s.hasEntity(5));
    auto poses = s.sample(kBaseNs + 200 * kMs);
    EXPECT_TRUE(find(poses, 0));
    EXPECT_FALSE(find(poses, 5));
    s.ingest(frame(3, 2 * kTicksPerFrame, [](Bytes& b) { b.entity(5, 47.1, 8, 900); }), kBaseNs + 34 * kMs);
    EXPECT_TRUE(find(s.sample(kBaseNs + 200 * kMs), 5));
    // Destroyed removes it and what is attached to it, at any depth.
    s.ingest(frame(4, 3 * kTicksPerFrame,
                   [](Bytes& b) {
                       b.entity(6, 10, 0, 0, 0, 0, 0, 1, true, 5);
                       b.entity(7, 0, 3, 0, 0, 0, 0, 1, true, 6);
                   }),
             kBaseNs + 50 * kMs);
    EXPECT_EQ(s.entityCount(), 4U);
    s.ingest(frame(5, 4 * kTicksPerFrame, [](Bytes& b) { b.entity(5, 0, 0, 0, 0, 0, 0, 2); }), kBaseNs + 67 * kMs);
    EXPECT_EQ(s.entityCount(), 1U);
    EXPECT_TRUE(s.hasEntity(0));
    EXPECT_EQ(s.stats().entitiesRemoved, 3);
}

TEST(CigiSession, TableIsBoundedAndRefusalsCounted) {
    SessionOptions o;
    o.maxEntities = 3;
    Session s(o);
    s.ingest(frame(1, 0,
                   [](Bytes& b) {
                       for (std::uint16_t id = 100; id < 110; ++id) b.entity(id, 1, 2, 3);
                   }),
             kBaseNs);
    EXPECT_EQ(s.entityCount(), 3U);
    EXPECT_EQ(s.counters().count(Drop::TableFull), 7);
    // A hostile host naming every id cannot grow the default table past its limit either.
    Session d;
    for (std::uint32_t f = 0; f < 70; ++f) {
        d.ingest(frame(f + 1, f * kTicksPerFrame,
                       [f](Bytes& b) {
                           for (std::uint32_t k = 0; k < 1000; ++k)
                               b.entity(static_cast<std::uint16_t>(f * 1000 + k), 1, 2, 3);
                       }),
                 kBaseNs + f * 17 * kMs);
    }
    EXPECT_EQ(d.entityCount(), limits::kMaxCigiEntities);
    EXPECT_EQ(d.counters().count(Drop::TableFull), 65536 - static_cast<long>(limits::kMaxCigiEntities) + 368);
}

// The track of the interpolation test: north along a meridian at 250 m/s, climbing 5 m/s.
Geodetic trackAt(double tS) {
    const double metresPerDegLat = 111'200.0;  // near 47 N; only the test's own track
    return Geodetic{47.0 + 250.0 * tS / metresPerDegLat, 8.0, 1000.0 + 5.0 * tS};
}

TEST(CigiSession, InterpolatesOnTheHostClockDespiteArrivalJitter) {
    Session s;
    std::mt19937 rng(3);
    std::uniform_int_distribution<int> jitterUs(0, 4000);
    const std::int64_t latencyNs = 2 * kMs;  // the fastest arrival; the test's offset
    for (std::uint32_t f = 0; f < 120; ++f) {
        const std::uint32_t ticks = f * kTicksPerFrame;
        const double tS = static_cast<double>(ticks) * 1e-5;
        const Geodetic g = trackAt(tS);
        const std::int64_t jitter = f % 20 == 0 ? 0 : jitterUs(rng) * 1000;  // some frames on time
        s.ingest(frame(f + 1, ticks, [&](Bytes& b) { b.entity(1, g.latDeg, g.lonDeg, g.heightM, 0, 3.0F, 0); }),
                 static_cast<std::int64_t>(ticks) * kTimestampTickNs + kBaseNs + latencyNs + jitter);
    }
    // Render instants between the knots, on the receive clock.
    double worstM = 0;
    for (int k = 0; k < 40; ++k) {
        const std::int64_t renderNs = kBaseNs + latencyNs + 1800 * kMs + k * 3 * kMs + kMs;
        const auto poses = s.sample(renderNs);
        const EntityPose* p = find(poses, 1);
        ASSERT_TRUE(p);
        EXPECT_EQ(p->mode, LivePoseMode::Interpolated);
        EXPECT_NEAR(p->addedLatencyS, 0.050, 1e-9);  // the render delay, on the host's clock
        const double hostS = static_cast<double>(p->stateNs - kBaseNs - latencyNs) * 1e-9;
        worstM = std::max(worstM, glm::length(p->ecefM - ecefFromGeodetic(trackAt(hostS))));
        EXPECT_NEAR(p->nedFromBodyHpr.pitchDeg, 3.0, 1e-6);
    }
    EXPECT_LT(worstM, 1e-3) << "metres";  // jitter (up to 4 ms = 1 m at 250 m/s) does not enter
}

// The synchronous IG's instants: newestFrameRenderNs samples the newest host frame's knot
// itself (exact: the pose sent, within 1e-6 m), and hostFrameShownAt names the host frame at
// or before the instant sampled (render time less the render delay, on the host clock).
TEST(CigiSession, TheNewestFramesRenderInstantAndTheHostFrameShown) {
    Session s;
    EXPECT_FALSE(s.newestFrameRenderNs());
    EXPECT_FALSE(s.hostFrameShownAt(kBaseNs));
    const std::int64_t latencyNs = 3 * kMs;
    for (std::uint32_t f = 0; f < 10; ++f) {
        const std::uint32_t ticks = f * kTicksPerFrame;
        const Geodetic g = trackAt(static_cast<double>(ticks) * 1e-5);
        s.ingest(frame(100 + f, ticks, [&](Bytes& b) { b.entity(1, g.latDeg, g.lonDeg, g.heightM); }),
                 static_cast<std::int64_t>(ticks) * kTimestampTickNs + kBaseNs + latencyNs);
    }
    const std::int64_t newestHostNs = 9LL * kTicksPerFrame * kTimestampTickNs;
    const auto at = s.newestFrameRenderNs();
    ASSERT_TRUE(at);
    EXPECT_EQ(*at, kBaseNs + latencyNs + newestHostNs + s.options().renderDelayNs);
    EXPECT_EQ(s.hostFrameShownAt(*at), std::optional<std::uint32_t>(109));
    const auto poses = s.sample(*at);
    ASSERT_EQ(poses.size(), 1U);
    EXPECT_LT(glm::length(poses[0].ecefM - ecefFromGeodetic(trackAt(9.0 * kTicksPerFrame * 1e-5))), 1e-6) << "metres";
    // 1 ns before the newest knot's instant the frame before it is shown; so on down to the
    // first frame, and before it none.
    EXPECT_EQ(s.hostFrameShownAt(*at - 1), std::optional<std::uint32_t>(108));
    const std::int64_t firstAt = kBaseNs + latencyNs + s.options().renderDelayNs;
    EXPECT_EQ(s.hostFrameShownAt(firstAt), std::optional<std::uint32_t>(100));
    EXPECT_FALSE(s.hostFrameShownAt(firstAt - 1));
}

TEST(CigiSession, FrameNumbersAtTheAssumedRateWhenNoTimestamp) {
    SessionOptions o;
    o.assumedHostRateHz = 50.0;
    Session s(o);
    std::vector<std::int64_t> stamps;
    s.onHostFrame = [&](const IgControl&, std::int64_t frameNs, std::span<const EntityPose> poses) {
        stamps.push_back(frameNs);
        EXPECT_EQ(poses.size(), 1U);
    };
    for (std::uint32_t f = 100; f < 110; ++f)
        s.ingest(frame(
                     f, 0, [](Bytes& b) { b.entity(0, 1, 2, 3); }, false),
                 kBaseNs + (f - 100) * 20 * kMs);
    ASSERT_EQ(stamps.size(), 10U);
    for (std::size_t k = 1; k < stamps.size(); ++k) EXPECT_EQ(stamps[k] - stamps[k - 1], 20 * kMs);
}

TEST(CigiSession, LateFramesAreDroppedAndAStepBackRestarts) {
    Session s;
    const auto at = [](std::uint32_t f) {
        return frame(f, f * kTicksPerFrame, [](Bytes& b) { b.entity(3, 1, 2, 3); });
    };
    s.ingest(at(100), kBaseNs);
    s.ingest(at(102), kBaseNs + 34 * kMs);
    s.ingest(at(101), kBaseNs + 35 * kMs);  // overtaken
    s.ingest(at(102), kBaseNs + 36 * kMs);  // repeated
    EXPECT_EQ(s.counters().count(Drop::Late), 2);
    EXPECT_EQ(s.stats().hostFrames, 2);
    EXPECT_EQ(s.stats().restarts, 0);
    // Two seconds back: the host restarted; the session starts afresh with this frame.
    s.ingest(frame(1, 0, [](Bytes& b) { b.entity(4, 1, 2, 3); }), kBaseNs + 50 * kMs);
    EXPECT_EQ(s.stats().restarts, 1);
    EXPECT_FALSE(s.hasEntity(3));
    EXPECT_TRUE(s.hasEntity(4));
}

TEST(CigiSession, TimestampWrapIsNoRestart) {
    Session s;
    std::vector<std::int64_t> stamps;
    s.onHostFrame = [&](const IgControl&, std::int64_t frameNs, std::span<const EntityPose>) {
        stamps.push_back(frameNs);
    };
    std::uint32_t ticks = 0xFFFFFFFFU - 2 * kTicksPerFrame;
    for (int f = 0; f < 5; ++f, ticks += kTicksPerFrame)
        s.ingest(frame(static_cast<std::uint32_t>(f + 1), ticks, [](Bytes& b) { b.entity(0, 1, 2, 3); }),
                 kBaseNs + f * 16670 * 1000);
    EXPECT_EQ(s.stats().restarts, 0);
    EXPECT_EQ(s.counters().count(Drop::Late), 0);
    ASSERT_EQ(stamps.size(), 5U);
    for (std::size_t k = 1; k < stamps.size(); ++k) EXPECT_EQ(stamps[k] - stamps[k - 1], kTicksPerFrame * 10'000);
}

TEST(CigiSession, AttachedEntityFollowsItsParentsBodyFrame) {
    Session s;
    // Parent heading east (yaw 90); child 10 m ahead, 2 m right, 1 m below, yawed 90 more.
    s.ingest(frame(1, 0,
                   [](Bytes& b) {
                       b.entity(1, 0.0, 0.0, 1000.0, 0, 0, 90.0F);
                       b.entity(2, 10.0, 2.0, 1.0, 0, 0, 90.0F, 1, true, 1);
                   }),
             kBaseNs);
    const auto poses = s.sample(kBaseNs + 100 * kMs);
    const EntityPose* parent = find(poses, 1);
    const EntityPose* child = find(poses, 2);
    ASSERT_TRUE(parent && child);
    EXPECT_TRUE(child->attached);
    EXPECT_EQ(child->parentId, 1);
    // At lat 0, lon 0: east is +y in ECEF, south is -z, down is -x.
    const glm::dvec3 d = child->ecefM - parent->ecefM;
    EXPECT_NEAR(d.y, 10.0, 1e-6);
    EXPECT_NEAR(d.z, -2.0, 1e-6);
    EXPECT_NEAR(d.x, -1.0, 1e-6);
    EXPECT_NEAR(child->nedFromBodyHpr.headingDeg, 180.0, 1e-6);
}

TEST(CigiSession, BrokenAttachChainsAreNotDrawn) {
    Session s;
    s.ingest(frame(1, 0,
                   [](Bytes& b) {
                       b.entity(1, 1, 0, 0, 0, 0, 0, 1, true, 2);  // 1 -> 2 -> 1: a cycle
                       b.entity(2, 1, 0, 0, 0, 0, 0, 1, true, 1);
                       b.entity(3, 1, 0, 0, 0, 0, 0, 1, true, 99);  // no such parent
                       b.entity(4, 10, 20, 30);
                   }),
             kBaseNs);
    const auto poses = s.sample(kBaseNs + 100 * kMs);
    ASSERT_EQ(poses.size(), 1U);
    EXPECT_EQ(poses[0].entityId, 4);
    EXPECT_EQ(s.stats().attachBroken, 3);
}

TEST(CigiSession, RateControlExtendsTheExtrapolation) {
    Session s;
    // Two entities at rest, then only rates for entity 1 (north 100 m/s, yaw 10 deg/s).
    for (std::uint32_t f = 0; f < 3; ++f)
        s.ingest(frame(f + 1, f * kTicksPerFrame,
                       [&](Bytes& b) {
                           b.entity(1, 10, 20, 1000);
                           b.entity(2, 10, 21, 1000);
                           if (f == 2) b.rate(1, 100.0F, 0, 0, 0, 0, 10.0F);
                       }),
                 kBaseNs + f * 16670 * 1000);
    const std::int64_t lastNs = kBaseNs + 2 * 16670 * 1000;
    // One second past the last knot (plus the render delay): 1 moves on, 2 is held.
    const auto poses = s.sample(lastNs + 1050 * kMs);
    const EntityPose* moving = find(poses, 1);
    const EntityPose* still = find(poses, 2);
    ASSERT_TRUE(moving && still);
    EXPECT_EQ(moving->mode, LivePoseMode::Extrapolated);
    EXPECT_EQ(still->mode, LivePoseMode::Held);
    const glm::dvec3 start = ecefFromGeodetic(Geodetic{10, 20, 1000});
    EXPECT_NEAR(glm::length(moving->ecefM - start), 100.0, 0.01);  // 1 s at 100 m/s, metres
    EXPECT_GT(moving->position.latDeg, 10.0);
    EXPECT_NEAR(moving->nedFromBodyHpr.headingDeg, 10.0, 1e-6);
    // Past the rate horizon it holds too.
    const auto later = s.sample(lastNs + 5000 * kMs);
    EXPECT_EQ(find(later, 1)->mode, LivePoseMode::Held);
    // Rates of articulated parts are counted, not applied.
    s.ingest(frame(4, 3 * kTicksPerFrame,
                   [](Bytes& b) {
                       const std::size_t p = b.rate(2, 5, 0, 0);
                       b.u8(p + 5, 0x01);
                   }),
             lastNs + 17 * kMs);
    EXPECT_EQ(s.stats().articulatedRates, 1);
}

TEST(CigiSession, StandbyRemovesAllButTheOwnship) {
    Session s;
    s.ingest(frame(1, 0,
                   [](Bytes& b) {
                       b.entity(0, 1, 2, 3);
                       b.entity(8, 1, 2, 3);
                   }),
             kBaseNs);
    Bytes b;
    b.igControl(2, kTicksPerFrame, true, 0);
    b.entity(9, 1, 2, 3);  // ignored in Standby
    s.ingest(b.data, kBaseNs + 17 * kMs);
    EXPECT_EQ(s.entityCount(), 1U);
    EXPECT_TRUE(s.hasEntity(0));
    EXPECT_EQ(s.stats().resets, 1);
}

TEST(CigiSession, EnvironmentAndViews) {
    Session s;
    s.ingest(frame(1, 0,
                   [](Bytes& b) {
                       b.celestial(14, 30, 3152025);
                       b.atmosphere(12000.0F);
                       std::size_t p = b.packet(21, 32);  // view 4 in group 2, near and far
                       b.u16(p + 2, 4);
                       b.u8(p + 4, 2);
                       b.u8(p + 5, 0x03);
                       b.f32(p + 8, 1.0F);
                       b.f32(p + 12, 5000.0F);
                       p = b.packet(16, 32);  // group 2: every view in it, yaw only
                       b.u8(p + 4, 2);
                       b.u8(p + 5, 0x20);
                       b.u16(p + 6, 0);
                       b.f32(p + 28, 30.0F);
                   }),
             kBaseNs);
    ASSERT_TRUE(s.celestial());
    EXPECT_EQ(s.celestial()->hour, 14);
    EXPECT_EQ(s.celestial()->year, 2025);
    ASSERT_TRUE(s.atmosphere());
    EXPECT_EQ(s.atmosphere()->visibilityM, 12000.0F);
    ASSERT_EQ(s.views().size(), 1U);
    const View& v = s.views().at(4);
    ASSERT_TRUE(v.definition && v.control);
    EXPECT_EQ(v.definition->farM, 5000.0F);
    EXPECT_TRUE(v.control->yawEnabled);
    EXPECT_EQ(v.control->yawDeg, 30.0F);
    // A later definition enabling only far keeps near.
    s.ingest(frame(2, kTicksPerFrame,
                   [](Bytes& b) {
                       const std::size_t p = b.packet(21, 32);
                       b.u16(p + 2, 4);
                       b.u8(p + 4, 2);
                       b.u8(p + 5, 0x02);
                       b.f32(p + 12, 8000.0F);
                   }),
             kBaseNs + 17 * kMs);
    EXPECT_EQ(s.views().at(4).definition->nearM, 1.0F);
    EXPECT_EQ(s.views().at(4).definition->farM, 8000.0F);
    // The view table is bounded.
    SessionOptions o;
    o.maxViews = 2;
    Session t(o);
    t.ingest(frame(1, 0,
                   [](Bytes& b) {
                       for (std::uint16_t id = 0; id < 5; ++id) {
                           const std::size_t p = b.packet(21, 32);
                           b.u16(p + 2, id);
                       }
                   }),
             kBaseNs);
    EXPECT_EQ(t.views().size(), 2U);
    EXPECT_EQ(t.counters().count(Drop::TableFull), 3);
}

TEST(CigiSession, OneHostFrameCallbackPerFrameWithEveryDrawnEntity) {
    Session s;
    std::vector<std::size_t> sizes;
    s.onHostFrame = [&](const IgControl& ig, std::int64_t, std::span<const EntityPose> poses) {
        sizes.push_back(poses.size());
        if (ig.hostFrame == 2) {
            // Entity 1 was not sent in frame 2: its pose is the ring's at this frame's time.
            ASSERT_EQ(poses.size(), 2U);
            EXPECT_EQ(poses[0].entityId, 1);
            EXPECT_NEAR(poses[0].position.latDeg, 10.0, 1e-9);
        }
    };
    s.ingest(frame(1, 0, [](Bytes& b) { b.entity(1, 10, 20, 30); }), kBaseNs);
    s.ingest(frame(2, kTicksPerFrame, [](Bytes& b) { b.entity(2, 11, 20, 30); }), kBaseNs + 17 * kMs);
    s.ingest(std::vector<std::uint8_t>{1, 2, 3}, kBaseNs + 20 * kMs);  // a bad datagram: no frame
    EXPECT_EQ(sizes, (std::vector<std::size_t>{1, 2}));
}

}  // namespace
