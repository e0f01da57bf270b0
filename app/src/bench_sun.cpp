// `skylit bench sun`: for each tier, the max and rms angular error against the ERFA
// vectors (tests/data/sun/sun_vectors.csv) and the time per evaluation, cold and warm.
// Cold: sunDirection on the vector rows in turn, every call a new instant and place, so
// nothing is reused. Warm: one SunTracker over consecutive 120 Hz frames of an observer
// flying at 250 m/s, the use a simulation makes of it. Times are medians of 7 repeats.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "base/error.h"
#include "bench_sun.h"
#include "sim/sun.h"

namespace skylit::app {
namespace {

struct Vector {
    sim::Geodetic at;
    sim::Instant t;
    glm::dvec3 enu;
};

std::vector<Vector> readVectors(const std::string& path) {
    std::ifstream in(path);
    if (!in)
        throw InputError(path, 0, 0, "cannot open the sun vectors (run from the repository root or pass --vectors)");
    std::vector<Vector> out;
    std::string line;
    long n = 0;
    while (std::getline(in, line)) {
        ++n;
        if (line.empty() || line[0] == '#' || line.rfind("case,", 0) == 0) continue;
        std::vector<std::string> f;
        std::stringstream ss(line);
        std::string cell;
        while (std::getline(ss, cell, ',')) f.push_back(cell);
        if (f.size() < 8) throw InputError(path, n, 0, "expected 13 columns");
        out.push_back({{std::stod(f[2]), std::stod(f[3]), std::stod(f[4])},
                       sim::Instant::parseIso8601(f[1]),
                       {std::stod(f[5]), std::stod(f[6]), std::stod(f[7])}});
    }
    return out;
}

double arcsecBetween(const glm::dvec3& a, const glm::dvec3& b) {
    return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b)) * 206264.80624709636;
}

template <class F>
double medianNsPerEval(int repeats, std::size_t evals, F&& body) {
    std::vector<double> ns;
    for (int r = 0; r < repeats; ++r) {
        const auto t0 = std::chrono::steady_clock::now();
        body();
        const auto t1 = std::chrono::steady_clock::now();
        ns.push_back(std::chrono::duration<double, std::nano>(t1 - t0).count() / static_cast<double>(evals));
    }
    std::sort(ns.begin(), ns.end());
    return ns[ns.size() / 2];
}

int runBenchSun(const std::string& vectorsPath, int frames) {
    const std::vector<Vector> vectors = readVectors(vectorsPath);
    std::printf("sun bench: %zu ERFA vectors (%s), warm = %d frames at 120 Hz, medians of 7 runs\n", vectors.size(),
                vectorsPath.c_str(), frames);
    std::printf("%-8s %12s %12s %14s %14s\n", "tier", "max_arcsec", "rms_arcsec", "cold_ns/eval", "warm_ns/eval");
    for (sim::SunTier tier : {sim::SunTier::Precise, sim::SunTier::Almanac}) {
        double maxErr = 0, sumSq = 0;
        for (const Vector& v : vectors) {
            const double e = arcsecBetween(sim::sunDirection(v.at, v.t, tier).enu, v.enu);
            maxErr = std::max(maxErr, e);
            sumSq += e * e;
        }
        volatile double sink = 0;
        const double cold = medianNsPerEval(7, vectors.size(), [&] {
            double acc = 0;
            for (const Vector& v : vectors) acc += sim::sunDirection(v.at, v.t, tier).enu.z;
            sink = sink + acc;
        });
        const sim::Instant t0 = sim::Instant::parseIso8601("2021-07-01T15:00:00Z");
        const double warm = medianNsPerEval(7, static_cast<std::size_t>(frames), [&] {
            sim::SunTracker tracker(tier);
            double acc = 0;
            for (int k = 0; k < frames; ++k) {
                const sim::Instant t = t0.plusNanoseconds(static_cast<std::int64_t>(k) * 8'333'333);
                const sim::Geodetic at{47.4, 8.5 + 250.0 * k / 120.0 / 75000.0, 11000.0};
                acc += tracker.direction(at, t).enu.z;
            }
            sink = sink + acc;
        });
        std::printf("%-8s %12.4f %12.4f %14.1f %14.1f\n", sim::sunTierName(tier), maxErr,
                    std::sqrt(sumSq / static_cast<double>(vectors.size())), cold, warm);
    }
    return 0;
}

}  // namespace

void addBenchSunSubcommand(CLI::App& bench, int& exitCode) {
    struct Args {
        std::string vectors = "tests/data/sun/sun_vectors.csv";
        int frames = 120 * 600;
    };
    auto args = std::make_shared<Args>();
    auto* sub = bench.add_subcommand(
        "sun",
        "Sun tiers: max and rms angular error against the ERFA IAU 2006/2000A vectors, and ns per evaluation,\n"
        "cold (isolated calls) and warm (a tracker over consecutive 120 Hz frames of a moving observer).");
    sub->add_option("--vectors", args->vectors, "ERFA reference vectors CSV")->capture_default_str();
    sub->add_option("--frames", args->frames, "Frames in the warm run")
        ->check(CLI::Range(1, 100000000))
        ->capture_default_str();
    sub->callback([args, &exitCode] { exitCode = runBenchSun(args->vectors, args->frames); });
}

}  // namespace skylit::app
