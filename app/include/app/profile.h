// The profile of a run, in files a person (and a tool) can read: frames.csv (per frame),
// summary.json and summary.md (frame-time statistics, governor error cost, machine),
// trace.json (Chrome trace-event format: opens in Perfetto or chrome://tracing), and
// frametimes.svg (frame times against the budget line). Each file is written to a
// temporary name in the same folder and renamed into place, so a reader never sees half a
// profile; a failed write throws std::runtime_error naming the file.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "app/run.h"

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

// Percentiles by nearest rank (the smallest value with at least p of the frames at or
// below it), so each is a frame time that occurred. Empty input gives zeros.
FrameTimeSummary summarizeFrameTimes(const std::vector<double>& frameMs, double budgetMs);

struct MachineInfo {
    std::string cpuModel;   // /proc/cpuinfo "model name", or "unknown"
    unsigned cores = 0;     // std::thread::hardware_concurrency
    std::string compiler;   // __VERSION__
    std::string buildType;  // "Release (NDEBUG, optimized)" etc., from the macros this file saw
    std::string rasterKernel;
};
MachineInfo machineInfo();

// Writes the five profile files into `dir` (created if needed); returns their paths.
std::vector<std::string> writeProfile(const RunResult& result, const std::filesystem::path& dir);

// `skylit profile`'s exit code: 3 when the p99 frame time exceeds the budget, else 0.
int profileExitCode(const RunResult& result);

// The summary table printed at the end of a run.
std::string summaryTable(const RunResult& result);

}  // namespace skylit::app
