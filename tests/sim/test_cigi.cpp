// The CIGI 3.3 codec (sim/cigi.h): every decoded packet kind against hand-built bytes in
// both byte orders (tests/common/cigi_bytes.h writes them at the ICD's offsets, apart from
// the codec), the Start of Frame bytes, unsupported packets counted and skipped, and every
// drop reason, each with the datagram or packet it refuses.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "cigi_bytes.h"
#include "sim/cigi.h"

namespace {

using namespace skylit::sim::cigi;
using skylit::test::cigi::Bytes;

class CigiOrder : public ::testing::TestWithParam<std::endian> {};

TEST_P(CigiOrder, IgControlFieldsInEitherByteOrder) {
    Bytes b(GetParam());
    b.igControl(0x01020304, 0xA0B0C0D0, true, 1);
    const Decoded d = decode(b.data);
    ASSERT_TRUE(d.igControl) << toString(d.datagramDrop);
    EXPECT_EQ(d.igControl->senderOrder, GetParam());
    EXPECT_EQ(d.igControl->majorVersion, 3);
    EXPECT_EQ(d.igControl->minorVersion, 3);
    EXPECT_EQ(d.igControl->databaseNumber, 7);
    EXPECT_EQ(d.igControl->igMode, IgMode::Operate);
    EXPECT_TRUE(d.igControl->timestampValid);
    EXPECT_EQ(d.igControl->hostFrame, 0x01020304U);
    EXPECT_EQ(d.igControl->timestampTicks, 0xA0B0C0D0U);
    EXPECT_EQ(d.igControl->lastIgFrame, 0x01020303U);
    EXPECT_TRUE(d.packets.empty());
}

TEST_P(CigiOrder, EntityControlFields) {
    Bytes b(GetParam());
    b.igControl(1, 0);
    b.entity(513, 47.25, -122.5, 1234.5, 10.5F, -5.25F, 270.0F);
    const std::size_t p = b.entity(700, 1.5, -2.0, 0.25, 0, 0, 90.0F, 1, true, 513);
    b.u8(p + 4, static_cast<std::uint8_t>(b.data[p + 4] | 0x08 | 0x10 | (2 << 5)));  // collision, inherit, clamp 2
    b.u8(p + 5, 0x10);                                                               // smoothing
    b.u8(p + 6, 128);
    const Decoded d = decode(b.data);
    ASSERT_TRUE(d.igControl);
    ASSERT_EQ(d.packets.size(), 2U);
    const auto& e = std::get<EntityControl>(d.packets[0]);
    EXPECT_EQ(e.entityId, 513);
    EXPECT_EQ(e.state, EntityState::Active);
    EXPECT_FALSE(e.attached);
    EXPECT_EQ(e.entityType, 1234);
    EXPECT_EQ(e.rollDeg, 10.5F);
    EXPECT_EQ(e.pitchDeg, -5.25F);
    EXPECT_EQ(e.yawDeg, 270.0F);
    EXPECT_EQ(e.latOrX, 47.25);
    EXPECT_EQ(e.lonOrY, -122.5);
    EXPECT_EQ(e.altOrZ, 1234.5);
    const auto& a = std::get<EntityControl>(d.packets[1]);
    EXPECT_EQ(a.entityId, 700);
    EXPECT_TRUE(a.attached);
    EXPECT_EQ(a.parentId, 513);
    EXPECT_TRUE(a.collisionDetection);
    EXPECT_TRUE(a.inheritAlpha);
    EXPECT_EQ(a.groundClamp, 2);
    EXPECT_TRUE(a.extrapolationEnabled);
    EXPECT_EQ(a.alpha, 128);
    EXPECT_EQ(a.latOrX, 1.5);
    EXPECT_EQ(a.lonOrY, -2.0);
    EXPECT_EQ(a.altOrZ, 0.25);
}

TEST_P(CigiOrder, RateCelestialAtmosphereFields) {
    Bytes b(GetParam());
    b.igControl(1, 0);
    const std::size_t r = b.rate(9, 100.0F, -2.5F, 3.0F, 1.0F, 2.0F, -3.0F, true);
    b.u8(r + 4, 17);
    b.u8(r + 5, static_cast<std::uint8_t>(b.data[r + 5] | 0x01));
    b.celestial(13, 45, 6212024);  // June 21, 2024
    b.atmosphere(8000.0F, -5.0F);
    const Decoded d = decode(b.data);
    ASSERT_TRUE(d.igControl);
    ASSERT_EQ(d.packets.size(), 3U);
    const auto& rc = std::get<RateControl>(d.packets[0]);
    EXPECT_EQ(rc.entityId, 9);
    EXPECT_EQ(rc.articulatedPartId, 17);
    EXPECT_TRUE(rc.applyToArticulatedPart);
    EXPECT_TRUE(rc.coordinateLocal);
    EXPECT_EQ(rc.xRateMps, 100.0F);
    EXPECT_EQ(rc.yRateMps, -2.5F);
    EXPECT_EQ(rc.zRateMps, 3.0F);
    EXPECT_EQ(rc.rollRateDegPerS, 1.0F);
    EXPECT_EQ(rc.pitchRateDegPerS, 2.0F);
    EXPECT_EQ(rc.yawRateDegPerS, -3.0F);
    const auto& c = std::get<CelestialSphereControl>(d.packets[1]);
    EXPECT_EQ(c.hour, 13);
    EXPECT_EQ(c.minute, 45);
    EXPECT_TRUE(c.ephemerisEnabled);
    EXPECT_TRUE(c.sunEnabled);
    EXPECT_FALSE(c.moonEnabled);
    EXPECT_TRUE(c.dateValid);
    EXPECT_EQ(c.month, 6);
    EXPECT_EQ(c.day, 21);
    EXPECT_EQ(c.year, 2024);
    EXPECT_EQ(c.starIntensityPercent, 50.0F);
    const auto& a = std::get<AtmosphereControl>(d.packets[2]);
    EXPECT_TRUE(a.atmosphericModelEnabled);
    EXPECT_EQ(a.humidityPercent, 40);
    EXPECT_EQ(a.airTempC, -5.0F);
    EXPECT_EQ(a.visibilityM, 8000.0F);
    EXPECT_EQ(a.horizontalWindMps, 5.0F);
    EXPECT_EQ(a.verticalWindMps, 0.5F);
    EXPECT_EQ(a.windDirectionDeg, 270.0F);
    EXPECT_EQ(a.barometricPressureMb, 1013.25F);
}

TEST_P(CigiOrder, ViewControlAndDefinitionFields) {
    Bytes b(GetParam());
    b.igControl(1, 0);
    std::size_t p = b.packet(16, 32);
    b.u16(p + 2, 3);
    b.u8(p + 4, 2);
    b.u8(p + 5, 0x3F);
    b.u16(p + 6, 42);
    const float vc[] = {1.0F, -0.5F, -1.25F, 5.0F, -10.0F, 45.0F};
    for (int i = 0; i < 6; ++i) b.f32(p + 8 + 4 * static_cast<std::size_t>(i), vc[i]);
    p = b.packet(21, 32);
    b.u16(p + 2, 3);
    b.u8(p + 4, 2);
    b.u8(p + 5, static_cast<std::uint8_t>(0x3F | (1 << 6)));             // all enabled, mirror horizontal
    b.u8(p + 6, static_cast<std::uint8_t>(2 | 0x08 | 0x10 | (5 << 5)));  // replicate 2, ortho, reorder, type 5
    const float vd[] = {0.5F, 20000.0F, -30.0F, 30.0F, 20.0F, -20.0F};
    for (int i = 0; i < 6; ++i) b.f32(p + 8 + 4 * static_cast<std::size_t>(i), vd[i]);
    const Decoded d = decode(b.data);
    ASSERT_TRUE(d.igControl);
    ASSERT_EQ(d.packets.size(), 2U) << (d.dropped.empty() ? "" : toString(d.dropped[0].reason));
    const auto& v = std::get<ViewControl>(d.packets[0]);
    EXPECT_EQ(v.viewId, 3);
    EXPECT_EQ(v.groupId, 2);
    EXPECT_TRUE(v.xEnabled && v.yEnabled && v.zEnabled && v.rollEnabled && v.pitchEnabled && v.yawEnabled);
    EXPECT_EQ(v.entityId, 42);
    EXPECT_EQ(v.xM, 1.0F);
    EXPECT_EQ(v.yM, -0.5F);
    EXPECT_EQ(v.zM, -1.25F);
    EXPECT_EQ(v.rollDeg, 5.0F);
    EXPECT_EQ(v.pitchDeg, -10.0F);
    EXPECT_EQ(v.yawDeg, 45.0F);
    const auto& f = std::get<ViewDefinition>(d.packets[1]);
    EXPECT_EQ(f.viewId, 3);
    EXPECT_EQ(f.groupId, 2);
    EXPECT_TRUE(f.nearEnabled && f.farEnabled && f.leftEnabled && f.rightEnabled && f.topEnabled && f.bottomEnabled);
    EXPECT_EQ(f.mirrorMode, 1);
    EXPECT_EQ(f.pixelReplication, 2);
    EXPECT_TRUE(f.orthographic);
    EXPECT_TRUE(f.reorder);
    EXPECT_EQ(f.viewType, 5);
    EXPECT_EQ(f.nearM, 0.5F);
    EXPECT_EQ(f.farM, 20000.0F);
    EXPECT_EQ(f.leftDeg, -30.0F);
    EXPECT_EQ(f.rightDeg, 30.0F);
    EXPECT_EQ(f.topDeg, 20.0F);
    EXPECT_EQ(f.bottomDeg, -20.0F);
}

TEST_P(CigiOrder, StartOfFrameBytesAndRoundTrip) {
    StartOfFrame s;
    s.databaseNumber = -4;
    s.igStatus = 9;
    s.igMode = IgMode::Debug;
    s.timestampValid = true;
    s.earthModelHostDefined = true;
    s.igFrame = 0x11223344;
    s.timestampTicks = 0x55667788;
    s.lastHostFrame = 0x99AABBCC;
    const auto w = encodeStartOfFrame(s, GetParam());
    const bool be = GetParam() == std::endian::big;
    EXPECT_EQ(w[0], 101);
    EXPECT_EQ(w[1], 24);
    EXPECT_EQ(w[2], 3);
    EXPECT_EQ(w[3], 0xFC);  // -4
    EXPECT_EQ(w[4], 9);
    EXPECT_EQ(w[5], (3 << 4) | 0x08 | 0x04 | 2);  // minor 3, earth model, timestamp valid, debug
    EXPECT_EQ(w[6], be ? 0x80 : 0x00);
    EXPECT_EQ(w[7], be ? 0x00 : 0x80);
    EXPECT_EQ(w[8], be ? 0x11 : 0x44);
    EXPECT_EQ(w[11], be ? 0x44 : 0x11);
    EXPECT_EQ(w[12], be ? 0x55 : 0x88);
    EXPECT_EQ(w[16], be ? 0x99 : 0xCC);
    for (std::size_t i = 20; i < 24; ++i) EXPECT_EQ(w[i], 0) << i;
    const auto back = decodeStartOfFrame(w);
    ASSERT_TRUE(back);
    EXPECT_EQ(back->minorVersion, 3);
    EXPECT_EQ(back->databaseNumber, -4);
    EXPECT_EQ(back->igStatus, 9);
    EXPECT_EQ(back->igMode, IgMode::Debug);
    EXPECT_TRUE(back->timestampValid);
    EXPECT_TRUE(back->earthModelHostDefined);
    EXPECT_EQ(back->igFrame, s.igFrame);
    EXPECT_EQ(back->timestampTicks, s.timestampTicks);
    EXPECT_EQ(back->lastHostFrame, s.lastHostFrame);
}

INSTANTIATE_TEST_SUITE_P(BothByteOrders, CigiOrder, ::testing::Values(std::endian::big, std::endian::little),
                         [](const auto& p) { return p.param == std::endian::big ? "big" : "little"; });

TEST(Cigi, UnsupportedPacketsAreCountedAndSkippedBySize) {
    Bytes b;
    b.igControl(1, 0);
    b.packet(4, 32);   // Component Control
    b.packet(6, 32);   // Articulated Part Control
    b.packet(200, 8);  // user-defined
    b.entity(1, 10, 20, 30);
    b.packet(4, 32);
    const Decoded d = decode(b.data);
    ASSERT_TRUE(d.igControl);
    ASSERT_EQ(d.packets.size(), 1U);
    EXPECT_EQ(std::get<EntityControl>(d.packets[0]).latOrX, 10.0);
    EXPECT_EQ(d.unsupported, (std::vector<std::uint8_t>{4, 6, 200, 4}));
    Counters c;
    c.add(d);
    EXPECT_EQ(c.unsupportedById[4], 2);
    EXPECT_EQ(c.unsupportedById[6], 1);
    EXPECT_EQ(c.unsupportedById[200], 1);
    EXPECT_EQ(c.packetsById[kIgControlId], 1);
    EXPECT_EQ(c.packetsById[kEntityControlId], 1);
    EXPECT_EQ(c.droppedTotal(), 0);
    const std::string text = describe(c);
    EXPECT_NE(text.find("entity_control 1"), std::string::npos) << text;
    EXPECT_NE(text.find("id 4 2"), std::string::npos) << text;
}

// A datagram with one framing fault: dropped whole, for the reason given.
void expectDatagramDrop(const std::vector<std::uint8_t>& bytes, Drop why) {
    const Decoded d = decode(bytes);
    EXPECT_FALSE(d.igControl);
    EXPECT_EQ(d.datagramDrop, why) << toString(d.datagramDrop) << " instead of " << toString(why);
    EXPECT_TRUE(d.packets.empty());
    EXPECT_TRUE(dropsDatagram(why));
    Counters c;
    c.add(d);
    EXPECT_EQ(c.count(why), 1);
    EXPECT_EQ(c.datagramsDropped, 1);
}

TEST(Cigi, FramingFaultsDropTheWholeDatagram) {
    expectDatagramDrop({}, Drop::DatagramTooShort);
    Bytes ok;
    ok.igControl(1, 0);
    ok.entity(1, 10, 20, 30);
    ASSERT_TRUE(decode(ok.data).igControl);

    expectDatagramDrop(std::vector<std::uint8_t>(ok.data.begin(), ok.data.begin() + 20), Drop::DatagramTooShort);
    {
        Bytes b;
        b.entity(1, 10, 20, 30);
        b.igControl(1, 0);
        expectDatagramDrop(b.data, Drop::NotIgControlFirst);
    }
    {
        auto b = ok.data;
        b[2] = 2;  // CIGI 2
        expectDatagramDrop(b, Drop::UnsupportedVersion);
        b = ok.data;
        b[1] = 16;  // CIGI 3.0/3.1 IG Control
        expectDatagramDrop(b, Drop::UnsupportedVersion);
    }
    {
        auto b = ok.data;
        b[6] = 0x80;
        b[7] = 0x80;
        expectDatagramDrop(b, Drop::BadByteSwapMagic);
        b[6] = 0x00;
        b[7] = 0x00;
        expectDatagramDrop(b, Drop::BadByteSwapMagic);
    }
    {
        auto b = ok.data;
        b[24 + 1] = 0;  // the entity's size
        expectDatagramDrop(b, Drop::PacketSizeZero);
        b[24 + 1] = 1;
        expectDatagramDrop(b, Drop::PacketSizeZero);
        b[24 + 1] = 44;
        expectDatagramDrop(b, Drop::PacketSizeNotMultipleOf8);
        b[24 + 1] = 56;  // 8 bytes past the end
        expectDatagramDrop(b, Drop::PacketPastEnd);
        b[24 + 1] = 48;
        b.push_back(3);  // a lone byte after the last packet: no room for a header
        expectDatagramDrop(b, Drop::PacketPastEnd);
    }
    {
        // A fault late in the datagram drops the good packets before it too.
        auto b = ok.data;
        b.insert(b.end(), {4, 24, 0, 0, 0, 0, 0, 0});  // claims 24 bytes, has 8
        expectDatagramDrop(b, Drop::PacketPastEnd);
    }
}

// A datagram whose second packet is refused: the datagram and the other packets are kept.
void expectPacketDrop(Bytes& b, std::uint8_t id, Drop why) {
    b.entity(77, 1, 2, 3);  // a good packet after the bad one
    const Decoded d = decode(b.data);
    ASSERT_TRUE(d.igControl) << toString(d.datagramDrop);
    ASSERT_EQ(d.dropped.size(), 1U);
    EXPECT_EQ(d.dropped[0].packetId, id);
    EXPECT_EQ(d.dropped[0].reason, why) << toString(d.dropped[0].reason) << " instead of " << toString(why);
    EXPECT_FALSE(dropsDatagram(why));
    ASSERT_EQ(d.packets.size(), 1U);
    EXPECT_EQ(std::get<EntityControl>(d.packets[0]).entityId, 77);
}

TEST(Cigi, PacketTooShortForItsKindIsDroppedAlone) {
    for (std::uint8_t id : {kEntityControlId, kRateControlId, kCelestialSphereControlId, kAtmosphereControlId,
                            kViewControlId, kViewDefinitionId}) {
        Bytes b;
        b.igControl(1, 0);
        b.packet(id, 8);
        expectPacketDrop(b, id, Drop::PacketTooShort);
    }
    // Longer than the kind's size is the sender's extension: read, the tail skipped.
    Bytes b;
    b.igControl(1, 0);
    b.entity(5, 1, 2, 3);
    b.data[24 + 1] = 56;
    b.data.resize(b.data.size() + 8, 0xEE);
    const Decoded d = decode(b.data);
    ASSERT_TRUE(d.igControl);
    ASSERT_EQ(d.packets.size(), 1U);
    EXPECT_EQ(std::get<EntityControl>(d.packets[0]).altOrZ, 3.0);
}

TEST(Cigi, NonFiniteFieldsAreDroppedAlone) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const float inf = std::numeric_limits<float>::infinity();
    {
        Bytes b;
        b.igControl(1, 0);
        b.entity(1, nan, 0, 0);
        expectPacketDrop(b, kEntityControlId, Drop::NonFinite);
    }
    {
        Bytes b(std::endian::little);
        b.igControl(1, 0);
        b.entity(1, 0, 0, 0, 0, 0, inf);
        expectPacketDrop(b, kEntityControlId, Drop::NonFinite);
    }
    {
        Bytes b;
        b.igControl(1, 0);
        b.rate(1, 0, static_cast<float>(nan), 0);
        expectPacketDrop(b, kRateControlId, Drop::NonFinite);
    }
    {
        Bytes b;
        b.igControl(1, 0);
        b.atmosphere(static_cast<float>(nan));
        expectPacketDrop(b, kAtmosphereControlId, Drop::NonFinite);
    }
    {
        Bytes b;
        b.igControl(1, 0);
        const std::size_t p = b.packet(16, 32);
        b.u8(p + 5, 0x01);
        b.f32(p + 8, inf);
        expectPacketDrop(b, kViewControlId, Drop::NonFinite);
    }
    {
        Bytes b;
        b.igControl(1, 0);
        const std::size_t p = b.packet(21, 32);
        b.u8(p + 5, 0x04);
        b.f32(p + 16, static_cast<float>(nan));
        expectPacketDrop(b, kViewDefinitionId, Drop::NonFinite);
    }
}

TEST(Cigi, DisabledViewFieldsAreNotChecked) {
    Bytes b;
    b.igControl(1, 0);
    const std::size_t p = b.packet(21, 32);
    b.u8(p + 5, 0x00);  // nothing enabled
    b.f32(p + 16, std::numeric_limits<float>::quiet_NaN());
    const Decoded d = decode(b.data);
    ASSERT_TRUE(d.igControl);
    EXPECT_TRUE(d.dropped.empty());
    EXPECT_EQ(d.packets.size(), 1U);
}

TEST(Cigi, OutOfRangeFieldsAreDroppedAlone) {
    struct Case {
        const char* what;
        std::function<void(Bytes&)> build;
        std::uint8_t id;
    };
    const std::vector<Case> cases = {
        {"latitude 90.5", [](Bytes& b) { b.entity(1, 90.5, 0, 0); }, kEntityControlId},
        {"longitude -180.5", [](Bytes& b) { b.entity(1, 0, -180.5, 0); }, kEntityControlId},
        {"altitude 300 km", [](Bytes& b) { b.entity(1, 0, 0, 300e3); }, kEntityControlId},
        {"pitch 91", [](Bytes& b) { b.entity(1, 0, 0, 0, 0, 91.0F, 0); }, kEntityControlId},
        {"roll 400", [](Bytes& b) { b.entity(1, 0, 0, 0, 400.0F, 0, 0); }, kEntityControlId},
        {"reserved state 3", [](Bytes& b) { b.entity(1, 0, 0, 0, 0, 0, 0, 3); }, kEntityControlId},
        {"attached to itself", [](Bytes& b) { b.entity(4, 0, 0, 0, 0, 0, 0, 1, true, 4); }, kEntityControlId},
        {"attach offset 2000 km", [](Bytes& b) { b.entity(4, 2e6, 0, 0, 0, 0, 0, 1, true, 1); }, kEntityControlId},
        {"rate 20 km/s", [](Bytes& b) { b.rate(1, 20000.0F, 0, 0); }, kRateControlId},
        {"hour 24", [](Bytes& b) { b.celestial(24, 0, 1012024); }, kCelestialSphereControlId},
        {"minute 60", [](Bytes& b) { b.celestial(12, 60, 1012024); }, kCelestialSphereControlId},
        {"month 13", [](Bytes& b) { b.celestial(12, 0, 13012024); }, kCelestialSphereControlId},
        {"day 0", [](Bytes& b) { b.celestial(12, 0, 1002024); }, kCelestialSphereControlId},
        {"visibility -1", [](Bytes& b) { b.atmosphere(-1.0F); }, kAtmosphereControlId},
        {"air below absolute zero", [](Bytes& b) { b.atmosphere(1000.0F, -300.0F); }, kAtmosphereControlId},
        {"view pitch 100",
         [](Bytes& b) {
             const std::size_t p = b.packet(16, 32);
             b.u8(p + 5, 0x10);
             b.f32(p + 24, 100.0F);
         },
         kViewControlId},
        {"half-angle 90",
         [](Bytes& b) {
             const std::size_t p = b.packet(21, 32);
             b.u8(p + 5, 0x08);
             b.f32(p + 20, 90.0F);
         },
         kViewDefinitionId},
        {"far before near",
         [](Bytes& b) {
             const std::size_t p = b.packet(21, 32);
             b.u8(p + 5, 0x03);
             b.f32(p + 8, 100.0F);
             b.f32(p + 12, 10.0F);
         },
         kViewDefinitionId},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.what);
        Bytes b;
        b.igControl(1, 0);
        c.build(b);
        expectPacketDrop(b, c.id, Drop::OutOfRange);
    }
    // An inactive entity's stale pose is not checked (hosts leave it as it was).
    Bytes b;
    b.igControl(1, 0);
    b.entity(1, 95.0, 0, 0, 0, 0, 0, 0);
    const Decoded d = decode(b.data);
    ASSERT_TRUE(d.igControl);
    EXPECT_TRUE(d.dropped.empty());
    ASSERT_EQ(d.packets.size(), 1U);
    EXPECT_EQ(std::get<EntityControl>(d.packets[0]).state, EntityState::Inactive);
    // A date that is not valid is not checked either.
    Bytes c;
    c.igControl(1, 0);
    c.celestial(12, 0, 99999999, false);
    EXPECT_TRUE(decode(c.data).dropped.empty());
}

TEST(Cigi, EveryDropReasonHasAName) {
    for (std::size_t i = 0; i < kDropKinds; ++i) EXPECT_NE(toString(static_cast<Drop>(i)), "?") << i;
}

TEST(Cigi, RandomBytesNeverThrowAndStayInsideTheDatagram) {
    // A valid datagram mutated at random; each result must be consistent with the rules:
    // accepted ones decode only what fits, dropped ones carry a framing reason.
    Bytes b;
    b.igControl(1, 0);
    b.entity(1, 10, 20, 30);
    b.rate(1, 1, 2, 3);
    b.celestial(12, 0, 1012024);
    b.packet(4, 32);
    std::mt19937 rng(17);
    for (int i = 0; i < 20000; ++i) {
        std::vector<std::uint8_t> m = b.data;
        const int flips = 1 + static_cast<int>(rng() % 4);
        for (int k = 0; k < flips; ++k) m[rng() % m.size()] = static_cast<std::uint8_t>(rng());
        m.resize(rng() % (m.size() + 9), 0x5A);
        const Decoded d = decode(m);
        if (!d.igControl) {
            EXPECT_TRUE(dropsDatagram(d.datagramDrop));
            continue;
        }
        EXPECT_LE((d.packets.size() + d.dropped.size() + d.unsupported.size() + 1) * 8, m.size());
    }
}

}  // namespace
