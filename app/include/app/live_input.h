// Live input in the app: FlightGear native-FDM streams (sim/net_fdm_listener.h) driving
// scene objects in `skylit run --listen` and `skylit view --listen`, and `skylit listen`,
// which records one stream as a trajectory CSV with the columns of `skylit trajectory
// sample` (app/trajectory_csv.h). docs/live-input.md describes the protocol, the mapping
// and the latency model.
//
// Mapping: the k-th native-fdm --listen spec drives the scene's k-th object (the order of
// the scene file's objects, World::names()); more specs than objects is an error at
// start-up. A cigi:udp: spec (docs/cigi.md) drives many: its entities take the objects after
// those of the native-fdm specs, in the order the entities first appear (a second cigi spec's
// entities after the first's, from one shared pool). An entity is drawn with the model its
// entity type maps to (the scene's [[models.map]] cigi_type rules, World::setModelRule; a
// type no rule holds keeps the object's own model), switched again when Entity Control
// changes its type. An Inactive entity (or one whose attach chain is broken) hides its
// object and keeps it; a Destroyed one (or one a reset or host restart removed) hides it and
// gives it back to the pool, the lowest free object going to the next new entity. An entity
// that finds no free object is not drawn and is counted (entities and draws) in its
// report. Each frame also ends an IG frame: the cigi listener sends its Start of Frame then.
// A live
// object is drawn at the pose the stream gives at the frame's wall-clock time (minus the
// render delay); before its first packet it keeps its scripted pose. The live pose is a
// held pose of the World (World::setPose), so a camera that follows a live object follows
// it on the fixed step, as it follows any other motion. A CIGI host's views are channels: each
// places the drawn channel of its id (its eye and frustum, World::setChannelViews), the
// lowest (or the spec's view=N) places the camera, and views with no drawn channel are
// counted (docs/cigi.md, "Views are channels"). With the spec's `sync`, a run draws one frame
// per host frame (waitForHostFrame) at the newest host frame's state.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "app/run.h"
#include "scene/camera.h"
#include "sim/cigi_listener.h"
#include "sim/net_fdm_listener.h"
#include "sim/trajectory_interp.h"

namespace skylit::app {

// A received packet as a trajectory state (the attitude normalised as the interpolator's:
// heading [0, 360), roll (-180, 180]); altRef Msl, FlightGear's "above sea level".
sim::TrajectoryState trajectoryStateFromLivePacket(const sim::LivePacket& p);
// A live pose as a scene object's pose in the frame of `frame`.
scene::BodyPose bodyPoseFromLivePose(const scene::SceneFrame& frame, const sim::LivePose& pose);
// The same for a CIGI entity's pose.
scene::BodyPose bodyPoseFromEntityPose(const scene::SceneFrame& frame, const sim::cigi::EntityPose& pose);
// The UTC instant of a CLOCK_REALTIME stamp (exact to the nanosecond; leap seconds as POSIX).
sim::Instant instantFromUnixNs(std::int64_t unixNs);

// The live inputs of one run: binds every spec at construction (errors at start-up),
// then, per frame, polls each listener without blocking and replaces its object's pose.
class LiveInputs {
public:
    explicit LiveInputs(const std::vector<std::string>& specs, sim::LivePoseOptions options = {});
    // Polls and samples at nowNs (sim::NetFdmListener::nowNs() clock) and sets the poses
    // as the World's held poses (the pose source of embed::FrameLoop).
    void apply(scene::World& world, std::int64_t nowNs);
    std::vector<LiveInputReport> report(const scene::World* world) const;
    std::size_t size() const { return listeners_.size(); }  // native-fdm streams
    sim::NetFdmListener& listener(std::size_t i) { return *listeners_[i]; }
    std::size_t cigiSize() const { return cigi_.size(); }
    sim::cigi::Listener& cigiListener(std::size_t i) { return *cigi_[i].listener; }
    // The scene object a CIGI entity draws (nullopt: not seen yet, or no object left).
    std::optional<std::uint32_t> objectOfEntity(std::size_t cigiIndex, std::uint16_t entityId) const;
    // apply at the wall clock, as embed::FrameLoop's pose source (`skylit view --listen`);
    // the LiveInputs must outlive it.
    std::function<void(scene::World&)> poseSource();
    // Hooks for RunOptions: apply at the wall clock as the pose source, and the report at
    // the end; with a synchronous cigi stream (`sync`) the wait before each frame in place
    // of the wall-clock pacing; the host frame each frame shows; a spec's view=N.
    void attach(RunOptions& o);
    // Synchronous mode (a cigi spec's `sync`): waits until the first synchronous stream has
    // applied a host frame newer than the one the last frame showed, polling it, for at most
    // kSyncWaitMs; then returns, counting a late host (after its first frame) or a frame
    // before any host frame. Without a synchronous stream it returns at once.
    void waitForHostFrame();
    static constexpr int kSyncWaitMs = 100;
    // The host frame number the last apply() showed, of the first cigi stream: in sync mode
    // the newest frame applied, else the newest at or before the instant sampled (render
    // time less the render delay); -1 before any, or without a cigi stream.
    std::int64_t hostFrameShown() const;

private:
    // The object an entity drives, and the entity type whose model it was last given.
    struct Drive {
        std::uint32_t object = 0;
        std::uint16_t type = 0;
        std::size_t rule = 0;  // World::cigiRuleOf(type), valid when typed
        bool typed = false;    // no model given yet (the entity was just mapped)
    };
    struct Cigi {
        std::unique_ptr<sim::cigi::Listener> listener;
        std::map<std::uint16_t, Drive> objectOf;   // entity id -> scene object
        long unmapped = 0;                         // entity draws with no object left
        std::vector<sim::cigi::EntityPose> poses;  // this frame's, kept so that a frame allocates none
        // Entities that found no free object, counted once per id (waiting: by id).
        std::vector<bool> waiting = std::vector<bool>(65536, false);
        long unmappedEntities = 0;
        long released = 0;     // objects given back by entities that were removed
        long typeChanges = 0;  // model switches after an entity's first (Entity Control changed its type)
        // The host's time of day as last changed, and the wall clock then: the sun runs on
        // from it with the wall clock until the host sends another.
        std::optional<sim::cigi::CelestialSphereControl> celestial;
        std::int64_t celestialSinceNs = 0;
        long celestialRefused = 0;                // frames whose host date was not a calendar date in 1950..2100
        long cameraFrames = 0;                    // frames whose camera a View Control placed
        std::optional<std::uint16_t> cameraView;  // view=N: the view that places the camera
        // Views as channels (docs/cigi.md): frames in which a host view placed a drawn
        // channel; the ids of host views with no drawn channel, and the frames that had one;
        // frames whose host frustum was refused (not a frustum skylit can draw).
        long channelFrames = 0;
        std::set<std::uint16_t> viewsWithoutChannel;
        long viewFramesWithoutChannel = 0;
        long frustaRefused = 0;
        // Synchronous mode: the host frames applied when the last frame was drawn; frames
        // drawn after a wait of kSyncWaitMs with no new host frame (late), or before any.
        bool sync = false;
        long hostFramesAtLastDraw = 0;
        long hostLate = 0, framesBeforeHost = 0;
        std::int64_t shownHostFrame = -1;
    };
    // Gives each drawn entity its object (mapping new ones, giving back the objects of
    // removed ones), its pose and the model of its type; hides the objects of entities
    // kept but not drawn. No allocation in a frame that maps no new entity.
    void applyCigiEntities(Cigi& c, scene::World& world, const std::vector<sim::cigi::EntityPose>& poses,
                           std::uint32_t objects);
    // Applies one CIGI stream's time of day, visibility and view (of the poses just sampled).
    void applyCigiEnvironment(Cigi& c, scene::World& world, std::int64_t nowNs);
    void applyCigiView(Cigi& c, scene::World& world, const std::vector<sim::cigi::EntityPose>& poses);
    std::vector<std::unique_ptr<sim::NetFdmListener>> listeners_;
    std::vector<Cigi> cigi_;
    // Takes an object for a new entity: the lowest one given back, else the next never
    // taken; nullopt when none is left.
    std::optional<std::uint32_t> takeCigiObject(std::uint32_t objects);
    std::uint32_t nextCigiObject_ = 0;            // the next object a new CIGI entity takes (after the native-fdm ones)
    std::vector<std::uint32_t> freeCigiObjects_;  // given back by removed entities, highest first
    std::vector<std::string> objectNames_;
    std::vector<std::string> ruleKinds_;  // per [[models.map]] rule: its kind, for the report
};

// The counters and added latency of each stream, one line each on stderr (`run`, `profile`
// and `view` print them at the end; summary.json has them too).
void printLiveInputs(const std::vector<LiveInputReport>& reports);

struct ListenOptions {
    std::string spec;                                 // native-fdm:udp:... or cigi:udp:... (runListenCigi)
    std::filesystem::path out;                        // the CSV to write (written to OUT.tmp, renamed at the end)
    std::optional<double> durationS;                  // stop after this many seconds; none: until stop() or SIGINT
    std::function<bool()> stop;                       // polled about every 50 ms; true ends the recording
    std::function<void(std::uint16_t port)> onBound;  // the bound port (tests bind port 0)
    double igRateHz = 60.0;                           // CIGI: Start of Frame datagrams per second
};

struct ListenResult {
    sim::NetFdmCounters counters;
    long rows = 0;
    std::uint16_t port = 0;
    std::string sender;  // the address:port the stream locked to; empty when nothing valid came
};

// `skylit listen`: records accepted packets, one CSV row each, stamped with the receive
// time (UTC). Throws InputError for a bad spec, a port in use, a duration that is not a
// positive finite number, or an output that cannot be written.
ListenResult runListen(const ListenOptions& options);

struct CigiListenResult {
    long rows = 0;
    long hostFrames = 0;
    std::uint16_t port = 0;
    std::vector<std::uint16_t> entities;  // the entity ids recorded, ascending
    std::string summary;                  // sim::cigi::describe of the listener: every counter
};

// `skylit listen cigi:udp:...`: skylit as a CIGI 3.3 IG (sim/cigi_listener.h) that records
// every drawn entity at every host frame, one CSV row each (kTrajectoryCsvCigiHeader:
// the trajectory columns, then entity_id, host_frame, entity_type), stamped with the host
// frame's time on the receive clock (UTC), and sends Start of Frame at igRateHz. Throws
// InputError for a bad spec, a port in use, a duration or rate out of range, or an output
// that cannot be written.
CigiListenResult runListenCigi(const ListenOptions& options);

}  // namespace skylit::app
