// The fixed-step simulation loop (docs/architecture.md). A model advances the
// state of every object in fixed steps, 120 Hz by default; step n is *scheduled* at
// start + round(n · 10⁹ / rateHz) ns, an integer computed from n, never a sum of floats, so
// step 3,600,000 is as exactly placed as step 1. A clock says how much time has passed: a
// VirtualClock that the caller advances (headless: the same calls give the same states,
// bit for bit, since nothing reads the machine's time), or the SteadyClock (the window).
// The loop maps clock time to media time (the replay position: an integer ns offset from
// start) through a rational speed (×2, ÷4), with pause, seek (forward and back) and
// optional looping at the end of the data, and runs every step up to the first one at or
// after the media time. The renderer then gets each object's state interpolated between
// the two steps around the media time — C1 cubic Hermite on the ECEF position with the
// steps' velocities, shortest-arc slerp on the attitude — weighted by the steps' scheduled
// times, never by when they ran, so a late or jittered frame changes nothing but the
// instant it shows.
//
// Running one step ahead of the media time is what lets the frame show the state *at*
// its time instead of one step late; a model fed by live input therefore reads that
// input up to one step (8.3 ms at 120 Hz) before its scheduled time.
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "sim/time.h"
#include "sim/trajectory.h"
#include "sim/trajectory_interp.h"

namespace skylit::sim {

// One object's state at a step. Frame: WGS84 ECEF, metres, m/s; attitude ecefFromBody.
struct ObjectState {
    glm::dvec3 ecefM{0.0};
    glm::dvec3 ecefVelocityMps{0.0};  // the slope the Hermite between steps uses
    glm::dquat ecefFromBody{1, 0, 0, 0};
    bool visible = false;             // false: the object does not exist at this step
};

// What a step is told. `t` is the step's scheduled instant, dtS the fixed step in seconds
// (the exact t(n) - t(n-1) varies by 1 ns around it, from the integer rounding).
struct StepContext {
    std::int64_t index = 0;  // steps since the start instant
    Instant t;
    double dtS = 0.0;
};

// What the loop drives. step() must depend only on its arguments and the model's own
// state, so that the same sequence of calls gives the same states bit for bit.
class SimModel {
public:
    virtual ~SimModel() = default;
    virtual std::size_t objectCount() const = 0;
    // The states at step ctx.index into `out` (objectCount() entries), given those of step
    // ctx.index - 1 in `prev` (empty for step 0, which always follows reset()).
    virtual void step(const StepContext& ctx, std::span<const ObjectState> prev, std::span<ObjectState> out) = 0;
    // Back to the state before step 0 (called before step 0 is run again).
    virtual void reset() {}
    // True when a step's result depends on ctx alone (a recording): the loop then jumps
    // straight to a seek target. Otherwise seeking back replays from step 0, and seeking
    // forward runs every step in between, so the states stay those of one straight run.
    virtual bool isFunctionOfTime() const { return false; }
};

// Trajectory-driven objects: each step samples every TrajectoryInterpolator at the step's
// time. Outside an object's span, or in a hidden gap, the object is invisible. Steps past
// the end of the whole data set sample the end instant, so the last partial step before a
// loop wraps shows the recording's final state. Accuracy: that of TrajectoryInterpolator at
// the step instants; between steps the loop's Hermite adds at most h³·jerk/384 with h the
// step (about 1e-7 m for a 2 g turn at 120 Hz).
class TrajectoryModel final : public SimModel {
public:
    explicit TrajectoryModel(const Trajectory& trajectory, GapPolicy gaps = GapPolicy::Hide);
    TrajectoryModel(const Trajectory& trajectory, const TrajectoryInterpOptions& options);
    std::size_t objectCount() const override { return objects_.size(); }
    void step(const StepContext& ctx, std::span<const ObjectState> prev, std::span<ObjectState> out) override;
    bool isFunctionOfTime() const override { return true; }
    Instant start() const { return start_; }  // earliest sample of any object
    Instant end() const { return end_; }      // latest sample of any object
    std::int64_t durationNs() const { return end_.nanosecondsSince(start_); }

private:
    std::vector<TrajectoryInterpolator> objects_;
    Instant start_, end_;
};

// Monotonic time in nanoseconds from an arbitrary origin.
class Clock {
public:
    virtual ~Clock() = default;
    virtual std::int64_t nowNs() const = 0;
};

// The machine's monotonic clock, for the window.
class SteadyClock final : public Clock {
public:
    std::int64_t nowNs() const override {
        return std::chrono::duration_cast<std::chrono::nanoseconds>(
                   std::chrono::steady_clock::now().time_since_epoch())
            .count();
    }
};

// A clock that moves only when told: headless runs advance it by the frame period once per
// frame; tests set it to any time (including jittered wall-clock times).
class VirtualClock final : public Clock {
public:
    std::int64_t nowNs() const override { return nowNs_; }
    void advanceNs(std::int64_t ns) { nowNs_ += ns; }
    void setNs(std::int64_t ns) { nowNs_ = ns; }

private:
    std::int64_t nowNs_ = 0;
};

// Replay speed as a ratio of small integers, so that media time is exact: ×2 is {2, 1},
// ÷4 is {1, 4}. Both in [1, kMaxSpeedTerm].
struct ReplaySpeed {
    static constexpr std::int64_t kMaxSpeedTerm = 1024;
    std::int64_t numerator = 1;
    std::int64_t denominator = 1;
    static ReplaySpeed times(std::int64_t k) { return {k, 1}; }
    static ReplaySpeed dividedBy(std::int64_t k) { return {1, k}; }
    double value() const { return static_cast<double>(numerator) / static_cast<double>(denominator); }
};

struct SimLoopConfig {
    int stepRateHz = 120;  // in [1, 1'000'000]
    Instant start{};       // the instant of step 0 (media time 0)
    // Length of the data in ns from start. With it, media time stays in [0, duration]
    // (playback stops at the end) or, with loop, wraps to 0 there. Without it, open-ended.
    std::optional<std::int64_t> durationNs{};
    bool loop = false;
    // Most steps one update() may run. 0: no limit (headless, so that nothing depends on
    // the machine's speed). A window should set one (e.g. 240): after a stall, media time
    // then falls behind the clock instead of every frame spending its time catching up;
    // the time given up is counted in droppedNs(). Seeks are not limited.
    std::int64_t maxStepsPerUpdate = 0;
    ReplaySpeed speed{};
};

// The state the renderer draws: every object interpolated at the frame's media time.
struct SimFrame {
    std::int64_t mediaNs = 0;  // offset of the frame's instant from start
    Instant t;                 // start + mediaNs
    std::int64_t step = 0;     // the step at or before t; `fraction` of the way to the next
    double fraction = 0.0;     // in [0, 1), from the two steps' scheduled times
    std::vector<ObjectState> objects;  // visible only where both steps have the object
};

class SimLoop {
public:
    // Throws std::invalid_argument for a rate or speed out of range, a negative duration,
    // or loop without a duration. The model and clock must outlive the loop.
    SimLoop(SimModel& model, const Clock& clock, SimLoopConfig config = {});

    // Reads the clock, runs the due steps and interpolates: one call per rendered frame.
    const SimFrame& update();
    const SimFrame& frame() const { return frame_; }

    void pause();
    void resume();
    bool paused() const { return paused_; }
    void setSpeed(ReplaySpeed speed);  // media time continues from where it is; throws as above
    ReplaySpeed speed() const { return config_.speed; }
    void setLoop(bool loop);           // throws std::invalid_argument without a duration
    // Media time jumps to `mediaNs` (clamped to [0, duration], or wrapped with loop); the
    // frame is recomputed at once. Forward and back.
    void seekNs(std::int64_t mediaNs);
    void seek(Instant t) { seekNs(t.nanosecondsSince(config_.start)); }

    std::int64_t mediaNs() const;          // where the clock has carried the media time now
    Instant stepTime(std::int64_t n) const;  // start + round(n · 10⁹ / rateHz) ns, exact
    std::int64_t stepOffsetNs(std::int64_t n) const;
    std::int64_t stepAtOrBefore(std::int64_t mediaNs) const;  // largest n with offset(n) ≤ mediaNs
    std::int64_t stepsRun() const { return stepsRun_; }       // model.step() calls so far
    std::int64_t droppedNs() const { return droppedNs_; }     // media time given up (maxStepsPerUpdate)

private:
    void reanchor(std::int64_t mediaNs);
    std::int64_t normalise(std::int64_t mediaNs) const;
    void runStep(std::int64_t n);
    // Makes prev_ = step n and cur_ = step n + 1, running or replaying as needed; stops
    // early (returning false) when `budget` steps have been run.
    bool bringStepsTo(std::int64_t n, std::int64_t budget);
    void interpolate(std::int64_t mediaNs);

    SimModel& model_;
    const Clock& clock_;
    SimLoopConfig config_;
    double stepS_ = 0.0;
    bool paused_ = false;
    std::int64_t anchorClockNs_ = 0;  // media time = anchorMediaNs_ + (clock - anchorClockNs_) · speed
    std::int64_t anchorMediaNs_ = 0;
    std::int64_t curStep_ = -1;       // index held in cur_ (-1: none yet)
    std::vector<ObjectState> prev_, cur_;
    std::int64_t stepsRun_ = 0;
    std::int64_t droppedNs_ = 0;
    SimFrame frame_;
};

// Hermite between two step states a (at 0) and b (at hS seconds) at fraction u in [0, 1]:
// position cubic Hermite with the states' velocities (C1 across steps), velocity its
// derivative, attitude shortest-arc slerp (slerpShortest). Visible when both are.
// Accuracy: position O(hS⁴ · snap) on a smooth path given exact velocities; u = 0 returns
// a exactly. Units: metres, m/s; frame ECEF.
ObjectState interpolateObjectState(const ObjectState& a, const ObjectState& b, double hS, double u);

}  // namespace skylit::sim
