// FlightGear's native FDM packet (FGNetFDM, FlightGear src/Network/net_fdm.hxx), as sent by
// `fgfs --native-fdm=socket,out,HZ,HOST,PORT,udp`: its wire layout, and pure functions that
// parse and encode one packet (no sockets here; sim/net_fdm_listener.h receives them).
//
// Wire format, version 24 (FlightGear 2020.3, Debian 12): 408 bytes, every field in network
// byte order (big-endian). 32-bit integers through htonl; doubles and floats are their
// IEEE 754 bytes reversed as a whole (FlightGear's htond/htonf swap the two 32-bit halves
// of a double and byte-swap each, which on a little-endian host is the full 8-byte
// reversal), so the packet is plain big-endian IEEE. The `padding` word after `version`
// is sent as the sender's memory holds it and means nothing. Version 25 (a development
// build's bump, since reverted upstream) has the same size and offsets; only the three
// floats at bytes 88..99 changed meaning (v_wind_body_north/east/down, the body
// velocity relative to the air mass, became v_body_u/v/w, the body-frame ECEF velocity),
// and none of the fields read here moved, so both are accepted. Units are those of
// net_fdm.hxx: lat/lon geodetic radians, altitude metres above sea level, phi/theta/psi
// (roll, pitch, true heading: Z-Y-X in local NED, the convention of sim::HeadingPitchRoll)
// radians, v_north/v_east/v_down feet per second in local NED, cur_time whole Unix seconds.
//
// Validation (parseNetFdm): the size, the version, then every field used for the pose
// (lat, lon, altitude, phi, theta, psi, v_north, v_east, v_down) finite and within the
// ranges below; a failure names its reason (NetFdmDrop) and the packet is not returned.
// Fields not used for the pose are carried bit for bit (encode -> parse is exact).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

namespace skylit::sim {

inline constexpr std::size_t kNetFdmPacketBytes = 408;
inline constexpr std::uint32_t kNetFdmVersion24 = 24;
inline constexpr std::uint32_t kNetFdmVersion25 = 25;

// Range limits applied to the pose fields (out-of-range: NetFdmDrop::OutOfRange).
inline constexpr double kNetFdmMinAltitudeM = -2000.0;   // below the Dead Sea shore (-430 m), with margin
inline constexpr double kNetFdmMaxAltitudeM = 200000.0;  // above any aircraft; spacecraft are out of scope
inline constexpr double kNetFdmMaxAngleRad = 7.0;        // |phi|, |psi| (> 2 pi: any wrapped sender)
inline constexpr double kNetFdmMaxPitchRad = 3.2;        // |theta| (> pi: pitch is not clamped to 90 deg)
inline constexpr double kNetFdmMaxSpeedFps = 30000.0;    // |v_north|, |v_east|, |v_down| (about 9 km/s)

// The packet in host byte order, field for field as FGNetFDM v24 (names as net_fdm.hxx).
// Natural alignment puts every field at its wire offset, so the struct is the wire image
// (checked below); it is the one description of the layout.
struct NetFdm {
    static constexpr int kMaxEngines = 4, kMaxWheels = 3, kMaxTanks = 4;
    std::uint32_t version = kNetFdmVersion24;
    std::uint32_t padding = 0;
    double longitude = 0;  // geodetic, radians
    double latitude = 0;   // geodetic, radians
    double altitude = 0;   // above sea level, metres
    float agl = 0;         // above ground level, metres
    float phi = 0;         // roll, radians
    float theta = 0;       // pitch, radians
    float psi = 0;         // true heading, radians
    float alpha = 0, beta = 0;
    float phidot = 0, thetadot = 0, psidot = 0;         // rad/s
    float vcas = 0;                                     // knots
    float climb_rate = 0;                               // ft/s
    float v_north = 0, v_east = 0, v_down = 0;          // local NED, ft/s
    float v_body_1 = 0, v_body_2 = 0, v_body_3 = 0;     // v24: wind-relative body, v25: body u/v/w
    float A_X_pilot = 0, A_Y_pilot = 0, A_Z_pilot = 0;  // ft/s^2
    float stall_warning = 0, slip_deg = 0;
    std::uint32_t num_engines = 0;
    std::uint32_t eng_state[kMaxEngines] = {};
    float rpm[kMaxEngines] = {}, fuel_flow[kMaxEngines] = {}, fuel_px[kMaxEngines] = {}, egt[kMaxEngines] = {},
          cht[kMaxEngines] = {}, mp_osi[kMaxEngines] = {}, tit[kMaxEngines] = {}, oil_temp[kMaxEngines] = {},
          oil_px[kMaxEngines] = {};
    std::uint32_t num_tanks = 0;
    float fuel_quantity[kMaxTanks] = {};
    std::uint32_t num_wheels = 0;
    std::uint32_t wow[kMaxWheels] = {};
    float gear_pos[kMaxWheels] = {}, gear_steer[kMaxWheels] = {}, gear_compression[kMaxWheels] = {};
    std::uint32_t cur_time = 0;  // Unix seconds (whole), as FlightGear's SGTime holds it
    std::int32_t warp = 0;       // seconds added to real time by the sim's time warp
    float visibility = 0;        // metres
    float elevator = 0, elevator_trim_tab = 0, left_flap = 0, right_flap = 0, left_aileron = 0, right_aileron = 0,
          rudder = 0, nose_wheel = 0, speedbrake = 0, spoilers = 0;
};
static_assert(sizeof(NetFdm) == kNetFdmPacketBytes, "FGNetFDM v24 is 408 bytes");
static_assert(offsetof(NetFdm, longitude) == 8 && offsetof(NetFdm, altitude) == 24);
static_assert(offsetof(NetFdm, agl) == 32 && offsetof(NetFdm, psi) == 44);
static_assert(offsetof(NetFdm, v_north) == 76 && offsetof(NetFdm, v_body_1) == 88);
static_assert(offsetof(NetFdm, num_engines) == 120 && offsetof(NetFdm, num_tanks) == 284);
static_assert(offsetof(NetFdm, num_wheels) == 304 && offsetof(NetFdm, cur_time) == 356);
static_assert(offsetof(NetFdm, spoilers) == 404);

// Why a packet was dropped. The first four are parseNetFdm's; Late and Duplicate are the
// pose buffer's (sim/live_pose.h); QueueFull is the listener's (the kernel's receive buffer
// overflowed before the datagram was read, as SO_RXQ_OVFL reports).
enum class NetFdmDrop : std::uint8_t {
    WrongSize,       // not 408 bytes
    UnknownVersion,  // not 24 or 25
    NonFinite,       // a pose field is NaN or infinite
    OutOfRange,      // |lat| > pi/2, |lon| > pi, altitude, angles or speeds beyond the limits above
    Late,            // older than the newest accepted packet (out of order)
    Duplicate,       // the same bytes as an accepted packet still in the buffer
    QueueFull,       // dropped by the kernel: its receive buffer was full
    Jump,            // a step no aircraft could fly, or sim time rewound, not (yet) confirmed by the next
                     // packet
    ForeignSender,   // from another address or port than the stream is locked to
    Count_
};
inline constexpr std::size_t kNetFdmDropKinds = static_cast<std::size_t>(NetFdmDrop::Count_);
std::string_view toString(NetFdmDrop d);  // "wrong_size", "unknown_version", "non_finite", ...

struct NetFdmParse {
    std::optional<NetFdm> packet;               // set when valid
    NetFdmDrop reason = NetFdmDrop::WrongSize;  // when not
};

// Parses one datagram. Never throws, never reads outside `bytes`.
NetFdmParse parseNetFdm(std::span<const std::uint8_t> bytes);
// The wire image of a packet (big-endian); parseNetFdm(encodeNetFdm(p)) gives p bit for bit
// when p is valid. No validation: tests use it to build bad packets too.
std::array<std::uint8_t, kNetFdmPacketBytes> encodeNetFdm(const NetFdm& p);

}  // namespace skylit::sim
