// The native-FDM UDP listener: spec parsing, a non-blocking bound socket, and the drain
// loop that stamps, parses, counts and buffers each datagram (sim/net_fdm_listener.h).
#include "sim/net_fdm_listener.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstring>

#include "base/error.h"
#include "sim/input_limits.h"

namespace skylit::sim {

namespace {

constexpr std::string_view kSpecPrefix = "native-fdm:udp:";
constexpr const char* kSpecForm =
    "expected native-fdm:udp:[HOST:]PORT[,from=ADDR[:PORT]] (HOST the IPv4 address to bind, "
    "127.0.0.1 when absent; ADDR the IPv4 address of the only sender taken; PORT 0..65535)";

[[noreturn]] void badSpec(std::string_view spec, const std::string& why) {
    throw InputError(std::string(spec) + ": " + why + "; " + kSpecForm);
}

std::int64_t nsFromTimespec(const timespec& ts) {
    return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

std::uint16_t parsePort(std::string_view spec, std::string_view text) {
    unsigned value = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (text.empty() || ec != std::errc() || end != text.data() + text.size() || value > 65535)
        badSpec(spec, std::string("'").append(text).append("' is not a port"));
    return static_cast<std::uint16_t>(value);
}

std::uint32_t parseAddress(std::string_view spec, const std::string& text) {
    in_addr addr{};
    if (inet_pton(AF_INET, text.c_str(), &addr) != 1) badSpec(spec, "'" + text + "' is not an IPv4 address");
    return ntohl(addr.s_addr);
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
    if (spec.substr(0, kSpecPrefix.size()) != kSpecPrefix) badSpec(spec, "unknown protocol");
    std::string_view rest = spec.substr(kSpecPrefix.size());
    NetFdmEndpoint ep;
    ep.spec = std::string(spec);
    const auto comma = rest.find(',');
    std::string_view options = comma == std::string_view::npos ? std::string_view{} : rest.substr(comma + 1);
    rest = rest.substr(0, comma);
    const auto colon = rest.rfind(':');
    std::string_view portText = rest;
    if (colon != std::string_view::npos) {
        ep.host = std::string(rest.substr(0, colon));
        portText = rest.substr(colon + 1);
        parseAddress(spec, ep.host);
    }
    ep.port = parsePort(spec, portText);
    for (bool more = comma != std::string_view::npos; more;) {
        const auto end = options.find(',');
        const std::string_view option = options.substr(0, end);
        more = end != std::string_view::npos;
        if (more) options = options.substr(end + 1);
        constexpr std::string_view kFrom = "from=";
        if (option.substr(0, kFrom.size()) != kFrom)
            badSpec(spec, "unknown option '" + std::string(option) + "' (the only option is from=)");
        if (ep.from) badSpec(spec, "from= is given twice");
        const std::string_view value = option.substr(kFrom.size());
        const auto at = value.find(':');
        NetFdmSender from;
        from.address = parseAddress(spec, std::string(value.substr(0, at)));
        if (at != std::string_view::npos) {
            from.port = parsePort(spec, value.substr(at + 1));
            if (from.port == 0) badSpec(spec, "from= port 0 is no sender's port (leave the port out for any)");
        }
        ep.from = from;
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
    const std::string where = endpoint.spec;
    fd_ = socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
    if (fd_ < 0) throw InputError(where + ": cannot create a UDP socket: " + std::strerror(errno));
    const int on = 1;
    // Kernel receive stamps and the count of datagrams the kernel dropped on overflow; both
    // are optional (a kernel without them gives the read time and no overflow count).
    (void)setsockopt(fd_, SOL_SOCKET, SO_TIMESTAMPNS, &on, sizeof on);
    (void)setsockopt(fd_, SOL_SOCKET, SO_RXQ_OVFL, &on, sizeof on);
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_port = htons(endpoint.port);
    if (inet_pton(AF_INET, endpoint.host.c_str(), &addr.sin_addr) != 1) {
        close(fd_);
        throw InputError(where + ": '" + endpoint.host + "' is not an IPv4 address");
    }
    if (bind(fd_, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) != 0) {
        const int err = errno;
        close(fd_);
        if (err == EADDRINUSE)
            throw InputError(where + ": UDP port " + std::to_string(endpoint.port) +
                             " is already in use (another listener or fgfs instance?); expected a free port");
        if (err == EADDRNOTAVAIL) throw InputError(where + ": " + endpoint.host + " is not an address of this machine");
        throw InputError(where + ": cannot bind: " + std::strerror(err));
    }
    sockaddr_in bound{};
    socklen_t len = sizeof bound;
    getsockname(fd_, reinterpret_cast<sockaddr*>(&bound), &len);
    port_ = ntohs(bound.sin_port);
}

NetFdmListener::~NetFdmListener() {
    if (fd_ >= 0) close(fd_);
}

bool NetFdmListener::waitReadable(int timeoutMs) const {
    pollfd p{fd_, POLLIN, 0};
    return ::poll(&p, 1, timeoutMs) > 0 && (p.revents & POLLIN);
}

std::size_t NetFdmListener::poll(std::size_t maxPackets) {
    alignas(cmsghdr) char control[256];
    // One recvmsg into `d`; false when the queue is empty (EAGAIN) or on any other error
    // (tried again next poll). A peek leaves the datagram queued and counts nothing.
    const auto read = [&](NetFdmDatagram& d, bool peek) {
        // MSG_TRUNC makes recvmsg return the datagram's real length, past the buffer's.
        iovec iov{d.bytes.data(), d.bytes.size()};
        sockaddr_in from{};
        msghdr msg{};
        msg.msg_name = &from;
        msg.msg_namelen = sizeof from;
        msg.msg_iov = &iov;
        msg.msg_iovlen = 1;
        msg.msg_control = control;
        msg.msg_controllen = sizeof control;
        const ssize_t got = recvmsg(fd_, &msg, MSG_DONTWAIT | MSG_TRUNC | (peek ? MSG_PEEK : 0));
        if (got < 0) return false;
        d.receiveNs = 0;
        for (cmsghdr* c = CMSG_FIRSTHDR(&msg); c; c = CMSG_NXTHDR(&msg, c)) {
            if (c->cmsg_level != SOL_SOCKET) continue;
            if (c->cmsg_type == SCM_TIMESTAMPNS) {
                timespec ts{};
                std::memcpy(&ts, CMSG_DATA(c), sizeof ts);
                d.receiveNs = nsFromTimespec(ts);
            } else if (c->cmsg_type == SO_RXQ_OVFL && !peek) {
                std::uint32_t drops = 0;
                std::memcpy(&drops, CMSG_DATA(c), sizeof drops);
                // A running total since the socket opened (it wraps at 2^32).
                const std::uint32_t fresh = drops - kernelDropsSeen_;
                kernelDropsSeen_ = drops;
                counters_.received += fresh;
                counters_.dropped[static_cast<std::size_t>(NetFdmDrop::QueueFull)] += fresh;
            }
        }
        if (d.receiveNs == 0) d.receiveNs = nowNs();  // no kernel stamp: the read time, an upper bound
        d.size = std::min(static_cast<std::size_t>(got), d.bytes.size());
        d.sender = {};
        if (msg.msg_namelen >= sizeof(sockaddr_in) && from.sin_family == AF_INET)
            d.sender = {ntohl(from.sin_addr.s_addr), ntohs(from.sin_port)};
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
