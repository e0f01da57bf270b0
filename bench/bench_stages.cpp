// Google Benchmark cases for the renderer's stages one at a time, on one thread: setup
// (render/src/setup.h), geometry over every block (geometry.h) and tiles over every tile
// (tiles.h), with the whole frame beside them for scale, and the plain-loop bound on
// the geometry stage's triangle rate (BM_BoundPlainLoop) beside the stage's own rate. The scene is docs/bench-scenes.md's
// grid of the 1600-triangle sphere at 640x480, with the options of `skylit run` and
// `profile` (keepDepth off). Each stage is fed the previous stage's output of the same
// frame, made once before timing; the stage headers are internal to render, reached
// through this target's private include path (bench/CMakeLists.txt).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <string>
#include <vector>

#include "app/bench_scene.h"
#include "geometry.h"
#include "render/renderer.h"
#include "scene/mesh.h"
#include "schedule.h"
#include "setup.h"
#include "tiles.h"

using namespace skylit;
using namespace skylit::render::detail;

namespace {

constexpr int kWidth = 640, kHeight = 480;

// One frame of a grid scene carried through every stage once, so that each can be run
// again alone on its real inputs.
struct StageFrame {
    scene::TriangleMesh mesh;
    app::BenchScene bench;
    render::FrameDesc desc;
    render::RenderOptions options;
    render::LightTextureBank bank;
    FrameConstants fc;
    ObjectSetup setup;
    std::vector<ObjectFrame> objects;
    BlockPartition partition;
    std::vector<Block> blocks;
    GeometryScratch geometryScratch;
    TileScratch tileScratch;
    render::RenderTarget target;

    StageFrame(int columns, int rows, render::ShadingMode mode)
        : mesh(makeSphere()),
          bench(app::makeBenchScene(columns, rows, kWidth, kHeight)),
          desc(app::makeBenchFrame(bench, mesh, 1, mode)),
          options(makeOptions()),
          bank(options.texture) {
        fc = frameConstants(desc, kWidth, kHeight);
        target.resize(kWidth, kHeight);
        target.depth = {};
        runSetup();
        std::uint64_t tris = 0;
        for (const ObjectFrame& o : objects) tris += o.mesh->triangleCount();
        partition = partitionBlocks(tris);
        prepareBlocks(partition, static_cast<std::size_t>(fc.tilesX) * fc.tilesY, blocks);
        runGeometry();
        runTiles();
    }
    static scene::TriangleMesh makeSphere() {
        int stacks = 0, slices = 0;
        app::sphereForTarget(1600, stacks, slices);
        scene::TriangleMesh m = scene::makeUvSphere(stacks, slices);
        scene::assignMeshId(m);  // cached as the scenes' meshes are
        return m;
    }
    static render::RenderOptions makeOptions() {
        render::RenderOptions o;
        o.threads = 1;
        o.keepDepth = false;
        return o;
    }
    void runSetup() { setup.run(desc, fc, options, bank, objects); }
    std::uint64_t runGeometry() {
        std::uint64_t binned = 0;
        for (std::size_t b = 0; b < partition.count; ++b) {
            geometryBlock(fc, options.cullBackFaces, objects, partition.begin(b), partition.end(b), geometryScratch,
                          blocks[b]);
            binned += blocks[b].binned;
        }
        return binned;
    }
    std::uint64_t runTiles() {
        std::uint64_t pixels = 0;
        for (int t = 0; t < fc.tilesX * fc.tilesY; ++t)
            pixels += rasterTile(fc, options, objects, blocks, t, nullptr, target, tileScratch);
        return pixels;
    }
};

void label(benchmark::State& state, render::ShadingMode mode) {
    state.SetLabel("grid-" + std::to_string(state.range(0)) + "x" + std::to_string(state.range(1)) + " " +
                   std::string(render::toString(mode)));
}

render::ShadingMode modeArg(const benchmark::State& state) {
    return static_cast<render::ShadingMode>(state.range(2));
}

}  // namespace

// One stage run over and over on the frame's real inputs; run(f) returns the count that
// `counter` reports (none when null). Args: grid columns, rows, shading mode (as
// render::ShadingMode).
template <class Run>
void stageCase(benchmark::State& state, const char* counter, Run run) {
    StageFrame f(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)), modeArg(state));
    std::uint64_t count = 0;
    for (auto _ : state) count = run(f);
    if (counter) state.counters[counter] = static_cast<double>(count);
    label(state, modeArg(state));
}

static void BM_StageSetup(benchmark::State& state) {
    stageCase(state, nullptr, [](StageFrame& f) {
        f.runSetup();
        benchmark::DoNotOptimize(f.objects.data());
        return std::uint64_t{0};
    });
}

static void BM_StageGeometry(benchmark::State& state) {
    stageCase(state, "binned", [](StageFrame& f) { return f.runGeometry(); });
}

static void BM_StageTiles(benchmark::State& state) {
    stageCase(state, "pixels", [](StageFrame& f) { return f.runTiles(); });
}

// The whole frame through the public API, same scene and options, for scale.
static void BM_StageWholeFrame(benchmark::State& state) {
    StageFrame f(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)), modeArg(state));
    render::Renderer r(f.options);
    render::RenderTarget t;
    for (auto _ : state) {
        r.render(f.desc, kWidth, kHeight, t);
        benchmark::DoNotOptimize(t.colour.data());
    }
    label(state, modeArg(state));
}

// The object stage alone on state.range(0) items of one 1600-triangle sphere, one thread:
// range(1) = 0 puts each behind the eye (every item culled by the frustum test), 1 spreads
// them 50..5000 m ahead across the view (most drawn, the rest between pixel centres or
// outside). Reports ns per item.
static void BM_StageSetupMany(benchmark::State& state) {
    StageFrame f(1, 1, render::ShadingMode::LightTex);
    const auto n = static_cast<std::size_t>(state.range(0));
    const bool ahead = state.range(1) != 0;
    render::FrameDesc desc = f.desc;
    const render::DrawItem proto = desc.items.front();
    desc.items.assign(n, proto);
    for (std::size_t i = 0; i < n; ++i) {
        const float u = static_cast<float>(i % 997) / 997.0f, v = static_cast<float>(i % 101) / 101.0f;
        const float z = ahead ? -(50.0f + 4950.0f * u) : 50.0f + 4950.0f * u;
        desc.items[i].renderFromObject[3] = glm::vec4((v - 0.5f) * 0.6f * -z, (u - 0.5f) * 0.4f * -z, z, 1.0f);
        desc.items[i].id = static_cast<std::uint32_t>(i);
    }
    ObjectSetup setup;
    std::vector<ObjectFrame> objects;
    ObjectCounts counts;
    for (auto _ : state) {
        counts = setup.run(desc, f.fc, f.options, f.bank, objects);
        benchmark::DoNotOptimize(objects.data());
    }
    state.counters["drawn"] = static_cast<double>(counts.drawn);
    state.counters["ns_per_item"] = benchmark::Counter(
        static_cast<double>(n) * 1e-9, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
    state.SetLabel(ahead ? "ahead" : "behind the eye");
}
BENCHMARK(BM_StageSetupMany)->Args({100000, 0})->Args({100000, 1})->Unit(benchmark::kMillisecond);

// The bound the geometry stage is measured against: the same frame's triangles (every
// drawn object's mesh and clipFromObject) transformed and culled by a plain loop, the
// least any geometry stage must do: each vertex taken to clip space, divided and snapped,
// and each triangle's signed area and pixel-centre box tested, counting the front faces
// whose box holds a pixel centre. No clipping, no outcodes, no small-triangle centre
// test, no binning, no attributes, nothing written but the snapped vertices: a rate the
// real stage cannot reach, written as anyone would write it first, left to the compiler.
// Reports triangles per second and the survivors.
static void BM_BoundPlainLoop(benchmark::State& state) {
    StageFrame f(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)), modeArg(state));
    std::vector<std::int32_t> xs, ys;
    std::uint64_t tris = 0, kept = 0;
    const float w = static_cast<float>(f.fc.width), h = static_cast<float>(f.fc.height);
    for (auto _ : state) {
        tris = kept = 0;
        for (const ObjectFrame& o : f.objects) {
            const auto& pos = o.mesh->positions;
            const auto& ind = o.mesh->indices;
            xs.resize(pos.size());
            ys.resize(pos.size());
            for (std::size_t i = 0; i < pos.size(); ++i) {
                const glm::vec4 c = o.clipFromObject * glm::vec4(pos[i], 1.0f);
                const float inv = 1.0f / c.w;
                // Truncation, one instruction: std::lrint is a library call without
                // -fno-math-errno, which would make this bound slower than the stage.
                xs[i] = static_cast<std::int32_t>((c.x * inv + 1.0f) * 0.5f * w * 256.0f);
                ys[i] = static_cast<std::int32_t>((1.0f - c.y * inv) * 0.5f * h * 256.0f);
            }
            for (std::size_t t = 0; t < ind.size(); t += 3) {
                const std::int64_t x0 = xs[ind[t]], y0 = ys[ind[t]], x1 = xs[ind[t + 1]], y1 = ys[ind[t + 1]];
                const std::int64_t x2 = xs[ind[t + 2]], y2 = ys[ind[t + 2]];
                const std::int64_t area = (x1 - x0) * (y2 - y0) - (x2 - x0) * (y1 - y0);
                const std::int64_t minX = (std::min({x0, x1, x2}) + 127) >> 8,
                                   maxX = (std::max({x0, x1, x2}) - 128) >> 8;
                const std::int64_t minY = (std::min({y0, y1, y2}) + 127) >> 8,
                                   maxY = (std::max({y0, y1, y2}) - 128) >> 8;
                kept += area < 0 && minX <= maxX && minY <= maxY;
            }
            tris += ind.size() / 3;
        }
        benchmark::DoNotOptimize(kept);
    }
    state.counters["kept"] = static_cast<double>(kept);
    state.counters["tris_per_s"] = benchmark::Counter(static_cast<double>(tris),
                                                      benchmark::Counter::kIsIterationInvariantRate);
    label(state, modeArg(state));
}

// The geometry stage's rate on the same frame, for the ratio to the bound.
static void BM_StageGeometryRate(benchmark::State& state) {
    StageFrame f(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)), modeArg(state));
    std::uint64_t binned = 0;
    for (auto _ : state) binned = f.runGeometry();
    state.counters["binned"] = static_cast<double>(binned);
    state.counters["tris_per_s"] = benchmark::Counter(static_cast<double>(f.partition.totalTris),
                                                      benchmark::Counter::kIsIterationInvariantRate);
    label(state, modeArg(state));
}

// grid-10x10 in lighttex and phong, grid-40x25 in lighttex.
static void stageArgs(benchmark::internal::Benchmark* b) {
    const auto lighttex = static_cast<std::int64_t>(render::ShadingMode::LightTex);
    const auto phong = static_cast<std::int64_t>(render::ShadingMode::Phong);
    b->Args({10, 10, lighttex})->Args({10, 10, phong})->Args({40, 25, lighttex})->Unit(benchmark::kMillisecond);
}
BENCHMARK(BM_StageSetup)->Apply(stageArgs);
BENCHMARK(BM_StageGeometry)->Apply(stageArgs);
BENCHMARK(BM_StageTiles)->Apply(stageArgs);
BENCHMARK(BM_StageWholeFrame)->Apply(stageArgs);
BENCHMARK(BM_BoundPlainLoop)->Apply(stageArgs);
BENCHMARK(BM_StageGeometryRate)->Apply(stageArgs);
BENCHMARK_MAIN();
