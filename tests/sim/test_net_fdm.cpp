// The FGNetFDM codec (sim/net_fdm.h): the wire layout against hand-written big-endian
// bytes, encode -> parse bit-exact round trips, and every kind of malformed packet
// dropped with its reason.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include "sim/net_fdm.h"

namespace {

using namespace skylit::sim;

// Big-endian writers for the hand-built packet, independent of the codec's own swap.
void putU32(std::vector<std::uint8_t>& b, std::size_t off, std::uint32_t v) {
    for (int i = 0; i < 4; ++i) b[off + static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(v >> (24 - 8 * i));
}
void putF64(std::vector<std::uint8_t>& b, std::size_t off, double v) {
    std::uint64_t u;
    std::memcpy(&u, &v, 8);
    for (int i = 0; i < 8; ++i) b[off + static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(u >> (56 - 8 * i));
}
void putF32(std::vector<std::uint8_t>& b, std::size_t off, float v) {
    std::uint32_t u;
    std::memcpy(&u, &v, 4);
    putU32(b, off, u);
}

NetFdm validPacket() {
    NetFdm p;
    p.latitude = 0.82;   // 47 deg N
    p.longitude = 0.13;  // 7.4 deg E
    p.altitude = 1500.0;
    p.phi = 0.1f;
    p.theta = 0.05f;
    p.psi = 4.0f;
    p.v_north = 300.0f;
    return p;
}

TEST(NetFdm, LayoutIs408BytesWithTheHeaderOffsets) {
    EXPECT_EQ(sizeof(NetFdm), 408u);
    EXPECT_EQ(offsetof(NetFdm, latitude), 16u);
    EXPECT_EQ(offsetof(NetFdm, phi), 36u);
    EXPECT_EQ(offsetof(NetFdm, theta), 40u);
    EXPECT_EQ(offsetof(NetFdm, v_down), 84u);
    EXPECT_EQ(offsetof(NetFdm, warp), 360u);
}

TEST(NetFdm, HandBuiltBigEndianPacketParses) {
    std::vector<std::uint8_t> b(408, 0);
    putU32(b, 0, 24);
    putF64(b, 8, -2.0);      // longitude
    putF64(b, 16, 0.75);     // latitude
    putF64(b, 24, 1234.5);   // altitude
    putF32(b, 36, 0.25f);    // phi
    putF32(b, 40, -0.125f);  // theta
    putF32(b, 44, 3.0f);     // psi
    putF32(b, 76, 100.0f);   // v_north
    putF32(b, 84, -8.0f);    // v_down
    putU32(b, 356, 1700000000u);
    putU32(b, 360, static_cast<std::uint32_t>(-3600));
    putF32(b, 404, 0.5f);  // spoilers, the last field
    // Spot-check the writer itself against literal bytes: 1234.5 is 0x40934A0000000000.
    EXPECT_EQ(b[24], 0x40);
    EXPECT_EQ(b[25], 0x93);
    EXPECT_EQ(b[26], 0x4A);
    const NetFdmParse r = parseNetFdm(b);
    ASSERT_TRUE(r.packet) << toString(r.reason);
    const NetFdm& p = *r.packet;
    EXPECT_EQ(p.version, 24u);
    EXPECT_EQ(p.longitude, -2.0);
    EXPECT_EQ(p.latitude, 0.75);
    EXPECT_EQ(p.altitude, 1234.5);
    EXPECT_EQ(p.phi, 0.25f);
    EXPECT_EQ(p.theta, -0.125f);
    EXPECT_EQ(p.psi, 3.0f);
    EXPECT_EQ(p.v_north, 100.0f);
    EXPECT_EQ(p.v_down, -8.0f);
    EXPECT_EQ(p.cur_time, 1700000000u);
    EXPECT_EQ(p.warp, -3600);
    EXPECT_EQ(p.spoilers, 0.5f);
    const auto wire = encodeNetFdm(p);
    EXPECT_TRUE(std::equal(wire.begin(), wire.end(), b.begin()));
}

TEST(NetFdm, EncodeParseRoundTripIsBitExact) {
    std::mt19937_64 rng(8);
    std::uniform_real_distribution<double> lat(-1.57, 1.57), lon(-3.14, 3.14), alt(-400, 15000), ang(-3, 3);
    for (int i = 0; i < 500; ++i) {
        NetFdm p;
        // Fields not read for the pose: arbitrary bits, NaN patterns included.
        auto* raw = reinterpret_cast<std::uint32_t*>(&p);
        for (std::size_t w = 0; w < sizeof(NetFdm) / 4; ++w) raw[w] = static_cast<std::uint32_t>(rng());
        p.version = (i % 2) ? 24u : 25u;
        p.latitude = lat(rng);
        p.longitude = lon(rng);
        p.altitude = alt(rng);
        p.phi = static_cast<float>(ang(rng));
        p.theta = static_cast<float>(ang(rng) / 2);
        p.psi = static_cast<float>(ang(rng));
        p.v_north = static_cast<float>(ang(rng) * 100);
        p.v_east = static_cast<float>(ang(rng) * 100);
        p.v_down = static_cast<float>(ang(rng) * 10);
        const auto wire = encodeNetFdm(p);
        const NetFdmParse r = parseNetFdm(wire);
        ASSERT_TRUE(r.packet) << i << " " << toString(r.reason);
        EXPECT_EQ(std::memcmp(&*r.packet, &p, sizeof p), 0) << i;
    }
}

struct Bad {
    const char* name;
    NetFdmDrop reason;
    void (*spoil)(NetFdm&);
};

TEST(NetFdm, EveryMalformedKindIsDroppedWithItsReason) {
    constexpr double nan = std::numeric_limits<double>::quiet_NaN();
    constexpr double inf = std::numeric_limits<double>::infinity();
    const Bad cases[] = {
        {"version 23", NetFdmDrop::UnknownVersion, [](NetFdm& p) { p.version = 23; }},
        {"version 26", NetFdmDrop::UnknownVersion, [](NetFdm& p) { p.version = 26; }},
        {"version 0", NetFdmDrop::UnknownVersion, [](NetFdm& p) { p.version = 0; }},
        {"little-endian 24", NetFdmDrop::UnknownVersion, [](NetFdm& p) { p.version = 0x18000000u; }},
        {"NaN latitude", NetFdmDrop::NonFinite, [](NetFdm& p) { p.latitude = nan; }},
        {"NaN longitude", NetFdmDrop::NonFinite, [](NetFdm& p) { p.longitude = nan; }},
        {"inf altitude", NetFdmDrop::NonFinite, [](NetFdm& p) { p.altitude = inf; }},
        {"-inf altitude", NetFdmDrop::NonFinite, [](NetFdm& p) { p.altitude = -inf; }},
        {"NaN phi", NetFdmDrop::NonFinite, [](NetFdm& p) { p.phi = static_cast<float>(nan); }},
        {"NaN theta", NetFdmDrop::NonFinite, [](NetFdm& p) { p.theta = static_cast<float>(nan); }},
        {"inf psi", NetFdmDrop::NonFinite, [](NetFdm& p) { p.psi = static_cast<float>(inf); }},
        {"NaN v_east", NetFdmDrop::NonFinite, [](NetFdm& p) { p.v_east = static_cast<float>(nan); }},
        {"inf v_down", NetFdmDrop::NonFinite, [](NetFdm& p) { p.v_down = static_cast<float>(inf); }},
        {"lat > pi/2", NetFdmDrop::OutOfRange, [](NetFdm& p) { p.latitude = 1.5708; }},
        {"lat < -pi/2", NetFdmDrop::OutOfRange, [](NetFdm& p) { p.latitude = -1.6; }},
        {"lon > pi", NetFdmDrop::OutOfRange, [](NetFdm& p) { p.longitude = 3.1416; }},
        {"lon in degrees", NetFdmDrop::OutOfRange, [](NetFdm& p) { p.longitude = 7.4; }},
        {"altitude -3 km", NetFdmDrop::OutOfRange, [](NetFdm& p) { p.altitude = -3000; }},
        {"altitude 300 km", NetFdmDrop::OutOfRange, [](NetFdm& p) { p.altitude = 3e5; }},
        {"heading in degrees", NetFdmDrop::OutOfRange, [](NetFdm& p) { p.psi = 270.0f; }},
        {"roll 8 rad", NetFdmDrop::OutOfRange, [](NetFdm& p) { p.phi = -8.0f; }},
        {"pitch 3.3 rad", NetFdmDrop::OutOfRange, [](NetFdm& p) { p.theta = 3.3f; }},
        {"speed 40000 ft/s", NetFdmDrop::OutOfRange, [](NetFdm& p) { p.v_north = 40000.0f; }},
    };
    for (const Bad& c : cases) {
        NetFdm p = validPacket();
        ASSERT_TRUE(parseNetFdm(encodeNetFdm(p)).packet);
        c.spoil(p);
        const NetFdmParse r = parseNetFdm(encodeNetFdm(p));
        EXPECT_FALSE(r.packet) << c.name;
        EXPECT_EQ(r.reason, c.reason) << c.name << ": got " << toString(r.reason);
    }
    // Limits themselves are accepted.
    NetFdm edge = validPacket();
    edge.latitude = std::numbers::pi / 2;
    edge.longitude = -std::numbers::pi;
    edge.altitude = kNetFdmMinAltitudeM;
    EXPECT_TRUE(parseNetFdm(encodeNetFdm(edge)).packet);
}

TEST(NetFdm, WrongSizesAreDropped) {
    const auto wire = encodeNetFdm(validPacket());
    std::vector<std::uint8_t> big(wire.begin(), wire.end());
    big.insert(big.end(), wire.begin(), wire.end());  // two packets in one datagram
    for (std::size_t n : {std::size_t{0}, std::size_t{1}, std::size_t{407}, std::size_t{409}, std::size_t{816}}) {
        const std::vector<std::uint8_t> bytes(big.begin(), big.begin() + static_cast<std::ptrdiff_t>(n));
        const NetFdmParse r = parseNetFdm(bytes);
        EXPECT_FALSE(r.packet) << n;
        EXPECT_EQ(r.reason, NetFdmDrop::WrongSize) << n;
    }
}

}  // namespace
