// `skylit view` end to end: the real binary opens a real window under Xvfb (Mesa llvmpipe),
// renders N frames on the virtual clock and saves the window's contents; the software
// backend's screenshot must equal runScene's headless frame pixel for pixel, and the GL
// backend's must match the software image within a stated PSNR per shading mode. Without
// a display the viewer must fail with exit 2 and say what to do, while the headless
// commands work. Tests that need xvfb-run skip (visibly, SKYLIT_SKIP: under CI=true a failure)
// where it is absent.
//
// Under ASan the child skylit processes that open a window load Mesa; see childEnv() for
// what LeakSanitizer is told in those children only.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <regex>
#include <string>
#include <thread>

#include "app/image_error.h"
#include "app/png_io.h"
#include "app/run.h"
#include "render/types.h"
#include "shell.h"
#include "sim/net_fdm.h"
#include "skip.h"

namespace skylit::app {
namespace {

using Result = skylit::testing::ShellResult;
using skylit::testing::shell;

bool haveXvfbRun() {
    return shell("command -v xvfb-run").exitCode == 0;
}

const std::string kSkylit = SKYLIT_BIN;
const std::string kSize = " --set output.width=320 --set output.height=180";
constexpr int kFrames = 3;

std::filesystem::path tempDir() {
    const auto d = std::filesystem::temp_directory_path() / ("skylit-test-view-" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
}

// The environment of a child that loads the GL driver. Under ASan, LeakSanitizer reports
// two 56-byte blocks whose stacks end, after calloc, in a module it can no longer name
// ("<unknown module>": GLFW's glfwTerminate unloads libGL and with it Mesa's dlopen'd
// driver before the leak check runs), so no suppression can match them by library. Leak
// detection is therefore off in those children only; address and undefined-behaviour
// checks stay on in them, and leaks in skylit's code stay checked everywhere else (this
// binary's in-process runScene, test_app, and the children that open no window). The
// suppression file still names the driver libraries for runs where they are attributed.
// Without ASan these variables are ignored.
std::string childEnv() {
    const char* asan = std::getenv("ASAN_OPTIONS");
    return std::string("ASAN_OPTIONS='") + (asan ? asan : "") +
           ":detect_leaks=0' LSAN_OPTIONS=suppressions=" + SKYLIT_LSAN_SUPP + ":print_suppressions=0 ";
}

// Runs `skylit view --frames kFrames --screenshot PNG` under a fresh Xvfb and reads the PNG.
std::vector<std::uint32_t> viewScreenshot(const std::string& args, const std::string& name, int& w, int& h,
                                          const std::string& size = kSize) {
    const auto png = tempDir() / name;
    std::filesystem::remove(png);
    const Result r = shell(childEnv() + "xvfb-run -a -s '-screen 0 1024x768x24' " + kSkylit +
                           " view --embedded --no-vsync --frames " + std::to_string(kFrames) + size + " " + args +
                           " --screenshot " + png.string());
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
    if (!haveXvfbRun()) SKYLIT_SKIP() << "xvfb-run is not installed (scripts/install-deps.sh adds xvfb)";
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

// Display channels side by side (docs/channels.md): the window of config/three-channel.toml
// holds its three channels left to right in the file's order, each pixel for pixel the
// frame `skylit run` writes for that channel.
TEST(ViewXvfb, ChannelsSideBySideAreRunsChannelFrames) {
    if (!haveXvfbRun()) SKYLIT_SKIP() << "xvfb-run is not installed (scripts/install-deps.sh adds xvfb)";
    std::string size;
    for (int k = 0; k < 3; ++k) {
        size += " --set channels." + std::to_string(k) + ".width=160 --set channels." + std::to_string(k) +
                ".height=90";
    }
    const auto png = tempDir() / "channels.png";
    std::filesystem::remove(png);
    const std::string config = std::string(SKYLIT_SOURCE_DIR) + "/config/three-channel.toml";
    const Result r = shell(childEnv() + "xvfb-run -a -s '-screen 0 1024x768x24' " + kSkylit + " view " + config +
                           " --no-vsync --frames " + std::to_string(kFrames) + size + " --screenshot " + png.string());
    ASSERT_EQ(r.exitCode, 0) << r.output;
    int w = 0, h = 0;
    const auto shot = readPng(png, w, h);
    ASSERT_EQ(w, 480);
    ASSERT_EQ(h, 90);
    const auto out = tempDir() / "channels-run";
    std::filesystem::remove_all(out);
    const Result run = shell(kSkylit + " run " + config + " --frames " + std::to_string(kFrames) + " --every " +
                             std::to_string(kFrames - 1) + size + " --out " + out.string());
    ASSERT_EQ(run.exitCode, 0) << run.output;
    char name[32];
    std::snprintf(name, sizeof name, "frame_%06d.png", kFrames - 1);
    const int ids[3] = {1, 0, 2};  // the file's order, left to right
    for (int k = 0; k < 3; ++k) {
        int cw = 0, ch = 0;
        const auto frame = readPng(out / "frames" / ("ch" + std::to_string(ids[k])) / name, cw, ch);
        ASSERT_EQ(cw, 160);
        ASSERT_EQ(ch, 90);
        std::size_t differing = 0;
        for (int y = 0; y < 90; ++y)
            for (int x = 0; x < 160; ++x)
                differing += shot[std::size_t(y) * 480 + std::size_t(160 * k + x)] != frame[std::size_t(y) * 160 + x];
        EXPECT_EQ(differing, 0u) << "channel " << ids[k] << " (window third " << k << ")";
    }
}

// Pixels that differ between two images of the same size (all of them if the sizes differ).
std::size_t differingPixels(const std::vector<std::uint32_t>& a, const std::vector<std::uint32_t>& b) {
    if (a.size() != b.size()) return std::max(a.size(), b.size());
    std::size_t n = 0;
    for (std::size_t i = 0; i < a.size(); ++i) n += a[i] != b[i];
    return n;
}

// The keys, driven by --keys before the first frame, land where the equivalent scene keys
// or options do: M twice from lighttex-split is gouraud; C from chase is the cockpit
// camera; T moves the start an hour on (the sun moves, the aircraft keep their scene time).
TEST(ViewXvfb, KeysReachTheSameFramesAsTheEquivalentOptions) {
    if (!haveXvfbRun()) SKYLIT_SKIP() << "xvfb-run is not installed (scripts/install-deps.sh adds xvfb)";
    int w = 0, h = 0;
    const auto base = viewScreenshot("", "k0.png", w, h);
    const auto mm = viewScreenshot("--keys mm", "k1.png", w, h);
    const auto gouraud = viewScreenshot("--mode gouraud", "k2.png", w, h);
    ASSERT_FALSE(base.empty());
    EXPECT_EQ(differingPixels(mm, gouraud), 0u) << "--keys mm against --mode gouraud";
    EXPECT_GT(differingPixels(mm, base), 0u) << "M changed nothing";

    RunOptions cockpit = headless();
    cockpit.overrides.push_back("camera.mode=cockpit");
    const auto c = viewScreenshot("--keys c", "k3.png", w, h);
    EXPECT_EQ(differingPixels(c, runScene(cockpit).frames.back()), 0u) << "--keys c against camera.mode=cockpit";
    EXPECT_GT(differingPixels(c, base), 0u) << "C changed nothing";

    RunOptions later = headless();
    later.overrides.push_back("time.start_utc=2024-06-21T09:00:00Z");  // the embedded scene starts at 08:00
    const auto t = viewScreenshot("--keys t", "k4.png", w, h);
    EXPECT_EQ(differingPixels(t, runScene(later).frames.back()), 0u) << "--keys t against a start one hour later";
    EXPECT_GT(differingPixels(t, base), 0u) << "T changed nothing";
}

// bench shading --backend gl puts the GL backend beside the software renderer, with the
// ratio, in shading.md; a tiny scene keeps it short.
TEST(ViewXvfb, BenchShadingWithTheGlBackendWritesBothColumns) {
    if (!haveXvfbRun()) SKYLIT_SKIP() << "xvfb-run is not installed (scripts/install-deps.sh adds xvfb)";
    const auto out = tempDir() / "bench";
    const Result r = shell(childEnv() + "xvfb-run -a " + kSkylit +
                           " bench shading --backend gl --sphere 160 --size 160x120 --frames 2 --warmup 0"
                           " --no-texture-study --out " +
                           out.string());
    ASSERT_EQ(r.exitCode, 0) << r.output;
    std::FILE* f = std::fopen((out / "shading.md").c_str(), "r");
    ASSERT_NE(f, nullptr);
    std::string md;
    char buf[4096];
    while (std::fgets(buf, sizeof buf, f)) md += buf;
    std::fclose(f);
    EXPECT_NE(md.find("## GL backend beside the software renderer"), std::string::npos) << md;
    EXPECT_NE(md.find("| GL / software |"), std::string::npos) << md;
    // One row per mode in the GL table, each with a finite or inf PSNR.
    EXPECT_NE(md.find("| sphere-160 | 160x120 | lighttex-split |"), std::string::npos) << md;
}

TEST(ViewNoDisplay, BadKeysAreAnInputErrorBeforeAnyWindow) {
    const Result r = shell("env -u DISPLAY -u WAYLAND_DISPLAY " + kSkylit + " view --embedded --keys 'm1'" + kSize);
    EXPECT_EQ(r.exitCode, 2) << r.output;
    EXPECT_NE(r.output.find("--keys"), std::string::npos) << r.output;
}

TEST(ViewNoDisplay, BadListenSpecIsAnInputErrorBeforeAnyWindow) {
    const Result r = shell("env -u DISPLAY -u WAYLAND_DISPLAY " + kSkylit +
                           " view --embedded --listen native-fdm:tcp:5501" + kSize);
    EXPECT_EQ(r.exitCode, 2) << r.output;
    EXPECT_NE(r.output.find("native-fdm:tcp:5501"), std::string::npos) << r.output;
}

// `skylit view --listen`: a FlightGear-shaped sender on loopback while the window renders;
// the viewer's closing report must count the stream's packets as received and accepted.
TEST(ViewXvfb, ListenTakesALiveStreamAndReportsIt) {
    if (!haveXvfbRun()) SKYLIT_SKIP() << "xvfb-run not found: the window tests need it";
    // A free port: bind port 0, read it back, release it for the child.
    int probe = socket(AF_INET, SOCK_DGRAM, 0);
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    ASSERT_EQ(bind(probe, reinterpret_cast<sockaddr*>(&addr), sizeof addr), 0);
    socklen_t len = sizeof addr;
    ASSERT_EQ(getsockname(probe, reinterpret_cast<sockaddr*>(&addr), &len), 0);
    const int port = ntohs(addr.sin_port);
    close(probe);

    std::atomic<bool> stop{false};
    std::thread sender([&] {
        const int fd = socket(AF_INET, SOCK_DGRAM, 0);
        sim::NetFdm p;
        p.latitude = 47.0 * 3.141592653589793 / 180.0;
        p.longitude = 8.0 * 3.141592653589793 / 180.0;
        p.altitude = 1500.0;
        for (std::uint32_t k = 0; !stop.load(); ++k) {
            p.visibility = static_cast<float>(k);  // no two packets byte-equal (duplicates drop)
            const auto wire = sim::encodeNetFdm(p);
            sendto(fd, wire.data(), wire.size(), 0, reinterpret_cast<const sockaddr*>(&addr), sizeof addr);
            std::this_thread::sleep_for(std::chrono::milliseconds(5));
        }
        close(fd);
    });
    const Result r = shell(
        childEnv() + "xvfb-run -a -s '-screen 0 1024x768x24' " + kSkylit +
        " view --embedded --no-vsync --frames 120 --listen native-fdm:udp:127.0.0.1:" + std::to_string(port) + kSize);
    stop = true;
    sender.join();
    ASSERT_EQ(r.exitCode, 0) << r.output;
    std::smatch m;
    ASSERT_TRUE(std::regex_search(r.output, m, std::regex(R"(received (\d+), accepted (\d+))"))) << r.output;
    EXPECT_GT(std::stol(m[2].str()), 0) << r.output;
    EXPECT_LE(std::stol(m[2].str()), std::stol(m[1].str())) << r.output;
}

// GL against software in every mode, on the same config and virtual time, over every
// pixel of a close-up that the aircraft mostly fills. Mesa llvmpipe measured 84 to 90 dB
// (docs/view.md: it rasterizes with the same 8-bit sub-pixel grid and top-left rule, so
// only a few channel values differ by 1); the threshold, 70 dB, leaves 14 dB for other
// Mesa versions. It is not loose: the test also requires each GL image to be below it
// against the software image of the next mode, i.e. a GL shader that computed a
// neighbouring mode's formula would fail.
constexpr double kGlMinPsnrDb = 70.0;
constexpr const char* kModes[] = {"flat", "gouraud", "phong", "lighttex", "lighttex-split"};

// The close-up's screenshot. backend: "gl", "soft" (its background per pixel, as the GL
// backend draws it: the reference) or "soft-cells" (the software default, whose background
// is interpolated over 4-pixel cells). extra: more view arguments (--set ...).
std::vector<std::uint32_t> closeUp(const std::string& backend, const std::string& mode, const std::string& extra = "") {
    static std::map<std::string, std::vector<std::uint32_t>> cache;
    const std::string key = backend + " " + mode + extra;
    auto it = cache.find(key);
    if (it != cache.end()) return it->second;
    const std::string size =
        " --set output.width=640 --set output.height=360 --set camera.mode=orbit"
        " --set camera.orbit.distance_m=35 --set camera.orbit.elevation_deg=25";
    int w = 0, h = 0;
    const std::string args = backend == "gl"     ? "--backend gl"
                             : backend == "soft" ? "--backend soft --background per-pixel"
                                                 : "--backend soft --background cells";
    auto img = viewScreenshot(args + " --mode " + mode + extra, "closeup.png", w, h, size);
    EXPECT_EQ(w * h, 640 * 360);
    return cache.emplace(key, std::move(img)).first->second;
}

class ViewGl : public ::testing::TestWithParam<int> {};

TEST_P(ViewGl, MatchesTheSoftwareImageWithinAStatedPsnr) {
    if (!haveXvfbRun()) SKYLIT_SKIP() << "xvfb-run is not installed (scripts/install-deps.sh adds xvfb)";
    const int m = GetParam();
    const char* mode = kModes[m];
    const char* other = kModes[(m + 1) % 5];
    const auto gl = closeUp("gl", mode);
    const auto soft = closeUp("soft", mode);
    const auto softOther = closeUp("soft", other);
    ASSERT_FALSE(gl.empty());
    ASSERT_EQ(gl.size(), soft.size());
    ASSERT_EQ(gl.size(), softOther.size());
    const ImageError e = compareImages(soft, gl, {});
    const ImageError eOther = compareImages(softOther, gl, {});
    std::printf("[ GL vs soft ] %s: PSNR %.2f dB, mean |d| %.4f, max |d| %d; against soft %s: %.2f dB\n", mode,
                e.psnrDb, e.meanAbs, e.maxAbs, other, eOther.psnrDb);
    EXPECT_GE(e.psnrDb, kGlMinPsnrDb) << mode;
    EXPECT_LT(eOther.psnrDb, kGlMinPsnrDb) << mode << " against " << other;
}

// The software default interpolates its background over 4-pixel cells with the ground's
// textures filtered at the cell's spacing, so against the GL backend's per-pixel ground it
// is softer in the texture's detail: 40.9 dB measured in every mode (mean |d| 1.45/255,
// docs/view.md). The bound, 36 dB, is stated on that measurement; a GL backend without its
// background (10.4 dB measured) would fail it.
constexpr double kGlAgainstCellsMinPsnrDb = 36.0;

TEST(ViewGlBackground, MatchesTheSoftwareDefaultWithinAStatedPsnr) {
    if (!haveXvfbRun()) SKYLIT_SKIP() << "xvfb-run is not installed (scripts/install-deps.sh adds xvfb)";
    const auto gl = closeUp("gl", "lighttex-split");
    const auto cells = closeUp("soft-cells", "lighttex-split");
    ASSERT_FALSE(gl.empty());
    ASSERT_EQ(gl.size(), cells.size());
    const ImageError e = compareImages(cells, gl, {});
    std::printf("[ GL vs soft cells ] PSNR %.2f dB, mean |d| %.4f, max |d| %d\n", e.psnrDb, e.meanAbs, e.maxAbs);
    EXPECT_GE(e.psnrDb, kGlAgainstCellsMinPsnrDb);
}

// The haze on objects: at 300 m visibility the airliner 35 m away keeps 63 % of its
// colour, so a GL backend that hazed the ground but not the objects' fragments, or hazed
// them by another distance, would be far from the software image; the bound is the
// modes' 70 dB.
TEST(ViewGlBackground, HazesObjectsAsTheSoftwareRenderer) {
    if (!haveXvfbRun()) SKYLIT_SKIP() << "xvfb-run is not installed (scripts/install-deps.sh adds xvfb)";
    const std::string thick = " --set atmosphere.visibility_m=300";
    const auto gl = closeUp("gl", "phong", thick);
    const auto soft = closeUp("soft", "phong", thick);
    const auto clear = closeUp("soft", "phong");
    ASSERT_FALSE(gl.empty());
    ASSERT_EQ(gl.size(), soft.size());
    ASSERT_EQ(gl.size(), clear.size());
    const ImageError e = compareImages(soft, gl, {});
    const ImageError eClear = compareImages(clear, soft, {});
    std::printf(
        "[ GL vs soft, 300 m visibility ] PSNR %.2f dB, mean |d| %.4f, max |d| %d; soft against its "
        "clear image: %.2f dB\n",
        e.psnrDb, e.meanAbs, e.maxAbs, eClear.psnrDb);
    EXPECT_GE(e.psnrDb, kGlMinPsnrDb);
    // Not passing by accident: the haze changes the image far beyond the bound.
    EXPECT_LT(eClear.psnrDb, 40.0);
}

// The sun's disc: at 11:30 UTC on the embedded scene's day, the orbit camera 300 m north
// of the lead airliner and 60 degrees below it looks up past it at the sun, whose disc
// (0.53 degrees, about 4 pixels across here) lies near the image centre. Both images must
// hold the disc (pixels of the sun's colour, 1 / 0.96 / 0.9 of full scale) and agree
// within the modes' 70 dB; a GL backend without the disc measured 65.4 dB, and none of its
// pixels would be of the disc's colour.
TEST(ViewGlBackground, DrawsTheSunsDiscAsTheSoftwareRenderer) {
    if (!haveXvfbRun()) SKYLIT_SKIP() << "xvfb-run is not installed (scripts/install-deps.sh adds xvfb)";
    const std::string size =
        " --set output.width=640 --set output.height=360 --set time.start_utc=2024-06-21T11:30:00Z"
        " --set camera.mode=orbit --set camera.orbit.distance_m=300 --set camera.orbit.elevation_deg=-60"
        " --set camera.orbit.azimuth_deg=0";
    int w = 0, h = 0;
    const auto gl = viewScreenshot("--backend gl", "sun-gl.png", w, h, size);
    const auto soft = viewScreenshot("--backend soft --background per-pixel", "sun-soft.png", w, h, size);
    ASSERT_FALSE(gl.empty());
    ASSERT_EQ(gl.size(), soft.size());
    auto discPixels = [](const std::vector<std::uint32_t>& img) {
        int n = 0;
        for (std::uint32_t c : img) {
            const int r = static_cast<int>(c & 0xFFu), g = static_cast<int>((c >> 8) & 0xFFu),
                      b = static_cast<int>((c >> 16) & 0xFFu);
            n += r >= 252 && g >= 240 && g <= 250 && b >= 224 && b <= 236;
        }
        return n;
    };
    const ImageError e = compareImages(soft, gl, {});
    std::printf("[ GL vs soft, sun in view ] PSNR %.2f dB, max |d| %d; disc pixels GL %d, soft %d\n", e.psnrDb,
                e.maxAbs, discPixels(gl), discPixels(soft));
    EXPECT_GE(discPixels(soft), 9) << "the sun's disc is not in the software image: the test sees no disc";
    EXPECT_EQ(discPixels(gl), discPixels(soft));
    EXPECT_GE(e.psnrDb, kGlMinPsnrDb);
}

INSTANTIATE_TEST_SUITE_P(Modes, ViewGl, ::testing::Range(0, 5), [](const ::testing::TestParamInfo<int>& param) {
    std::string n = kModes[param.param];
    for (char& ch : n) ch = ch == '-' ? '_' : ch;
    return n;
});

TEST(ViewNoDisplay, FailsWithExit2AndSuggestsRunOrXvfb) {
    // No display at all, and a display that does not answer (GLFW's own failure).
    for (const char* env : {"env -u DISPLAY -u WAYLAND_DISPLAY ", "env -u WAYLAND_DISPLAY DISPLAY=:8765 "}) {
        const Result r = shell(std::string(env) + kSkylit + " view --embedded --frames 1" + kSize);
        EXPECT_EQ(r.exitCode, 2) << env << r.output;
        EXPECT_NE(r.output.find("skylit run"), std::string::npos) << r.output;
        EXPECT_NE(r.output.find("xvfb-run"), std::string::npos) << r.output;
    }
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

// Removes this process's temporary folder (screenshots, bench output) after the tests.
class TempCleanup : public ::testing::Environment {
public:
    void TearDown() override {
        std::error_code ec;
        std::filesystem::remove_all(tempDir(), ec);
    }
};
const auto* const kCleanup = ::testing::AddGlobalTestEnvironment(new TempCleanup);

}  // namespace
}  // namespace skylit::app
