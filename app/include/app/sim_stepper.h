// The fixed-step half of the frame loop, shared by `skylit run` (runScene, virtual clock)
// and `skylit view` (wall clock): before a frame at sim instant t is drawn, every fixed step
// k (time.step_hz) with t_k < t is taken in order as a World::step(t_k), which advances the
// World's only state, the chase camera's lag, at the fixed rate whatever the frame rate,
// posing the camera's target alone. The caller then takes the frame's World::snapshot(t),
// which also takes the step on t when one falls there (the default 120 Hz steps and 60 Hz
// frames): World does not interpolate, its motions are closed-form in t (app/run.h).
//
// Times: "virtual seconds" are seconds of the virtual (or wall) clock since the scene's
// start; sim time is virtual seconds times time.rate, so t_k = start + k / step_hz * rate.
#pragma once

#include <cstdint>

#include "scene/world.h"

namespace skylit::app {

class SimStepper {
  public:
    explicit SimStepper(scene::World& world) : world_(world) {}

    // Takes the steps up to output frame f (k / step_hz <= f / frame_rate_hz, compared as
    // exact integer-valued products so that the rate does not enter), but for one on the
    // frame's own instant, which the caller's snapshot(instantOfFrame(f)) takes. Frames must
    // come in increasing order (a frame before the last one takes no step).
    void stepToFrame(std::int64_t frame);

    // The same for an arbitrary clock reading (the viewer's wall clock, seeks included):
    // the steps with k / step_hz <= virtualSeconds. A reading before the last step taken, or
    // more than kMaxCatchUpS after it, restarts the steps at the reading (the chase camera
    // then restarts its lag, as it does on any jump: scene/camera.h), so a seek costs at
    // most kMaxCatchUpS * step_hz steps. The caller then takes snapshot(instantAt(reading)).
    void stepToTime(double virtualSeconds);

    // The sim instant of a clock reading: start + virtualSeconds * rate.
    sim::Instant instantAt(double virtualSeconds) const;

    std::int64_t nextStep() const { return nextStep_; }

    static constexpr double kMaxCatchUpS = 2.0;

  private:
    void takeStepsWhile(const sim::Instant& frameInstant, auto&& due);

    scene::World& world_;
    std::int64_t nextStep_ = 0;
};

}  // namespace skylit::app
