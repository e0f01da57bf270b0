// skylit::Scene (include/skylit/skylit.h) over the project's own modules: a scene::World
// holds what a scene file describes (objects and their motion, sun, sky, ground, the
// file's camera) and what the caller sets on top: poses held in place of the file's
// motion, objects added in code, a fixed camera. The Scene adds the time of the next
// frame. Every entry point checks its input before anything changes and turns the
// modules' InputError into skylit::Error, so a caller sees one error type.
#include <cmath>
#include <glm/gtc/quaternion.hpp>
#include <numbers>
#include <stdexcept>

#include "base/error.h"
#include "scene/mesh_io.h"
#include "scene_impl.h"
#include "sim/sun.h"

namespace skylit {

namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

std::string fmt(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.17g", v);
    return b;
}

void requireFinite(double v, const std::string& what) {
    if (!std::isfinite(v)) throw Error(what + " is " + fmt(v) + ": expected a finite number");
}

void requireRange(double v, double lo, double hi, const std::string& what) {
    requireFinite(v, what);
    if (v < lo || v > hi)
        throw Error(what + " = " + fmt(v) + ": expected a value in [" + fmt(lo) + ", " + fmt(hi) + "]");
}

sim::Geodetic checkedGeodetic(const GeodeticPosition& p, const std::string& what) {
    requireRange(p.latitudeDeg, -90.0, 90.0, what + ".latitudeDeg");
    requireFinite(p.longitudeDeg, what + ".longitudeDeg");
    requireRange(p.heightM, -1e5, 1e8, what + ".heightM");
    return {p.latitudeDeg, p.longitudeDeg, p.heightM};
}

// ecefFromBody of a geodetic pose: ecefFromNed(at) * Rz(yaw) Ry(pitch) Rx(roll).
glm::dquat ecefFromBodyOf(const sim::Geodetic& at, const NedAttitude& a, const std::string& what) {
    requireFinite(a.rollRad, what + ".rollRad");
    requireFinite(a.pitchRad, what + ".pitchRad");
    requireFinite(a.yawRad, what + ".yawRad");
    const sim::HeadingPitchRoll hpr{a.yawRad * kDegPerRad, a.pitchRad * kDegPerRad, a.rollRad * kDegPerRad};
    return sim::ecefFromBodyQuat(at, hpr);
}

glm::dquat checkedQuaternion(const Quaternion& q, const std::string& what) {
    requireFinite(q.w, what + ".w");
    requireFinite(q.x, what + ".x");
    requireFinite(q.y, what + ".y");
    requireFinite(q.z, what + ".z");
    const double n = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
    if (!(n > 1e-9)) throw Error(what + " has length " + fmt(n) + ": expected a non-zero quaternion");
    return glm::dquat(q.w / n, q.x / n, q.y / n, q.z / n);
}

scene::BodyPose bodyPose(const scene::SceneFrame& frame, const glm::dvec3& ecefM, const sim::Geodetic& at,
                         const glm::dquat& ecefFromBody) {
    scene::BodyPose p;
    p.ecefM = ecefM;
    p.geodetic = at;
    p.enuFromBody = glm::normalize(glm::quat_cast(frame.enuFromEcef) * ecefFromBody);
    return p;
}

scene::BodyPose bodyPose(const scene::SceneFrame& frame, const GeodeticPose& pose, const std::string& what) {
    const sim::Geodetic at = checkedGeodetic(pose.position, what + ".position");
    return bodyPose(frame, sim::ecefFromGeodetic(at), at, ecefFromBodyOf(at, pose.attitude, what + ".attitude"));
}

scene::BodyPose bodyPose(const scene::SceneFrame& frame, const EcefPose& pose, const std::string& what) {
    requireRange(pose.xM, -1e9, 1e9, what + ".xM");
    requireRange(pose.yM, -1e9, 1e9, what + ".yM");
    requireRange(pose.zM, -1e9, 1e9, what + ".zM");
    const glm::dvec3 ecef(pose.xM, pose.yM, pose.zM);
    const glm::dquat q = checkedQuaternion(pose.ecefFromBody, what + ".ecefFromBody");
    return bodyPose(frame, ecef, sim::geodeticFromEcef(ecef), q);
}

scene::Material checkedMaterial(const Material& m, const std::string& what) {
    requireRange(m.red, 0.0, 1.0, what + ".red");
    requireRange(m.green, 0.0, 1.0, what + ".green");
    requireRange(m.blue, 0.0, 1.0, what + ".blue");
    requireRange(m.ambient, 0.0, 1.0, what + ".ambient");
    requireRange(m.diffuse, 0.0, 1.0, what + ".diffuse");
    requireRange(m.specular, 0.0, 1.0, what + ".specular");
    requireFinite(m.shininess, what + ".shininess");
    if (!(m.shininess > 0.0f) || m.shininess > 10000.0f)
        throw Error(what + ".shininess = " + fmt(m.shininess) + ": expected a value in (0, 10000]");
    scene::Material out;
    out.colour = glm::vec3(m.red, m.green, m.blue);
    out.ambient = m.ambient;
    out.diffuse = m.diffuse;
    out.specular = m.specular;
    out.shininess = m.shininess;
    return out;
}

scene::TriangleMesh checkedMesh(const Mesh& m, const std::string& what) {
    if (m.positions.empty() || m.positions.size() % 3 != 0)
        throw Error(what + ": positions has " + std::to_string(m.positions.size()) +
                    " floats: expected a non-zero multiple of 3 (x, y, z per vertex)");
    if (m.indices.empty() || m.indices.size() % 3 != 0)
        throw Error(what + ": indices has " + std::to_string(m.indices.size()) +
                    " entries: expected a non-zero multiple of 3 (one triangle per 3)");
    if (!m.normals.empty() && m.normals.size() != m.positions.size())
        throw Error(what + ": normals has " + std::to_string(m.normals.size()) + " floats: expected none or " +
                    std::to_string(m.positions.size()) + " (one per position)");
    const std::size_t vertices = m.positions.size() / 3;
    scene::TriangleMesh mesh;
    mesh.name = what;
    for (std::size_t i = 0; i < vertices; ++i) {
        const glm::vec3 p(m.positions[3 * i], m.positions[3 * i + 1], m.positions[3 * i + 2]);
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
            throw Error(what + ": vertex " + std::to_string(i) + " is not finite");
        mesh.positions.push_back(p);
        if (!m.normals.empty()) {
            const glm::vec3 n(m.normals[3 * i], m.normals[3 * i + 1], m.normals[3 * i + 2]);
            const float len = glm::length(n);
            if (!std::isfinite(len) || !(len > 0.0f))
                throw Error(what + ": normal " + std::to_string(i) + " is zero or not finite");
            mesh.normals.push_back(n / len);
        }
    }
    for (std::size_t i = 0; i < m.indices.size(); ++i) {
        if (m.indices[i] >= vertices)
            throw Error(what + ": index " + std::to_string(i) + " is " + std::to_string(m.indices[i]) +
                        ": expected less than the vertex count " + std::to_string(vertices));
    }
    mesh.indices = m.indices;
    // Without normals, the same welded, crease-split normals as a mesh file gets.
    if (mesh.normals.empty()) mesh = scene::weldAndComputeNormals(mesh);
    if (mesh.indices.empty()) throw Error(what + ": every triangle is degenerate");
    return mesh;
}

sim::Instant instantOf(const UtcTime& u) {
    requireFinite(u.second, "UtcTime.second");
    return sim::Instant::fromUtc(u.year, u.month, u.day, u.hour, u.minute, u.second);
}

}  // namespace

// --- Scene::Impl ---------------------------------------------------------------------

void Scene::Impl::checkId(ObjectId id) const {
    if (id >= world.names().size())
        throw Error("object id " + std::to_string(id) + ": no such object (the scene has " +
                    std::to_string(world.names().size()) + ")");
}

void Scene::Impl::checkNewObject(const std::string& name, double scale) const {
    if (name.empty()) throw Error("addObject: expected a non-empty name");
    for (const std::string& n : world.names()) {
        if (n == name) throw Error("addObject \"" + name + "\": the scene already has an object of that name");
    }
    requireFinite(scale, "addObject \"" + name + "\": scale");
    if (!(scale > 0.0) || scale > 1e6)
        throw Error("addObject \"" + name + "\": scale = " + fmt(scale) + ": expected a value in (0, 1e6]");
}

// --- Scene ---------------------------------------------------------------------------

Scene::Scene(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

Scene::Scene(const SceneSettings& st) {
    impl_ = translateErrors([&] {
        scene::SceneConfig cfg;
        cfg.source = "<code>";
        cfg.origin = checkedGeodetic(st.origin, "SceneSettings.origin");
        cfg.time.startUtc = instantOf(st.time);
        cfg.sun.enabled = st.sun;
        cfg.ground.enabled = st.ground;
        requireRange(st.groundHeightM, -500.0, 9000.0, "SceneSettings.groundHeightM");
        requireRange(st.groundRed, 0.0, 1.0, "SceneSettings.groundRed");
        requireRange(st.groundGreen, 0.0, 1.0, "SceneSettings.groundGreen");
        requireRange(st.groundBlue, 0.0, 1.0, "SceneSettings.groundBlue");
        cfg.ground.heightM = st.groundHeightM;
        cfg.ground.colour = glm::dvec3(st.groundRed, st.groundGreen, st.groundBlue);
        // With no file objects World's camera sits on the origin's pose (level, facing
        // north); the cockpit offset lifts it 2 m (body z is down).
        cfg.camera.mode = scene::CameraMode::Cockpit;
        cfg.camera.cockpitOffsetBodyM = glm::dvec3(0.0, 0.0, -2.0);
        return std::make_unique<Impl>(cfg);
    });
}

Scene Scene::fromFile(const std::filesystem::path& tomlFile, const std::vector<std::string>& overrides) {
    return translateErrors([&] { return Scene(std::make_unique<Impl>(scene::loadSceneFile(tomlFile, overrides))); });
}

Scene Scene::fromToml(std::string_view text, const std::string& name, const std::filesystem::path& baseDir,
                      const std::vector<std::string>& overrides) {
    return translateErrors(
        [&] { return Scene(std::make_unique<Impl>(scene::parseSceneText(text, name, baseDir, overrides))); });
}

Scene::~Scene() = default;
Scene::Scene(Scene&&) noexcept = default;
Scene& Scene::operator=(Scene&&) noexcept = default;

ObjectId Scene::addObject(const std::string& name, const std::filesystem::path& meshFile, const Material& material,
                          double scale) {
    return translateErrors([&] {
        impl_->checkNewObject(name, scale);
        const scene::Material m = checkedMaterial(material, "addObject \"" + name + "\": material");
        return impl_->world.addObject(name, scene::loadMesh(meshFile), m, scale);
    });
}

ObjectId Scene::addObject(const std::string& name, const Mesh& mesh, const Material& material, double scale) {
    return translateErrors([&] {
        impl_->checkNewObject(name, scale);
        const scene::Material m = checkedMaterial(material, "addObject \"" + name + "\": material");
        return impl_->world.addObject(name, checkedMesh(mesh, "addObject \"" + name + "\": mesh"), m, scale);
    });
}

std::size_t Scene::objectCount() const {
    return impl_->world.names().size();
}

ObjectId Scene::findObject(std::string_view name) const {
    const std::vector<std::string>& names = impl_->world.names();
    for (std::size_t i = 0; i < names.size(); ++i) {
        if (names[i] == name) return static_cast<ObjectId>(i);
    }
    throw Error("findObject \"" + std::string(name) + "\": no object of that name");
}

const std::string& Scene::objectName(ObjectId id) const {
    impl_->checkId(id);
    return impl_->world.names()[id];
}

void Scene::setTimeUtc(const UtcTime& utc) {
    impl_->t = translateErrors([&] { return instantOf(utc); });
}

void Scene::setTimeUtc(std::string_view iso8601) {
    impl_->t = translateErrors([&] { return sim::Instant::parseIso8601(iso8601); });
}

std::string Scene::timeUtc() const {
    return impl_->t.toIso8601Utc(3);
}

// Both pose forms: checked and converted before anything changes.
template <class Pose>
void Scene::Impl::setPose(ObjectId id, const Pose& pose) {
    checkId(id);
    const scene::BodyPose p = translateErrors(
        [&] { return bodyPose(world.frame(), pose, "setPose \"" + world.names()[id] + "\""); });
    world.setPose(id, p);
}

void Scene::setPose(ObjectId id, const GeodeticPose& pose) {
    impl_->setPose(id, pose);
}
void Scene::setPose(ObjectId id, const EcefPose& pose) {
    impl_->setPose(id, pose);
}

void Scene::setVisible(ObjectId id, bool visible) {
    impl_->checkId(id);
    impl_->world.setHidden(id, !visible);
}

namespace {
scene::CameraPose cameraPose(const scene::SceneFrame& frame, const scene::BodyPose& body, double verticalFovDeg) {
    requireFinite(verticalFovDeg, "setCamera: verticalFovDeg");
    if (!(verticalFovDeg > 1.0 && verticalFovDeg < 170.0))
        throw Error("setCamera: verticalFovDeg = " + fmt(verticalFovDeg) + ": expected a value in (1, 170)");
    // A cockpit camera with no offset is exactly "looking along body x, roof up".
    scene::CameraPose c = scene::cockpitCamera(frame, body, glm::dvec3(0.0));
    c.verticalFovRad = verticalFovDeg / kDegPerRad;
    c.nearM = 0.5;
    return c;
}
}  // namespace

template <class Pose>
void Scene::Impl::setCamera(const Pose& pose, double verticalFovDeg) {
    const scene::SceneFrame& frame = world.frame();
    world.setFixedCamera(
        translateErrors([&] { return cameraPose(frame, bodyPose(frame, pose, "setCamera"), verticalFovDeg); }));
}

void Scene::setCamera(const GeodeticPose& pose, double verticalFovDeg) {
    impl_->setCamera(pose, verticalFovDeg);
}
void Scene::setCamera(const EcefPose& pose, double verticalFovDeg) {
    impl_->setCamera(pose, verticalFovDeg);
}

void Scene::useSceneCamera() {
    impl_->world.setFixedCamera(std::nullopt);
}

ViewerOptions Scene::viewerOptions() const {
    ViewerOptions o;
    o.width = impl_->world.config().output.width;
    o.height = impl_->world.config().output.height;
    o.budgetMs = impl_->world.config().frameBudgetMs;
    return o;
}

double Scene::sunAzimuthDeg() const {
    return sim::sunDirection(impl_->world.config().origin, impl_->t).azimuthDeg;
}
double Scene::sunElevationDeg() const {
    return sim::sunDirection(impl_->world.config().origin, impl_->t).elevationDeg;
}

}  // namespace skylit
