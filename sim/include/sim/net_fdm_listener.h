// Receiving FlightGear's native FDM stream: a UDP socket bound to the address of a
// `native-fdm:udp:[HOST:]PORT[,from=ADDR[:PORT]]` spec (127.0.0.1 unless HOST is given),
// drained without blocking, each datagram stamped with the kernel's receive time, checked
// against the stream's sender, parsed (sim/net_fdm.h), counted, and pushed into a
// LivePoseBuffer (sim/live_pose.h) that gives the pose at any render instant.
//
// Why in sim: it needs nothing but POSIX sockets and the codec, and both the headless run
// and the viewer (app) and a future live trajectory in scene must reach it; sim is below them all.
//
// Never blocks the caller: poll() reads with MSG_DONTWAIT until the socket is empty or
// maxPackets datagrams were read (the rest wait for the next poll, in the kernel's receive
// buffer, whose size bounds memory with maxPackets datagrams here; what overflows it the
// kernel drops and reports through SO_RXQ_OVFL, counted here as QueueFull). No thread: the
// owner calls poll() once per frame (or waitReadable() first, where blocking is the point,
// as in `skylit listen`). The receive stamp is the kernel's (SO_TIMESTAMPNS,
// CLOCK_REALTIME), so the time a datagram waits before poll() reads it does not enter the pose; nowNs() is the same clock. But Linux
// stamps arrivals only while some socket on the host asks for stamps, and it turns that on
// from a deferred work item after the first one asks: a datagram that arrives in between
// (right after start-up; about 30 ms on a loaded 2-core host) is stamped when it is read,
// later than the arrivals queued behind it, which the pose buffer would then drop as Late.
// A socket's queue is in arrival order, so poll() bounds each stamp by the next queued
// datagram's (ingestDrain below): true stamps, which rise along the queue, stay as they
// are; a read-time one becomes the tightest bound the queue gives. (Datagrams that all came
// before stamping was on are all stamped at read time, in order, so none is dropped; their
// waiting enters the pose then.)
//
// One sender per stream: the stream locks to the sender (address and port) of its first
// valid packet, or to the from= address (any port, or the one given). Datagrams from anyone
// else are dropped as ForeignSender before they are parsed, so a stranger cannot move the
// pose. Without a from= port, another sender takes the stream over only once the locked one
// has been silent for kLiveSenderSilenceS (a restarted fgfs sends from a new port); the
// stream then restarts. Not thread-safe: one owner.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "sim/live_pose.h"
#include "sim/net_fdm.h"

namespace skylit::sim {

// A datagram's source, IPv4, both in host byte order.
struct NetFdmSender {
    std::uint32_t address = 0;
    std::uint16_t port = 0;
    bool operator==(const NetFdmSender&) const = default;
};
std::string toString(const NetFdmSender& s);  // "127.0.0.1:40000"

struct NetFdmEndpoint {
    std::string spec;                // as given, for messages
    std::string host = "127.0.0.1";  // IPv4 address to bind (this machine only by default)
    std::uint16_t port = 0;          // 0: the system picks one (tests); see NetFdmListener::port()
    // from=ADDR[:PORT]: the only sender taken (port 0: any port of ADDR).
    std::optional<NetFdmSender> from;
};

// "native-fdm:udp:[HOST:]PORT[,from=ADDR[:PORT]]": HOST the IPv4 address to bind (127.0.0.1
// when absent; 0.0.0.0 for every interface), PORT 0..65535, ADDR an IPv4 address. Throws
// InputError naming the spec and the expected form.
NetFdmEndpoint parseNetFdmSpec(std::string_view spec);

// A datagram as poll() reads it: at most one byte more than a packet (so that a long one
// shows as long), its sender, and its receive stamp (nowNs() clock).
struct NetFdmDatagram {
    std::array<std::uint8_t, kNetFdmPacketBytes + 1> bytes{};
    std::size_t size = 0;
    NetFdmSender sender;
    std::int64_t receiveNs = 0;
};

struct NetFdmCounters {
    long received = 0;  // datagrams read (and kernel overflow drops, which count as received)
    long accepted = 0;
    long restarts = 0;  // times the stream started afresh (a jump, a late run, a new sender)
    std::array<long, kNetFdmDropKinds> dropped{};
    long droppedTotal() const;
    long count(NetFdmDrop d) const { return dropped[static_cast<std::size_t>(d)]; }
};

class NetFdmListener {
public:
    // Binds. Throws InputError (naming the spec) when the address is not local, the port is
    // in use, or the socket cannot be made.
    explicit NetFdmListener(const NetFdmEndpoint& endpoint, LivePoseOptions options = {});
    ~NetFdmListener();
    NetFdmListener(const NetFdmListener&) = delete;
    NetFdmListener& operator=(const NetFdmListener&) = delete;

    std::uint16_t port() const { return port_; }  // the bound port
    const NetFdmEndpoint& endpoint() const { return endpoint_; }

    // Reads what is waiting, at most maxPackets datagrams; returns how many were read.
    std::size_t poll(std::size_t maxPackets = 256);
    // Blocks up to timeoutMs for a datagram; true when one is waiting.
    bool waitReadable(int timeoutMs) const;
    // What poll() does with one datagram: the sender check, parse, counters and buffer.
    // Public so that tests can drive the stream with chosen senders and receive times.
    void ingest(std::span<const std::uint8_t> datagram, const NetFdmSender& sender, std::int64_t receiveNs);
    // What poll() does with the datagrams of one drain, in queue order: every receive stamp
    // lowered to at most the next one's (the last one's to at most nextQueuedNs, the stamp of
    // the first datagram left in the queue when the drain stopped at maxPackets), then each
    // ingested. Arrival order is queue order, so the stamps of one queue can only rise; one
    // that does not was taken at read time (above) and is an upper bound of its arrival.
    // Public so that tests can give the stamps the kernel gives when that happens.
    void ingestDrain(std::span<NetFdmDatagram> drain, std::optional<std::int64_t> nextQueuedNs = std::nullopt);
    // The sender the stream is locked to (none before the first valid packet).
    const std::optional<NetFdmSender>& sender() const { return sender_; }

    // The pose at renderNs (nowNs() clock), counted in the buffer's stats.
    std::optional<LivePose> sample(std::int64_t renderNs) { return buffer_.sample(renderNs); }
    const LivePoseBuffer& buffer() const { return buffer_; }
    const NetFdmCounters& counters() const { return counters_; }

    // Called for each accepted packet, in arrival order (the recorder of `skylit listen`).
    std::function<void(const LivePacket&)> onAccepted;

    static std::int64_t nowNs();  // CLOCK_REALTIME, nanoseconds since 1970

private:
    NetFdmEndpoint endpoint_;
    int fd_ = -1;
    std::uint16_t port_ = 0;
    LivePoseBuffer buffer_;
    NetFdmCounters counters_;
    std::uint32_t kernelDropsSeen_ = 0;
    std::vector<NetFdmDatagram> drain_;  // poll()'s datagrams, kept for their capacity
    std::optional<NetFdmSender> sender_;
    std::int64_t senderLastNs_ = 0;  // the locked sender's latest datagram
};

// One line for people: "received N, accepted A, dropped D (wrong_size a, ...), restarts R".
std::string describe(const NetFdmCounters& c);

}  // namespace skylit::sim
