// The CIGI 3.3 codec: framing, byte order and validation of host-to-IG datagrams, and the
// Start of Frame encoder (sim/cigi.h has the units, the ranges and the drop rules).
//
// Each packet's layout is written once, as a struct whose natural alignment puts every
// field at its ICD offset (checked below); fields are read from the bytes at those offsets
// with memcpy, so nothing depends on the datagram's alignment, and byte-swapped when the
// sender's order is not the host's.
#include "sim/cigi.h"

#include <cmath>
#include <cstring>
#include <sstream>

namespace skylit::sim::cigi {

namespace {

// Kept from the formatter: one field a line with its ICD byte offset is the layout's table.
// clang-format off
struct WireIgControl {
    std::uint8_t id, size;
    std::uint8_t majorVersion;      // 2
    std::int8_t databaseNumber;     // 3
    std::uint8_t flags;             // 4: igMode 0-1, timestampValid 2, smoothing 3, minor version 4-7
    std::uint8_t reserved5;         // 5
    std::uint16_t byteSwapMagic;    // 6
    std::uint32_t hostFrame;        // 8
    std::uint32_t timestamp;        // 12
    std::uint32_t lastIgFrame;      // 16
    std::uint32_t reserved20;       // 20
};
struct WireEntityControl {
    std::uint8_t id, size;
    std::uint16_t entityId;         // 2
    std::uint8_t flags1;            // 4: state 0-1, attach 2, collision 3, inherit alpha 4, ground clamp 5-6
    std::uint8_t flags2;            // 5: animation direction 0, loop 1, state 2-3, smoothing 4
    std::uint8_t alpha;             // 6
    std::uint8_t reserved7;         // 7
    std::uint16_t entityType;       // 8
    std::uint16_t parentId;         // 10
    float roll, pitch, yaw;         // 12, 16, 20
    double latOrX, lonOrY, altOrZ;  // 24, 32, 40
};
struct WireRateControl {
    std::uint8_t id, size;
    std::uint16_t entityId;         // 2
    std::uint8_t articulatedPartId; // 4
    std::uint8_t flags;             // 5: apply to articulated part 0, coordinate system 1
    std::uint16_t reserved6;        // 6
    float xRate, yRate, zRate;      // 8, 12, 16
    float rollRate, pitchRate, yawRate;  // 20, 24, 28
};
struct WireCelestialSphereControl {
    std::uint8_t id, size;
    std::uint8_t hour, minute;      // 2, 3
    std::uint8_t flags;             // 4: ephemeris 0, sun 1, moon 2, star 3, date valid 4
    std::uint8_t reserved5;         // 5
    std::uint16_t reserved6;        // 6
    std::uint32_t date;             // 8: MMDDYYYY as a decimal number
    float starIntensity;            // 12
};
struct WireAtmosphereControl {
    std::uint8_t id, size;
    std::uint8_t flags;             // 2: atmospheric model enable 0
    std::uint8_t humidity;          // 3
    float airTemp, visibility;      // 4, 8
    float horizontalWind, verticalWind, windDirection;  // 12, 16, 20
    float barometricPressure;       // 24
    std::uint32_t reserved28;       // 28
};
struct WireViewControl {
    std::uint8_t id, size;
    std::uint16_t viewId;           // 2
    std::uint8_t groupId;           // 4
    std::uint8_t flags;             // 5: x 0, y 1, z 2, roll 3, pitch 4, yaw 5 enables
    std::uint16_t entityId;         // 6
    float x, y, z;                  // 8, 12, 16
    float roll, pitch, yaw;         // 20, 24, 28
};
struct WireViewDefinition {
    std::uint8_t id, size;
    std::uint16_t viewId;           // 2
    std::uint8_t groupId;           // 4
    std::uint8_t flags1;            // 5: near 0, far 1, left 2, right 3, top 4, bottom 5 enables, mirror 6-7
    std::uint8_t flags2;            // 6: pixel replication 0-2, orthographic 3, reorder 4, view type 5-7
    std::uint8_t reserved7;         // 7
    float nearPlane, farPlane;      // 8, 12
    float left, right, top, bottom; // 16, 20, 24, 28
};
struct WireStartOfFrame {
    std::uint8_t id, size;
    std::uint8_t majorVersion;      // 2
    std::int8_t databaseNumber;     // 3
    std::uint8_t igStatus;          // 4
    std::uint8_t flags;             // 5: igMode 0-1, timestampValid 2, earth model 3, minor version 4-7
    std::uint16_t byteSwapMagic;    // 6
    std::uint32_t igFrame;          // 8
    std::uint32_t timestamp;        // 12
    std::uint32_t lastHostFrame;    // 16
    std::uint32_t reserved20;       // 20
};
// clang-format on

static_assert(sizeof(WireIgControl) == kIgControlBytes);
static_assert(offsetof(WireIgControl, byteSwapMagic) == 6 && offsetof(WireIgControl, hostFrame) == 8);
static_assert(offsetof(WireIgControl, timestamp) == 12 && offsetof(WireIgControl, lastIgFrame) == 16);
static_assert(sizeof(WireEntityControl) == kEntityControlBytes);
static_assert(offsetof(WireEntityControl, entityType) == 8 && offsetof(WireEntityControl, parentId) == 10);
static_assert(offsetof(WireEntityControl, roll) == 12 && offsetof(WireEntityControl, yaw) == 20);
static_assert(offsetof(WireEntityControl, latOrX) == 24 && offsetof(WireEntityControl, altOrZ) == 40);
static_assert(sizeof(WireRateControl) == kRateControlBytes);
static_assert(offsetof(WireRateControl, xRate) == 8 && offsetof(WireRateControl, yawRate) == 28);
static_assert(sizeof(WireCelestialSphereControl) == kCelestialSphereControlBytes);
static_assert(offsetof(WireCelestialSphereControl, date) == 8);
static_assert(offsetof(WireCelestialSphereControl, starIntensity) == 12);
static_assert(sizeof(WireAtmosphereControl) == kAtmosphereControlBytes);
static_assert(offsetof(WireAtmosphereControl, airTemp) == 4);
static_assert(offsetof(WireAtmosphereControl, barometricPressure) == 24);
static_assert(sizeof(WireViewControl) == kViewControlBytes);
static_assert(offsetof(WireViewControl, entityId) == 6 && offsetof(WireViewControl, yaw) == 28);
static_assert(sizeof(WireViewDefinition) == kViewDefinitionBytes);
static_assert(offsetof(WireViewDefinition, nearPlane) == 8 && offsetof(WireViewDefinition, bottom) == 28);
static_assert(sizeof(WireStartOfFrame) == kStartOfFrameBytes);
static_assert(offsetof(WireStartOfFrame, byteSwapMagic) == 6 && offsetof(WireStartOfFrame, igFrame) == 8);
static_assert(offsetof(WireStartOfFrame, lastHostFrame) == 16);

template <class T>
T byteSwapped(T x) {
    std::uint8_t b[sizeof(T)];
    std::memcpy(b, &x, sizeof(T));
    for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
    std::memcpy(&x, b, sizeof(T));
    return x;
}

// Reads the fields of one packet whose bytes are known to span its whole wire size.
class Reader {
public:
    Reader(const std::uint8_t* bytes, bool swap) : bytes_(bytes), swap_(swap) {}
    template <class T>
    T at(std::size_t offset) const {
        T x;
        std::memcpy(&x, bytes_ + offset, sizeof(T));
        return swap_ ? byteSwapped(x) : x;
    }
    std::uint8_t byte(std::size_t offset) const { return bytes_[offset]; }

private:
    const std::uint8_t* bytes_;
    bool swap_;
};

#define SKYLIT_CIGI_FIELD(reader, Wire, field) reader.at<decltype(Wire::field)>(offsetof(Wire, field))

bool bit(std::uint8_t flags, int n) {
    return ((flags >> n) & 1U) != 0;
}

// The validation verdict of one packet: nullopt when valid.
using Verdict = std::optional<Drop>;

Verdict check(std::initializer_list<double> values, bool inRange) {
    for (double v : values)
        if (!std::isfinite(v)) return Drop::NonFinite;
    if (!inRange) return Drop::OutOfRange;
    return std::nullopt;
}

Verdict readEntityControl(const Reader& r, EntityControl& e) {
    using W = WireEntityControl;
    e.entityId = SKYLIT_CIGI_FIELD(r, W, entityId);
    const std::uint8_t f1 = r.byte(offsetof(W, flags1));
    const std::uint8_t f2 = r.byte(offsetof(W, flags2));
    const unsigned state = f1 & 0x03U;
    e.state = static_cast<EntityState>(state);
    e.attached = bit(f1, 2);
    e.collisionDetection = bit(f1, 3);
    e.inheritAlpha = bit(f1, 4);
    e.groundClamp = static_cast<std::uint8_t>((f1 >> 5) & 0x03U);
    e.extrapolationEnabled = bit(f2, 4);
    e.alpha = r.byte(offsetof(W, alpha));
    e.entityType = SKYLIT_CIGI_FIELD(r, W, entityType);
    e.parentId = SKYLIT_CIGI_FIELD(r, W, parentId);
    e.rollDeg = SKYLIT_CIGI_FIELD(r, W, roll);
    e.pitchDeg = SKYLIT_CIGI_FIELD(r, W, pitch);
    e.yawDeg = SKYLIT_CIGI_FIELD(r, W, yaw);
    e.latOrX = SKYLIT_CIGI_FIELD(r, W, latOrX);
    e.lonOrY = SKYLIT_CIGI_FIELD(r, W, lonOrY);
    e.altOrZ = SKYLIT_CIGI_FIELD(r, W, altOrZ);
    // An inactive or destroyed entity's pose fields mean nothing (hosts leave them stale).
    if (state == 3) return Drop::OutOfRange;  // reserved
    if (e.state != EntityState::Active) return std::nullopt;
    const bool angles = std::abs(e.rollDeg) <= kMaxAngleDeg && std::abs(e.pitchDeg) <= 90.0F &&
                        std::abs(e.yawDeg) <= kMaxAngleDeg;
    const bool where = e.attached
                           ? std::abs(e.latOrX) <= kMaxAttachOffsetM && std::abs(e.lonOrY) <= kMaxAttachOffsetM &&
                                 std::abs(e.altOrZ) <= kMaxAttachOffsetM
                           : std::abs(e.latOrX) <= 90.0 && std::abs(e.lonOrY) <= 180.0 && e.altOrZ >= kMinAltitudeM &&
                                 e.altOrZ <= kMaxAltitudeM;
    // An entity attached to itself has no place.
    const bool parent = !e.attached || e.parentId != e.entityId;
    return check({e.rollDeg, e.pitchDeg, e.yawDeg, e.latOrX, e.lonOrY, e.altOrZ}, angles && where && parent);
}

Verdict readRateControl(const Reader& r, RateControl& c) {
    using W = WireRateControl;
    c.entityId = SKYLIT_CIGI_FIELD(r, W, entityId);
    c.articulatedPartId = r.byte(offsetof(W, articulatedPartId));
    const std::uint8_t f = r.byte(offsetof(W, flags));
    c.applyToArticulatedPart = bit(f, 0);
    c.coordinateLocal = bit(f, 1);
    c.xRateMps = SKYLIT_CIGI_FIELD(r, W, xRate);
    c.yRateMps = SKYLIT_CIGI_FIELD(r, W, yRate);
    c.zRateMps = SKYLIT_CIGI_FIELD(r, W, zRate);
    c.rollRateDegPerS = SKYLIT_CIGI_FIELD(r, W, rollRate);
    c.pitchRateDegPerS = SKYLIT_CIGI_FIELD(r, W, pitchRate);
    c.yawRateDegPerS = SKYLIT_CIGI_FIELD(r, W, yawRate);
    const bool inRange = std::abs(c.xRateMps) <= kMaxLinearRateMps && std::abs(c.yRateMps) <= kMaxLinearRateMps &&
                         std::abs(c.zRateMps) <= kMaxLinearRateMps &&
                         std::abs(c.rollRateDegPerS) <= kMaxAngularRateDegPerS &&
                         std::abs(c.pitchRateDegPerS) <= kMaxAngularRateDegPerS &&
                         std::abs(c.yawRateDegPerS) <= kMaxAngularRateDegPerS;
    return check({c.xRateMps, c.yRateMps, c.zRateMps, c.rollRateDegPerS, c.pitchRateDegPerS, c.yawRateDegPerS},
                 inRange);
}

Verdict readCelestial(const Reader& r, CelestialSphereControl& c) {
    using W = WireCelestialSphereControl;
    c.hour = r.byte(offsetof(W, hour));
    c.minute = r.byte(offsetof(W, minute));
    const std::uint8_t f = r.byte(offsetof(W, flags));
    c.ephemerisEnabled = bit(f, 0);
    c.sunEnabled = bit(f, 1);
    c.moonEnabled = bit(f, 2);
    c.starEnabled = bit(f, 3);
    c.dateValid = bit(f, 4);
    const std::uint32_t date = SKYLIT_CIGI_FIELD(r, W, date);
    const std::uint32_t month = date / 1'000'000U, day = date / 10'000U % 100U, year = date % 10'000U;
    c.starIntensityPercent = SKYLIT_CIGI_FIELD(r, W, starIntensity);
    bool inRange = c.hour <= 23 && c.minute <= 59 && c.starIntensityPercent >= 0.0F && c.starIntensityPercent <= 100.0F;
    if (c.dateValid) {
        inRange = inRange && month >= 1 && month <= 12 && day >= 1 && day <= 31;
        c.month = static_cast<std::uint8_t>(month <= 12 ? month : 0);
        c.day = static_cast<std::uint8_t>(day);
        c.year = static_cast<std::uint16_t>(year);
    }
    return check({c.starIntensityPercent}, inRange);
}

Verdict readAtmosphere(const Reader& r, AtmosphereControl& a) {
    using W = WireAtmosphereControl;
    a.atmosphericModelEnabled = bit(r.byte(offsetof(W, flags)), 0);
    a.humidityPercent = r.byte(offsetof(W, humidity));
    a.airTempC = SKYLIT_CIGI_FIELD(r, W, airTemp);
    a.visibilityM = SKYLIT_CIGI_FIELD(r, W, visibility);
    a.horizontalWindMps = SKYLIT_CIGI_FIELD(r, W, horizontalWind);
    a.verticalWindMps = SKYLIT_CIGI_FIELD(r, W, verticalWind);
    a.windDirectionDeg = SKYLIT_CIGI_FIELD(r, W, windDirection);
    a.barometricPressureMb = SKYLIT_CIGI_FIELD(r, W, barometricPressure);
    const bool inRange = a.humidityPercent <= 100 && a.airTempC >= -273.15F && a.visibilityM >= 0.0F &&
                         std::abs(a.windDirectionDeg) <= kMaxAngleDeg && a.barometricPressureMb >= 0.0F;
    return check(
        {a.airTempC, a.visibilityM, a.horizontalWindMps, a.verticalWindMps, a.windDirectionDeg, a.barometricPressureMb},
        inRange);
}

// Only the enabled fields of a View Control or Definition are checked: a host may leave
// the others as anything.
Verdict checkEnabled(std::initializer_list<std::pair<bool, double>> fields, double limit) {
    for (const auto& [enabled, v] : fields) {
        if (!enabled) continue;
        if (!std::isfinite(v)) return Drop::NonFinite;
        if (std::abs(v) > limit) return Drop::OutOfRange;
    }
    return std::nullopt;
}

Verdict readViewControl(const Reader& r, ViewControl& v) {
    using W = WireViewControl;
    v.viewId = SKYLIT_CIGI_FIELD(r, W, viewId);
    v.groupId = r.byte(offsetof(W, groupId));
    const std::uint8_t f = r.byte(offsetof(W, flags));
    v.xEnabled = bit(f, 0);
    v.yEnabled = bit(f, 1);
    v.zEnabled = bit(f, 2);
    v.rollEnabled = bit(f, 3);
    v.pitchEnabled = bit(f, 4);
    v.yawEnabled = bit(f, 5);
    v.entityId = SKYLIT_CIGI_FIELD(r, W, entityId);
    v.xM = SKYLIT_CIGI_FIELD(r, W, x);
    v.yM = SKYLIT_CIGI_FIELD(r, W, y);
    v.zM = SKYLIT_CIGI_FIELD(r, W, z);
    v.rollDeg = SKYLIT_CIGI_FIELD(r, W, roll);
    v.pitchDeg = SKYLIT_CIGI_FIELD(r, W, pitch);
    v.yawDeg = SKYLIT_CIGI_FIELD(r, W, yaw);
    if (auto bad = checkEnabled({{v.xEnabled, v.xM}, {v.yEnabled, v.yM}, {v.zEnabled, v.zM}}, kMaxViewOffsetM))
        return bad;
    if (auto bad = checkEnabled({{v.rollEnabled, v.rollDeg}, {v.yawEnabled, v.yawDeg}}, kMaxAngleDeg)) return bad;
    return checkEnabled({{v.pitchEnabled, v.pitchDeg}}, 90.0);
}

Verdict readViewDefinition(const Reader& r, ViewDefinition& v) {
    using W = WireViewDefinition;
    v.viewId = SKYLIT_CIGI_FIELD(r, W, viewId);
    v.groupId = r.byte(offsetof(W, groupId));
    const std::uint8_t f1 = r.byte(offsetof(W, flags1));
    const std::uint8_t f2 = r.byte(offsetof(W, flags2));
    v.nearEnabled = bit(f1, 0);
    v.farEnabled = bit(f1, 1);
    v.leftEnabled = bit(f1, 2);
    v.rightEnabled = bit(f1, 3);
    v.topEnabled = bit(f1, 4);
    v.bottomEnabled = bit(f1, 5);
    v.mirrorMode = static_cast<std::uint8_t>((f1 >> 6) & 0x03U);
    v.pixelReplication = static_cast<std::uint8_t>(f2 & 0x07U);
    v.orthographic = bit(f2, 3);
    v.reorder = bit(f2, 4);
    v.viewType = static_cast<std::uint8_t>((f2 >> 5) & 0x07U);
    v.nearM = SKYLIT_CIGI_FIELD(r, W, nearPlane);
    v.farM = SKYLIT_CIGI_FIELD(r, W, farPlane);
    v.leftDeg = SKYLIT_CIGI_FIELD(r, W, left);
    v.rightDeg = SKYLIT_CIGI_FIELD(r, W, right);
    v.topDeg = SKYLIT_CIGI_FIELD(r, W, top);
    v.bottomDeg = SKYLIT_CIGI_FIELD(r, W, bottom);
    // A half-angle of 90 deg or more leaves no frustum; near and far are distances.
    if (auto bad = checkEnabled({{v.leftEnabled, v.leftDeg},
                                 {v.rightEnabled, v.rightDeg},
                                 {v.topEnabled, v.topDeg},
                                 {v.bottomEnabled, v.bottomDeg}},
                                89.999))
        return bad;
    if (auto bad = checkEnabled({{v.nearEnabled, v.nearM}, {v.farEnabled, v.farM}}, 1.0e9)) return bad;
    if ((v.nearEnabled && v.nearM <= 0.0F) || (v.farEnabled && v.farM <= 0.0F)) return Drop::OutOfRange;
    if (v.nearEnabled && v.farEnabled && v.farM <= v.nearM) return Drop::OutOfRange;
    return std::nullopt;
}

template <class T, class Read>
void decodeInto(Decoded& out, std::uint8_t id, std::size_t need, std::size_t size, const Reader& r, Read read) {
    if (size < need) {
        out.dropped.push_back({id, Drop::PacketTooShort});
        return;
    }
    T value;
    if (const Verdict bad = read(r, value)) {
        out.dropped.push_back({id, *bad});
        return;
    }
    out.packets.emplace_back(value);
}

Decoded dropDatagram(Drop why) {
    Decoded d;
    d.datagramDrop = why;
    return d;
}

}  // namespace

std::string_view toString(Drop d) {
    switch (d) {
        case Drop::DatagramTooShort: return "datagram_too_short";
        case Drop::NotIgControlFirst: return "not_ig_control_first";
        case Drop::UnsupportedVersion: return "unsupported_version";
        case Drop::BadByteSwapMagic: return "bad_byte_swap_magic";
        case Drop::PacketSizeZero: return "packet_size_zero";
        case Drop::PacketSizeNotMultipleOf8: return "packet_size_not_multiple_of_8";
        case Drop::PacketPastEnd: return "packet_past_end";
        case Drop::PacketTooShort: return "packet_too_short";
        case Drop::NonFinite: return "non_finite";
        case Drop::OutOfRange: return "out_of_range";
        case Drop::Late: return "late";
        case Drop::TableFull: return "table_full";
        case Drop::ForeignSender: return "foreign_sender";
        case Drop::QueueFull: return "queue_full";
        case Drop::Count_: break;
    }
    return "?";
}

bool dropsDatagram(Drop d) {
    switch (d) {
        case Drop::DatagramTooShort:
        case Drop::NotIgControlFirst:
        case Drop::UnsupportedVersion:
        case Drop::BadByteSwapMagic:
        case Drop::PacketSizeZero:
        case Drop::PacketSizeNotMultipleOf8:
        case Drop::PacketPastEnd:
        case Drop::Late:
        case Drop::ForeignSender:
        case Drop::QueueFull: return true;
        default: return false;
    }
}

Decoded decode(std::span<const std::uint8_t> datagram) {
    const std::size_t n = datagram.size();
    const std::uint8_t* bytes = datagram.data();
    if (n < 2) return dropDatagram(Drop::DatagramTooShort);
    if (bytes[0] != kIgControlId) return dropDatagram(Drop::NotIgControlFirst);
    if (n < kIgControlBytes) return dropDatagram(Drop::DatagramTooShort);
    // The version before the size: a 3.0/3.1 IG Control is 16 bytes, and a CIGI 2 one
    // (also id 1) has another layout, and both should be named as what they are.
    if (bytes[offsetof(WireIgControl, majorVersion)] != kMajorVersion || bytes[1] != kIgControlBytes)
        return dropDatagram(Drop::UnsupportedVersion);
    const std::uint8_t magicHi = bytes[offsetof(WireIgControl, byteSwapMagic)];
    const std::uint8_t magicLo = bytes[offsetof(WireIgControl, byteSwapMagic) + 1];
    std::endian order;
    if (magicHi == 0x80 && magicLo == 0x00) {
        order = std::endian::big;
    } else if (magicHi == 0x00 && magicLo == 0x80) {
        order = std::endian::little;
    } else {
        return dropDatagram(Drop::BadByteSwapMagic);
    }
    const bool swap = order != std::endian::native;

    // The framing of the whole datagram first: a fault anywhere drops it all, before any
    // packet is taken, so that a datagram is used whole or not at all.
    std::size_t packetCount = 0;
    for (std::size_t off = 0; off < n;) {
        if (n - off < 2) return dropDatagram(Drop::PacketPastEnd);
        const std::size_t size = bytes[off + 1];
        if (size < 2) return dropDatagram(Drop::PacketSizeZero);
        if (size % 8 != 0) return dropDatagram(Drop::PacketSizeNotMultipleOf8);
        if (size > n - off) return dropDatagram(Drop::PacketPastEnd);
        off += size;
        ++packetCount;
    }

    Decoded out;
    IgControl ig;
    const Reader head(bytes, swap);
    using W = WireIgControl;
    const std::uint8_t flags = head.byte(offsetof(W, flags));
    ig.majorVersion = kMajorVersion;
    ig.minorVersion = static_cast<std::uint8_t>(flags >> 4);
    ig.databaseNumber = static_cast<std::int8_t>(head.byte(offsetof(W, databaseNumber)));
    ig.igMode = static_cast<IgMode>(flags & 0x03U);
    ig.timestampValid = bit(flags, 2);
    ig.extrapolationEnabled = bit(flags, 3);
    ig.hostFrame = SKYLIT_CIGI_FIELD(head, W, hostFrame);
    ig.timestampTicks = SKYLIT_CIGI_FIELD(head, W, timestamp);
    ig.lastIgFrame = SKYLIT_CIGI_FIELD(head, W, lastIgFrame);
    ig.senderOrder = order;
    out.igControl = ig;
    out.packets.reserve(packetCount - 1);

    for (std::size_t off = kIgControlBytes; off < n;) {
        const std::uint8_t id = bytes[off];
        const std::size_t size = bytes[off + 1];
        const Reader r(bytes + off, swap);
        switch (id) {
            case kEntityControlId:
                decodeInto<EntityControl>(out, id, kEntityControlBytes, size, r, readEntityControl);
                break;
            case kRateControlId: decodeInto<RateControl>(out, id, kRateControlBytes, size, r, readRateControl); break;
            case kCelestialSphereControlId:
                decodeInto<CelestialSphereControl>(out, id, kCelestialSphereControlBytes, size, r, readCelestial);
                break;
            case kAtmosphereControlId:
                decodeInto<AtmosphereControl>(out, id, kAtmosphereControlBytes, size, r, readAtmosphere);
                break;
            case kViewControlId: decodeInto<ViewControl>(out, id, kViewControlBytes, size, r, readViewControl); break;
            case kViewDefinitionId:
                decodeInto<ViewDefinition>(out, id, kViewDefinitionBytes, size, r, readViewDefinition);
                break;
            default: out.unsupported.push_back(id); break;
        }
        off += size;
    }
    return out;
}

long Counters::droppedTotal() const {
    long sum = 0;
    for (long c : dropped) sum += c;
    return sum;
}

namespace {
std::uint8_t idOf(const Packet& p) {
    switch (p.index()) {
        case 0: return kEntityControlId;
        case 1: return kRateControlId;
        case 2: return kCelestialSphereControlId;
        case 3: return kAtmosphereControlId;
        case 4: return kViewControlId;
        default: return kViewDefinitionId;
    }
}
static_assert(std::variant_size_v<Packet> == 6, "idOf() names every alternative");

std::string_view packetName(std::uint8_t id) {
    switch (id) {
        case kIgControlId: return "ig_control";
        case kEntityControlId: return "entity_control";
        case kRateControlId: return "rate_control";
        case kCelestialSphereControlId: return "celestial_sphere_control";
        case kAtmosphereControlId: return "atmosphere_control";
        case kViewControlId: return "view_control";
        case kViewDefinitionId: return "view_definition";
        default: return "?";
    }
}
}  // namespace

void Counters::add(const Decoded& d) {
    ++datagrams;
    if (!d.igControl) {
        ++datagramsDropped;
        addDrop(d.datagramDrop);
        return;
    }
    ++packetsById[kIgControlId];
    for (const Packet& p : d.packets) ++packetsById[idOf(p)];
    for (const PacketDrop& p : d.dropped) addDrop(p.reason);
    for (std::uint8_t id : d.unsupported) ++unsupportedById[id];
}

std::string describe(const Counters& c) {
    std::ostringstream s;
    s << "datagrams " << c.datagrams << " (" << c.datagramsDropped << " dropped whole)\n";
    s << "packets:";
    bool any = false;
    for (std::size_t id = 0; id < c.packetsById.size(); ++id) {
        if (c.packetsById[id] == 0) continue;
        s << (any ? ", " : " ") << packetName(static_cast<std::uint8_t>(id)) << ' ' << c.packetsById[id];
        any = true;
    }
    if (!any) s << " none";
    s << "\nunsupported (counted, ignored):";
    any = false;
    for (std::size_t id = 0; id < c.unsupportedById.size(); ++id) {
        if (c.unsupportedById[id] == 0) continue;
        s << (any ? ", " : " ") << "id " << id << ' ' << c.unsupportedById[id];
        any = true;
    }
    if (!any) s << " none";
    s << "\ndropped " << c.droppedTotal();
    any = false;
    for (std::size_t i = 0; i < kDropKinds; ++i) {
        if (c.dropped[i] == 0) continue;
        s << (any ? ", " : " (") << toString(static_cast<Drop>(i)) << ' ' << c.dropped[i];
        any = true;
    }
    if (any) s << ')';
    s << '\n';
    return s.str();
}

std::array<std::uint8_t, kStartOfFrameBytes> encodeStartOfFrame(const StartOfFrame& sof, std::endian order) {
    std::array<std::uint8_t, kStartOfFrameBytes> wire{};
    const bool swap = order != std::endian::native;
    auto put = [&](std::size_t offset, auto value) {
        if (swap) value = byteSwapped(value);
        std::memcpy(wire.data() + offset, &value, sizeof(value));
    };
    using W = WireStartOfFrame;
    wire[offsetof(W, id)] = kStartOfFrameId;
    wire[offsetof(W, size)] = kStartOfFrameBytes;
    wire[offsetof(W, majorVersion)] = sof.majorVersion;
    wire[offsetof(W, databaseNumber)] = static_cast<std::uint8_t>(sof.databaseNumber);
    wire[offsetof(W, igStatus)] = sof.igStatus;
    wire[offsetof(W, flags)] = static_cast<std::uint8_t>(
        (static_cast<unsigned>(sof.igMode) & 0x03U) | (sof.timestampValid ? 0x04U : 0U) |
        (sof.earthModelHostDefined ? 0x08U : 0U) | ((sof.minorVersion & 0x0FU) << 4));
    put(offsetof(W, byteSwapMagic), kByteSwapMagic);
    put(offsetof(W, igFrame), sof.igFrame);
    put(offsetof(W, timestamp), sof.timestampTicks);
    put(offsetof(W, lastHostFrame), sof.lastHostFrame);
    return wire;
}

std::optional<StartOfFrame> decodeStartOfFrame(std::span<const std::uint8_t> bytes) {
    using W = WireStartOfFrame;
    if (bytes.size() < kStartOfFrameBytes || bytes[0] != kStartOfFrameId || bytes[1] != kStartOfFrameBytes)
        return std::nullopt;
    const std::uint8_t hi = bytes[offsetof(W, byteSwapMagic)], lo = bytes[offsetof(W, byteSwapMagic) + 1];
    std::endian order;
    if (hi == 0x80 && lo == 0x00) {
        order = std::endian::big;
    } else if (hi == 0x00 && lo == 0x80) {
        order = std::endian::little;
    } else {
        return std::nullopt;
    }
    const Reader r(bytes.data(), order != std::endian::native);
    StartOfFrame s;
    const std::uint8_t flags = r.byte(offsetof(W, flags));
    s.majorVersion = r.byte(offsetof(W, majorVersion));
    s.minorVersion = static_cast<std::uint8_t>(flags >> 4);
    s.databaseNumber = static_cast<std::int8_t>(r.byte(offsetof(W, databaseNumber)));
    s.igStatus = r.byte(offsetof(W, igStatus));
    s.igMode = static_cast<IgMode>(flags & 0x03U);
    s.timestampValid = bit(flags, 2);
    s.earthModelHostDefined = bit(flags, 3);
    s.igFrame = SKYLIT_CIGI_FIELD(r, W, igFrame);
    s.timestampTicks = SKYLIT_CIGI_FIELD(r, W, timestamp);
    s.lastHostFrame = SKYLIT_CIGI_FIELD(r, W, lastHostFrame);
    return s;
}

}  // namespace skylit::sim::cigi
