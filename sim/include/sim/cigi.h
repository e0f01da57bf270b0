// CIGI 3.3 (SISO-STD-013-2014, the Common Image Generator Interface) as an image generator
// (IG) speaks it: pure functions that decode one host-to-IG datagram into plain structs in
// the standard's units, and encode the IG-to-host Start of Frame. No sockets here
// (sim/cigi_listener.h receives and replies); the IG state built from the packets is
// sim/cigi_session.h. Only the subset an out-the-window IG needs is decoded (the table in
// docs/cigi.md); every other packet is counted by its id and skipped by its own size.
//
// Wire format: a datagram is a sequence of packets, each [packet id u8][packet size u8]
// [body], the size counting the two header bytes, a multiple of 8 in CIGI 3. The first packet
// must be IG Control (id 1, 24 bytes in 3.2 and 3.3), whose byte-swap magic (the u16 0x8000 at
// bytes 6..7, written in the sender's byte order) says that order: bytes 80 00 big-endian,
// 00 80 little-endian; every multi-byte field of the datagram is then in that order. Layouts
// (offsets and bit fields) are those of the CIGI 3.3 ICD, checked field for field against the
// CIGI Class Library 3.3.3 (CigiIGCtrlV3_3, CigiEntityCtrlV3_3, CigiRateCtrlV3_2,
// CigiCelestialCtrlV3, CigiAtmosCtrlV3, CigiViewCtrlV3, CigiViewDefV3, CigiSOFV3_2) and
// pinned by static_asserts in cigi.cpp; tests/cigi/ checks the bytes against the library.
//
// Hardening: decode() never throws, never reads outside the datagram, and allocates at
// most one entry per 8 bytes of datagram. A framing fault (too short, first packet not IG
// Control, another major version, a packet size of 0, not a multiple of 8, or past the end)
// drops the whole datagram: after it no packet boundary can be trusted. A packet that is
// framed right but too short for its kind, or carries a non-finite or out-of-range field,
// drops that packet alone (counted with its reason) and the rest of the datagram is kept.
// Ranges are those of the ICD where it gives one (latitude +-90 deg, pitch +-90 deg, hour
// 0..23, ...), or the limits below.
#pragma once

#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace skylit::sim::cigi {

inline constexpr std::uint8_t kMajorVersion = 3;
inline constexpr std::uint8_t kMinorVersion = 3;  // what skylit reports in Start of Frame

// Packet ids (ICD table 3) of the packets decoded or encoded here.
inline constexpr std::uint8_t kIgControlId = 1;
inline constexpr std::uint8_t kEntityControlId = 2;
inline constexpr std::uint8_t kRateControlId = 8;
inline constexpr std::uint8_t kCelestialSphereControlId = 9;
inline constexpr std::uint8_t kAtmosphereControlId = 10;
inline constexpr std::uint8_t kViewControlId = 16;
inline constexpr std::uint8_t kViewDefinitionId = 21;
inline constexpr std::uint8_t kStartOfFrameId = 101;

// Wire sizes in bytes (CIGI 3.3), header included.
inline constexpr std::size_t kIgControlBytes = 24;
inline constexpr std::size_t kEntityControlBytes = 48;
inline constexpr std::size_t kRateControlBytes = 32;
inline constexpr std::size_t kCelestialSphereControlBytes = 16;
inline constexpr std::size_t kAtmosphereControlBytes = 32;
inline constexpr std::size_t kViewControlBytes = 32;
inline constexpr std::size_t kViewDefinitionBytes = 32;
inline constexpr std::size_t kStartOfFrameBytes = 24;
inline constexpr std::uint16_t kByteSwapMagic = 0x8000;

// One CIGI timestamp tick (IG Control and Start of Frame timestamps count these).
inline constexpr std::int64_t kTimestampTickNs = 10'000;

// Range limits beyond the ICD's own (out of range: Drop::OutOfRange).
inline constexpr double kMinAltitudeM = -12000.0;        // below the deepest ocean (a maritime IG's submarine)
inline constexpr double kMaxAltitudeM = 200000.0;        // as native-fdm: aircraft, not spacecraft
inline constexpr double kMaxAttachOffsetM = 1.0e6;       // an attached entity's offset from its parent
inline constexpr double kMaxAngleDeg = 360.0;            // |roll|, |yaw| (the ICD says +-180 and 0..360)
inline constexpr double kMaxLinearRateMps = 10000.0;     // |x|, |y|, |z| rate: above any aircraft
inline constexpr double kMaxAngularRateDegPerS = 1.0e5;  // propellers spin fast as articulated parts
inline constexpr double kMaxViewOffsetM = 1.0e6;

// Why a datagram or a packet was dropped. The first ten are decode()'s; Late and TableFull
// are the session's (sim/cigi_session.h), ForeignSender and QueueFull the listener's.
enum class Drop : std::uint8_t {
    DatagramTooShort,    // fewer bytes than an IG Control packet (24)
    NotIgControlFirst,   // the first packet's id is not 1
    UnsupportedVersion,  // major version not 3, or an IG Control of CIGI 3.0/3.1 (16 bytes)
    BadByteSwapMagic,    // IG Control's magic neither 0x8000 nor 0x0080
    PacketSizeZero,      // a packet size of 0 (or 1: no room for its own header)
    PacketSizeNotMultipleOf8,
    PacketPastEnd,   // a packet's size runs past the end of the datagram
    PacketTooShort,  // framed right, but smaller than its kind's size (the packet alone is dropped)
    NonFinite,       // a field used is NaN or infinite (the packet alone)
    OutOfRange,      // a field beyond the ICD's range or the limits above (the packet alone)
    Late,            // a host frame not after the newest applied one (reordered or repeated): whole datagram
    TableFull,       // the session's entity or view table is full: a new one was refused
    ForeignSender,   // from another address or port than the listener is locked to
    QueueFull,       // dropped by the kernel: the listener's receive buffer was full
    Count_
};
inline constexpr std::size_t kDropKinds = static_cast<std::size_t>(Drop::Count_);
std::string_view toString(Drop d);  // "datagram_too_short", "not_ig_control_first", ...
// True for the drops that refuse a whole datagram (framing faults, Late, ForeignSender, QueueFull);
// the others refuse one packet.
bool dropsDatagram(Drop d);

enum class IgMode : std::uint8_t { Standby = 0, Operate = 1, Debug = 2, OfflineMaintenance = 3 };

// IG Control (id 1): the host's frame header.
struct IgControl {
    std::uint8_t majorVersion = kMajorVersion;
    std::uint8_t minorVersion = 0;  // bits 4..7 of byte 4 (3.2 and later)
    std::int8_t databaseNumber = 0;
    IgMode igMode = IgMode::Operate;  // Standby means reset: the IG drops its entities
    bool timestampValid = false;
    bool extrapolationEnabled = false;  // "smoothing enable"
    std::uint32_t hostFrame = 0;
    std::uint32_t timestampTicks = 0;  // 10 us ticks of the host's clock (wraps after 11.9 h)
    std::uint32_t lastIgFrame = 0;     // the last Start of Frame the host received
    std::endian senderOrder = std::endian::big;
};

enum class EntityState : std::uint8_t { Inactive = 0, Active = 1, Destroyed = 2 };

// Entity Control (id 2). When attached, latOrX/lonOrY/altOrZ are the x/y/z offsets in metres
// in the parent's body frame (x forward, y right, z down) and the angles are relative to the
// parent; else geodetic latitude and longitude in degrees (WGS 84) and altitude in metres
// above mean sea level, and the angles are in the local NED frame (yaw = true heading).
struct EntityControl {
    std::uint16_t entityId = 0;  // 0 is the ownship
    EntityState state = EntityState::Active;
    bool attached = false;
    bool collisionDetection = false;
    bool inheritAlpha = false;
    std::uint8_t groundClamp = 0;  // 0 none, 1 non-conformal, 2 conformal
    bool extrapolationEnabled = false;
    std::uint8_t alpha = 255;
    std::uint16_t entityType = 0;
    std::uint16_t parentId = 0;
    float rollDeg = 0, pitchDeg = 0, yawDeg = 0;
    double latOrX = 0, lonOrY = 0, altOrZ = 0;
};

// Rate Control (id 8): rates the IG integrates between host frames (or applies to an
// articulated part). coordinateLocal: the rates are in the entity's body frame; else in
// its parent's frame, or for a top-level entity the local NED frame (ICD 4.1.8).
struct RateControl {
    std::uint16_t entityId = 0;
    std::uint8_t articulatedPartId = 0;
    bool applyToArticulatedPart = false;
    bool coordinateLocal = false;
    float xRateMps = 0, yRateMps = 0, zRateMps = 0;
    float rollRateDegPerS = 0, pitchRateDegPerS = 0, yawRateDegPerS = 0;
};

// Celestial Sphere Control (id 9): the time of day (UTC) and date for the sun and moon.
struct CelestialSphereControl {
    std::uint8_t hour = 0, minute = 0;  // 0..23, 0..59
    bool ephemerisEnabled = false, sunEnabled = false, moonEnabled = false, starEnabled = false;
    bool dateValid = false;
    std::uint8_t month = 1, day = 1;  // the wire's MMDDYYYY u32, split (checked when dateValid)
    std::uint16_t year = 2000;
    float starIntensityPercent = 0;
};

// Atmosphere Control (id 10): the global atmosphere.
struct AtmosphereControl {
    bool atmosphericModelEnabled = false;
    std::uint8_t humidityPercent = 0;
    float airTempC = 0;
    float visibilityM = 0;
    float horizontalWindMps = 0, verticalWindMps = 0;
    float windDirectionDeg = 0;  // true, the direction the wind blows from
    float barometricPressureMb = 0;
};

// View Control (id 16): a view's eye relative to an entity (body frame, metres and degrees);
// each field applies only when its enable flag is set.
struct ViewControl {
    std::uint16_t viewId = 0;
    std::uint8_t groupId = 0;
    bool xEnabled = false, yEnabled = false, zEnabled = false;
    bool rollEnabled = false, pitchEnabled = false, yawEnabled = false;
    std::uint16_t entityId = 0;
    float xM = 0, yM = 0, zM = 0;
    float rollDeg = 0, pitchDeg = 0, yawDeg = 0;
};

// View Definition (id 21): a view's frustum. The half-angles are from the view axis, in
// degrees (left and bottom normally negative); each applies only when enabled.
struct ViewDefinition {
    std::uint16_t viewId = 0;
    std::uint8_t groupId = 0;
    bool nearEnabled = false, farEnabled = false, leftEnabled = false, rightEnabled = false;
    bool topEnabled = false, bottomEnabled = false;
    std::uint8_t mirrorMode = 0;  // 0 none, 1 horizontal, 2 vertical, 3 both
    std::uint8_t pixelReplication = 0;
    bool orthographic = false;
    bool reorder = false;
    std::uint8_t viewType = 0;
    float nearM = 0, farM = 0;
    float leftDeg = 0, rightDeg = 0, topDeg = 0, bottomDeg = 0;
};

using Packet =
    std::variant<EntityControl, RateControl, CelestialSphereControl, AtmosphereControl, ViewControl, ViewDefinition>;

struct PacketDrop {
    std::uint8_t packetId = 0;
    Drop reason = Drop::PacketTooShort;
};

// One decoded datagram. igControl is set when the datagram's framing holds; then
// `packets` are the valid packets after it in wire order, `dropped` those refused, and
// `unsupported` the ids of those skipped (one entry per packet).
struct Decoded {
    std::optional<IgControl> igControl;
    Drop datagramDrop = Drop::DatagramTooShort;  // when !igControl
    std::vector<Packet> packets;
    std::vector<PacketDrop> dropped;
    std::vector<std::uint8_t> unsupported;
};

// Decodes one host-to-IG datagram. Never throws for any bytes, never reads outside them.
Decoded decode(std::span<const std::uint8_t> datagram);

// Counters over a stream of datagrams.
struct Counters {
    long datagrams = 0;                       // decoded (accepted or not)
    long datagramsDropped = 0;                // by a framing fault
    std::array<long, 256> packetsById{};      // decoded and valid (IG Control included)
    std::array<long, 256> unsupportedById{};  // skipped
    std::array<long, kDropKinds> dropped{};   // datagrams and packets, by reason
    long count(Drop d) const { return dropped[static_cast<std::size_t>(d)]; }
    long droppedTotal() const;
    void add(const Decoded& d);  // counts one decode() result
    void addDrop(Drop d) { ++dropped[static_cast<std::size_t>(d)]; }
};
// Lines for people: datagrams, packets by kind, unsupported by id, drops by reason.
std::string describe(const Counters& c);

// Start of Frame (id 101), IG to host, once per IG frame.
struct StartOfFrame {
    std::uint8_t majorVersion = kMajorVersion;
    std::uint8_t minorVersion = kMinorVersion;
    std::int8_t databaseNumber = 0;  // negative: the database is loading (ICD 4.2.1)
    std::uint8_t igStatus = 0;       // 0: normal; else an IG-defined error code
    IgMode igMode = IgMode::Operate;
    bool timestampValid = false;
    bool earthModelHostDefined = false;  // false: WGS 84
    std::uint32_t igFrame = 0;
    std::uint32_t timestampTicks = 0;  // 10 us ticks of the IG's clock
    std::uint32_t lastHostFrame = 0;   // the last IG Control frame the IG received
};

// The wire image of a Start of Frame in the given byte order (the magic tells the host
// which). No validation.
std::array<std::uint8_t, kStartOfFrameBytes> encodeStartOfFrame(const StartOfFrame& sof,
                                                                std::endian order = std::endian::big);
// Reads a Start of Frame back (tests, and hosts written against this codec); nullopt when
// the bytes are not one (id, size or magic wrong).
std::optional<StartOfFrame> decodeStartOfFrame(std::span<const std::uint8_t> bytes);

}  // namespace skylit::sim::cigi
