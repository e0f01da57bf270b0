// The model table (scene/model_map.h): Type tags and Name globs match as documented, the
// objects of both real ACMI recordings become the model their kind calls for (navaids
// counted and not drawn), IGC recordings are gliders, ACMI Color tints the livery, a
// scene file's [[models.map]] goes before the built-in table, and bad entries are
// InputErrors naming file:line.
#include <gtest/gtest.h>

#include <cctype>
#include <filesystem>
#include <map>
#include <string>

#include "base/error.h"
#include "scene/mesh_io.h"
#include "scene/model_map.h"
#include "scene/scene_file.h"
#include "scene/world.h"
#include "scene_test_util.h"
#include "sim/trajectory.h"

namespace {

using namespace skylit::scene;
using skylit::InputError;
using skylit::scene::testing::errorOf;
using skylit::scene::testing::kMinimal;
using skylit::scene::testing::worldErrorOf;

const std::filesystem::path kRoot(SKYLIT_SOURCE_DIR);
const std::filesystem::path kAcmi = kRoot / "tests/data/trajectories/acmi";

TEST(ModelMap, TypeTagsMatchAsASetWithoutCaseOrOrder) {
    EXPECT_TRUE(typeMatches("Air+FixedWing", "Air+FixedWing"));
    EXPECT_TRUE(typeMatches("Air+FixedWing", "FixedWing+Heavy+Air"));
    EXPECT_TRUE(typeMatches("air+fixedwing", "Air+FixedWing"));
    EXPECT_TRUE(typeMatches("Misc+Decoy", "Misc+Decoy+Flare"));
    EXPECT_TRUE(typeMatches("", "Anything"));
    EXPECT_TRUE(typeMatches("", ""));
    EXPECT_FALSE(typeMatches("Air+Rotorcraft", "Air+FixedWing"));
    EXPECT_FALSE(typeMatches("Air", ""));
    // A tag is a whole tag, not a prefix: "Air" is not in "Aircraft".
    EXPECT_FALSE(typeMatches("Air", "Sea+Watercraft+AircraftCarrier"));
}

TEST(ModelMap, NameGlobsMatchTheWholeNameWithoutCase) {
    EXPECT_TRUE(nameMatches("", "F-15C"));
    EXPECT_TRUE(nameMatches("F-15*", "F-15C"));
    EXPECT_TRUE(nameMatches("f-15*", "F-15C"));
    EXPECT_TRUE(nameMatches("Su-27|F-15*", "Su-27"));
    EXPECT_TRUE(nameMatches("*Cub*", "Piper J-3 Cub"));
    EXPECT_TRUE(nameMatches("a*b*c", "axxbyyc"));
    EXPECT_FALSE(nameMatches("a*b*c", "axxbyy"));
    EXPECT_FALSE(nameMatches("F-15", "F-15C"));  // no '*': the whole name
    EXPECT_FALSE(nameMatches("F-15*", "XF-15"));
    // A hostile name against a backtracking glob ends quickly (the matcher keeps only the
    // last '*'): 100 000 characters against a 4-star glob.
    EXPECT_FALSE(nameMatches("*a*a*a*b", std::string(100000, 'a')));
}

// What the built-in table makes of a recording: count per kind, with "-" before kinds
// that are not drawn.
std::map<std::string, int> kinds(const std::filesystem::path& file) {
    const auto rec = skylit::sim::loadTrajectory(file.string());
    std::map<std::string, int> out;
    const ModelsConfig builtin;
    for (const auto& o : rec.objects) {
        const ModelRule* r = chooseModelRule(builtin, o, rec.format);
        out[!r ? "(own)" : r->drawn() ? r->kind : "-" + r->kind]++;
    }
    return out;
}

TEST(ModelMap, TheSimpleAcmiRecordingsObjectsBecomeTheirKinds) {
    // Ships (ALBATROS, TICONDEROG, PERRY), the carrier Stennis, an Mi-8 helicopter, the
    // F-14B, three transports (Yak-40, Tu-95MS, S-3B Tanker) and three bullseyes.
    const std::map<std::string, int> expected = {{"-navaid", 3}, {"airliner", 3},   {"carrier", 1},
                                                 {"fighter", 1}, {"helicopter", 1}, {"ship", 5}};
    EXPECT_EQ(kinds(kAcmi / "simple-acmi.txt.acmi"), expected);
}

TEST(ModelMap, TheDogfightRecordingsObjectsBecomeTheirKinds) {
    // Four Su-27 and four FA-18C, their missiles, the guns' shells, flares and chaff, the
    // ejected pilots and their seats, drop tanks and three bullseyes.
    const std::map<std::string, int> expected = {
        {"-navaid", 3}, {"container", 3}, {"debris", 8},  {"decoy", 401},
        {"fighter", 8}, {"human", 4},     {"missile", 6}, {"projectile", 327},
    };
    EXPECT_EQ(kinds(kAcmi / "sample.zip.acmi"), expected);
}

TEST(ModelMap, IgcRecordingsAreGliders) {
    const auto igc = kRoot / "tests/data/trajectories/igc";
    bool any = false;
    for (const auto& f : std::filesystem::directory_iterator(igc)) {
        std::string ext = f.path().extension().string();
        for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        if (ext != ".igc") continue;
        const auto rec = skylit::sim::loadTrajectory(f.path().string());
        any = true;
        for (const auto& o : rec.objects) {
            const ModelRule* r = chooseModelRule(ModelsConfig{}, o, rec.format);
            ASSERT_NE(r, nullptr) << f.path();
            EXPECT_EQ(r->kind, "glider") << f.path();
            EXPECT_EQ(r->model, "glider.obj");
        }
        break;  // one is enough: every IGC file takes the same path
    }
    EXPECT_TRUE(any);
}

TEST(ModelMap, AnUnknownTypeKeepsTheEntrysOwnModel) {
    skylit::sim::TrajectoryObject o;
    o.type = "Air+Balloon";
    EXPECT_EQ(chooseModelRule(ModelsConfig{}, o, skylit::sim::TrajectoryFormat::AcmiText), nullptr);
    o.type = "";  // CSV, GPX: no type
    EXPECT_EQ(chooseModelRule(ModelsConfig{}, o, skylit::sim::TrajectoryFormat::Gpx), nullptr);
    o.type = "Air+FixedWing";
    ModelsConfig off;
    off.builtin = false;
    EXPECT_EQ(chooseModelRule(off, o, skylit::sim::TrajectoryFormat::AcmiText), nullptr);
}

TEST(ModelMap, AcmiColoursTintAndOthersLeaveTheMaterial) {
    ASSERT_TRUE(acmiTint("Red"));
    ASSERT_TRUE(acmiTint("blue"));
    EXPECT_GT(acmiTint("Red")->r, acmiTint("Red")->b);
    EXPECT_GT(acmiTint("Blue")->b, acmiTint("Blue")->r);
    EXPECT_FALSE(acmiTint(""));
    EXPECT_FALSE(acmiTint("Chartreuse"));
}

TEST(ModelMap, TheReplaySceneDrawsEachKindTintedAndCountsTheNavaids) {
    World w(loadSceneFile(kRoot / "config/replay-acmi.toml"));
    const std::map<std::string, std::size_t> drawn = {
        {"airliner", 3}, {"carrier", 1}, {"fighter", 1}, {"helicopter", 1}, {"ship", 5}};
    EXPECT_EQ(w.drawnAsKind(), drawn);
    EXPECT_EQ(w.notDrawnKind(), (std::map<std::string, std::size_t>{{"navaid", 3}}));
    EXPECT_NE(w.modelSummary().find("3 objects not drawn: 3 navaid"), std::string::npos) << w.modelSummary();
    const Snapshot s = w.snapshot(w.instantOfFrame(60));
    // d01 (the F-14B, Color=Blue) has the fighter model, tinted blue; 101 (a Red ship) red.
    const ObjectState& d01 = s.objects[w.cameraTarget()];
    EXPECT_GT(d01.material.colour.b, d01.material.colour.r);
    EXPECT_EQ(d01.mesh->triangleCount(), loadMesh(kRoot / "models/fighter.obj").triangleCount());
    ASSERT_EQ(w.names()[0], "acmi#101");
    EXPECT_GT(s.objects[0].material.colour.r, s.objects[0].material.colour.b);
}

TEST(ModelMap, SceneFileRulesGoFirstAndCanHide) {
    const std::string text = R"([origin]
lat_deg = 44.6
lon_deg = 37.5
[time]
start_utc = 1990-05-01T06:00:01Z
[models]
tint = false
[[models.map]]
type = "Air+FixedWing"
name = "Yak-40|Tu-95*"
model = "models/light-aircraft.obj"
scale = 2.0
[[models.map]]
type = "Sea"
draw = false
[[objects]]
name = "acmi"
model = "models/airliner.obj"
material = { colour = [0.1, 0.2, 0.3] }
motion = { type = "trajectory", file = "tests/data/trajectories/acmi/simple-acmi.txt.acmi", object = "*", align_to_scene_start = false }
)";
    const SceneConfig c = parseSceneText(text, "test.toml", kRoot);
    ASSERT_EQ(c.models.rules.size(), 2u);
    EXPECT_EQ(c.models.rules[0].where, "test.toml:8");
    EXPECT_EQ(c.models.rules[0].kind, "light-aircraft");
    World w(c);
    const std::map<std::string, std::size_t> drawn = {
        {"airliner", 1}, {"fighter", 1}, {"helicopter", 1}, {"light-aircraft", 2}};
    EXPECT_EQ(w.drawnAsKind(), drawn);
    EXPECT_EQ(w.notDrawnKind(), (std::map<std::string, std::size_t>{{"navaid", 3}, {"not drawn", 6}}));
    const Snapshot s = w.snapshot(c.time.startUtc.plusSeconds(10.0));
    const std::size_t lightTriangles = loadMesh(kRoot / "models/light-aircraft.obj").triangleCount();
    for (const auto& o : s.objects) {
        EXPECT_FLOAT_EQ(o.material.colour.g, 0.2f);  // tint = false keeps the entry's colour
        if (o.mesh->triangleCount() == lightTriangles) {
            EXPECT_DOUBLE_EQ(o.scale, 2.0);
        }
    }
}

TEST(ModelMapErrors, BadEntriesNameFileAndLine) {
    auto withMap = [](const std::string& entry) { return kMinimal + "[[models.map]]\n" + entry; };
    skylit::scene::testing::expectErrorsAfterMinimal({
        {withMap("model = \"x.obj\"\n"), "neither 'type' nor 'name'"},
        {withMap("type = \"Air\"\n"), "has no key 'model'"},
        {withMap("type = \"Air\"\ndraw = false\nmodel = \"x.obj\"\n"), "expected no model with draw = false"},
        {withMap("type = \"Air FixedWing\"\nmodel = \"x.obj\"\n"), "character 0x20 is not allowed"},
        {withMap("name = \"F-15\\u0007\"\nmodel = \"x.obj\"\n"), "character 0x07 is not allowed"},
        {withMap("name = \"" + std::string(2000, 'F') + "\"\nmodel = \"x.obj\"\n"), "kMaxModelPatternChars"},
        {withMap("type = \"Air\"\nmodel = \"x.obj\"\nscale = 0\n"), "out of range"},
        {withMap("type = \"Air\"\nmodle = \"x.obj\"\n"), "did you mean 'model'"},
        {withMap("type = 3\nmodel = \"x.obj\"\n"), "expected Tacview type tags"},
        {kMinimal + "[models]\nmap = 3\n", "expected an array of tables"},
        {kMinimal + "[models]\nbuiltin = \"yes\"\n", "expected true or false"},
    });
    std::string many = kMinimal;
    for (int i = 0; i < 1001; ++i) many += "[[models.map]]\ntype = \"Air\"\nmodel = \"x.obj\"\n";
    EXPECT_NE(std::string(errorOf(many).what()).find("kMaxModelRules"), std::string::npos);
}

TEST(ModelMapErrors, AMissingMappedModelNamesTheObject) {
    SceneConfig c = loadSceneFile(kRoot / "config/replay-acmi.toml");
    c.models.dir = "/nonexistent";
    const std::string what = worldErrorOf(c).what();
    EXPECT_NE(what.find("object \"acmi\""), std::string::npos) << what;
    EXPECT_NE(what.find("/nonexistent/"), std::string::npos) << what;
}

TEST(ModelMapErrors, ACameraOnANavaidSaysItIsNotDrawn) {
    SceneConfig c = loadSceneFile(kRoot / "config/replay-acmi.toml");
    c.camera.target = "acmi#40000001";
    try {
        World w(c);
        ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("does not draw it"), std::string::npos) << e.what();
    }
}

}  // namespace
