// Google Benchmark cases for the cost of the environment (render/environment.h): the
// background pass alone at 1280x720 on one thread (a plain clear beside it, then the sky,
// the sky and ground, and the sky, ground and haze), and the haze's own cost on objects:
// the grid-10x10 bench scene (docs/bench-scenes.md) rendered whole with the environment
// off, on without haze, and on with haze. The view: 1000 m up, pitched 10 degrees down,
// the sun 40 degrees up to the right, so that sky, horizon and ground all show.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include <glm/geometric.hpp>

#include "app/bench_scene.h"
#include "background.h"
#include "render/renderer.h"
#include "scene/mesh.h"

using namespace skylit;

namespace {

constexpr int kWidth = 1280, kHeight = 720;
constexpr double kPi = 3.14159265358979323846;

render::Environment environment(bool ground, float visibilityM) {
    render::Environment e;
    e.enabled = true;
    e.up = {0, 0, 1};
    const double el = 40.0 * kPi / 180.0, az = 60.0 * kPi / 180.0;
    e.towardSun = glm::vec3(glm::dvec3(std::cos(el) * std::sin(az), std::cos(el) * std::cos(az), std::sin(el)));
    e.eyeHeightM = 1000.0f;
    e.visibilityM = visibilityM;
    e.drawGround = ground;
    e.groundLitColour = {0.3f, 0.36f, 0.24f};
    e.eyeTextureM = {1234.5f, 6789.25f};
    return e;
}

render::Camera camera() {
    render::Camera c;
    const double p = -10.0 * kPi / 180.0;
    const glm::vec3 back = -glm::vec3(glm::dvec3(0.0, std::cos(p), std::sin(p)));
    const glm::vec3 right = glm::normalize(glm::cross(glm::vec3(0, 0, 1), back));
    const glm::vec3 up = glm::cross(back, right);
    c.viewFromRender = glm::transpose(glm::mat3(right, up, back));
    c.verticalFovRad = static_cast<float>(40.0 * kPi / 180.0);
    return c;
}

// Every tile of a kWidth x kHeight image, as the tiles stage takes them.
void fillImage(const render::detail::BackgroundFrame& bg, std::vector<std::uint32_t>& colour,
               std::vector<float>& depth) {
    const render::detail::BackgroundTarget t{colour.data(), kWidth, depth.data(), kWidth, 0, 0};
    for (int y0 = 0; y0 < kHeight; y0 += render::kTileSizePx)
        for (int x0 = 0; x0 < kWidth; x0 += render::kTileSizePx)
            render::detail::fillBackgroundTile(bg, x0, std::min(x0 + render::kTileSizePx, kWidth), y0,
                                               std::min(y0 + render::kTileSizePx, kHeight), t);
}

}  // namespace

// The clear that a frame without the environment does, for scale.
static void BM_BackgroundClear(benchmark::State& state) {
    std::vector<std::uint32_t> colour(static_cast<std::size_t>(kWidth) * kHeight);
    std::vector<float> depth(colour.size());
    for (auto _ : state) {
        std::fill(colour.begin(), colour.end(), 0xFF302010u);
        std::fill(depth.begin(), depth.end(), 0.0f);
        benchmark::DoNotOptimize(colour.data());
    }
}
BENCHMARK(BM_BackgroundClear)->Unit(benchmark::kMillisecond);

// Arg 0: 0 sky only, 1 sky and ground, 2 sky, ground and haze (visibility 40 km).
static void BM_BackgroundFill(benchmark::State& state) {
    render::FrameDesc f;
    f.camera = camera();
    f.environment = environment(state.range(0) >= 1, state.range(0) >= 2 ? 40000.0f : 0.0f);
    render::detail::BackgroundFrame bg;
    render::detail::prepareBackground(f, kWidth, kHeight, bg);
    std::vector<std::uint32_t> colour(static_cast<std::size_t>(kWidth) * kHeight);
    std::vector<float> depth(colour.size());
    for (auto _ : state) {
        fillImage(bg, colour, depth);
        benchmark::DoNotOptimize(colour.data());
    }
    static const char* const kLabels[] = {"sky", "sky+ground", "sky+ground+haze"};
    state.SetLabel(kLabels[state.range(0)]);
}
BENCHMARK(BM_BackgroundFill)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

// The grid-10x10 frame whole, 640x480, one thread. Arg 0: 0 environment off (the shading
// benchmark's frame), 1 on without haze, 2 on with haze at 2 km visibility (the bench
// scene's objects lie some metres away, so a short visibility gives the haze work to do).
static void BM_HazeOnObjects(benchmark::State& state) {
    int stacks = 0, slices = 0;
    app::sphereForTarget(1600, stacks, slices);
    scene::TriangleMesh mesh = scene::makeUvSphere(stacks, slices);
    scene::assignMeshId(mesh);
    const app::BenchScene bench = app::makeBenchScene(10, 10, 640, 480);
    render::FrameDesc f = app::makeBenchFrame(bench, mesh, 1, render::ShadingMode::LightTex);
    if (state.range(0) >= 1) {
        f.environment = environment(true, state.range(0) >= 2 ? 2000.0f : 0.0f);
        f.environment.up = glm::transpose(f.camera.viewFromRender) * glm::vec3(0, 1, 0);
    }
    render::RenderOptions o;
    o.threads = 1;
    o.keepDepth = false;
    render::Renderer r(o);
    render::RenderTarget t;
    r.render(f, 640, 480, t);
    for (auto _ : state) {
        r.render(f, 640, 480, t);
        benchmark::DoNotOptimize(t.colour.data());
    }
    static const char* const kLabels[] = {"environment off", "sky+ground", "sky+ground+haze"};
    state.SetLabel(kLabels[state.range(0)]);
}
BENCHMARK(BM_HazeOnObjects)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
