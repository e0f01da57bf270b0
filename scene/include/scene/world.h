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
// snapshot depends only on t, except for the chase camera's lag (camera.h), which depends
// on the sequence of instants asked for. Accuracy of positions: exact to double rounding
// for static and scripted motion (about 1e-9 m at ECEF magnitude); for trajectories, as
// sim::TrajectoryInterpolator. Not thread-safe (the sun tracker and the camera rig keep
// state): one World per thread; Snapshots may be read from any thread.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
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
    double scale = 1.0;    // model units to metres
    BodyPose pose;
    bool visible = true;   // false: a trajectory has no state at this instant (gap, before, after)
};

struct LightState {
    glm::dvec3 towardLightEnu{0.0, 0.0, 1.0};  // unit, scene ENU
    glm::dvec3 colour{1.0};
    double intensity = 1.0;
};

struct Snapshot {
    sim::Instant t;
    double sceneSeconds = 0.0;  // simulated seconds since the scene's start
    SceneFrame frame;
    std::shared_ptr<const MeshLibrary> meshes;
    std::vector<ObjectState> objects;
    CameraPose camera;
    sim::SunDirection sun;           // at the scene origin
    std::vector<LightState> lights;  // the sun first when it gives light, then the extra ones
    double ambient = 1.0;            // scales each material's ambient
    glm::dvec3 skyColour{0.0};
    bool groundVisible = false;
    ObjectState ground;              // the tangent plane: its mesh is in ENU axes (x east, y north, z up)
};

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

    // The state at instant t (any instant; scripted paths are periodic, static objects
    // fixed, trajectories hidden outside their span). With `parallel`, the objects are
    // posed in chunks through it; the snapshot is the same bit for bit (each object's
    // pose depends on t alone, and the motions are read-only).
    Snapshot snapshot(sim::Instant t, const ParallelFor& parallel = {});

    // Advances the World's state (the chase camera's lag) to instant t exactly as
    // snapshot(t) does, without posing the other objects or the sun: a fixed sim step
    // whose snapshot nobody draws costs the camera target's pose alone.
    void step(sim::Instant t);

    // The instant of output frame `frame` on the virtual clock: start + frame / rateHz * rate.
    sim::Instant instantOfFrame(std::int64_t frame) const;

    const SceneConfig& config() const { return config_; }
    const std::vector<std::string>& names() const { return names_; }  // per object id
    std::uint32_t cameraTarget() const { return cameraTarget_; }
    std::size_t meshCount() const { return meshes_->meshes.size(); }

    struct Motion;  // one object's motion (world.cpp)

private:
    SceneConfig config_;
    SceneFrame frame_;
    std::shared_ptr<MeshLibrary> meshes_;
    std::vector<std::string> names_;
    std::vector<std::unique_ptr<Motion>> motions_;  // per object
    std::vector<ObjectState> base_;                 // mesh, material, scale per object
    std::uint32_t cameraTarget_ = 0;
    CameraRig camera_;
    std::optional<BodyPose> lastTargetPose_;
    CameraPose advanceCamera(double sceneSeconds, const ObjectState* target);  // null: none
    ObjectState objectAt(std::size_t i, sim::Instant t, double sceneSeconds) const;  // posed at t, or hidden
    sim::SunTracker sun_;
    ObjectState ground_;
};

// A square grid of quads on z = 0, side 2 * halfSizeM, n x n cells, normals +z, wound
// counter-clockwise seen from +z (the ground mesh; cells keep the triangles small enough
// for render's guard band at any camera height).
TriangleMesh makeGroundGrid(double halfSizeM, int cells);

}  // namespace skylit::scene
