// The fixed steps before each frame (app/sim_stepper.h), for the virtual and the wall clock.
#include "app/sim_stepper.h"

#include <cmath>

namespace skylit::app {

void SimStepper::takeStepsWhile(const sim::Instant& frameInstant, auto&& due) {
    const scene::SceneConfig& cfg = world_.config();
    while (due(nextStep_)) {
        const sim::Instant tk = cfg.time.startUtc.plusSeconds(static_cast<double>(nextStep_) /
                                                              cfg.time.stepHz * cfg.time.rate);
        // A step on the frame's own instant is left to the caller's snapshot(t_f), which
        // takes it; the others only advance the World's state, without a whole snapshot.
        if (tk.taiNanoseconds() != frameInstant.taiNanoseconds()) world_.step(tk);
        ++nextStep_;
    }
}

void SimStepper::stepToFrame(std::int64_t frame) {
    const double stepHz = world_.config().time.stepHz, fps = world_.config().output.frameRateHz;
    takeStepsWhile(world_.instantOfFrame(frame), [&](std::int64_t k) {
        return static_cast<double>(k) * fps <= static_cast<double>(frame) * stepHz;
    });
}

void SimStepper::stepToTime(double virtualSeconds) {
    const double stepHz = world_.config().time.stepHz;
    const double lastTakenS = static_cast<double>(nextStep_ - 1) / stepHz;
    if (virtualSeconds < lastTakenS || virtualSeconds - lastTakenS > kMaxCatchUpS) {
        // A jump: start at the last step at or before the reading.
        nextStep_ = static_cast<std::int64_t>(std::floor(std::max(virtualSeconds, 0.0) * stepHz));
    }
    takeStepsWhile(instantAt(virtualSeconds), [&](std::int64_t k) {
        return static_cast<double>(k) <= virtualSeconds * stepHz;
    });
}

sim::Instant SimStepper::instantAt(double virtualSeconds) const {
    const scene::SceneConfig& cfg = world_.config();
    return cfg.time.startUtc.plusSeconds(virtualSeconds * cfg.time.rate);
}

}  // namespace skylit::app
