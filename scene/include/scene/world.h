// The world: a scene file's content brought to life. A World is built once from a
// SceneConfig: it loads each model file once (objects that name the same file share one
// mesh), reads each trajectory file once, and sets up each object's motion. Then, per
// frame, snapshot(t) produces an immutable Snapshot: every object's pose in double
// precision (ECEF position, attitude as enuFromBody in the scene ENU frame), the camera
// pose, the sun's direction (sim::SunTracker at the scene origin), the lights, the ground
// and the sky. render converts a Snapshot to its float, camera-relative FrameDesc once per
// frame (render/snapshot.h); nothing in here is float except the meshes and materials.
//
// Attitudes: each object's heading, pitch and roll are taken in the NED frame at the
// object's OWN position, then turned into the scene frame: enuFromBody =
// enuFromEcef(origin) * ecefFromNed(object) * nedFromBody. Using the origin's NED frame
// instead would tilt an aircraft 300 km away by about 2.7 degrees.
//
// Scripted paths are evaluated in closed form at each instant (no integration), so a
// snapshot depends only on t, except for the chase camera's lag (camera.h), which World
// advances on its fixed step (runStepsBefore) and so depends on where the steps restarted
// after a jump. Accuracy of positions: exact to double rounding
// for static and scripted motion (about 1e-9 m at ECEF magnitude); for trajectories, as
// sim::TrajectoryInterpolator. Not thread-safe (the sun tracker and the camera rig keep
// state): one World per thread; Snapshots may be read from any thread.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "scene/camera.h"
#include "scene/material.h"
#include "scene/mesh.h"
#include "scene/scene_file.h"
#include "sim/sun.h"
#include "sim/time.h"

namespace skylit::scene {

// The meshes a World loaded, shared with every Snapshot it made so that a Snapshot stays
// valid (its mesh pointers included) after the World is gone.
struct MeshLibrary {
    std::vector<std::unique_ptr<TriangleMesh>> meshes;
};

struct ObjectState {
    std::uint32_t id = 0;  // index in World::names(); stable over the run
    const TriangleMesh* mesh = nullptr;
    Material material;
    double scale = 1.0;  // model units to metres
    BodyPose pose;
    bool visible = true;  // false: a trajectory has no state at this instant (gap, before, after)
    // false: left unposed (pose at its default, visible false) by a snapshot given a
    // ViewBound, which showed that the object lies outside the camera's view.
    bool posed = true;
};

// What a snapshot may leave unposed: the frame is drawn through a camera whose view is
// the symmetric frustum of the snapshot's camera (its verticalFovRad and nearM) with
// width / height `aspect`. Where an object's position bound (World::positionBound),
// widened by twice its mesh's radius about the origin, lies wholly outside one of that
// frustum's planes, no renderer's bounding sphere of the object (its centre within the
// mesh's hull, so its radius at most twice that radius) can meet the view, so its pose is
// not computed. The objects that are posed are posed exactly as without the bound.
struct ViewBound {
    double aspect = 1.0;  // width / height of the drawn frame, > 0
};

struct LightState {
    glm::dvec3 towardLightEnu{0.0, 0.0, 1.0};  // unit, scene ENU
    glm::dvec3 colour{1.0};
    double intensity = 1.0;
};

// What the renderer needs to draw the sky, the ground sphere and the haze around the eye
// (render/environment.h), worked out in double where the scene's geodesy is.
struct EnvironmentState {
    bool enabled = false;             // SkyConfig::Model::Preetham
    glm::dvec3 upEnu{0.0, 0.0, 1.0};  // the ellipsoid normal at the eye, in scene ENU axes
    double eyeHeightM = 0.0;          // above the ground (ellipsoid height less ground.height_m)
    // The sphere that stands in for the ground near the eye: the ellipsoid's Gaussian mean
    // radius at the eye's latitude, sqrt(M N), plus ground.height_m. It departs from the
    // ellipsoid by under 10 m within 100 km of the eye.
    double groundRadiusM = 6371000.0;
    // The eye's scene-ENU east and north, reduced modulo `texturePeriodM` (non-negative).
    glm::dvec2 eyeTextureM{0.0};
    double visibilityM = 0.0;
    double turbidity = 3.0;
};

// A display channel placed from outside for the frame (a CIGI host's View Control and View
// Definition: docs/cigi.md), in place of what the scene's [[channels]] entry of the same id
// says. `camera`: the channel's own eye, axes and near plane (replacing the frame's camera
// turned by the entry's heading, pitch and roll offsets); none: the entry's offsets from the
// frame's camera, as without a view. `frustumGiven`: the four half-angles (degrees, each
// from the line of sight outward, as ChannelConfig's, in (-89, 89) with left + right > 0 and
// bottom + top > 0) in place of the entry's frustum. `environment` is the snapshot's, filled
// for the channel's own eye (the ground sphere and haze are worked out around an eye).
struct ChannelView {
    int id = 0;
    std::optional<CameraPose> camera;
    bool frustumGiven = false;
    double leftDeg = 0.0, rightDeg = 0.0, bottomDeg = 0.0, topDeg = 0.0;
    EnvironmentState environment;  // Snapshot only: around camera's eye, when it has one
};

struct Snapshot {
    sim::Instant t;
    double sceneSeconds = 0.0;  // simulated seconds since the scene's start
    SceneFrame frame;
    std::shared_ptr<const MeshLibrary> meshes;
    std::vector<ObjectState> objects;
    std::size_t objectsUnposed = 0;  // of them, left unposed by a ViewBound
    CameraPose camera;
    sim::SunDirection sun;           // at the scene origin
    std::vector<LightState> lights;  // the sun first when it gives light, then the extra ones
    double ambient = 1.0;            // scales each material's ambient
    glm::dvec3 skyColour{0.0};
    bool groundVisible = false;
    ObjectState ground;  // the tangent plane: its mesh is in ENU axes (x east, y north, z up)
    EnvironmentState environment;
    // The channels placed from outside this frame (World::setChannelViews), by ascending id.
    std::vector<ChannelView> channelViews;
};

// The ground texture's period in metres (render/environment.h holds the same figure; a
// static_assert in render/src/snapshot.cpp keeps the two equal).
inline constexpr double kGroundTexturePeriodM = 8192.0;

// The environment around an eye at eyeEcefM (World::snapshot's, exposed for tests): the
// ground texture's period is texturePeriodM.
EnvironmentState environmentAt(const SceneConfig& config, const SceneFrame& frame, const glm::dvec3& eyeEcefM,
                               double texturePeriodM);

// The sky's colour and the ambient level at a geometric sun elevation (degrees), by the
// rules of SkyConfig (scene_file.h): piecewise linear in elevation, continuous.
glm::dvec3 skyColourAt(const SkyConfig& sky, double sunElevationDeg);
double ambientAt(const SkyConfig& sky, double sunElevationDeg);
// The fraction of the sun's intensity that lights the scene: 0 below the horizon (night is
// ambient only), rising linearly to 1 at 2 degrees of geometric elevation so that the
// light does not pop on at sunrise.
double sunLightFraction(double sunElevationDeg);

// Gravity used for coordinated-turn roll, m/s^2 (standard gravity).
inline constexpr double kStandardGravity = 9.80665;

class World {
public:
    // Loads the models and trajectories. Throws InputError (naming the scene file and the
    // object, and the model or recording's own error) when a file cannot be loaded, a
    // recording has no such object, or the camera target names a recorded id that is absent.
    explicit World(const SceneConfig& config);
    ~World();
    World(const World&) = delete;
    World& operator=(const World&) = delete;

    // Runs fn(i) for every i in [0, count), on several threads at once or not, and returns
    // when all are done. Lent by the caller (the app lends the renderer's workers, which
    // would otherwise wait through this stage), so the scene owns no threads.
    using ParallelFor = std::function<void(int count, const std::function<void(int)>& fn)>;

    // The World's one loop. Step k is at startUtc + k / time.step_hz * time.rate; the
    // only state a step advances is the chase camera's lag (camera.h), posing the camera's
    // target alone. Every motion is a closed-form function of t (or a pose held from
    // outside), so nothing else needs stepping or interpolation between steps.
    //
    // runStepsBefore(t) takes, in order, every step not yet taken whose instant is at or
    // before t; a step exactly on t is not taken (nor counted in stepsTaken) but left to the
    // camera update at t that advanceTo and snapshot make. A t before the last step taken,
    // or more than kMaxCatchUpVirtualS * step_hz steps after it, is a jump: the steps
    // restart at the last one at or before t (the chase camera then restarts its lag, as on
    // any jump), so a seek costs at most that many steps. With time.rate 0 the clock stands
    // still and no step is taken; so too where t is more than 2^52 steps from the start
    // (steps far under a nanosecond apart), and a step past the end of the Instant range
    // counts as after t. snapshot and advanceTo call it first; calling it yourself only
    // splits its time from theirs.
    void runStepsBefore(sim::Instant t);
    // The steps up to t and the camera at t, without posing the other objects or the sun:
    // a frame nobody draws (a sub-range's earlier frames) costs the camera target's poses.
    void advanceTo(sim::Instant t);
    // The state at instant t (any instant; scripted paths are periodic, static objects
    // fixed, trajectories hidden outside their span), after the steps up to t. With
    // `parallel`, the objects are posed in chunks through it; the snapshot is the same bit
    // for bit (each object's pose depends on t alone, and the motions are read-only).
    //
    // With `view`, an object that certainly lies outside the snapshot's camera view (see
    // ViewBound) is left unposed: visible and posed false, its pose the default. The camera
    // target and objects with a held pose are always posed. A caller that reads the poses
    // of objects it does not draw passes no bound.
    Snapshot snapshot(sim::Instant t, const ParallelFor& parallel = {}, const ViewBound* view = nullptr);

    // A cheap bound of object `id`'s position at t, where its motion has one (scripted
    // paths and static objects; not trajectories, held poses or paths laid out over more
    // than 1000 km): a point (ECEF, m) within `errorM` metres of the position snapshot(t)
    // gives it. Exposed for tests; snapshot uses it with a ViewBound.
    struct PositionBound {
        glm::dvec3 ecefM{0.0};
        double errorM = 0.0;
    };
    std::optional<PositionBound> positionBound(std::uint32_t id, sim::Instant t) const;

    // Hands back a snapshot the caller is done with, so that the next snapshot reuses its
    // object list's memory (a frame loop of 10^5 objects then allocates no 14 MB per frame).
    // Changes nothing a snapshot holds.
    void recycle(Snapshot&& snapshot);

    static constexpr double kMaxCatchUpVirtualS = 10.0;

    // Poses given from outside (the library's setPose, a live stream) are a motion kind of
    // their own: from setPose on, the object is held at that pose whatever t, replacing its
    // scripted or recorded motion, and the camera's steps follow it like any other motion.
    // `id` must be an object of this World (checked: aborts otherwise, a caller's bug).
    void setPose(std::uint32_t id, const BodyPose& pose);
    // Hides an object (or shows it again) without forgetting its motion or held pose. A
    // hidden object is not drawn, but a camera that follows it still does (a cockpit view
    // with the own aircraft hidden).
    void setHidden(std::uint32_t id, bool hidden);
    // An object added in code: its mesh (owned from here on), material and scale. It has
    // no motion but a held pose, so it is hidden until its first setPose. Returns its id
    // (the next one after the scene file's objects and the earlier additions).
    std::uint32_t addObject(const std::string& name, TriangleMesh mesh, const Material& material, double scale);

    // The model an object is drawn with, switched from outside: a CIGI entity's type
    // (model_map.h's cigi_type rules). The meshes of the scene's drawn CIGI rules are
    // loaded when the World is built (a frame never reads a file; objects and rules that
    // name one file share its mesh), so a switch writes a mesh pointer and a scale: no
    // allocation but on an object's first switch. cigiRuleOf(type) is the index in
    // config().models.rules of the first CIGI rule holding the entity type, or kOwnModel
    // for a type no rule holds. setModelRule(id, rule) draws object `id` with that rule's
    // model and scale, not at all for a rule with draw = false (as if hidden: a camera on
    // it still follows it), or with its own entry's model and scale again for kOwnModel.
    // `rule` must be kOwnModel or a CIGI rule of this World, and `id` an object (checked:
    // aborts otherwise, a caller's bug).
    static constexpr std::size_t kOwnModel = static_cast<std::size_t>(-1);
    std::size_t cigiRuleOf(std::uint16_t entityType) const;
    void setModelRule(std::uint32_t id, std::size_t rule);
    // The mesh loaded for rule `rule` of config().models.rules; nullptr for a rule that is
    // not a drawn CIGI rule.
    const TriangleMesh* ruleMesh(std::size_t rule) const;

    // The camera. setCameraConfig replaces the rig (the view's keys and mouse; the lag
    // starts afresh); setFixedCamera overrides the rig's pose with a pose given from
    // outside (the library's setCamera) until it is cleared with nullopt. The rig keeps
    // stepping meanwhile, so clearing it returns to a camera with its lag history.
    void setCameraConfig(const CameraConfig& camera);
    const CameraConfig& cameraConfig() const { return camera_.config(); }
    void setFixedCamera(const std::optional<CameraPose>& pose);
    // Channels placed from outside (ChannelView), until replaced: every Snapshot from here on
    // carries them, so a frame's channels and its objects come from one instant. Ids need
    // not be the scene's; a view whose id no drawn channel has is carried and not drawn.
    // An empty list: every channel as its [[channels]] entry says.
    void setChannelViews(std::vector<ChannelView> views);
    bool hasChannelViews() const { return !channelViews_.empty(); }

    // The environment given from outside (a CIGI host's Celestial Sphere and Atmosphere
    // Control), each in place of the scene's own until cleared with nullopt: the instant the
    // sun and the sky are computed at (else the snapshot's own t), and the meteorological
    // visibility in metres (0, or 100 to 1e6 as in the scene file; else the file's
    // atmosphere.visibility_m). A visibility outside that domain is a caller's bug (aborts).
    void setSunInstant(const std::optional<sim::Instant>& t) { sunInstant_ = t; }
    void setVisibility(const std::optional<double>& visibilityM);

    // The instant of output frame `frame` on the virtual clock: start + frame / rateHz * rate.
    sim::Instant instantOfFrame(std::int64_t frame) const;
    // The instant of fixed step k: start + k / step_hz * rate.
    sim::Instant instantOfStep(std::int64_t k) const;

    const SceneConfig& config() const { return config_; }
    const SceneFrame& frame() const { return frame_; }
    const std::vector<std::string>& names() const { return names_; }  // per object id
    // The object the camera follows, or kNoCameraTarget (a World with no objects in its
    // file: the camera stays on the scene origin, whatever is added in code).
    std::uint32_t cameraTarget() const { return cameraTarget_; }
    static constexpr std::uint32_t kNoCameraTarget = 0xFFFFFFFFu;
    std::size_t meshCount() const { return meshes_->meshes.size(); }
    std::int64_t stepsTaken() const { return stepsTaken_; }
    // The recorded objects by what the model table (model_map.h) made of them: drawn, per
    // model kind ("fighter", or an entry's own model's stem), and not drawn, per kind
    // ("navaid"), in name order.
    const std::map<std::string, std::size_t>& drawnAsKind() const { return drawnAs_; }
    const std::map<std::string, std::size_t>& notDrawnKind() const { return notDrawn_; }
    // The same as one line for a run's log: "recorded objects drawn as: 4 fighter, ...; 3
    // objects not drawn: 3 navaid"; empty for a scene without recordings.
    std::string modelSummary() const;

    struct Motion;        // one object's motion (world.cpp)
    struct ScriptedPath;  // what the copies of one scripted group share (world.cpp)

private:
    // What was set from outside for one object: a byte per object, and the held poses
    // apart, for the few objects that have one (a live stream, the library's setPose), so
    // that a scene of 10^5 scripted aircraft carries no pose record per object.
    enum : std::uint8_t {
        kHeldPosed = 1,    // heldPoses_ has its pose, which replaces the motion
        kHeldHidden = 2,   // not drawn (setHidden)
        kHeldNoModel = 4,  // not drawn: its model rule says so (setModelRule)
        kHeldUndrawn = kHeldHidden | kHeldNoModel,
    };
    // An object's own mesh and scale, kept from its first setModelRule.
    struct OwnModel {
        const TriangleMesh* mesh = nullptr;
        double scale = 1.0;
    };
    SceneConfig config_;
    SceneFrame frame_;
    std::shared_ptr<MeshLibrary> meshes_;
    std::vector<std::string> names_;
    std::vector<std::unique_ptr<ScriptedPath>> paths_;  // per scripted group
    std::vector<std::unique_ptr<Motion>> motions_;      // per object
    std::vector<ObjectState> base_;                     // mesh, material, scale per object
    std::vector<ObjectState> spare_;                    // a recycled snapshot's object list, written over by the next
    std::vector<double> cullRadiusM_;  // per object: twice its mesh's radius about the origin, times its scale
    std::vector<std::uint8_t> held_;   // per object: kHeld* bits
    std::unordered_map<std::uint32_t, BodyPose> heldPoses_;  // by id, where kHeldPosed
    std::unordered_map<std::uint32_t, OwnModel> ownModels_;  // by id, of objects setModelRule switched
    std::vector<const TriangleMesh*> ruleMeshes_;            // per config_.models.rules: a drawn CIGI rule's mesh
    // The recorded objects per model kind, drawn and not drawn.
    std::map<std::string, std::size_t> drawnAs_, notDrawn_;
    std::uint32_t cameraTarget_ = kNoCameraTarget;
    CameraRig camera_;
    std::optional<CameraPose> fixedCamera_;
    std::vector<ChannelView> channelViews_;  // ascending id
    std::optional<sim::Instant> sunInstant_;
    std::optional<double> visibilityM_;
    std::optional<BodyPose> lastTargetPose_;
    std::int64_t nextStep_ = 0;
    std::int64_t stepsTaken_ = 0;
    CameraPose advanceCamera(double sceneSeconds, const ObjectState* target);  // null: none
    void stepCamera(sim::Instant t);
    double stepOffsetS(std::int64_t k) const;                              // sim seconds from the start to step k
    std::optional<std::int64_t> lastStepAtOrBefore(sim::Instant t) const;  // none: steps not representable
    // Posed at t, or not visible (no state at t; with `drawn`, also hidden from outside).
    ObjectState objectAt(std::size_t i, sim::Instant t, double sceneSeconds, bool drawn = true) const;
    // positionBound of object i at sceneSeconds (no bound for a held pose).
    std::optional<PositionBound> boundAt(std::size_t i, double sceneSeconds) const;
    sim::SunTracker sun_;
    ObjectState ground_;
};

// A square grid of quads on z = 0, side 2 * halfSizeM, n x n cells, normals +z, wound
// counter-clockwise seen from +z (the ground mesh; cells keep the triangles small enough
// for render's guard band at any camera height).
TriangleMesh makeGroundGrid(double halfSizeM, int cells);

}  // namespace skylit::scene
