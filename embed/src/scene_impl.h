// The state behind skylit::Scene (scene_api.cpp), shared with skylit::Viewer
// (viewer_api.cpp), which asks it for each frame's Snapshot. Private to embed.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "base/error.h"
#include "scene/camera.h"
#include "scene/world.h"
#include "skylit/skylit.h"

namespace skylit {

// Runs f, turning the modules' input errors (InputError, which every module throws for bad
// input and bad arguments) into the API's one error type with the same message.
template <class F>
auto translateErrors(F&& f) -> std::invoke_result_t<F&> {
    try {
        return f();
    } catch (const Error&) {
        throw;
    } catch (const InputError& e) {
        throw Error(e.what());
    }
}

struct Scene::Impl {
    explicit Impl(const scene::SceneConfig& cfg);

    // What the caller set for one object (file objects and added ones alike, by id).
    struct Override {
        bool posed = false;  // pose replaces the file's motion
        bool hidden = false;
        scene::BodyPose pose;
    };

    void checkId(ObjectId id) const;
    void checkNewObject(const std::string& name, double scale) const;
    ObjectId addState(const std::string& name, scene::TriangleMesh mesh,
                      const scene::Material& material, double scale);
    // setPose and setCamera for either pose form (GeodeticPose, EcefPose); scene_api.cpp.
    template <class Pose>
    void setPose(ObjectId id, const Pose& pose);
    template <class Pose>
    void setCamera(const Pose& pose, double verticalFovDeg);
    // The frame at the current time: World's snapshot with the caller's poses, objects and
    // camera put in. Advances the chase camera's lag.
    scene::Snapshot snapshot();

    scene::SceneConfig config;
    scene::World world;  // the file's objects (none for a scene built in code)
    scene::SceneFrame frame;
    sim::Instant t;
    std::vector<std::string> names;               // per id: the file's, then the added ones
    std::vector<Override> objects;                // per id
    std::vector<scene::ObjectState> addedStates;  // per added object, in id order
    std::vector<std::unique_ptr<scene::TriangleMesh>> meshes;  // of the added objects
    std::optional<scene::CameraPose> camera;                   // setCamera's; empty: the file's
    std::optional<scene::CameraRig> rig;  // the file's camera, following posed targets
    std::optional<scene::BodyPose> lastTargetPose;
};

}  // namespace skylit
