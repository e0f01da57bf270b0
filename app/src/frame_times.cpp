// Frame-time statistics (app/frame_times.h): the exact reference over a vector, and the
// fixed-memory recorder that runs of any length use.
#include "app/frame_times.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace skylit::app {

namespace {

double nearestRank(const std::vector<double>& sorted, double p) {
    const double rank = std::ceil(p * static_cast<double>(sorted.size()));
    const auto i = static_cast<std::size_t>(std::clamp(rank, 1.0, static_cast<double>(sorted.size())));
    return sorted[i - 1];
}

// How many of n frames the "share low" figure averages: at least one.
std::size_t lowCount(std::size_t n, double share) {
    return std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(share * static_cast<double>(n))));
}

double fpsOfMean(double sumMs, std::size_t n) {
    const double mean = sumMs / static_cast<double>(n);
    return mean > 0.0 ? 1000.0 / mean : 0.0;
}

const double kLogRatio = std::log(FrameTimeRecorder::kBinRatio);
const std::size_t kBins = static_cast<std::size_t>(
                              std::ceil(std::log(FrameTimeRecorder::kMaxMs / FrameTimeRecorder::kMinMs) / kLogRatio)) +
                          2;

}  // namespace

FrameTimeSummary summarizeFrameTimes(const std::vector<double>& frameMs, double budgetMs) {
    FrameTimeSummary s;
    s.budgetMs = budgetMs;
    s.frames = frameMs.size();
    if (frameMs.empty()) return s;
    std::vector<double> sorted = frameMs;
    std::sort(sorted.begin(), sorted.end());
    s.p50 = nearestRank(sorted, 0.50);
    s.p95 = nearestRank(sorted, 0.95);
    s.p99 = nearestRank(sorted, 0.99);
    s.p999 = nearestRank(sorted, 0.999);
    s.maxMs = sorted.back();
    s.meanMs = std::accumulate(sorted.begin(), sorted.end(), 0.0) / static_cast<double>(sorted.size());
    for (const double share : {0.01, 0.001}) {
        const std::size_t n = lowCount(sorted.size(), share);
        const double tail = std::accumulate(sorted.end() - static_cast<std::ptrdiff_t>(n), sorted.end(), 0.0);
        (share == 0.01 ? s.low1Fps : s.low01Fps) = fpsOfMean(tail, n);
    }
    s.misses = static_cast<std::size_t>(
        std::count_if(sorted.begin(), sorted.end(), [&](double v) { return v > budgetMs; }));
    return s;
}

FrameTimeRecorder::FrameTimeRecorder(double budgetMs)
    : budgetMs_(budgetMs), count_(kBins, 0), sum_(kBins, 0.0), maxIn_(kBins, 0.0) {
    columns_.reserve(kPlotColumns);
}

std::size_t FrameTimeRecorder::binOf(double ms) const {
    // Bin 0 holds everything below kMinMs, bin i >= 1 [kMinMs r^(i-1), kMinMs r^i).
    if (!(ms >= kMinMs)) return 0;
    const double i = std::floor(std::log(ms / kMinMs) / kLogRatio) + 1.0;
    return static_cast<std::size_t>(std::min(i, static_cast<double>(kBins - 1)));
}

void FrameTimeRecorder::add(double ms) {
    if (!(ms >= 0.0) || !std::isfinite(ms)) ms = 0.0;
    const std::size_t b = binOf(ms);
    ++count_[b];
    sum_[b] += ms;
    maxIn_[b] = std::max(maxIn_[b], ms);
    ++frames_;
    total_ += ms;
    max_ = std::max(max_, ms);
    if (ms > budgetMs_) ++misses_;

    if (columns_.empty() || columns_.back().frames == perColumn_) {
        if (columns_.size() == kPlotColumns) {
            // Full: merge neighbours, so each column spans twice the frames.
            for (std::size_t i = 0; i < kPlotColumns / 2; ++i) {
                const Column& a = columns_[2 * i];
                const Column& c = columns_[2 * i + 1];
                columns_[i] = {std::min(a.minMs, c.minMs), std::max(a.maxMs, c.maxMs), a.sumMs + c.sumMs,
                               a.frames + c.frames};
            }
            columns_.resize(kPlotColumns / 2);
            perColumn_ *= 2;
        }
        if (columns_.empty() || columns_.back().frames == perColumn_) {
            columns_.push_back({static_cast<float>(ms), static_cast<float>(ms), 0.0, 0});
        }
    }
    Column& c = columns_.back();
    c.minMs = std::min(c.minMs, static_cast<float>(ms));
    c.maxMs = std::max(c.maxMs, static_cast<float>(ms));
    c.sumMs += ms;
    ++c.frames;
}

FrameTimeSummary FrameTimeRecorder::summary() const {
    FrameTimeSummary s;
    s.budgetMs = budgetMs_;
    s.frames = frames_;
    if (frames_ == 0) return s;
    s.maxMs = max_;
    s.meanMs = total_ / static_cast<double>(frames_);
    s.misses = misses_;
    const std::pair<double, double*> ranks[] = {{0.50, &s.p50}, {0.95, &s.p95}, {0.99, &s.p99}, {0.999, &s.p999}};
    for (const auto& [p, out] : ranks) {
        const double rank = std::clamp(std::ceil(p * static_cast<double>(frames_)), 1.0, static_cast<double>(frames_));
        const auto k = static_cast<std::uint64_t>(rank);
        std::uint64_t seen = 0;
        for (std::size_t b = 0; b < kBins; ++b) {
            seen += count_[b];
            if (seen >= k) {
                *out = maxIn_[b];
                break;
            }
        }
    }
    for (const double share : {0.01, 0.001}) {
        const std::size_t n = lowCount(frames_, share);
        std::size_t left = n;
        double tail = 0.0;
        for (std::size_t b = kBins; b-- > 0 && left > 0;) {
            if (count_[b] == 0) continue;
            if (count_[b] <= left) {
                tail += sum_[b];
                left -= count_[b];
            } else {
                // Part of a bin: its slowest frames, estimated by the bin's mean (within the
                // bin's 0.2 %); the slowest of them is known exactly.
                const double mean = sum_[b] / static_cast<double>(count_[b]);
                tail += maxIn_[b] + mean * static_cast<double>(left - 1);
                left = 0;
            }
        }
        (share == 0.01 ? s.low1Fps : s.low01Fps) = fpsOfMean(tail, n);
    }
    return s;
}

}  // namespace skylit::app
