// `skylit view` end to end: the real binary opens a real window under Xvfb (Mesa llvmpipe),
// renders N frames on the virtual clock and saves the window's contents; the software
// backend's screenshot must equal runScene's headless frame pixel for pixel, and the GL
// backend's must match the software image within a stated PSNR per shading mode. Without
// a display the viewer must fail with exit 2 and say what to do, while the headless
// commands work. Tests that need xvfb-run skip (visibly, GTEST_SKIP) where it is absent.
//
// Under ASan the child skylit process loads Mesa, whose driver allocations outlive the
// process on purpose; LeakSanitizer is given tests/view/lsan_mesa.supp for those children
// only (suppressions name Mesa and X libraries alone; project code stays checked).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "app/image_error.h"
#include "app/png_io.h"
#include "app/run.h"
#include "render/types.h"

namespace skylit::app {
namespace {

struct Result {
    int exitCode = -1;
    std::string output;  // stdout and stderr together
};

Result shell(const std::string& command) {
    Result r;
    std::FILE* p = popen((command + " 2>&1").c_str(), "r");
    if (!p) return r;
    char buf[4096];
    while (std::fgets(buf, sizeof buf, p)) r.output += buf;
    const int status = pclose(p);
    r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    return r;
}

bool haveXvfbRun() { return shell("command -v xvfb-run").exitCode == 0; }

const std::string kSkylit = SKYLIT_BIN;
const std::string kSize = " --set output.width=320 --set output.height=180";
constexpr int kFrames = 3;

std::filesystem::path tempDir() {
    const auto d = std::filesystem::temp_directory_path() /
                   ("skylit-test-view-" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
}

// The LeakSanitizer suppressions for a child that loads the GL driver (a no-op without ASan).
std::string childEnv() {
    return std::string("LSAN_OPTIONS=suppressions=") + SKYLIT_LSAN_SUPP + ":print_suppressions=0 ";
}

// Runs `skylit view --frames kFrames --screenshot PNG` under a fresh Xvfb and reads the PNG.
std::vector<std::uint32_t> viewScreenshot(const std::string& args, const std::string& name, int& w, int& h) {
    const auto png = tempDir() / name;
    std::filesystem::remove(png);
    const Result r = shell(childEnv() + "xvfb-run -a -s '-screen 0 1024x768x24' " + kSkylit +
                           " view --embedded --no-vsync --frames " + std::to_string(kFrames) + kSize + " " +
                           args + " --screenshot " + png.string());
    EXPECT_EQ(r.exitCode, 0) << r.output;
    if (r.exitCode != 0) return {};
    return readPng(png, w, h);
}

RunOptions headless() {
    RunOptions o;
    o.embedded = true;
    o.embeddedBaseDir = SKYLIT_SOURCE_DIR;
    o.overrides = {"output.width=320", "output.height=180"};
    o.frames = kFrames;
    o.every = 0;
    o.writeProfile = false;
    o.keepFrames = true;
    return o;
}

TEST(ViewXvfb, SoftwareScreenshotEqualsTheHeadlessFramePixelForPixel) {
    if (!haveXvfbRun()) GTEST_SKIP() << "xvfb-run is not installed (scripts/install-deps.sh adds xvfb)";
    int w = 0, h = 0;
    const auto shot = viewScreenshot("--backend soft", "soft.png", w, h);
    ASSERT_EQ(w, 320);
    ASSERT_EQ(h, 180);
    const RunResult run = runScene(headless());
    ASSERT_EQ(run.frames.size(), static_cast<std::size_t>(kFrames));
    const auto& frame = run.frames.back();  // frame N-1, the one the view saved
    // Not equal by accident: the last frame differs from the first (the scene moves).
    ASSERT_NE(run.frames.front(), frame);
    std::size_t differing = 0;
    for (std::size_t i = 0; i < frame.size(); ++i) differing += shot[i] != frame[i];
    EXPECT_EQ(differing, 0u) << "pixels of the window that differ from runScene's frame " << kFrames - 1;
}

// GL against software in every mode, on the same config and virtual time. The thresholds
// are set a few dB under what Mesa llvmpipe measured (docs/view.md): GL rasterizes with
// its own fill rule and sub-pixel grid, so silhouette pixels of the many small aircraft
// differ; a shader that got a mode's formula wrong measures far lower (a swapped light
// direction or missing specular gives under 25 dB on this scene).
struct GlCase {
    const char* mode;
    double minPsnrDb;
};
class ViewGl : public ::testing::TestWithParam<GlCase> {};

TEST_P(ViewGl, MatchesTheSoftwareImageWithinAStatedPsnr) {
    if (!haveXvfbRun()) GTEST_SKIP() << "xvfb-run is not installed (scripts/install-deps.sh adds xvfb)";
    const GlCase c = GetParam();
    int ws = 0, hs = 0, wg = 0, hg = 0;
    const auto soft = viewScreenshot(std::string("--backend soft --mode ") + c.mode, "s.png", ws, hs);
    const auto gl = viewScreenshot(std::string("--backend gl --mode ") + c.mode, "g.png", wg, hg);
    ASSERT_EQ(ws * hs, wg * hg);
    ASSERT_FALSE(soft.empty());
    const ImageError e = compareImages(soft, gl, {});
    std::printf("[ GL vs soft ] %s: PSNR %.2f dB, mean |d| %.3f, max |d| %d\n", c.mode, e.psnrDb, e.meanAbs,
                e.maxAbs);
    EXPECT_GE(e.psnrDb, c.minPsnrDb) << c.mode;
}

INSTANTIATE_TEST_SUITE_P(Modes, ViewGl,
                         ::testing::Values(GlCase{"flat", 30.0}, GlCase{"gouraud", 30.0}, GlCase{"phong", 30.0},
                                           GlCase{"lighttex", 30.0}, GlCase{"lighttex-split", 30.0}),
                         [](const ::testing::TestParamInfo<GlCase>& param) {
                             std::string n = param.param.mode;
                             for (char& ch : n) ch = ch == '-' ? '_' : ch;
                             return n;
                         });

TEST(ViewNoDisplay, FailsWithExit2AndSuggestsRunOrXvfb) {
    const Result r = shell("env -u DISPLAY -u WAYLAND_DISPLAY " + kSkylit + " view --embedded --frames 1" + kSize);
    EXPECT_EQ(r.exitCode, 2) << r.output;
    EXPECT_NE(r.output.find("skylit run"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("xvfb-run"), std::string::npos) << r.output;
}

// Headless commands never need a display: with none, and with one that does not exist
// (which GLFW would fail to open, were it initialised), run and profile still work.
TEST(ViewNoDisplay, RunAndProfileWorkWithoutADisplay) {
    const auto out = tempDir() / "headless";
    for (const char* display : {"env -u DISPLAY -u WAYLAND_DISPLAY ", "env DISPLAY=:8765 "}) {
        const Result run = shell(std::string(display) + kSkylit + " run --embedded --frames 2 --every 1" + kSize +
                                 " --out " + out.string());
        EXPECT_EQ(run.exitCode, 0) << run.output;
        EXPECT_TRUE(std::filesystem::exists(out / "frames" / "frame_000001.png"));
        // profile exits 3 when p99 is over the budget, which depends on the machine's load.
        const Result prof = shell(std::string(display) + kSkylit + " profile --embedded --frames 2" + kSize +
                                  " --out " + out.string());
        EXPECT_TRUE(prof.exitCode == 0 || prof.exitCode == 3) << prof.output;
        EXPECT_TRUE(std::filesystem::exists(out / "profile" / "summary.json"));
        std::filesystem::remove_all(out);
    }
}

}  // namespace
}  // namespace skylit::app
