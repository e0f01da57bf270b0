// Scene files and --set overrides against hostile input: nesting deeper than kMaxTomlDepth
// is refused (with its line) before toml++ recurses into it, an override index that does
// not fit an integer is a located error, time-like settings outside their documented
// ranges and object counts over kMaxSceneObjects are refused by the checker, and a path
// that is not a regular file is refused before it is read. Each test is named after the
// failure it pins.
#include <gtest/gtest.h>

#include <filesystem>
#include <initializer_list>
#include <string>
#include <string_view>

#include "base/error.h"
#include "scene/scene_file.h"
#include "scene_test_util.h"

namespace {

using skylit::InputError;
using namespace skylit::scene;
using skylit::scene::testing::errorOf;
using skylit::scene::testing::kMinimal;

// Concatenation by append: GCC 12's -Wrestrict misfires on chains of operator+.
std::string cat(std::initializer_list<std::string_view> parts) {
    std::string out;
    for (const auto p : parts) out.append(p);
    return out;
}

std::string repeat(const std::string& s, std::size_t n) {
    std::string out;
    out.reserve(s.size() * n);
    for (std::size_t i = 0; i < n; ++i) out += s;
    return out;
}

TEST(SceneLimits, DeepDottedKeyIsRefusedBeforeParsing) {
    // Was: SIGSEGV (stack overflow in toml++'s recursion).
    const std::string text = cat({kMinimal, "a", repeat(".a", 300'000), " = 1\n"});
    const InputError e = errorOf(text);
    EXPECT_NE(std::string(e.what()).find("kMaxTomlDepth"), std::string::npos) << e.what();
    EXPECT_EQ(e.line(), 8);
}

TEST(SceneLimits, DeepArraysAndInlineTablesAreRefusedBeforeParsing) {
    {
        const std::string text = cat({kMinimal, "x = ", repeat("[", 200'000), repeat("]", 200'000), "\n"});
        const InputError e = errorOf(text);
        EXPECT_NE(std::string(e.what()).find("kMaxTomlDepth"), std::string::npos) << e.what();
        EXPECT_EQ(e.line(), 8);
    }
    {
        const std::string text = cat({kMinimal, "x = ", repeat("{a=", 200'000), "1", repeat("}", 200'000), "\n"});
        const InputError e = errorOf(text);
        EXPECT_NE(std::string(e.what()).find("kMaxTomlDepth"), std::string::npos) << e.what();
    }
    {
        // A deep table header: [a.a.a. ...]
        const std::string text = cat({kMinimal, "[a", repeat(".a", 100'000), "]\n"});
        const InputError e = errorOf(text);
        EXPECT_NE(std::string(e.what()).find("kMaxTomlDepth"), std::string::npos) << e.what();
    }
}

TEST(SceneLimits, BracketsInStringsAndCommentsAreNotNesting) {
    const std::string deep = repeat("[{.", 200);
    const std::string text = cat(
        {kMinimal, "# ", deep, "\n[camera]\ntarget = \"", deep, "\"\n'quoted.key", deep, "' = 1\n"});
    const InputError e = errorOf(text);  // the target and key do not exist, but it parsed
    EXPECT_EQ(std::string(e.what()).find("kMaxTomlDepth"), std::string::npos) << e.what();
    // Multi-line strings too.
    const std::string text2 = cat({kMinimal, "[camera]\ntarget = \"\"\"\n", deep, "\n\"\"\"\n"});
    const InputError e2 = errorOf(text2);
    EXPECT_EQ(std::string(e2.what()).find("kMaxTomlDepth"), std::string::npos) << e2.what();
}

TEST(SceneLimits, DepthErrorLineCountsLinesInsideMultiLineStrings) {
    const std::string text = cat({kMinimal, "[camera]\ntarget = \"\"\"one \\\ntwo\nthree\"\"\"\n",
                                  "x = ", repeat("[", 100), repeat("]", 100), "\n"});
    const InputError e = errorOf(text);
    EXPECT_NE(std::string(e.what()).find("kMaxTomlDepth"), std::string::npos) << e.what();
    EXPECT_EQ(e.line(), 12);
}

TEST(SceneLimits, DeepOverrideIsRefused) {
    const std::string o = cat({"a", repeat(".a", 300'000), "=1"});
    const InputError e = errorOf(kMinimal, {o});
    EXPECT_NE(std::string(e.what()).find("kMaxTomlDepth"), std::string::npos);
    EXPECT_EQ(e.file().rfind("--set a.a.a", 0), 0u);
}

TEST(SceneLimits, OverrideIndexTooLargeForAnIntegerIsALocatedError) {
    // Was: "internal error" (std::stoul threw out_of_range), exit 1.
    const InputError e = errorOf(kMinimal, {"objects.99999999999999999999.count=2"});
    EXPECT_EQ(e.file(), "--set objects.99999999999999999999.count=2");
    EXPECT_NE(std::string(e.what()).find("expected an index in [0, 1)"), std::string::npos) << e.what();
}

TEST(SceneLimits, AbsurdFrameRateIsRefused) {
    // Was: accepted, and the run later aborted in time arithmetic.
    const InputError e = errorOf(kMinimal, {"output.frame_rate_hz=1e-10"});
    EXPECT_EQ(e.file(), "--set output.frame_rate_hz=1e-10");
    EXPECT_NE(std::string(e.what()).find("output.frame_rate_hz"), std::string::npos) << e.what();
}

TEST(SceneLimits, RunThatWouldEndAfter2100IsRefused) {
    // 10^7 frames at 1 Hz at 10^4 simulated seconds per second is 3 000 years.
    const InputError e = errorOf(kMinimal, {"output.frames=10000000", "output.frame_rate_hz=1", "time.rate=10000"});
    EXPECT_NE(std::string(e.what()).find("2100"), std::string::npos) << e.what();
}

TEST(SceneLimits, ObjectCountSummedOverGroupsIsLimited) {
    // 101 groups of 100 000 copies: 10.1 M objects, over kMaxSceneObjects.
    std::string text = "[origin]\nlat_deg = 0\nlon_deg = 0\n";
    for (int i = 0; i < 101; ++i) {
        text +=
            "[[objects]]\nmodel = \"m.obj\"\ncount = 100000\nmotion = { type = \"circle\", "
            "centre_lat_deg = 0, centre_lon_deg = 0 }\n";
    }
    const InputError e = errorOf(text);
    EXPECT_NE(std::string(e.what()).find("kMaxSceneObjects"), std::string::npos) << e.what();
    EXPECT_GT(e.line(), 0);
}

TEST(SceneLimits, HugeUnknownNamesAreReportedWithoutASuggestion) {
    // Was: the did-you-mean search measured the edit distance of every pair, O(length x
    // length): a 100 000-character material name against another took about 10^10 steps
    // (60 s). The hostile corpus holds the time (20 s limit); this test, the messages.
    const std::string defined(100'000, 'a'), asked(100'000, 'b');
    const std::string text = cat({"[origin]\nlat_deg = 0\nlon_deg = 0\n[materials.", defined,
                                  "]\ndiffuse = 0.5\n[[objects]]\nmodel = \"m.obj\"\nmaterial = \"", asked,
                                  "\"\nmotion = { type = \"static\", lat_deg = 0, lon_deg = 0 }\n"});
    const InputError e = errorOf(text);
    EXPECT_NE(std::string(e.what()).find("no material"), std::string::npos);
    // A long unknown key and value: no suggestion, and quick.
    const InputError k = errorOf(cat({kMinimal, "[camera]\n", std::string(4'000'000, 'k'), " = 1\n"}));
    EXPECT_NE(std::string(k.what()).find("unknown key"), std::string::npos);
    const InputError v = errorOf(kMinimal, {"camera.mode=" + std::string(4'000'000, 'o')});
    EXPECT_NE(std::string(v.what()).find("unknown value"), std::string::npos);
}

TEST(SceneLimits, LongCameraTargetAgainstManyObjectsIsALocatedError) {
    // Was: the target was searched for '#' once per object, O(objects x target length),
    // over 120 s. The hostile corpus holds the time (20 s limit); this test, the message.
    std::string text = "[origin]\nlat_deg = 0\nlon_deg = 0\n";
    for (int i = 0; i < 20'000; ++i) {
        text +=
            "[[objects]]\nmodel = \"m.obj\"\nmotion = { type = \"static\", lat_deg = 0, "
            "lon_deg = 0 }\n";
    }
    text += cat({"[camera]\ntarget = \"", std::string(8'000'000, 't'), "\"\n"});
    const InputError e = errorOf(text);
    EXPECT_NE(std::string(e.what()).find("camera.target: no object"), std::string::npos);
}

TEST(SceneLimits, SceneFileThatIsNotARegularFileIsRefused) {
    // Was: /dev/zero was read until memory ran out.
    try {
        loadSceneFile("/dev/zero");
        ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("not a regular file"), std::string::npos) << e.what();
    }
    try {
        loadSceneFile(std::filesystem::temp_directory_path());
        ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("not a regular file"), std::string::npos) << e.what();
    }
}

}  // namespace
