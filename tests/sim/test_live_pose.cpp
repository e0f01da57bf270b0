// The live pose buffer (sim/live_pose.h) driven with chosen receive times, no sockets: a
// real recording (the fighter d01 of the DCS ACMI file in tests/data, with recorded attitude)
// replayed as 60 Hz FGNetFDM packets with loss, reordering and duplicates; the poses read
// back at render instants against the recording itself; extrapolation, hold, the early
// case and the memory bound; the stream restarting after a reset, a reposition, a rewind of
// sim time or a forged packet before it (the bug where one such packet made every later
// packet late).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <memory>
#include <random>
#include <vector>

#include "net_fdm_test_util.h"
#include "sim/input_limits.h"
#include "sim/live_pose.h"

namespace {

using namespace skylit::sim;
using skylit::testing::angleBetweenDeg;
using skylit::testing::netFdmFromState;
namespace limits = skylit::limits;

constexpr std::int64_t kStepNs = 16'666'667;  // 60 Hz, as fgfs --native-fdm=...,60,...
constexpr std::int64_t kLinkNs = 3'000'000;

double seconds(std::int64_t ns) {
    return static_cast<double>(ns) * 1e-9;
}  // a constant network delay; it adds to the latency

struct Replay {
    std::unique_ptr<TrajectoryInterpolator> interp;
    Instant t0;
    std::vector<NetFdm> packets;  // packet k is the state at t0 + k steps
    Replay() {
        interp = std::make_unique<TrajectoryInterpolator>(skylit::testing::recordedFighter());
        t0 = interp->start().plusSeconds(60.0);  // a minute in: airborne and manoeuvring
        for (std::uint32_t k = 0; k < 600; ++k) packets.push_back(netFdmFromState(truth(k * kStepNs), k));
    }
    // The recording at the instant a receive stamp of `ns` (from packet 0's send) stands for.
    TrajectoryState truth(std::int64_t ns) const { return *interp->at(t0.plusNanoseconds(ns)); }
};

const Replay& replay() {
    static const Replay r;
    return r;
}

TEST(LivePose, ReplayWithLossReorderAndDuplicatesMatchesTheRecording) {
    const Replay& r = replay();
    LivePoseBuffer buf;
    struct Arrival {
        std::size_t k;
        std::int64_t atNs;
    };
    std::vector<Arrival> arrivals;
    long lost = 0, delayed = 0, dups = 0, overtaken = 0;
    for (std::size_t k = 0; k < r.packets.size(); ++k) {
        const std::int64_t onTime = static_cast<std::int64_t>(k) * kStepNs + kLinkNs;
        if (k % 13 == 5) {  // lost
            ++lost;
            continue;
        }
        if (k % 17 == 3) {  // delayed past its successor: arrives out of order
            ++delayed;
            overtaken += (k + 1) % 13 != 5;  // its successor, when not lost, arrives first
            arrivals.push_back({k, onTime + kStepNs + 2'000'000});
            continue;
        }
        arrivals.push_back({k, onTime});
        if (k % 7 == 0) {  // duplicated on the way
            ++dups;
            arrivals.push_back({k, onTime + 500'000});
        }
    }
    std::stable_sort(arrivals.begin(), arrivals.end(),
                     [](const Arrival& a, const Arrival& b) { return a.atNs < b.atNs; });

    double maxPosM = 0, maxAttDeg = 0;
    long counted[kNetFdmDropKinds] = {};
    std::size_t next = 0;
    const std::int64_t endNs = static_cast<std::int64_t>(r.packets.size() - 1) * kStepNs;
    long interpolated = 0;
    // Render at 90 Hz (not a multiple of 60, so instants fall anywhere between packets).
    for (std::int64_t render = 200'000'000; render < endNs; render += 11'111'111) {
        while (next < arrivals.size() && arrivals[next].atNs <= render) {
            if (auto d = buf.push(r.packets[arrivals[next].k], arrivals[next].atNs)) ++counted[static_cast<int>(*d)];
            ++next;
        }
        const auto pose = buf.sample(render);
        ASSERT_TRUE(pose);
        EXPECT_EQ(pose->mode, LivePoseMode::Interpolated) << render;
        interpolated += pose->mode == LivePoseMode::Interpolated;
        EXPECT_NEAR(pose->addedLatencyS, kLiveRenderDelayNs * 1e-9, 1e-9);
        const TrajectoryState want = r.truth(render - kLiveRenderDelayNs - kLinkNs);
        maxPosM = std::max(maxPosM, glm::length(pose->ecefM - want.ecefM));
        maxAttDeg = std::max(maxAttDeg, angleBetweenDeg(pose->ecefFromBody, want.ecefFromBody));
    }
    while (next < arrivals.size()) {  // the tail, for the counts
        if (auto d = buf.push(r.packets[arrivals[next].k], arrivals[next].atNs)) ++counted[static_cast<int>(*d)];
        ++next;
    }
    std::printf("replay: %ld lost, %ld delayed, %ld duplicated; %ld interpolated frames; max error %.4f m, %.5f deg\n",
                lost, delayed, dups, interpolated, maxPosM, maxAttDeg);
    // Every overtaken packet is seen as late and every duplicate as a duplicate; a delayed
    // packet whose successor was lost is still in order, and is placed by its motion.
    EXPECT_GT(overtaken, 0);
    EXPECT_LT(overtaken, delayed);
    EXPECT_EQ(counted[static_cast<int>(NetFdmDrop::Late)], overtaken);
    EXPECT_EQ(counted[static_cast<int>(NetFdmDrop::Duplicate)], dups);
    // Tolerances: 0.05 m and 0.05 deg. A pose one packet off in time would be about 4 m off
    // (the aircraft flies at about 250 m/s here); float angles on the wire are 2e-5 deg.
    EXPECT_LT(maxPosM, 0.05);
    EXPECT_LT(maxAttDeg, 0.05);
}

// A sender whose sim time runs at 0.8 of the wall clock (a simulator falling behind), with
// +-2 ms of arrival jitter: the timeline must follow the arrivals, not the motion, so the
// render instant stays between packets (a timeline built from the motion alone would fall
// 4 ms further behind per packet and end in extrapolation and hold).
TEST(LivePose, ASlowSenderIsFollowedOnTheArrivalClock) {
    const Replay& r = replay();
    LivePoseBuffer buf;
    std::mt19937 rng(3);
    std::uniform_int_distribution<std::int64_t> jitter(-2'000'000, 2'000'000);
    const std::int64_t wallStepNs = kStepNs * 5 / 4;
    std::vector<std::int64_t> arrivalNs;
    for (std::int64_t k = 0; k < 450; ++k)
        arrivalNs.push_back(std::max(arrivalNs.empty() ? 0 : arrivalNs.back() + 1, k * wallStepNs + jitter(rng)));
    std::size_t next = 0;
    long shown = 0, interpolated = 0;
    double maxLagS = 0;
    for (std::int64_t render = 0; render < 400 * wallStepNs; render += 11'111'111) {
        while (next < arrivalNs.size() && arrivalNs[next] <= render) {
            ASSERT_FALSE(buf.push(r.packets[next], arrivalNs[next]));
            ++next;
        }
        if (render < 200'000'000) continue;
        const auto pose = buf.sample(render);
        ASSERT_TRUE(pose);
        ++shown;
        interpolated += pose->mode == LivePoseMode::Interpolated;
        maxLagS = std::max(maxLagS, seconds(buf.packets().back().receiveNs - buf.packets().back().senderNs));
    }
    std::printf("slow sender: %ld of %ld frames interpolated, timeline at most %.1f ms behind the arrivals\n",
                interpolated, shown, maxLagS * 1e3);
    EXPECT_EQ(interpolated, shown);
    // A packet placed by its motion lags its arrival; runs of late arrivals add up (21 ms
    // measured with this jitter), and the render delay must cover it.
    EXPECT_LE(maxLagS, kLiveRenderDelayNs * 0.5e-9);
}

TEST(LivePose, ExtrapolatesWithVelocityForABoundedHorizonThenHolds) {
    const Replay& r = replay();
    LivePoseBuffer buf;
    for (std::size_t k = 0; k <= 30; ++k) ASSERT_FALSE(buf.push(r.packets[k], static_cast<std::int64_t>(k) * kStepNs));
    const std::int64_t newest = 30 * kStepNs;
    const LivePacket last = skylit::testing::truthOf(r.packets[30]);

    const auto ex = buf.sample(newest + kLiveRenderDelayNs + 100'000'000);  // 100 ms past the newest
    ASSERT_TRUE(ex);
    EXPECT_EQ(ex->mode, LivePoseMode::Extrapolated);
    EXPECT_LT(glm::length(ex->ecefM - (last.ecefM + last.ecefVelocityMps * 0.1)), 1e-6);
    EXPECT_NEAR(ex->addedLatencyS, kLiveRenderDelayNs * 1e-9, 1e-9);
    // Against the recording, the straight line is off by about a t^2 / 2 at 100 ms.
    EXPECT_LT(glm::length(ex->ecefM - r.truth(newest + 100'000'000).ecefM), 2.0);

    const auto held = buf.sample(newest + kLiveRenderDelayNs + 700'000'000);
    ASSERT_TRUE(held);
    EXPECT_EQ(held->mode, LivePoseMode::Held);
    EXPECT_LT(glm::length(held->ecefM - (last.ecefM + last.ecefVelocityMps * (kLiveMaxExtrapolationNs * 1e-9))), 1e-9);
    // Held: the pose stands for the horizon past the newest packet, and the latency says so.
    EXPECT_EQ(held->stateNs, newest + kLiveMaxExtrapolationNs);
    EXPECT_NEAR(held->addedLatencyS, (kLiveRenderDelayNs + 700'000'000 - kLiveMaxExtrapolationNs) * 1e-9, 1e-9);
    EXPECT_LT(angleBetweenDeg(held->ecefFromBody, last.ecefFromBody), 1e-9);
    EXPECT_EQ(buf.stats().extrapolated, 1);
    EXPECT_EQ(buf.stats().held, 1);
}

TEST(LivePose, BeforeTheFirstPacketNothingThenTheOldestHeld) {
    const Replay& r = replay();
    LivePoseBuffer buf;
    EXPECT_FALSE(buf.sample(0));
    ASSERT_FALSE(buf.push(r.packets[0], 1'000'000'000));
    ASSERT_FALSE(buf.push(r.packets[1], 1'000'000'000 + kStepNs));
    const auto early = buf.sample(1'000'000'000 + 10'000'000);  // render delay not yet elapsed
    ASSERT_TRUE(early);
    EXPECT_EQ(early->mode, LivePoseMode::Early);
    EXPECT_LT(glm::length(early->ecefM - skylit::testing::truthOf(r.packets[0]).ecefM), 1e-9);
    EXPECT_EQ(buf.stats().empty, 1);
    EXPECT_EQ(buf.stats().early, 1);
}

TEST(LivePose, StampsGoingBackAndSameBytesAreRejected) {
    const Replay& r = replay();
    LivePoseBuffer buf;
    ASSERT_FALSE(buf.push(r.packets[10], 100));
    EXPECT_EQ(buf.push(r.packets[11], 99), NetFdmDrop::Late);        // receive clock went back
    EXPECT_EQ(buf.push(r.packets[10], 200), NetFdmDrop::Duplicate);  // same bytes
    EXPECT_EQ(buf.push(r.packets[9], 300), NetFdmDrop::Late);        // behind along the track
    EXPECT_FALSE(buf.push(r.packets[11], 400));
    EXPECT_EQ(buf.size(), 2u);
}

TEST(LivePose, MemoryIsBoundedWhateverTheSenderDoes) {
    const Replay& r = replay();
    LivePoseOptions opt;
    opt.capacity = 16;
    LivePoseBuffer buf(opt);
    for (std::size_t k = 0; k < r.packets.size(); ++k)
        (void)buf.push(r.packets[k], static_cast<std::int64_t>(k) * 1000);
    EXPECT_EQ(buf.size(), 16u);
    EXPECT_EQ(buf.packets().front().receiveNs, static_cast<std::int64_t>(r.packets.size() - 16) * 1000);
}

// The restart cases replay the recording for 3322 packets at 60 Hz (55 s, the length of
// the stream in the report of the bug), each on time, and count the real packets accepted.
constexpr std::size_t kLongPackets = 3322;

struct LongReplay {
    std::unique_ptr<TrajectoryInterpolator> interp;
    Instant t0;
    LongReplay() {
        interp = std::make_unique<TrajectoryInterpolator>(skylit::testing::recordedFighter());
        t0 = interp->start().plusSeconds(60.0);
    }
    // The packet sent as the serial-th of the stream (cur_time from the serial: the sim
    // clock runs on) for the recording at `step` 60 Hz steps after t0.
    NetFdm packet(std::int64_t step, std::uint32_t serial) const {
        return netFdmFromState(*interp->at(t0.plusNanoseconds(step * kStepNs)), serial);
    }
};

const LongReplay& longReplay() {
    static const LongReplay r;
    return r;
}

// What a stream did: real packets accepted of those sent, the drops, and whether the pose
// at the newest packet is that packet's (the buffer follows the real stream at the end).
struct StreamOutcome {
    long sent = 0, accepted = 0;
    long drops[kNetFdmDropKinds] = {};
    long restarts = 0;
    double endErrorM = 0;
    double acceptedShare() const { return static_cast<double>(accepted) / static_cast<double>(sent); }
};

// Pushes the real stream (step(k) for k in [0, kLongPackets)), packet k at k 60 Hz steps
// after `startNs`, into `buf` (which may hold forged packets already).
template <class StepOf>
StreamOutcome pushRealStream(LivePoseBuffer& buf, std::int64_t startNs, StepOf stepOf) {
    const LongReplay& r = longReplay();
    StreamOutcome out;
    NetFdm last;
    for (std::size_t k = 0; k < kLongPackets; ++k) {
        last = r.packet(stepOf(static_cast<std::int64_t>(k)), static_cast<std::uint32_t>(k));
        ++out.sent;
        if (const auto d = buf.push(last, startNs + static_cast<std::int64_t>(k) * kStepNs))
            ++out.drops[static_cast<int>(*d)];
        else ++out.accepted;
    }
    out.restarts = buf.restarts();
    const auto pose = buf.peek(buf.packets().back().senderNs + kLiveRenderDelayNs);
    out.endErrorM = glm::length(pose->ecefM - skylit::testing::truthOf(last).ecefM);
    return out;
}

void printOutcome(const char* what, const StreamOutcome& o) {
    std::printf("%s: %ld of %ld real packets accepted (%.2f %%), late %ld, jump %ld, restarts %ld\n", what, o.accepted,
                o.sent, 100.0 * o.acceptedShare(), o.drops[static_cast<int>(NetFdmDrop::Late)],
                o.drops[static_cast<int>(NetFdmDrop::Jump)], o.restarts);
}

// The bug as reported: one forged packet 200 km up, climbing fast, before the real stream
// (from the same sender, so no sender check can stop it). The real stream is a jump from
// it; the second real packet confirms the new track, and the stream restarts.
TEST(LivePose, ASpoofedPacketBeforeTheStreamDoesNotMakeTheStreamLate) {
    LivePoseBuffer buf;
    NetFdm spoof = longReplay().packet(0, 999'999);
    spoof.altitude = 200'000.0;
    spoof.v_down = -20'000.0f;  // ft/s: climbing at 6 km/s
    ASSERT_FALSE(buf.push(spoof, 0));
    const StreamOutcome o = pushRealStream(buf, kStepNs, [](std::int64_t k) { return k; });
    printOutcome("spoofed packet 200 km up first", o);
    EXPECT_GE(o.acceptedShare(), 0.95);
    EXPECT_EQ(o.accepted, o.sent - 1);  // the first real packet is the unconfirmed jump
    EXPECT_EQ(o.restarts, 1);
    EXPECT_LT(o.endErrorM, 1e-3);  // m: the pose is the real stream's
}

// A forged packet close by (400 m ahead along the track, within the jump slack): no jump,
// so the real packets are late behind it; after the late run the stream restarts.
TEST(LivePose, ASpoofedPacketJustAheadEndsInALateRunRestart) {
    LivePoseBuffer buf;
    const LongReplay& r = longReplay();
    // 1.6 s ahead (about 400 m), its sim clock too (a cur_time far ahead would be a jump).
    NetFdm spoof = r.packet(96, 96);
    spoof.visibility = -1.0f;  // not the bytes of real packet 96
    ASSERT_LT(glm::length(skylit::testing::truthOf(spoof).ecefM - skylit::testing::truthOf(r.packet(0, 0)).ecefM),
              limits::kLiveJumpSlackM);
    ASSERT_FALSE(buf.push(spoof, 0));
    const StreamOutcome o = pushRealStream(buf, kStepNs, [](std::int64_t k) { return k; });
    printOutcome("spoofed packet 400 m ahead first", o);
    EXPECT_GE(o.acceptedShare(), 0.95);
    EXPECT_EQ(o.restarts, 1);
    // The run lasts kLiveLateRunRestartS (0.25 s: 15 packets at 60 Hz), then one more.
    EXPECT_EQ(o.drops[static_cast<int>(NetFdmDrop::Late)], 15);
    EXPECT_LT(o.endErrorM, 1e-3);
}

// A FlightGear reset half-way: the aircraft is back where the stream began (about 6 km
// behind), the sim clock runs on.
TEST(LivePose, AResetToTheStartRestartsTheStream) {
    LivePoseBuffer buf;
    const std::int64_t resetAt = 1500;
    const LongReplay& r = longReplay();
    ASSERT_GT(glm::length(skylit::testing::truthOf(r.packet(0, 0)).ecefM -
                          skylit::testing::truthOf(r.packet(resetAt, 0)).ecefM),
              limits::kLiveJumpSlackM + limits::kMaxPlausibleSpeedMps * 1.0 / 60);
    const StreamOutcome o = pushRealStream(buf, 0, [&](std::int64_t k) { return k < resetAt ? k : k - resetAt; });
    printOutcome("reset to the start", o);
    EXPECT_GE(o.acceptedShare(), 0.95);
    EXPECT_EQ(o.restarts, 1);
    EXPECT_EQ(o.drops[static_cast<int>(NetFdmDrop::Jump)], 1);
    EXPECT_LT(o.endErrorM, 1e-3);
}

// A reposition a few hundred metres behind (2 s back along the track, within the jump
// slack): the stream is late from there on, until the late run restarts it.
TEST(LivePose, ARepositionJustBehindRestartsAfterTheLateRun) {
    LivePoseBuffer buf;
    const std::int64_t at = 1500;
    const StreamOutcome o = pushRealStream(buf, 0, [&](std::int64_t k) { return k < at ? k : k - 120; });
    printOutcome("reposition 2 s behind", o);
    EXPECT_GE(o.acceptedShare(), 0.95);
    EXPECT_EQ(o.restarts, 1);
    EXPECT_EQ(o.drops[static_cast<int>(NetFdmDrop::Late)], 15);
    EXPECT_LT(o.endErrorM, 1e-3);
}

// Sim time rewound by 10 s (cur_time) while the aircraft moves back only 1 s (250 m):
// a jump by the clock, confirmed by the next packet.
TEST(LivePose, ARewindOfSimTimeRestartsAtOnce) {
    LivePoseBuffer buf;
    const LongReplay& r = longReplay();
    StreamOutcome o;
    NetFdm last;
    for (std::uint32_t k = 0; k < kLongPackets; ++k) {
        const bool rewound = k >= 1500;
        last = r.packet(rewound ? k - 60 : k, rewound ? k - 600 : k);
        ++o.sent;
        if (const auto d = buf.push(last, static_cast<std::int64_t>(k) * kStepNs)) ++o.drops[static_cast<int>(*d)];
        else ++o.accepted;
    }
    o.restarts = buf.restarts();
    printOutcome("sim time rewound", o);
    EXPECT_EQ(o.accepted, o.sent - 1);
    EXPECT_EQ(o.drops[static_cast<int>(NetFdmDrop::Jump)], 1);
    EXPECT_EQ(buf.restarts(), 1);
}

// One forged packet far away inside a running stream: dropped as a jump and forgotten when
// the next real packet fits the stream; no restart, nothing else lost. Sent twice, it
// does not confirm itself.
TEST(LivePose, AStrayPacketInsideTheStreamIsDroppedNotFollowed) {
    LivePoseBuffer buf;
    const LongReplay& r = longReplay();
    long accepted = 0, jumps = 0, dups = 0;
    for (std::uint32_t k = 0; k < 600; ++k) {
        const std::int64_t at = static_cast<std::int64_t>(k) * kStepNs;
        accepted += !buf.push(r.packet(k, k), at);
        if (k % 100 == 50) {
            NetFdm stray = r.packet(k, 999'000 + k);
            stray.altitude = 150'000.0;
            jumps += buf.push(stray, at + 1000) == NetFdmDrop::Jump;
            dups += buf.push(stray, at + 2000) == NetFdmDrop::Duplicate;
        }
    }
    EXPECT_EQ(accepted, 600);
    EXPECT_EQ(jumps, 6);
    EXPECT_EQ(dups, 6);
    EXPECT_EQ(buf.restarts(), 0);
}

// Honest reordering never looks like a late run: every other packet overtaken by its
// successor, over the whole stream, costs only the overtaken packets.
TEST(LivePose, ReorderingIsNoLateRun) {
    LivePoseBuffer buf;
    const LongReplay& r = longReplay();
    long late = 0;
    for (std::uint32_t k = 0; k + 1 < kLongPackets; k += 2) {
        const std::int64_t at = static_cast<std::int64_t>(k) * kStepNs;
        ASSERT_FALSE(buf.push(r.packet(k + 1, k + 1), at + kStepNs));
        late += buf.push(r.packet(k, k), at + kStepNs + 100'000) == NetFdmDrop::Late;
    }
    EXPECT_EQ(late, static_cast<long>(kLongPackets / 2));
    EXPECT_EQ(buf.restarts(), 0);
}

}  // namespace
