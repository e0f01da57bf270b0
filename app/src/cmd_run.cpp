// `skylit run [CONFIG]`, the main job, and `skylit profile [CONFIG]`, the same run without
// images that exits 3 when p99 is over the budget. Each parses its options into
// RunOptions, draws a progress bar on stderr when stderr is a terminal, calls runScene
// (app/run.h) and prints the summary table on stdout. Headless: no window, GLFW is never
// initialised here.
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "app/live_input.h"
#include "app/profile.h"
#include "app/run.h"
#include "base/error.h"
#include "commands.h"

namespace skylit::app {

namespace {

struct Args {
    std::string config = "config/default.toml";
    bool embedded = false, realtime = false, governor = false, video = false;
    std::string out = "out/run", frames, range, scaleCounts;
    int every = 60, threads = 0, psnrEvery = 100;
    int channel = -1;  // --channel: a view id, -1: every channel
    std::vector<std::string> sets;
    std::vector<std::string> listen;  // native-fdm:udp:[HOST:]PORT[,from=...] (one per aircraft) or cigi:udp:...
};

// The options `run` and `profile` share; `profile` has no --every (it writes no frames).
CLI::Option* addSharedOptions(CLI::App* sub, Args& a, bool frames) {
    auto* cfgOpt = sub->add_option("CONFIG", a.config,
                                   "Scene file (config/README.md); when absent, the embedded default")
                       ->capture_default_str();
    sub->add_flag("--embedded", a.embedded, "Run the built-in default scene (scene::embeddedDefaultScene)");
    sub->add_option("--out", a.out, "Output folder")->capture_default_str();
    sub->add_option("--frames", a.frames, "N: frames to run (overrides output.frames); A:B: exactly frames A..B");
    sub->add_option("--frames-range", a.range, "A:B: exactly frames A..B (both included), as in a full run");
    if (frames) {
        sub->add_flag("--video", a.video,
                      "Also write DIR/run.mp4 through ffmpeg, which must be on PATH (exit 2 at start-up when not)");
        sub->add_option("--every", a.every, "Write every K-th frame's PNG to DIR/frames (0: none)")
            ->check(CLI::Range(0, 10000000))
            ->capture_default_str();
    }
    sub->add_option("--threads", a.threads, "Render threads (0: all cores); frames do not depend on it")
        ->check(CLI::Range(0, 256))
        ->capture_default_str();
    sub->add_option("--channel", a.channel,
                    "Draw only the scene's channel of this view id ([[channels]], docs/channels.md); "
                    "frames go to DIR/frames/ch<id>/ as in a run of every channel")
        ->check(CLI::Range(0, 65535));
    sub->add_option("--set", a.sets, "Override a scene key: section.key=value (repeatable), e.g. output.width=640");
    sub->add_option("--scale-counts", a.scaleCounts,
                    "F: multiply every object group's count by F (rounded, at least 1; trajectories "
                    "keep theirs), e.g. 0.1 for a tenth of the scene (docs/run.md)");
    sub->add_flag("--realtime", a.realtime,
                  "Pace frames to the wall clock (default: virtual clock, as fast as possible)");
    sub->add_flag("--governor", a.governor,
                  "Hold the frame budget by degrading objects' LOD and shading (frames then depend "
                  "on measured times)");
    sub->add_option("--psnr-every", a.psnrEvery,
                    "With --governor: every K-th frame also rendered ungoverned, PSNR in summary (0: none)")
        ->check(CLI::Range(0, 10000000))
        ->capture_default_str();
    sub->add_option("--listen", a.listen,
                    "native-fdm:udp:[HOST:]PORT[,from=ADDR[:PORT]]: drive the scene's k-th object "
                    "from the k-th FlightGear native-FDM stream (repeatable; implies --realtime; "
                    "docs/live-input.md); or cigi:udp:[HOST:]PORT[,reply=ADDR:PORT][,view=N][,sync]: be "
                    "a CIGI 3.3 image generator, its entities driving the next objects in the order they "
                    "first appear, each host view placing the channel of its id, a Start of Frame sent "
                    "each frame; view=N draws host view N, sync one frame per host frame (run only; "
                    "docs/cigi.md)");
    return cfgOpt;
}

RunOptions toRunOptions(const Args& a, const CLI::Option* cfgOpt) {
    RunOptions o;
    o.config = a.config;
    // No CONFIG given and no default file here: the embedded scene.
    o.embedded = a.embedded || (cfgOpt->count() == 0 && !std::filesystem::exists(o.config));
    if (o.embedded) o.embeddedBaseDir = embeddedBaseDir();
    o.overrides = a.sets;
    if (!a.scaleCounts.empty()) o.countScale = parseCountScale(a.scaleCounts);
    o.out = a.out;
    if (!a.frames.empty()) {
        if (a.frames.find(':') != std::string::npos) {
            o.range = parseFrameRange("--frames", a.frames);
        } else {
            try {
                std::size_t used = 0;
                const int n = std::stoi(a.frames, &used);
                if (used != a.frames.size() || n < 1) throw std::invalid_argument("n");
                o.frames = n;
            } catch (const std::exception&) {
                throw InputError("--frames '" + a.frames + "': expected a frame count N >= 1 or a range A:B");
            }
        }
    }
    if (!a.range.empty()) o.range = parseFrameRange("--frames-range", a.range);
    o.every = a.every;
    o.threads = a.threads;
    if (a.channel >= 0) o.channel = a.channel;
    o.realtime = a.realtime;
    o.governor = a.governor;
    o.psnrEvery = a.psnrEvery;
    o.video = a.video;
    o.keepRecords = false;  // the profile is streamed; memory stays flat on long runs
    if (isatty(STDERR_FILENO)) {
        o.progress = [](std::int64_t done, std::int64_t total) {
            const int width = 40;
            const int filled = static_cast<int>(static_cast<double>(width) * static_cast<double>(done) /
                                                static_cast<double>(total));
            std::fprintf(stderr, "\r[%.*s%*s] %lld/%lld", filled, "########################################",
                         width - filled, "", static_cast<long long>(done), static_cast<long long>(total));
            if (done == total) std::fputc('\n', stderr);
            std::fflush(stderr);
        };
    }
    return o;
}

void printSummary(const RunOptions& o, const RunResult& r) {
    std::cout << r.source << ": " << r.width << "x" << r.height << ", " << r.threads << " threads"
              << (o.governor ? ", governor on (" + std::to_string(r.governorDecisions) + " tier changes)" : "")
              << "\n\n"
              << summaryTable(r) << "\nProfile: " << (o.out / "profile").string() << "/summary.md\n";
    for (const auto& note : r.notes) std::cout << "Note: " << note << "\n";
}

// The --listen streams, bound before the run so that a bad spec or a port in use fails at
// once; null without --listen. It must outlive the run (the hooks point into it).
std::unique_ptr<LiveInputs> attachLiveInputs(const Args& a, RunOptions& o) {
    if (a.listen.empty()) return nullptr;
    auto live = std::make_unique<LiveInputs>(a.listen);
    live->attach(o);
    // The bound ports, for a host to be pointed at (a spec's port 0 lets the system pick).
    for (std::size_t i = 0; i < live->size(); ++i)
        std::cerr << "skylit: " << live->listener(i).endpoint().spec << ": listening on UDP port "
                  << live->listener(i).port() << std::endl;
    for (std::size_t i = 0; i < live->cigiSize(); ++i)
        std::cerr << "skylit: " << live->cigiListener(i).endpoint().spec << ": listening on UDP port "
                  << live->cigiListener(i).port() << std::endl;
    return live;
}

}  // namespace

// Where the embedded scene's models/ paths are resolved: the current folder when it has a
// models/ folder, else the folder two above the executable (build/app/skylit in a
// checkout), else the current folder (and the error then names the missing model).
std::filesystem::path embeddedBaseDir() {
    std::error_code ec;
    const auto cwd = std::filesystem::current_path();
    if (std::filesystem::is_directory(cwd / "models", ec)) return cwd;
    const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (!ec) {
        const auto root = exe.parent_path().parent_path().parent_path();
        if (std::filesystem::is_directory(root / "models", ec)) return root;
    }
    return cwd;
}

void registerRunCommand(CLI::App& root, int& exitCode) {
    auto args = std::make_shared<Args>();
    auto* run = root.add_subcommand(
        "run",
        "The main job: simulate and render a scene headless, writing frames and a profile.\n"
        "Fixed-step sim at time.step_hz (default 120 Hz). World has no interpolation between "
        "steps, so each\n"
        "frame samples the World at its own instant (frame / output.frame_rate_hz on the virtual "
        "clock); the\n"
        "steps drive the chase camera's lag. With the virtual clock (default) and the governor "
        "off, frames are\n"
        "bit-identical across runs and thread counts, and --frames A:B gives the same frames as a "
        "full run.\n"
        "Writes DIR/profile/{frames.csv,summary.json,summary.md,trace.json,frametimes.svg} and "
        "every K-th\n"
        "frame as DIR/frames/frame_NNNNNN.png. See docs/run.md.");
    const CLI::Option* cfgOpt = addSharedOptions(run, *args, true);
    run->footer(
        "\nExamples:\n"
        "  skylit run                                            # config/default.toml, 600 "
        "frames\n"
        "  skylit run config/stress.toml --governor --frames 300\n"
        "  skylit run --embedded --set output.width=640 --set output.height=360 --every 0\n"
        "  parallel skylit run --frames {} --out out/part{#} ::: 0:299 300:599   # one run split "
        "in two\n");
    run->callback([args, cfgOpt, &exitCode] {
        RunOptions o = toRunOptions(*args, cfgOpt);
        const auto live = attachLiveInputs(*args, o);
        const RunResult r = runScene(o);
        printSummary(o, r);
        printLiveInputs(r.liveInputs);
        exitCode = 0;
    });

    // `profile`: the same run without images, for performance checks in CI.
    auto pargs = std::make_shared<Args>();
    pargs->out = "out/profile";
    auto* prof = root.add_subcommand("profile",
                                     "The run without images, for performance checks in CI: writes "
                                     "DIR/profile/ as `run` does and exits\n"
                                     "with code 3 when the p99 frame time exceeds the scene's "
                                     "budget (budget.frame_ms). See docs/run.md.");
    const CLI::Option* pcfgOpt = addSharedOptions(prof, *pargs, false);
    prof->callback([pargs, pcfgOpt, &exitCode] {
        RunOptions o = toRunOptions(*pargs, pcfgOpt);
        o.every = 0;
        const auto live = attachLiveInputs(*pargs, o);
        const RunResult r = runScene(o);
        printSummary(o, r);
        printLiveInputs(r.liveInputs);
        exitCode = profileExitCode(r);
        if (exitCode == 3) std::cout << "p99 over the budget: exit 3\n";
    });
}

}  // namespace skylit::app
