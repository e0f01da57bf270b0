// The CIGI IG session: host time, the entity table and its pose rings, attach chains, rates,
// views and the environment (sim/cigi_session.h has the rules).
#include "sim/cigi_session.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "base/check.h"

namespace skylit::sim::cigi {

namespace {

constexpr double kRadPerDeg = std::numbers::pi / 180.0;

// A pose ring's pose as an entity's, standing for `stateNs` (receive clock); the entity's
// own fields (id, type, attachment) and the added latency are the caller's to fill.
EntityPose entityPoseOf(const LivePose& lp, std::int64_t stateNs) {
    EntityPose p;
    p.stateNs = stateNs;
    p.position = lp.position;
    p.nedFromBodyHpr = lp.nedFromBodyHpr;
    p.ecefM = lp.ecefM;
    p.ecefVelocityMps = lp.ecefVelocityMps;
    p.ecefFromBody = lp.ecefFromBody;
    p.mode = lp.mode;
    return p;
}

bool hasMotion(const RateControl& r) {
    return r.xRateMps != 0 || r.yRateMps != 0 || r.zRateMps != 0 || r.rollRateDegPerS != 0 || r.pitchRateDegPerS != 0 ||
           r.yawRateDegPerS != 0;
}

void addStats(LivePoseStats& sum, const LivePoseStats& s) {
    sum.samples += s.samples;
    sum.interpolated += s.interpolated;
    sum.extrapolated += s.extrapolated;
    sum.held += s.held;
    sum.early += s.early;
    sum.empty += s.empty;
    sum.latencySumS += s.latencySumS;
    sum.latencyMaxS = std::max(sum.latencyMaxS, s.latencyMaxS);
}

// Copies the fields of `from` that it enables into `into` (View Control and Definition
// apply only their enabled fields, ICD 4.1.16 and 4.1.21).
void merge(ViewControl& into, const ViewControl& from) {
    into.viewId = from.viewId;
    into.groupId = from.groupId;
    into.entityId = from.entityId;
    if (from.xEnabled) into.xM = from.xM, into.xEnabled = true;
    if (from.yEnabled) into.yM = from.yM, into.yEnabled = true;
    if (from.zEnabled) into.zM = from.zM, into.zEnabled = true;
    if (from.rollEnabled) into.rollDeg = from.rollDeg, into.rollEnabled = true;
    if (from.pitchEnabled) into.pitchDeg = from.pitchDeg, into.pitchEnabled = true;
    if (from.yawEnabled) into.yawDeg = from.yawDeg, into.yawEnabled = true;
}
void merge(ViewDefinition& into, const ViewDefinition& from) {
    const ViewDefinition old = into;
    into = from;
    // Fields the new packet does not enable keep their last enabled value.
    if (!from.nearEnabled && old.nearEnabled) into.nearM = old.nearM, into.nearEnabled = true;
    if (!from.farEnabled && old.farEnabled) into.farM = old.farM, into.farEnabled = true;
    if (!from.leftEnabled && old.leftEnabled) into.leftDeg = old.leftDeg, into.leftEnabled = true;
    if (!from.rightEnabled && old.rightEnabled) into.rightDeg = old.rightDeg, into.rightEnabled = true;
    if (!from.topEnabled && old.topEnabled) into.topDeg = old.topDeg, into.topEnabled = true;
    if (!from.bottomEnabled && old.bottomEnabled) into.bottomDeg = old.bottomDeg, into.bottomEnabled = true;
}

}  // namespace

Session::Session(SessionOptions options) : options_(options) {
    SKYLIT_CHECK(options_.assumedHostRateHz > 0 && std::isfinite(options_.assumedHostRateHz));
    SKYLIT_CHECK_GE(options_.poseCapacity, 2);
}

LivePoseOptions Session::poseOptions() const {
    LivePoseOptions o;
    o.capacity = options_.poseCapacity;
    o.renderDelayNs = options_.renderDelayNs;
    o.maxExtrapolationNs = options_.maxExtrapolationNs;
    return o;
}

void Session::ingest(std::span<const std::uint8_t> datagram, std::int64_t receiveNs) {
    apply(decode(datagram), receiveNs);
}

void Session::restart() {
    for (const auto& [id, e] : entities_) addStats(removedStats_, e.poses.stats());
    entities_.clear();
    views_.clear();
    celestial_.reset();
    atmosphere_.reset();
    recent_.clear();
    haveHostTime_ = false;
    ++stats_.restarts;
}

std::int64_t Session::offsetNs() const {
    if (recent_.empty()) return 0;
    return std::min_element(recent_.begin(), recent_.end(),
                            [](const RecentFrame& a, const RecentFrame& b) { return a.offsetNs < b.offsetNs; })
        ->offsetNs;
}

std::optional<std::int64_t> Session::receiveNsOfHostNs(std::int64_t hostNs) const {
    if (recent_.empty()) return std::nullopt;
    return hostNs + offsetNs();
}

std::optional<std::int64_t> Session::newestFrameRenderNs() const {
    if (recent_.empty()) return std::nullopt;
    return recent_.back().hostNs + offsetNs() + options_.renderDelayNs;
}

std::optional<std::uint32_t> Session::hostFrameShownAt(std::int64_t renderNs) const {
    if (recent_.empty()) return std::nullopt;
    const std::int64_t hostNs = renderNs - offsetNs() - options_.renderDelayNs;
    for (auto it = recent_.rbegin(); it != recent_.rend(); ++it)
        if (it->hostNs <= hostNs) return it->hostFrame;
    return std::nullopt;
}

void Session::apply(const Decoded& d, std::int64_t receiveNs) {
    counters_.add(d);
    if (!d.igControl) return;
    const IgControl& ig = *d.igControl;

    // The host time of this frame, unwrapped from the 32-bit timestamp or frame number.
    const bool useTimestamp = ig.timestampValid;
    const std::uint32_t raw = useTimestamp ? ig.timestampTicks : ig.hostFrame;
    const auto toNs = [&](std::int64_t units) {
        return useTimestamp ? units * kTimestampTickNs
                            : static_cast<std::int64_t>(
                                  std::llround(static_cast<double>(units) * 1e9 / options_.assumedHostRateHz));
    };
    if (haveHostTime_ && useTimestamp != hostTimeIsTimestamp_) restart();
    std::int64_t units = raw;
    if (haveHostTime_) units = hostUnits_ + static_cast<std::int32_t>(raw - lastRaw_);
    std::int64_t hostNs = toNs(units);
    if (haveHostTime_ && hostNs <= lastHostNs_) {
        const auto restartNs = static_cast<std::int64_t>(limits::kCigiHostRestartStepBackS * 1e9);
        if (lastHostNs_ - hostNs < restartNs) {
            counters_.addDrop(Drop::Late);
            ++counters_.datagramsDropped;
            return;
        }
        restart();
        units = raw;
        hostNs = toNs(units);
    }
    haveHostTime_ = true;
    hostTimeIsTimestamp_ = useTimestamp;
    lastRaw_ = raw;
    hostUnits_ = units;
    lastHostNs_ = hostNs;
    if (recent_.size() >= kOffsetWindow) recent_.pop_front();
    recent_.push_back({hostNs, receiveNs - hostNs, ig.hostFrame});
    lastIg_ = ig;
    ++stats_.hostFrames;

    if (ig.igMode == IgMode::Standby) {
        // Reset: every entity but the ownship goes (ICD 4.1.1); nothing else in the frame applies.
        ++stats_.resets;
        std::vector<std::uint16_t> gone;
        for (const auto& [id, e] : entities_)
            if (id != 0) gone.push_back(id);
        for (std::uint16_t id : gone) {
            auto it = entities_.find(id);
            if (it == entities_.end()) continue;
            addStats(removedStats_, it->second.poses.stats());
            entities_.erase(it);
            ++stats_.entitiesRemoved;
        }
        return;
    }

    // Entity Controls update the table in wire order; their knots are pushed after the whole
    // frame, so that a Rate Control later in the frame gives the knot its velocity.
    std::vector<std::uint16_t> touched;
    for (const Packet& p : d.packets) {
        if (const auto* e = std::get_if<EntityControl>(&p)) {
            applyEntityControl(*e, touched);
        } else if (const auto* r = std::get_if<RateControl>(&p)) {
            applyRateControl(*r);
        } else if (const auto* c = std::get_if<CelestialSphereControl>(&p)) {
            celestial_ = *c;
        } else if (const auto* a = std::get_if<AtmosphereControl>(&p)) {
            atmosphere_ = *a;
        } else if (const auto* vc = std::get_if<ViewControl>(&p)) {
            applyViewControl(*vc);
        } else if (const auto* vd = std::get_if<ViewDefinition>(&p)) {
            applyViewDefinition(*vd);
        }
    }
    std::sort(touched.begin(), touched.end());
    touched.erase(std::unique(touched.begin(), touched.end()), touched.end());
    for (std::uint16_t id : touched) {
        auto it = entities_.find(id);
        if (it == entities_.end() || !it->second.visible || it->second.control.attached) continue;
        pushKnot(it->second, hostNs, receiveNs);
    }

    if (!onHostFrame) return;
    const std::int64_t frameNs = std::max(hostNs + offsetNs(), lastFrameNs_ + 1);
    lastFrameNs_ = frameNs;
    // The pose at this frame's host time: the knot itself when the entity was updated in
    // this frame, else the ring's extrapolated or held pose.
    const auto top = [&](Entity& e) -> std::optional<EntityPose> {
        const std::optional<LivePose> lp = e.poses.peek(hostNs + options_.renderDelayNs);
        if (!lp) return std::nullopt;
        return entityPoseOf(*lp, lp->stateNs + (frameNs - hostNs));
    };
    ++pass_;
    std::vector<EntityPose> poses;
    for (auto& [id, e] : entities_) {
        if (!e.visible) continue;
        if (auto p = resolve(id, top)) poses.push_back(*p);
    }
    onHostFrame(ig, frameNs, poses);
}

void Session::applyEntityControl(const EntityControl& e, std::vector<std::uint16_t>& touched) {
    auto it = entities_.find(e.entityId);
    if (it == entities_.end()) {
        if (e.state != EntityState::Active) return;
        if (entities_.size() >= options_.maxEntities) {
            counters_.addDrop(Drop::TableFull);
            return;
        }
        it = entities_.try_emplace(e.entityId, poseOptions()).first;
        it->second.control = e;
        ++stats_.entitiesCreated;
    }
    Entity& en = it->second;
    if (e.state == EntityState::Destroyed) {
        removeWithChildren(e.entityId);
        return;
    }
    if (e.state == EntityState::Inactive) {
        en.visible = false;  // kept, with its pose, until Destroyed or made Active again
        return;
    }
    // Attaching or detaching changes what the pose fields mean: the old knots do not apply.
    if (e.attached != en.control.attached) en.poses.restart();
    en.control = e;
    en.visible = true;
    touched.push_back(e.entityId);
}

void Session::removeWithChildren(std::uint16_t root) {
    // Children by parent, once, so a long chain costs O(n log n), not O(n^2).
    std::multimap<std::uint16_t, std::uint16_t> children;
    for (const auto& [id, e] : entities_)
        if (e.control.attached) children.emplace(e.control.parentId, id);
    std::vector<std::uint16_t> todo{root};
    while (!todo.empty()) {
        const std::uint16_t id = todo.back();
        todo.pop_back();
        auto it = entities_.find(id);
        if (it == entities_.end()) continue;  // already removed (a cycle)
        addStats(removedStats_, it->second.poses.stats());
        entities_.erase(it);
        ++stats_.entitiesRemoved;
        const auto [b, end] = children.equal_range(id);
        for (auto c = b; c != end; ++c) todo.push_back(c->second);
    }
}

void Session::applyRateControl(const RateControl& r) {
    if (r.applyToArticulatedPart) {
        ++stats_.articulatedRates;
        return;
    }
    auto it = entities_.find(r.entityId);
    if (it == entities_.end()) return;  // the ICD ignores rates of an entity that does not exist
    Entity& e = it->second;
    if (hasMotion(r)) {
        e.rate = r;
        e.poses.setMaxExtrapolationNs(static_cast<std::int64_t>(limits::kCigiRateExtrapolationS * 1e9));
    } else {
        e.rate.reset();
        e.poses.setMaxExtrapolationNs(options_.maxExtrapolationNs);
    }
}

View* Session::viewFor(std::uint16_t id) {
    auto it = views_.find(id);
    if (it != views_.end()) return &it->second;
    if (views_.size() >= options_.maxViews) {
        counters_.addDrop(Drop::TableFull);
        return nullptr;
    }
    return &views_.try_emplace(id).first->second;
}

void Session::applyViewControl(const ViewControl& v) {
    if (v.groupId != 0) {
        // A group id addresses every view defined in that group; the view id is ignored.
        for (auto& [id, view] : views_) {
            if (!view.definition || view.definition->groupId != v.groupId) continue;
            if (!view.control) view.control = ViewControl{};
            merge(*view.control, v);
            view.control->viewId = id;
        }
        return;
    }
    View* view = viewFor(v.viewId);
    if (!view) return;
    if (!view->control) view->control = ViewControl{};
    merge(*view->control, v);
}

void Session::applyViewDefinition(const ViewDefinition& v) {
    View* view = viewFor(v.viewId);
    if (!view) return;
    if (!view->definition) view->definition = ViewDefinition{};
    merge(*view->definition, v);
}

void Session::pushKnot(Entity& e, std::int64_t hostNs, std::int64_t receiveNs) {
    const EntityControl& c = e.control;
    const Geodetic at{c.latOrX, c.lonOrY, c.altOrZ};
    LivePacket k;
    k.receiveNs = receiveNs;
    k.senderNs = hostNs;
    glm::dmat3 ecefFromNedAt;
    k.ecefM = ecefFromGeodetic(at, ecefFromNedAt);
    const HeadingPitchRoll hpr{c.yawDeg, c.pitchDeg, c.rollDeg};
    k.ecefFromBody = ecefFromBodyQuat(at, hpr);
    const bool useRate = e.rate.has_value();
    if (useRate) {
        const glm::dvec3 v(e.rate->xRateMps, e.rate->yRateMps, e.rate->zRateMps);
        k.ecefVelocityMps = e.rate->coordinateLocal ? glm::mat3_cast(k.ecefFromBody) * v : ecefFromNedAt * v;
    }
    // Frames reach here in host-time order (apply() drops the others), so this is never Late.
    const auto late = e.poses.pushStamped(k, !useRate);
    if (late) counters_.addDrop(Drop::Late);
}

template <class Top>
std::optional<EntityPose> Session::resolve(std::uint16_t id, Top& top) {
    // The chain from the entity up to its top-level ancestor.
    std::array<Entity*, limits::kMaxCigiAttachDepth + 1> chain{};
    int depth = 0;
    std::uint16_t cur = id;
    for (;;) {
        auto it = entities_.find(cur);
        if (it == entities_.end()) {
            ++stats_.attachBroken;  // only a parent can be missing: `id` itself exists
            return std::nullopt;
        }
        if (!it->second.visible) return std::nullopt;  // a hidden parent hides its children
        chain[static_cast<std::size_t>(depth)] = &it->second;
        if (!it->second.control.attached) break;
        if (depth == limits::kMaxCigiAttachDepth) {
            ++stats_.attachBroken;  // too deep, or a cycle
            return std::nullopt;
        }
        ++depth;
        cur = it->second.control.parentId;
    }
    // A top-level entity's pose is worked out once per pass, however many children share it.
    Entity& rootEntity = *chain[static_cast<std::size_t>(depth)];
    if (rootEntity.memoPass != pass_) {
        rootEntity.memoPass = pass_;
        rootEntity.memo = top(rootEntity);
    }
    if (!rootEntity.memo) return std::nullopt;
    EntityPose pose = *rootEntity.memo;
    for (int k = depth - 1; k >= 0; --k) {
        const EntityControl& c = chain[static_cast<std::size_t>(k)]->control;
        // Offsets in the parent's body frame (x forward, y right, z down); the attitude is
        // relative to the parent's body axes, in the same z-y-x order as in NED.
        pose.ecefM += glm::mat3_cast(pose.ecefFromBody) * glm::dvec3(c.latOrX, c.lonOrY, c.altOrZ);
        pose.ecefFromBody = pose.ecefFromBody * nedFromBodyQuat(HeadingPitchRoll{c.yawDeg, c.pitchDeg, c.rollDeg});
    }
    const EntityControl& self = chain[0]->control;
    if (depth > 0) {
        pose.position = geodeticFromEcef(pose.ecefM);
        pose.nedFromBodyHpr = headingPitchRollFromEcefFromBody(pose.position, pose.ecefFromBody);
    }
    pose.entityId = id;
    pose.entityType = self.entityType;
    pose.parentId = self.parentId;
    pose.attached = self.attached;
    pose.alpha = self.alpha;
    return pose;
}

void Session::sample(std::int64_t renderNs, std::vector<EntityPose>& out) {
    out.clear();
    if (recent_.empty()) return;
    const std::int64_t offset = offsetNs();
    const std::int64_t hostRenderNs = renderNs - offset;
    const auto top = [&](Entity& e) -> std::optional<EntityPose> {
        const std::optional<LivePose> lp = e.poses.sample(hostRenderNs);
        if (!lp) return std::nullopt;
        EntityPose p = entityPoseOf(*lp, lp->stateNs + offset);
        p.addedLatencyS = lp->addedLatencyS;
        const bool beyond = lp->mode == LivePoseMode::Extrapolated || lp->mode == LivePoseMode::Held;
        if (beyond && e.rate && !e.poses.packets().empty()) {
            // The host's angular rates turn the attitude on past the newest knot.
            const double dtS = static_cast<double>(lp->stateNs - e.poses.packets().back().senderNs) * 1e-9;
            const RateControl& r = *e.rate;
            if (r.coordinateLocal) {
                const glm::dvec3 w = glm::dvec3(r.rollRateDegPerS, r.pitchRateDegPerS, r.yawRateDegPerS) * kRadPerDeg;
                const double angle = glm::length(w) * dtS;
                if (angle > 0) p.ecefFromBody = p.ecefFromBody * glm::angleAxis(angle, glm::normalize(w));
            } else {
                HeadingPitchRoll hpr = p.nedFromBodyHpr;
                hpr.headingDeg += r.yawRateDegPerS * dtS;
                hpr.pitchDeg = std::clamp(hpr.pitchDeg + r.pitchRateDegPerS * dtS, -90.0, 90.0);
                hpr.rollDeg += r.rollRateDegPerS * dtS;
                p.ecefFromBody = ecefFromBodyQuat(p.position, hpr);
            }
            p.nedFromBodyHpr = headingPitchRollFromEcefFromBody(p.position, p.ecefFromBody);
        }
        return p;
    };
    ++pass_;
    for (auto& [id, e] : entities_) {
        if (!e.visible) continue;
        if (auto p = resolve(id, top)) {
            p->addedLatencyS = static_cast<double>(renderNs - p->stateNs) * 1e-9;
            out.push_back(*p);
        }
    }
}

LivePoseStats Session::poseStats() const {
    LivePoseStats sum = removedStats_;
    for (const auto& [id, e] : entities_) addStats(sum, e.poses.stats());
    return sum;
}

}  // namespace skylit::sim::cigi
