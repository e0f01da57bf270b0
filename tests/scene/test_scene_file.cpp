// Scene files: the shipped scenes load and say what their comments claim, the embedded
// default equals config/default.toml, overrides apply, and every kind of bad input (bad
// TOML, unknown key, wrong type, out-of-range value, missing key, bad override) is an
// InputError naming file:line:col and the expected form.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <string>

#include "base/error.h"
#include "scene/scene_file.h"
#include "scene_test_util.h"

namespace {

using skylit::InputError;
using namespace skylit::scene;
using skylit::scene::testing::errorOf;
using skylit::scene::testing::kMinimal;

const std::filesystem::path kConfig = std::filesystem::path(SKYLIT_SOURCE_DIR) / "config";

int totalObjects(const SceneConfig& c) {
    int n = 0;
    for (const auto& o : c.objects) n += o.count;
    return n;
}

TEST(SceneFile, DefaultSceneIsTheMainJob) {
    const SceneConfig c = loadSceneFile(kConfig / "default.toml");
    EXPECT_GE(totalObjects(c), 100);
    EXPECT_EQ(c.output.width, 1280);
    EXPECT_EQ(c.output.height, 720);
    EXPECT_DOUBLE_EQ(c.output.frameRateHz, 60.0);
    EXPECT_DOUBLE_EQ(c.frameBudgetMs, 16.7);
    for (const auto& o : c.objects) {
        EXPECT_EQ(o.model.filename(), o.name == "ring" ? "airliner-864.obj" : "airliner.obj");
        EXPECT_TRUE(std::filesystem::exists(o.model)) << o.model;
    }
    EXPECT_EQ(c.time.startUtc.toIso8601Utc(0), "2024-06-21T08:00:00Z");
    EXPECT_EQ(c.camera.mode, CameraMode::Chase);
    EXPECT_EQ(c.objects[1].count, 60);
    EXPECT_DOUBLE_EQ(c.objects[1].phaseStepDeg, 2.0);         // the trail ahead of the lead
    EXPECT_DOUBLE_EQ(c.objects[2].phaseStepDeg, 15.0);        // 360 / count when not given
    EXPECT_FLOAT_EQ(c.objects[0].material.shininess, 48.0f);  // from [materials.livery]
}

TEST(SceneFile, EmbeddedDefaultEqualsConfigDefault) {
    const SceneConfig f = loadSceneFile(kConfig / "default.toml");
    const SceneConfig e = parseSceneText(embeddedDefaultScene(), "<embedded>", SKYLIT_SOURCE_DIR);
    ASSERT_EQ(f.objects.size(), e.objects.size());
    for (std::size_t i = 0; i < f.objects.size(); ++i) {
        const ObjectConfig &a = f.objects[i], &b = e.objects[i];
        EXPECT_EQ(a.name, b.name);
        EXPECT_EQ(a.model, b.model);
        EXPECT_EQ(a.count, b.count);
        EXPECT_EQ(a.motion.kind, b.motion.kind);
        EXPECT_EQ(a.motion.centreLatDeg, b.motion.centreLatDeg);
        EXPECT_EQ(a.motion.radiusM, b.motion.radiusM);
        EXPECT_EQ(a.motion.speedMps, b.motion.speedMps);
        EXPECT_EQ(a.offsetStepEnuM, b.offsetStepEnuM);
        EXPECT_EQ(a.phaseStepDeg, b.phaseStepDeg);
        EXPECT_EQ(a.material.colour, b.material.colour);
    }
    EXPECT_EQ(f.origin.latDeg, e.origin.latDeg);
    EXPECT_EQ(f.time.startUtc, e.time.startUtc);
    EXPECT_EQ(f.camera.mode, e.camera.mode);
    EXPECT_EQ(f.camera.chaseDistanceM, e.camera.chaseDistanceM);
    EXPECT_EQ(f.output.width, e.output.width);
    EXPECT_EQ(f.output.frames, e.output.frames);
    EXPECT_EQ(f.frameBudgetMs, e.frameBudgetMs);
    EXPECT_EQ(f.ground.colour, e.ground.colour);
}

TEST(SceneFile, ShippedScenesLoad) {
    const SceneConfig formation = loadSceneFile(kConfig / "formation.toml");
    EXPECT_EQ(totalObjects(formation), 7);
    EXPECT_EQ(formation.camera.mode, CameraMode::Orbit);

    const SceneConfig replay = loadSceneFile(kConfig / "replay-acmi.toml");
    ASSERT_EQ(replay.objects.size(), 1u);
    EXPECT_EQ(replay.objects[0].motion.kind, MotionKind::Trajectory);
    EXPECT_EQ(replay.objects[0].motion.objectId, "*");
    EXPECT_TRUE(std::filesystem::exists(replay.objects[0].motion.file)) << replay.objects[0].motion.file;

    const SceneConfig stress = loadSceneFile(kConfig / "stress.toml");
    EXPECT_GE(totalObjects(stress), 1000);
    EXPECT_EQ(stress.camera.mode, CameraMode::Tower);
}

TEST(SceneFile, MinimalSceneTakesDefaultsAndResolvesPaths) {
    const SceneConfig c = parseSceneText(kMinimal, "scene.toml", "/base");
    ASSERT_EQ(c.objects.size(), 1u);
    EXPECT_EQ(c.objects[0].name, "object0");
    EXPECT_EQ(c.objects[0].model, std::filesystem::path("/base/m.obj"));
    EXPECT_DOUBLE_EQ(c.objects[0].motion.position.heightM, 1000.0);
    EXPECT_EQ(c.output.width, 1280);
}

TEST(SceneFile, OverridesApplyAsTomlValuesOrBareWords) {
    const SceneConfig c = parseSceneText(kMinimal, "scene.toml", "/base",
                                         {"output.width=640", "camera.mode=orbit", "objects.0.count=5",
                                          "time.start_utc=2020-01-01T00:00:00Z", "sky.day=[0.1, 0.2, 0.3]",
                                          "objects.0.motion.heading_deg=90"});
    EXPECT_EQ(c.output.width, 640);
    EXPECT_EQ(c.camera.mode, CameraMode::Orbit);
    EXPECT_EQ(c.objects[0].count, 5);
    EXPECT_EQ(c.time.startUtc.toIso8601Utc(0), "2020-01-01T00:00:00Z");
    EXPECT_DOUBLE_EQ(c.sky.day.y, 0.2);
    EXPECT_DOUBLE_EQ(c.objects[0].motion.attitude.headingDeg, 90.0);
}

TEST(SceneFileErrors, BadTomlNamesLineAndColumn) {
    const InputError e = errorOf("[origin]\nlat_deg = 10.0\nlon_deg = = 3\n");
    EXPECT_EQ(e.file(), "scene.toml");
    EXPECT_EQ(e.line(), 3);
    EXPECT_GT(e.column(), 0);
    EXPECT_NE(std::string(e.what()).find("scene.toml:3:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("not valid TOML"), std::string::npos) << e.what();
}

TEST(SceneFileErrors, UnknownKeyGetsSuggestion) {
    std::string text = kMinimal;
    text.replace(text.find("lon_deg = 20.0\n"), 15, "lon_deg = 20.0\nheigth_m = 5.0\n");
    const InputError e = errorOf(text);
    EXPECT_EQ(e.line(), 4);
    EXPECT_EQ(e.column(), 1);
    const std::string msg = e.what();
    EXPECT_NE(msg.find("scene.toml:4:1: unknown key 'origin.heigth_m'; did you mean 'height_m'?"), std::string::npos)
        << msg;
}

TEST(SceneFileErrors, UnknownKeyInInlineMotionTableGetsSuggestion) {
    std::string text = kMinimal;
    text.replace(text.find("lon_deg = 20.0 }"), 16, "lon_deg = 20.0, radius_m = 5.0 }");
    const InputError e = errorOf(text);
    EXPECT_EQ(e.line(), 7);
    const std::string msg = e.what();
    EXPECT_NE(msg.find("unknown key 'objects[0].motion.radius_m'"), std::string::npos) << msg;
}

TEST(SceneFileErrors, UnknownSectionWithoutCloseMatchListsTheKnownKeys) {
    const InputError e = errorOf(kMinimal + "[zzzzzzzz]\nx = 1\n");
    EXPECT_EQ(e.line(), 8);
    const std::string msg = e.what();
    EXPECT_NE(msg.find("unknown key 'zzzzzzzz'; expected one of"), std::string::npos) << msg;
    EXPECT_NE(msg.find("\"camera\""), std::string::npos) << msg;
}

TEST(SceneFileErrors, WrongTypeNamesExpectedForm) {
    std::string text = kMinimal + "[output]\nwidth = \"wide\"\n";
    const InputError e = errorOf(text);
    EXPECT_EQ(e.line(), 9);
    EXPECT_EQ(e.column(), 9);
    const std::string msg = e.what();
    EXPECT_NE(msg.find("output.width: expected an integer in [1, 8192], got a string"), std::string::npos) << msg;
}

TEST(SceneFileErrors, OutOfRangeNamesRange) {
    std::string text = kMinimal;
    text.replace(text.find("lat_deg = 10.0\n"), 15, "lat_deg = 91.5\n");
    const InputError e = errorOf(text);
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.column(), 11);
    const std::string msg = e.what();
    EXPECT_NE(msg.find("scene.toml:2:11: origin.lat_deg: 91.5 is out of range; expected a number in [-90, 90] degrees"),
              std::string::npos)
        << msg;
}

TEST(SceneFileErrors, NonFiniteNumberIsRejected) {
    const InputError e = errorOf(kMinimal + "[budget]\nframe_ms = nan\n");
    EXPECT_EQ(e.line(), 9);
    EXPECT_NE(std::string(e.what()).find("finite"), std::string::npos) << e.what();
}

TEST(SceneFileErrors, MissingRequiredKeyNamesTable) {
    std::string text = kMinimal;
    text.replace(text.find("model = \"m.obj\"\n"), 16, "");
    const InputError e = errorOf(text);
    EXPECT_EQ(e.line(), 5);  // the [[objects]] header
    const std::string msg = e.what();
    EXPECT_NE(msg.find("[objects[0]] has no key 'model'; expected model = \"path/to/mesh.obj\""), std::string::npos)
        << msg;
}

TEST(SceneFileErrors, UnknownEnumValueGetsSuggestion) {
    const InputError e = errorOf(kMinimal + "[camera]\nmode = \"chace\"\n");
    EXPECT_EQ(e.line(), 9);
    const std::string msg = e.what();
    EXPECT_NE(
        msg.find("camera.mode: unknown value \"chace\"; expected one of \"chase\", \"tower\", \"cockpit\" or \"orbit\" "
                 "(did you mean \"chase\"?)"),
        std::string::npos)
        << msg;
}

TEST(SceneFileErrors, BadTimeNamesPositionAndForm) {
    const InputError e = errorOf(kMinimal + "[time]\nstart_utc = \"2024-13-01T00:00:00Z\"\n");
    EXPECT_EQ(e.line(), 9);
    EXPECT_NE(std::string(e.what()).find("expected a UTC date-time"), std::string::npos) << e.what();
}

TEST(SceneFileErrors, CameraTargetMustExist) {
    const InputError e = errorOf(kMinimal + "[camera]\ntarget = \"objekt0\"\n");
    EXPECT_EQ(e.line(), 9);
    EXPECT_NE(std::string(e.what()).find("did you mean \"object0\"?"), std::string::npos) << e.what();
}

TEST(SceneFileErrors, TooManyLights) {
    std::string text = kMinimal;
    for (int i = 0; i < 4; ++i) text += "[[lights]]\ntoward_enu = [0, 0, 1]\n";
    const InputError e = errorOf(text);
    EXPECT_NE(std::string(e.what()).find("expected at most 3"), std::string::npos) << e.what();
}

TEST(SceneFileErrors, OverrideErrorsNameTheOverride) {
    {
        const InputError e = errorOf(kMinimal, {"output.width=0"});
        EXPECT_EQ(e.file(), "--set output.width=0");
        EXPECT_NE(std::string(e.what()).find("--set output.width=0: output.width: 0 is out of range"),
                  std::string::npos)
            << e.what();
    }
    {
        const InputError e = errorOf(kMinimal, {"camera.mdoe=orbit"});
        EXPECT_NE(
            std::string(e.what()).find("--set camera.mdoe=orbit: unknown key 'camera.mdoe'; did you mean 'mode'?"),
            std::string::npos)
            << e.what();
    }
    {
        const InputError e = errorOf(kMinimal, {"objects.3.count=2"});
        EXPECT_NE(std::string(e.what()).find("expected an index in [0, 1)"), std::string::npos) << e.what();
    }
    {
        const InputError e = errorOf(kMinimal, {"no-equals-sign"});
        EXPECT_NE(std::string(e.what()).find("expected section.key=value"), std::string::npos) << e.what();
    }
    {
        const InputError e = errorOf(kMinimal, {"sky.day=[0.1, 0.2"});
        EXPECT_EQ(e.file(), "--set sky.day=[0.1, 0.2");
    }
}

TEST(SceneFileErrors, MissingFileIsAnInputError) {
    EXPECT_THROW(loadSceneFile(kConfig / "no-such-scene.toml"), InputError);
}

TEST(SceneFile, EditDistance) {
    EXPECT_EQ(editDistance("", ""), 0u);
    EXPECT_EQ(editDistance("kitten", "sitting"), 3u);
    EXPECT_EQ(editDistance("heigth_m", "height_m"), 2u);
    EXPECT_EQ(editDistance("abc", ""), 3u);
}

TEST(SceneFile, ScaleCountsScalesEveryGroupRoundingAndAtLeastOne) {
    const std::filesystem::path traffic = std::filesystem::path(SKYLIT_SOURCE_DIR) / "config/traffic-100k.toml";
    const SceneConfig full = loadSceneFile(traffic);
    std::uint64_t total = 0;
    for (const auto& o : full.objects) total += static_cast<std::uint64_t>(o.count);
    EXPECT_EQ(total, 100000u) << "the shipped traffic scene";
    for (double f : {0.001, 0.003, 0.01, 0.03, 0.1, 0.3}) {
        const SceneConfig s = loadSceneFile(traffic, {}, f);
        std::uint64_t n = 0;
        for (std::size_t g = 0; g < s.objects.size(); ++g) {
            n += static_cast<std::uint64_t>(s.objects[g].count);
            const bool closed = s.objects[g].motion.kind != MotionKind::Line;
            if (closed) EXPECT_DOUBLE_EQ(s.objects[g].phaseStepDeg, 360.0 / s.objects[g].count) << "follows the count";
            else EXPECT_EQ(s.objects[g].phaseStepDeg, full.objects[g].phaseStepDeg) << "the file's own";
        }
        EXPECT_EQ(n, static_cast<std::uint64_t>(std::llround(100000 * f))) << f;
    }
    const SceneConfig tiny = loadSceneFile(traffic, {}, 1e-9);
    for (const auto& o : tiny.objects) EXPECT_EQ(o.count, 1) << "at least one per group";
    // Rounding to the nearest: 16000 * 0.0001 = 1.6 -> 2.
    EXPECT_EQ(loadSceneFile(traffic, {}, 0.0001).objects[3].count, 2);
}

TEST(SceneFile, HostileScaleCountsAreRefusedWithAnInputError) {
    const std::filesystem::path traffic = std::filesystem::path(SKYLIT_SOURCE_DIR) / "config/traffic-100k.toml";
    for (double f : {0.0, -1.0, -0.0, std::nan(""), std::numeric_limits<double>::infinity(),
                     -std::numeric_limits<double>::infinity()}) {
        EXPECT_THROW(loadSceneFile(traffic, {}, f), skylit::InputError) << f;
    }
    // A factor that passes but places too many: the group limit (kMaxObjectsPerGroup), not an overflow.
    for (double f : {10.0, 1e300, std::numeric_limits<double>::max()}) {
        try {
            loadSceneFile(traffic, {}, f);
            ADD_FAILURE() << f << " was accepted";
        } catch (const skylit::InputError& e) {
            EXPECT_NE(std::string(e.what()).find("kMaxObjectsPerGroup"), std::string::npos) << e.what();
        }
    }
}

}  // namespace

namespace {

TEST(SceneFile, SkyModelAndAtmosphereTakeDefaultsAndValues) {
    const SceneConfig d = parseSceneText(kMinimal, "scene.toml", "/base");
    EXPECT_EQ(d.sky.model, SkyConfig::Model::Preetham);
    EXPECT_EQ(d.atmosphere.visibilityM, 40000.0);
    EXPECT_EQ(d.atmosphere.turbidity, 3.0);
    const SceneConfig c = parseSceneText(std::string(kMinimal) +
                                             "[sky]\nmodel = \"flat\"\n[atmosphere]\nvisibility_m = 0\nturbidity = 6\n",
                                         "scene.toml", "/base");
    EXPECT_EQ(c.sky.model, SkyConfig::Model::Flat);
    EXPECT_EQ(c.atmosphere.visibilityM, 0.0);
    EXPECT_EQ(c.atmosphere.turbidity, 6.0);
}

TEST(SceneFileErrors, SkyModelAndAtmosphereOutOfRangeNameTheKey) {
    struct Case {
        const char* text;
        const char* expected;
    };
    for (const Case& c : {Case{"[sky]\nmodel = \"hosek\"\n", "sky.model: expected \"preetham\" or \"flat\""},
                          Case{"[atmosphere]\nvisibility_m = 50\n", "expected 0 (no haze) or 100 to 1e6 metres"},
                          Case{"[atmosphere]\nvisibility_m = -1\n", "atmosphere.visibility_m"},
                          Case{"[atmosphere]\nturbidity = 20\n", "atmosphere.turbidity"},
                          Case{"[atmosphere]\nfog = 1\n", "unknown key 'atmosphere.fog'"}}) {
        const std::string text = std::string(kMinimal) + c.text;
        const InputError e = errorOf(text);
        EXPECT_NE(std::string(e.what()).find(c.expected), std::string::npos) << e.what();
        EXPECT_GT(e.line(), 0) << e.what();
    }
}

}  // namespace
