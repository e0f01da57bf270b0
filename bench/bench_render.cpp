// Google Benchmark kernels of the renderer: the frame clear alone, whole frames of the
// docs/bench-scenes.md sphere per mode and thread count, the per-object bisector frame, and the
// light-texture lookup per layout. Whole-frame speed against error is `skylit bench shading`.
#include <benchmark/benchmark.h>

#include <random>

#include <glm/geometric.hpp>

#include "app/bench_scene.h"
#include "render/bisector.h"
#include "render/light_texture.h"
#include "render/renderer.h"
#include "scene/mesh.h"

using namespace skylit;

// Args: threads, keepDepth (1: the frame's depth plane; 0: each tile's own buffer).
static void BM_ClearOnly(benchmark::State& state) {
    render::RenderOptions o;
    o.threads = static_cast<int>(state.range(0));
    o.keepDepth = state.range(1) != 0;
    render::Renderer r(o);
    render::FrameDesc f;
    render::RenderTarget t;
    for (auto _ : state) {
        r.render(f, 1280, 720, t);
        benchmark::DoNotOptimize(t.colour.data());
    }
}
BENCHMARK(BM_ClearOnly)->ArgsProduct({{1, 2}, {1, 0}})->Unit(benchmark::kMicrosecond)->UseRealTime();

// Args: shading mode, threads, keepDepth.
static void BM_Sphere1600(benchmark::State& state) {
    const auto mode = static_cast<render::ShadingMode>(state.range(0));
    render::RenderOptions o;
    o.threads = static_cast<int>(state.range(1));
    o.keepDepth = state.range(2) != 0;
    o.interp = render::Interp::Affine;
    render::Renderer r(o);
    scene::TriangleMesh mesh = scene::makeUvSphere(21, 40);
    scene::assignMeshId(mesh);  // cached as the scenes' meshes are
    const app::BenchScene bs = app::makeBenchScene(1, 1, 1280, 720);
    const render::FrameDesc f = app::makeBenchFrame(bs, mesh, 0, mode);
    render::RenderTarget t;
    for (auto _ : state) {
        r.render(f, 1280, 720, t);
        benchmark::DoNotOptimize(t.colour.data());
    }
    state.SetLabel(std::string(render::toString(mode)));
}
BENCHMARK(BM_Sphere1600)->ArgsProduct({{0, 1, 2, 3, 4}, {1, 2}, {1, 0}})->Unit(benchmark::kMicrosecond)->UseRealTime();

static void BM_BisectorFrame(benchmark::State& state) {
    glm::vec3 h = glm::normalize(glm::vec3(0.3f, -0.2f, 0.9f));
    for (auto _ : state) {
        benchmark::DoNotOptimize(render::frameFromDirection(glm::dvec3(h)));
        h.x += 1e-7f;
    }
}
BENCHMARK(BM_BisectorFrame);

static void BM_TextureSample(benchmark::State& state) {
    render::LightTextureDesc d;
    d.layout = static_cast<render::TextureLayout>(state.range(0));
    d.format = static_cast<render::TextureFormat>(state.range(1));
    const render::LightTexture tex(32.0f, d);
    float x = -0.7f, y = 0.2f, acc = 0.0f;
    for (auto _ : state) {
        acc += tex.sampleSpecular(x, y);
        x += 1e-4f;
        if (x > 0.7f) x = -0.7f;
    }
    benchmark::DoNotOptimize(acc);
    state.SetLabel(std::string(render::toString(d.layout)) + "/" + std::string(render::toString(d.format)));
}
BENCHMARK(BM_TextureSample)->ArgsProduct({{0, 1, 2}, {0, 1}});

// What a far or culled object costs: state.range(0) = 0 puts every object behind the eye
// (culled by its bounding sphere); 1 puts it 100 km ahead on the image's centre row, where
// the 1600-triangle sphere (0.01 px wide) falls between pixel centres; 2 scatters the far
// spheres at seeded random sub-pixel positions, so the few that cover a pixel centre are
// drawn whole (counter "drawn"). Per object = (this frame - BM_ClearOnly/2) / 1000, both
// from the same run.
static void BM_EmptyObjects(benchmark::State& state) {
    const bool far = state.range(0) >= 1, scattered = state.range(0) == 2;
    const int count = 1000;
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<float> jitter(-300.0f, 300.0f);  // metres at 100 km: +-2 px
    render::RenderOptions o;
    o.threads = 2;
    render::Renderer r(o);
    scene::TriangleMesh mesh = scene::makeUvSphere(21, 40);
    scene::assignMeshId(mesh);  // cached as the scenes' meshes are
    render::FrameDesc f;
    f.lights.push_back({glm::normalize(glm::vec3(-1.0f, 1.0f, 2.0f)), glm::vec3(1.0f), 1.0f});
    for (int i = 0; i < count; ++i) {
        render::DrawItem item;
        item.mesh = &mesh;
        item.mode = render::ShadingMode::LightTexSplit;
        const float x = static_cast<float>(i % 40) * 3.0f - 60.0f;
        item.renderFromObject = glm::mat4(1.0f);
        item.renderFromObject[3] = far ? glm::vec4(x * 100.0f, 0.0f, -100000.0f, 1.0f)
                                       : glm::vec4(x, 0.0f, 50.0f, 1.0f);
        if (scattered) item.renderFromObject[3] += glm::vec4(jitter(rng), jitter(rng), 0.0f, 0.0f);
        f.items.push_back(item);
    }
    render::RenderTarget t;
    std::uint64_t drawn = 0;
    for (auto _ : state) {
        drawn = r.render(f, 1280, 720, t).objectsDrawn;
        benchmark::DoNotOptimize(t.colour.data());
    }
    state.counters["drawn"] = static_cast<double>(drawn);
    state.SetLabel(scattered ? "far, scattered sub-pixel (100 km)"
                   : far     ? "far, between pixel centres (100 km)"
                             : "culled (behind the eye)");
}
BENCHMARK(BM_EmptyObjects)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond)->UseRealTime();

BENCHMARK_MAIN();
