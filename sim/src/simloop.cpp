// The fixed-step loop: integer step schedule, clock-to-media-time mapping through an exact
// rational speed, stepping (straight, replayed from step 0, or jumped for recordings) and
// the Hermite/slerp interpolation between the two steps around a frame; see sim/simloop.h.
#include "sim/simloop.h"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>

#include "base/check.h"

namespace skylit::sim {

namespace {

constexpr std::int64_t kNsPerS = 1'000'000'000;

// floor(a · b / c) for c > 0, without overflow for any int64 a and b up to 2^30: media
// and step arithmetic stays exact for the full Instant range.
std::int64_t mulDivFloor(std::int64_t a, std::int64_t b, std::int64_t c) {
    __int128 p = static_cast<__int128>(a) * b;
    __int128 q = p / c;
    if ((p % c != 0) && (p < 0)) --q;
    return static_cast<std::int64_t>(q);
}

void checkSpeed(ReplaySpeed s) {
    auto ok = [](std::int64_t v) { return v >= 1 && v <= ReplaySpeed::kMaxSpeedTerm; };
    if (!ok(s.numerator) || !ok(s.denominator))
        throw std::invalid_argument("replay speed " + std::to_string(s.numerator) + "/" +
                                    std::to_string(s.denominator) + ": each term must be in [1, " +
                                    std::to_string(ReplaySpeed::kMaxSpeedTerm) + "]");
}

}  // namespace

ObjectState interpolateObjectState(const ObjectState& a, const ObjectState& b, double hS, double u) {
    // u = 0 is the step itself: returned untouched, so a frame on a step time shows exactly
    // what the model computed (and an object that ends at that step is still shown).
    if (u <= 0.0) return a;
    ObjectState out;
    out.visible = a.visible && b.visible;
    if (!out.visible) return out;
    const HermitePoint hp = hermite(a.ecefM, a.ecefVelocityMps, b.ecefM, b.ecefVelocityMps, hS, u);
    out.ecefM = hp.position;
    out.ecefVelocityMps = hp.velocity;
    out.ecefFromBody = slerpShortest(a.ecefFromBody, b.ecefFromBody, u);
    return out;
}

// ---- TrajectoryModel -------------------------------------------------------------------

TrajectoryModel::TrajectoryModel(const Trajectory& trajectory, GapPolicy gaps)
    : TrajectoryModel(trajectory, TrajectoryInterpOptions{.gaps = gaps}) {}

TrajectoryModel::TrajectoryModel(const Trajectory& trajectory, const TrajectoryInterpOptions& options) {
    bool any = false;
    for (const TrajectoryObject& o : trajectory.objects) {
        if (o.samples.empty()) throw std::invalid_argument("trajectory object '" + o.id + "' has no samples");
        objects_.emplace_back(o, options);
        start_ = any ? std::min(start_, objects_.back().start()) : objects_.back().start();
        end_ = any ? std::max(end_, objects_.back().end()) : objects_.back().end();
        any = true;
    }
    if (!any) throw std::invalid_argument("trajectory has no objects");
}

void TrajectoryModel::step(const StepContext& ctx, std::span<const ObjectState>, std::span<ObjectState> out) {
    // Past the end the recording's last instant is held, still: velocity zero, so that the
    // Hermite towards a held step does not overshoot.
    const bool past = ctx.t > end_;
    const Instant t = past ? end_ : std::max(ctx.t, start_);
    for (std::size_t i = 0; i < objects_.size(); ++i) {
        ObjectState& s = out[i];
        auto st = objects_[i].at(t);
        s = ObjectState{};
        if (!st) continue;
        s.visible = true;
        s.ecefM = st->ecefM;
        s.ecefVelocityMps = past || st->held ? glm::dvec3(0.0) : st->ecefVelocityMps;
        if (st->hasAttitude) s.ecefFromBody = st->ecefFromBody;
    }
}

// ---- SimLoop ---------------------------------------------------------------------------

SimLoop::SimLoop(SimModel& model, const Clock& clock, SimLoopConfig config)
    : model_(model), clock_(clock), config_(config) {
    if (config_.stepRateHz < 1 || config_.stepRateHz > 1'000'000)
        throw std::invalid_argument("step rate " + std::to_string(config_.stepRateHz) + " Hz: must be in [1, 1000000]");
    checkSpeed(config_.speed);
    if (config_.durationNs && *config_.durationNs < 0) throw std::invalid_argument("negative duration");
    if (config_.loop && !config_.durationNs) throw std::invalid_argument("loop needs a duration");
    if (config_.maxStepsPerUpdate < 0) throw std::invalid_argument("negative maxStepsPerUpdate");
    // The end is a whole step (see SimLoopConfig): the last frame is then exactly a step.
    if (config_.durationNs) config_.durationNs = stepOffsetNs(stepAtOrBefore(*config_.durationNs));
    stepS_ = 1.0 / config_.stepRateHz;
    prev_.resize(model_.objectCount());
    cur_.resize(model_.objectCount());
    frame_.objects.resize(model_.objectCount());
    reanchor(0);
    bringStepsTo(0, std::numeric_limits<std::int64_t>::max());
    interpolate(0);
}

std::int64_t SimLoop::stepOffsetNs(std::int64_t n) const {
    // round(n · 10⁹ / rate), halves up, as floor((2 n 10⁹ + rate) / (2 rate)) in 128-bit
    // integers: no drift and no overflow, whatever n.
    const __int128 rate = config_.stepRateHz;
    const __int128 num = static_cast<__int128>(n) * (2 * kNsPerS) + rate;
    __int128 q = num / (2 * rate);
    if (num % (2 * rate) != 0 && num < 0) --q;
    return static_cast<std::int64_t>(q);
}

Instant SimLoop::stepTime(std::int64_t n) const { return config_.start.plusNanoseconds(stepOffsetNs(n)); }

std::int64_t SimLoop::stepAtOrBefore(std::int64_t mediaNs) const {
    std::int64_t n = mulDivFloor(mediaNs, config_.stepRateHz, kNsPerS);
    while (stepOffsetNs(n + 1) <= mediaNs) ++n;
    while (n > 0 && stepOffsetNs(n) > mediaNs) --n;
    return std::max<std::int64_t>(n, 0);
}

std::int64_t SimLoop::normalise(std::int64_t mediaNs) const {
    if (!config_.durationNs) return std::max<std::int64_t>(mediaNs, 0);
    const std::int64_t d = *config_.durationNs;
    if (!config_.loop) return std::clamp<std::int64_t>(mediaNs, 0, d);
    if (d == 0) return 0;
    std::int64_t m = mediaNs % d;
    return m < 0 ? m + d : m;
}

std::int64_t SimLoop::mediaNs() const {
    if (paused_) return normalise(anchorMediaNs_);
    const std::int64_t elapsed = clock_.nowNs() - anchorClockNs_;
    return normalise(anchorMediaNs_ + mulDivFloor(elapsed, config_.speed.numerator, config_.speed.denominator));
}

void SimLoop::reanchor(std::int64_t media) {
    anchorMediaNs_ = media;
    anchorClockNs_ = clock_.nowNs();
}

void SimLoop::runStep(std::int64_t n) {
    StepContext ctx{n, stepTime(n), stepS_};
    std::swap(prev_, cur_);
    std::span<const ObjectState> prev = (n == curStep_ + 1 && curStep_ >= 0) ? std::span<const ObjectState>(prev_)
                                                                              : std::span<const ObjectState>();
    model_.step(ctx, prev, cur_);
    curStep_ = n;
    ++stepsRun_;
}

bool SimLoop::bringStepsTo(std::int64_t n, std::int64_t budget) {
    const std::int64_t want = n + 1;  // cur_ = step n + 1, prev_ = step n
    if (curStep_ == want) return true;
    if (model_.isFunctionOfTime()) {
        // A recording: each step depends on its time only, so jump (at most two steps).
        if (want != curStep_ + 1) {
            curStep_ = -1;
            runStep(n);
        }
        runStep(want);
        return true;
    }
    if (want < curStep_ || curStep_ < 0) {
        // Back in time: replay from step 0 so that the states are those of one straight run.
        model_.reset();
        curStep_ = -1;
    }
    while (curStep_ < want) {
        // Stop only with a pair of consecutive steps in hand (steps curStep_ - 1, curStep_).
        if (budget-- <= 0 && curStep_ >= 1) return false;
        runStep(curStep_ + 1);
    }
    return true;
}

void SimLoop::interpolate(std::int64_t media) {
    const std::int64_t n = stepAtOrBefore(media);
    SKYLIT_CHECK(curStep_ == n + 1);
    const std::int64_t a = stepOffsetNs(n), b = stepOffsetNs(n + 1);
    frame_.mediaNs = media;
    frame_.t = config_.start.plusNanoseconds(media);
    frame_.step = n;
    frame_.fraction = static_cast<double>(media - a) / static_cast<double>(b - a);
    const double hS = static_cast<double>(b - a) * 1e-9;
    for (std::size_t i = 0; i < cur_.size(); ++i)
        frame_.objects[i] = interpolateObjectState(prev_[i], cur_[i], hS, frame_.fraction);
}

const SimFrame& SimLoop::update() {
    std::int64_t media = mediaNs();
    const std::int64_t budget =
        config_.maxStepsPerUpdate > 0 ? config_.maxStepsPerUpdate : std::numeric_limits<std::int64_t>::max();
    if (!bringStepsTo(stepAtOrBefore(media), budget)) {
        // Out of budget: show the latest state reached (step curStep_ - 1 exactly) and let
        // media time resume from there, giving up the rest.
        const std::int64_t reached = stepOffsetNs(curStep_ - 1);
        droppedNs_ += media - reached;
        media = reached;
        reanchor(media);
    }
    interpolate(media);
    return frame_;
}

void SimLoop::pause() {
    if (paused_) return;
    anchorMediaNs_ = mediaNs();
    paused_ = true;
}

void SimLoop::resume() {
    if (!paused_) return;
    paused_ = false;
    reanchor(anchorMediaNs_);
}

void SimLoop::setSpeed(ReplaySpeed speed) {
    checkSpeed(speed);
    const std::int64_t media = mediaNs();
    config_.speed = speed;
    if (!paused_) reanchor(media);
}

void SimLoop::setLoop(bool loop) {
    if (loop && !config_.durationNs) throw std::invalid_argument("loop needs a duration");
    const std::int64_t media = mediaNs();
    config_.loop = loop;
    if (paused_) anchorMediaNs_ = media;
    else reanchor(media);
}

void SimLoop::seekNs(std::int64_t target) {
    const std::int64_t media = normalise(target);
    if (paused_) anchorMediaNs_ = media;
    else reanchor(media);
    bringStepsTo(stepAtOrBefore(media), std::numeric_limits<std::int64_t>::max());
    interpolate(media);
}

}  // namespace skylit::sim
