// Google Benchmark kernels of the sun: the isolated evaluation per tier, the tracker over
// consecutive 120 Hz frames with a moving observer, and the table lookup alone. The
// whole-tier accuracy and speed table is `skylit bench sun`; this file isolates the kernels.
#include <benchmark/benchmark.h>

#include "sim/sun.h"

namespace {

using namespace skylit::sim;

const Instant kT0 = Instant::fromUtc(2021, 7, 1, 15, 0, 0.0);

void BM_SunIsolated(benchmark::State& state) {
    const auto tier = static_cast<SunTier>(state.range(0));
    std::int64_t k = 0;
    for (auto _ : state) {
        // A new hour and place each call, so nothing carries over between them.
        const Instant t = kT0.plusNanoseconds(++k * 3'600'000'000'000 % 3'000'000'000'000'000);
        benchmark::DoNotOptimize(sunDirection({47.4 + static_cast<double>(k % 40), 8.5, 500.0}, t, tier));
    }
    state.SetLabel(sunTierName(tier));
}
BENCHMARK(BM_SunIsolated)->Arg(0)->Arg(1);

void BM_SunTrackerFrames(benchmark::State& state) {
    const auto tier = static_cast<SunTier>(state.range(0));
    SunTracker tracker(tier);
    std::int64_t k = 0;
    for (auto _ : state) {
        ++k;
        const Instant t = kT0.plusNanoseconds((k % 72000) * 8'333'333);
        const Geodetic at{47.4, 8.5 + 250.0 * static_cast<double>(k % 72000) / 120.0 / 75000.0, 11000.0};
        benchmark::DoNotOptimize(tracker.direction(at, t));
    }
    state.SetLabel(sunTierName(tier));
}
BENCHMARK(BM_SunTrackerFrames)->Arg(0)->Arg(1);

void BM_SunCirsTable(benchmark::State& state) {
    std::int64_t k = 0;
    for (auto _ : state)
        benchmark::DoNotOptimize(sunCirsAu(kT0.plusNanoseconds(++k * 86'400'000'000'000 % 2'000'000'000'000'000)));
}
BENCHMARK(BM_SunCirsTable);

}  // namespace

BENCHMARK_MAIN();
