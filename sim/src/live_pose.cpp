// The live pose buffer: ordering, duplicate and late checks on arrival, and the
// interpolated / extrapolated / held pose at a render instant (sim/live_pose.h).
#include "sim/live_pose.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <numbers>

#include "base/check.h"
#include "sim/input_limits.h"
#include "sim/trajectory_interp.h"

namespace skylit::sim {

namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

double seconds(std::int64_t ns) {
    return static_cast<double>(ns) * 1e-9;
}

// Whether `next` cannot follow `from` in one stream: farther than the fastest plausible body
// flies in the receive interval (plus the burst slack), or sim time rewound. cur_time is
// unsigned; the difference is taken signed so that a wrap or a zero field is no rewind.
bool isJump(const LivePacket& from, const LivePacket& next) {
    const double gapS = std::max(0.0, seconds(next.receiveNs - from.receiveNs));
    const double reachM = limits::kLiveJumpSlackM + limits::kMaxPlausibleSpeedMps * gapS;
    if (glm::length(next.ecefM - from.ecefM) > reachM) return true;
    const auto back = static_cast<std::int32_t>(from.packet.cur_time - next.packet.cur_time);
    return back >= static_cast<std::int32_t>(limits::kLiveSimTimeStepBackS);
}

}  // namespace

LivePacket livePacketFromNetFdm(const NetFdm& p, std::int64_t receiveNs) {
    LivePacket out;
    out.receiveNs = receiveNs;
    out.packet = p;
    const Geodetic at{p.latitude * kDegPerRad, p.longitude * kDegPerRad, p.altitude};
    out.ecefM = ecefFromGeodetic(at);
    const glm::dvec3 nedMps = glm::dvec3(p.v_north, p.v_east, p.v_down) * kFeetToMetres;
    out.ecefVelocityMps = ecefFromNed(at.latDeg, at.lonDeg) * nedMps;
    const HeadingPitchRoll hpr{static_cast<double>(p.psi) * kDegPerRad, static_cast<double>(p.theta) * kDegPerRad,
                               static_cast<double>(p.phi) * kDegPerRad};
    out.ecefFromBody = ecefFromBodyQuat(at, hpr);
    return out;
}

LivePoseBuffer::LivePoseBuffer(LivePoseOptions options) : options_(options) {
    SKYLIT_CHECK_GE(options_.capacity, 2);
    SKYLIT_CHECK(options_.renderDelayNs >= 0 && options_.maxExtrapolationNs >= 0);
}

std::optional<NetFdmDrop> LivePoseBuffer::push(const NetFdm& p, std::int64_t receiveNs) {
    for (const LivePacket& k : ring_) {
        if (std::memcmp(&k.packet, &p, sizeof(NetFdm)) == 0) return NetFdmDrop::Duplicate;
    }
    // A stray packet sent twice must not confirm itself as a new track.
    if (jumpCandidate_ && std::memcmp(&jumpCandidate_->packet, &p, sizeof(NetFdm)) == 0) return NetFdmDrop::Duplicate;
    LivePacket next = livePacketFromNetFdm(p, receiveNs);
    next.senderNs = receiveNs;  // moved below when the motion says the packet was held up
    if (!ring_.empty() && isJump(ring_.back(), next)) {
        lateRun_ = 0;
        if (!jumpCandidate_ || isJump(*jumpCandidate_, next) || receiveNs < jumpCandidate_->receiveNs) {
            jumpCandidate_ = next;
            return NetFdmDrop::Jump;
        }
        restart();  // the candidate and this packet agree: a new track (a reset, a reposition)
    }
    jumpCandidate_.reset();  // this packet fits the stream: the candidate was a stray packet
    if (!ring_.empty()) {
        const LivePacket& newest = ring_.back();
        // Every packet late for a sustained run: the newest packet, not the stream, is wrong.
        const auto late = [&] {
            if (lateRun_++ == 0) lateRunStartNs_ = receiveNs;
            if (lateRun_ < limits::kLiveLateRunRestartPackets ||
                seconds(receiveNs - lateRunStartNs_) < limits::kLiveLateRunRestartS)
                return true;
            restart();
            return false;
        };
        const glm::dvec3 chord = next.ecefM - newest.ecefM;
        const double speed2 = glm::dot(newest.ecefVelocityMps, newest.ecefVelocityMps);
        if (receiveNs < newest.receiveNs ||
            (speed2 >= kLiveReorderMinSpeedMps * kLiveReorderMinSpeedMps &&
             glm::dot(chord, newest.ecefVelocityMps) / speed2 < -kLiveReorderToleranceS)) {
            if (late()) return NetFdmDrop::Late;
        }
    }
    lateRun_ = 0;
    if (!ring_.empty()) {
        const LivePacket& newest = ring_.back();
        const glm::dvec3 chord = next.ecefM - newest.ecefM;
        const double speed2 = glm::dot(newest.ecefVelocityMps, newest.ecefVelocityMps);
        if (speed2 >= kLiveReorderMinSpeedMps * kLiveReorderMinSpeedMps) {
            // The send interval from the motion: the chord over the mean velocity, exact to
            // second order (p1 - p0 = v0 h + a h^2 / 2 and (v0 + v1) / 2 = v0 + a h / 2). A
            // packet that arrives more than the jitter tolerance later than that (held up on
            // the way, but not overtaken) is placed where its motion puts it, not where it
            // arrived; on time, the arrival stands, so the timeline never drifts off the clock.
            const glm::dvec3 vMean = (newest.ecefVelocityMps + next.ecefVelocityMps) * 0.5;
            const double vMean2 = glm::dot(vMean, vMean);
            if (vMean2 >= kLiveReorderMinSpeedMps * kLiveReorderMinSpeedMps) {
                // The sender's sim time need not run at the wall clock's rate (a simulator
                // that falls behind, a time warp): the send interval on the receive clock is
                // the motion's interval times the median ratio of recent on-time arrivals.
                const double motionS = glm::dot(chord, vMean) / vMean2;
                const double hS = motionS * clockRatio();
                const double arrivalGapS = seconds(receiveNs - newest.senderNs);
                // A reposition or a sim reset breaks the motion; then the arrival stands.
                if (hS > 0 && arrivalGapS - hS > seconds(kLiveJitterToleranceNs) &&
                    arrivalGapS - hS < kLiveMaxTimingMismatchS)
                    next.senderNs = newest.senderNs + static_cast<std::int64_t>(std::llround(hS * 1e9));
                // Every arrival pair samples the clock ratio; the median keeps held-up ones out.
                const double ratio = motionS > 0 ? seconds(receiveNs - newest.receiveNs) / motionS : 0.0;
                if (ratio > 0.1 && ratio < 10) {
                    if (ratios_.size() >= kRatioSamples) ratios_.pop_front();
                    ratios_.push_back(ratio);
                }
            }
        }
        // Runs of late arrivals would let the timeline walk away from the clock; half the render
        // delay is as far as it may lag, so the render instant stays among the packets.
        next.senderNs = std::max(next.senderNs, receiveNs - options_.renderDelayNs / 2);
        if (next.senderNs <= newest.senderNs) next.senderNs = newest.senderNs + 1;
        // q and -q are one rotation: keep the ring sign-continuous so slerp takes the short arc
        // without a test per sample.
        if (glm::dot(newest.ecefFromBody, next.ecefFromBody) < 0) next.ecefFromBody = -next.ecefFromBody;
    }
    if (ring_.size() >= options_.capacity) ring_.pop_front();
    ring_.push_back(next);
    return std::nullopt;
}

std::optional<NetFdmDrop> LivePoseBuffer::pushStamped(LivePacket k, bool estimateVelocity) {
    k.velocityEstimated = estimateVelocity;
    if (!ring_.empty()) {
        LivePacket& newest = ring_.back();
        if (k.senderNs <= newest.senderNs) return NetFdmDrop::Late;
        if (estimateVelocity) {
            // A chord faster than any body flies is a reposition, not motion: no velocity
            // is better than a wild one (the Hermite then eases across the step).
            const auto chord = [](const LivePacket& a, const LivePacket& b) {
                const glm::dvec3 v = (b.ecefM - a.ecefM) / seconds(b.senderNs - a.senderNs);
                return glm::length(v) <= limits::kMaxPlausibleSpeedMps ? v : glm::dvec3(0.0);
            };
            k.ecefVelocityMps = chord(newest, k);
            if (newest.velocityEstimated)
                newest.ecefVelocityMps = ring_.size() >= 2 ? chord(ring_[ring_.size() - 2], k) : k.ecefVelocityMps;
        }
        if (glm::dot(newest.ecefFromBody, k.ecefFromBody) < 0) k.ecefFromBody = -k.ecefFromBody;
    }
    if (ring_.size() >= options_.capacity) ring_.pop_front();
    ring_.push_back(k);
    return std::nullopt;
}

void LivePoseBuffer::setMaxExtrapolationNs(std::int64_t ns) {
    SKYLIT_CHECK_GE(ns, 0);
    options_.maxExtrapolationNs = ns;
}

void LivePoseBuffer::restart() {
    ring_.clear();
    ratios_.clear();
    jumpCandidate_.reset();
    lateRun_ = 0;
    ++restarts_;
}

double LivePoseBuffer::clockRatio() const {
    if (ratios_.empty()) return 1.0;
    std::array<double, kRatioSamples> sorted{};
    std::copy(ratios_.begin(), ratios_.end(), sorted.begin());
    const auto n = static_cast<std::ptrdiff_t>(ratios_.size());
    std::nth_element(sorted.begin(), sorted.begin() + n / 2, sorted.begin() + n);
    return sorted[static_cast<std::size_t>(n / 2)];
}

std::optional<LivePose> LivePoseBuffer::peek(std::int64_t renderNs) const {
    if (ring_.empty()) return std::nullopt;
    const std::int64_t target = renderNs - options_.renderDelayNs;
    LivePose out;
    const LivePacket& newest = ring_.back();
    const LivePacket& oldest = ring_.front();
    if (target >= newest.senderNs) {
        const std::int64_t ahead = target - newest.senderNs;
        const std::int64_t used = std::min(ahead, options_.maxExtrapolationNs);
        out.stateNs = newest.senderNs + used;
        out.ecefM = newest.ecefM + newest.ecefVelocityMps * seconds(used);
        out.ecefVelocityMps = ahead > used ? glm::dvec3(0.0) : newest.ecefVelocityMps;
        out.ecefFromBody = newest.ecefFromBody;
        out.mode = ahead == 0     ? LivePoseMode::Interpolated
                   : ahead > used ? LivePoseMode::Held
                                  : LivePoseMode::Extrapolated;
    } else if (target < oldest.senderNs) {
        out.stateNs = oldest.senderNs;
        out.ecefM = oldest.ecefM;
        out.ecefVelocityMps = oldest.ecefVelocityMps;
        out.ecefFromBody = oldest.ecefFromBody;
        out.mode = LivePoseMode::Early;
    } else {
        // The first packet later than target; its predecessor is at or before it.
        const auto after = std::upper_bound(ring_.begin(), ring_.end(), target,
                                            [](std::int64_t t, const LivePacket& k) { return t < k.senderNs; });
        const LivePacket& b = *after;
        const LivePacket& a = *(after - 1);
        const double hS = seconds(b.senderNs - a.senderNs);
        const double u = seconds(target - a.senderNs) / hS;
        const HermitePoint hp = hermite(a.ecefM, a.ecefVelocityMps, b.ecefM, b.ecefVelocityMps, hS, u);
        out.stateNs = target;
        out.ecefM = hp.position;
        out.ecefVelocityMps = hp.velocity;
        out.ecefFromBody = slerpShortest(a.ecefFromBody, b.ecefFromBody, u);
        out.mode = LivePoseMode::Interpolated;
    }
    out.position = geodeticFromEcef(out.ecefM);
    out.nedFromBodyHpr = headingPitchRollFromEcefFromBody(out.position, out.ecefFromBody);
    out.addedLatencyS = seconds(renderNs - out.stateNs);
    return out;
}

std::optional<LivePose> LivePoseBuffer::sample(std::int64_t renderNs) {
    ++stats_.samples;
    std::optional<LivePose> pose = peek(renderNs);
    if (!pose) {
        ++stats_.empty;
        return pose;
    }
    switch (pose->mode) {
        case LivePoseMode::Interpolated: ++stats_.interpolated; break;
        case LivePoseMode::Extrapolated: ++stats_.extrapolated; break;
        case LivePoseMode::Held: ++stats_.held; break;
        case LivePoseMode::Early: ++stats_.early; break;
    }
    stats_.latencySumS += pose->addedLatencyS;
    stats_.latencyMaxS = std::max(stats_.latencyMaxS, pose->addedLatencyS);
    return pose;
}

}  // namespace skylit::sim
