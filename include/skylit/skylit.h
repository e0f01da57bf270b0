// clang-format off
/// \file skylit/skylit.h
/// skylit's library API: what a simulator links to draw its world with skylit from its own
/// frame loop. A Scene holds what exists (objects with meshes and materials, the time, the
/// camera); a Viewer turns a Scene into pixels and says what the frame cost. Nothing else
/// of the project (its OpenMesh, GeographicLib or GLM types) shows through this header.
///
/// A frame loop:
///
///     skylit::Scene scene = skylit::Scene::fromFile("scene.toml");      // or Scene(settings)
///     skylit::ObjectId jet = scene.addObject("jet", "airliner.obj");
///     skylit::Viewer viewer(scene.viewerOptions());                     // size from the file
///     for (;;) {
///         scene.setTimeUtc(utcNow);                                     // moves the sun
///         scene.setPose(jet, {{47.3, 8.5, 1500.0}, {0.0, 0.05, 1.2}});  // lat, lon, h; roll, pitch, yaw
///         scene.setCamera(eyePose, 50.0);                               // vertical fov, degrees
///         const skylit::FrameStats& s = viewer.render(scene, myRgba, myStrideBytes);
///     }
///
/// Units and frames. Positions are WGS84: geodetic (latitude, longitude in degrees, height
/// in metres above the ellipsoid, not above the geoid or the ground) or ECEF in metres.
/// Attitudes are those of the body axes (x forward, y right, z down), either as roll, pitch
/// and yaw in radians in the local north-east-down frame AT THE BODY'S OWN POSITION
/// (nedFromBody = Rz(yaw) Ry(pitch) Rx(roll): yaw clockwise from north seen from above,
/// pitch nose up, roll right wing down), or as the quaternion ecefFromBody. A camera is a
/// body too: it looks along its body x axis with body -z (the roof) up in the image. Time
/// is UTC (leap seconds are applied; UT1 is taken equal to UTC, which places the sun within
/// 0.9 s of time, about 0.004 degrees). Mesh coordinates are model units times the object's
/// scale, in body axes.
///
/// Accuracy. Poses are kept in double; each frame subtracts the eye's position in double
/// before rounding to float, so an object's float coordinates are camera-relative (about
/// 4 micrometres of spacing at 50 m from the eye, anywhere on Earth). A geodetic pose and
/// the same pose given as ECEF plus ecefFromBody give the same image to within float
/// rounding of the conversion (tests/embed/test_api.cpp holds them within 1 level of 255 on
/// 99.9 % of pixels).
///
/// Threads. There is no global state: Scenes and Viewers are independent objects, and
/// different pairs may be used on different threads at the same time. One Scene or one
/// Viewer must not be used from two threads at once (there is no locking inside), and
/// Viewer::render(scene) both reads and advances `scene` (its sun tracker and chase camera),
/// so the scene may not be touched by another thread during it. Each Viewer owns a pool of
/// worker threads that run only inside render() and are idle between frames; the image does
/// not depend on how many there are. The one process-wide choice is made once at first use
/// and never changes: the raster kernel (AVX2 or baseline) from what the CPU supports. The
/// one process-wide lock is around OpenMesh's file readers and writers (themselves
/// process-wide objects): Scenes loading meshes on several threads take turns for the
/// OpenMesh call alone.
///
/// Errors. Bad input (a missing or malformed file, a non-finite or out-of-range pose, an
/// unknown object id, a buffer too small for its stated size) throws skylit::Error, whose
/// what() names the input and what was expected; the call then has changed nothing. The
/// library never aborts on user input; it aborts only on a broken internal invariant (a bug).
// clang-format on
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

/// Marks what libskylit.so exports (BUILD_SHARED_LIBS=ON builds it with every other symbol
/// hidden); with the static library it changes nothing.
#if defined(__GNUC__) || defined(__clang__)
#define SKYLIT_API __attribute__((visibility("default")))
#else
#define SKYLIT_API
#endif

/// skylit's public API (see the file comment of skylit/skylit.h for units, frames,
/// threads and errors).
namespace skylit {

/// Bad input to the API. what() says what was given and what was expected, naming the file
/// and line for scene files.
class SKYLIT_API Error : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// A point in WGS84 geodetic coordinates.
struct GeodeticPosition {
    double latitudeDeg = 0.0;   ///< [-90, 90], positive north
    double longitudeDeg = 0.0;  ///< any finite value, positive east
    double heightM = 0.0;       ///< above the WGS84 ellipsoid, metres, [-1e5, 1e8]
};

/// Attitude of the body axes (x forward, y right, z down) in the local NED frame at the
/// body's own position: nedFromBody = Rz(yaw) * Ry(pitch) * Rx(roll). Radians, any finite
/// value (pitch beyond +-pi/2 is allowed and means flying inverted).
struct NedAttitude {
    double rollRad = 0.0;   ///< right wing down positive
    double pitchRad = 0.0;  ///< nose up positive
    double yawRad = 0.0;    ///< heading, clockwise from north seen from above
};

/// A pose given geodetically: position plus attitude in the local NED frame there.
struct GeodeticPose {
    GeodeticPosition position;
    NedAttitude attitude;
};

/// A rotation as a quaternion w + x i + y j + z k (Hamilton convention). Any non-zero
/// finite length is accepted and normalized; q and -q are the same rotation.
struct Quaternion {
    double w = 1.0, x = 0.0, y = 0.0, z = 0.0;
};

/// A pose given in ECEF (WGS84, metres): the body origin and ecefFromBody, the rotation
/// taking body-axis components to ECEF components.
struct EcefPose {
    double xM = 0.0, yM = 0.0,
           zM = 0.0;          ///< Earth-centred, Earth-fixed, metres, each in [-1e9, 1e9]
    Quaternion ecefFromBody;  ///< body axes (x forward, y right, z down) to ECEF
};

/// A UTC instant, years 1950 to 2100. second in [0, 61) (60.x only within a leap second).
struct UtcTime {
    int year = 2024, month = 6, day = 21, hour = 12, minute = 0;
    double second = 0.0;
};

/// Per-object shading method, cheapest first (docs/rendering.md): flat, Gouraud, per-pixel
/// Phong (the reference), the paper's light texture, and the corrected light texture.
enum class Shading : std::uint8_t { Flat, Gouraud, Phong, LightTex, LightTexSplit };

/// Blinn-Phong surface. Colours are linear RGB in [0, 1].
struct Material {
    float red = 0.8f, green = 0.8f, blue = 0.8f;
    float ambient = 0.1f;     ///< ka, [0, 1]
    float diffuse = 0.7f;     ///< kd, [0, 1]
    float specular = 0.6f;    ///< ks, [0, 1]
    float shininess = 32.0f;  ///< Blinn-Phong exponent, (0, 10000]
};

/// A triangle mesh given in code. Coordinates are in model units (times the object's scale
/// gives metres) and body axes (x forward, y right, z down); triangles wind
/// counter-clockwise seen from outside (back faces are culled).
struct Mesh {
    std::vector<float> positions;        ///< x, y, z per vertex
    std::vector<float> normals;          ///< x, y, z per vertex; empty: computed (creases at 35 deg)
    std::vector<std::uint32_t> indices;  ///< three vertex indices per triangle
};

/// Identifies an object within its Scene: 0, 1, 2... in the order objects were made
/// (a scene file's objects first).
using ObjectId = std::uint32_t;

/// A scene built in code: where its local frame is and what lights it.
struct SceneSettings {
    /// The scene's reference point: the sun and the sky are computed here and the ground
    /// plane is tangent to the ellipsoid here. Keep objects within a few hundred km of it.
    GeodeticPosition origin{47.0, 8.0, 0.0};
    UtcTime time;
    bool sun = true;             ///< the sun lights the scene (from origin and time)
    bool ground = true;          ///< a flat tangent-plane ground, 200 km square
    double groundHeightM = 0.0;  ///< ground height above the ellipsoid, [-500, 9000]
    float groundRed = 0.30f, groundGreen = 0.36f, groundBlue = 0.24f;
};

/// What a Viewer draws: size, threads, shading, and the frame-budget governor.
struct ViewerOptions {
    int width = 1280, height = 720;            ///< pixels, [1, 8192] each
    int threads = 0;                           ///< render workers, [0, 1024]; 0: one per hardware thread
    Shading shading = Shading::LightTexSplit;  ///< every object's mode (the governor may lower it)
    /// The governor (docs/run.md) picks each object's shading and level of detail to keep
    /// the predicted frame time under budgetMs, from measured times; its frames therefore
    /// depend on the machine's speed. Off: every frame is the same on any machine.
    bool governor = false;
    double budgetMs = 1000.0 / 60.0;  ///< (0, 10000]
};

/// One governor decision: an object moved from one tier to another (tiers: 0 lighttex-split
/// down to 3 flat; Viewer::tierName).
struct GovernorDecision {
    ObjectId object = 0;
    int fromTier = 0, toTier = 0;
    double projectedPx = 0.0;  ///< the object's bounding radius on screen, pixels
    double predictedMs = 0.0;  ///< the frame's predicted time after the decision
    std::string reason;        ///< "over budget" or "under budget"
};

/// What a frame cost, wall-clock milliseconds per stage, and what the governor did.
struct FrameStats {
    std::int64_t frame = 0;  ///< 0 for a Viewer's first frame, then 1, 2...
    /// The fixed sim steps since the last frame (time.step_hz of the scene file, 120 Hz by
    /// default): the chase camera's lag follows its target on them, as in `skylit run`.
    double simMs = 0.0;
    double sceneMs = 0.0;  ///< poses to the camera-relative frame description
    double governorMs = 0.0;
    /// The renderer's stages (docs/rendering.md): per-object setup; geometry (vertex
    /// transform, clipping, binning into tiles and vertex attributes, fused per block of
    /// triangles); tile rasterization and shading.
    double objectsMs = 0.0, geometryMs = 0.0, tilesMs = 0.0;
    double renderMs = 0.0;  ///< all render stages
    double copyMs = 0.0;    ///< the copy into the caller's buffer (0 without one)
    double totalMs = 0.0;   ///< sim + scene + governor + render + copy
    std::uint64_t objectsDrawn = 0, objectsCulled = 0;
    std::uint64_t trianglesIn = 0, trianglesBinned = 0, pixelsShaded = 0;
    double predictedMs = 0.0;                   ///< the governor's prediction of renderMs and the rest (0 when off)
    std::vector<std::uint32_t> objectsPerTier;  ///< objects (not the ground) at each tier; all at 0 when off
    std::vector<GovernorDecision> decisions;    ///< this frame's, empty when off
};

class Viewer;

/// What exists and where: objects, time, camera. Movable, not copyable.
class SKYLIT_API Scene {
public:
    /// An empty scene built in code; add objects with addObject. Throws Error for settings
    /// out of range.
    explicit Scene(const SceneSettings& settings = {});
    /// A scene file (TOML, schema in config/README.md), with overrides "section.key=value"
    /// applied first (as `skylit run --set`). Objects keep the motion the file gives them
    /// until setPose is called for them; the camera is the file's until setCamera. Throws
    /// Error naming file:line:col for a missing or bad file, model or recording.
    static Scene fromFile(const std::filesystem::path& tomlFile, const std::vector<std::string>& overrides = {});
    /// The same from text: `name` is used in messages, `baseDir` resolves relative paths.
    static Scene fromToml(std::string_view text, const std::string& name, const std::filesystem::path& baseDir,
                          const std::vector<std::string>& overrides = {});
    ~Scene();
    Scene(Scene&&) noexcept;
    Scene& operator=(Scene&&) noexcept;

    /// Adds an object with a mesh file (.obj .ply .off .stl), e.g. one of the installed
    /// models (skylit_MODELS_DIR in CMake). `scale`: model units to metres, (0, 1e6]. The
    /// object is hidden until its first setPose. Throws Error for a missing or bad file, a
    /// name already used, or an out-of-range material or scale.
    ObjectId addObject(const std::string& name, const std::filesystem::path& meshFile, const Material& material = {},
                       double scale = 1.0);
    /// Adds an object with a mesh given in code (copied). Throws Error for an empty mesh,
    /// an index out of range, a count not a multiple of 3, or a non-finite coordinate.
    ObjectId addObject(const std::string& name, const Mesh& mesh, const Material& material = {}, double scale = 1.0);

    std::size_t objectCount() const;
    /// The object's id; throws Error when there is none of that name (scene-file copies
    /// are "name#k").
    ObjectId findObject(std::string_view name) const;
    const std::string& objectName(ObjectId id) const;

    /// Sets the instant of the next frames; the sun follows it. A scene file's scripted
    /// motion and recordings are evaluated at this instant too. A smoothed chase camera
    /// follows its target on the scene's fixed step (time.step_hz) from the last frame's
    /// instant to this one, exactly as `skylit run` steps it, so the frames are run's; a
    /// step back in time, or one of more than 10 s of steps (virtual seconds: 10 times the
    /// scene's time.rate of sim time), restarts its lag. Throws Error
    /// outside the years 1950 to 2100 or for a malformed date.
    void setTimeUtc(const UtcTime& utc);
    /// The same from ISO 8601 text: "2024-06-21T12:00:00Z", fraction and offset allowed.
    void setTimeUtc(std::string_view iso8601);
    /// The current instant as ISO 8601 UTC with milliseconds.
    std::string timeUtc() const;

    /// Places an object; it stays there (and is shown) until the next setPose. Throws Error
    /// for an unknown id or a non-finite or out-of-range value.
    void setPose(ObjectId id, const GeodeticPose& pose);
    void setPose(ObjectId id, const EcefPose& pose);
    /// Hides or shows an object without forgetting its pose. A hidden object is not drawn,
    /// but the scene file's camera still follows it when it is the camera's target (a
    /// cockpit view with the own aircraft hidden).
    void setVisible(ObjectId id, bool visible);

    /// Places the camera: its body x axis is the line of sight, body -z is up in the image.
    /// verticalFovDeg in (1, 170). Depth is reversed-Z with an infinite far plane and a
    /// near plane of 0.5 m, so depth stays precise out to the horizon. Throws Error for a
    /// non-finite or out-of-range value.
    void setCamera(const GeodeticPose& pose, double verticalFovDeg);
    void setCamera(const EcefPose& pose, double verticalFovDeg);
    /// Returns to the scene file's camera (for a scene built in code: looking north, level,
    /// from 2 m above the origin).
    void useSceneCamera();

    /// Size and budget from the scene file's [output] and [budget] (defaults otherwise).
    ViewerOptions viewerOptions() const;

    /// The sun seen from the scene origin at the current time: azimuth clockwise from north
    /// and geometric elevation (no refraction), degrees; within 1 arcsecond (sim/sun.h, Precise
    /// tier).
    double sunAzimuthDeg() const;
    double sunElevationDeg() const;

private:
    friend class Viewer;
    struct Impl;
    explicit Scene(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

/// Draws Scenes. Holds the framebuffer, the worker threads and the light textures (built
/// on the first frame, a few tens of ms). Movable, not copyable. With the governor on it
/// also keeps each object's tier by object id from frame to frame, so give each Scene its
/// own Viewer.
class SKYLIT_API Viewer {
public:
    /// Throws Error for a size outside [1, 8192] or a budget outside (0, 10000] ms.
    explicit Viewer(const ViewerOptions& options = {});
    ~Viewer();
    Viewer(Viewer&&) noexcept;
    Viewer& operator=(Viewer&&) noexcept;

    /// Renders the scene at its current time into the internal framebuffer.
    const FrameStats& render(Scene& scene);
    /// Renders, then copies the image into `rgba`: height rows of width pixels, bytes R, G,
    /// B, A per pixel, row 0 at the top, each row strideBytes after the one before. Throws
    /// Error (before rendering) when strideBytes < 4 * width or rgba.size() is smaller than
    /// (height - 1) * strideBytes + 4 * width.
    const FrameStats& render(Scene& scene, std::span<std::uint8_t> rgba, std::size_t strideBytes);

    /// The last frame: width * height pixels, R, G, B, A bytes each, rows top first, packed
    /// (stride 4 * width). Colours are the shading's linear values scaled to 0..255 (no
    /// transfer curve is applied); alpha is 255. Empty before the first frame.
    std::span<const std::uint8_t> framebuffer() const;
    int width() const;
    int height() const;
    const FrameStats& lastStats() const;
    /// Tiers 0 to 3 by mode and the screen error of their LOD: "lighttex-split, LOD <= 0.5 px"
    /// down to "flat, LOD <= 4.0 px".
    static std::string tierName(int tier);

private:
    struct Impl;
    static Scene::Impl& sceneImpl(Scene& scene);  // Viewer is Scene's friend; Impl is not
    std::unique_ptr<Impl> impl_;
};

/// Writes an RGBA8 image (layout as Viewer::render's buffer) to a PNG file. Throws Error
/// naming the path if it cannot be written.
SKYLIT_API void writePng(const std::filesystem::path& path, int width, int height, std::span<const std::uint8_t> rgba,
                         std::size_t strideBytes);

}  // namespace skylit
