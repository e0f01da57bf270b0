// render's entry from scene: a scene::Snapshot (double, ECEF positions, scene ENU axes)
// becomes a FrameDesc (float, camera-relative). This is the one place where double turns
// into float, once per frame: each object's position minus the eye's is formed in double,
// rotated into the render frame (the scene ENU axes with the origin at the eye) in double,
// and only then rounded to float. An aircraft 6 378 km from Earth's centre seen from 50 m
// is thus handed to render as a ~50 m offset with ~4 um float spacing, not as an ECEF
// coordinate with 0.5 m spacing (docs/architecture.md, "Precision").
//
// Each call reports the largest float magnitude it handed to render (the largest absolute
// component of any object's renderFromObject translation) and that value's spacing
// (std::nextafter toward infinity, minus the value), so a frame log can show the precision
// actually available to the rasterizer.
#pragma once

#include <cstdint>
#include <string>

#include "render/types.h"
#include "scene/world.h"

namespace skylit::render {

// The ground's id in the object-id buffer (objects use their scene id).
inline constexpr std::uint32_t kGroundObjectId = 0xFFFFFFFEu;

struct SnapshotToFrameOptions {
    ShadingMode mode = ShadingMode::LightTexSplit;  // for every object
    ShadingMode groundMode = ShadingMode::Gouraud;
};

struct FramePrecision {
    float maxMagnitudeM = 0.0f;  // largest |component| of a translation handed to render, metres
    float spacingM = 0.0f;       // float spacing at that magnitude, metres
    std::uint32_t itemId = 0;    // the DrawItem it belongs to
};

// The FrameDesc for `snapshot`: hidden objects are left out, the ground comes last.
// Accuracy: each translation is the double difference rounded once to float (relative
// error 6e-8); rotations are rounded once per element (6e-8). `precision`, when given,
// receives the figures above. With `parallel` (workers lent by the caller) the objects are
// converted in fixed chunks on them; the FrameDesc and the figures are the same bit for
// bit with or without it.
FrameDesc frameFromSnapshot(const scene::Snapshot& snapshot, const SnapshotToFrameOptions& options = {},
                            FramePrecision* precision = nullptr, const scene::World::ParallelFor& parallel = {});

// The render camera of a scene camera pose: viewFromRender = transpose(enuFromView), the
// field of view and near plane, each rounded once to float; symmetric. frameFromSnapshot's
// camera is this of the snapshot's.
Camera cameraFromPose(const scene::CameraPose& pose);

// The render camera of display channel `channel` (scene_file.h, ChannelConfig;
// docs/channels.md) of a frame whose camera is `camera`: the pose turned by the channel's
// offsets (scene::channelPose, in double), then cameraFromPose, then the channel's
// frustum when it gives one (offAxis, the tangents of its half-angles taken in double and
// rounded once; verticalFovRad = atan(tanBottom) + atan(tanTop)). A channel with no offset
// and no frustum gives cameraFromPose(camera), bit for bit, so a scene's one default
// channel draws what the scene's camera always drew. The eye is the camera's: every
// channel shares the frame's render frame and so its FrameDesc but for the camera.
Camera channelCamera(const scene::CameraPose& camera, const scene::ChannelConfig& channel);

// renderFromObject for one body: the translation enuFromEcef * (ecefM - eyeEcefM) taken in
// double, then rotation enuFromBody and a uniform scale, all rounded to float at the end.
glm::mat4 renderFromObject(const scene::SceneFrame& frame, const glm::dvec3& eyeEcefM, const scene::BodyPose& pose,
                           double scale);

// "largest float to render: 51.2 m (spacing 3.8e-06 m, item 3)" for the frame log.
std::string describe(const FramePrecision& p);

}  // namespace skylit::render
