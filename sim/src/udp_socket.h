// The UDP plumbing both live inputs share (sim/net_fdm_listener.h, sim/cigi_listener.h):
// the "[HOST:]PORT" and "ADDR[:PORT]" parts of a spec, a bound non-blocking socket that asks
// the kernel for receive stamps and overflow counts, and one recvmsg with both read back.
// Private to sim.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "sim/net_fdm_listener.h"

namespace skylit::sim::udp {

// Throws InputError "SPEC: WHY; FORM".
[[noreturn]] void badSpec(std::string_view spec, const std::string& why, std::string_view form);
// "0".."65535".
std::uint16_t parsePort(std::string_view spec, std::string_view text, std::string_view form);
// A dotted IPv4 address, in host byte order.
std::uint32_t parseAddress(std::string_view spec, const std::string& text, std::string_view form);

// The part of a spec after its "proto:udp:" prefix: "[HOST:]PORT", then the options, one per
// comma (a trailing comma gives an empty one, which no caller knows: an error there).
struct BindPart {
    std::string host = "127.0.0.1";  // this machine only, unless HOST is given
    std::uint16_t port = 0;
    std::vector<std::string_view> options;  // views into the spec
};
BindPart parseBindPart(std::string_view spec, std::string_view rest, std::string_view form);
// "ADDR[:PORT]" (an option's value). Without a port: port 0, or an error when portRequired.
// A port of 0 is an error whose reason is `portZeroWhy`.
NetFdmSender parseSender(std::string_view spec, std::string_view value, bool portRequired, std::string_view what,
                         std::string_view portZeroWhy, std::string_view form);

// A non-blocking, close-on-exec UDP socket bound to host:port, with SO_TIMESTAMPNS and
// SO_RXQ_OVFL asked for (both optional). Throws InputError naming the spec when the address
// is not local, the port is in use (`inUseHint` says by what, probably) or the socket cannot
// be made. boundPort: the port bound (the system's pick for port 0).
int bindUdp(const std::string& spec, const std::string& host, std::uint16_t port, std::string_view inUseHint,
            std::uint16_t& boundPort);

// One recvmsg with MSG_DONTWAIT (and MSG_PEEK when asked). size: the datagram's real length
// (MSG_TRUNC: it may exceed the buffer, of which min(size, buffer) bytes were filled), or -1
// when nothing was read. receiveNs: the kernel's stamp, else 0. newKernelDrops: datagrams the
// kernel dropped since the last call (kernelDropsSeen is the running total it keeps; a peek
// leaves both alone).
struct Received {
    std::ptrdiff_t size = -1;
    NetFdmSender sender;
    std::int64_t receiveNs = 0;
    std::uint32_t newKernelDrops = 0;
};
Received receiveOne(int fd, std::span<std::uint8_t> buffer, bool peek, std::uint32_t& kernelDropsSeen);

// Blocks until a datagram is queued on fd or timeoutMs passes (0: just looks); true when one is.
bool waitReadable(int fd, int timeoutMs);

}  // namespace skylit::sim::udp
