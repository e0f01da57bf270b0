// `skylit run [CONFIG]`: the main job. Parses the options into RunOptions, draws a
// progress bar on stderr when stderr is a terminal, calls runScene (app/run.h) and prints
// the summary table on stdout. Headless: no window, GLFW is never initialised here.
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "app/profile.h"
#include "app/run.h"
#include "commands.h"
#include "sim/error.h"

namespace skylit::app {

void registerRunCommand(CLI::App& root, int& exitCode) {
    struct Args {
        std::string config = "config/default.toml";
        bool embedded = false, realtime = false, governor = false;
        std::string out = "out/run", frames, range;
        int every = 60, threads = 0, psnrEvery = 100;
        std::vector<std::string> sets;
    };
    auto args = std::make_shared<Args>();
    auto* run = root.add_subcommand(
        "run",
        "The main job: simulate and render a scene headless, writing frames and a profile.\n"
        "Fixed-step sim at time.step_hz (default 120 Hz). World has no interpolation between steps, so each\n"
        "frame samples the World at its own instant (frame / output.frame_rate_hz on the virtual clock); the\n"
        "steps drive the chase camera's lag. With the virtual clock (default) and the governor off, frames are\n"
        "bit-identical across runs and thread counts, and --frames A:B gives the same frames as a full run.\n"
        "Writes DIR/profile/{frames.csv,summary.json,summary.md,trace.json,frametimes.svg} and every K-th\n"
        "frame as DIR/frames/frame_NNNNNN.png. See docs/run.md.");
    auto* cfgOpt = run->add_option("CONFIG", args->config, "Scene file (config/README.md); when absent, the embedded default")
                       ->capture_default_str();
    run->add_flag("--embedded", args->embedded, "Run the built-in default scene (scene::embeddedDefaultScene)");
    run->add_option("--out", args->out, "Output folder")->capture_default_str();
    run->add_option("--frames", args->frames, "N: frames to run (overrides output.frames); A:B: exactly frames A..B");
    run->add_option("--frames-range", args->range, "A:B: exactly frames A..B (both included), as in a full run");
    run->add_option("--every", args->every, "Write every K-th frame's PNG to DIR/frames (0: none)")
        ->check(CLI::Range(0, 10000000))->capture_default_str();
    run->add_option("--threads", args->threads, "Render threads (0: all cores); frames do not depend on it")
        ->check(CLI::Range(0, 256))->capture_default_str();
    run->add_option("--set", args->sets, "Override a scene key: section.key=value (repeatable), e.g. output.width=640");
    run->add_flag("--realtime", args->realtime, "Pace frames to the wall clock (default: virtual clock, as fast as possible)");
    run->add_flag("--governor", args->governor,
                  "Hold the frame budget by degrading objects' LOD and shading (frames then depend on measured times)");
    run->add_option("--psnr-every", args->psnrEvery,
                    "With --governor: every K-th frame also rendered ungoverned, PSNR in summary (0: none)")
        ->check(CLI::Range(0, 10000000))->capture_default_str();
    run->footer(
        "\nExamples:\n"
        "  skylit run                                            # config/default.toml, 600 frames\n"
        "  skylit run config/stress.toml --governor --frames 300\n"
        "  skylit run --embedded --set output.width=640 --set output.height=360 --every 0\n"
        "  parallel skylit run --frames {} --out out/part{#} ::: 0:299 300:599   # one run split in two\n");
    run->callback([args, cfgOpt, &exitCode] {
        RunOptions o;
        o.config = args->config;
        // No CONFIG given and no default file here: the embedded scene.
        o.embedded = args->embedded || (cfgOpt->count() == 0 && !std::filesystem::exists(o.config));
        o.overrides = args->sets;
        o.out = args->out;
        if (!args->frames.empty()) {
            if (args->frames.find(':') != std::string::npos) {
                o.range = parseFrameRange("--frames", args->frames);
            } else {
                try {
                    std::size_t used = 0;
                    const int n = std::stoi(args->frames, &used);
                    if (used != args->frames.size() || n < 1) throw std::invalid_argument("n");
                    o.frames = n;
                } catch (const std::exception&) {
                    throw InputError("--frames '" + args->frames + "': expected a frame count N >= 1 or a range A:B");
                }
            }
        }
        if (!args->range.empty()) o.range = parseFrameRange("--frames-range", args->range);
        o.every = args->every;
        o.threads = args->threads;
        o.realtime = args->realtime;
        o.governor = args->governor;
        o.psnrEvery = args->psnrEvery;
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
        const RunResult r = runScene(o);
        std::cout << r.source << ": " << r.width << "x" << r.height << ", " << r.threads << " threads"
                  << (o.governor ? ", governor on (" + std::to_string(r.governorEvents.size()) + " tier changes)" : "")
                  << "\n\n"
                  << summaryTable(r) << "\nProfile: " << (o.out / "profile").string() << "/summary.md\n";
        exitCode = 0;
    });
}

}  // namespace skylit::app
