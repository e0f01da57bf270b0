// Being a CIGI image generator on the network: a UDP socket bound to the address of a
// `cigi:udp:[HOST:]PORT[,reply=HOST:PORT][,from=ADDR[:PORT]]` spec (127.0.0.1 unless HOST is
// given), drained without blocking, each datagram stamped with the kernel's receive time,
// checked against the host it is locked to, and applied to a cigi::Session
// (sim/cigi_session.h); and the Start of Frame sent back to the host once per IG frame.
//
// As sim/net_fdm_listener.h, whose design it follows: no thread (the owner calls poll()
// once per frame, or waitReadable() first where blocking is the point, as in `skylit
// listen`), never blocks in poll(), memory bounded by one 64 KiB datagram buffer (the
// kernel's receive buffer holds the rest; what overflows it the kernel drops and reports
// through SO_RXQ_OVFL, counted as Drop::QueueFull). A datagram the kernel stamps late (read
// time, right after start-up) only raises its own receive-minus-host offset, which the
// session's smallest-offset rule ignores, so no stamp bounding is needed here.
//
// One host per listener: it locks to the sender (address and port) of the first datagram
// that decodes (its framing holds), or to from=ADDR[:PORT]. Other senders are dropped as
// ForeignSender before decoding. Without a from= port another sender takes over once the
// locked one has been silent for kLiveSenderSilenceS (a restarted host on a new port); the
// session then starts afresh.
//
// Start of Frame goes to reply=HOST:PORT when given, else to the locked sender's address
// and port, from the bound socket, in the host's byte order (big-endian before any host
// frame). A host that runs synchronously waits for Start of Frame before it sends its first
// IG Control, so it needs reply= (there is no sender to answer yet). Not thread-safe.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "sim/cigi.h"
#include "sim/cigi_session.h"
#include "sim/net_fdm_listener.h"

namespace skylit::sim::cigi {

struct Endpoint {
    std::string spec;                   // as given, for messages
    std::string host = "127.0.0.1";     // IPv4 address to bind (this machine only by default)
    std::uint16_t port = 0;             // 0: the system picks one (tests)
    std::optional<NetFdmSender> reply;  // where Start of Frame goes (else the locked sender)
    std::optional<NetFdmSender> from;   // the only sender taken (port 0: any port of it)
    // view=N: the host view this IG draws (app/live_input.h: the camera of a scene without
    // [[channels]], the channel drawn of one with them).
    std::optional<std::uint16_t> view;
    // sync: one IG frame per host frame (app/live_input.h: the frame waits, bounded, for
    // the next host frame and shows the newest one).
    bool sync = false;
};

// "cigi:udp:[HOST:]PORT[,reply=ADDR:PORT][,from=ADDR[:PORT]][,view=N][,sync]". Throws
// InputError naming the spec and the expected form.
Endpoint parseSpec(std::string_view spec);

struct ListenerCounters {
    long received = 0;   // datagrams read (kernel overflow drops count as received too)
    long sofSent = 0;    // Start of Frame datagrams sent
    long sofUnsent = 0;  // IG frames with no host to send to yet, or a failed send
    long takeovers = 0;  // a new host took over a silent one
};

class Listener {
public:
    // Binds. Throws InputError (naming the spec) when the address is not local, the port is
    // in use, or the socket cannot be made.
    explicit Listener(const Endpoint& endpoint, SessionOptions options = {});
    ~Listener();
    Listener(const Listener&) = delete;
    Listener& operator=(const Listener&) = delete;

    std::uint16_t port() const { return port_; }
    const Endpoint& endpoint() const { return endpoint_; }

    // Reads what is waiting, at most maxDatagrams; returns how many were read.
    std::size_t poll(std::size_t maxDatagrams = 64);
    // Blocks up to timeoutMs for a datagram; true when one is waiting.
    bool waitReadable(int timeoutMs) const;
    // What poll() does with one datagram: the sender check, then the session. Public so that
    // tests can drive it with chosen senders and receive times.
    void ingest(std::span<const std::uint8_t> datagram, const NetFdmSender& sender, std::int64_t receiveNs);

    // Ends one IG frame: sends Start of Frame (IG frame number rising from 0, the IG's
    // timestamp from nowNs, the last host frame received, the database the host asked for,
    // Operate or Standby as the host last asked). False when there was nowhere to send it
    // or the send failed (counted in sofUnsent).
    bool sendStartOfFrame(std::int64_t nowNs);
    // The Start of Frame the next sendStartOfFrame would send (tests).
    StartOfFrame nextStartOfFrame(std::int64_t nowNs) const;

    Session& session() { return session_; }
    const Session& session() const { return session_; }
    const ListenerCounters& counters() const { return counters_; }
    // The host the listener is locked to (none before the first datagram that decodes).
    const std::optional<NetFdmSender>& sender() const { return sender_; }

    static std::int64_t nowNs() { return NetFdmListener::nowNs(); }  // CLOCK_REALTIME, ns since 1970

private:
    Endpoint endpoint_;
    int fd_ = -1;
    std::uint16_t port_ = 0;
    Session session_;
    ListenerCounters counters_;
    std::uint32_t kernelDropsSeen_ = 0;
    std::vector<std::uint8_t> buffer_;  // one datagram, 64 KiB
    std::optional<NetFdmSender> sender_;
    std::int64_t senderLastNs_ = 0;
    std::uint32_t igFrame_ = 0;
    std::optional<std::int64_t> clockStartNs_;  // the IG timestamp counts from the first frame
};

// Lines for people: the listener's and the session's counters.
std::string describe(const Listener& l);

}  // namespace skylit::sim::cigi
