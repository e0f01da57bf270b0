// skylit's CIGI 3.3 codec (sim/cigi.h) against the CIGI Class Library 3.3.3, the standard's
// reference implementation: datagrams packed by the library's host session decode to the
// fields that were set, field for field; Start of Frame packets that skylit encodes, in
// either byte order, parse in the library's host session to the same fields; and the
// library's own Start of Frame decodes in skylit's codec. The library packs in the machine's
// byte order (little-endian here), so the big-endian direction is checked through skylit's
// encoder read by the library, which swaps on the byte-swap magic.
#include <CigiAtmosCtrl.h>
#include <CigiBaseEventProcessor.h>
#include <CigiCelestialCtrl.h>
#include <CigiCompCtrlV3_3.h>
#include <CigiEntityCtrlV3_3.h>
#include <CigiHostSession.h>
#include <CigiIGCtrlV3_3.h>
#include <CigiIGSession.h>
#include <CigiIncomingMsg.h>
#include <CigiOutgoingMsg.h>
#include <CigiRateCtrlV3_2.h>
#include <CigiSOFV3_2.h>
#include <CigiViewCtrlV3.h>
#include <CigiViewDefV3.h>
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <vector>

#include "sim/cigi.h"

namespace cigi = skylit::sim::cigi;

namespace {

// One datagram packed by the CCL's host session from the packets streamed into `fill`.
template <typename Fill>
std::vector<std::uint8_t> hostDatagram(Fill fill) {
    CigiHostSession session(1, 32768, 2, 32768);
    session.SetCigiVersion(3, 3);
    session.SetSynchronous(true);
    CigiOutgoingMsg& out = session.GetOutgoingMsgMgr();
    out.BeginMsg();
    fill(out);
    Cigi_uint8* buf = nullptr;
    int len = 0;
    out.PackageMsg(&buf, len);
    std::vector<std::uint8_t> bytes(buf, buf + len);
    out.FreeMsg();
    return bytes;
}

template <typename T>
const T& only(const cigi::Decoded& d, std::size_t index) {
    EXPECT_LT(index, d.packets.size());
    const T* p = std::get_if<T>(&d.packets.at(index));
    EXPECT_NE(p, nullptr) << "packet " << index << " has another kind";
    static const T empty{};
    return p ? *p : empty;
}

TEST(CigiCodecAgainstCcl, IgControlAndEntityControlDecodeToTheFieldsTheLibrarySet) {
    const auto bytes = hostDatagram([](CigiOutgoingMsg& out) {
        CigiIGCtrlV3_3 igc;
        igc.SetDatabaseID(7);
        igc.SetIGMode(CigiBaseIGCtrl::Operate);
        igc.SetTimeStampValid(true);
        igc.SetSmoothingEn(true);
        igc.SetFrameCntr(123456u);
        igc.SetTimeStamp(987654u);
        igc.SetLastRcvdIGFrame(4242u);
        out << igc;
        CigiEntityCtrlV3_3 free;
        free.SetEntityID(17);
        free.SetEntityType(1234);
        free.SetEntityState(CigiBaseEntityCtrl::Active);
        free.SetAttachState(CigiBaseEntityCtrl::Detach);
        free.SetAlpha(200);
        free.SetLat(46.951234567890123);
        free.SetLon(-7.456789012345678);
        free.SetAlt(1234.5678);
        free.SetYaw(271.25f);
        free.SetPitch(-12.5f);
        free.SetRoll(33.75f);
        out << free;
        CigiEntityCtrlV3_3 child;
        child.SetEntityID(18);
        child.SetEntityType(9);
        child.SetEntityState(CigiBaseEntityCtrl::Remove);
        child.SetAttachState(CigiBaseEntityCtrl::Attach);
        child.SetParentID(17);
        child.SetXoff(-12.25);
        child.SetYoff(3.5);
        child.SetZoff(1.125);
        child.SetYaw(5.0f);
        out << child;
    });
    const cigi::Decoded d = cigi::decode(bytes);
    ASSERT_TRUE(d.igControl.has_value()) << cigi::toString(d.datagramDrop);
    EXPECT_EQ(d.igControl->majorVersion, 3);
    EXPECT_EQ(d.igControl->minorVersion, 3);
    EXPECT_EQ(d.igControl->databaseNumber, 7);
    EXPECT_EQ(d.igControl->igMode, cigi::IgMode::Operate);
    EXPECT_TRUE(d.igControl->timestampValid);
    EXPECT_TRUE(d.igControl->extrapolationEnabled);
    EXPECT_EQ(d.igControl->hostFrame, 123456u);
    EXPECT_EQ(d.igControl->timestampTicks, 987654u);
    EXPECT_EQ(d.igControl->lastIgFrame, 4242u);
    EXPECT_EQ(d.igControl->senderOrder, std::endian::native);
    EXPECT_TRUE(d.dropped.empty());
    EXPECT_TRUE(d.unsupported.empty());
    ASSERT_EQ(d.packets.size(), 2u);

    const auto& a = only<cigi::EntityControl>(d, 0);
    EXPECT_EQ(a.entityId, 17);
    EXPECT_EQ(a.entityType, 1234);
    EXPECT_EQ(a.state, cigi::EntityState::Active);
    EXPECT_FALSE(a.attached);
    EXPECT_EQ(a.alpha, 200);
    // The wire carries these as IEEE doubles and floats: equal to the bit.
    EXPECT_EQ(a.latOrX, 46.951234567890123);
    EXPECT_EQ(a.lonOrY, -7.456789012345678);
    EXPECT_EQ(a.altOrZ, 1234.5678);
    EXPECT_EQ(a.yawDeg, 271.25f);
    EXPECT_EQ(a.pitchDeg, -12.5f);
    EXPECT_EQ(a.rollDeg, 33.75f);

    const auto& c = only<cigi::EntityControl>(d, 1);
    EXPECT_EQ(c.entityId, 18);
    EXPECT_EQ(c.entityType, 9);
    EXPECT_EQ(c.state, cigi::EntityState::Destroyed);
    EXPECT_TRUE(c.attached);
    EXPECT_EQ(c.parentId, 17);
    EXPECT_EQ(c.latOrX, -12.25);
    EXPECT_EQ(c.lonOrY, 3.5);
    EXPECT_EQ(c.altOrZ, 1.125);
    EXPECT_EQ(c.yawDeg, 5.0f);
}

TEST(CigiCodecAgainstCcl, RateCelestialAtmosphereAndViewPacketsDecodeToTheFieldsTheLibrarySet) {
    const auto bytes = hostDatagram([](CigiOutgoingMsg& out) {
        CigiIGCtrlV3_3 igc;
        igc.SetIGMode(CigiBaseIGCtrl::Operate);
        out << igc;
        CigiRateCtrlV3_2 rate;
        rate.SetEntityID(3);
        rate.SetArtPartID(0);
        rate.SetApplyToArtPart(false);
        rate.SetCoordSys(CigiBaseRateCtrl::Local);
        rate.SetXRate(80.5f);
        rate.SetYRate(-1.25f);
        rate.SetZRate(-2.0f);
        rate.SetRollRate(3.0f);
        rate.SetPitchRate(-4.5f);
        rate.SetYawRate(6.25f);
        out << rate;
        CigiCelestialCtrlV3 sky;
        sky.SetHour(10);
        sky.SetMinute(30);
        sky.SetEphemerisEn(true);
        sky.SetSunEn(true);
        sky.SetMoonEn(false);
        sky.SetStarEn(true);
        sky.SetDateVld(true);
        sky.SetMonth(6);
        sky.SetDay(21);
        sky.SetYear(2026);
        sky.SetStarInt(42.5f);
        out << sky;
        CigiAtmosCtrlV3 air;
        air.SetAtmosEn(true);
        air.SetHumidity(40);
        air.SetAirTemp(15.5f);
        air.SetVisibility(25000.0f);
        air.SetHorizWindSp(7.5f);
        air.SetVertWindSp(-0.5f);
        air.SetWindDir(270.0f);
        air.SetBaroPress(1013.25f);
        out << air;
        CigiViewCtrlV3 vc;
        vc.SetViewID(2);
        vc.SetGroupID(1);
        vc.SetEntityID(5);
        vc.SetXOffEn(true);
        vc.SetYOffEn(false);
        vc.SetZOffEn(true);
        vc.SetRollEn(false);
        vc.SetPitchEn(true);
        vc.SetYawEn(true);
        vc.SetXOff(2.5f);
        vc.SetYOff(-1.0f);
        vc.SetZOff(-0.75f);
        vc.SetRoll(1.0f);
        vc.SetPitch(-3.0f);
        vc.SetYaw(310.0f);
        out << vc;
        CigiViewDefV3 vd;
        vd.SetViewID(2);
        vd.SetGroupID(1);
        vd.SetFOVNearEn(true);
        vd.SetFOVFarEn(true);
        vd.SetFOVLeftEn(true);
        vd.SetFOVRightEn(true);
        vd.SetFOVTopEn(true);
        vd.SetFOVBottomEn(false);
        vd.SetFOVNear(0.5f);
        vd.SetFOVFar(60000.0f);
        vd.SetFOVLeft(-35.0f);
        vd.SetFOVRight(20.0f);
        vd.SetFOVTop(15.5f);
        vd.SetFOVBottom(-12.0f);
        out << vd;
        // A kind skylit does not implement: counted by its id and skipped by its size.
        CigiCompCtrlV3_3 comp;
        comp.SetCompID(1);
        out << comp;
    });
    const cigi::Decoded d = cigi::decode(bytes);
    ASSERT_TRUE(d.igControl.has_value()) << cigi::toString(d.datagramDrop);
    EXPECT_TRUE(d.dropped.empty());
    ASSERT_EQ(d.unsupported.size(), 1u);
    EXPECT_EQ(d.unsupported[0], 4);  // Component Control
    ASSERT_EQ(d.packets.size(), 5u);

    const auto& r = only<cigi::RateControl>(d, 0);
    EXPECT_EQ(r.entityId, 3);
    EXPECT_FALSE(r.applyToArticulatedPart);
    EXPECT_TRUE(r.coordinateLocal);
    EXPECT_EQ(r.xRateMps, 80.5f);
    EXPECT_EQ(r.yRateMps, -1.25f);
    EXPECT_EQ(r.zRateMps, -2.0f);
    EXPECT_EQ(r.rollRateDegPerS, 3.0f);
    EXPECT_EQ(r.pitchRateDegPerS, -4.5f);
    EXPECT_EQ(r.yawRateDegPerS, 6.25f);

    const auto& s = only<cigi::CelestialSphereControl>(d, 1);
    EXPECT_EQ(s.hour, 10);
    EXPECT_EQ(s.minute, 30);
    EXPECT_TRUE(s.ephemerisEnabled);
    EXPECT_TRUE(s.sunEnabled);
    EXPECT_FALSE(s.moonEnabled);
    EXPECT_TRUE(s.starEnabled);
    EXPECT_TRUE(s.dateValid);
    EXPECT_EQ(s.month, 6);
    EXPECT_EQ(s.day, 21);
    EXPECT_EQ(s.year, 2026);
    EXPECT_EQ(s.starIntensityPercent, 42.5f);

    const auto& a = only<cigi::AtmosphereControl>(d, 2);
    EXPECT_TRUE(a.atmosphericModelEnabled);
    EXPECT_EQ(a.humidityPercent, 40);
    EXPECT_EQ(a.airTempC, 15.5f);
    EXPECT_EQ(a.visibilityM, 25000.0f);
    EXPECT_EQ(a.horizontalWindMps, 7.5f);
    EXPECT_EQ(a.verticalWindMps, -0.5f);
    EXPECT_EQ(a.windDirectionDeg, 270.0f);
    EXPECT_EQ(a.barometricPressureMb, 1013.25f);

    const auto& vc = only<cigi::ViewControl>(d, 3);
    EXPECT_EQ(vc.viewId, 2);
    EXPECT_EQ(vc.groupId, 1);
    EXPECT_EQ(vc.entityId, 5);
    EXPECT_TRUE(vc.xEnabled);
    EXPECT_FALSE(vc.yEnabled);
    EXPECT_TRUE(vc.zEnabled);
    EXPECT_FALSE(vc.rollEnabled);
    EXPECT_TRUE(vc.pitchEnabled);
    EXPECT_TRUE(vc.yawEnabled);
    EXPECT_EQ(vc.xM, 2.5f);
    EXPECT_EQ(vc.yM, -1.0f);
    EXPECT_EQ(vc.zM, -0.75f);
    EXPECT_EQ(vc.rollDeg, 1.0f);
    EXPECT_EQ(vc.pitchDeg, -3.0f);
    EXPECT_EQ(vc.yawDeg, 310.0f);

    const auto& vd = only<cigi::ViewDefinition>(d, 4);
    EXPECT_EQ(vd.viewId, 2);
    EXPECT_EQ(vd.groupId, 1);
    EXPECT_TRUE(vd.nearEnabled);
    EXPECT_TRUE(vd.farEnabled);
    EXPECT_TRUE(vd.leftEnabled);
    EXPECT_TRUE(vd.rightEnabled);
    EXPECT_TRUE(vd.topEnabled);
    EXPECT_FALSE(vd.bottomEnabled);
    EXPECT_EQ(vd.nearM, 0.5f);
    EXPECT_EQ(vd.farM, 60000.0f);
    EXPECT_EQ(vd.leftDeg, -35.0f);
    EXPECT_EQ(vd.rightDeg, 20.0f);
    EXPECT_EQ(vd.topDeg, 15.5f);
    EXPECT_EQ(vd.bottomDeg, -12.0f);
}

// Records the Start of Frame fields the CCL's host session reads.
class SofReader : public CigiBaseEventProcessor {
public:
    void OnPacketReceived(CigiBasePacket* packet) override {
        auto* sof = dynamic_cast<CigiSOFV3_2*>(packet);
        ASSERT_NE(sof, nullptr);
        ++count;
        igFrame = sof->GetFrameCntr();
        lastHostFrame = sof->GetLastRcvdHostFrame();
        timestamp = sof->GetTimeStamp();
        timestampValid = sof->GetTimeStampValid();
        status = sof->GetIGStatus();
        mode = static_cast<int>(sof->GetIGMode());
        database = sof->GetDatabaseID();
        earthModel = static_cast<int>(sof->GetEarthRefModel());
    }
    int count = 0;
    Cigi_uint32 igFrame = 0, lastHostFrame = 0, timestamp = 0;
    bool timestampValid = false;
    int status = -1, mode = -1, database = -100, earthModel = -1;
};

TEST(CigiCodecAgainstCcl, StartOfFrameInEitherByteOrderParsesInTheLibrary) {
    for (const std::endian order : {std::endian::big, std::endian::little}) {
        cigi::StartOfFrame sof;
        sof.databaseNumber = 5;
        sof.igStatus = 0;
        sof.igMode = cigi::IgMode::Operate;
        sof.timestampValid = true;
        sof.igFrame = 0x01020304u;
        sof.timestampTicks = 0x0a0b0c0du;
        sof.lastHostFrame = 77777u;
        auto wire = cigi::encodeStartOfFrame(sof, order);

        CigiHostSession session(1, 32768, 2, 32768);
        session.SetCigiVersion(3, 3);
        CigiIncomingMsg& in = session.GetIncomingMsgMgr();
        in.SetReaderCigiVersion(3, 3);
        in.UsingIteration(false);
        SofReader reader;
        in.RegisterEventProcessor(CIGI_SOF_PACKET_ID_V3_2, &reader);
        EXPECT_EQ(in.ProcessIncomingMsg(wire.data(), static_cast<int>(wire.size())), CIGI_SUCCESS);
        const char* name = order == std::endian::big ? "big-endian" : "little-endian";
        ASSERT_EQ(reader.count, 1) << name;
        EXPECT_EQ(reader.igFrame, 0x01020304u) << name;
        EXPECT_EQ(reader.lastHostFrame, 77777u) << name;
        EXPECT_EQ(reader.timestamp, 0x0a0b0c0du) << name;
        EXPECT_TRUE(reader.timestampValid) << name;
        EXPECT_EQ(reader.status, 0) << name;
        EXPECT_EQ(reader.mode, static_cast<int>(CigiBaseSOF::Operate)) << name;
        EXPECT_EQ(reader.database, 5) << name;
        EXPECT_EQ(reader.earthModel, static_cast<int>(CigiBaseSOF::WGS84)) << name;
    }
}

TEST(CigiCodecAgainstCcl, TheLibrarysStartOfFrameDecodesInSkylitsCodec) {
    CigiIGSession session(1, 32768, 2, 32768);
    session.SetCigiVersion(3, 3);
    session.SetSynchronous(true);
    CigiOutgoingMsg& out = session.GetOutgoingMsgMgr();
    out.BeginMsg();
    CigiSOFV3_2 sof;
    sof.SetDatabaseID(3);
    sof.SetIGStatus(2);
    sof.SetIGMode(CigiBaseSOF::Standby);
    sof.SetTimeStampValid(true);
    sof.SetEarthRefModel(CigiBaseSOF::WGS84);
    sof.SetFrameCntr(99u);
    sof.SetTimeStamp(123u);
    sof.SetLastRcvdHostFrame(98u);
    out << sof;
    Cigi_uint8* buf = nullptr;
    int len = 0;
    out.PackageMsg(&buf, len);
    const std::vector<std::uint8_t> bytes(buf, buf + len);
    out.FreeMsg();

    const auto got = cigi::decodeStartOfFrame(bytes);
    ASSERT_TRUE(got.has_value());
    EXPECT_EQ(got->majorVersion, 3);
    EXPECT_EQ(got->minorVersion, 3);
    EXPECT_EQ(got->databaseNumber, 3);
    EXPECT_EQ(got->igStatus, 2);
    EXPECT_EQ(got->igMode, cigi::IgMode::Standby);
    EXPECT_TRUE(got->timestampValid);
    EXPECT_FALSE(got->earthModelHostDefined);
    EXPECT_EQ(got->igFrame, 99u);
    EXPECT_EQ(got->timestampTicks, 123u);
    EXPECT_EQ(got->lastHostFrame, 98u);
}

}  // namespace
