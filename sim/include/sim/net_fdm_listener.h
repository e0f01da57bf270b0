// Receiving FlightGear's native FDM stream: a UDP socket bound to the port of a
// `native-fdm:udp:[HOST:]PORT` spec, drained without blocking, each datagram stamped with
// the kernel's receive time, parsed (sim/net_fdm.h), counted, and pushed into a
// LivePoseBuffer (sim/live_pose.h) that gives the pose at any render instant.
//
// Why in sim: it needs nothing but POSIX sockets and the codec, and both the headless run
// and the viewer (app) and a future live trajectory in scene must reach it; sim is below them all.
//
// Never blocks the caller: poll() reads with MSG_DONTWAIT until the socket is empty or
// maxPackets datagrams were read (the rest wait for the next poll, in the kernel's receive
// buffer, whose size bounds memory; what overflows it the kernel drops and reports through
// SO_RXQ_OVFL, counted here as QueueFull). No thread: the owner calls poll() once per frame
// (or waitReadable() first, where blocking is the point, as in `skylit listen`). The receive
// stamp is the kernel's (SO_TIMESTAMPNS, CLOCK_REALTIME), so the time a datagram waits
// before poll() reads it does not enter the pose; nowNs() is the same clock.
// Not thread-safe: one owner.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>

#include "sim/live_pose.h"
#include "sim/net_fdm.h"

namespace skylit::sim {

struct NetFdmEndpoint {
    std::string spec;               // as given, for messages
    std::string host = "0.0.0.0";   // IPv4 address to bind (all interfaces by default)
    std::uint16_t port = 0;         // 0: the system picks one (tests); see NetFdmListener::port()
};

// "native-fdm:udp:PORT" or "native-fdm:udp:HOST:PORT" (HOST an IPv4 address, PORT 0..65535).
// Throws InputError naming the spec and the expected form.
NetFdmEndpoint parseNetFdmSpec(std::string_view spec);

struct NetFdmCounters {
    long received = 0;  // datagrams read (and kernel overflow drops, which count as received)
    long accepted = 0;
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
};

// One line for people: "received N, accepted A, dropped D (wrong_size a, ...)".
std::string describe(const NetFdmCounters& c);

}  // namespace skylit::sim
