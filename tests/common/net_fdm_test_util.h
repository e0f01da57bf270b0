// Test helpers for live native-FDM input, shared by tests/sim and tests/app: a recorded
// trajectory turned into the FGNetFDM packets FlightGear would send for it, and a loopback
// UDP sender (which also receives: the CIGI tests' host). Header-only (each test binary
// includes it once per file that needs it). The recording is the MIT-licensed copy in
// tests/data (tests/data/trajectories/NOTICE.md), so the tests run in a bare clone.
#pragma once

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstdint>
#include <numbers>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/geodesy.h"
#include "sim/live_pose.h"
#include "sim/net_fdm.h"
#include "sim/trajectory.h"
#include "sim/trajectory_interp.h"

namespace skylit::testing {

inline std::string testTrajectory(const std::string& rel) {
    return std::string(SKYLIT_TEST_DATA) + "/trajectories/" + rel;
}

// The DCS recording's fighter "d01" (recorded attitude, about 250 m/s, 220 s), loaded once.
inline const sim::TrajectoryObject& recordedFighter() {
    static const sim::Trajectory tr = sim::loadTrajectory(testTrajectory("acmi/simple-acmi.txt.acmi"));
    for (const auto& o : tr.objects)
        if (o.id == "d01") return o;
    throw std::runtime_error("acmi/simple-acmi.txt.acmi: no object d01");
}

// The packet FlightGear would send for a state: angles in radians (floats, as on the wire),
// the NED velocity in ft/s from the interpolator's ECEF velocity. `serial` goes into fields
// the pose does not use (cur_time, visibility), so consecutive packets are never byte-equal.
inline sim::NetFdm netFdmFromState(const sim::TrajectoryState& st, std::uint32_t serial) {
    constexpr double radPerDeg = std::numbers::pi / 180.0;
    sim::NetFdm p;
    p.latitude = st.position.latDeg * radPerDeg;
    p.longitude = st.position.lonDeg * radPerDeg;
    p.altitude = st.position.heightM;
    p.psi = static_cast<float>(st.nedFromBodyHpr.headingDeg * radPerDeg);
    p.theta = static_cast<float>(st.nedFromBodyHpr.pitchDeg * radPerDeg);
    p.phi = static_cast<float>(st.nedFromBodyHpr.rollDeg * radPerDeg);
    const glm::dvec3 ned = sim::nedFromEcef(st.position.latDeg, st.position.lonDeg) * st.ecefVelocityMps;
    p.v_north = static_cast<float>(ned.x / sim::kFeetToMetres);
    p.v_east = static_cast<float>(ned.y / sim::kFeetToMetres);
    p.v_down = static_cast<float>(ned.z / sim::kFeetToMetres);
    p.cur_time = 1600000000u + serial / 60u;
    p.visibility = static_cast<float>(serial);
    p.num_engines = 1;
    return p;
}

// The truth a packet stands for: its own fields read back exactly as the receiver reads
// them (float angles included), so comparisons measure the receiver, not float rounding.
inline sim::LivePacket truthOf(const sim::NetFdm& p) {
    return sim::livePacketFromNetFdm(p, 0);
}

// A UDP socket that sends datagrams to 127.0.0.1:port, from 127.0.0.1 and a port of its
// own (port()), as an fgfs process does: two senders are two ports.
class LoopbackSender {
public:
    explicit LoopbackSender(std::uint16_t port) : fd_(socket(AF_INET, SOCK_DGRAM, 0)) {
        to_.sin_family = AF_INET;
        to_.sin_port = htons(port);
        to_.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
        sockaddr_in self{};
        self.sin_family = AF_INET;
        self.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
        socklen_t len = sizeof self;
        if (bind(fd_, reinterpret_cast<const sockaddr*>(&self), sizeof self) != 0 ||
            getsockname(fd_, reinterpret_cast<sockaddr*>(&self), &len) != 0)
            throw std::runtime_error("LoopbackSender: cannot bind 127.0.0.1:0");
        port_ = ntohs(self.sin_port);
    }
    std::uint16_t port() const { return port_; }
    ~LoopbackSender() { close(fd_); }
    LoopbackSender(const LoopbackSender&) = delete;
    LoopbackSender& operator=(const LoopbackSender&) = delete;
    bool send(std::span<const std::uint8_t> bytes) const {
        return sendto(fd_, bytes.data(), bytes.size(), 0, reinterpret_cast<const sockaddr*>(&to_), sizeof to_) ==
               static_cast<ssize_t>(bytes.size());
    }
    bool send(const sim::NetFdm& p) const {
        const auto wire = sim::encodeNetFdm(p);
        return send(std::span<const std::uint8_t>(wire));
    }
    // The next datagram sent to this socket (a CIGI IG's Start of Frame), waiting up to
    // timeoutMs.
    std::optional<std::vector<std::uint8_t>> receive(int timeoutMs) const {
        pollfd p{fd_, POLLIN, 0};
        if (::poll(&p, 1, timeoutMs) <= 0) return std::nullopt;
        std::vector<std::uint8_t> buf(65536);
        const ssize_t got = recv(fd_, buf.data(), buf.size(), MSG_DONTWAIT);
        if (got < 0) return std::nullopt;
        buf.resize(static_cast<std::size_t>(got));
        return buf;
    }

private:
    int fd_;
    sockaddr_in to_{};
    std::uint16_t port_ = 0;
};

// Angle between two rotations, degrees.
inline double angleBetweenDeg(const glm::dquat& a, const glm::dquat& b) {
    const double d = std::min(1.0, std::abs(glm::dot(a, b)));
    return 2.0 * std::acos(d) * 180.0 / std::numbers::pi;
}

}  // namespace skylit::testing
