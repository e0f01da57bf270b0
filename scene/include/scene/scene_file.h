// Scene files: what a TOML scene file (config/README.md documents the schema) says, as a
// plain SceneConfig struct, and the loader that reads one. The loader checks everything
// it reads: bad TOML, an unknown key (with a did-you-mean suggestion), a wrong type, an
// out-of-range value and a missing required key are each an InputError naming
// file:line:col (toml++'s source regions) and the form that was expected. Command-line
// overrides ("section.key=value", as `--set` takes them) are applied to the parsed
// document before it is checked, so an override is held to the same rules and an error
// in one names the override itself. No file is read here other than the scene file:
// model and trajectory paths are resolved against the scene file's folder and kept as
// paths; World (world.h) loads them.
//
// Units are in the key names (heightM, speedMps); angles in degrees; positions are
// geodetic WGS84 (heights above the ellipsoid); colours are linear RGB in [0, 1].
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>

#include "scene/material.h"
#include "scene/model_map.h"
#include "sim/geodesy.h"
#include "sim/time.h"

namespace skylit::scene {

// The renderer takes at most 4 directional lights (render/limits.h kMaxLights); with the
// sun that leaves 3 extra ones. Kept here as a number because scene must not include
// render headers; render's tests hold the two equal.
inline constexpr int kMaxExtraLights = 3;
// Largest output side in pixels (render/limits.h kMaxTargetPx).
inline constexpr int kMaxOutputPx = 8192;

struct TimeConfig {
    sim::Instant startUtc = sim::Instant::fromUtc(2024, 6, 21, 12, 0, 0.0);
    double rate = 1.0;      // simulated seconds per wall (or virtual) second, [0, 1e4]
    double stepHz = 120.0;  // fixed simulation step (docs/architecture.md), [1, 10000]
};

struct LightConfig {
    glm::dvec3 towardLightEnu{0.0, 0.0, 1.0};  // unit vector toward the light, scene ENU
    glm::dvec3 colour{1.0, 1.0, 1.0};
    double intensity = 1.0;  // [0, 100]
};

struct SunConfig {
    bool enabled = true;
    glm::dvec3 colour{1.0, 0.96, 0.9};
    double intensity = 1.0;  // [0, 100]
};

// The ground: the plane tangent to the ellipsoid at the scene origin, at heightM above
// the ellipsoid, drawn as a square of side 2 * halfSizeM centred on the origin.
struct GroundConfig {
    bool enabled = true;
    glm::dvec3 colour{0.30, 0.36, 0.24};
    double heightM = 0.0;         // [-500, 9000]
    double halfSizeM = 100000.0;  // [1, 1e6]
};

// Sky (clear) colour and ambient level by the sun's geometric elevation: `day` at or above
// dayElevationDeg, `twilight` at 0, `night` at or below nightElevationDeg, linear between.
// Below the horizon the sun gives no light (night is ambient only).
struct SkyConfig {
    glm::dvec3 day{0.45, 0.62, 0.85};
    glm::dvec3 twilight{0.55, 0.40, 0.35};
    glm::dvec3 night{0.02, 0.02, 0.05};
    double dayElevationDeg = 6.0;     // (0, 90]
    double nightElevationDeg = -6.0;  // [-90, 0)
    double ambientDay = 1.0;          // scales each material's ka; [0, 10]
    double ambientNight = 0.3;        // [0, 10]
    // How the sky is drawn: Preetham's analytic daylight with the sun's disc, a textured
    // ground sphere to the horizon and haze (render/environment.h), or Flat, one colour by
    // elevation from day/twilight/night above and the ground square of GroundConfig.
    enum class Model : std::uint8_t { Flat, Preetham };
    Model model = Model::Preetham;
};

// The air between the eye and what it sees ([atmosphere] in a scene file).
struct AtmosphereConfig {
    // Meteorological visibility: contrast falls to 2 % at this distance (extinction
    // 3.912 / visibility per metre). 0 turns the haze off. [0] or [100, 1e6] metres.
    double visibilityM = 40000.0;
    double turbidity = 3.0;  // Preetham's T: 2 very clear, 3 clear, 6 hazy; [1.7, 10]
};

enum class MotionKind : std::uint8_t { Static, Circle, Line, FigureEight, Trajectory };
std::string_view toString(MotionKind k);  // "static", "circle", "line", "figure-eight", "trajectory"

// How an object moves. Which fields apply depends on `kind`:
// - Static: `position` and `attitude` (heading/pitch/roll in the local NED frame at
//   `position`).
// - Circle, FigureEight, Line (scripted paths at constant speed and altitude, laid out in
//   the ENU frame at `centre`, then placed on the ellipsoid at altitudeM):
//   circle: radius radiusM about centre, counter-clockwise seen from above unless
//   clockwise; figure-eight: two circles of radius radiusM touching at the centre, east
//   and west of it; line: along headingDeg through the centre, lengthM long, restarting
//   from its start after each pass, climbing at climbDeg (negative: descending) through
//   altitudeM at the centre, so that its height runs over altitudeM -+ lengthM/2 tan(climbDeg). phaseDeg shifts where on the path the object is at
//   the scene's start (in degrees of the whole path). Turns are flown coordinated: the
//   roll is atan(v^2 / (g r)).
// - Trajectory: object `objectId` of the recording `file` ("*": every object in it),
//   interpolated by sim::TrajectoryInterpolator; alignToSceneStart plays the recording's
//   first instant at the scene's start, else it plays at its own UTC time.
struct MotionConfig {
    MotionKind kind = MotionKind::Static;
    sim::Geodetic position;                         // static
    sim::HeadingPitchRoll attitude;                 // static
    double centreLatDeg = 0.0, centreLonDeg = 0.0;  // scripted
    double altitudeM = 1000.0;                      // scripted, above the ellipsoid, [-500, 100000]
    double radiusM = 2000.0;                        // circle, figure-eight, (0, 1e6]
    double lengthM = 10000.0;                       // line, (0, 1e7]
    double headingDeg = 0.0;                        // line
    double climbDeg = 0.0;                          // line, flight-path angle, [-30, 30]
    double speedMps = 100.0;                        // scripted, [0, 3000]
    double phaseDeg = 0.0;                          // scripted
    bool clockwise = false;                         // circle
    std::filesystem::path file;                     // trajectory, resolved against the scene file's folder
    std::string objectId;                           // trajectory
    bool alignToSceneStart = true;                  // trajectory
    bool holdInGaps = false;                        // trajectory: GapPolicy::Hold instead of Hide
};

// One [[objects]] entry. `count` copies are made; copy k (0-based) is the pattern moved by
// offsetEnuM + k * offsetStepEnuM (east, north, up in the ENU frame at its centre or
// position) and, on scripted paths, advanced by k * phaseStepDeg (default 360 / count on
// closed paths). For a trajectory with object "*" every recorded object becomes one
// object named name#<recorded id>; offsets and count do not apply to trajectories.
struct ObjectConfig {
    std::string name;             // unique; copies are name#k when count > 1
    std::filesystem::path model;  // resolved against the scene file's folder
    double scale = 1.0;           // model units to metres, (0, 1e6]
    Material material;
    MotionConfig motion;
    int count = 1;  // [1, limits::kMaxObjectsPerGroup]
    glm::dvec3 offsetEnuM{0.0};
    glm::dvec3 offsetStepEnuM{0.0};
    double phaseStepDeg = 0.0;  // set to 360 / count by the loader when not given
};

enum class CameraMode : std::uint8_t { Chase, Tower, Cockpit, Orbit };
std::string_view toString(CameraMode m);  // "chase", "tower", "cockpit", "orbit"

struct CameraConfig {
    CameraMode mode = CameraMode::Chase;
    std::string target;            // object name (a copy: name#k); empty: the first object
    double verticalFovDeg = 40.0;  // (1, 170)
    double nearM = 0.5;            // (0, 1000]: reversed-Z keeps depth precise far beyond
    // chase: behind the target along its heading, above it along local up
    double chaseDistanceM = 60.0;     // [0, 1e5]
    double chaseHeightM = 15.0;       // [-1e5, 1e5]
    double chaseTimeConstantS = 0.5;  // [0, 60]; 0: rigid
    // tower: a fixed geodetic point looking at the target
    sim::Geodetic tower{0.0, 0.0, 30.0};
    // cockpit: the eye at this point of the body frame (x forward, y right, z down), metres
    glm::dvec3 cockpitOffsetBodyM{18.0, 0.0, -1.5};
    // orbit: around the target in its local ENU frame
    double orbitAzimuthDeg = 225.0;   // from north, clockwise, of the eye seen from the target
    double orbitElevationDeg = 15.0;  // [-90, 90]
    double orbitDistanceM = 80.0;     // (0, 1e7]
    double orbitRateDegPerS = 0.0;    // azimuth change per simulated second
};

// One display channel ([[channels]] in a scene file; docs/channels.md): a view drawn from
// the camera's eye with its own orientation offset, frustum and size, as a simulator's
// visual system has a forward and side displays. CIGI's View Definition and View Control
// packets carry the same things (a view id, yaw/pitch/roll offsets, four half-angles). The
// offsets turn the view in the camera's own frame: heading about its up axis (positive to
// the right), then pitch about the turned right axis (positive up), then roll about the
// turned line of sight (positive right side down).
struct ChannelConfig {
    int id = 0;               // [0, 65535], unique in the scene (CIGI's view id)
    double headingDeg = 0.0;  // [-180, 180]
    double pitchDeg = 0.0;    // [-90, 90]
    double rollDeg = 0.0;     // [-180, 180]
    // The frustum by its four half-angles, each from the line of sight outward to its side
    // (so a symmetric 50-degree-wide view has left = right = 25), each in (-89, 89) with
    // left + right > 0 and bottom + top > 0; a negative one puts that side past the axis
    // (CIGI's FOV Left and Bottom are the negatives of left and bottom). Not given
    // (frustumGiven false): symmetric, camera.fov_deg vertically and the width from the
    // channel's aspect, which is today's camera exactly.
    bool frustumGiven = false;
    double leftDeg = 0.0, rightDeg = 0.0, bottomDeg = 0.0, topDeg = 0.0;
    int width = 0, height = 0;  // pixels, [1, kMaxOutputPx]; 0: output.width / output.height
};
// At most this many channels in a scene.
inline constexpr int kMaxChannels = 16;
// Whether the channel looks along the camera's axis through the camera's own symmetric
// frustum: no offsets, no frustum of its own (any id, any size).
inline bool onCameraAxis(const ChannelConfig& c) {
    return c.headingDeg == 0.0 && c.pitchDeg == 0.0 && c.rollDeg == 0.0 && !c.frustumGiven;
}
// Whether `channels` is the one default channel (a file without [[channels]], or one whose
// single entry says no more than the default: id 0, on the camera's axis; any size).
inline bool defaultChannelOnly(const std::vector<ChannelConfig>& channels) {
    return channels.size() == 1 && channels[0].id == 0 && onCameraAxis(channels[0]);
}

struct OutputConfig {
    int width = 1280;           // [1, kMaxOutputPx]
    int height = 720;           // [1, kMaxOutputPx]
    int frames = 600;           // [1, 10^7]
    double frameRateHz = 60.0;  // virtual clock rate of the headless run, [1, 1000] (limits::kMin/kMaxFrameRateHz)
};

struct SceneConfig {
    std::string source;    // the file name (or "<embedded>") used in messages
    sim::Geodetic origin;  // the scene ENU frame's origin
    TimeConfig time;
    SunConfig sun;
    std::vector<LightConfig> lights;  // at most kMaxExtraLights
    GroundConfig ground;
    SkyConfig sky;
    AtmosphereConfig atmosphere;
    std::vector<ObjectConfig> objects;  // at least one
    ModelsConfig models;                // which model each recorded object is drawn with (model_map.h)
    CameraConfig camera;
    // The display channels, in file order; never empty: a file without [[channels]] has
    // the one channel {id 0, no offset, symmetric frustum, the output's size}.
    std::vector<ChannelConfig> channels = {ChannelConfig{}};
    OutputConfig output;
    double frameBudgetMs = 1000.0 / 60.0;  // (0, 10000]
};

// Reads and checks a scene file, after applying `overrides` (each "a.b.c=value"; the
// value is a TOML value, or a bare word taken as a string: camera.mode=orbit; an array of
// tables is indexed by number: objects.0.count=5). Relative model and trajectory paths are
// resolved against the file's folder. Throws InputError (file:line:col and the expected
// form) for anything it cannot accept; an error in an override names "--set <override>".
// countScale (`--scale-counts`) multiplies the count of every group but trajectories
// before it is checked, rounding to the nearest and at least 1, so that one scene serves a
// scaling table; its phase step, when the file gives none, follows the scaled count. A
// factor that is not finite and > 0 throws InputError (checkCountScale), and so does a
// scaled count over the limits (docs/limits.md).
SceneConfig loadSceneFile(const std::filesystem::path& path, const std::vector<std::string>& overrides = {},
                          double countScale = 1.0);

// The same from text in memory: `name` is used in messages, `baseDir` resolves relative
// paths.
SceneConfig parseSceneText(std::string_view text, const std::string& name, const std::filesystem::path& baseDir,
                           const std::vector<std::string>& overrides = {}, double countScale = 1.0);
// Throws InputError unless countScale is finite and > 0.
void checkCountScale(double countScale);

// The built-in scene the main job runs when no file is given: the same as
// config/default.toml (a test holds them equal), with models/ paths relative to the
// repository root (pass the root, or the install's data folder, as baseDir).
const char* embeddedDefaultScene();

// Levenshtein distance (insertions, deletions, substitutions, each 1), for suggestions.
std::size_t editDistance(std::string_view a, std::string_view b);

}  // namespace skylit::scene
