// The native-FDM UDP listener (sim/net_fdm_listener.h) on loopback: spec errors, a port in
// use, and a sender thread replaying the DCS recording in tests/data as FGNetFDM packets with
// loss, reordering, duplicates and malformed datagrams of every kind in between. Checks
// the counters exactly, that every accepted packet arrives bit for bit, and that the poses
// read back (at each packet and half-way between packets) match the recording. Then the
// sender lock: strangers dropped as foreign_sender (over real sockets, and with chosen
// senders and receive times through ingest()), from= pinning, a forged packet from another
// port before the real stream, and a new sender taking over a silent stream. Last, the
// receive stamps of a drain bounded by the queue order (the read-time stamp Linux gives a
// datagram that comes before stamping is on), with chosen stamps and over a real socket.
#include <gtest/gtest.h>
#include <ifaddrs.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>
#include <span>
#include <thread>
#include <vector>

#include "base/error.h"
#include "net_fdm_test_util.h"
#include "sim/net_fdm_listener.h"
#include "skip.h"

namespace {

using namespace skylit::sim;
using skylit::InputError;
using skylit::testing::angleBetweenDeg;
using skylit::testing::LoopbackSender;
using skylit::testing::netFdmFromState;

TEST(NetFdmSpec, ParsesPortAndHost) {
    // Without a HOST, this machine only: another interface is bound only when asked for.
    const NetFdmEndpoint a = parseNetFdmSpec("native-fdm:udp:5500");
    EXPECT_EQ(a.port, 5500);
    EXPECT_EQ(a.host, "127.0.0.1");
    EXPECT_FALSE(a.from);
    EXPECT_EQ(parseNetFdmSpec("native-fdm:udp:0.0.0.0:5500").host, "0.0.0.0");
    const NetFdmEndpoint b = parseNetFdmSpec("native-fdm:udp:127.0.0.1:0");
    EXPECT_EQ(b.port, 0);
    EXPECT_EQ(b.host, "127.0.0.1");
    for (const char* bad :
         {"native-fdm:tcp:5500", "native-fdm:udp:", "native-fdm:udp:65536", "native-fdm:udp:55x", "native-fdm:udp:-1",
          "native-fdm:udp:localhost:5500", "fdm:udp:5500", "native-fdm:udp:1.2.3:5500", "native-fdm:udp:5500,",
          "native-fdm:udp:5500,from=", "native-fdm:udp:5500,from=host",
          "native-fdm:udp:5500,from=10.0.0.1:", "native-fdm:udp:5500,from=10.0.0.1:0",
          "native-fdm:udp:5500,from=10.0.0.1:70000", "native-fdm:udp:5500,bind=10.0.0.1",
          "native-fdm:udp:5500,from=10.0.0.1,from=10.0.0.2", "native-fdm:udp:5500 ,from=10.0.0.1"}) {
        EXPECT_THROW(parseNetFdmSpec(bad), InputError) << bad;
    }
    try {
        parseNetFdmSpec("native-fdm:udp:abc");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("native-fdm:udp:abc: 'abc' is not a port; expected "
                                             "native-fdm:udp:[HOST:]PORT[,from=ADDR[:PORT]]"),
                  std::string::npos)
            << e.what();
    }
    try {
        parseNetFdmSpec("native-fdm:udp:5500,via=1.2.3.4");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("unknown option 'via=1.2.3.4'"), std::string::npos) << e.what();
    }
}

TEST(NetFdmSpec, ParsesTheSender) {
    const NetFdmEndpoint a = parseNetFdmSpec("native-fdm:udp:0.0.0.0:5500,from=192.168.1.20");
    EXPECT_EQ(a.host, "0.0.0.0");
    EXPECT_EQ(a.port, 5500);
    ASSERT_TRUE(a.from);
    EXPECT_EQ(toString(*a.from), "192.168.1.20:0");
    const NetFdmEndpoint b = parseNetFdmSpec("native-fdm:udp:5500,from=127.0.0.1:40001");
    EXPECT_EQ(b.host, "127.0.0.1");
    ASSERT_TRUE(b.from);
    EXPECT_EQ(b.from->address, 0x7f000001u);
    EXPECT_EQ(b.from->port, 40001);
}

TEST(NetFdmListener, PortInUseAndForeignAddressAreStartUpErrors) {
    NetFdmListener first(parseNetFdmSpec("native-fdm:udp:127.0.0.1:0"));
    ASSERT_NE(first.port(), 0);
    const std::string again = "native-fdm:udp:127.0.0.1:" + std::to_string(first.port());
    try {
        NetFdmListener second(parseNetFdmSpec(again));
        FAIL() << "bound twice";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("already in use"), std::string::npos) << e.what();
    }
    // 192.0.2.1 is TEST-NET-1 (RFC 5737): never an address of this machine.
    EXPECT_THROW(NetFdmListener(parseNetFdmSpec("native-fdm:udp:192.0.2.1:0")), InputError);
}

TEST(NetFdmListener, PollNeverBlocksOnAnEmptySocket) {
    NetFdmListener l(parseNetFdmSpec("native-fdm:udp:127.0.0.1:0"));
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < 1000; ++i) EXPECT_EQ(l.poll(), 0u);
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 1.0);
    EXPECT_FALSE(l.sample(NetFdmListener::nowNs()));
}

TEST(NetFdmListener, LoopbackReplayWithLossReorderDuplicatesAndMalformedPackets) {
    const TrajectoryInterpolator interp(skylit::testing::recordedFighter());
    const Instant t0 = interp.start().plusSeconds(60.0);
    constexpr std::int64_t stepNs = 16'666'667;  // the recording replayed at 60 Hz
    constexpr std::uint32_t kPackets = 240;
    std::vector<NetFdm> sent;
    for (std::uint32_t k = 0; k < kPackets; ++k)
        sent.push_back(netFdmFromState(*interp.at(t0.plusNanoseconds(k * stepNs)), k));

    NetFdmListener listener(parseNetFdmSpec("native-fdm:udp:127.0.0.1:0"));
    // What the sender does, counted as it goes; what the receiver must count.
    long datagrams = 0, lost = 0, late = 0, dups = 0, shortOrLong = 0, badVersion = 0, nonFinite = 0, outOfRange = 0;
    std::atomic<long> sentSoFar{0}, receivedSoFar{0};  // the counters are the main thread's
    std::thread sender([&] {
        LoopbackSender tx(listener.port());
        auto sendOne = [&](std::span<const std::uint8_t> b) {
            EXPECT_TRUE(tx.send(b));
            ++datagrams;
            // Wait until the receiver has read it: the kernel's receive buffer is then never
            // the limit, however the two cores are loaded.
            sentSoFar.store(datagrams);
            for (int i = 0; i < 5000 && receivedSoFar.load() < datagrams - 8; ++i)
                std::this_thread::sleep_for(std::chrono::microseconds(200));
        };
        auto sendPacket = [&](const NetFdm& p) {
            const auto w = encodeNetFdm(p);
            sendOne(w);
        };
        for (std::uint32_t k = 0; k < kPackets; ++k) {
            if (k % 11 == 4) {
                ++lost;
                continue;
            }
            if (k % 13 == 6 && k + 1 < kPackets && (k + 1) % 11 != 4) {  // k goes after k + 1
                sendPacket(sent[k + 1]);
                sendPacket(sent[k]);
                ++late;
                ++k;
            } else {
                sendPacket(sent[k]);
            }
            if (k % 9 == 0) {
                sendPacket(sent[k]);
                ++dups;
            }
            if (k % 20 == 10) {  // one malformed datagram of each kind, in turn
                const auto w = encodeNetFdm(sent[k]);
                NetFdm bad = sent[k];
                // Kept from the formatter: one row per malformed kind.
                // clang-format off
                switch ((k / 20) % 8) {
                    case 0: sendOne(std::span<const std::uint8_t>(w.data(), 100)); ++shortOrLong; break;
                    case 1: {
                        std::vector<std::uint8_t> longer(w.begin(), w.end());
                        longer.resize(600, 0xAB);
                        sendOne(longer);
                        ++shortOrLong;
                        break;
                    }
                    case 2: bad.version = 23; sendPacket(bad); ++badVersion; break;
                    case 3: bad.version = 26; sendPacket(bad); ++badVersion; break;
                    case 4: bad.latitude = std::numeric_limits<double>::quiet_NaN(); sendPacket(bad); ++nonFinite; break;
                    case 5: bad.phi = std::numeric_limits<float>::infinity(); sendPacket(bad); ++nonFinite; break;
                    case 6: bad.latitude = 2.0; sendPacket(bad); ++outOfRange; break;
                    case 7: bad.altitude = -1e6; sendPacket(bad); ++outOfRange; break;
                }
                // clang-format on
            }
        }
        sentSoFar.store(-datagrams);  // done
    });

    struct Seen {
        std::uint32_t k;
        std::int64_t senderNs;
    };
    std::vector<Seen> seen;
    double maxAtPacketM = 0, maxAtPacketDeg = 0, maxMidM = 0, maxMidDeg = 0, maxTangentM = 0;
    bool bitExact = true;
    listener.onAccepted = [&](const LivePacket& p) {
        const auto k = static_cast<std::uint32_t>(p.packet.visibility);
        bitExact = bitExact && k < kPackets && std::memcmp(&p.packet, &sent[k], sizeof(NetFdm)) == 0;
        const LivePoseBuffer& buf = listener.buffer();
        const auto at = buf.peek(p.senderNs + buf.options().renderDelayNs);
        const LivePacket want = skylit::testing::truthOf(sent[k]);
        maxAtPacketM = std::max(maxAtPacketM, glm::length(at->ecefM - want.ecefM));
        maxAtPacketDeg = std::max(maxAtPacketDeg, angleBetweenDeg(at->ecefFromBody, want.ecefFromBody));
        if (!seen.empty()) {
            // Half-way between this packet and the one before, in receive time, is half-way
            // between their send instants too (u = 0.5 either way), whatever the spacing.
            const Seen& prev = seen.back();
            const auto mid = buf.peek((prev.senderNs + p.senderNs) / 2 + buf.options().renderDelayNs);
            const TrajectoryState truth = *interp.at(t0.plusNanoseconds((std::int64_t{prev.k} + k) * stepNs / 2));
            // The sender runs faster than the recording (to keep the test short), so the
            // Hermite's tangents are scaled by the receive spacing, not the send spacing:
            // at u = 0.5 that moves the point by (h_send - h_recv) (v0 - v1) / 8, allowed for.
            const LivePacket& a = buf.packets()[buf.packets().size() - 2];
            const double hSend = static_cast<double>((std::int64_t{k} - prev.k) * stepNs) * 1e-9;
            const double hRecv = static_cast<double>(p.senderNs - prev.senderNs) * 1e-9;
            const double tangentM = std::abs(hSend - hRecv) * glm::length(a.ecefVelocityMps - p.ecefVelocityMps) / 8;
            maxTangentM = std::max(maxTangentM, tangentM);
            maxMidM = std::max(maxMidM, glm::length(mid->ecefM - truth.ecefM) - tangentM);
            maxMidDeg = std::max(maxMidDeg, angleBetweenDeg(mid->ecefFromBody, truth.ecefFromBody));
        }
        seen.push_back({k, p.senderNs});
    };
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (std::chrono::steady_clock::now() < deadline) {
        if (listener.waitReadable(5)) listener.poll();
        receivedSoFar.store(listener.counters().received);
        const long s = sentSoFar.load();
        if (s < 0 && listener.counters().received >= -s) break;
    }
    sender.join();
    listener.poll();

    const NetFdmCounters& c = listener.counters();
    std::printf(
        "loopback: %s; max error at packets %.2e m %.2e deg, half-way %.4f m (beyond the tangent term, "
        "at most %.4f m) %.4f deg\n",
        describe(c).c_str(), maxAtPacketM, maxAtPacketDeg, maxMidM, maxTangentM, maxMidDeg);
    EXPECT_EQ(c.received, datagrams);
    EXPECT_EQ(c.count(NetFdmDrop::QueueFull), 0);
    EXPECT_EQ(c.count(NetFdmDrop::WrongSize), shortOrLong);
    EXPECT_EQ(c.count(NetFdmDrop::UnknownVersion), badVersion);
    EXPECT_EQ(c.count(NetFdmDrop::NonFinite), nonFinite);
    EXPECT_EQ(c.count(NetFdmDrop::OutOfRange), outOfRange);
    EXPECT_EQ(c.count(NetFdmDrop::Late), late);
    EXPECT_EQ(c.count(NetFdmDrop::Duplicate), dups);
    EXPECT_EQ(c.accepted, static_cast<long>(kPackets) - lost - late);
    EXPECT_EQ(c.accepted + c.droppedTotal(), c.received);
    EXPECT_GT(shortOrLong * badVersion * nonFinite * outOfRange * late * dups * lost, 0);
    EXPECT_TRUE(bitExact);
    // At a packet: that packet's pose (1 mm, 1e-4 deg: double positions, float angles).
    EXPECT_LT(maxAtPacketM, 1e-3);
    EXPECT_LT(maxAtPacketDeg, 1e-4);
    // Half-way: the recording within 0.02 m beyond the tangent term, and 0.05 deg (one
    // packet off is about 4 m).
    EXPECT_LT(maxMidM, 0.02);
    EXPECT_LT(maxMidDeg, 0.05);
}

// Driving ingest() with chosen senders and receive times: the sender lock without the
// timing of real sockets (the socket path is checked over loopback below).
constexpr std::int64_t kStepNs = 16'666'667;  // 60 Hz
constexpr std::size_t kStreamPackets = 3322;  // 55 s, as in the report of the bug
const NetFdmSender kReal{0x7f000001u, 40001}, kOtherPort{0x7f000001u, 40002}, kOtherHost{0x0a000001u, 40001};

std::vector<NetFdm> realStream() {
    const TrajectoryInterpolator interp(skylit::testing::recordedFighter());
    const Instant t0 = interp.start().plusSeconds(60.0);
    std::vector<NetFdm> out;
    for (std::uint32_t k = 0; k < kStreamPackets; ++k)
        out.push_back(netFdmFromState(*interp.at(t0.plusNanoseconds(std::int64_t{k} * kStepNs)), k));
    return out;
}

const std::vector<NetFdm>& stream() {
    static const std::vector<NetFdm> s = realStream();
    return s;
}

void ingestPacket(NetFdmListener& l, const NetFdm& p, const NetFdmSender& from, std::int64_t atNs) {
    const auto w = encodeNetFdm(p);
    l.ingest(w, from, atNs);
}

// A forged packet: 200 km up, climbing fast.
NetFdm spoofOf(const NetFdm& real) {
    NetFdm s = real;
    s.altitude = 200'000.0;
    s.v_down = -20'000.0f;  // ft/s
    s.visibility = -1.0f;   // not the bytes of any real packet
    return s;
}

// Feeds the real stream from kReal at 60 Hz from startNs; returns the real packets accepted.
long feedRealStream(NetFdmListener& l, std::int64_t startNs) {
    const long before = l.counters().accepted;
    for (std::size_t k = 0; k < kStreamPackets; ++k)
        ingestPacket(l, stream()[k], kReal, startNs + static_cast<std::int64_t>(k) * kStepNs);
    return l.counters().accepted - before;
}

TEST(NetFdmListener, ASpoofedPacketFromAnotherPortBeforeTheStream) {
    NetFdmListener l(parseNetFdmSpec("native-fdm:udp:127.0.0.1:0"));
    ingestPacket(l, spoofOf(stream()[0]), kOtherPort, 0);
    const long accepted = feedRealStream(l, kStepNs);
    const NetFdmCounters& c = l.counters();
    std::printf("spoof from another port first: %ld of %zu real packets accepted (%.2f %%); %s\n", accepted,
                kStreamPackets, 100.0 * static_cast<double>(accepted) / kStreamPackets, describe(c).c_str());
    EXPECT_GE(static_cast<double>(accepted), 0.95 * kStreamPackets);
    // The spoofer held the lock until it had been silent for kLiveSenderSilenceS (0.5 s: 30
    // real packets, the 30th at 30 steps = 0.5 s after the spoof), then the real sender took over.
    EXPECT_EQ(c.count(NetFdmDrop::ForeignSender), 29);
    EXPECT_EQ(c.restarts, 1);
    ASSERT_TRUE(l.sender());
    EXPECT_EQ(*l.sender(), kReal);
    const auto pose = l.buffer().peek(l.buffer().packets().back().senderNs + kLiveRenderDelayNs);
    EXPECT_LT(glm::length(pose->ecefM - skylit::testing::truthOf(stream().back()).ecefM),
              1e-3);  // m
}

TEST(NetFdmListener, ASpoofedPacketFromTheSameSenderBeforeTheStream) {
    NetFdmListener l(parseNetFdmSpec("native-fdm:udp:127.0.0.1:0"));
    ingestPacket(l, spoofOf(stream()[0]), kReal, 0);
    const long accepted = feedRealStream(l, kStepNs);
    std::printf("spoof from the same sender first: %ld of %zu real packets accepted (%.2f %%); %s\n", accepted,
                kStreamPackets, 100.0 * static_cast<double>(accepted) / kStreamPackets, describe(l.counters()).c_str());
    EXPECT_GE(static_cast<double>(accepted), 0.95 * kStreamPackets);
    EXPECT_EQ(l.counters().count(NetFdmDrop::Jump), 1);
    EXPECT_EQ(l.counters().restarts, 1);
}

TEST(NetFdmListener, AStrangerCannotMoveALiveStream) {
    NetFdmListener l(parseNetFdmSpec("native-fdm:udp:127.0.0.1:0"));
    long strangers = 0;
    for (std::size_t k = 0; k < 600; ++k) {
        const std::int64_t at = static_cast<std::int64_t>(k) * kStepNs;
        ingestPacket(l, stream()[k], kReal, at);
        if (k % 10 == 5) {  // a valid packet, in between, from another port and another host
            ingestPacket(l, spoofOf(stream()[k]), kOtherPort, at + 1000);
            ingestPacket(l, spoofOf(stream()[k]), kOtherHost, at + 2000);
            strangers += 2;
        }
    }
    EXPECT_EQ(l.counters().accepted, 600);
    EXPECT_EQ(l.counters().count(NetFdmDrop::ForeignSender), strangers);
    EXPECT_EQ(l.counters().restarts, 0);
}

TEST(NetFdmListener, ANewSenderTakesOverASilentStream) {
    // fgfs restarted: the old port falls silent, the new one streams.
    NetFdmListener l(parseNetFdmSpec("native-fdm:udp:127.0.0.1:0"));
    for (std::size_t k = 0; k < 120; ++k) ingestPacket(l, stream()[k], kReal, static_cast<std::int64_t>(k) * kStepNs);
    const std::int64_t silentFrom = 119 * kStepNs;
    // Within the silence threshold the newcomer is a stranger; past it, the stream's sender.
    ingestPacket(l, stream()[200], kOtherPort, silentFrom + 400'000'000);
    EXPECT_EQ(l.counters().count(NetFdmDrop::ForeignSender), 1);
    for (std::size_t k = 201; k < 400; ++k)
        ingestPacket(l, stream()[k], kOtherPort, silentFrom + 600'000'000 + static_cast<std::int64_t>(k) * kStepNs);
    EXPECT_EQ(l.counters().accepted, 120 + 199);
    EXPECT_EQ(l.counters().restarts, 1);
    EXPECT_EQ(*l.sender(), kOtherPort);
}

TEST(NetFdmListener, FromPinsTheSender) {
    // from=ADDR:PORT: nobody else, first or not, silent or not.
    NetFdmListener pinned(parseNetFdmSpec("native-fdm:udp:127.0.0.1:0,from=127.0.0.1:40001"));
    ingestPacket(pinned, spoofOf(stream()[0]), kOtherPort, 0);
    EXPECT_FALSE(pinned.sender());
    for (std::size_t k = 0; k < 100; ++k)
        ingestPacket(pinned, stream()[k], kReal, kStepNs + static_cast<std::int64_t>(k) * kStepNs);
    ingestPacket(pinned, stream()[300], kOtherPort,
                 10'000'000'000);  // 8 s after the real one fell silent
    EXPECT_EQ(pinned.counters().accepted, 100);
    EXPECT_EQ(pinned.counters().count(NetFdmDrop::ForeignSender), 2);
    EXPECT_EQ(pinned.counters().restarts, 0);
    // from=ADDR: any port of that host, no other host.
    NetFdmListener host(parseNetFdmSpec("native-fdm:udp:127.0.0.1:0,from=127.0.0.1"));
    ingestPacket(host, spoofOf(stream()[0]), kOtherHost, 0);
    ingestPacket(host, stream()[0], kReal, kStepNs);
    EXPECT_EQ(host.counters().accepted, 1);
    EXPECT_EQ(host.counters().count(NetFdmDrop::ForeignSender), 1);
}

TEST(NetFdmListener, MalformedDatagramsDoNotLockTheStream) {
    NetFdmListener l(parseNetFdmSpec("native-fdm:udp:127.0.0.1:0"));
    const std::uint8_t garbage[40] = {};
    l.ingest(garbage, kOtherPort, 0);
    ingestPacket(l, stream()[0], kReal, 1000);
    EXPECT_EQ(l.counters().count(NetFdmDrop::WrongSize), 1);
    EXPECT_EQ(l.counters().accepted, 1);
    EXPECT_EQ(*l.sender(), kReal);
}

// The stamps Linux gives a socket's first datagrams when no socket on the host had asked for
// stamps before: it turns stamping on from a deferred work item, so a datagram that arrives
// first is stamped when it is read, the ones queued behind it when they arrive, earlier. Here
// a packet arrives at t0 and three more one step apart; the drain is read 5 ms after the last.
std::vector<NetFdmDatagram> drainWithAReadTimeStamp(const std::vector<NetFdm>& packets, std::int64_t t0) {
    std::vector<NetFdmDatagram> drain;
    for (std::size_t k = 0; k < packets.size(); ++k) {
        NetFdmDatagram d;
        const auto w = encodeNetFdm(packets[k]);
        std::copy(w.begin(), w.end(), d.bytes.begin());
        d.size = w.size();
        d.sender = kReal;
        d.receiveNs = t0 + static_cast<std::int64_t>(k) * kStepNs;
        drain.push_back(d);
    }
    drain[0].receiveNs = t0 + static_cast<std::int64_t>(packets.size() - 1) * kStepNs + 5'000'000;
    return drain;
}

// A parked aircraft (order only from the stamps) and a flying one (from the motion too).
std::vector<std::vector<NetFdm>> fourPacketsParkedAndFlying() {
    NetFdm parked;
    parked.latitude = 46.9 * std::numbers::pi / 180;
    parked.longitude = 7.4 * std::numbers::pi / 180;
    parked.altitude = 1200;
    std::vector<std::vector<NetFdm>> out(2);
    for (std::uint32_t k = 0; k < 4; ++k) {
        parked.visibility = static_cast<float>(k);  // distinct bytes, the same pose
        out[0].push_back(parked);
        out[1].push_back(stream()[k]);
    }
    return out;
}

// The bug of RunListen.TwoStreamsDriveTwoObjectsWithTheirOwnCounters on a loaded host:
// stream 0 accepted 1 of 4, the other 3 dropped as Late behind the read-time stamp.
TEST(NetFdmListener, AReadTimeStampDoesNotMakeThePacketsQueuedBehindItLate) {
    constexpr std::int64_t t0 = 1'700'000'000'000'000'000;
    for (const auto& packets : fourPacketsParkedAndFlying()) {
        // One by one, as the stamps came, the three are Late: what the queue order repairs.
        std::vector<NetFdmDatagram> drain = drainWithAReadTimeStamp(packets, t0);
        NetFdmListener raw(parseNetFdmSpec("native-fdm:udp:127.0.0.1:0"));
        for (const auto& d : drain) raw.ingest(std::span(d.bytes.data(), d.size), d.sender, d.receiveNs);
        EXPECT_EQ(raw.counters().count(NetFdmDrop::Late), 3);

        NetFdmListener l(parseNetFdmSpec("native-fdm:udp:127.0.0.1:0"));
        l.ingestDrain(drain);
        EXPECT_EQ(l.counters().accepted, 4) << describe(l.counters());
        EXPECT_EQ(l.counters().count(NetFdmDrop::Late), 0);
        EXPECT_EQ(l.counters().restarts, 0);
        // The read-time stamp becomes the next arrival's, the tightest bound; true stamps stay.
        ASSERT_EQ(l.buffer().size(), 4u);
        EXPECT_EQ(l.buffer().packets()[0].receiveNs, t0 + kStepNs);
        for (std::size_t k = 1; k < 4; ++k)
            EXPECT_EQ(l.buffer().packets()[k].receiveNs, t0 + static_cast<std::int64_t>(k) * kStepNs);
    }
}

// A drain that stops at maxPackets leaves datagrams queued: the first of them bounds its last
// stamp (poll() peeks at it), or the next drain's packets would be Late behind that one.
TEST(NetFdmListener, ADrainCutShortIsBoundedByTheNextQueuedDatagram) {
    constexpr std::int64_t t0 = 1'700'000'000'000'000'000;
    for (const auto& packets : fourPacketsParkedAndFlying()) {
        std::vector<NetFdmDatagram> drain = drainWithAReadTimeStamp(packets, t0);
        const auto first = std::span(drain).first(1), rest = std::span(drain).subspan(1);
        NetFdmListener unbounded(parseNetFdmSpec("native-fdm:udp:127.0.0.1:0"));
        std::vector<NetFdmDatagram> copy = drain;
        unbounded.ingestDrain(std::span(copy).first(1));
        unbounded.ingestDrain(std::span(copy).subspan(1));
        EXPECT_EQ(unbounded.counters().count(NetFdmDrop::Late), 3);

        NetFdmListener l(parseNetFdmSpec("native-fdm:udp:127.0.0.1:0"));
        l.ingestDrain(first, rest[0].receiveNs);
        l.ingestDrain(rest);
        EXPECT_EQ(l.counters().accepted, 4) << describe(l.counters());
        EXPECT_EQ(l.buffer().packets()[0].receiveNs, t0 + kStepNs);
    }
}

// Over a real socket, the pattern of the app test: one packet, a pause, three more, all read
// in drains of at most 2 (so that poll() must peek and leave the peeked datagram queued). On
// a host where no socket had asked for stamps, the first one is stamped at read time (about
// 1 run in 4 measured on the 2-core VM, loaded); then only the queue's bound keeps it in.
TEST(NetFdmListener, LoopbackPacketsQueuedBeforeTheFirstPollAreAllAccepted) {
    for (const auto& packets : fourPacketsParkedAndFlying()) {
        NetFdmListener l(parseNetFdmSpec("native-fdm:udp:127.0.0.1:0"));
        {
            LoopbackSender tx(l.port());
            for (std::size_t k = 0; k < packets.size(); ++k) {
                ASSERT_TRUE(tx.send(packets[k]));
                std::this_thread::sleep_for(std::chrono::milliseconds(k == 0 ? 3 : 1));
            }
        }
        // Loopback datagrams are normally all queued when sendto returns, so the first drain
        // is cut short; on a loaded host they may trickle in, and then no drain is.
        for (int i = 0; i < 2000 && l.counters().received < 4; ++i)
            if (l.waitReadable(5)) {
                EXPECT_LE(l.poll(2), 2u);
            }
        EXPECT_EQ(l.counters().received, 4);
        EXPECT_EQ(l.counters().accepted, 4) << describe(l.counters());
        for (std::size_t k = 1; k < l.buffer().size(); ++k)
            EXPECT_LE(l.buffer().packets()[k - 1].receiveNs, l.buffer().packets()[k].receiveNs);
    }
}

// Over real sockets: the sender is the datagram's source address and port, as the kernel
// gives it. Two senders on loopback are two ports; the first locks the stream.
TEST(NetFdmListener, LoopbackDatagramsFromASecondPortAreForeign) {
    NetFdmListener l(parseNetFdmSpec("native-fdm:udp:127.0.0.1:0"));
    LoopbackSender real(l.port()), stranger(l.port());
    ASSERT_NE(real.port(), stranger.port());
    constexpr long kReals = 40, kStrangers = 10;
    for (long k = 0; k < kReals; ++k) {
        ASSERT_TRUE(real.send(stream()[static_cast<std::size_t>(k)]));
        if (k % 4 == 1) {
            ASSERT_TRUE(stranger.send(spoofOf(stream()[static_cast<std::size_t>(k)])));
        }
        // Read as we go: the stranger is foreign from the first real packet on.
        for (int i = 0; i < 2000 && l.counters().received < k + 1 + (k + 3) / 4; ++i)
            if (l.waitReadable(5)) l.poll();
    }
    for (int i = 0; i < 2000 && l.counters().received < kReals + kStrangers; ++i)
        if (l.waitReadable(5)) l.poll();
    std::printf("loopback, two senders: %s\n", describe(l.counters()).c_str());
    EXPECT_EQ(l.counters().received, kReals + kStrangers);
    EXPECT_EQ(l.counters().accepted, kReals);
    EXPECT_EQ(l.counters().count(NetFdmDrop::ForeignSender), kStrangers);
    ASSERT_TRUE(l.sender());
    EXPECT_EQ(toString(*l.sender()), "127.0.0.1:" + std::to_string(real.port()));
}

// The first IPv4 address of this machine that is not loopback (host order), or 0.
std::uint32_t nonLoopbackAddress() {
    ifaddrs* list = nullptr;
    if (getifaddrs(&list) != 0) return 0;
    std::uint32_t found = 0;
    for (ifaddrs* i = list; i && !found; i = i->ifa_next) {
        if (!i->ifa_addr || i->ifa_addr->sa_family != AF_INET) continue;
        const std::uint32_t a = ntohl(reinterpret_cast<const sockaddr_in*>(i->ifa_addr)->sin_addr.s_addr);
        if ((a >> 24) != 127) found = a;
    }
    freeifaddrs(list);
    return found;
}

// Sends one packet to address:port from a fresh socket; true when sendto took it.
bool sendTo(std::uint32_t address, std::uint16_t port, const NetFdm& p) {
    const int fd = socket(AF_INET, SOCK_DGRAM, 0);
    sockaddr_in to{};
    to.sin_family = AF_INET;
    to.sin_port = htons(port);
    to.sin_addr.s_addr = htonl(address);
    const auto w = encodeNetFdm(p);
    const bool ok = sendto(fd, w.data(), w.size(), 0, reinterpret_cast<const sockaddr*>(&to), sizeof to) ==
                    static_cast<ssize_t>(w.size());
    close(fd);
    return ok;
}

// native-fdm:udp:PORT listens on loopback only: a datagram to this machine's network
// address does not reach it, while one to 0.0.0.0:PORT (asked for) does.
TEST(NetFdmListener, ThePlainSpecBindsLoopbackOnly) {
    const std::uint32_t lan = nonLoopbackAddress();
    if (lan == 0) SKYLIT_SKIP() << "no non-loopback IPv4 address on this machine";
    NetFdmListener plain(parseNetFdmSpec("native-fdm:udp:0"));
    NetFdmListener all(parseNetFdmSpec("native-fdm:udp:0.0.0.0:0"));
    ASSERT_TRUE(sendTo(lan, all.port(), stream()[0]));
    // The datagram to `all` shows the network path works; give it up to 10 s on a loaded host.
    for (int i = 0; i < 2000 && all.counters().received == 0; ++i)
        if (all.waitReadable(5)) all.poll();
    ASSERT_EQ(all.counters().received, 1);
    (void)sendTo(lan, plain.port(), stream()[0]);  // may be refused outright: nobody listens there
    ASSERT_TRUE(sendTo(0x7f000001u, plain.port(), stream()[1]));
    // The loopback datagram, sent after the other, is in once it shows; the other never is.
    for (int i = 0; i < 2000 && plain.counters().received == 0; ++i)
        if (plain.waitReadable(5)) plain.poll();
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    plain.poll();
    EXPECT_EQ(plain.counters().received, 1);
    EXPECT_EQ(plain.counters().accepted, 1);
    EXPECT_EQ(plain.buffer().packets().back().packet.visibility, stream()[1].visibility);
}

}  // namespace
