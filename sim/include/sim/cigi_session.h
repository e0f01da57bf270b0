// The state of a CIGI image generator, built from decoded host datagrams (sim/cigi.h): the
// entity table, each entity's pose timeline, the time of day, the atmosphere and the views.
// Pure data: no sockets and no clock of its own (the caller passes the receive and render
// times, on one clock), so the tests drive it with any host; sim/cigi_listener.h feeds it.
//
// Time base. Each datagram is one host frame; its time on the host's clock (hostNs) is the
// IG Control timestamp (10 us ticks, unwrapped across its 11.9 h wrap) when the host marks
// it valid, else the host frame number at the assumed host rate (SessionOptions). Every
// entity's poses are knots at those host times, in a LivePoseBuffer (sim/live_pose.h,
// pushStamped) that interpolates them by Hermite in ECEF and slerp of the attitude, and
// extrapolates past the newest for a bounded horizon, then holds. Render instants, on the
// receive clock, are mapped to the host clock by the smallest (receive - host) offset of the
// last kOffsetWindow frames: the frame that came fastest fixes the offset, so network
// jitter does not enter the poses, and a drifting host clock is followed over the window.
// A frame whose host time is not after the newest one is Late (dropped whole, counted); a
// step back of kCigiHostRestartStepBackS or more, or a switch between timestamp and frame
// number, is a host restart: the session starts afresh (restarts counted).
//
// Entities (ICD 4.1.2). An Entity Control with state Active creates its entity (entity 0
// is the ownship); Inactive hides it but keeps it (and its pose), Destroyed removes it and
// every entity attached to it, at any depth. A new entity beyond maxEntities is refused and
// counted (Drop::TableFull); a Destroyed or Inactive control for an unknown id does nothing.
// An attached entity's position is its x/y/z offset (metres) in the parent's body frame and
// its attitude is relative to the parent's; it is drawn at the parent's interpolated pose
// composed with its latest offsets. A chain deeper than kMaxCigiAttachDepth, a cycle or a
// missing parent leaves the entity undrawn (counted in SessionStats::attachBroken).
// Velocities: the central difference of neighbouring knots (sim/live_pose.h), or, while the
// host gives Rate Control for the entity (not for an articulated part), the host's rates:
// linear rates in the body frame (local) or the NED frame (world), which also extend the
// extrapolation horizon to kCigiRateExtrapolationS; during extrapolation angular rates turn
// the attitude (body rates as a body angular velocity, world rates as Euler-angle rates).
// IG mode Standby (reset) removes every entity but the ownship and ignores the datagram's
// other packets.
//
// Memory: at most maxEntities pose rings of poseCapacity knots, maxViews views, and a fixed
// offset window, whatever the host sends. Not thread-safe: one owner.
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <optional>
#include <span>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "sim/cigi.h"
#include "sim/geodesy.h"
#include "sim/input_limits.h"
#include "sim/live_pose.h"

namespace skylit::sim::cigi {

struct SessionOptions {
    std::size_t maxEntities = limits::kMaxCigiEntities;
    std::size_t maxViews = limits::kMaxCigiViews;
    double assumedHostRateHz = 60.0;  // host frames per second when the timestamp is not valid
    std::size_t poseCapacity = 16;    // knots per entity: 0.27 s at 60 Hz, 5 x the render delay
    std::int64_t renderDelayNs = kLiveRenderDelayNs;
    std::int64_t maxExtrapolationNs = kLiveMaxExtrapolationNs;  // without rates
};

// One entity's pose, at a host frame (the knot itself) or at a render instant.
struct EntityPose {
    std::uint16_t entityId = 0;
    std::uint16_t entityType = 0;
    std::uint16_t parentId = 0;
    bool attached = false;
    std::uint8_t alpha = 255;
    std::int64_t stateNs = 0;  // the instant the pose stands for, receive clock
    Geodetic position;         // heightM: the host's altitude (above MSL; skylit takes it as ellipsoidal)
    HeadingPitchRoll nedFromBodyHpr;
    glm::dvec3 ecefM{0.0};
    glm::dvec3 ecefVelocityMps{0.0};
    glm::dquat ecefFromBody{1, 0, 0, 0};
    LivePoseMode mode = LivePoseMode::Interpolated;
    double addedLatencyS = 0;  // render time - stateNs
};

// A view as the host last set it: View Definition and View Control fields merged, each
// taken from the last packet that enabled it.
struct View {
    std::optional<ViewDefinition> definition;
    std::optional<ViewControl> control;
};

struct SessionStats {
    long hostFrames = 0;        // datagrams applied
    long restarts = 0;          // host restarts (the session started afresh)
    long resets = 0;            // datagrams in IG mode Standby (entities removed)
    long entitiesCreated = 0;   // Entity Control Active for a new id
    long entitiesRemoved = 0;   // Destroyed (with their attached entities) or by a reset
    long attachBroken = 0;      // draws skipped: parent missing, too deep or a cycle
    long articulatedRates = 0;  // Rate Controls for articulated parts (not drawn: counted only)
};

class Session {
public:
    static constexpr std::size_t kOffsetWindow = 64;  // frames whose (receive - host) offsets are kept

    explicit Session(SessionOptions options = {});

    // Decodes and applies one datagram received at receiveNs.
    void ingest(std::span<const std::uint8_t> datagram, std::int64_t receiveNs);
    // Applies one decoded datagram (counted in counters()).
    void apply(const Decoded& decoded, std::int64_t receiveNs);
    // Counts a datagram dropped before decoding (the listener's ForeignSender, QueueFull).
    void countDrop(Drop d, long n = 1) { counters_.dropped[static_cast<std::size_t>(d)] += n; }
    // Forgets everything (a new host took over); the next datagram is the first. Counted.
    void restart();

    // Every drawn entity at renderNs (receive clock), sorted by id, into `out` (cleared
    // first); counts the modes. Allocates nothing once `out` has held as many entities: the
    // frame loop calls it every frame.
    void sample(std::int64_t renderNs, std::vector<EntityPose>& out);
    std::vector<EntityPose> sample(std::int64_t renderNs) {
        std::vector<EntityPose> out;
        sample(renderNs, out);
        return out;
    }
    // Called after each applied host frame with the frame and the drawn entities' poses at
    // it (the knots themselves; attached entities composed with their parent's knot),
    // stamped on the receive clock (rising). `skylit listen` records these.
    std::function<void(const IgControl&, std::int64_t frameNs, std::span<const EntityPose>)> onHostFrame;

    const Counters& counters() const { return counters_; }
    const SessionStats& stats() const { return stats_; }
    std::size_t entityCount() const { return entities_.size(); }
    bool hasEntity(std::uint16_t id) const { return entities_.count(id) != 0; }
    // The latest host frame applied (nullopt before any).
    const std::optional<IgControl>& lastIgControl() const { return lastIg_; }
    const std::optional<CelestialSphereControl>& celestial() const { return celestial_; }
    const std::optional<AtmosphereControl>& atmosphere() const { return atmosphere_; }
    const std::map<std::uint16_t, View>& views() const { return views_; }
    // The receive-clock instant of host time hostNs (nullopt before any frame).
    std::optional<std::int64_t> receiveNsOfHostNs(std::int64_t hostNs) const;
    // The render instant (receive clock, ns) at which sample() shows the newest host frame's
    // knots themselves: its host time, mapped by the current offset, plus the render delay
    // (nullopt before any frame). A synchronous IG renders there (no interpolation between
    // frames, no render delay added on top of the transport).
    std::optional<std::int64_t> newestFrameRenderNs() const;
    // The host frame number that sample(renderNs) shows: of the last kOffsetWindow frames
    // applied, the newest whose host time is at or before the instant sampled (renderNs
    // mapped to the host clock, less the render delay). Nullopt before any frame, or when
    // the instant is before all of those kept.
    std::optional<std::uint32_t> hostFrameShownAt(std::int64_t renderNs) const;
    // The pose rings' mode counts and latency, summed over entities (for reports).
    LivePoseStats poseStats() const;
    const SessionOptions& options() const { return options_; }

private:
    struct Entity {
        EntityControl control;  // the latest accepted (pose fields as the host sent them)
        bool visible = true;
        std::optional<RateControl> rate;  // body or world rates, when non-zero
        LivePoseBuffer poses;
        // A top-level pose worked out in the pass numbered memoPass (Session::pass_), which
        // its attached children reuse (resolve): a per-entity memo, not a map built per pass.
        std::uint64_t memoPass = 0;
        std::optional<EntityPose> memo;
        explicit Entity(const LivePoseOptions& o) : poses(o) {}
    };

    void removeWithChildren(std::uint16_t id);
    void applyEntityControl(const EntityControl& e, std::vector<std::uint16_t>& touched);
    void applyRateControl(const RateControl& r);
    void applyViewControl(const ViewControl& v);
    void applyViewDefinition(const ViewDefinition& v);
    View* viewFor(std::uint16_t id);  // found or made; nullptr (counted) when the table is full
    void pushKnot(Entity& e, std::int64_t hostNs, std::int64_t receiveNs);
    // The pose of entity `id`: a top-level entity's from `top(entity)` (a
    // std::optional<EntityPose>, called once per pass_ for each top-level entity), an
    // attached one's composed from its parents'; nullopt when not drawable.
    template <class Top>
    std::optional<EntityPose> resolve(std::uint16_t id, Top& top);
    std::int64_t offsetNs() const;
    LivePoseOptions poseOptions() const;

    SessionOptions options_;
    Counters counters_;
    SessionStats stats_;
    std::map<std::uint16_t, Entity> entities_;
    std::uint64_t pass_ = 0;  // numbers the passes over entities_ (Entity::memoPass)
    std::map<std::uint16_t, View> views_;
    std::optional<IgControl> lastIg_;
    std::optional<CelestialSphereControl> celestial_;
    std::optional<AtmosphereControl> atmosphere_;
    // The host clock, unwrapped: ticks of the timestamp or frames, and which of the two.
    bool haveHostTime_ = false;
    bool hostTimeIsTimestamp_ = false;
    std::uint32_t lastRaw_ = 0;
    std::int64_t hostUnits_ = 0;  // unwrapped raw value (10 us ticks or frames)
    std::int64_t lastHostNs_ = 0;
    std::int64_t lastFrameNs_ = 0;
    // The last kOffsetWindow frames applied, oldest first: host time, receive - host (the
    // offset is their least), host frame number.
    struct RecentFrame {
        std::int64_t hostNs = 0, offsetNs = 0;
        std::uint32_t hostFrame = 0;
    };
    std::deque<RecentFrame> recent_;
    LivePoseStats removedStats_;  // the counts of entities gone, kept for poseStats()
};

}  // namespace skylit::sim::cigi
