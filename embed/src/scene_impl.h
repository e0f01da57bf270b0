// The state behind skylit::Scene (scene_api.cpp), shared with skylit::Viewer
// (viewer_api.cpp), which draws its World through embed::FrameLoop. Private to embed.
#pragma once

#include <memory>
#include <string>
#include <type_traits>

#include "base/error.h"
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

// A Scene is a World and the instant of its next frame: what the caller sets (poses,
// objects added in code, the camera) goes into the World as held poses, added objects and
// a fixed camera, so the Viewer draws it through the same embed::FrameLoop as `skylit run`.
struct Scene::Impl {
    explicit Impl(const scene::SceneConfig& cfg) : world(cfg), t(cfg.time.startUtc) {}

    void checkId(ObjectId id) const;
    void checkNewObject(const std::string& name, double scale) const;
    // setPose and setCamera for either pose form (GeodeticPose, EcefPose); scene_api.cpp.
    template <class Pose>
    void setPose(ObjectId id, const Pose& pose);
    template <class Pose>
    void setCamera(const Pose& pose, double verticalFovDeg);

    scene::World world;  // the file's objects (none for a scene built in code) and the added ones
    sim::Instant t;
};

}  // namespace skylit
