// Google Benchmark case for display channels (docs/channels.md): config/three-channel.toml
// drawn with its three 1280x720 channels and with its forward channel alone, alternating
// frame by frame in one process (three, one, three, one, ...), so that the two see the same
// load; the counters are each kind's median frame (the whole FrameLoop::frame: steps,
// snapshot, conversion and the renders) and their ratio, the figure of the goal
// (at most 2.2). One FrameLoop draws both, 2 render threads; the forward channel is put
// first in the three-channel request so that it is view 0 in both (the renderer's tile-row
// schedule is kept per view). Frames run through the scene's first 600 instants and wrap.
// Run from the repository root (the scene file is read from config/).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <vector>

#include "embed/frame_loop.h"
#include "scene/scene_file.h"
#include "scene/world.h"

using namespace skylit;

namespace {

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : v[v.size() / 2];
}

void BM_ThreeChannelsOverOne(benchmark::State& state) {
    const scene::SceneConfig cfg = scene::loadSceneFile("config/three-channel.toml");
    std::vector<scene::ChannelConfig> three, one;
    for (const scene::ChannelConfig& c : cfg.channels)
        if (c.id == 0) three.push_back(c), one.push_back(c);
    for (const scene::ChannelConfig& c : cfg.channels)
        if (c.id != 0) three.push_back(c);
    scene::World world(cfg);
    embed::FrameLoopOptions lo = embed::frameLoopOptions(2, false, cfg.frameBudgetMs, 1280, 720);
    lo.warmUp = true;
    embed::FrameLoop loop(lo);
    std::vector<double> threeMs, oneMs;
    std::int64_t f = 0;
    auto frame = [&](const std::vector<scene::ChannelConfig>& channels) {
        embed::FrameRequest rq;
        rq.frame = f;
        rq.t = world.instantOfFrame(f % 600);
        rq.width = 1280;
        rq.height = 720;
        rq.channels = &channels;
        return loop.frame(world, rq).totalMs;
    };
    frame(three);  // the warm-up, and every channel's first frame
    frame(one);
    for (auto _ : state) {
        ++f;
        threeMs.push_back(frame(three));
        oneMs.push_back(frame(one));
    }
    const double a = median(threeMs), b = median(oneMs);
    state.counters["three_ms"] = a;
    state.counters["one_ms"] = b;
    state.counters["ratio"] = b > 0 ? a / b : 0.0;
}
BENCHMARK(BM_ThreeChannelsOverOne)->Iterations(300)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
