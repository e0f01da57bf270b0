// The native-FDM UDP listener (sim/net_fdm_listener.h) on loopback: spec errors, a port in
// use, and a sender thread replaying the shared DCS recording as FGNetFDM packets with
// loss, reordering, duplicates and malformed datagrams of every kind in between. Checks
// the counters exactly, that every accepted packet arrives bit for bit, and that the poses
// read back (at each packet and half-way between packets) match the recording.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <thread>
#include <vector>

#include "net_fdm_test_util.h"
#include "sim/error.h"
#include "sim/net_fdm_listener.h"

namespace {

using namespace skylit::sim;
using skylit::InputError;
using skylit::testing::angleBetweenDeg;
using skylit::testing::LoopbackSender;
using skylit::testing::netFdmFromState;

TEST(NetFdmSpec, ParsesPortAndHost) {
    const NetFdmEndpoint a = parseNetFdmSpec("native-fdm:udp:5500");
    EXPECT_EQ(a.port, 5500);
    EXPECT_EQ(a.host, "0.0.0.0");
    const NetFdmEndpoint b = parseNetFdmSpec("native-fdm:udp:127.0.0.1:0");
    EXPECT_EQ(b.port, 0);
    EXPECT_EQ(b.host, "127.0.0.1");
    for (const char* bad : {"native-fdm:tcp:5500", "native-fdm:udp:", "native-fdm:udp:65536", "native-fdm:udp:55x",
                            "native-fdm:udp:-1", "native-fdm:udp:localhost:5500", "fdm:udp:5500",
                            "native-fdm:udp:1.2.3:5500"}) {
        EXPECT_THROW(parseNetFdmSpec(bad), InputError) << bad;
    }
    try {
        parseNetFdmSpec("native-fdm:udp:abc");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("expected native-fdm:udp:PORT"), std::string::npos) << e.what();
    }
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
    std::printf("loopback: %s; max error at packets %.2e m %.2e deg, half-way %.4f m (beyond the tangent term, "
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

}  // namespace
