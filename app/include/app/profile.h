// The profile of a run, in files a person (and a tool) can read: frames.csv (per frame),
// summary.json and summary.md (frame-time statistics, governor error cost, machine),
// trace.json (Chrome trace-event format: opens in Perfetto or chrome://tracing), and
// frametimes.svg (frame times against the budget line). Each file is written to a
// temporary name in the same folder and renamed into place, so a reader never sees half a
// file; a failed write throws std::runtime_error naming the file.
#pragma once

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "app/frame_times.h"
#include "app/run.h"

namespace skylit::app {

struct MachineInfo {
    std::string cpuModel;   // /proc/cpuinfo "model name", or "unknown"
    unsigned cores = 0;     // std::thread::hardware_concurrency
    std::string compiler;   // __VERSION__
    std::string buildType;  // "Release (NDEBUG, optimized)" etc., from the macros this file saw
    std::string rasterKernel;
};
MachineInfo machineInfo();

// Writes the profile into `dir` (created if needed) as the run goes, so that memory does
// not grow with the frame count: frames.csv and trace.json are streamed to temporary
// names and renamed into place by finish(), which also writes summary.json, summary.md
// and frametimes.svg from the RunResult (its frame-time recorder and counters). A writer destroyed
// before finish() removes its temporary files. Write errors throw std::runtime_error
// naming the file.
class ProfileWriter {
public:
    // channelIds: with two or more, frames.csv has a column ch<id>_render_ms per channel
    // after the others (FrameRecord::channelRenderMs); empty or one: no such columns.
    explicit ProfileWriter(const std::filesystem::path& dir, const std::vector<int>& channelIds = {});
    ~ProfileWriter();
    ProfileWriter(const ProfileWriter&) = delete;
    ProfileWriter& operator=(const ProfileWriter&) = delete;
    void frame(const FrameRecord& record);
    void event(const GovernorEvent& event);
    std::vector<std::string> finish(const RunResult& result);  // the paths written

private:
    void check();
    std::filesystem::path dir_;
    std::ofstream csv_, trace_;
    std::size_t channelColumns_ = 0;
    bool finished_ = false;
};

// `skylit profile`'s exit code: 3 when the p99 frame time exceeds the budget, else 0.
int profileExitCode(const RunResult& result);

// The summary table printed at the end of a run.
std::string summaryTable(const RunResult& result);

}  // namespace skylit::app
