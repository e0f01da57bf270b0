// A live pose stream turned into a pose at any render instant: a bounded ring of the
// latest accepted FGNetFDM packets, each stamped with its receive time, read back a fixed
// render delay behind the clock so that the render instant is normally bracketed by two
// packets and can be interpolated; past the newest packet it extrapolates with the packet's
// velocity for a bounded horizon, then holds. Pure data: no sockets, no clock of its own
// (the caller passes the times), so the tests drive it with any arrival pattern.
//
// Time base: the receive time, in nanoseconds on the caller's clock (NetFdmListener uses the
// kernel's CLOCK_REALTIME receive stamp, bounded by the queue order, so that the stamps of
// one socket never go back). FGNetFDM v24 carries no sub-second sender time:
// its cur_time is whole Unix seconds, too coarse to place 60 Hz packets, so it is not used
// for timing. A packet's place on the timeline (senderNs) is its receive time, except when
// it arrives more than kLiveJitterToleranceNs later than its motion says (the chord from the
// newest packet over the two packets' mean velocity, exact to second order, scaled by the
// median ratio of arrival to motion intervals over the last 15 on-time pairs, so that a
// sender whose sim time runs slower or faster than the wall clock is followed): then it was
// held up on the way, and the motion places it, at most half the render delay before its
// arrival. The timeline thus stays at or before the arrivals, within that bound, and
// re-anchors on every packet that comes on time. Smaller arrival jitter becomes pose error
// (speed x jitter: at most 0.25 m at 250 m/s); on loopback and a LAN it is microseconds.
//
// Order: a packet is Late (dropped, counted) when its receive stamp is earlier than the
// newest one's, or when it lies behind the newest packet along the newest one's velocity
// (the along-track offset (p - p_newest) . v / |v|^2 below -kLiveReorderToleranceS), which
// is how an older packet that arrives after a newer one shows: with no sender time stamp,
// the motion is the only witness of order. Below kLiveReorderMinSpeedMps it cannot be seen
// and does not matter (the poses are the same to centimetres). Duplicate: the same bytes as
// a packet still in the ring (or as the jump candidate, below).
//
// Restarts: a stream can also go back for good (a FlightGear reset or reposition behind the
// aircraft) or be led astray by one forged packet far ahead; with no sender time, every
// later packet would then be Late forever. So the stream starts afresh (the ring emptied,
// the clock ratio forgotten, restarts() counted) in two cases (thresholds in
// sim/input_limits.h, reasons in docs/live-input.md):
// - a jump: a packet farther from the newest than kMaxPlausibleSpeedMps covers in the
//   receive interval plus kLiveJumpSlackM, or whose cur_time is kLiveSimTimeStepBackS or
//   more behind the newest's. It is dropped as Jump and kept as a candidate; when the next
//   packet is no jump from the candidate (the new track is confirmed), the stream restarts
//   with that packet. A packet that fits the old stream drops the candidate: one stray
//   packet costs itself, not the stream.
// - a late run: every packet Late for kLiveLateRunRestartS of receive time and at least
//   kLiveLateRunRestartPackets packets; the stream restarts with the packet that ends it.
//
// Interpolation between the two packets around t = render time - render delay: position by
// cubic Hermite in ECEF with the packets' own NED velocities (converted to ECEF), attitude by
// shortest-arc slerp of the ecefFromBody quaternions (sim/trajectory_interp.h's hermite and
// slerpShortest). Accuracy: that of the Hermite with exact end velocities, h^4 |p''''|/384
// (micrometres at 60 Hz), plus the arrival jitter above; tested on a replayed DCS recording
// with loss, reordering and duplicates: 4 mm and 0.011 deg (tests/sim/test_live_pose.cpp).
// Extrapolation: position + velocity * dt with dt at most maxExtrapolationNs, attitude held (the
// Euler rates are not integrated: 200 ms at 10 deg/s is 2 deg, and a wrong guess there is worse
// than a still one). Memory: capacity packets, whatever the sender does.
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <optional>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "sim/geodesy.h"
#include "sim/net_fdm.h"

namespace skylit::sim {

inline constexpr std::int64_t kLiveRenderDelayNs = 50'000'000;        // 3 packets at 60 Hz
inline constexpr std::int64_t kLiveMaxExtrapolationNs = 200'000'000;  // then the pose holds
inline constexpr double kLiveReorderToleranceS = 1e-3;
inline constexpr double kLiveReorderMinSpeedMps = 1.0;
inline constexpr double kLiveMaxTimingMismatchS = 1.0;
inline constexpr std::int64_t kLiveJitterToleranceNs = 1'000'000;  // arrival later than the motion says
inline constexpr double kFeetToMetres = 0.3048;

struct LivePoseOptions {
    std::size_t capacity = 64;  // packets kept; about 1 s at 60 Hz, 20 x the render delay
    std::int64_t renderDelayNs = kLiveRenderDelayNs;
    std::int64_t maxExtrapolationNs = kLiveMaxExtrapolationNs;
};

enum class LivePoseMode : std::uint8_t {
    Interpolated,  // between two packets (or exactly on one)
    Extrapolated,  // past the newest packet, within the horizon
    Held,          // past the horizon: the extrapolated pose at the horizon, held
    Early,         // before the first packet in the ring (only right after start): the oldest held
};

// One received packet as the buffer keeps it.
struct LivePacket {
    std::int64_t receiveNs = 0;
    std::int64_t senderNs = 0;  // the receive time, or earlier when the packet was held up (below)
    NetFdm packet;
    glm::dvec3 ecefM{0.0};
    glm::dvec3 ecefVelocityMps{0.0};
    glm::dquat ecefFromBody{1, 0, 0, 0};
    bool velocityEstimated = false;  // pushStamped's chord estimate, refined by the next packet
};

struct LivePose {
    std::int64_t stateNs = 0;  // the instant (receive clock) this pose stands for
    glm::dvec3 ecefM{0.0};
    glm::dvec3 ecefVelocityMps{0.0};
    glm::dquat ecefFromBody{1, 0, 0, 0};
    Geodetic position;                // heightM: FlightGear's "above sea level"
    HeadingPitchRoll nedFromBodyHpr;  // in the NED frame at `position`
    LivePoseMode mode = LivePoseMode::Interpolated;
    double addedLatencyS = 0;  // render time - stateNs: the render delay, more when held
};

struct LivePoseStats {
    long samples = 0, interpolated = 0, extrapolated = 0, held = 0, early = 0, empty = 0;
    double latencySumS = 0, latencyMaxS = 0;  // of addedLatencyS over samples
    double meanLatencyS() const {
        const long shown = samples - empty;
        return shown > 0 ? latencySumS / static_cast<double>(shown) : 0.0;
    }
};

// A packet's pose in ECEF: position from lat/lon/altitude (altitude taken as height above
// the ellipsoid, the project's convention without a geoid), velocity from v_north/east/down,
// attitude from psi/theta/phi in the NED frame at the point. Exact to double rounding of
// the (float) fields.
LivePacket livePacketFromNetFdm(const NetFdm& p, std::int64_t receiveNs);

class LivePoseBuffer {
public:
    explicit LivePoseBuffer(LivePoseOptions options = {});

    // Accepts the packet, or returns why not (Late, Duplicate, Jump). The oldest packet
    // leaves when the ring is full. May restart the stream (above).
    std::optional<NetFdmDrop> push(const NetFdm& p, std::int64_t receiveNs);
    // A packet whose place on the timeline its sender stamped (k.senderNs, e.g. CIGI's IG
    // Control timestamp; sim/cigi_session.h): kept in stamp order, Late when its stamp is not
    // after the newest one's, and none of push()'s arrival-time heuristics apply (the
    // sender's clock is the timeline; peek() and sample() then take render instants on that
    // clock). With estimateVelocity the packet's velocity is the chord from the newest packet
    // over the stamp interval, and the newest packet's, when it was estimated too, becomes the
    // central difference of its two neighbours (exact for constant acceleration on even
    // steps), so that every packet but the newest carries a second-order velocity for the
    // Hermite. Otherwise k.ecefVelocityMps is the sender's own (CIGI Rate Control).
    std::optional<NetFdmDrop> pushStamped(LivePacket k, bool estimateVelocity);
    // The extrapolation horizon from now on (CIGI: longer while the host gives rates).
    void setMaxExtrapolationNs(std::int64_t ns);
    // Forgets the stream: the next packet is the first (a new sender took over). Counted.
    void restart();
    long restarts() const { return restarts_; }
    // The pose shown at renderNs (nullopt before any packet); counts the mode and latency.
    std::optional<LivePose> sample(std::int64_t renderNs);
    // The same without counting.
    std::optional<LivePose> peek(std::int64_t renderNs) const;

    const LivePoseStats& stats() const { return stats_; }
    const LivePoseOptions& options() const { return options_; }
    std::size_t size() const { return ring_.size(); }
    const std::deque<LivePacket>& packets() const { return ring_; }

private:
    LivePoseOptions options_;
    std::deque<LivePacket> ring_;
    LivePoseStats stats_;
    // Receive interval / motion interval of recent pairs of on-time packets, and their median.
    static constexpr std::size_t kRatioSamples = 15;
    std::deque<double> ratios_;
    double clockRatio() const;
    long restarts_ = 0;
    std::optional<LivePacket> jumpCandidate_;  // the first packet of what may be a new track
    long lateRun_ = 0;                         // Late packets since the last accepted one
    std::int64_t lateRunStartNs_ = 0;          // the receive time of the first of them
};

}  // namespace skylit::sim
