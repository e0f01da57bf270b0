// World: loads what a SceneConfig names, evaluates every object's motion per instant and
// runs the fixed steps. Each motion kind is one small class with a single at(t) returning
// the object's pose; the paths are closed-form functions of the distance flown, so an
// object's pose at t is the same whatever came before. What World carries from call to
// call is the chase camera's lag and its step counter, and what was set from outside
// (held poses, hidden flags, added objects, a fixed camera).
#include "scene/world.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <map>
#include <numbers>
#include <optional>

#include "base/check.h"
#include "base/error.h"
#include "scene/mesh_io.h"
#include "sim/trajectory.h"
#include "sim/trajectory_interp.h"

namespace skylit::scene {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kDegToRad = kPi / 180.0;

double lerp(double a, double b, double u) {
    return a + (b - a) * u;
}

// The pose of a body at ecefM whose attitude is `hpr` in its own NED frame.
BodyPose poseFromOwnNed(const SceneFrame& frame, const glm::dvec3& ecefM, const sim::Geodetic& at,
                        const sim::HeadingPitchRoll& hpr) {
    BodyPose p;
    p.ecefM = ecefM;
    p.geodetic = at;
    const glm::dquat ecefFromBody = sim::ecefFromBodyQuat(at, hpr);
    p.enuFromBody = glm::normalize(glm::quat_cast(frame.enuFromEcef) * ecefFromBody);
    return p;
}

// The largest distance of a vertex from the mesh's origin, in mesh units (0 for none).
double originRadius(const TriangleMesh& mesh) {
    double r = 0.0;
    for (const glm::vec3& p : mesh.positions) r = std::max(r, glm::length(glm::dvec3(p)));
    return r;
}

// The margin a ViewBound widens an object's position bound by (metres): twice its mesh's
// radius about the origin (`meshRadius`, mesh units: originRadius), times its scale.
double cullRadiusM(double meshRadius, double scale) {
    return 2.0 * meshRadius * std::fabs(scale);
}

// The frustum a ViewBound gives for one camera, in ECEF: whether a sphere lies wholly
// outside one of its four side planes (through the eye, at the half angles atan(tanX)
// and atan(tanY) from the axis) or behind its near plane, the test the renderer makes
// with its own sphere. The radius is widened by 1e-4 of the distance to the eye for the
// renderer's float view transform (relative error ~1e-7).
class ViewFrustum {
public:
    ViewFrustum(const SceneFrame& frame, const CameraPose& camera, const ViewBound& view)
        : eye_(camera.ecefM), nearM_(camera.nearM) {
        const glm::dmat3 ecefFromView = glm::transpose(frame.enuFromEcef) * camera.enuFromView;
        right_ = ecefFromView[0];
        up_ = ecefFromView[1];
        back_ = ecefFromView[2];
        const double tanY = std::tan(0.5 * camera.verticalFovRad), tanX = view.aspect * tanY;
        cy_ = 1.0 / std::sqrt(1.0 + tanY * tanY);
        sy_ = tanY * cy_;
        cx_ = 1.0 / std::sqrt(1.0 + tanX * tanX);
        sx_ = tanX * cx_;
    }
    bool outside(const glm::dvec3& centreEcefM, double radiusM) const {
        const glm::dvec3 v = centreEcefM - eye_;
        const double x = glm::dot(v, right_), y = glm::dot(v, up_), z = glm::dot(v, back_);
        const double r = radiusM + 1e-4 * glm::length(v);
        return (-z + r < nearM_) || (y * cy_ + z * sy_ > r) || (-y * cy_ + z * sy_ > r) || (x * cx_ + z * sx_ > r) ||
               (-x * cx_ + z * sx_ > r);
    }

private:
    glm::dvec3 eye_, right_{1.0, 0.0, 0.0}, up_{0.0, 1.0, 0.0}, back_{0.0, 0.0, 1.0};
    double nearM_, cy_ = 1.0, sy_ = 0.0, cx_ = 1.0, sx_ = 0.0;
};
}  // namespace

EnvironmentState environmentAt(const SceneConfig& config, const SceneFrame& frame, const glm::dvec3& eyeEcefM,
                               double texturePeriodM) {
    EnvironmentState e;
    e.enabled = config.sky.model == SkyConfig::Model::Preetham;
    if (!e.enabled) return e;
    const sim::Geodetic eye = sim::geodeticFromEcef(eyeEcefM);
    const double lat = eye.latDeg * std::numbers::pi / 180.0, lon = eye.lonDeg * std::numbers::pi / 180.0;
    const glm::dvec3 upEcef{std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon), std::sin(lat)};
    e.upEnu = glm::normalize(frame.enuFromEcef * upEcef);
    e.eyeHeightM = eye.heightM - config.ground.heightM;
    const double e2 = sim::kWgs84F * (2.0 - sim::kWgs84F);
    const double w = 1.0 - e2 * std::sin(lat) * std::sin(lat);
    const double meridional = sim::kWgs84A * (1.0 - e2) / (w * std::sqrt(w));
    const double normal = sim::kWgs84A / std::sqrt(w);
    e.groundRadiusM = std::sqrt(meridional * normal) + config.ground.heightM;
    const glm::dvec3 enu = frame.enuPointFromEcef(eyeEcefM);
    auto wrap = [&](double v) {
        const double r = std::fmod(v, texturePeriodM);
        return r < 0.0 ? r + texturePeriodM : r;
    };
    e.eyeTextureM = {wrap(enu.x), wrap(enu.y)};
    e.visibilityM = config.atmosphere.visibilityM;
    e.turbidity = config.atmosphere.turbidity;
    return e;
}

glm::dvec3 skyColourAt(const SkyConfig& sky, double e) {
    if (e >= sky.dayElevationDeg) return sky.day;
    if (e >= 0.0) return glm::mix(sky.twilight, sky.day, e / sky.dayElevationDeg);
    if (e > sky.nightElevationDeg) return glm::mix(sky.twilight, sky.night, e / sky.nightElevationDeg);
    return sky.night;
}

double ambientAt(const SkyConfig& sky, double e) {
    if (e >= 0.0) return sky.ambientDay;
    if (e > sky.nightElevationDeg) return lerp(sky.ambientDay, sky.ambientNight, e / sky.nightElevationDeg);
    return sky.ambientNight;
}

double sunLightFraction(double e) {
    return std::clamp(e / 2.0, 0.0, 1.0);
}

TriangleMesh makeGroundGrid(double halfSizeM, int cells) {
    SKYLIT_CHECK(cells >= 1 && halfSizeM > 0.0);
    TriangleMesh m;
    m.name = "ground";
    const int n = cells + 1;
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const double x = -halfSizeM + 2.0 * halfSizeM * i / cells;
            const double y = -halfSizeM + 2.0 * halfSizeM * j / cells;
            m.positions.emplace_back(static_cast<float>(x), static_cast<float>(y), 0.0f);
            m.normals.emplace_back(0.0f, 0.0f, 1.0f);
        }
    for (int j = 0; j < cells; ++j)
        for (int i = 0; i < cells; ++i) {
            const auto v = static_cast<std::uint32_t>(j * n + i);
            const auto up = static_cast<std::uint32_t>(n);
            m.indices.insert(m.indices.end(), {v, v + 1, v + 1 + up, v, v + 1 + up, v + up});
        }
    return m;
}

struct World::Motion {
    virtual ~Motion() = default;
    // nullopt: no state at t (a trajectory outside its span or in a gap).
    virtual std::optional<BodyPose> at(sim::Instant t, double sceneSeconds) const = 0;
    // The first state the motion has (a recording's first sample), for a camera whose
    // target has not appeared yet; nullopt for motions defined at every instant.
    virtual std::optional<BodyPose> first() const { return std::nullopt; }
    // A point within errorM of at()'s position, far cheaper to find; nullopt where the
    // motion has none (World::positionBound).
    virtual std::optional<World::PositionBound> bound(double /*sceneSeconds*/) const { return std::nullopt; }
};

namespace {

class StaticMotion final : public World::Motion {
public:
    StaticMotion(const SceneFrame& frame, const MotionConfig& m, const glm::dvec3& offsetEnuM) {
        const glm::dvec3 ecef = sim::ecefFromGeodetic(m.position) +
                                sim::ecefFromEnu(m.position.latDeg, m.position.lonDeg) * offsetEnuM;
        pose_ = poseFromOwnNed(frame, ecef, sim::geodeticFromEcef(ecef), m.attitude);
    }
    std::optional<BodyPose> at(sim::Instant, double) const override { return pose_; }
    std::optional<World::PositionBound> bound(double) const override { return World::PositionBound{pose_.ecefM, 0.0}; }

private:
    BodyPose pose_;
};

// A point on a path in the ENU frame at its centre: position (east, north), unit tangent
// and signed curvature (1/m, positive turning left, i.e. counter-clockwise from above).
struct PathPoint {
    double e, n, te, tn, curvature;
};

// What every copy of one scripted group shares, formed once when the World is built: the
// path's shape and speed, its centre and ENU frame there (the circle's frame), the scene's
// enuFromEcef as a quaternion, and the half angles of the attitude that do not change
// along the path (the pitch of a leg, the bank of each turn direction). Each is the value
// the per-instant formulas would form, so caching them changes no bit of a pose.
}  // namespace

struct World::ScriptedPath {
    MotionKind kind = MotionKind::Line;
    double radiusM = 1.0, speedMps = 0.0, altitudeM = 0.0, climbDeg = 0.0;
    double lineSin = 0.0, lineCos = 1.0;  // line: sin, cos of its heading
    double length = 1.0;                  // m, the path's length (its period in s)
    double tanClimb = 0.0;                // line: height gained per metre flown
    bool clockwise = false;
    glm::dvec3 centreGround{0.0};
    glm::dmat3 ecefFromCentreEnu{1.0};
    glm::dquat enuFromEcef{1.0, 0.0, 0.0, 0.0};  // the scene frame's, as a quaternion
    sim::HalfAngle pitch, rollLeft, rollRight, rollLevel;

    ScriptedPath(const SceneFrame& frame, const MotionConfig& m)
        : kind(m.kind),
          radiusM(m.radiusM),
          speedMps(m.speedMps),
          altitudeM(m.altitudeM),
          climbDeg(m.climbDeg),
          clockwise(m.clockwise) {
        const sim::Geodetic centre{m.centreLatDeg, m.centreLonDeg, 0.0};
        centreGround = sim::ecefFromGeodetic(centre);
        ecefFromCentreEnu = sim::ecefFromEnu(m.centreLatDeg, m.centreLonDeg);
        enuFromEcef = glm::quat_cast(frame.enuFromEcef);
        switch (m.kind) {
            case MotionKind::Circle: length = 2.0 * kPi * m.radiusM; break;
            case MotionKind::FigureEight: length = 4.0 * kPi * m.radiusM; break;
            default: length = m.lengthM; break;
        }
        if (m.kind == MotionKind::Line) {
            const double h = m.headingDeg * kDegToRad;
            lineSin = std::sin(h);
            lineCos = std::cos(h);
            tanClimb = std::tan(m.climbDeg * kDegToRad);
        }
        pitch = sim::halfAngle(m.climbDeg);
        rollLeft = sim::halfAngle(rollDegAt(1.0 / m.radiusM));
        rollRight = sim::halfAngle(rollDegAt(-1.0 / m.radiusM));
        rollLevel = sim::halfAngle(rollDegAt(0.0));
    }

    // Coordinated turn: bank so that lift balances gravity and the centripetal force; a
    // left turn (positive curvature) is a left wing down, negative roll.
    double rollDegAt(double curvature) const {
        return -std::atan(speedMps * speedMps * curvature / kStandardGravity) / kDegToRad;
    }

    PathPoint at(double s) const {
        const double r = radiusM;
        switch (kind) {
            case MotionKind::Circle: {
                if (!clockwise) {
                    const double a = s / r;
                    return {r * std::cos(a), r * std::sin(a), -std::sin(a), std::cos(a), 1.0 / r};
                }
                const double a = -s / r;
                return {r * std::cos(a), r * std::sin(a), std::sin(a), -std::cos(a), -1.0 / r};
            }
            case MotionKind::FigureEight: {
                // East circle counter-clockwise from the centre (its west point, heading
                // south), then the west circle clockwise from the centre (its east point,
                // also heading south): the tangent is continuous where they meet.
                const double half = 2.0 * kPi * r;
                if (s < half) {
                    const double a = kPi + s / r;
                    return {r + r * std::cos(a), r * std::sin(a), -std::sin(a), std::cos(a), 1.0 / r};
                }
                const double a = -(s - half) / r;
                return {-r + r * std::cos(a), r * std::sin(a), std::sin(a), -std::cos(a), -1.0 / r};
            }
            default: {
                const double d = s - 0.5 * length;
                return {d * lineSin, d * lineCos, lineSin, lineCos, 0.0};
            }
        }
    }
};

namespace {

// One copy on a scripted path: its offset and where on the path it starts.
class ScriptedMotion final : public World::Motion {
public:
    ScriptedMotion(const World::ScriptedPath& path, const MotionConfig& m, const glm::dvec3& offsetEnuM,
                   double phaseDeg)
        : path_(&path), offset_(offsetEnuM), startS_((m.phaseDeg + phaseDeg) / 360.0 * path.length) {}

    std::optional<BodyPose> at(sim::Instant, double sceneSeconds) const override {
        const World::ScriptedPath& path = *path_;
        const Placed placed = place(sceneSeconds);
        const PathPoint& p = placed.p;
        const double heightM = placed.heightM;
        const glm::dvec3& onPlane = placed.onPlane;
        sim::Geodetic g = sim::geodeticFromEcef(onPlane);
        g.heightM = heightM;
        glm::dmat3 ecefFromNed;
        const glm::dvec3 ecef = sim::ecefFromGeodetic(g, ecefFromNed);
        // Heading in the object's own NED frame, from the path's tangent.
        const glm::dvec3 tangentNed = glm::transpose(ecefFromNed) *
                                      (path.ecefFromCentreEnu * glm::dvec3(p.te, p.tn, 0.0));
        const double headingDeg = std::atan2(tangentNed.y, tangentNed.x) / kDegToRad;
        const sim::HalfAngle roll = p.curvature > 0.0   ? path.rollLeft
                                    : p.curvature < 0.0 ? path.rollRight
                                                        : path.rollLevel;
        const glm::dquat nedFromBody = sim::nedFromBodyQuat(sim::halfAngle(headingDeg), path.pitch, roll);
        BodyPose pose;
        pose.ecefM = ecef;
        pose.geodetic = g;
        pose.enuFromBody = glm::normalize(path.enuFromEcef * sim::ecefFromBodyQuat(ecefFromNed, nedFromBody));
        return pose;
    }

    // The position at() finds is onPlane + n * (heightM - hp), where n is the ellipsoid's
    // normal under onPlane and hp onPlane's height above it; this is onPlane + up * heightM
    // with up the normal at the path's centre. Their distance is at most
    // |n - up| |heightM| + |hp|. onPlane lies on the centre's tangent plane at distance d
    // from the centre's ground point, so the normals differ by an angle of at most about
    // d / M and hp is at most about d^2 / (2 M), M >= a (1 - e^2) = 6 335 439 m the
    // ellipsoid's least radius of curvature; the bound takes M = 6.3e6 m, a factor of 1.5
    // and 1 m over both for d up to 1000 km (beyond that, none is given).
    // tests/scene/test_world.cpp checks it against at() over such paths.
    std::optional<World::PositionBound> bound(double sceneSeconds) const override {
        const World::ScriptedPath& path = *path_;
        const Placed placed = place(sceneSeconds);
        // sqrt, not hypot (several times slower): a bound, and its margin covers the rounding.
        const double de = placed.p.e + offset_.x, dn = placed.p.n + offset_.y;
        const double d = std::sqrt(de * de + dn * dn);
        if (!(d <= 1e6)) return std::nullopt;
        constexpr double kLeastCurvatureRadiusM = 6.3e6;
        const double errorM = 1.5 * (std::fabs(placed.heightM) * d / kLeastCurvatureRadiusM +
                                     d * d / (2.0 * kLeastCurvatureRadiusM)) +
                              1.0;
        return World::PositionBound{placed.onPlane + path.ecefFromCentreEnu[2] * placed.heightM, errorM};
    }

private:
    // Where on the path the copy is at sceneSeconds: the path point, the height above the
    // ellipsoid, and the point laid out on the centre's tangent plane.
    struct Placed {
        PathPoint p;
        double heightM;
        glm::dvec3 onPlane;
    };
    Placed place(double sceneSeconds) const {
        const World::ScriptedPath& path = *path_;
        double s = std::fmod(startS_ + path.speedMps * sceneSeconds, path.length);
        if (s < 0.0) s += path.length;
        const PathPoint p = path.at(s);
        // Lay the point out on the centre's tangent plane, then put it back at the path's
        // altitude above the ellipsoid along its own normal: a plane 5 km out is 2 m high.
        double heightM = path.altitudeM + offset_.z;
        // A climbing leg passes its altitude at the centre (s = length / 2).
        if (path.tanClimb != 0.0) heightM += (s - 0.5 * path.length) * path.tanClimb;
        const glm::dvec3 onPlane = path.centreGround +
                                   path.ecefFromCentreEnu * glm::dvec3(p.e + offset_.x, p.n + offset_.y, 0.0);
        return {p, heightM, onPlane};
    }

    const World::ScriptedPath* path_;  // owned by the World
    glm::dvec3 offset_;
    double startS_ = 0.0;
};

class TrajectoryMotion final : public World::Motion {
public:
    TrajectoryMotion(const SceneFrame& frame, const sim::TrajectoryObject& object, sim::GapPolicy gaps,
                     std::int64_t recordingMinusSceneNs)
        : frame_(frame), interp_(object, gaps), shiftNs_(recordingMinusSceneNs) {}

    std::optional<BodyPose> at(sim::Instant t, double) const override {
        const auto s = interp_.at(t.plusNanoseconds(shiftNs_));
        if (!s) return std::nullopt;
        BodyPose p;
        p.ecefM = s->ecefM;
        p.geodetic = s->position;
        if (s->hasAttitude) {
            p.enuFromBody = glm::normalize(glm::quat_cast(frame_.enuFromEcef) * s->ecefFromBody);
        } else {
            // No attitude at all (a single fixed sample): level, heading along the track.
            const glm::dvec3 vNed = sim::nedFromEcef(s->position.latDeg, s->position.lonDeg) * s->ecefVelocityMps;
            sim::HeadingPitchRoll hpr;
            if (std::hypot(vNed.x, vNed.y) > 1e-3) hpr.headingDeg = std::atan2(vNed.y, vNed.x) / kDegToRad;
            p = poseFromOwnNed(frame_, s->ecefM, s->position, hpr);
        }
        return p;
    }

    std::optional<BodyPose> first() const override { return at(interp_.start().plusNanoseconds(-shiftNs_), 0.0); }

private:
    SceneFrame frame_;
    sim::TrajectoryInterpolator interp_;
    std::int64_t shiftNs_;
};

// An object added in code: no motion of its own, only the pose World::setPose holds.
class HeldOnlyMotion final : public World::Motion {
public:
    std::optional<BodyPose> at(sim::Instant, double) const override { return std::nullopt; }
};

}  // namespace

World::World(const SceneConfig& config)
    : config_(config), frame_(config.origin), meshes_(std::make_shared<MeshLibrary>()) {
    std::map<std::string, const TriangleMesh*> meshByPath;
    std::map<std::string, std::shared_ptr<sim::Trajectory>> recordings;
    std::vector<std::string> notDrawnNames;  // for the camera target's message
    // `who` names the object or rule in the message of a file that does not load.
    auto meshAt = [&](const std::filesystem::path& path, const std::string& who) {
        const std::string key = path.string();
        auto it = meshByPath.find(key);
        if (it != meshByPath.end()) return it->second;
        TriangleMesh mesh;
        try {
            mesh = loadMesh(path);
        } catch (const InputError& e) {
            throw InputError(config_.source, 0, 0, who + ": model: " + e.what());
        }
        meshes_->meshes.push_back(std::make_unique<TriangleMesh>(std::move(mesh)));
        assignMeshId(*meshes_->meshes.back());
        return meshByPath[key] = meshes_->meshes.back().get();
    };
    auto meshFor = [&](const ObjectConfig& o) { return meshAt(o.model, "object \"" + o.name + "\""); };
    std::map<const TriangleMesh*, double> radiusByMesh;  // each mesh's radius about its origin, once
    auto add = [&](const std::string& name, const ObjectConfig& o, std::unique_ptr<Motion> motion) {
        ObjectState s;
        s.id = static_cast<std::uint32_t>(names_.size());
        s.mesh = meshFor(o);
        s.material = o.material;
        s.scale = o.scale;
        auto r = radiusByMesh.find(s.mesh);
        if (r == radiusByMesh.end()) r = radiusByMesh.emplace(s.mesh, originRadius(*s.mesh)).first;
        names_.push_back(name);
        base_.push_back(s);
        cullRadiusM_.push_back(cullRadiusM(r->second, o.scale));
        held_.push_back(0);
        motions_.push_back(std::move(motion));
    };

    for (const ObjectConfig& o : config_.objects) {
        const MotionConfig& m = o.motion;
        if (m.kind == MotionKind::Trajectory) {
            auto& rec = recordings[m.file.string()];
            if (!rec) {
                try {
                    rec = std::make_shared<sim::Trajectory>(sim::loadTrajectory(m.file.string()));
                } catch (const InputError& e) {
                    throw InputError(config_.source, 0, 0, "object \"" + o.name + "\": trajectory: " + e.what());
                }
            }
            // One time shift for the whole recording keeps its objects in step.
            sim::Instant first = rec->objects.front().samples.front().t;
            for (const auto& ro : rec->objects) first = std::min(first, ro.samples.front().t);
            const std::int64_t shift = m.alignToSceneStart ? first.nanosecondsSince(config_.time.startUtc) : 0;
            const auto gaps = m.holdInGaps ? sim::GapPolicy::Hold : sim::GapPolicy::Hide;
            bool found = false;
            for (const auto& ro : rec->objects) {
                if (m.objectId != "*" && ro.id != m.objectId) continue;
                found = true;
                const std::string name = m.objectId == "*" ? o.name + "#" + ro.id : o.name;
                // The model table (model_map.h) picks the model by the recorded Type and
                // Name; what it does not draw is counted, not dropped unseen.
                const ModelRule* rule = chooseModelRule(config_.models, ro, rec->format);
                if (rule && !rule->drawn()) {
                    ++notDrawn_[rule->kind];
                    notDrawnNames.push_back(name);
                    continue;
                }
                ObjectConfig drawnAs = o;
                if (rule) {
                    const std::filesystem::path dir = config_.models.dir.empty() ? o.model.parent_path()
                                                                                 : config_.models.dir;
                    drawnAs.model = rule->builtin ? (dir / rule->model).lexically_normal() : rule->model;
                    drawnAs.scale = rule->scale;
                }
                if (config_.models.tint) {
                    if (const auto tint = acmiTint(ro.colour)) drawnAs.material.colour = *tint;
                }
                ++drawnAs_[rule ? rule->kind : o.model.stem().string()];
                add(name, drawnAs, std::make_unique<TrajectoryMotion>(frame_, ro, gaps, shift));
            }
            if (!found) {
                std::string ids;
                for (std::size_t i = 0; i < rec->objects.size() && i < 20; ++i)
                    ids += (i ? ", " : "") + rec->objects[i].id;
                throw InputError(config_.source, 0, 0,
                                 "object \"" + o.name + "\": the recording " + m.file.string() + " has no object \"" +
                                     m.objectId + "\"; expected one of " + ids);
            }
            continue;
        }
        for (int k = 0; k < o.count; ++k) {
            const glm::dvec3 offset = o.offsetEnuM + static_cast<double>(k) * o.offsetStepEnuM;
            std::unique_ptr<Motion> motion;
            if (m.kind == MotionKind::Static) {
                motion = std::make_unique<StaticMotion>(frame_, m, offset);
            } else {
                if (k == 0) paths_.push_back(std::make_unique<ScriptedPath>(frame_, m));
                motion = std::make_unique<ScriptedMotion>(*paths_.back(), m, offset, k * o.phaseStepDeg);
            }
            add(o.count > 1 ? o.name + "#" + std::to_string(k) : o.name, o, std::move(motion));
        }
    }

    // The CIGI rules' models, loaded now so that a host's entity types switch meshes
    // without reading a file in the frame loop.
    ruleMeshes_.assign(config_.models.rules.size(), nullptr);
    for (std::size_t i = 0; i < config_.models.rules.size(); ++i) {
        const ModelRule& r = config_.models.rules[i];
        if (r.forCigi() && r.drawn()) ruleMeshes_[i] = meshAt(r.model, "models.map rule at " + r.where);
    }

    // The camera target: a name, or name#k / name#id; a bare name of copies means copy 0;
    // none given, the first object. A scene without objects has none: objects added in
    // code later do not capture the camera.
    const std::string& target = config_.camera.target;
    bool found = target.empty();
    if (found && !names_.empty()) cameraTarget_ = 0;
    for (std::size_t i = 0; i < names_.size() && !found; ++i) {
        if (names_[i] == target || names_[i] == target + "#0") {
            cameraTarget_ = static_cast<std::uint32_t>(i);
            found = true;
        }
    }
    if (!found) {
        const bool hidden = std::find(notDrawnNames.begin(), notDrawnNames.end(), target) != notDrawnNames.end();
        throw InputError(config_.source, 0, 0,
                         "camera.target: no object \"" + target + "\"" +
                             (hidden ? std::string(": the model table does not draw it (a navaid or aerodrome); "
                                                   "expected an object that is drawn")
                                     : std::string(" (a recorded id must be one of the recording's)")));
    }
    camera_ = CameraRig(config_.camera);

    if (config_.ground.enabled) {
        meshes_->meshes.push_back(std::make_unique<TriangleMesh>(makeGroundGrid(config_.ground.halfSizeM, 32)));
        assignMeshId(*meshes_->meshes.back());
        ground_.id = static_cast<std::uint32_t>(names_.size());
        ground_.mesh = meshes_->meshes.back().get();
        ground_.material.colour = glm::vec3(config_.ground.colour);
        ground_.material.ambient = 0.3f;
        ground_.material.diffuse = 0.7f;
        ground_.material.specular = 0.0f;
        ground_.material.shininess = 1.0f;
        const sim::Geodetic at{config_.origin.latDeg, config_.origin.lonDeg, config_.ground.heightM};
        ground_.pose.ecefM = sim::ecefFromGeodetic(at);
        ground_.pose.geodetic = at;
        // The mesh is in ENU axes; the body frame here is the scene ENU frame itself.
        ground_.pose.enuFromBody = glm::dquat(1.0, 0.0, 0.0, 0.0);
    }
}

World::~World() = default;

std::string World::modelSummary() const {
    std::string out;
    for (const auto& [kind, n] : drawnAs_) out += (out.empty() ? "" : ", ") + std::to_string(n) + " " + kind;
    if (out.empty()) return out;
    out = "recorded objects drawn as: " + out;
    std::size_t hidden = 0;
    std::string kinds;
    for (const auto& [kind, n] : notDrawn_) {
        hidden += n;
        kinds += (kinds.empty() ? "" : ", ") + std::to_string(n) + " " + kind;
    }
    if (hidden) out += "; " + std::to_string(hidden) + " objects not drawn: " + kinds;
    return out;
}

sim::Instant World::instantOfFrame(std::int64_t frame) const {
    return config_.time.startUtc.plusSeconds(static_cast<double>(frame) / config_.output.frameRateHz *
                                             config_.time.rate);
}

double World::stepOffsetS(std::int64_t k) const {
    return static_cast<double>(k) / config_.time.stepHz * config_.time.rate;
}

sim::Instant World::instantOfStep(std::int64_t k) const {
    return config_.time.startUtc.plusSeconds(stepOffsetS(k));
}

std::optional<std::int64_t> World::lastStepAtOrBefore(sim::Instant t) const {
    const double estimate = t.secondsSince(config_.time.startUtc) / config_.time.rate * config_.time.stepHz;
    // Beyond 2^52 steps a double no longer tells neighbouring steps apart (and the cast
    // below would overflow): such steps are well under a nanosecond of sim time apart, so
    // none is taken and the camera moves on the frames' own updates.
    if (!(std::fabs(estimate) < 0x1p52)) return std::nullopt;
    // The estimate is off by one at most, and only where t lies within rounding of a step;
    // the exact comparisons of instants settle it. A step past the end of the Instant
    // range (a run ending in 2100) counts as after t.
    const auto after = [&](std::int64_t k) {
        const auto tk = config_.time.startUtc.tryPlusSeconds(stepOffsetS(k));
        return !tk || tk->nanosecondsSince(t) > 0;
    };
    auto k = static_cast<std::int64_t>(std::floor(estimate));
    for (int i = 0; i < 4 && !after(k + 1); ++i) ++k;
    for (int i = 0; i < 4 && after(k); ++i) --k;
    return k;
}

void World::setPose(std::uint32_t id, const BodyPose& pose) {
    SKYLIT_CHECK(id < held_.size());
    held_[id] = static_cast<std::uint8_t>(held_[id] | kHeldPosed);
    heldPoses_[id] = pose;
}

std::size_t World::cigiRuleOf(std::uint16_t entityType) const {
    const std::optional<std::size_t> rule = chooseCigiModelRule(config_.models, entityType);
    return rule ? *rule : kOwnModel;
}

const TriangleMesh* World::ruleMesh(std::size_t rule) const {
    return rule < ruleMeshes_.size() ? ruleMeshes_[rule] : nullptr;
}

void World::setModelRule(std::uint32_t id, std::size_t rule) {
    SKYLIT_CHECK(id < held_.size());
    SKYLIT_CHECK(rule == kOwnModel || (rule < config_.models.rules.size() && config_.models.rules[rule].forCigi()));
    // The own model is kept at the first switch (the one allocation), and put back from there.
    const auto own = ownModels_.try_emplace(id, OwnModel{base_[id].mesh, base_[id].scale}).first;
    std::uint8_t h = static_cast<std::uint8_t>(held_[id] & ~kHeldNoModel);
    if (rule == kOwnModel) {
        base_[id].mesh = own->second.mesh;
        base_[id].scale = own->second.scale;
    } else if (const TriangleMesh* mesh = ruleMeshes_[rule]) {
        base_[id].mesh = mesh;
        base_[id].scale = config_.models.rules[rule].scale;
    } else {
        h = static_cast<std::uint8_t>(h | kHeldNoModel);  // draw = false: the mesh stays, unused
    }
    held_[id] = h;
    // The pre-cull's margin follows the mesh (a switch is rare: one pass over its vertices).
    cullRadiusM_[id] = cullRadiusM(originRadius(*base_[id].mesh), base_[id].scale);
}

void World::setHidden(std::uint32_t id, bool hidden) {
    SKYLIT_CHECK(id < held_.size());
    held_[id] = static_cast<std::uint8_t>(hidden ? held_[id] | kHeldHidden : held_[id] & ~kHeldHidden);
}

std::uint32_t World::addObject(const std::string& name, TriangleMesh mesh, const Material& material, double scale) {
    meshes_->meshes.push_back(std::make_unique<TriangleMesh>(std::move(mesh)));
    assignMeshId(*meshes_->meshes.back());
    ObjectState s;
    s.id = static_cast<std::uint32_t>(names_.size());
    s.mesh = meshes_->meshes.back().get();
    s.material = material;
    s.scale = scale;
    names_.push_back(name);
    base_.push_back(s);
    cullRadiusM_.push_back(cullRadiusM(originRadius(*s.mesh), scale));
    held_.push_back(0);
    motions_.push_back(std::make_unique<HeldOnlyMotion>());
    if (ground_.mesh) ground_.id = static_cast<std::uint32_t>(names_.size());
    return s.id;
}

void World::setCameraConfig(const CameraConfig& camera) {
    camera_ = CameraRig(camera);
}

void World::setFixedCamera(const std::optional<CameraPose>& pose) {
    fixedCamera_ = pose;
}

void World::setChannelViews(std::vector<ChannelView> views) {
    std::sort(views.begin(), views.end(), [](const ChannelView& a, const ChannelView& b) { return a.id < b.id; });
    channelViews_ = std::move(views);
}

CameraPose World::advanceCamera(double sceneSeconds, const ObjectState* target) {
    // While the target is hidden (a recorded gap) the camera stays on its last pose; before
    // it was ever seen, where it will first appear (a recording that starts after the
    // scene: the camera waits there, not on the origin hundreds of km away), and for a
    // target with no state at all, on the scene origin, level and facing north.
    if (target && target->visible) {
        lastTargetPose_ = target->pose;
    } else if (!lastTargetPose_ && target && target->id < motions_.size()) {
        lastTargetPose_ = motions_[target->id]->first();
    }
    if (!lastTargetPose_) {
        BodyPose origin;
        origin.ecefM = frame_.originEcefM;
        origin.geodetic = frame_.origin;
        origin.enuFromBody = glm::quat_cast(frame_.enuFromLocalEnu(frame_.origin.latDeg, frame_.origin.lonDeg) *
                                            sim::enuFromNed());
        lastTargetPose_ = origin;
    }
    return camera_.update(frame_, sceneSeconds, *lastTargetPose_);
}

ObjectState World::objectAt(std::size_t i, sim::Instant t, double sceneSeconds, bool drawn) const {
    ObjectState o = base_[i];
    const std::uint8_t h = held_[i];
    if (h & kHeldPosed) o.pose = heldPoses_.at(static_cast<std::uint32_t>(i));
    else if (auto p = motions_[i]->at(t, sceneSeconds)) o.pose = *p;
    else o.visible = false;
    // Hiding stops the drawing, not the motion: a camera follows a hidden target (a
    // cockpit view with the own aircraft hidden).
    if (drawn && (h & kHeldUndrawn)) o.visible = false;
    return o;
}

void World::stepCamera(sim::Instant t) {
    const double sceneSeconds = t.secondsSince(config_.time.startUtc);
    if (cameraTarget_ >= base_.size()) {
        advanceCamera(sceneSeconds, nullptr);
        return;
    }
    const ObjectState target = objectAt(cameraTarget_, t, sceneSeconds, false);
    advanceCamera(sceneSeconds, &target);
}

void World::runStepsBefore(sim::Instant t) {
    if (!(config_.time.rate > 0.0)) return;  // the clock stands still: every step is on t
    const std::optional<std::int64_t> dueStep = lastStepAtOrBefore(t);
    if (!dueStep) return;
    const std::int64_t due = *dueStep;
    const auto maxSteps = static_cast<std::int64_t>(kMaxCatchUpVirtualS * config_.time.stepHz);
    // nextStep_ - 1 is the last step taken (-1 before any: the first call from the start
    // is no jump).
    if (due < nextStep_ - 1 || due - nextStep_ >= maxSteps) nextStep_ = due;
    for (; nextStep_ <= due; ++nextStep_) {
        const sim::Instant tk = instantOfStep(nextStep_);
        // A step on t itself is the camera update at t that follows (advanceTo, snapshot).
        if (tk.nanosecondsSince(t) != 0) {
            stepCamera(tk);
            ++stepsTaken_;
        }
    }
}

void World::advanceTo(sim::Instant t) {
    runStepsBefore(t);
    stepCamera(t);
}

std::optional<World::PositionBound> World::positionBound(std::uint32_t id, sim::Instant t) const {
    SKYLIT_CHECK(id < base_.size());
    return boundAt(id, t.secondsSince(config_.time.startUtc));
}

std::optional<World::PositionBound> World::boundAt(std::size_t i, double sceneSeconds) const {
    if (held_[i] & kHeldPosed) return std::nullopt;  // a held pose replaces the motion
    return motions_[i]->bound(sceneSeconds);
}

Snapshot World::snapshot(sim::Instant t, const ParallelFor& parallel, const ViewBound* view) {
    runStepsBefore(t);
    Snapshot s;
    s.t = t;
    s.sceneSeconds = t.secondsSince(config_.time.startUtc);
    s.frame = frame_;
    s.meshes = meshes_;
    const std::size_t n = base_.size();

    // The camera first, so that a ViewBound can be applied to the objects. The target's
    // pose is a function of t alone (the posing loop below finds the same), and a hidden
    // target is followed all the same. A World may have no objects (a scene built in code
    // through the library API adds its own): then the camera stays on the origin.
    if (cameraTarget_ < n) {
        const ObjectState target = objectAt(cameraTarget_, t, s.sceneSeconds, false);
        s.camera = advanceCamera(s.sceneSeconds, &target);
    } else {
        s.camera = advanceCamera(s.sceneSeconds, nullptr);
    }
    if (fixedCamera_) s.camera = *fixedCamera_;

    std::optional<ViewFrustum> frustum;
    if (view) frustum.emplace(frame_, s.camera, *view);
    auto pose = [&](std::size_t i) {
        if (frustum && i != cameraTarget_) {
            const std::optional<PositionBound> b = boundAt(i, s.sceneSeconds);
            if (b && frustum->outside(b->ecefM, cullRadiusM_[i] + b->errorM)) {
                ObjectState o = base_[i];
                o.visible = false;
                o.posed = false;
                return o;
            }
        }
        return objectAt(i, t, s.sceneSeconds);
    };
    // Objects per chunk: a scripted pose costs about 0.5 us, so a chunk is tens of us,
    // well above the cost of handing it out.
    constexpr std::size_t kChunk = 64;
    if (parallel && n > kChunk) {
        // A recycled list of the same size is written over in place: no serial pass
        // constructs 10^5 objects (and touches their fresh pages) before the parallel one.
        s.objects = std::move(spare_);
        s.objects.resize(n);
        std::atomic<std::size_t> unposed{0};
        parallel(static_cast<int>((n + kChunk - 1) / kChunk), [&](int c) {
            const std::size_t begin = static_cast<std::size_t>(c) * kChunk;
            std::size_t k = 0;
            for (std::size_t i = begin; i < std::min(n, begin + kChunk); ++i) {
                s.objects[i] = pose(i);
                k += s.objects[i].posed ? 0 : 1;
            }
            unposed.fetch_add(k, std::memory_order_relaxed);
        });
        s.objectsUnposed = unposed.load();
    } else {
        s.objects.reserve(n);
        for (std::size_t i = 0; i < n; ++i) {
            s.objects.push_back(pose(i));
            s.objectsUnposed += s.objects.back().posed ? 0 : 1;
        }
    }

    s.sun = sun_.direction(config_.origin, sunInstant_ ? *sunInstant_ : t);
    const double elevation = s.sun.elevationDeg;
    s.skyColour = skyColourAt(config_.sky, elevation);
    s.ambient = ambientAt(config_.sky, elevation);
    const double fraction = config_.sun.enabled ? sunLightFraction(elevation) : 0.0;
    if (fraction > 0.0) {
        s.lights.push_back({s.sun.enu, config_.sun.colour, config_.sun.intensity * fraction});
    }
    for (const LightConfig& l : config_.lights) s.lights.push_back({l.towardLightEnu, l.colour, l.intensity});
    s.groundVisible = config_.ground.enabled;
    s.ground = ground_;
    // The ground sphere and haze around an eye, with the host's visibility where one is set.
    const auto environmentAround = [&](const glm::dvec3& eyeEcefM) {
        EnvironmentState e = environmentAt(config_, frame_, eyeEcefM, kGroundTexturePeriodM);
        if (visibilityM_) e.visibilityM = *visibilityM_;
        return e;
    };
    s.environment = environmentAround(s.camera.ecefM);
    s.channelViews = channelViews_;
    for (ChannelView& v : s.channelViews)
        if (v.camera) v.environment = environmentAround(v.camera->ecefM);
    return s;
}

void World::recycle(Snapshot&& snapshot) {
    // Its size is kept: the next snapshot of as many objects writes over every element.
    spare_ = std::move(snapshot.objects);
}

void World::setVisibility(const std::optional<double>& visibilityM) {
    SKYLIT_CHECK(!visibilityM || *visibilityM == 0.0 || (*visibilityM >= 100.0 && *visibilityM <= 1e6));
    visibilityM_ = visibilityM;
}

}  // namespace skylit::scene
