// The shared UDP plumbing of the live inputs (udp_socket.h).
#include "udp_socket.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <time.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstring>

#include "base/error.h"

namespace skylit::sim::udp {

void badSpec(std::string_view spec, const std::string& why, std::string_view form) {
    throw InputError(std::string(spec) + ": " + why + "; " + std::string(form));
}

std::uint16_t parsePort(std::string_view spec, std::string_view text, std::string_view form) {
    unsigned value = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (text.empty() || ec != std::errc() || end != text.data() + text.size() || value > 65535)
        badSpec(spec, std::string("'").append(text).append("' is not a port"), form);
    return static_cast<std::uint16_t>(value);
}

std::uint32_t parseAddress(std::string_view spec, const std::string& text, std::string_view form) {
    in_addr addr{};
    if (inet_pton(AF_INET, text.c_str(), &addr) != 1) badSpec(spec, "'" + text + "' is not an IPv4 address", form);
    return ntohl(addr.s_addr);
}

BindPart parseBindPart(std::string_view spec, std::string_view rest, std::string_view form) {
    BindPart out;
    const auto comma = rest.find(',');
    for (std::string_view options = rest.substr(comma == std::string_view::npos ? rest.size() : comma);
         !options.empty();) {
        options.remove_prefix(1);  // the comma
        const auto end = options.find(',');
        out.options.push_back(options.substr(0, end));
        options = end == std::string_view::npos ? std::string_view{} : options.substr(end);
    }
    rest = rest.substr(0, comma);
    const auto colon = rest.rfind(':');
    std::string_view portText = rest;
    if (colon != std::string_view::npos) {
        out.host = std::string(rest.substr(0, colon));
        portText = rest.substr(colon + 1);
        parseAddress(spec, out.host, form);
    }
    out.port = parsePort(spec, portText, form);
    return out;
}

NetFdmSender parseSender(std::string_view spec, std::string_view value, bool portRequired, std::string_view what,
                         std::string_view portZeroWhy, std::string_view form) {
    const auto at = value.find(':');
    NetFdmSender s;
    s.address = parseAddress(spec, std::string(value.substr(0, at)), form);
    if (at == std::string_view::npos) {
        if (portRequired) badSpec(spec, std::string(what) + " needs a port (ADDR:PORT)", form);
        return s;
    }
    s.port = parsePort(spec, value.substr(at + 1), form);
    if (s.port == 0) badSpec(spec, std::string(what) + " port 0 " + std::string(portZeroWhy), form);
    return s;
}

int bindUdp(const std::string& spec, const std::string& host, std::uint16_t port, std::string_view inUseHint,
            std::uint16_t& boundPort) {
    const int fd = socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
    if (fd < 0) throw InputError(spec + ": cannot create a UDP socket: " + std::strerror(errno));
    const int on = 1;
    // Kernel receive stamps and the count of datagrams the kernel dropped on overflow; both
    // are optional (a kernel without them gives the read time and no overflow count).
    (void)setsockopt(fd, SOL_SOCKET, SO_TIMESTAMPNS, &on, sizeof on);
    (void)setsockopt(fd, SOL_SOCKET, SO_RXQ_OVFL, &on, sizeof on);
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_port = htons(port);
    if (inet_pton(AF_INET, host.c_str(), &addr.sin_addr) != 1) {
        close(fd);
        throw InputError(spec + ": '" + host + "' is not an IPv4 address");
    }
    if (bind(fd, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) != 0) {
        const int err = errno;
        close(fd);
        if (err == EADDRINUSE)
            throw InputError(spec + ": UDP port " + std::to_string(port) + " is already in use (" +
                             std::string(inUseHint) + "); expected a free port");
        if (err == EADDRNOTAVAIL) throw InputError(spec + ": " + host + " is not an address of this machine");
        throw InputError(spec + ": cannot bind: " + std::strerror(err));
    }
    sockaddr_in bound{};
    socklen_t len = sizeof bound;
    getsockname(fd, reinterpret_cast<sockaddr*>(&bound), &len);
    boundPort = ntohs(bound.sin_port);
    return fd;
}

Received receiveOne(int fd, std::span<std::uint8_t> buffer, bool peek, std::uint32_t& kernelDropsSeen) {
    alignas(cmsghdr) char control[256];
    iovec iov{buffer.data(), buffer.size()};
    sockaddr_in from{};
    msghdr msg{};
    msg.msg_name = &from;
    msg.msg_namelen = sizeof from;
    msg.msg_iov = &iov;
    msg.msg_iovlen = 1;
    msg.msg_control = control;
    msg.msg_controllen = sizeof control;
    Received out;
    const ssize_t got = recvmsg(fd, &msg, MSG_DONTWAIT | MSG_TRUNC | (peek ? MSG_PEEK : 0));
    if (got < 0) return out;
    out.size = got;
    for (cmsghdr* c = CMSG_FIRSTHDR(&msg); c; c = CMSG_NXTHDR(&msg, c)) {
        if (c->cmsg_level != SOL_SOCKET) continue;
        if (c->cmsg_type == SCM_TIMESTAMPNS) {
            timespec ts{};
            std::memcpy(&ts, CMSG_DATA(c), sizeof ts);
            out.receiveNs = static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
        } else if (c->cmsg_type == SO_RXQ_OVFL && !peek) {
            std::uint32_t drops = 0;
            std::memcpy(&drops, CMSG_DATA(c), sizeof drops);
            // A running total since the socket opened (it wraps at 2^32).
            out.newKernelDrops = drops - kernelDropsSeen;
            kernelDropsSeen = drops;
        }
    }
    if (msg.msg_namelen >= sizeof(sockaddr_in) && from.sin_family == AF_INET)
        out.sender = {ntohl(from.sin_addr.s_addr), ntohs(from.sin_port)};
    return out;
}

bool waitReadable(int fd, int timeoutMs) {
    pollfd p{fd, POLLIN, 0};
    return ::poll(&p, 1, timeoutMs) > 0 && (p.revents & POLLIN);
}

}  // namespace skylit::sim::udp
