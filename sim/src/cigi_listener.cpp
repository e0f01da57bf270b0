// The CIGI UDP listener: spec parsing, a non-blocking bound socket, the drain loop that
// stamps, checks the sender and applies each datagram, and the Start of Frame reply
// (sim/cigi_listener.h).
#include "sim/cigi_listener.h"

#include <arpa/inet.h>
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

namespace skylit::sim::cigi {

namespace {

constexpr std::string_view kSpecPrefix = "cigi:udp:";
constexpr const char* kSpecForm =
    "expected cigi:udp:[HOST:]PORT[,reply=ADDR:PORT][,from=ADDR[:PORT]] (HOST the IPv4 address to bind, "
    "127.0.0.1 when absent; reply= where Start of Frame goes, the host's own address and port when absent; "
    "from= the only host taken; PORT 0..65535)";
constexpr std::size_t kMaxDatagramBytes = 65536;  // above UDP's 65 507-byte payload

[[noreturn]] void badSpec(std::string_view spec, const std::string& why) {
    throw InputError(std::string(spec) + ": " + why + "; " + kSpecForm);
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

// "ADDR[:PORT]"; the port required or not.
NetFdmSender parseSender(std::string_view spec, std::string_view value, bool portRequired, std::string_view what) {
    const auto at = value.find(':');
    NetFdmSender s;
    s.address = parseAddress(spec, std::string(value.substr(0, at)));
    if (at == std::string_view::npos) {
        if (portRequired) badSpec(spec, std::string(what) + " needs a port (ADDR:PORT)");
        return s;
    }
    s.port = parsePort(spec, value.substr(at + 1));
    if (s.port == 0) badSpec(spec, std::string(what) + " port 0 is no port to send to or from");
    return s;
}

}  // namespace

Endpoint parseSpec(std::string_view spec) {
    if (spec.substr(0, kSpecPrefix.size()) != kSpecPrefix) badSpec(spec, "unknown protocol");
    std::string_view rest = spec.substr(kSpecPrefix.size());
    Endpoint ep;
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
        constexpr std::string_view kReply = "reply=", kFrom = "from=";
        if (option.substr(0, kReply.size()) == kReply) {
            if (ep.reply) badSpec(spec, "reply= is given twice");
            ep.reply = parseSender(spec, option.substr(kReply.size()), true, "reply=");
        } else if (option.substr(0, kFrom.size()) == kFrom) {
            if (ep.from) badSpec(spec, "from= is given twice");
            ep.from = parseSender(spec, option.substr(kFrom.size()), false, "from=");
        } else {
            badSpec(spec, "unknown option '" + std::string(option) + "' (the options are reply= and from=)");
        }
    }
    return ep;
}

Listener::Listener(const Endpoint& endpoint, SessionOptions options)
    : endpoint_(endpoint), session_(options), buffer_(kMaxDatagramBytes) {
    const std::string where = endpoint.spec;
    fd_ = socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
    if (fd_ < 0) throw InputError(where + ": cannot create a UDP socket: " + std::strerror(errno));
    const int on = 1;
    // Optional, as in NetFdmListener: without them the read time and no overflow count.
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
                             " is already in use (another IG or listener?); expected a free port");
        if (err == EADDRNOTAVAIL) throw InputError(where + ": " + endpoint.host + " is not an address of this machine");
        throw InputError(where + ": cannot bind: " + std::strerror(err));
    }
    sockaddr_in bound{};
    socklen_t len = sizeof bound;
    getsockname(fd_, reinterpret_cast<sockaddr*>(&bound), &len);
    port_ = ntohs(bound.sin_port);
}

Listener::~Listener() {
    if (fd_ >= 0) close(fd_);
}

bool Listener::waitReadable(int timeoutMs) const {
    pollfd p{fd_, POLLIN, 0};
    return ::poll(&p, 1, timeoutMs) > 0 && (p.revents & POLLIN);
}

std::size_t Listener::poll(std::size_t maxDatagrams) {
    alignas(cmsghdr) char control[256];
    std::size_t n = 0;
    while (n < maxDatagrams) {
        iovec iov{buffer_.data(), buffer_.size()};
        sockaddr_in from{};
        msghdr msg{};
        msg.msg_name = &from;
        msg.msg_namelen = sizeof from;
        msg.msg_iov = &iov;
        msg.msg_iovlen = 1;
        msg.msg_control = control;
        msg.msg_controllen = sizeof control;
        const ssize_t got = recvmsg(fd_, &msg, MSG_DONTWAIT);
        if (got < 0) break;  // empty (EAGAIN) or an error: tried again next poll
        ++n;
        std::int64_t receiveNs = 0;
        for (cmsghdr* c = CMSG_FIRSTHDR(&msg); c; c = CMSG_NXTHDR(&msg, c)) {
            if (c->cmsg_level != SOL_SOCKET) continue;
            if (c->cmsg_type == SCM_TIMESTAMPNS) {
                timespec ts{};
                std::memcpy(&ts, CMSG_DATA(c), sizeof ts);
                receiveNs = static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
            } else if (c->cmsg_type == SO_RXQ_OVFL) {
                std::uint32_t drops = 0;
                std::memcpy(&drops, CMSG_DATA(c), sizeof drops);
                const std::uint32_t fresh = drops - kernelDropsSeen_;  // a running total; wraps at 2^32
                kernelDropsSeen_ = drops;
                counters_.received += fresh;
                session_.countDrop(Drop::QueueFull, static_cast<long>(fresh));
            }
        }
        if (receiveNs == 0) receiveNs = nowNs();
        NetFdmSender sender;
        if (msg.msg_namelen >= sizeof(sockaddr_in) && from.sin_family == AF_INET)
            sender = {ntohl(from.sin_addr.s_addr), ntohs(from.sin_port)};
        ingest(std::span<const std::uint8_t>(buffer_.data(), static_cast<std::size_t>(got)), sender, receiveNs);
    }
    return n;
}

void Listener::ingest(std::span<const std::uint8_t> datagram, const NetFdmSender& sender, std::int64_t receiveNs) {
    ++counters_.received;
    const auto& from = endpoint_.from;
    if (from && (sender.address != from->address || (from->port != 0 && sender.port != from->port)))
        return session_.countDrop(Drop::ForeignSender);
    const bool locked = sender_ && *sender_ == sender;
    const bool pinned = from && from->port != 0;
    if (sender_ && !locked &&
        (pinned || static_cast<double>(receiveNs - senderLastNs_) * 1e-9 < limits::kLiveSenderSilenceS))
        return session_.countDrop(Drop::ForeignSender);
    const Decoded decoded = decode(datagram);
    if (decoded.igControl && !locked) {
        // The first datagram that decodes locks the listener; a new host after the locked one
        // fell silent takes it over, and the session starts afresh.
        if (sender_) {
            session_.restart();
            ++counters_.takeovers;
        }
        sender_ = sender;
    }
    if (sender_ && *sender_ == sender) senderLastNs_ = std::max(senderLastNs_, receiveNs);
    session_.apply(decoded, receiveNs);
}

StartOfFrame Listener::nextStartOfFrame(std::int64_t nowNs) const {
    StartOfFrame s;
    const auto& ig = session_.lastIgControl();
    s.databaseNumber = ig ? ig->databaseNumber : 0;
    s.igMode = ig && ig->igMode == IgMode::Standby ? IgMode::Standby : IgMode::Operate;
    s.igFrame = igFrame_;
    s.timestampValid = true;
    const std::int64_t sinceNs = clockStartNs_ ? nowNs - *clockStartNs_ : 0;
    s.timestampTicks = static_cast<std::uint32_t>(static_cast<std::uint64_t>(std::max<std::int64_t>(sinceNs, 0)) /
                                                  static_cast<std::uint64_t>(kTimestampTickNs));
    s.lastHostFrame = ig ? ig->hostFrame : 0;
    return s;
}

bool Listener::sendStartOfFrame(std::int64_t nowNs) {
    if (!clockStartNs_) clockStartNs_ = nowNs;
    const StartOfFrame s = nextStartOfFrame(nowNs);
    ++igFrame_;
    const std::optional<NetFdmSender> to = endpoint_.reply ? endpoint_.reply : sender_;
    if (!to) {
        ++counters_.sofUnsent;
        return false;
    }
    const auto& ig = session_.lastIgControl();
    const auto wire = encodeStartOfFrame(s, ig ? ig->senderOrder : std::endian::big);
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_port = htons(to->port);
    addr.sin_addr.s_addr = htonl(to->address);
    const ssize_t sent = sendto(fd_, wire.data(), wire.size(), MSG_DONTWAIT, reinterpret_cast<const sockaddr*>(&addr),
                                sizeof addr);
    if (sent != static_cast<ssize_t>(wire.size())) {
        ++counters_.sofUnsent;
        return false;
    }
    ++counters_.sofSent;
    return true;
}

std::string describe(const Listener& l) {
    const ListenerCounters& c = l.counters();
    const SessionStats& s = l.session().stats();
    std::string out = "received " + std::to_string(c.received) + " datagrams from host " +
                      (l.sender() ? toString(*l.sender()) : std::string("none")) + "; start of frame sent " +
                      std::to_string(c.sofSent) + ", unsent " + std::to_string(c.sofUnsent) + "\n";
    out += describe(l.session().counters());
    out += "host frames " + std::to_string(s.hostFrames) + ", restarts " + std::to_string(s.restarts) + ", takeovers " +
           std::to_string(c.takeovers) + ", resets " + std::to_string(s.resets) + "; entities created " +
           std::to_string(s.entitiesCreated) + ", removed " + std::to_string(s.entitiesRemoved) + ", now " +
           std::to_string(l.session().entityCount()) + "; attach chains broken " + std::to_string(s.attachBroken) +
           ", articulated-part rates ignored " + std::to_string(s.articulatedRates) + "\n";
    return out;
}

}  // namespace skylit::sim::cigi
