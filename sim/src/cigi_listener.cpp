// The CIGI UDP listener: spec parsing, a non-blocking bound socket, the drain loop that
// stamps, checks the sender and applies each datagram, and the Start of Frame reply
// (sim/cigi_listener.h).
#include "sim/cigi_listener.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>

#include <unistd.h>
#include <algorithm>
#include <string>

#include "base/error.h"
#include "sim/input_limits.h"
#include "udp_socket.h"

namespace skylit::sim::cigi {

namespace {

constexpr std::string_view kSpecPrefix = "cigi:udp:";
constexpr const char* kSpecForm =
    "expected cigi:udp:[HOST:]PORT[,reply=ADDR:PORT][,from=ADDR[:PORT]][,view=N][,sync] (HOST the IPv4 address "
    "to bind, 127.0.0.1 when absent; reply= where Start of Frame goes, the host's own address and port when "
    "absent; from= the only host taken; view= the host view drawn, 0..65535; sync: one frame per host frame; "
    "PORT 0..65535)";
constexpr std::size_t kMaxDatagramBytes = 65536;  // above UDP's 65 507-byte payload

}  // namespace

Endpoint parseSpec(std::string_view spec) {
    if (spec.substr(0, kSpecPrefix.size()) != kSpecPrefix) udp::badSpec(spec, "unknown protocol", kSpecForm);
    const udp::BindPart bindPart = udp::parseBindPart(spec, spec.substr(kSpecPrefix.size()), kSpecForm);
    Endpoint ep;
    ep.spec = std::string(spec);
    ep.host = bindPart.host;
    ep.port = bindPart.port;
    for (const std::string_view option : bindPart.options) {
        constexpr std::string_view kReply = "reply=", kFrom = "from=", kView = "view=";
        if (option.substr(0, kReply.size()) == kReply) {
            if (ep.reply) udp::badSpec(spec, "reply= is given twice", kSpecForm);
            ep.reply = udp::parseSender(spec, option.substr(kReply.size()), true, "reply=", "is no port to send to",
                                        kSpecForm);
        } else if (option.substr(0, kFrom.size()) == kFrom) {
            if (ep.from) udp::badSpec(spec, "from= is given twice", kSpecForm);
            ep.from = udp::parseSender(spec, option.substr(kFrom.size()), false,
                                       "from=", "is no sender's port (leave the port out for any)", kSpecForm);
        } else if (option.substr(0, kView.size()) == kView) {
            if (ep.view) udp::badSpec(spec, "view= is given twice", kSpecForm);
            const std::string_view digits = option.substr(kView.size());
            unsigned long id = 0;
            const bool ok = !digits.empty() && digits.size() <= 5 &&
                            digits.find_first_not_of("0123456789") == std::string_view::npos &&
                            (id = std::stoul(std::string(digits))) <= 65535;
            if (!ok) udp::badSpec(spec, "view=" + std::string(digits) + " is no view id", kSpecForm);
            ep.view = static_cast<std::uint16_t>(id);
        } else if (option == "sync") {
            if (ep.sync) udp::badSpec(spec, "sync is given twice", kSpecForm);
            ep.sync = true;
        } else {
            udp::badSpec(spec,
                         "unknown option '" + std::string(option) + "' (the options are reply=, from=, view= and sync)",
                         kSpecForm);
        }
    }
    return ep;
}

Listener::Listener(const Endpoint& endpoint, SessionOptions options)
    : endpoint_(endpoint), session_(options), buffer_(kMaxDatagramBytes) {
    fd_ = udp::bindUdp(endpoint.spec, endpoint.host, endpoint.port, "another IG or listener?", port_);
}

Listener::~Listener() {
    if (fd_ >= 0) close(fd_);
}

bool Listener::waitReadable(int timeoutMs) const {
    return udp::waitReadable(fd_, timeoutMs);
}

std::size_t Listener::poll(std::size_t maxDatagrams) {
    std::size_t n = 0;
    while (n < maxDatagrams) {
        const udp::Received got = udp::receiveOne(fd_, buffer_, false, kernelDropsSeen_);
        if (got.size < 0) break;  // empty (EAGAIN) or an error: tried again next poll
        ++n;
        counters_.received += got.newKernelDrops;
        session_.countDrop(Drop::QueueFull, static_cast<long>(got.newKernelDrops));
        const std::int64_t receiveNs = got.receiveNs != 0 ? got.receiveNs : nowNs();
        // No UDP payload exceeds the 64 KiB buffer; min() keeps that an assumption, not a read.
        const std::size_t size = std::min(static_cast<std::size_t>(got.size), buffer_.size());
        ingest(std::span<const std::uint8_t>(buffer_.data(), size), got.sender, receiveNs);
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
