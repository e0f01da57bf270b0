// The fixed-memory frame-time recorder against the exact reference over the same frames.
#include <gtest/gtest.h>

#include <random>

#include "app/frame_times.h"

namespace skylit::app {
namespace {

void expectWithinBin(double got, double exact, const char* what) {
    // Never below the exact nearest-rank value, at most one bin (0.2 %) above it.
    EXPECT_GE(got, exact) << what;
    EXPECT_LE(got, exact * FrameTimeRecorder::kBinRatio) << what;
}

TEST(FrameTimeRecorder, MatchesTheExactReferenceWithinOneBin) {
    std::mt19937_64 rng(7);
    // Log-normal around 5 ms with a heavy tail of spikes, as frame times are.
    std::lognormal_distribution<double> body(std::log(5.0), 0.3);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (const std::size_t n : {1u, 7u, 999u, 1000u, 100000u}) {
        FrameTimeRecorder rec(16.7);
        std::vector<double> all;
        for (std::size_t i = 0; i < n; ++i) {
            const double ms = u(rng) < 0.02 ? 20.0 + 100.0 * u(rng) : body(rng);
            rec.add(ms);
            all.push_back(ms);
        }
        const FrameTimeSummary a = rec.summary(), e = summarizeFrameTimes(all, 16.7);
        SCOPED_TRACE(n);
        EXPECT_EQ(a.frames, e.frames);
        EXPECT_EQ(a.misses, e.misses);
        EXPECT_EQ(a.maxMs, e.maxMs);
        EXPECT_NEAR(a.meanMs, e.meanMs, 1e-9 * e.meanMs);
        expectWithinBin(a.p50, e.p50, "p50");
        expectWithinBin(a.p95, e.p95, "p95");
        expectWithinBin(a.p99, e.p99, "p99");
        expectWithinBin(a.p999, e.p999, "p99.9");
        EXPECT_NEAR(a.low1Fps, e.low1Fps, 0.002 * e.low1Fps);
        EXPECT_NEAR(a.low01Fps, e.low01Fps, 0.002 * e.low01Fps);
    }
}

TEST(FrameTimeRecorder, PlotColumnsStayBoundedAndKeepSpikes) {
    FrameTimeRecorder rec(16.7);
    const std::size_t n = 100000;
    for (std::size_t i = 0; i < n; ++i) rec.add(i == 77777 ? 250.0 : 4.0);
    const auto& cols = rec.columns();
    EXPECT_LE(cols.size(), FrameTimeRecorder::kPlotColumns);
    EXPECT_GT(cols.size(), FrameTimeRecorder::kPlotColumns / 2);
    std::uint64_t frames = 0;
    float top = 0;
    for (const auto& c : cols) {
        frames += c.frames;
        top = std::max(top, c.maxMs);
        EXPECT_LE(c.frames, rec.framesPerColumn());
    }
    EXPECT_EQ(frames, n);
    EXPECT_EQ(top, 250.0f);  // a single slow frame survives every merge
    const auto& spike = cols[77777 / rec.framesPerColumn()];
    EXPECT_EQ(spike.maxMs, 250.0f);
    EXPECT_EQ(spike.minMs, 4.0f);
}

TEST(FrameTimeRecorder, ShortRunsPlotEveryFrame) {
    FrameTimeRecorder rec(16.7);
    for (int i = 0; i < 10; ++i) rec.add(i);
    ASSERT_EQ(rec.columns().size(), 10u);
    EXPECT_EQ(rec.framesPerColumn(), 1u);
    EXPECT_EQ(rec.columns()[3].maxMs, 3.0f);
}

TEST(FrameTimeRecorder, NonFiniteAndOutOfRangeTimes) {
    FrameTimeRecorder rec(16.7);
    rec.add(std::numeric_limits<double>::quiet_NaN());
    rec.add(-1.0);
    rec.add(1e-9);
    rec.add(5e6);  // above the top bin: still counted, max exact
    const FrameTimeSummary s = rec.summary();
    EXPECT_EQ(s.frames, 4u);
    EXPECT_EQ(s.maxMs, 5e6);
    EXPECT_EQ(s.p999, 5e6);
    EXPECT_EQ(s.misses, 1u);
    EXPECT_EQ(s.p50, 1e-9);
}

TEST(FrameTimeRecorder, EmptyGivesZeros) {
    const FrameTimeSummary s = FrameTimeRecorder(16.7).summary();
    EXPECT_EQ(s.frames, 0u);
    EXPECT_EQ(s.p99, 0.0);
}

}  // namespace
}  // namespace skylit::app
