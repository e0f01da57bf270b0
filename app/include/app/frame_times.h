// Frame-time statistics for runs of any length in fixed memory. A run of 10^5 or 10^8
// frames keeps the same ~250 KB: a log-spaced histogram (per bin the count, the sum and
// the largest value seen) for the percentiles and the "1 % low" means, exact running sums
// for the mean, the maximum and the budget misses, and a plot series of at most
// kPlotColumns columns that halves its resolution when it fills (each column the min, max
// and mean of a run of consecutive frames). The exact per-frame values are in frames.csv;
// summarizeFrameTimes() over a vector of them is the slow, obvious reference that the
// tests hold the recorder to.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace skylit::app {

struct FrameTimeSummary {
    std::size_t frames = 0;
    double p50 = 0, p95 = 0, p99 = 0, p999 = 0, maxMs = 0, meanMs = 0;  // frame ms
    // "1 % low": the fps of the mean frame time of the slowest 1 % of frames (at least one
    // frame); likewise 0.1 %.
    double low1Fps = 0, low01Fps = 0;
    double budgetMs = 0;
    std::size_t misses = 0;  // frames over the budget
};

// The reference: percentiles by nearest rank (the smallest value with at least p of the
// frames at or below it), so each is a frame time that occurred; exact. Memory and time
// O(n log n) in frames. Empty input gives zeros.
FrameTimeSummary summarizeFrameTimes(const std::vector<double>& frameMs, double budgetMs);

class FrameTimeRecorder {
public:
    // Bins: from kMinMs to kMaxMs, each kBinRatio times wider than the one below; values
    // below or above go to the end bins (the exact maximum is kept apart).
    static constexpr double kMinMs = 1e-3;      // 1 us
    static constexpr double kMaxMs = 1e6;       // 1000 s
    static constexpr double kBinRatio = 1.002;  // 0.2 % wide
    static constexpr std::size_t kPlotColumns = 1024;

    explicit FrameTimeRecorder(double budgetMs = 16.7);

    // Adds one frame's time in ms (finite, >= 0; a negative or NaN time is counted as 0).
    // O(1), no allocation.
    void add(double ms);

    // Accuracy against summarizeFrameTimes() of the same frames: frames, misses and maxMs
    // exact; meanMs exact up to the rounding of a double sum; each percentile is the
    // largest frame time seen in the bin that holds the nearest-rank frame, so it is a
    // time that occurred, never below the exact one and at most 0.2 % above it (times
    // within kMinMs..kMaxMs); the low-fps figures within 0.2 %.
    FrameTimeSummary summary() const;

    std::size_t frames() const { return frames_; }
    double budgetMs() const { return budgetMs_; }

    struct Column {
        float minMs, maxMs;
        double sumMs;
        std::uint32_t frames;
    };
    // The plot series in frame order; each column spans framesPerColumn() frames (the last
    // one may hold fewer). Up to kPlotColumns frames, one column per frame.
    const std::vector<Column>& columns() const { return columns_; }
    std::uint64_t framesPerColumn() const { return perColumn_; }

private:
    std::size_t binOf(double ms) const;
    double budgetMs_;
    std::vector<std::uint64_t> count_;
    std::vector<double> sum_;
    std::vector<double> maxIn_;
    std::size_t frames_ = 0, misses_ = 0;
    double total_ = 0, max_ = 0;
    std::vector<Column> columns_;
    std::uint64_t perColumn_ = 1;
};

}  // namespace skylit::app
