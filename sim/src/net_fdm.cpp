// The FGNetFDM codec: byte order and validation of one native-FDM datagram
// (sim/net_fdm.h has the layout, the units and the limits).
#include "sim/net_fdm.h"

#include <bit>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <numbers>
#include <utility>

namespace skylit::sim {

namespace {

// The three doubles sit at bytes 8..31; every other field is a 4-byte word. So converting
// between the wire and the host is a reversal of each 8-byte field and each 4-byte one,
// whatever the field's type, and the same walk serves both directions.
constexpr std::size_t kDoublesBegin = offsetof(NetFdm, longitude);
constexpr std::size_t kDoublesEnd = offsetof(NetFdm, agl);

void swapFieldsInPlace(std::uint8_t* bytes) {
    if constexpr (std::endian::native == std::endian::big) return;
    std::size_t off = 0;
    while (off < kNetFdmPacketBytes) {
        const std::size_t width = (off >= kDoublesBegin && off < kDoublesEnd) ? 8 : 4;
        for (std::size_t i = 0; i < width / 2; ++i) std::swap(bytes[off + i], bytes[off + width - 1 - i]);
        off += width;
    }
}

bool finite(double x) {
    return std::isfinite(x);
}

}  // namespace

std::string_view toString(NetFdmDrop d) {
    switch (d) {
        case NetFdmDrop::WrongSize: return "wrong_size";
        case NetFdmDrop::UnknownVersion: return "unknown_version";
        case NetFdmDrop::NonFinite: return "non_finite";
        case NetFdmDrop::OutOfRange: return "out_of_range";
        case NetFdmDrop::Late: return "late";
        case NetFdmDrop::Duplicate: return "duplicate";
        case NetFdmDrop::QueueFull: return "queue_full";
        case NetFdmDrop::Jump: return "jump";
        case NetFdmDrop::ForeignSender: return "foreign_sender";
        case NetFdmDrop::Count_: break;
    }
    return "?";
}

NetFdmParse parseNetFdm(std::span<const std::uint8_t> bytes) {
    NetFdmParse out;
    if (bytes.size() != kNetFdmPacketBytes) {
        out.reason = NetFdmDrop::WrongSize;
        return out;
    }
    std::array<std::uint8_t, kNetFdmPacketBytes> host;
    std::memcpy(host.data(), bytes.data(), kNetFdmPacketBytes);
    swapFieldsInPlace(host.data());
    NetFdm p;
    std::memcpy(&p, host.data(), kNetFdmPacketBytes);
    if (p.version != kNetFdmVersion24 && p.version != kNetFdmVersion25) {
        out.reason = NetFdmDrop::UnknownVersion;
        return out;
    }
    const double pose[] = {p.latitude, p.longitude, p.altitude, p.phi, p.theta, p.psi, p.v_north, p.v_east, p.v_down};
    for (double x : pose) {
        if (!finite(x)) {
            out.reason = NetFdmDrop::NonFinite;
            return out;
        }
    }
    constexpr double pi = std::numbers::pi;
    const bool inRange = std::abs(p.latitude) <= pi / 2 && std::abs(p.longitude) <= pi &&
                         p.altitude >= kNetFdmMinAltitudeM && p.altitude <= kNetFdmMaxAltitudeM &&
                         std::abs(p.phi) <= kNetFdmMaxAngleRad && std::abs(p.psi) <= kNetFdmMaxAngleRad &&
                         std::abs(p.theta) <= kNetFdmMaxPitchRad && std::abs(p.v_north) <= kNetFdmMaxSpeedFps &&
                         std::abs(p.v_east) <= kNetFdmMaxSpeedFps && std::abs(p.v_down) <= kNetFdmMaxSpeedFps;
    if (!inRange) {
        out.reason = NetFdmDrop::OutOfRange;
        return out;
    }
    out.packet = p;
    return out;
}

std::array<std::uint8_t, kNetFdmPacketBytes> encodeNetFdm(const NetFdm& p) {
    std::array<std::uint8_t, kNetFdmPacketBytes> wire;
    std::memcpy(wire.data(), &p, kNetFdmPacketBytes);
    swapFieldsInPlace(wire.data());
    return wire;
}

}  // namespace skylit::sim
