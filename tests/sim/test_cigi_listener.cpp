// The CIGI UDP listener (sim/cigi_listener.h): spec parsing and its errors, then on
// loopback a host sending frames and getting Start of Frame back (to its own port, or to
// reply=), a stranger dropped as foreign_sender, from= pinning, a malformed datagram that
// does not lock the listener, and a new host taking over a silent one.
#include <gtest/gtest.h>

#include <chrono>
#include <string>
#include <thread>
#include <vector>

#include "base/error.h"
#include "cigi_bytes.h"
#include "net_fdm_test_util.h"
#include "sim/cigi_listener.h"

namespace {

using namespace skylit::sim;
using namespace skylit::sim::cigi;
using skylit::InputError;
using skylit::test::cigi::Bytes;
using LoopbackHost = skylit::testing::LoopbackSender;

TEST(CigiSpec, ParsesPortHostReplyAndFrom) {
    const Endpoint a = parseSpec("cigi:udp:8004");
    EXPECT_EQ(a.port, 8004);
    EXPECT_EQ(a.host, "127.0.0.1");
    EXPECT_FALSE(a.reply);
    EXPECT_FALSE(a.from);
    const Endpoint b = parseSpec("cigi:udp:0.0.0.0:8004,reply=192.168.1.5:8005,from=192.168.1.5");
    EXPECT_EQ(b.host, "0.0.0.0");
    ASSERT_TRUE(b.reply && b.from);
    EXPECT_EQ(toString(*b.reply), "192.168.1.5:8005");
    EXPECT_EQ(toString(*b.from), "192.168.1.5:0");
    EXPECT_FALSE(b.view);
    EXPECT_FALSE(b.sync);
    const Endpoint c = parseSpec("cigi:udp:8004,view=65535,sync");
    EXPECT_EQ(c.view, std::optional<std::uint16_t>(65535));
    EXPECT_TRUE(c.sync);
    for (const char* bad :
         {"cigi:tcp:8004", "cigi:udp:", "cigi:udp:70000", "native-fdm:udp:8004", "cigi:udp:8004,",
          "cigi:udp:8004,reply=10.0.0.1", "cigi:udp:8004,reply=10.0.0.1:0", "cigi:udp:8004,reply=host:8005",
          "cigi:udp:8004,from=10.0.0.1:0", "cigi:udp:8004,reply=10.0.0.1:1,reply=10.0.0.1:2",
          "cigi:udp:8004,via=1.2.3.4", "cigi:udp:localhost:8004", "cigi:udp:8004,view=", "cigi:udp:8004,view=65536",
          "cigi:udp:8004,view=-1", "cigi:udp:8004,view=1x", "cigi:udp:8004,view=1,view=2", "cigi:udp:8004,sync,sync",
          "cigi:udp:8004,sync=1"}) {
        EXPECT_THROW(parseSpec(bad), InputError) << bad;
    }
    try {
        parseSpec("cigi:udp:8004,reply=10.0.0.1");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("reply= needs a port (ADDR:PORT); expected cigi:udp:[HOST:]PORT"),
                  std::string::npos)
            << e.what();
    }
}

TEST(CigiListener, PortInUseIsAnInputError) {
    Listener a(parseSpec("cigi:udp:0"));
    EXPECT_THROW(Listener(parseSpec("cigi:udp:" + std::to_string(a.port()))), InputError);
}

// Polls until `n` datagrams were read or a second passed.
void pollFor(Listener& l, long n) {
    for (int i = 0; i < 100 && l.counters().received < n; ++i) {
        l.waitReadable(10);
        l.poll();
    }
}

std::vector<std::uint8_t> hostFrame(std::uint32_t n, std::endian order = std::endian::big) {
    Bytes b(order);
    b.igControl(n, n * 1667);
    b.entity(0, 47.0 + n * 1e-4, 8.0, 1000.0);
    return b.data;
}

TEST(CigiListener, AppliesFramesAndRepliesStartOfFrameToTheHost) {
    Listener l(parseSpec("cigi:udp:0"));
    LoopbackHost host(l.port());
    EXPECT_FALSE(l.sendStartOfFrame(Listener::nowNs()));  // nowhere to send yet
    EXPECT_EQ(l.counters().sofUnsent, 1);
    for (std::uint32_t f = 1; f <= 5; ++f) ASSERT_TRUE(host.send(hostFrame(f, std::endian::little)));
    pollFor(l, 5);
    EXPECT_EQ(l.counters().received, 5);
    EXPECT_EQ(l.session().stats().hostFrames, 5);
    ASSERT_TRUE(l.sender());
    EXPECT_EQ(l.sender()->port, host.port());
    ASSERT_TRUE(l.sendStartOfFrame(Listener::nowNs()));
    const auto reply = host.receive(1000);
    ASSERT_TRUE(reply);
    ASSERT_EQ(reply->size(), kStartOfFrameBytes);
    EXPECT_EQ((*reply)[6], 0x00);  // the host's byte order (little-endian): magic 00 80
    EXPECT_EQ((*reply)[7], 0x80);
    const auto sof = decodeStartOfFrame(*reply);
    ASSERT_TRUE(sof);
    EXPECT_EQ(sof->lastHostFrame, 5U);
    EXPECT_EQ(sof->igFrame, 1U);  // the second IG frame (the first had no host)
    EXPECT_EQ(sof->databaseNumber, 7);
    EXPECT_EQ(sof->igMode, IgMode::Operate);
    EXPECT_EQ(sof->minorVersion, 3);
    const std::string text = describe(l);
    EXPECT_NE(text.find("host frames 5"), std::string::npos) << text;
    EXPECT_NE(text.find("entity_control 5"), std::string::npos) << text;
}

TEST(CigiListener, RepliesToTheReplyAddressWhenGiven) {
    LoopbackHost replyTo(1);  // only its receiving side is used
    Listener l(parseSpec("cigi:udp:0,reply=127.0.0.1:" + std::to_string(replyTo.port())));
    // Before any host frame: a synchronous host waits for this one.
    ASSERT_TRUE(l.sendStartOfFrame(Listener::nowNs()));
    const auto reply = replyTo.receive(1000);
    ASSERT_TRUE(reply);
    const auto sof = decodeStartOfFrame(*reply);
    ASSERT_TRUE(sof);
    EXPECT_EQ(sof->igFrame, 0U);
    EXPECT_EQ((*reply)[6], 0x80);  // big-endian before any host frame
}

TEST(CigiListener, LocksToTheFirstHostThatDecodes) {
    Listener l(parseSpec("cigi:udp:0"));
    LoopbackHost junk(l.port()), host(l.port()), stranger(l.port());
    ASSERT_TRUE(junk.send(std::vector<std::uint8_t>{9, 9, 9}));  // does not decode: no lock
    pollFor(l, 1);
    EXPECT_FALSE(l.sender());
    ASSERT_TRUE(host.send(hostFrame(1)));
    pollFor(l, 2);
    ASSERT_TRUE(l.sender());
    EXPECT_EQ(l.sender()->port, host.port());
    ASSERT_TRUE(stranger.send(hostFrame(50)));
    pollFor(l, 3);
    EXPECT_EQ(l.session().counters().count(Drop::ForeignSender), 1);
    EXPECT_EQ(l.session().counters().count(Drop::NotIgControlFirst), 1);
    EXPECT_EQ(l.session().stats().hostFrames, 1);
}

TEST(CigiListener, FromPinsTheHostAndANewHostTakesOverASilentOne) {
    Listener pinned(parseSpec("cigi:udp:0,from=127.0.0.2"));
    LoopbackHost host(pinned.port());
    ASSERT_TRUE(host.send(hostFrame(1)));
    pollFor(pinned, 1);
    EXPECT_EQ(pinned.session().counters().count(Drop::ForeignSender), 1);
    EXPECT_FALSE(pinned.sender());

    // Chosen senders and receive times through ingest().
    Listener l(parseSpec("cigi:udp:0"));
    const NetFdmSender a{0x7F000001, 4000}, b{0x7F000001, 4001};
    const std::int64_t t0 = 1'700'000'000'000'000'000;
    l.ingest(hostFrame(1), a, t0);
    l.ingest(hostFrame(100), b, t0 + 100'000'000);  // a spoke 0.1 s ago: b is a stranger
    EXPECT_EQ(l.session().counters().count(Drop::ForeignSender), 1);
    l.ingest(hostFrame(2), b, t0 + 700'000'000);  // a silent for 0.7 s: b takes over
    EXPECT_EQ(l.sender()->port, 4001);
    EXPECT_EQ(l.counters().takeovers, 1);
    EXPECT_EQ(l.session().stats().restarts, 1);
    EXPECT_EQ(l.session().stats().hostFrames, 2);
}

}  // namespace
