// The main job as a library call: simulate a scene on a fixed step, render a range of its
// frames headless on the virtual clock (or paced to the wall clock), optionally under the
// frame-budget governor, and write the frames and the profile (app/profile.h) to a folder.
// `skylit run` (cmd_run.cpp) is a thin wrapper; tests call runScene directly.
//
// Frame f is at sim time t_f = start + f / output.frame_rate_hz * time.rate, and is drawn
// by embed::FrameLoop (embed/frame_loop.h), the frame loop every caller shares: the fixed
// steps up to t_f (World::runStepsBefore), the frame's Snapshot, frameFromSnapshot, the
// governor's tiers (if on) and Renderer::render. A sub-range A:B replays frames 0..A-1
// through FrameLoop::skip without drawing them, so the chase camera has the same history
// and frames A..B are bit-identical to those of a full run. Under the virtual clock with
// the governor off, frames do not depend on the thread count or the run
// (tests/app/test_run.cpp). The governor decides from measured times, so with it on the
// frames depend on the machine's speed; it logs every decision.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "app/frame_times.h"
#include "embed/governor.h"
#include "render/renderer.h"
#include "scene/scene_file.h"

namespace skylit::scene {
class World;
struct Snapshot;
}  // namespace skylit::scene

namespace skylit::app {

struct RunResult;

// The governor moved down to the embedding layer (embed/governor.h) so that the library
// API can run it too; the app keeps using it by its old names.
using embed::Governor;
using embed::GovernorEvent;
using embed::GovernorOptions;
using embed::kGovernorTiers;

struct RunOptions {
    std::filesystem::path config;  // scene file; empty (or embedded) runs embeddedDefaultScene()
    bool embedded = false;
    std::filesystem::path embeddedBaseDir;  // resolves the embedded scene's models/ paths
    std::vector<std::string> overrides;     // "section.key=value", as --set
    double countScale = 1.0;                // --scale-counts: every group's count times this (scene_file.h)
    std::filesystem::path out = "out/run";
    std::optional<int> frames;                                   // overrides output.frames
    std::optional<std::pair<std::int64_t, std::int64_t>> range;  // inclusive A:B
    int every = 60;                                              // write every K-th frame's PNG to out/frames (0: none)
    int threads = 0;                                             // render workers, 0: all cores
    // --channel N: draw only the scene's channel of view id N (docs/channels.md), so that N
    // processes can each draw one; its frames go where they go in a run of every channel.
    std::optional<int> channel;
    bool realtime = false;
    bool governor = false;
    // Also encode the rendered frames to DIR/run.mp4 through ffmpeg (raw RGBA on a pipe,
    // at output.frame_rate_hz, the .mp4 container's default encoder, yuv420p). Where
    // ffmpeg is not on PATH the run goes on without it and RunResult::notes says so.
    bool video = false;
    // Frames (governor on) also rendered ungoverned to measure the error cost (PSNR);
    // every psnrEvery-th frame of the range, 0: none.
    int psnrEvery = 100;
    bool writeProfile = true;
    bool keepFrames = false;  // tests: keep every frame's colour in RunResult::frames
    // Keep each FrameRecord and GovernorEvent in RunResult (memory grows with the frame
    // count; the CLI turns it off, the profile is streamed either way).
    bool keepRecords = true;
    std::function<void(std::int64_t done, std::int64_t total)> progress;  // may be empty
    // Live input (app/live_input.h): poseSource is called at the start of every frame to
    // set held poses in the World (FrameLoop::setPoseSource); finishHook once after the
    // last frame, before the profile is written, to add its report to the result.
    // snapshotObserver sees each drawn frame's Snapshot (tests). All may be empty.
    std::function<void(scene::World&)> poseSource;
    std::function<void(const scene::Snapshot&)> snapshotObserver;
    std::function<void(RunResult&)> finishHook;
    // A synchronous IG (a cigi spec's `sync`, docs/cigi.md): beforeFrame is called before
    // each drawn frame, outside its timing, to wait (bounded) for the host's next frame; the
    // frames are then not paced to the wall clock (realtime is off). May be empty.
    std::function<void()> beforeFrame;
    // The host frame the frame just drawn shows (frames.csv's host_frame; -1: none). May
    // be empty (every frame -1).
    std::function<std::int64_t()> hostFrame;
    // The host view a live input draws (a cigi spec's view=N): a scene with [[channels]]
    // and no --channel then draws the channel of that id alone; a scene of the default
    // channel only is unchanged (the live input makes view N its camera).
    std::optional<int> viewChannel;
};

// Per frame, everything frames.csv holds.
struct FrameRecord {
    std::int64_t frame = 0;
    std::string simTimeIso;
    double simMs = 0, sceneMs = 0, governorMs = 0;
    double predictedMs = 0;  // the governor's prediction of totalMs (0 when off)
    render::FrameStats render;
    double totalMs = 0;  // sim + scene + governor + render total
    // Per drawn channel (RunResult::channelIds), its render's total ms; `render` is their sum.
    std::vector<double> channelRenderMs;
    std::vector<std::uint32_t> objectsPerTier;  // governor tiers (all at tier 0 when off)
    std::uint64_t objectsUnposed = 0;           // left unposed, outside the view (embed::FrameOutcome)
    double wallStartUs = 0;                     // from the run's start, for the trace
    std::int64_t hostFrame = -1;                // the live host frame it shows (RunOptions::hostFrame)
    std::int64_t wallUnixUs = 0;                // its start on CLOCK_REALTIME, us since 1970 (to pair processes)
};

struct PsnrSample {
    std::int64_t frame = 0;
    double psnrDb = 0;
    double meanAbs = 0;
    int maxAbs = 0;
};

// One live input's counters and latency for the summary (app/live_input.h).
struct LiveInputReport {
    std::string spec;
    int port = 0;
    std::string object;  // the scene object it drives
    long received = 0, accepted = 0;
    long restarts = 0;  // times the stream started afresh (a reset, a reposition, a new sender)
    std::vector<std::pair<std::string, long>> dropped;  // per reason, every reason listed
    std::string sender;  // the address:port the stream is locked to; empty before any packet
    double renderDelayMs = 0, latencyMeanMs = 0, latencyMaxMs = 0;
    long framesInterpolated = 0, framesExtrapolated = 0, framesHeld = 0, framesEarly = 0, framesEmpty = 0;
};

struct RunResult {
    std::string source;  // scene name
    int width = 0, height = 0;
    double budgetMs = 0;
    int threads = 0;
    double warmupMs = 0;  // the untimed first render (builds the light textures)
    // Resident set size after the warm-up, after the first 1000 frames (0 if fewer) and
    // after the last frame (before the profile is finished), KiB: from the second to the
    // third, memory should stay flat however long the run.
    double rssAfterWarmupKiB = 0, rssSettledKiB = 0, rssEndKiB = 0;
    // totalMs of each frame of the range, for the statistics and the plot, in fixed memory.
    FrameTimeRecorder frameTimes;
    // The channels drawn (view ids, in the scene's order; one, id 0, for a scene without
    // [[channels]]), their sizes, and each one's render ms per frame. channelsInScene: how
    // many the scene has (--channel draws one of them).
    std::vector<int> channelIds;
    std::vector<std::pair<int, int>> channelSizes;
    std::vector<FrameTimeRecorder> channelTimes;
    std::size_t channelsInScene = 1;
    std::int64_t firstFrame = 0, lastFrame = -1;
    std::size_t governorDecisions = 0;
    std::size_t governorReversals = 0;          // changes undoing the same object's previous one (flicker)
    std::vector<FrameRecord> records;           // keepRecords
    std::vector<GovernorEvent> governorEvents;  // keepRecords
    std::vector<PsnrSample> psnr;
    std::vector<std::string> tierNames;
    std::vector<std::vector<std::uint32_t>> frames;  // keepFrames: colour per frame of the range (the first channel)
    std::vector<std::string> written;                // files written, for the summary
    std::vector<std::string> notes;                  // things a person should be told (no ffmpeg)
    std::vector<LiveInputReport> liveInputs;         // --listen, one per port
};

// Runs the scene. Throws InputError for a bad scene, range or an output folder that
// cannot be written (checked before any work starts); std::runtime_error when a write
// fails mid-run.
RunResult runScene(const RunOptions& options);

// The scene a RunOptions names (config, embedded, overrides), before --frames applies.
// Throws InputError as runScene does; `skylit view` loads its scene through it too.
scene::SceneConfig loadRunConfig(const RunOptions& options);

// Keeps only the channel of view id `id` in cfg.channels (--channel of run, profile and
// view); throws InputError naming the ids the scene has when none is `id`.
void pickChannel(scene::SceneConfig& cfg, int id);

// The first executable `name` in the folders of $PATH, or nothing.
std::optional<std::filesystem::path> findOnPath(const std::string& name);

// Parses "A:B" (inclusive, 0 <= A <= B); throws InputError naming `flag` otherwise.
std::pair<std::int64_t, std::int64_t> parseFrameRange(const std::string& flag, const std::string& text);
// The factor of --scale-counts: a decimal number, all of `text`, finite and > 0 (a scaled
// count above the limits is refused when the scene is loaded). Throws InputError otherwise.
double parseCountScale(const std::string& text);

}  // namespace skylit::app
