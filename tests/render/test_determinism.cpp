// Determinism: a frame is identical bit for bit (colour, depth, object ids) whatever the
// thread count, in every mode and interpolation, and the baseline (SSE2) raster kernels
// give the same bits as the AVX2 ones. The kernel is chosen once per process (a
// function-local static reading SKYLIT_RASTER), so the kernel comparison re-executes this
// test binary (/proc/self/exe) twice, with and without SKYLIT_RASTER=baseline, running a
// disabled helper test that writes a hash of every mode's frame to a file.
#include <gtest/gtest.h>

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "render/renderer.h"
#include "render_test_util.h"
#include "scene/mesh.h"
#include "skip.h"

extern char** environ;

namespace skylit::render::detail {
std::string_view rasterKernelName();  // raster.cpp: "avx2" or "baseline" (internal)
}

namespace skylit::test {
namespace {

using render::RenderOptions;
using render::RenderTarget;
using render::ShadingMode;

// Overlapping spheres (depth test and submission order both matter) across tile borders,
// at an odd size so partial tiles and partial 8-lane spans occur.
constexpr int kW = 333, kH = 211;

RenderTarget renderScene(const scene::TriangleMesh& mesh, ShadingMode mode, render::Interp interp, int threads,
                         render::TextureLayout layout = render::TextureLayout::Radial,
                         render::TextureFormat format = render::TextureFormat::F32, bool keepDepth = true) {
    RenderOptions opt;
    opt.threads = threads;
    opt.keepDepth = keepDepth;
    opt.interp = interp;
    opt.writeObjectId = true;
    opt.texture.layout = layout;
    opt.texture.format = format;
    render::Renderer r(opt);
    render::FrameDesc f = rowOfMeshes(mesh, 7, mode);
    f.lights.push_back({glm::normalize(glm::vec3(0.5f, -0.2f, 1.0f)), glm::vec3(0.4f, 0.3f, 0.2f), 1.0f});
    RenderTarget t;
    r.render(f, kW, kH, t);
    return t;
}

TEST(RenderDeterminism, IdenticalBitsForThreadCounts1238InEveryMode) {
    const scene::TriangleMesh mesh = scene::makeUvSphere(21, 40);
    for (ShadingMode mode : render::kAllModes) {
        for (render::Interp interp : {render::Interp::Perspective, render::Interp::Affine}) {
            const RenderTarget one = renderScene(mesh, mode, interp, 1);
            for (int threads : {2, 3, 8}) {
                const RenderTarget t = renderScene(mesh, mode, interp, threads);
                EXPECT_TRUE(t.colour == one.colour) << render::toString(mode) << " threads " << threads;
                EXPECT_EQ(std::memcmp(t.depth.data(), one.depth.data(), t.depth.size() * sizeof(float)), 0)
                    << render::toString(mode) << " threads " << threads;
                EXPECT_TRUE(t.objectId == one.objectId);
            }
        }
    }
    for (auto layout : {render::TextureLayout::Full, render::TextureLayout::Quadrant}) {
        const RenderTarget a = renderScene(mesh, ShadingMode::LightTex, render::Interp::Affine, 1, layout,
                                           render::TextureFormat::U8);
        const RenderTarget b = renderScene(mesh, ShadingMode::LightTex, render::Interp::Affine, 3, layout,
                                           render::TextureFormat::U8);
        EXPECT_TRUE(a.colour == b.colour);
    }
}

// With the frame's depth not kept, each tile tests against its worker's own buffer: the
// colour and ids must be the same bits, and no stale depth plane may be handed out.
TEST(RenderDeterminism, TileLocalDepthGivesTheSameImage) {
    const scene::TriangleMesh mesh = scene::makeUvSphere(21, 40);
    for (ShadingMode mode : render::kAllModes) {
        const RenderTarget kept = renderScene(mesh, mode, render::Interp::Perspective, 1);
        ASSERT_EQ(kept.depth.size(), static_cast<std::size_t>(kW) * kH);
        for (int threads : {1, 3}) {
            const RenderTarget t = renderScene(mesh, mode, render::Interp::Perspective, threads,
                                               render::TextureLayout::Radial, render::TextureFormat::F32, false);
            EXPECT_TRUE(t.colour == kept.colour) << render::toString(mode) << " threads " << threads;
            EXPECT_TRUE(t.objectId == kept.objectId) << render::toString(mode);
            EXPECT_TRUE(t.depth.empty());
        }
    }
}

// The same renderer rendering the same frame twice gives the same bits (no state leaks
// from one frame into the next).
TEST(RenderDeterminism, RepeatedFramesAreIdentical) {
    const scene::TriangleMesh mesh = scene::makeUvSphere(21, 40);
    RenderOptions opt;
    opt.threads = 2;
    render::Renderer r(opt);
    const render::FrameDesc f = rowOfMeshes(mesh, 7, ShadingMode::LightTexSplit);
    RenderTarget a, b;
    r.render(f, kW, kH, a);
    r.render(rowOfMeshes(mesh, 3, ShadingMode::Phong), 64, 64, b);  // a different frame between
    r.render(f, kW, kH, b);
    EXPECT_EQ(frameHash(a), frameHash(b));
}

std::uint64_t allModesHash() {
    const scene::TriangleMesh mesh = scene::makeUvSphere(21, 40);
    std::uint64_t h = 1469598103934665603ull;
    for (ShadingMode mode : render::kAllModes) {
        for (render::Interp interp : {render::Interp::Perspective, render::Interp::Affine}) {
            h = frameHash(renderScene(mesh, mode, interp, 2), h);
        }
    }
    for (auto layout : {render::TextureLayout::Full, render::TextureLayout::Quadrant, render::TextureLayout::Radial}) {
        h = frameHash(renderScene(mesh, ShadingMode::LightTexSplit, render::Interp::Perspective, 2, layout,
                                  render::TextureFormat::U8),
                      h);
    }
    return h;
}

// Run by KernelsGiveIdenticalBits in a child process; writes "<kernel> <hash>".
TEST(RenderDeterminism, DISABLED_KernelHashHelper) {
    const char* out = std::getenv("SKYLIT_TEST_HASH_OUT");
    ASSERT_NE(out, nullptr);
    std::ofstream f(out);
    f << render::detail::rasterKernelName() << " " << allModesHash() << "\n";
}

std::string runChild(bool baseline, const std::string& outPath) {
    std::vector<std::string> env;
    for (char** e = environ; *e; ++e) {
        const std::string s(*e);
        if (s.rfind("SKYLIT_RASTER=", 0) == 0 || s.rfind("SKYLIT_TEST_HASH_OUT=", 0) == 0) continue;
        env.push_back(s);
    }
    if (baseline) env.push_back("SKYLIT_RASTER=baseline");
    env.push_back("SKYLIT_TEST_HASH_OUT=" + outPath);
    std::vector<char*> envp;
    for (auto& s : env) envp.push_back(s.data());
    envp.push_back(nullptr);
    std::string exe = "/proc/self/exe", filter = "--gtest_filter=RenderDeterminism.DISABLED_KernelHashHelper",
                also = "--gtest_also_run_disabled_tests";
    char* argv[] = {exe.data(), filter.data(), also.data(), nullptr};
    pid_t pid = 0;
    if (posix_spawn(&pid, "/proc/self/exe", nullptr, nullptr, argv, envp.data()) != 0) return "spawn failed";
    int status = 0;
    if (waitpid(pid, &status, 0) != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0) return "child failed";
    std::ifstream f(outPath);
    std::stringstream ss;
    ss << f.rdbuf();
    return ss.str();
}

TEST(RenderDeterminism, BaselineAndAvx2KernelsGiveIdenticalBits) {
    const std::string dir = ::testing::TempDir();
    const std::string base = runChild(true, dir + "skylit_hash_baseline.txt");
    const std::string best = runChild(false, dir + "skylit_hash_best.txt");
    ASSERT_EQ(base.rfind("baseline ", 0), 0u) << base;
    std::istringstream b(base), a(best);
    std::string kb, ka, hb, ha;
    b >> kb >> hb;
    a >> ka >> ha;
    ASSERT_FALSE(hb.empty());
    EXPECT_EQ(hb, ha) << "baseline " << base << " vs " << best;
    if (ka != "avx2") SKYLIT_SKIP() << "this machine runs the baseline kernels only (" << ka << ")";
}

}  // namespace
}  // namespace skylit::test
