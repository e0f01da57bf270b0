// A CIGI 3.3 host written with the CIGI Class Library (the reference implementation), for the
// tests: it plays a scripted scenario to an image generator over UDP at a fixed host rate and
// writes what it sent, so that a test can compare what skylit recorded with the truth. The
// scenario holds an ownship flying a geodesic, a circling aircraft, an entity attached to it
// with offsets, one created and destroyed midway, a Rate Control, the time of day, the
// visibility and two views; datagrams are lost and swapped with a fixed seed. Every Start of
// Frame datagram that comes back is parsed by the CCL and counted, so that a reply the
// reference cannot read shows as a failure. The poses of the truth file are world poses
// computed here with GeographicLib, independently of skylit's code: an attached entity's world
// pose is its parent's pose carried through the body-frame offset.
//
// Usage: skylit_ccl_host --ig HOST:PORT [--ig HOST:PORT ...] [--frames N] [--rate HZ] [--loss F]
//          [--reorder F] [--seed S] [--truth FILE] [--sof FILE] [--sent FILE]
// --sent writes each datagram's host frame and the wall clock (CLOCK_REALTIME, us since 1970)
// when it went out, so that a test can tell how long after its host frame an IG drew.
// With several --ig, every datagram goes to each IG in turn, the same bytes (a visual system
// of one IG per channel fed by one host stream); Start of Frame from any of them is parsed.
#include <CigiAtmosCtrl.h>
#include <CigiBaseEventProcessor.h>
#include <CigiCelestialCtrl.h>
#include <CigiEntityCtrlV3_3.h>
#include <CigiExceptions.h>
#include <CigiHostSession.h>
#include <CigiIGCtrlV3_3.h>
#include <CigiIncomingMsg.h>
#include <CigiOutgoingMsg.h>
#include <CigiRateCtrlV3_2.h>
#include <CigiSOFV3_2.h>
#include <CigiViewCtrlV3.h>
#include <CigiViewDefV3.h>
#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>
#include <GeographicLib/Geocentric.hpp>
#include <GeographicLib/Geodesic.hpp>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <optional>
#include <random>
#include <string>
#include <thread>
#include <vector>

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

struct Options {
    std::vector<std::pair<std::string, int>> igs;  // HOST, PORT of each --ig
    int frames = 300;
    double rateHz = 60.0;
    double loss = 0.0;
    double reorder = 0.0;
    unsigned seed = 1;
    std::string truthPath;
    std::string sofPath;
    std::string sentPath;
};

[[noreturn]] void usage(const std::string& why) {
    std::cerr << "skylit_ccl_host: " << why
              << "\nusage: skylit_ccl_host --ig HOST:PORT [--ig HOST:PORT ...] [--frames N] [--rate HZ] [--loss F] "
                 "[--reorder F] "
                 "[--seed S] [--truth FILE] [--sof FILE] [--sent FILE]\n";
    std::exit(2);
}

Options parse(int argc, char** argv) {
    Options o;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= argc) usage(a + " needs a value");
            return argv[++i];
        };
        if (a == "--ig") {
            const std::string v = value();
            const auto colon = v.rfind(':');
            if (colon == std::string::npos) usage("--ig wants HOST:PORT");
            const int port = std::atoi(v.c_str() + colon + 1);
            if (port <= 0 || port > 65535) usage("--ig " + v + ": no port");
            o.igs.emplace_back(v.substr(0, colon), port);
        } else if (a == "--frames") {
            o.frames = std::atoi(value().c_str());
        } else if (a == "--rate") {
            o.rateHz = std::atof(value().c_str());
        } else if (a == "--loss") {
            o.loss = std::atof(value().c_str());
        } else if (a == "--reorder") {
            o.reorder = std::atof(value().c_str());
        } else if (a == "--seed") {
            o.seed = static_cast<unsigned>(std::atoi(value().c_str()));
        } else if (a == "--truth") {
            o.truthPath = value();
        } else if (a == "--sof") {
            o.sofPath = value();
        } else if (a == "--sent") {
            o.sentPath = value();
        } else {
            usage("unknown option " + a);
        }
    }
    if (o.igs.empty()) usage("--ig HOST:PORT is required");
    if (o.frames <= 0 || !(o.rateHz > 0.0)) usage("--frames and --rate must be positive");
    return o;
}

// A geodetic pose: degrees, metres above the WGS84 ellipsoid; yaw from true north,
// pitch up, roll right wing down (CIGI's Entity Control conventions).
struct Pose {
    double lat = 0, lon = 0, alt = 0;
    double yaw = 0, pitch = 0, roll = 0;
};

using Mat3 = std::array<std::array<double, 3>, 3>;

Mat3 mul(const Mat3& a, const Mat3& b) {
    Mat3 r{};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            for (int k = 0; k < 3; ++k) r[i][j] += a[i][k] * b[k][j];
    return r;
}

Mat3 transpose(const Mat3& a) {
    Mat3 r{};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) r[i][j] = a[j][i];
    return r;
}

// nedFromBody for yaw, pitch, roll in degrees (z-y-x order, body x forward, y right, z down).
Mat3 nedFromBody(double yawDeg, double pitchDeg, double rollDeg) {
    const double cy = std::cos(yawDeg * kDeg), sy = std::sin(yawDeg * kDeg);
    const double cp = std::cos(pitchDeg * kDeg), sp = std::sin(pitchDeg * kDeg);
    const double cr = std::cos(rollDeg * kDeg), sr = std::sin(rollDeg * kDeg);
    return Mat3{{{cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr},
                 {sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr},
                 {-sp, cp * sr, cp * cr}}};
}

// ecefFromNed at a point, from GeographicLib's ecefFromEnu rotation (Geocentric::Forward's M;
// LocalCartesian's M would be relative to its own origin's frame instead).
Mat3 ecefFromNed(double lat, double lon) {
    std::vector<double> m(9);
    double x, y, z;
    GeographicLib::Geocentric::WGS84().Forward(lat, lon, 0.0, x, y, z, m);
    // m is row-major ecefFromEnu; NED = (N, E, -U) = (enu[1], enu[0], -enu[2]).
    Mat3 r{};
    for (int i = 0; i < 3; ++i) {
        r[i][0] = m[3 * i + 1];
        r[i][1] = m[3 * i + 0];
        r[i][2] = -m[3 * i + 2];
    }
    return r;
}

// The world pose of a child attached with a body-frame offset (metres, x forward, y right,
// z down) and relative yaw/pitch/roll (degrees) to its parent.
Pose attachedWorldPose(const Pose& parent, const std::array<double, 3>& offsetM, const Pose& relative) {
    const GeographicLib::Geocentric& earth = GeographicLib::Geocentric::WGS84();
    double px, py, pz;
    earth.Forward(parent.lat, parent.lon, parent.alt, px, py, pz);
    const Mat3 ecefFromParent = mul(ecefFromNed(parent.lat, parent.lon),
                                    nedFromBody(parent.yaw, parent.pitch, parent.roll));
    std::array<double, 3> c{px, py, pz};
    for (int i = 0; i < 3; ++i)
        for (int k = 0; k < 3; ++k) c[i] += ecefFromParent[i][k] * offsetM[k];
    Pose out;
    earth.Reverse(c[0], c[1], c[2], out.lat, out.lon, out.alt);
    const Mat3 ecefFromChild = mul(ecefFromParent, nedFromBody(relative.yaw, relative.pitch, relative.roll));
    const Mat3 n = mul(transpose(ecefFromNed(out.lat, out.lon)), ecefFromChild);  // nedFromChild
    out.pitch = -std::asin(std::max(-1.0, std::min(1.0, n[2][0]))) / kDeg;
    out.roll = std::atan2(n[2][1], n[2][2]) / kDeg;
    out.yaw = std::atan2(n[1][0], n[0][0]) / kDeg;
    if (out.yaw < 0) out.yaw += 360.0;
    return out;
}

// The scripted scenario, as a closed-form function of the host time t (s).
constexpr double kStartLat = 46.95, kStartLon = 7.45;

Pose ownship(double t) {
    const GeographicLib::Geodesic& g = GeographicLib::Geodesic::WGS84();
    Pose p;
    double azi2;
    g.Direct(kStartLat, kStartLon, 30.0, 80.0 * t, p.lat, p.lon, azi2);
    p.alt = 1200.0 + 2.0 * t;
    p.yaw = azi2 < 0 ? azi2 + 360.0 : azi2;
    p.pitch = 1.4;
    p.roll = 0.0;
    return p;
}

Pose circler(double t) {
    const GeographicLib::Geodesic& g = GeographicLib::Geodesic::WGS84();
    const double bearing = 360.0 * t / 60.0;  // one turn a minute, clockwise seen from above
    Pose p;
    double azi2;
    g.Direct(46.96, 7.47, bearing, 1500.0, p.lat, p.lon, azi2);
    p.alt = 1500.0;
    double yaw = azi2 + 90.0;
    while (yaw >= 360.0) yaw -= 360.0;
    while (yaw < 0.0) yaw += 360.0;
    p.yaw = yaw;
    p.pitch = 0.0;
    p.roll = 20.0;
    return p;
}

const std::array<double, 3> kAttachOffsetM{-12.0, 3.0, 1.0};
const Pose kAttachRelative{0, 0, 0, 5.0, 0.0, 0.0};
constexpr int kLateCreateFrame = 60, kLateRemoveFrame = 150;

Pose lateEntity(double t) {
    Pose p{46.94, 7.44, 900.0 + 5.0 * t, 270.0, -2.0, 0.0};
    return p;
}

class SofCounter : public CigiBaseEventProcessor {
public:
    void OnPacketReceived(CigiBasePacket* packet) override {
        auto* sof = dynamic_cast<CigiSOFV3_2*>(packet);
        if (sof == nullptr) {
            ++wrongKind;
            return;
        }
        ++parsed;
        lastIgFrame = sof->GetFrameCntr();
        lastHostFrame = sof->GetLastRcvdHostFrame();
        rows.push_back({sof->GetFrameCntr(), sof->GetLastRcvdHostFrame(), static_cast<unsigned>(sof->GetIGStatus()),
                        static_cast<unsigned>(sof->GetIGMode()), static_cast<int>(sof->GetDatabaseID())});
    }
    struct Row {
        unsigned igFrame, lastHostFrame, status, mode;
        int database;
    };
    std::vector<Row> rows;
    long parsed = 0, wrongKind = 0;
    unsigned lastIgFrame = 0, lastHostFrame = 0;
};

struct Truth {
    int frame;
    double t;
    int entity;
    Pose p;
    bool sent;
};

}  // namespace

int main(int argc, char** argv) {
    const Options opt = parse(argc, argv);

    const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
    if (fd < 0) {
        std::perror("socket");
        return 1;
    }
    sockaddr_in local{};
    local.sin_family = AF_INET;
    local.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    if (::bind(fd, reinterpret_cast<sockaddr*>(&local), sizeof local) != 0) {
        std::perror("bind");
        return 1;
    }
    ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) | O_NONBLOCK);
    std::vector<sockaddr_in> igs;
    for (const auto& [host, port] : opt.igs) {
        sockaddr_in ig{};
        ig.sin_family = AF_INET;
        ig.sin_port = htons(static_cast<std::uint16_t>(port));
        if (::inet_pton(AF_INET, host.c_str(), &ig.sin_addr) != 1) usage("--ig host must be an IPv4 address");
        igs.push_back(ig);
    }

    CigiHostSession session(1, 32768, 2, 32768);
    session.SetCigiVersion(3, 3);
    session.SetSynchronous(true);
    CigiOutgoingMsg& out = session.GetOutgoingMsgMgr();
    CigiIncomingMsg& in = session.GetIncomingMsgMgr();
    in.SetReaderCigiVersion(3, 3);
    in.UsingIteration(false);
    SofCounter sofs;
    in.RegisterEventProcessor(CIGI_SOF_PACKET_ID_V3_2, &sofs);
    out.BeginMsg();

    std::mt19937 rng(opt.seed);
    std::uniform_real_distribution<double> uniform(0.0, 1.0);
    std::vector<Truth> truth;
    std::optional<std::vector<std::uint8_t>> held;  // a datagram kept back to be sent after the next
    long sent = 0, lost = 0, swapped = 0, recvDatagrams = 0, parseFailures = 0;

    auto drain = [&]() {
        std::array<std::uint8_t, 65536> buf;
        for (;;) {
            const ssize_t n = ::recv(fd, buf.data(), buf.size(), 0);
            if (n <= 0) break;
            ++recvDatagrams;
            try {
                if (in.ProcessIncomingMsg(buf.data(), static_cast<int>(n)) != CIGI_SUCCESS) ++parseFailures;
            } catch (const CigiException&) {
                ++parseFailures;
            }
        }
    };
    std::vector<std::pair<std::uint32_t, long long>> sentAt;  // host frame, wall us
    auto send = [&](const std::vector<std::uint8_t>& d) {
        // The host frame counter: IG Control's bytes 8..11, in this machine's byte order.
        std::uint32_t frame = 0;
        std::memcpy(&frame, d.data() + 8, sizeof frame);
        sentAt.emplace_back(frame, std::chrono::duration_cast<std::chrono::microseconds>(
                                       std::chrono::system_clock::now().time_since_epoch())
                                       .count());
        for (sockaddr_in& ig : igs) ::sendto(fd, d.data(), d.size(), 0, reinterpret_cast<sockaddr*>(&ig), sizeof ig);
        ++sent;
    };

    const auto start = std::chrono::steady_clock::now();
    const double dt = 1.0 / opt.rateHz;
    for (int k = 0; k < opt.frames; ++k) {
        std::this_thread::sleep_until(start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                  std::chrono::duration<double>(k * dt)));
        drain();
        const double t = k * dt;

        CigiIGCtrlV3_3 igc;
        igc.SetIGMode(CigiBaseIGCtrl::Operate);
        igc.SetDatabaseID(0);
        igc.SetFrameCntr(static_cast<Cigi_uint32>(k));
        igc.SetTimeStampValid(true);
        igc.SetTimeStamp(static_cast<Cigi_uint32>(std::llround(t * 1e5)));  // 10 us ticks
        igc.SetLastRcvdIGFrame(sofs.lastIgFrame);
        out << igc;

        const bool dropThis = uniform(rng) < opt.loss;
        auto entity = [&](int id, int type, const Pose& p, CigiBaseEntityCtrl::EntityStateGrp state) {
            CigiEntityCtrlV3_3 e;
            e.SetEntityID(static_cast<Cigi_uint16>(id));
            e.SetEntityType(static_cast<Cigi_uint16>(type));
            e.SetEntityState(state);
            e.SetAttachState(CigiBaseEntityCtrl::Detach);
            e.SetAlpha(255);
            e.SetLat(p.lat);
            e.SetLon(p.lon);
            e.SetAlt(p.alt);
            e.SetYaw(static_cast<float>(p.yaw));
            e.SetPitch(static_cast<float>(p.pitch));
            e.SetRoll(static_cast<float>(p.roll));
            out << e;
            if (state == CigiBaseEntityCtrl::Active) truth.push_back({k, t, id, p, !dropThis});
        };
        const Pose own = ownship(t), circ = circler(t);
        entity(0, 1, own, CigiBaseEntityCtrl::Active);
        entity(1, 2, circ, CigiBaseEntityCtrl::Active);
        {
            CigiEntityCtrlV3_3 e;
            e.SetEntityID(2);
            e.SetEntityType(3);
            e.SetEntityState(CigiBaseEntityCtrl::Active);
            e.SetAttachState(CigiBaseEntityCtrl::Attach);
            e.SetParentID(1);
            e.SetAlpha(255);
            e.SetXoff(kAttachOffsetM[0]);
            e.SetYoff(kAttachOffsetM[1]);
            e.SetZoff(kAttachOffsetM[2]);
            e.SetYaw(static_cast<float>(kAttachRelative.yaw));
            e.SetPitch(static_cast<float>(kAttachRelative.pitch));
            e.SetRoll(static_cast<float>(kAttachRelative.roll));
            out << e;
            // The truth uses the float32 angles the wire carries, as the IG sees them.
            Pose wireParent = circ;
            wireParent.yaw = static_cast<float>(circ.yaw);
            wireParent.pitch = static_cast<float>(circ.pitch);
            wireParent.roll = static_cast<float>(circ.roll);
            truth.push_back({k, t, 2, attachedWorldPose(wireParent, kAttachOffsetM, kAttachRelative), !dropThis});
        }
        if (k >= kLateCreateFrame && k < kLateRemoveFrame) entity(3, 4, lateEntity(t), CigiBaseEntityCtrl::Active);
        else if (k >= kLateRemoveFrame && k < kLateRemoveFrame + 5)
            entity(3, 4, lateEntity(t), CigiBaseEntityCtrl::Remove);

        if (k == 0 || k % 30 == 0) {
            CigiRateCtrlV3_2 rate;  // the ownship's velocity in its body frame
            rate.SetEntityID(0);
            rate.SetApplyToArtPart(false);
            rate.SetCoordSys(CigiBaseRateCtrl::Local);
            rate.SetXRate(80.0f);
            rate.SetYRate(0.0f);
            rate.SetZRate(-2.0f);
            out << rate;

            CigiCelestialCtrlV3 sky;
            sky.SetEphemerisEn(true);
            sky.SetSunEn(true);
            sky.SetDateVld(true);
            sky.SetYear(2026);
            sky.SetMonth(6);
            sky.SetDay(21);
            sky.SetHour(10);
            sky.SetMinute(30);
            sky.SetStarInt(0.0f);
            out << sky;

            CigiAtmosCtrlV3 air;
            air.SetAtmosEn(true);
            air.SetVisibility(25000.0f);
            air.SetHumidity(40);
            air.SetAirTemp(15.0f);
            air.SetBaroPress(1013.25f);
            out << air;

            for (int v = 0; v < 2; ++v) {
                CigiViewDefV3 def;
                def.SetViewID(static_cast<Cigi_uint16>(v));
                def.SetGroupID(0);
                def.SetFOVLeftEn(true);
                def.SetFOVRightEn(true);
                def.SetFOVTopEn(true);
                def.SetFOVBottomEn(true);
                def.SetFOVNearEn(true);
                def.SetFOVFarEn(true);
                def.SetFOVLeft(-25.0f);
                def.SetFOVRight(25.0f);
                def.SetFOVTop(15.0f);
                def.SetFOVBottom(-15.0f);
                def.SetFOVNear(1.0f);
                def.SetFOVFar(60000.0f);
                out << def;
                CigiViewCtrlV3 ctl;
                ctl.SetViewID(static_cast<Cigi_uint16>(v));
                ctl.SetGroupID(0);
                ctl.SetEntityID(0);
                ctl.SetXOffEn(true);
                ctl.SetYOffEn(true);
                ctl.SetZOffEn(true);
                ctl.SetRollEn(true);
                ctl.SetPitchEn(true);
                ctl.SetYawEn(true);
                ctl.SetXOff(2.0f);
                ctl.SetYOff(0.0f);
                ctl.SetZOff(-1.0f);
                ctl.SetRoll(0.0f);
                ctl.SetPitch(0.0f);
                ctl.SetYaw(v == 0 ? 0.0f : 310.0f);  // 50 degrees to the left; the wire range is [0, 360)
                out << ctl;
            }
        }

        Cigi_uint8* buf = nullptr;
        int len = 0;
        out.PackageMsg(&buf, len);
        std::vector<std::uint8_t> datagram(buf, buf + len);
        out.FreeMsg();

        if (dropThis) {
            ++lost;
        } else if (!held && k + 1 < opt.frames && uniform(rng) < opt.reorder) {
            held = std::move(datagram);  // goes after the next frame's
            ++swapped;
        } else {
            send(datagram);
            if (held) {
                send(*held);
                held.reset();
            }
        }
    }
    if (held) send(*held);
    // Replies to the last frames arrive within an IG frame or two.
    for (int i = 0; i < 20; ++i) {
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
        drain();
    }
    ::close(fd);

    if (!opt.truthPath.empty()) {
        std::ofstream f(opt.truthPath);
        f << "host_frame,t_s,entity_id,lat_deg,lon_deg,h_m,yaw_deg,pitch_deg,roll_deg,sent\n" << std::setprecision(17);
        for (const Truth& r : truth)
            f << r.frame << ',' << r.t << ',' << r.entity << ',' << r.p.lat << ',' << r.p.lon << ',' << r.p.alt << ','
              << r.p.yaw << ',' << r.p.pitch << ',' << r.p.roll << ',' << (r.sent ? 1 : 0) << '\n';
    }
    if (!opt.sofPath.empty()) {
        std::ofstream f(opt.sofPath);
        f << "ig_frame,last_host_frame,ig_status,ig_mode,database\n";
        for (const auto& r : sofs.rows)
            f << r.igFrame << ',' << r.lastHostFrame << ',' << r.status << ',' << r.mode << ',' << r.database << '\n';
    }
    if (!opt.sentPath.empty()) {
        std::ofstream f(opt.sentPath);
        f << "host_frame,wall_unix_us\n";
        for (const auto& [frame, us] : sentAt) f << frame << ',' << us << '\n';
    }
    std::cout << "host: frames " << opt.frames << ", datagrams sent " << sent << ", lost " << lost << ", swapped "
              << swapped << "; replies received " << recvDatagrams << ", start of frame parsed " << sofs.parsed
              << ", parse failures " << parseFailures << ", other packets " << sofs.wrongKind << "\n";
    return 0;
}
