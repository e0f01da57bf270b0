// The main job's loop (app/run.h): bit-identical frames across runs and thread counts on
// the virtual clock, a sub-range equal to the same frames of a full run, the profile
// files, the frame-time statistics, and bad input.
#include <gtest/gtest.h>

#include <sys/resource.h>

#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/profile.h"
#include "app/run.h"
#include "base/error.h"

namespace skylit::app {
namespace {

RunOptions smallRun(int threads) {
    RunOptions o;
    o.embedded = true;
    o.embeddedBaseDir = SKYLIT_SOURCE_DIR;
    o.overrides = {"output.width=160", "output.height=90"};
    o.frames = 8;
    o.every = 0;
    o.threads = threads;
    o.writeProfile = false;
    o.keepFrames = true;
    return o;
}

std::string slurp(const std::filesystem::path& p) {
    std::ifstream f(p);
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
}

TEST(Run, FramesAreBitIdenticalAcrossRunsAndThreadCounts) {
    const RunResult a = runScene(smallRun(1));
    const RunResult b = runScene(smallRun(1));
    const RunResult c = runScene(smallRun(2));
    ASSERT_EQ(a.frames.size(), 8u);
    // The scene moves, so equal frames are not equal by accident (a blank image would be).
    EXPECT_NE(a.frames.front(), a.frames.back());
    for (std::size_t i = 0; i < a.frames.size(); ++i) {
        EXPECT_EQ(a.frames[i], b.frames[i]) << "frame " << i << " differs between two runs";
        EXPECT_EQ(a.frames[i], c.frames[i]) << "frame " << i << " differs between 1 and 2 threads";
    }
    EXPECT_EQ(a.records.front().simTimeIso, "2024-06-21T08:00:00.000Z");
}

// The main job once showed 2 of its 112 objects in its median frame (the lead and the
// ground): the rest flew behind and beside the chase camera. Counted as the run counts
// them (frames.csv's objects_drawn: in the frustum and covering a pixel), at 1280x720.
TEST(Run, TheDefaultScenesMedianFrameDrawsAtLeast25Aircraft) {
    RunOptions o;
    o.config = std::filesystem::path(SKYLIT_SOURCE_DIR) / "config/default.toml";
    o.range = std::make_pair(std::int64_t{299}, std::int64_t{300});  // the middle of frames 0..599
    o.every = 0;
    o.threads = 2;
    o.writeProfile = false;
    const RunResult r = runScene(o);
    ASSERT_EQ(r.records.size(), 2u);
    EXPECT_EQ(r.width, 1280);
    for (const auto& rec : r.records) {
        const std::uint64_t all = rec.render.objectsDrawn + rec.render.objectsCulled + rec.objectsUnposed;
        EXPECT_GE(all, 101u) << "the scene must still hold 100 aircraft and the ground";
        // objects_drawn counts the ground too: it fills the lower half of every frame.
        EXPECT_GE(rec.render.objectsDrawn, 25u + 1u) << "frame " << rec.frame;
    }
}

TEST(Run, ARangeGivesTheSameFramesAsTheFullRun) {
    const RunResult full = runScene(smallRun(2));
    RunOptions o = smallRun(2);
    o.range = std::make_pair(std::int64_t{3}, std::int64_t{5});
    const RunResult part = runScene(o);
    ASSERT_EQ(part.frames.size(), 3u);
    ASSERT_EQ(part.records.front().frame, 3);
    for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(part.frames[i], full.frames[3 + i]) << "frame " << 3 + i;
}

TEST(Run, WritesTheProfileFilesAndFrames) {
    const auto dir = std::filesystem::temp_directory_path() / "skylit-test-run-profile";
    std::filesystem::remove_all(dir);
    RunOptions o = smallRun(2);
    o.frames = 4;
    o.every = 2;
    o.keepFrames = false;
    o.writeProfile = true;
    o.out = dir;
    const RunResult r = runScene(o);
    for (const char* name : {"frames.csv", "summary.json", "trace.json", "frametimes.svg", "summary.md"}) {
        EXPECT_TRUE(std::filesystem::exists(dir / "profile" / name)) << name;
    }
    EXPECT_TRUE(std::filesystem::exists(dir / "frames" / "frame_000000.png"));
    EXPECT_TRUE(std::filesystem::exists(dir / "frames" / "frame_000002.png"));
    EXPECT_FALSE(std::filesystem::exists(dir / "frames" / "frame_000001.png"));
    const std::string csv = slurp(dir / "profile" / "frames.csv");
    EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 5) << "a header and one line per frame";
    EXPECT_NE(slurp(dir / "profile" / "summary.json").find("\"p99_9\""), std::string::npos);
    // trace.json is streamed by hand during the run: it must still be one JSON document,
    // two metadata events and per frame one frame span and six stage spans (sim, scene,
    // governor, objects, geometry, tiles).
    const auto trace = nlohmann::json::parse(slurp(dir / "profile" / "trace.json"));
    EXPECT_EQ(trace.at("traceEvents").size(), 2u + 4u * 7u);
    const auto summary = nlohmann::json::parse(slurp(dir / "profile" / "summary.json"));
    EXPECT_EQ(summary.at("frames"), 4);
    EXPECT_LE(summary.at("frame_ms").at("p50").get<double>(), summary.at("frame_ms").at("max").get<double>());
    EXPECT_FALSE(std::filesystem::exists(dir / "profile" / "trace.json.tmp"));
    EXPECT_EQ(r.records.size(), 4u);
    // The embedded scene is named "<embedded>": the plot must escape it to stay valid XML.
    const std::string plot = slurp(dir / "profile" / "frametimes.svg");
    EXPECT_NE(plot.find("&lt;embedded&gt;"), std::string::npos);
    EXPECT_EQ(plot.find("<embedded>"), std::string::npos);
    std::filesystem::remove_all(dir);
}

TEST(Run, TheGovernorRunsAndReportsItsErrorCost) {
    RunOptions o = smallRun(2);
    o.governor = true;
    o.psnrEvery = 4;
    const RunResult r = runScene(o);
    ASSERT_EQ(r.psnr.size(), 2u);  // frames 0 and 4
    for (const auto& rec : r.records) {
        std::uint32_t n = 0;
        for (auto k : rec.objectsPerTier) n += k;
        EXPECT_EQ(n + rec.objectsUnposed, 111u) << "every object of the default scene has a tier or was left unposed";
    }
}

TEST(Run, ProfileExitsThreeWhenP99IsOverTheBudget) {
    RunOptions o = smallRun(1);
    o.frames = 3;
    o.keepFrames = false;
    o.overrides.push_back("budget.frame_ms=0.0001");  // no frame renders in 100 ns
    EXPECT_EQ(profileExitCode(runScene(o)), 3);
    o.overrides.back() = "budget.frame_ms=10000";
    EXPECT_EQ(profileExitCode(runScene(o)), 0);
}

// --video through a stand-in ffmpeg that stores its stdin in its last argument, so the
// pipe (frame count, size, byte order of the RGBA stream) is checked without ffmpeg.
TEST(Run, VideoPipesRawFramesToFfmpegOrRefusesToStartWithoutIt) {
    const auto dir = std::filesystem::temp_directory_path() / "skylit-test-run-video";
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir / "bin");
    {
        std::ofstream f(dir / "bin" / "ffmpeg");
        f << "#!/bin/sh\nfor a; do last=$a; done\n/bin/cat > \"$last\"\n";
    }
    std::filesystem::permissions(dir / "bin" / "ffmpeg", std::filesystem::perms::owner_all);
    const std::string oldPath = std::getenv("PATH") ? std::getenv("PATH") : "";
    RunOptions o = smallRun(1);
    o.frames = 3;
    o.overrides = {"output.width=16", "output.height=9"};
    o.video = true;
    o.out = dir / "out";
    setenv("PATH", (dir / "bin").c_str(), 1);
    const RunResult r = runScene(o);
    EXPECT_TRUE(r.notes.empty());
    EXPECT_EQ(std::filesystem::file_size(dir / "out" / "run.mp4"), 3u * 16u * 9u * 4u);
    const std::string raw = slurp(dir / "out" / "run.mp4");
    ASSERT_EQ(raw.size(), 3u * 16u * 9u * 4u);
    EXPECT_EQ(std::memcmp(raw.data() + 2 * 16 * 9 * 4, r.frames[2].data(), 16 * 9 * 4), 0) << "frame 2's bytes";
    // Without ffmpeg: an input error before the first frame, and nothing written.
    std::filesystem::remove_all(dir / "out");
    setenv("PATH", (dir / "empty").c_str(), 1);
    try {
        runScene(o);
        ADD_FAILURE() << "expected an InputError";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("--video needs ffmpeg on PATH"), std::string::npos) << e.what();
    }
    setenv("PATH", oldPath.c_str(), 1);
    EXPECT_FALSE(std::filesystem::exists(dir / "out"));
    std::filesystem::remove_all(dir);
}

TEST(FrameTimes, PercentilesAndLowsByNearestRank) {
    std::vector<double> ms;
    for (int i = 1000; i >= 1; --i) ms.push_back(i);  // order must not matter
    const FrameTimeSummary s = summarizeFrameTimes(ms, 16.7);
    EXPECT_EQ(s.frames, 1000u);
    EXPECT_EQ(s.p50, 500.0);
    EXPECT_EQ(s.p95, 950.0);
    EXPECT_EQ(s.p99, 990.0);
    EXPECT_EQ(s.p999, 999.0);
    EXPECT_EQ(s.maxMs, 1000.0);
    EXPECT_DOUBLE_EQ(s.meanMs, 500.5);
    EXPECT_DOUBLE_EQ(s.low1Fps, 1000.0 / 995.5);  // mean of the slowest 10 frames
    EXPECT_DOUBLE_EQ(s.low01Fps, 1.0);            // the slowest frame alone
    EXPECT_EQ(s.misses, 984u);                    // 17..1000 ms
    const FrameTimeSummary one = summarizeFrameTimes({4.0}, 16.7);
    EXPECT_EQ(one.p99, 4.0);
    EXPECT_EQ(one.misses, 0u);
}

TEST(Run, BadInputIsAnInputError) {
    EXPECT_THROW(parseFrameRange("--frames", "5:3"), InputError);
    EXPECT_THROW(parseFrameRange("--frames", "3"), InputError);
    EXPECT_THROW(parseFrameRange("--frames", "a:4"), InputError);
    EXPECT_THROW(parseFrameRange("--frames", "-1:4"), InputError);
    EXPECT_EQ(parseFrameRange("--frames", "3:5"), std::make_pair(std::int64_t{3}, std::int64_t{5}));
    RunOptions o = smallRun(1);
    o.writeProfile = true;
    o.out = "/proc/skylit-cannot-write-here";
    EXPECT_THROW(runScene(o), InputError);
    RunOptions missing = smallRun(1);
    missing.embedded = false;
    missing.config = "/nonexistent/scene.toml";
    EXPECT_THROW(runScene(missing), InputError);
    RunOptions badSet = smallRun(1);
    badSet.overrides.push_back("output.widht=3");
    EXPECT_THROW(runScene(badSet), InputError);
}

TEST(Run, ScaleCountsTakesPlainPositiveFactorsOnly) {
    EXPECT_EQ(parseCountScale("0.1"), 0.1);
    EXPECT_EQ(parseCountScale("3"), 3.0);
    EXPECT_EQ(parseCountScale("1e-3"), 1e-3);
    for (const char* bad : {"", "0", "-1", "-0.5", "nan", "NaN", "inf", "-inf", "1e999", "0x10", " 1", "1 ", "1.5x",
                            "1e", "--1", "1..2"}) {
        EXPECT_THROW(parseCountScale(bad), InputError) << "'" << bad << "'";
    }
    EXPECT_THROW(parseCountScale(std::string(100, '1')), InputError) << "over 64 characters";
}

// A disk that fills mid-run, made with RLIMIT_FSIZE (every write past the limit fails with
// EFBIG; SIGXFSZ ignored so that it is an error, not a kill): the run stops with an error
// naming the file, leaves no temporary file, and the profile of an earlier run in the
// same folder stays whole.
TEST(Run, AWriteThatFailsMidRunStopsItAndLeavesTheOldProfileWhole) {
    const auto dir = std::filesystem::temp_directory_path() / "skylit-test-full-disk";
    std::filesystem::remove_all(dir);
    RunOptions o = smallRun(1);
    o.overrides = {"output.width=32", "output.height=18"};
    o.keepFrames = false;
    o.writeProfile = true;
    o.out = dir;
    o.frames = 4;
    runScene(o);  // the earlier, good profile
    const std::string oldSummary = slurp(dir / "profile" / "summary.json");
    ASSERT_FALSE(oldSummary.empty());

    o.frames = 3000;  // its trace passes the limit after a few hundred frames
    o.every = 7;      // and frame PNGs are being written too
    struct rlimit old {};
    ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &old), 0);
    const auto oldHandler = std::signal(SIGXFSZ, SIG_IGN);
    struct rlimit small = old;
    small.rlim_cur = 256 * 1024;
    ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &small), 0);
    std::string message;
    try {
        runScene(o);
    } catch (const std::runtime_error& e) {
        message = e.what();
    }
    setrlimit(RLIMIT_FSIZE, &old);
    std::signal(SIGXFSZ, oldHandler);

    EXPECT_NE(message.find("cannot write"), std::string::npos) << message;
    EXPECT_NE(message.find(dir.string()), std::string::npos) << message;
    for (const auto& e : std::filesystem::directory_iterator(dir / "profile")) {
        EXPECT_NE(e.path().extension(), ".tmp") << e.path() << " left behind";
    }
    for (const auto& e : std::filesystem::directory_iterator(dir / "frames")) {
        EXPECT_NE(e.path().extension(), ".tmp") << e.path() << " left behind";
    }
    EXPECT_EQ(slurp(dir / "profile" / "summary.json"), oldSummary);
    EXPECT_TRUE(nlohmann::json::accept(slurp(dir / "profile" / "trace.json")));
    std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace skylit::app
