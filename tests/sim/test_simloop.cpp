// The fixed-step loop: the integer step schedule, bit-for-bit determinism under the
// virtual clock, frame-rate and jitter independence (steps timed by their schedule, not by
// when they ran), replay speed, pause, seek both ways, loop, the step budget, the
// Hermite/slerp state between steps against closed-form motion, and TrajectoryModel on a
// synthetic track (labelled synthetic: written here, so the expected states are known).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <stdexcept>

#include "sim/geodesy.h"
#include "sim/simloop.h"

using namespace skylit::sim;

namespace {

constexpr std::int64_t kMs = 1'000'000;
constexpr std::int64_t kS = 1'000'000'000;
const Instant kT0 = Instant::parseIso8601("2021-06-01T12:00:00Z");

// A stateful model: each object moves on a circle by semi-implicit Euler from the previous
// step, so its states depend on every step before (and on dtS): a loop that stepped by
// elapsed wall time, skipped a step or ran one twice would give other states.
class IntegratingModel final : public SimModel {
public:
    std::size_t objectCount() const override { return 2; }
    void step(const StepContext& ctx, std::span<const ObjectState> prev, std::span<ObjectState> out) override {
        ++calls;
        lastIndex = ctx.index;
        for (std::size_t i = 0; i < 2; ++i) {
            ObjectState s;
            s.visible = true;
            const double r = 1000.0 * static_cast<double>(i + 1), w = 0.5;
            if (prev.empty()) {
                EXPECT_EQ(ctx.index, 0);
                s.ecefM = {r, 0, 0};
                s.ecefVelocityMps = {0, r * w, 0};
            } else {
                glm::dvec3 acc = -w * w * prev[i].ecefM;
                s.ecefVelocityMps = prev[i].ecefVelocityMps + acc * ctx.dtS;
                s.ecefM = prev[i].ecefM + s.ecefVelocityMps * ctx.dtS;
            }
            double yaw = w * static_cast<double>(ctx.index) * ctx.dtS;
            s.ecefFromBody = glm::angleAxis(yaw, glm::dvec3(0, 0, 1));
            out[i] = s;
        }
    }
    void reset() override { ++resets; }
    long calls = 0, resets = 0;
    std::int64_t lastIndex = -1;
};

// A function of time: uniform circular motion, r = 1000 m, ω = 1 rad/s, with its exact
// velocity, and attitude yawing at ω about z.
class CircleModel final : public SimModel {
public:
    static constexpr double kR = 1000.0, kW = 1.0;
    std::size_t objectCount() const override { return 1; }
    void step(const StepContext& ctx, std::span<const ObjectState>, std::span<ObjectState> out) override {
        ++calls;
        out[0] = at(ctx.t.secondsSince(kT0));
    }
    bool isFunctionOfTime() const override { return true; }
    static ObjectState at(double tS) {
        ObjectState s;
        s.visible = true;
        s.ecefM = {kR * std::cos(kW * tS), kR * std::sin(kW * tS), 0};
        s.ecefVelocityMps = {-kR * kW * std::sin(kW * tS), kR * kW * std::cos(kW * tS), 0};
        s.ecefFromBody = glm::angleAxis(kW * tS, glm::dvec3(0, 0, 1));
        return s;
    }
    long calls = 0;
};

bool sameBits(const SimFrame& a, const SimFrame& b) {
    if (a.mediaNs != b.mediaNs || a.step != b.step || a.objects.size() != b.objects.size()) return false;
    if (std::memcmp(&a.fraction, &b.fraction, sizeof a.fraction) != 0) return false;
    for (std::size_t i = 0; i < a.objects.size(); ++i) {
        const ObjectState &x = a.objects[i], &y = b.objects[i];
        if (x.visible != y.visible || std::memcmp(&x.ecefM, &y.ecefM, sizeof x.ecefM) != 0 ||
            std::memcmp(&x.ecefVelocityMps, &y.ecefVelocityMps, sizeof x.ecefVelocityMps) != 0 ||
            std::memcmp(&x.ecefFromBody, &y.ecefFromBody, sizeof x.ecefFromBody) != 0)
            return false;
    }
    return true;
}

double angleDeg(const glm::dquat& a, const glm::dquat& b) {
    return 2.0 * std::acos(std::min(1.0, std::fabs(glm::dot(a, b)))) * 180.0 / M_PI;
}

SimFrame frameAfterStraightRun(std::int64_t clockNs, SimLoopConfig cfg = {}) {
    IntegratingModel m;
    VirtualClock c;
    cfg.start = kT0;
    SimLoop loop(m, c, cfg);
    c.setNs(clockNs);
    return loop.update();
}

}  // namespace

TEST(SimLoop, StepScheduleIsIntegerNanosecondsWithoutDrift) {
    IntegratingModel m;
    VirtualClock c;
    SimLoop loop(m, c, {.start = kT0});
    EXPECT_EQ(loop.stepOffsetNs(0), 0);
    EXPECT_EQ(loop.stepOffsetNs(1), 8'333'333);   // 8,333,333.33 rounded
    EXPECT_EQ(loop.stepOffsetNs(2), 16'666'667);  // 16,666,666.67 rounded
    EXPECT_EQ(loop.stepOffsetNs(120), kS);
    // A day and ten years of steps land on the whole second: no accumulated error.
    EXPECT_EQ(loop.stepOffsetNs(120LL * 86400), 86400 * kS);
    EXPECT_EQ(loop.stepOffsetNs(120LL * 86400 * 3653), 86400 * 3653 * kS);
    EXPECT_EQ(loop.stepTime(120LL * 3600), kT0.plusNanoseconds(3600 * kS));
    for (std::int64_t n = 1; n < 5000; ++n) {
        std::int64_t d = loop.stepOffsetNs(n) - loop.stepOffsetNs(n - 1);
        ASSERT_TRUE(d == 8'333'333 || d == 8'333'334) << n;
        ASSERT_EQ(loop.stepAtOrBefore(loop.stepOffsetNs(n)), n);
        ASSERT_EQ(loop.stepAtOrBefore(loop.stepOffsetNs(n) - 1), n - 1);
    }
}

TEST(SimLoop, StepRateIsConfigurable) {
    IntegratingModel m;
    VirtualClock c;
    SimLoop loop(m, c, {.stepRateHz = 7, .start = kT0});
    EXPECT_EQ(loop.stepOffsetNs(7), kS);
    EXPECT_EQ(loop.stepOffsetNs(1), 142'857'143);  // 142,857,142.86 rounded
    c.setNs(kS);
    loop.update();
    // Steps 0..8 (step 8 is the one after the frame's time): 9 calls.
    EXPECT_EQ(m.calls, 9);
    EXPECT_EQ(m.lastIndex, 8);
}

TEST(SimLoop, VirtualClockGivesTheSameStatesBitForBit) {
    // The same calls, twice: identical frames, compared as bits.
    auto run = [] {
        IntegratingModel m;
        VirtualClock c;
        SimLoop loop(m, c, {.start = kT0});
        std::vector<SimFrame> frames;
        for (int k = 0; k < 600; ++k) {
            c.advanceNs(16'666'667);
            frames.push_back(loop.update());
        }
        return frames;
    };
    auto a = run(), b = run();
    for (std::size_t k = 0; k < a.size(); ++k) ASSERT_TRUE(sameBits(a[k], b[k])) << k;
}

TEST(SimLoop, StepStatesDoNotDependOnTheFrameRate) {
    // 30 fps and 144 fps for the same 5 s: the same steps, so the same final frame.
    auto at5s = [](std::int64_t framePeriodNs) {
        IntegratingModel m;
        VirtualClock c;
        SimLoop loop(m, c, {.start = kT0});
        while (c.nowNs() + framePeriodNs < 5 * kS) {
            c.advanceNs(framePeriodNs);
            loop.update();
        }
        c.setNs(5 * kS);
        SimFrame f = loop.update();
        EXPECT_EQ(m.calls, 5 * 120 + 2);  // steps 0..601
        return f;
    };
    EXPECT_TRUE(sameBits(at5s(33'333'333), at5s(6'944'444)));
}

TEST(SimLoop, JitteredWallClockFramesGiveTheStatesOfExactOnes) {
    // The injected clock plays the wall clock. Loop A renders at exact 60 Hz times; loop B
    // also runs at jittered times in between (early, late, a 50 ms stall), as a real
    // window does. At every exact time both must show the same bits, and those must be the
    // Hermite/slerp of the two scheduled steps around it, weighted by scheduled times.
    IntegratingModel ma, mb, mref;
    VirtualClock ca, cb, cref;
    SimLoop a(ma, ca, {.start = kT0}), b(mb, cb, {.start = kT0}), ref(mref, cref, {.start = kT0});
    std::mt19937_64 rng(42);
    std::uniform_int_distribution<std::int64_t> jitter(1, 16 * kMs);
    for (std::int64_t k = 1; k <= 300; ++k) {
        const std::int64_t exact = k * kS / 60;
        // B: an extra frame at a random time since the last one; and every 50 frames a
        // stall of three frames (50 ms) in which B runs nothing, then catches up at once.
        cb.setNs(exact - jitter(rng));
        b.update();
        if (k % 50 >= 47) continue;
        ca.setNs(exact);
        cb.setNs(exact);
        const SimFrame& fa = a.update();
        const SimFrame& fb = b.update();
        ASSERT_TRUE(sameBits(fa, fb)) << k;
        // Reference: the two steps' states from a straight run, weighted by schedule.
        const std::int64_t n = fa.step, t0 = ref.stepOffsetNs(n), t1 = ref.stepOffsetNs(n + 1);
        cref.setNs(t0);
        SimFrame s0 = ref.update();  // a frame on a step time is that step's state
        cref.setNs(t1);
        SimFrame s1 = ref.update();
        const double u = static_cast<double>(exact - t0) / static_cast<double>(t1 - t0);
        ASSERT_EQ(fa.fraction, u);
        ObjectState want = interpolateObjectState(s0.objects[0], s1.objects[0], static_cast<double>(t1 - t0) * 1e-9, u);
        ASSERT_EQ(fa.objects[0].ecefM, want.ecefM) << k;
        ASSERT_EQ(fa.objects[0].ecefFromBody, want.ecefFromBody) << k;
    }
}

TEST(SimLoop, ReplaySpeedTimesAndDividedBy) {
    IntegratingModel m;
    VirtualClock c;
    SimLoop loop(m, c, {.start = kT0, .speed = ReplaySpeed::times(2)});
    c.setNs(kS);
    EXPECT_EQ(loop.update().mediaNs, 2 * kS);
    EXPECT_EQ(m.lastIndex, 241);  // 240 steps of media time, plus the one after the frame
    // A change of speed continues from where media time is: no jump.
    loop.setSpeed(ReplaySpeed::dividedBy(4));
    EXPECT_EQ(loop.mediaNs(), 2 * kS);
    c.setNs(3 * kS);
    EXPECT_EQ(loop.update().mediaNs, 2 * kS + kS / 2);  // 2 s of clock at ÷4
    loop.setSpeed({3, 2});
    c.setNs(5 * kS);
    EXPECT_EQ(loop.update().mediaNs, 5 * kS + kS / 2);  // and 2 s at ×1.5
    // The states are those of a ×1 run to the same media time: speed changes the pace only.
    EXPECT_TRUE(sameBits(loop.frame(), frameAfterStraightRun(5 * kS + kS / 2)));
}

TEST(SimLoop, PauseFreezesMediaTimeAndResumeContinues) {
    IntegratingModel m;
    VirtualClock c;
    SimLoop loop(m, c, {.start = kT0});
    c.setNs(kS + 3 * kMs);
    SimFrame before = loop.update();
    loop.pause();
    long calls = m.calls;
    c.setNs(10 * kS);
    EXPECT_TRUE(sameBits(loop.update(), before));
    EXPECT_EQ(m.calls, calls);  // no steps while paused
    loop.resume();
    c.setNs(11 * kS);
    EXPECT_EQ(loop.update().mediaNs, 2 * kS + 3 * kMs);
    EXPECT_TRUE(sameBits(loop.frame(), frameAfterStraightRun(2 * kS + 3 * kMs)));
}

TEST(SimLoop, SeekBackAndForwardGiveTheStatesOfAStraightRun) {
    IntegratingModel m;
    VirtualClock c;
    SimLoop loop(m, c, {.start = kT0});
    c.setNs(3 * kS);
    loop.update();
    const long resets = m.resets;
    loop.seekNs(1200 * kMs + 5);  // back: the model is stateful, so it is replayed from 0
    EXPECT_EQ(m.resets, resets + 1);
    EXPECT_TRUE(sameBits(loop.frame(), frameAfterStraightRun(1200 * kMs + 5)));
    loop.seek(kT0.plusSeconds(4.25));  // forward
    EXPECT_TRUE(sameBits(loop.frame(), frameAfterStraightRun(4250 * kMs)));
    // Time then runs on from the seek target.
    c.advanceNs(kS);
    EXPECT_TRUE(sameBits(loop.update(), frameAfterStraightRun(5250 * kMs)));
}

TEST(SimLoop, SeekOnARecordingJumpsWithoutTheStepsBetween) {
    CircleModel m;
    VirtualClock c;
    SimLoop loop(m, c, {.start = kT0});
    long calls = m.calls;
    loop.seekNs(3600 * kS + 7);
    EXPECT_LE(m.calls - calls, 2);
    EXPECT_EQ(loop.frame().step, 3600 * 120);
    loop.seekNs(10 * kS);
    EXPECT_LE(m.calls - calls, 4);
    // Position error of the step Hermite on the circle: r (ωh)⁴/384 = 3e-9 m at 120 Hz.
    EXPECT_LT(glm::length(loop.frame().objects[0].ecefM - CircleModel::at(10.0).ecefM), 1e-6);
}

TEST(SimLoop, LoopWrapsAtTheEndOfTheDataAndOtherwiseStops) {
    SimLoopConfig cfg{.start = kT0, .durationNs = 2500 * kMs, .loop = true};
    {
        IntegratingModel m;
        VirtualClock c;
        SimLoop loop(m, c, cfg);
        c.setNs(2 * kS);
        loop.update();
        const long resets = m.resets;
        c.setNs(3 * kS);
        EXPECT_EQ(loop.update().mediaNs, 500 * kMs);
        EXPECT_EQ(m.resets, resets + 1);
        EXPECT_TRUE(sameBits(loop.frame(), frameAfterStraightRun(500 * kMs)));
        c.setNs(2 * 2500 * kMs + 10 * kMs);  // a second wrap
        EXPECT_EQ(loop.update().mediaNs, 10 * kMs);
        loop.seekNs(-100 * kMs);  // seeking before the start wraps too
        EXPECT_EQ(loop.frame().mediaNs, 2400 * kMs);
    }
    {
        cfg.loop = false;
        IntegratingModel m;
        VirtualClock c;
        SimLoop loop(m, c, cfg);
        c.setNs(9 * kS);
        const SimFrame& f = loop.update();
        EXPECT_EQ(f.mediaNs, 2500 * kMs);  // 2.5 s is step 300: the end is a whole step
        EXPECT_EQ(f.step, 300);
        EXPECT_EQ(f.fraction, 0.0);
        loop.setLoop(true);
        c.setNs(9 * kS + 100 * kMs);
        EXPECT_EQ(loop.update().mediaNs, 100 * kMs);
    }
    {
        // A duration between steps is rounded down to a whole step: 1.004 s → step 120.
        IntegratingModel m;
        VirtualClock c;
        SimLoop loop(m, c, {.start = kT0, .durationNs = 1004 * kMs});
        c.setNs(2 * kS);
        EXPECT_EQ(loop.update().mediaNs, kS);
    }
}

TEST(SimLoop, StepBudgetGivesUpTimeAndCountsIt) {
    IntegratingModel m;
    VirtualClock c;
    SimLoop loop(m, c, {.start = kT0, .maxStepsPerUpdate = 10});
    c.setNs(kS);
    const SimFrame& f = loop.update();
    EXPECT_EQ(m.calls, 12);                  // steps 0..1 from the constructor, 10 more
    EXPECT_EQ(f.mediaNs, loop.stepOffsetNs(10));
    EXPECT_EQ(loop.droppedNs(), kS - loop.stepOffsetNs(10));
    EXPECT_TRUE(sameBits(f, frameAfterStraightRun(loop.stepOffsetNs(10))));
    c.setNs(kS + 10 * kMs);  // media time resumes from where it was shown
    EXPECT_EQ(loop.update().mediaNs, loop.stepOffsetNs(10) + 10 * kMs);
}

TEST(SimLoop, StateBetweenStepsIsC1HermiteAndSlerp) {
    // 10 Hz steps so that the interpolant's error is visible. On the circle the Hermite's
    // error is at most r (ωh)⁴ / 384 = 2.6e-4 m; chord (linear) interpolation would be off
    // by up to r (1 - cos(ωh/2)) = 1.25 m. Constant-rate yaw is slerp's exact case.
    CircleModel m;
    VirtualClock c;
    SimLoop loop(m, c, {.stepRateHz = 10, .start = kT0});
    double worst = 0, worstDeg = 0;
    for (std::int64_t ms = 0; ms <= 3000; ms += 7) {
        c.setNs(ms * kMs);
        const SimFrame& f = loop.update();
        ObjectState truth = CircleModel::at(static_cast<double>(ms) * 1e-3);
        worst = std::max(worst, glm::length(f.objects[0].ecefM - truth.ecefM));
        worstDeg = std::max(worstDeg, angleDeg(f.objects[0].ecefFromBody, truth.ecefFromBody));
    }
    // The bound is per component; on the circle the error is radial, so it holds for the
    // length too (3e-4 m leaves room for that, not for a linear interpolant).
    EXPECT_LT(worst, 3e-4);
    EXPECT_GT(worst, 1e-5);  // the measurement sees the interpolant (it is not sampling steps)
    // 1e-5 deg: the floor of measuring an angle by acos of a dot product near 1.
    EXPECT_LT(worstDeg, 1e-5);
    // C1: the Hermite takes each step's velocity at both ends of its interval, so just
    // before and after a step they agree to 2 ns of acceleration (2e-6 m/s) plus rounding.
    c.setNs(kS - 1);
    glm::dvec3 vBefore = loop.update().objects[0].ecefVelocityMps;
    c.setNs(kS + 1);
    glm::dvec3 vAfter = loop.update().objects[0].ecefVelocityMps;
    EXPECT_LT(glm::length(vBefore - vAfter), 1e-3);
}

TEST(SimLoop, TrajectoryModelSamplesTheInterpolatorAtStepTimes) {
    // SYNTHETIC: two objects flying east along the equator at 200 m/s, sampled at 1 Hz; the
    // second exists only for t in [2, 5] s.
    Trajectory traj;
    for (int k = 0; k < 2; ++k) {
        TrajectoryObject o;
        o.id = std::to_string(k + 1);
        for (int i = k == 0 ? 0 : 2; i <= (k == 0 ? 10 : 5); ++i) {
            TrajectorySample s;
            s.t = kT0.plusSeconds(i);
            s.lonDeg = 10.0 + 200.0 * i / 111319.49;
            s.heightM = 1000.0 + 50.0 * k;
            s.altRef = AltitudeRef::Ellipsoid;
            s.attitude = AttitudeSource::Recorded;
            s.headingDeg = 90.0;
            s.rollDeg = 10.0 * i;
            o.samples.push_back(s);
        }
        traj.objects.push_back(o);
    }
    TrajectoryModel model(traj);
    EXPECT_EQ(model.durationNs(), 10 * kS);
    TrajectoryInterpolator ref0(traj.objects[0]);
    VirtualClock c;
    SimLoop loop(model, c, {.start = model.start(), .durationNs = model.durationNs()});
    for (std::int64_t n : {0, 1, 60, 359, 600, 1199, 1200}) {
        c.setNs(loop.stepOffsetNs(n));
        const SimFrame& f = loop.update();
        auto st = ref0.at(loop.stepTime(n));
        ASSERT_TRUE(st);
        EXPECT_EQ(f.objects[0].ecefM, st->ecefM) << n;  // exactly the interpolator's value
        EXPECT_EQ(f.objects[0].ecefFromBody, st->ecefFromBody) << n;
        const bool second = n >= 240 && n <= 600;
        EXPECT_EQ(f.objects[1].visible, second) << n;
    }
    // Between steps: within 1e-6 m of the interpolator (the step Hermite's own error).
    c.setNs(3 * kS + 4 * kMs + 321);
    const SimFrame& f = loop.update();
    auto st = ref0.at(f.t);
    ASSERT_TRUE(st);
    EXPECT_LT(glm::length(f.objects[0].ecefM - st->ecefM), 1e-6);
    EXPECT_LT(angleDeg(f.objects[0].ecefFromBody, st->ecefFromBody), 1e-4);  // acos floor
    EXPECT_TRUE(f.objects[1].visible);
    // The end of the data is the last frame, still showing the final sample.
    c.setNs(60 * kS);
    const SimFrame& last = loop.update();
    EXPECT_EQ(last.mediaNs, 10 * kS);
    EXPECT_TRUE(last.objects[0].visible);
    EXPECT_EQ(last.objects[0].ecefM, ref0.at(ref0.end())->ecefM);
    // Interpolation options reach the objects: with the tangent Hermite, a step's state has
    // the bits of that interpolator at the step's time (slerp's differ in the last digits).
    TrajectoryModel tangentModel(traj, TrajectoryInterpOptions{.attitude = AttitudeInterp::TangentHermite});
    TrajectoryInterpolator tangent0(traj.objects[0], {.attitude = AttitudeInterp::TangentHermite});
    VirtualClock c2;
    SimLoop loop2(tangentModel, c2, {.start = tangentModel.start(), .durationNs = tangentModel.durationNs()});
    c2.setNs(loop2.stepOffsetNs(301));
    EXPECT_EQ(loop2.update().objects[0].ecefFromBody, tangent0.at(loop2.stepTime(301))->ecefFromBody);
}

TEST(SimLoop, BadConfigurationThrows) {
    IntegratingModel m;
    VirtualClock c;
    EXPECT_THROW((SimLoop(m, c, {.stepRateHz = 0})), std::invalid_argument);
    EXPECT_THROW((SimLoop(m, c, {.speed = {0, 1}})), std::invalid_argument);
    EXPECT_THROW((SimLoop(m, c, {.speed = {1, 2048}})), std::invalid_argument);
    EXPECT_THROW((SimLoop(m, c, {.loop = true})), std::invalid_argument);
    EXPECT_THROW((SimLoop(m, c, {.durationNs = -1})), std::invalid_argument);
    SimLoop ok(m, c, {});
    EXPECT_THROW(ok.setSpeed({1, 0}), std::invalid_argument);
    EXPECT_THROW(ok.setLoop(true), std::invalid_argument);
    EXPECT_THROW((TrajectoryModel(Trajectory{})), std::invalid_argument);
}
