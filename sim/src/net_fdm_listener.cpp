// The native-FDM UDP listener: spec parsing, a non-blocking bound socket, and the drain
// loop that stamps, parses, counts and buffers each datagram (sim/net_fdm_listener.h).
#include "sim/net_fdm_listener.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "base/error.h"
#include "sim/input_limits.h"
#include "udp_socket.h"

namespace skylit::sim {

namespace {

constexpr std::string_view kSpecPrefix = "native-fdm:udp:";
constexpr const char* kSpecForm =
    "expected native-fdm:udp:[HOST:]PORT[,from=ADDR[:PORT]] (HOST the IPv4 address to bind, "
    "127.0.0.1 when absent; ADDR the IPv4 address of the only sender taken; PORT 0..65535)";

std::int64_t nsFromTimespec(const timespec& ts) {
    return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

}  // namespace

std::string toString(const NetFdmSender& s) {
    in_addr a{};
    a.s_addr = htonl(s.address);
    char text[INET_ADDRSTRLEN] = {};
    inet_ntop(AF_INET, &a, text, sizeof text);
    return std::string(text) + ":" + std::to_string(s.port);
}

NetFdmEndpoint parseNetFdmSpec(std::string_view spec) {
    if (spec.substr(0, kSpecPrefix.size()) != kSpecPrefix) udp::badSpec(spec, "unknown protocol", kSpecForm);
    const udp::BindPart bindPart = udp::parseBindPart(spec, spec.substr(kSpecPrefix.size()), kSpecForm);
    NetFdmEndpoint ep;
    ep.spec = std::string(spec);
    ep.host = bindPart.host;
    ep.port = bindPart.port;
    for (const std::string_view option : bindPart.options) {
        constexpr std::string_view kFrom = "from=";
        if (option.substr(0, kFrom.size()) != kFrom)
            udp::badSpec(spec, "unknown option '" + std::string(option) + "' (the only option is from=)", kSpecForm);
        if (ep.from) udp::badSpec(spec, "from= is given twice", kSpecForm);
        ep.from = udp::parseSender(spec, option.substr(kFrom.size()), false,
                                   "from=", "is no sender's port (leave the port out for any)", kSpecForm);
    }
    return ep;
}

long NetFdmCounters::droppedTotal() const {
    long n = 0;
    for (long d : dropped) n += d;
    return n;
}

std::string describe(const NetFdmCounters& c) {
    std::string out = "received " + std::to_string(c.received) + ", accepted " + std::to_string(c.accepted) +
                      ", dropped " + std::to_string(c.droppedTotal());
    std::string why;
    for (std::size_t i = 0; i < kNetFdmDropKinds; ++i) {
        if (c.dropped[i] == 0) continue;
        if (!why.empty()) why += ", ";
        why.append(toString(static_cast<NetFdmDrop>(i))).append(" ").append(std::to_string(c.dropped[i]));
    }
    if (!why.empty()) out += " (" + why + ")";
    out += ", restarts " + std::to_string(c.restarts);
    return out;
}

std::int64_t NetFdmListener::nowNs() {
    timespec ts{};
    clock_gettime(CLOCK_REALTIME, &ts);
    return nsFromTimespec(ts);
}

NetFdmListener::NetFdmListener(const NetFdmEndpoint& endpoint, LivePoseOptions options)
    : endpoint_(endpoint), buffer_(options) {
    fd_ = udp::bindUdp(endpoint.spec, endpoint.host, endpoint.port, "another listener or fgfs instance?", port_);
}

NetFdmListener::~NetFdmListener() {
    if (fd_ >= 0) close(fd_);
}

bool NetFdmListener::waitReadable(int timeoutMs) const {
    return udp::waitReadable(fd_, timeoutMs);
}

std::size_t NetFdmListener::poll(std::size_t maxPackets) {
    // One datagram into `d`; false when the queue is empty (EAGAIN) or on any other error
    // (tried again next poll). A peek leaves the datagram queued and counts nothing.
    const auto read = [&](NetFdmDatagram& d, bool peek) {
        const udp::Received got = udp::receiveOne(fd_, d.bytes, peek, kernelDropsSeen_);
        if (got.size < 0) return false;
        counters_.received += got.newKernelDrops;
        counters_.dropped[static_cast<std::size_t>(NetFdmDrop::QueueFull)] += got.newKernelDrops;
        d.receiveNs = got.receiveNs != 0 ? got.receiveNs : nowNs();  // no kernel stamp: the read time, an upper bound
        d.size = std::min(static_cast<std::size_t>(got.size), d.bytes.size());
        d.sender = got.sender;
        return true;
    };
    std::size_t n = 0;
    while (n < maxPackets) {
        if (drain_.size() <= n) drain_.emplace_back();
        if (!read(drain_[n], false)) break;
        ++n;
    }
    // Stopped with datagrams still queued: the first of them bounds the last stamp read.
    std::optional<std::int64_t> nextQueuedNs;
    NetFdmDatagram next;
    if (n == maxPackets && n > 0 && read(next, true)) nextQueuedNs = next.receiveNs;
    ingestDrain(std::span<NetFdmDatagram>(drain_.data(), n), nextQueuedNs);
    return n;
}

void NetFdmListener::ingestDrain(std::span<NetFdmDatagram> drain, std::optional<std::int64_t> nextQueuedNs) {
    std::optional<std::int64_t> bound = nextQueuedNs;
    for (std::size_t i = drain.size(); i-- > 0;) {
        if (bound) drain[i].receiveNs = std::min(drain[i].receiveNs, *bound);
        bound = drain[i].receiveNs;
    }
    // A datagram longer than a packet was cut to one byte more: WrongSize either way.
    for (const NetFdmDatagram& d : drain)
        ingest(std::span<const std::uint8_t>(d.bytes.data(), d.size), d.sender, d.receiveNs);
}

void NetFdmListener::ingest(std::span<const std::uint8_t> datagram, const NetFdmSender& sender,
                            std::int64_t receiveNs) {
    ++counters_.received;
    const auto drop = [this](NetFdmDrop d) { ++counters_.dropped[static_cast<std::size_t>(d)]; };
    // The sender is checked before the bytes are parsed: a stranger's datagram, valid or not,
    // says nothing about this stream.
    const auto& from = endpoint_.from;
    if (from && (sender.address != from->address || (from->port != 0 && sender.port != from->port)))
        return drop(NetFdmDrop::ForeignSender);
    const bool locked = sender_ && *sender_ == sender;
    const bool pinned = from && from->port != 0;
    if (sender_ && !locked &&
        (pinned || static_cast<double>(receiveNs - senderLastNs_) * 1e-9 < limits::kLiveSenderSilenceS))
        return drop(NetFdmDrop::ForeignSender);
    if (locked) senderLastNs_ = std::max(senderLastNs_, receiveNs);
    const NetFdmParse parsed = datagram.size() > kNetFdmPacketBytes ? NetFdmParse{} : parseNetFdm(datagram);
    if (!parsed.packet) return drop(parsed.reason);
    if (!locked) {
        // The first valid packet locks the stream; a valid one from a new sender, once the
        // locked one has been silent long enough, takes it over, and the stream starts afresh.
        if (sender_) buffer_.restart();
        sender_ = sender;
        senderLastNs_ = receiveNs;
    }
    const auto dropped = buffer_.push(*parsed.packet, receiveNs);
    counters_.restarts = buffer_.restarts();
    if (dropped) return drop(*dropped);
    ++counters_.accepted;
    if (onAccepted) onAccepted(buffer_.packets().back());
}

}  // namespace skylit::sim
