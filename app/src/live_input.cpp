// Live native-FDM input for the app: the poses of `skylit run --listen` objects and the
// `skylit listen` recorder (app/live_input.h).
#include "app/live_input.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <set>

#include "app/trajectory_csv.h"
#include "base/error.h"
#include "scene/world.h"
#include "sim/cigi_listener.h"
#include "sim/geodesy.h"

namespace skylit::app {

namespace {

constexpr double kDegPerRad = 180.0 / 3.14159265358979323846;
constexpr double kRadPerDeg = 3.14159265358979323846 / 180.0;

volatile std::sig_atomic_t gInterrupted = 0;
extern "C" void onInterrupt(int) {
    gInterrupted = 1;
}

// The CSV being written: OUT.tmp, renamed over OUT when closed without error.
class CsvOut {
public:
    explicit CsvOut(const std::filesystem::path& out) : out_(out), tmp_(out.string() + ".tmp") {
        f_ = std::fopen(tmp_.c_str(), "w");
        if (!f_) throw InputError("--out " + out_.string() + ": cannot be written");
    }
    ~CsvOut() {
        if (!f_) return;
        std::fclose(f_);
        std::error_code ec;
        std::filesystem::remove(tmp_, ec);
    }
    CsvOut(const CsvOut&) = delete;
    CsvOut& operator=(const CsvOut&) = delete;
    std::FILE* file() const { return f_; }
    void commit() {
        const bool ok = std::fflush(f_) == 0 && !std::ferror(f_);
        std::fclose(f_);
        f_ = nullptr;
        std::error_code ec;
        if (!ok) {
            std::filesystem::remove(tmp_, ec);
            throw std::runtime_error("--out " + out_.string() + ": writing failed");
        }
        std::filesystem::rename(tmp_, out_, ec);
        if (ec) throw std::runtime_error("--out " + out_.string() + ": cannot rename into place: " + ec.message());
    }

private:
    std::filesystem::path out_, tmp_;
    std::FILE* f_ = nullptr;
};

}  // namespace

sim::Instant instantFromUnixNs(std::int64_t unixNs) {
    std::int64_t s = unixNs / 1'000'000'000, ns = unixNs % 1'000'000'000;
    if (ns < 0) {
        ns += 1'000'000'000;
        --s;
    }
    return sim::Instant::fromUnixSeconds(static_cast<double>(s)).plusNanoseconds(ns);
}

sim::TrajectoryState trajectoryStateFromLivePacket(const sim::LivePacket& p) {
    sim::TrajectoryState st;
    st.t = instantFromUnixNs(p.receiveNs);
    st.position = {p.packet.latitude * kDegPerRad, p.packet.longitude * kDegPerRad, p.packet.altitude};
    st.altRef = sim::AltitudeRef::Msl;
    st.ecefM = p.ecefM;
    st.ecefVelocityMps = p.ecefVelocityMps;
    st.hasAttitude = true;
    st.ecefFromBody = p.ecefFromBody.w < 0 ? -p.ecefFromBody : p.ecefFromBody;
    st.nedFromBodyHpr = sim::headingPitchRollFromEcefFromBody(st.position, st.ecefFromBody);
    return st;
}

scene::BodyPose bodyPoseFromLivePose(const scene::SceneFrame& frame, const sim::LivePose& pose) {
    scene::BodyPose b;
    b.ecefM = pose.ecefM;
    b.geodetic = pose.position;
    b.enuFromBody = glm::normalize(glm::quat_cast(frame.enuFromEcef) * pose.ecefFromBody);
    return b;
}

scene::BodyPose bodyPoseFromEntityPose(const scene::SceneFrame& frame, const sim::cigi::EntityPose& pose) {
    scene::BodyPose b;
    b.ecefM = pose.ecefM;
    b.geodetic = pose.position;
    b.enuFromBody = glm::normalize(glm::quat_cast(frame.enuFromEcef) * pose.ecefFromBody);
    return b;
}

LiveInputs::LiveInputs(const std::vector<std::string>& specs, sim::LivePoseOptions options) {
    std::vector<std::uint16_t> ports;
    for (const auto& spec : specs) {
        const bool cigi = spec.rfind("cigi:", 0) == 0;
        const sim::cigi::Endpoint cep = cigi ? sim::cigi::parseSpec(spec) : sim::cigi::Endpoint{};
        const sim::NetFdmEndpoint ep = cigi ? sim::NetFdmEndpoint{} : sim::parseNetFdmSpec(spec);
        const std::uint16_t port = cigi ? cep.port : ep.port;
        if (port != 0 && std::find(ports.begin(), ports.end(), port) != ports.end())
            throw InputError("--listen " + spec + ": port " + std::to_string(port) +
                             " is given twice; expected one port per stream");
        ports.push_back(port);
        if (cigi) {
            sim::cigi::SessionOptions so;
            so.renderDelayNs = options.renderDelayNs;
            so.maxExtrapolationNs = options.maxExtrapolationNs;
            Cigi c;
            c.listener = std::make_unique<sim::cigi::Listener>(cep, so);
            c.cameraView = cep.view;
            c.sync = cep.sync;
            cigi_.push_back(std::move(c));
        } else {
            listeners_.push_back(std::make_unique<sim::NetFdmListener>(ep, options));
        }
    }
    nextCigiObject_ = static_cast<std::uint32_t>(listeners_.size());
}

std::optional<std::uint32_t> LiveInputs::objectOfEntity(std::size_t cigiIndex, std::uint16_t entityId) const {
    const auto& m = cigi_.at(cigiIndex).objectOf;
    const auto it = m.find(entityId);
    if (it == m.end()) return std::nullopt;
    return it->second.object;
}

void LiveInputs::apply(scene::World& world, std::int64_t nowNs) {
    if (objectNames_.empty()) objectNames_ = world.names();
    if (listeners_.size() > world.names().size())
        throw InputError("--listen: " + std::to_string(listeners_.size()) + " streams but the scene has " +
                         std::to_string(world.names().size()) +
                         " objects; expected at most one --listen per object (mapped in order)");
    for (std::size_t i = 0; i < listeners_.size(); ++i) {
        listeners_[i]->poll();
        const auto pose = listeners_[i]->sample(nowNs);
        if (!pose) continue;  // nothing received yet: the object keeps its scripted pose
        // A held pose (World::setPose): the camera's fixed steps follow it like any motion.
        world.setPose(static_cast<std::uint32_t>(i), bodyPoseFromLivePose(world.frame(), *pose));
    }
    const auto objects = static_cast<std::uint32_t>(world.names().size());
    if (!cigi_.empty() && freeCigiObjects_.capacity() < objects) {
        freeCigiObjects_.reserve(objects);  // once: giving objects back never allocates
        ruleKinds_.clear();
        for (const scene::ModelRule& r : world.config().models.rules) ruleKinds_.push_back(r.kind);
    }
    for (Cigi& c : cigi_) {
        c.listener->poll();
        c.listener->sendStartOfFrame(nowNs);  // one IG frame per rendered frame
        // Synchronous: the newest host frame's own state (its knots, no render delay);
        // else the instant the render delay behind the wall clock.
        sim::cigi::Session& session = c.listener->session();
        const std::int64_t sampleNs = c.sync ? session.newestFrameRenderNs().value_or(nowNs) : nowNs;
        session.sample(sampleNs, c.poses);
        const std::vector<sim::cigi::EntityPose>& poses = c.poses;
        c.shownHostFrame = -1;
        if (const auto shown = session.hostFrameShownAt(sampleNs)) c.shownHostFrame = *shown;
        c.hostFramesAtLastDraw = session.stats().hostFrames;
        applyCigiEntities(c, world, poses, objects);
        applyCigiEnvironment(c, world, nowNs);
        applyCigiView(c, world, poses);
    }
}

std::optional<std::uint32_t> LiveInputs::takeCigiObject(std::uint32_t objects) {
    if (!freeCigiObjects_.empty()) {
        const std::uint32_t o = freeCigiObjects_.back();
        freeCigiObjects_.pop_back();
        return o;
    }
    if (nextCigiObject_ >= objects) return std::nullopt;
    return nextCigiObject_++;
}

void LiveInputs::applyCigiEntities(Cigi& c, scene::World& world, const std::vector<sim::cigi::EntityPose>& poses,
                                   std::uint32_t objects) {
    const sim::cigi::Session& session = c.listener->session();
    // Entities the session no longer has (Destroyed, a reset, a host restart) give their
    // objects back, before any new entity of this frame takes one: a destroy and a create
    // in one host frame reuse the object at once.
    for (auto it = c.objectOf.begin(); it != c.objectOf.end();) {
        if (session.hasEntity(it->first)) {
            ++it;
            continue;
        }
        const std::uint32_t o = it->second.object;
        world.setHidden(o, true);
        // Kept highest first, so that the back is the lowest (capacity reserved in apply).
        freeCigiObjects_.insert(std::lower_bound(freeCigiObjects_.begin(), freeCigiObjects_.end(), o,
                                                 [](std::uint32_t a, std::uint32_t b) { return a > b; }),
                                o);
        ++c.released;
        it = c.objectOf.erase(it);
    }
    // The poses and the map are both in id order: one walk finds the entities drawn this
    // frame and those kept but not drawn (Inactive, a broken attach chain), which are hidden.
    auto m = c.objectOf.begin();
    for (const sim::cigi::EntityPose& pose : poses) {
        for (; m != c.objectOf.end() && m->first < pose.entityId; ++m) world.setHidden(m->second.object, true);
        Drive* d = nullptr;
        if (m != c.objectOf.end() && m->first == pose.entityId) {
            d = &m->second;
            ++m;
        } else if (const auto o = takeCigiObject(objects)) {
            d = &c.objectOf.emplace_hint(m, pose.entityId, Drive{*o})->second;  // m stays the next id's
            c.waiting[pose.entityId] = false;
        } else {
            ++c.unmapped;
            if (!c.waiting[pose.entityId]) {
                c.waiting[pose.entityId] = true;
                ++c.unmappedEntities;
            }
            continue;
        }
        if (!d->typed || d->type != pose.entityType) {
            if (d->typed) ++c.typeChanges;
            d->type = pose.entityType;
            d->rule = world.cigiRuleOf(pose.entityType);
            d->typed = true;
            world.setModelRule(d->object, d->rule);
        }
        world.setHidden(d->object, false);
        world.setPose(d->object, bodyPoseFromEntityPose(world.frame(), pose));
    }
    for (; m != c.objectOf.end(); ++m) world.setHidden(m->second.object, true);
}

void LiveInputs::applyCigiEnvironment(Cigi& c, scene::World& world, std::int64_t nowNs) {
    const sim::cigi::Session& session = c.listener->session();
    if (const auto& sky = session.celestial()) {
        const auto same = [](const sim::cigi::CelestialSphereControl& a, const sim::cigi::CelestialSphereControl& b) {
            return a.hour == b.hour && a.minute == b.minute && a.dateValid == b.dateValid &&
                   (!a.dateValid || (a.year == b.year && a.month == b.month && a.day == b.day));
        };
        if (!c.celestial || !same(*c.celestial, *sky)) {
            c.celestial = *sky;
            c.celestialSinceNs = nowNs;
        }
        // Without a valid date the host gives the time of day only: today's date on the
        // wall clock (UTC) carries it.
        int year = c.celestial->year, month = c.celestial->month, day = c.celestial->day;
        if (!c.celestial->dateValid)
            sim::civilFromDays(sim::daysFromCivil(1970, 1, 1) + nowNs / (86'400LL * 1'000'000'000LL), year, month, day);
        // A date the calendar does not have (the codec checks day <= 31 only: June 31) or
        // outside the sun's validated years 1950..2100 (sim/time.h) is refused and counted,
        // and the sun goes back to where the frame's clock puts it: a host's bad packet must
        // not end the run.
        std::optional<sim::Instant> at;
        try {
            at = sim::Instant::fromUtc(year, month, day, c.celestial->hour, c.celestial->minute, 0.0)
                     .plusNanoseconds(nowNs - c.celestialSinceNs);
        } catch (const InputError&) {
            ++c.celestialRefused;
        }
        world.setSunInstant(at);
    }
    if (const auto& air = session.atmosphere()) {
        // CIGI's visibility is the meteorological range in metres; skylit's haze takes 100 m
        // to 1e6 m (0 there means no haze, which a host's 0 m fog is not).
        world.setVisibility(std::clamp(static_cast<double>(air->visibilityM), 100.0, 1e6));
    }
}

namespace {

// The eye of a View Control on its entity's pose: at the body-frame offsets (x forward, y
// right, z down, metres), looking along the entity's axes turned by the view's yaw, pitch
// and roll (degrees; each only when enabled). Double throughout; the camera's view axes
// (x right, y up, z backward) in scene ENU.
scene::CameraPose cameraOfView(const scene::World& world, const sim::cigi::ViewControl& control,
                               const sim::cigi::EntityPose& entity) {
    const glm::dvec3 offsetBody(control.xEnabled ? control.xM : 0.0f, control.yEnabled ? control.yM : 0.0f,
                                control.zEnabled ? control.zM : 0.0f);
    const glm::dquat ecefFromEye =
        entity.ecefFromBody * sim::nedFromBodyQuat(sim::HeadingPitchRoll{control.yawEnabled ? control.yawDeg : 0.0,
                                                                         control.pitchEnabled ? control.pitchDeg : 0.0,
                                                                         control.rollEnabled ? control.rollDeg : 0.0});
    scene::CameraPose cam;
    cam.ecefM = entity.ecefM + glm::mat3_cast(entity.ecefFromBody) * offsetBody;
    const glm::dmat3 enuFromEye = world.frame().enuFromEcef * glm::mat3_cast(ecefFromEye);
    cam.enuFromView = glm::dmat3(enuFromEye[1], -enuFromEye[2], -enuFromEye[0]);
    cam.verticalFovRad = world.cameraConfig().verticalFovDeg * kRadPerDeg;
    return cam;
}

// A definition's near distance, when it gives a usable one (metres, 0.01..1000).
std::optional<double> nearOf(const sim::cigi::ViewDefinition* d) {
    if (d && d->nearEnabled && d->nearM > 0.01f && d->nearM < 1000.0f) return d->nearM;
    return std::nullopt;
}

}  // namespace

void LiveInputs::applyCigiView(Cigi& c, scene::World& world, const std::vector<sim::cigi::EntityPose>& poses) {
    const auto entityPose = [&](std::uint16_t id) -> const sim::cigi::EntityPose* {
        const auto it = std::find_if(poses.begin(), poses.end(),
                                     [&](const sim::cigi::EntityPose& p) { return p.entityId == id; });
        return it == poses.end() ? nullptr : &*it;
    };
    const auto& views = c.listener->session().views();
    const bool single = scene::defaultChannelOnly(world.config().channels);
    // The camera: the lowest view id with a View Control (the host's first channel), or
    // the spec's view=N. It is the one camera of a scene without [[channels]], and what the
    // scene's channels that no host view places turn from.
    const sim::cigi::View* first = nullptr;
    for (const auto& [id, view] : views) {
        if (view.control && (!c.cameraView || id == *c.cameraView)) {
            first = &view;
            break;
        }
    }
    // Every other view is a channel: a drawn channel of the same id takes its eye and
    // frustum (scene::ChannelView); one with no such channel is counted.
    std::vector<scene::ChannelView> placed;
    bool unmatched = false;
    for (const auto& [id, view] : views) {
        if (single && &view == first) continue;  // the camera itself
        const auto& channels = world.config().channels;
        const bool drawn = !single && std::any_of(channels.begin(), channels.end(),
                                                  [&](const scene::ChannelConfig& ch) { return ch.id == id; });
        if (!drawn) {
            if (view.control || view.definition) {
                c.viewsWithoutChannel.insert(id);
                unmatched = true;
            }
            continue;
        }
        scene::ChannelView cv;
        cv.id = id;
        const sim::cigi::ViewDefinition* d = view.definition ? &*view.definition : nullptr;
        if (view.control) {
            if (const sim::cigi::EntityPose* e = entityPose(view.control->entityId)) {
                cv.camera = cameraOfView(world, *view.control, *e);
                if (const auto n = nearOf(d)) cv.camera->nearM = *n;
            }
        }
        // CIGI's FOV Left and Bottom are signed (negative to the left and down); skylit's
        // half-angles are from the line of sight outward. All four, and a frustum render
        // can draw (each within 89 degrees, each pair opening), or none.
        if (d && d->leftEnabled && d->rightEnabled && d->topEnabled && d->bottomEnabled) {
            const double l = -d->leftDeg, r = d->rightDeg, b = -d->bottomDeg, t = d->topDeg;
            const auto inRange = [](double x) { return x > -89.0 && x < 89.0; };
            if (inRange(l) && inRange(r) && inRange(b) && inRange(t) && l + r > 0.01 && b + t > 0.01) {
                cv.frustumGiven = true;
                cv.leftDeg = l;
                cv.rightDeg = r;
                cv.bottomDeg = b;
                cv.topDeg = t;
            } else {
                ++c.frustaRefused;
            }
        }
        if (cv.camera || cv.frustumGiven) placed.push_back(cv);
    }
    if (unmatched) ++c.viewFramesWithoutChannel;
    if (!placed.empty()) ++c.channelFrames;
    world.setChannelViews(std::move(placed));

    if (!first) return;
    const sim::cigi::ViewControl& control = *first->control;
    const sim::cigi::EntityPose* e = entityPose(control.entityId);
    if (!e) return;  // the entity is not (yet, or no longer) shown: the camera stays
    scene::CameraPose cam = cameraOfView(world, control, *e);
    // The one camera of a scene without channels is drawn symmetric: the definition's
    // vertical field (top - bottom) and near distance.
    const sim::cigi::ViewDefinition* definition = first->definition ? &*first->definition : nullptr;
    if (definition && definition->topEnabled && definition->bottomEnabled &&
        definition->topDeg - definition->bottomDeg > 1.0 && definition->topDeg - definition->bottomDeg < 179.0)
        cam.verticalFovRad = (definition->topDeg - definition->bottomDeg) * kRadPerDeg;
    if (const auto n = nearOf(definition)) cam.nearM = *n;
    world.setFixedCamera(cam);
    ++c.cameraFrames;
}

namespace {
void setPoseStats(LiveInputReport& r, const sim::LivePoseStats& s, std::int64_t renderDelayNs) {
    r.renderDelayMs = static_cast<double>(renderDelayNs) * 1e-6;
    r.latencyMeanMs = s.meanLatencyS() * 1e3;
    r.latencyMaxMs = s.latencyMaxS * 1e3;
    r.framesInterpolated = s.interpolated;
    r.framesExtrapolated = s.extrapolated;
    r.framesHeld = s.held;
    r.framesEarly = s.early;
    r.framesEmpty = s.empty;
}
}  // namespace

std::vector<LiveInputReport> LiveInputs::report(const scene::World* world) const {
    std::vector<LiveInputReport> out;
    for (std::size_t i = 0; i < listeners_.size(); ++i) {
        const auto& l = *listeners_[i];
        LiveInputReport r;
        r.spec = l.endpoint().spec;
        r.port = l.port();
        if (world && i < world->names().size()) r.object = world->names()[i];
        else if (i < objectNames_.size()) r.object = objectNames_[i];
        const auto& c = l.counters();
        r.received = c.received;
        r.accepted = c.accepted;
        r.restarts = c.restarts;
        if (l.sender()) r.sender = sim::toString(*l.sender());
        for (std::size_t k = 0; k < sim::kNetFdmDropKinds; ++k)
            r.dropped.emplace_back(std::string(sim::toString(static_cast<sim::NetFdmDrop>(k))), c.dropped[k]);
        setPoseStats(r, l.buffer().stats(), l.buffer().options().renderDelayNs);
        out.push_back(std::move(r));
    }
    const auto& names = world ? world->names() : objectNames_;
    for (const Cigi& c : cigi_) {
        const auto& l = *c.listener;
        LiveInputReport r;
        r.spec = l.endpoint().spec;
        r.port = l.port();
        for (const auto& [entity, d] : c.objectOf) {
            if (!r.object.empty()) r.object += ", ";
            r.object += "entity " + std::to_string(entity) + " -> " +
                        (d.object < names.size() ? names[d.object] : "object " + std::to_string(d.object));
            if (d.typed) {
                r.object += " (type " + std::to_string(d.type) + ": " +
                            (d.rule < ruleKinds_.size() ? ruleKinds_[d.rule] : std::string("its own model")) + ")";
            }
        }
        // The report's clauses after the entity list, "; " between them.
        const auto add = [&](const std::string& text) { r.object += (r.object.empty() ? "" : "; ") + text; };
        if (c.unmapped > 0)
            add("entities with no free object: " + std::to_string(c.unmappedEntities) + " (" +
                std::to_string(c.unmapped) + " unmapped draws)");
        if (c.released > 0) add("objects given back by removed entities: " + std::to_string(c.released));
        if (c.typeChanges > 0) add("entity type changes: " + std::to_string(c.typeChanges));
        if (c.cameraFrames > 0) add("camera placed by View Control in " + std::to_string(c.cameraFrames) + " frames");
        if (c.channelFrames > 0)
            add("channels placed by the host's views in " + std::to_string(c.channelFrames) + " frames");
        if (!c.viewsWithoutChannel.empty()) {
            std::string ids;
            for (std::uint16_t v : c.viewsWithoutChannel) {
                if (!ids.empty()) ids += ' ';
                ids += std::to_string(v);
            }
            add("host views with no channel drawn here: " + ids + " (in " + std::to_string(c.viewFramesWithoutChannel) +
                " frames)");
        }
        if (c.frustaRefused > 0)
            add(std::to_string(c.frustaRefused) + " host frusta refused (half-angles not a drawable frustum)");
        if (c.sync)
            add("sync: host late " + std::to_string(c.hostLate) + " frames (no host frame in " +
                std::to_string(kSyncWaitMs) + " ms), before the first host frame " +
                std::to_string(c.framesBeforeHost));
        if (c.celestialRefused > 0)
            add(std::to_string(c.celestialRefused) +
                " frames with the host's date refused (not a calendar date in 1950..2100)");
        const auto& cc = l.session().counters();
        r.received = l.counters().received;
        r.accepted = l.session().stats().hostFrames;
        r.restarts = l.session().stats().restarts;
        for (std::size_t k = 0; k < sim::cigi::kDropKinds; ++k)
            r.dropped.emplace_back(std::string(sim::cigi::toString(static_cast<sim::cigi::Drop>(k))), cc.dropped[k]);
        if (l.sender()) r.sender = sim::toString(*l.sender());
        setPoseStats(r, l.session().poseStats(), l.session().options().renderDelayNs);
        out.push_back(std::move(r));
    }
    return out;
}

void LiveInputs::waitForHostFrame() {
    const auto it = std::find_if(cigi_.begin(), cigi_.end(), [](const Cigi& c) { return c.sync; });
    if (it == cigi_.end()) return;
    Cigi& c = *it;
    const auto fresh = [&] { return c.listener->session().stats().hostFrames > c.hostFramesAtLastDraw; };
    const std::int64_t deadlineNs = sim::cigi::Listener::nowNs() + kSyncWaitMs * 1'000'000LL;
    c.listener->poll();
    while (!fresh()) {
        const std::int64_t leftNs = deadlineNs - sim::cigi::Listener::nowNs();
        if (leftNs <= 0) {
            if (c.listener->session().stats().hostFrames > 0) ++c.hostLate;
            else ++c.framesBeforeHost;
            return;
        }
        // Rounded up: a wait of 0 ms would spin for the last fraction of a millisecond.
        if (c.listener->waitReadable(static_cast<int>((leftNs + 999'999) / 1'000'000))) c.listener->poll();
    }
}

std::int64_t LiveInputs::hostFrameShown() const {
    return cigi_.empty() ? -1 : cigi_.front().shownHostFrame;
}

std::function<void(scene::World&)> LiveInputs::poseSource() {
    return [this](scene::World& world) { apply(world, sim::NetFdmListener::nowNs()); };
}

void LiveInputs::attach(RunOptions& o) {
    o.realtime = true;  // live poses are on the wall clock; so must the frames be
    o.poseSource = poseSource();
    o.finishHook = [this](RunResult& r) { r.liveInputs = report(nullptr); };
    if (!cigi_.empty()) o.hostFrame = [this] { return hostFrameShown(); };
    for (const Cigi& c : cigi_) {
        if (c.cameraView && !o.viewChannel) o.viewChannel = *c.cameraView;
        if (c.sync) {
            // One frame per host frame: the host paces the run, not the wall clock.
            o.realtime = false;
            o.beforeFrame = [this] { waitForHostFrame(); };
        }
    }
}

ListenResult runListen(const ListenOptions& o) {
    if (o.durationS && !(std::isfinite(*o.durationS) && *o.durationS > 0))
        throw InputError("--duration " + std::to_string(*o.durationS) + ": expected a positive number of seconds");
    if (o.out.empty()) throw InputError("--out: expected a CSV file name");
    sim::NetFdmListener listener(sim::parseNetFdmSpec(o.spec));
    CsvOut csv(o.out);
    ListenResult result;
    result.port = listener.port();
    if (o.onBound) o.onBound(result.port);
    std::fputs(kTrajectoryCsvHeader, csv.file());
    listener.onAccepted = [&](const sim::LivePacket& p) {
        const sim::TrajectoryState st = trajectoryStateFromLivePacket(p);
        writeTrajectoryCsvRow(csv.file(), st.t, st);
        ++result.rows;
    };
    gInterrupted = 0;
    auto* previous = std::signal(SIGINT, onInterrupt);
    const auto start = std::chrono::steady_clock::now();
    const auto elapsedS = [&] {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    };
    while (!gInterrupted && !(o.durationS && elapsedS() >= *o.durationS) && !(o.stop && o.stop())) {
        if (listener.waitReadable(50)) listener.poll();
    }
    listener.poll();
    std::signal(SIGINT, previous);
    csv.commit();
    result.counters = listener.counters();
    if (listener.sender()) result.sender = sim::toString(*listener.sender());
    return result;
}

CigiListenResult runListenCigi(const ListenOptions& o) {
    if (o.durationS && !(std::isfinite(*o.durationS) && *o.durationS > 0))
        throw InputError("--duration " + std::to_string(*o.durationS) + ": expected a positive number of seconds");
    if (!(std::isfinite(o.igRateHz) && o.igRateHz >= 1 && o.igRateHz <= 1000))
        throw InputError("--ig-rate " + std::to_string(o.igRateHz) + ": expected 1 to 1000 frames per second");
    if (o.out.empty()) throw InputError("--out: expected a CSV file name");
    sim::cigi::Listener listener(sim::cigi::parseSpec(o.spec));
    CsvOut csv(o.out);
    CigiListenResult result;
    result.port = listener.port();
    if (o.onBound) o.onBound(result.port);
    std::fputs(kTrajectoryCsvCigiHeader, csv.file());
    std::set<std::uint16_t> entities;
    listener.session().onHostFrame = [&](const sim::cigi::IgControl& ig, std::int64_t frameNs,
                                         std::span<const sim::cigi::EntityPose> poses) {
        const sim::Instant t = instantFromUnixNs(frameNs);
        for (const auto& p : poses) {
            sim::TrajectoryState st;
            st.t = t;
            st.position = p.position;
            st.ecefM = p.ecefM;
            st.ecefVelocityMps = p.ecefVelocityMps;
            st.hasAttitude = true;
            st.ecefFromBody = p.ecefFromBody.w < 0 ? -p.ecefFromBody : p.ecefFromBody;
            st.nedFromBodyHpr = sim::headingPitchRollFromEcefFromBody(st.position, st.ecefFromBody);
            char tail[48];
            const int n = std::snprintf(tail, sizeof tail, ",%u,%u,%u", static_cast<unsigned>(p.entityId),
                                        static_cast<unsigned>(ig.hostFrame), static_cast<unsigned>(p.entityType));
            writeTrajectoryCsvRow(csv.file(), t, st, std::string_view(tail, static_cast<std::size_t>(n)));
            entities.insert(p.entityId);
            ++result.rows;
        }
    };
    gInterrupted = 0;
    auto* previous = std::signal(SIGINT, onInterrupt);
    const auto start = std::chrono::steady_clock::now();
    const auto elapsedS = [&] {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    };
    // Start of Frame on a fixed period; a late wake-up is not made up with a burst.
    const auto periodNs = static_cast<std::int64_t>(std::llround(1e9 / o.igRateHz));
    std::int64_t nextSofNs = sim::cigi::Listener::nowNs();
    while (!gInterrupted && !(o.durationS && elapsedS() >= *o.durationS) && !(o.stop && o.stop())) {
        const std::int64_t now = sim::cigi::Listener::nowNs();
        if (now >= nextSofNs) {
            listener.sendStartOfFrame(now);
            nextSofNs += periodNs;
            if (nextSofNs <= now) nextSofNs = now + periodNs;
        }
        const auto waitMs = static_cast<int>(std::clamp<std::int64_t>((nextSofNs - now) / 1'000'000, 0, 50));
        if (listener.waitReadable(waitMs)) listener.poll();
    }
    listener.poll();
    std::signal(SIGINT, previous);
    csv.commit();
    result.hostFrames = listener.session().stats().hostFrames;
    result.entities.assign(entities.begin(), entities.end());
    result.summary = sim::cigi::describe(listener);
    return result;
}

void printLiveInputs(const std::vector<LiveInputReport>& reports) {
    for (const auto& x : reports) {
        std::string why;
        long dropped = 0;
        for (const auto& [reason, n] : x.dropped) {
            dropped += n;
            if (n > 0) why += (why.empty() ? "" : ", ") + reason + " " + std::to_string(n);
        }
        std::fprintf(stderr,
                     "skylit: live %s -> %s: received %ld, accepted %ld, dropped %ld%s%s%s, restarts %ld, "
                     "sender %s; render delay %.1f ms, added latency mean %.1f ms, max %.1f ms; frames "
                     "interpolated %ld, extrapolated %ld, held %ld, before data %ld\n",
                     x.spec.c_str(), x.object.c_str(), x.received, x.accepted, dropped, why.empty() ? "" : " (",
                     why.c_str(), why.empty() ? "" : ")", x.restarts, x.sender.empty() ? "none" : x.sender.c_str(),
                     x.renderDelayMs, x.latencyMeanMs, x.latencyMaxMs, x.framesInterpolated, x.framesExtrapolated,
                     x.framesHeld, x.framesEarly + x.framesEmpty);
    }
}

}  // namespace skylit::app
