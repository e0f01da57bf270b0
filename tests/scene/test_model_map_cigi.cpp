// CIGI entity types in the model table (scene/model_map.h): a [[models.map]] rule's
// cigi_type in its three forms (an integer, a string of types and ranges, an array of
// both), first rule wins, no rule for a recorded object; the World loads the rules' models
// when it is built and setModelRule switches an object's mesh and scale, hides it for
// draw = false and puts its own model back; bad cigi_type values are InputErrors naming
// file:line.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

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

// Two parked airliners, and rules for three CIGI types: fighters (1001, and 1100 to 1199),
// ships at scale 2 (2000-2099 and 3000), and markers not drawn (9000).
const std::string kCigiScene = R"([origin]
lat_deg = 47.0
lon_deg = 8.0
[[models.map]]
cigi_type = [1001, "1100-1199"]
model = "models/fighter.obj"
[[models.map]]
cigi_type = "2000 - 2099, 3000"
model = "models/ship.obj"
scale = 2.0
[[models.map]]
cigi_type = 9000
draw = false
[[models.map]]
cigi_type = 1001
model = "models/helicopter.obj"
[[objects]]
name = "a"
model = "models/airliner.obj"
scale = 1.5
count = 2
offset_step_enu_m = [100.0, 0.0, 0.0]
motion = { type = "static", lat_deg = 47.0, lon_deg = 8.0, height_m = 500.0 }
)";

TEST(ModelMapCigi, TheThreeFormsParseToRangesWithTheirLines) {
    const SceneConfig c = parseSceneText(kCigiScene, "cigi.toml", kRoot);
    ASSERT_EQ(c.models.rules.size(), 4u);
    EXPECT_EQ(c.models.rules[0].cigiTypes, (std::vector<CigiTypeRange>{{1001, 1001}, {1100, 1199}}));
    EXPECT_EQ(c.models.rules[1].cigiTypes, (std::vector<CigiTypeRange>{{2000, 2099}, {3000, 3000}}));
    EXPECT_EQ(c.models.rules[2].cigiTypes, (std::vector<CigiTypeRange>{{9000, 9000}}));
    EXPECT_EQ(c.models.rules[0].where, "cigi.toml:4");
    EXPECT_EQ(c.models.rules[1].kind, "ship");
    EXPECT_EQ(c.models.rules[2].kind, "not drawn");
    EXPECT_DOUBLE_EQ(c.models.rules[1].scale, 2.0);
    for (const ModelRule& r : c.models.rules) EXPECT_TRUE(r.forCigi());
}

TEST(ModelMapCigi, TheFirstRuleHoldingATypeWinsAndUnknownTypesHaveNone) {
    const SceneConfig c = parseSceneText(kCigiScene, "cigi.toml", kRoot);
    EXPECT_EQ(chooseCigiModelRule(c.models, 1001), std::optional<std::size_t>(0));  // not the helicopter's
    EXPECT_EQ(chooseCigiModelRule(c.models, 1100), std::optional<std::size_t>(0));
    EXPECT_EQ(chooseCigiModelRule(c.models, 1199), std::optional<std::size_t>(0));
    EXPECT_EQ(chooseCigiModelRule(c.models, 1200), std::nullopt);
    EXPECT_EQ(chooseCigiModelRule(c.models, 2050), std::optional<std::size_t>(1));
    EXPECT_EQ(chooseCigiModelRule(c.models, 3000), std::optional<std::size_t>(1));
    EXPECT_EQ(chooseCigiModelRule(c.models, 9000), std::optional<std::size_t>(2));
    EXPECT_EQ(chooseCigiModelRule(c.models, 0), std::nullopt);
    EXPECT_EQ(chooseCigiModelRule(c.models, 65535), std::nullopt);
}

TEST(ModelMapCigi, ACigiRuleMatchesNoRecordedObject) {
    // A cigi rule has no type or name, which would otherwise match every recorded object.
    const SceneConfig c = parseSceneText(kCigiScene, "cigi.toml", kRoot);
    skylit::sim::TrajectoryObject o;
    o.type = "Air+FixedWing";
    o.name = "F-15C";
    ModelsConfig only = c.models;
    only.builtin = false;
    EXPECT_EQ(chooseModelRule(only, o, skylit::sim::TrajectoryFormat::AcmiText), nullptr);
    ModelsConfig withBuiltin = c.models;
    const ModelRule* r = chooseModelRule(withBuiltin, o, skylit::sim::TrajectoryFormat::AcmiText);
    ASSERT_NE(r, nullptr);
    EXPECT_TRUE(r->builtin);
}

TEST(ModelMapCigi, TheWorldSwitchesAnObjectsMeshAndScaleAndPutsItsOwnBack) {
    World w(parseSceneText(kCigiScene, "cigi.toml", kRoot));
    const Snapshot before = w.snapshot(w.instantOfFrame(0));
    ASSERT_EQ(before.objects.size(), 2u);
    const TriangleMesh* own = before.objects[0].mesh;
    const std::size_t ownTriangles = loadMesh(kRoot / "models/airliner.obj").triangleCount();
    ASSERT_EQ(own->triangleCount(), ownTriangles);

    // The rules' meshes were loaded with the World: the fighter, the ship, the helicopter.
    ASSERT_NE(w.ruleMesh(0), nullptr);
    ASSERT_NE(w.ruleMesh(1), nullptr);
    EXPECT_EQ(w.ruleMesh(2), nullptr);  // draw = false
    EXPECT_EQ(w.ruleMesh(0)->triangleCount(), loadMesh(kRoot / "models/fighter.obj").triangleCount());
    EXPECT_EQ(w.cigiRuleOf(1150), 0u);
    EXPECT_EQ(w.cigiRuleOf(77), World::kOwnModel);

    w.setModelRule(1, w.cigiRuleOf(2001));
    Snapshot s = w.snapshot(w.instantOfFrame(1));
    EXPECT_EQ(s.objects[0].mesh, own);  // the other object is untouched
    EXPECT_DOUBLE_EQ(s.objects[0].scale, 1.5);
    EXPECT_EQ(s.objects[1].mesh, w.ruleMesh(1));
    EXPECT_DOUBLE_EQ(s.objects[1].scale, 2.0);
    EXPECT_TRUE(s.objects[1].visible);

    w.setModelRule(1, w.cigiRuleOf(9000));  // not drawn
    s = w.snapshot(w.instantOfFrame(2));
    EXPECT_FALSE(s.objects[1].visible);
    w.setHidden(1, false);  // showing it does not override the rule
    s = w.snapshot(w.instantOfFrame(2));
    EXPECT_FALSE(s.objects[1].visible);

    w.setModelRule(1, w.cigiRuleOf(1001));
    s = w.snapshot(w.instantOfFrame(3));
    EXPECT_TRUE(s.objects[1].visible);
    EXPECT_EQ(s.objects[1].mesh, w.ruleMesh(0));
    EXPECT_DOUBLE_EQ(s.objects[1].scale, 1.0);

    w.setModelRule(1, World::kOwnModel);
    s = w.snapshot(w.instantOfFrame(4));
    EXPECT_EQ(s.objects[1].mesh, own);
    EXPECT_DOUBLE_EQ(s.objects[1].scale, 1.5);
    EXPECT_TRUE(s.objects[1].visible);
}

TEST(ModelMapCigi, AMissingRuleModelFailsWhenTheWorldIsBuiltNamingTheRule) {
    SceneConfig c = parseSceneText(kCigiScene, "cigi.toml", kRoot);
    c.models.rules[1].model = "/nonexistent/ship.obj";
    const std::string what = worldErrorOf(c).what();
    EXPECT_NE(what.find("models.map rule at cigi.toml:7"), std::string::npos) << what;
    EXPECT_NE(what.find("/nonexistent/ship.obj"), std::string::npos) << what;
}

TEST(ModelMapCigi, TheShippedIgSceneMapsItsHostsTypes) {
    World w(loadSceneFile(kRoot / "config/cigi-ig.toml"));
    EXPECT_EQ(w.names().size(), 16u);
    const auto& rules = w.config().models.rules;
    const auto kindOf = [&](std::uint16_t type) {
        const std::size_t r = w.cigiRuleOf(type);
        return r == World::kOwnModel ? std::string("own") : rules[r].kind;
    };
    EXPECT_EQ(kindOf(1000), "fighter");
    EXPECT_EQ(kindOf(1150), "fighter-delta");
    EXPECT_EQ(kindOf(1301), "helicopter");
    EXPECT_EQ(kindOf(2099), "ship");
    EXPECT_DOUBLE_EQ(rules[w.cigiRuleOf(2099)].scale, 2.5);
    EXPECT_EQ(kindOf(5001), "marker");
    EXPECT_EQ(kindOf(9500), "not drawn");
    EXPECT_EQ(kindOf(7), "own");
    for (std::size_t i = 0; i < rules.size(); ++i)
        EXPECT_EQ(w.ruleMesh(i) != nullptr, rules[i].drawn()) << rules[i].where;
}

TEST(ModelMapCigiErrors, BadCigiTypesNameFileAndLine) {
    auto withMap = [](const std::string& entry) { return kMinimal + "[[models.map]]\n" + entry; };
    skylit::scene::testing::expectErrorsAfterMinimal({
        {withMap("cigi_type = 70000\nmodel = \"x.obj\"\n"),
         "70000 is out of range; expected entity types in [0, 65535]"},
        {withMap("cigi_type = -1\nmodel = \"x.obj\"\n"), "-1 is out of range"},
        {withMap("cigi_type = \"10-70000\"\nmodel = \"x.obj\"\n"), "70000 is out of range"},
        {withMap("cigi_type = \"20-10\"\nmodel = \"x.obj\"\n"), "the range 20-10 runs backwards"},
        {withMap("cigi_type = \"10x\"\nmodel = \"x.obj\"\n"), "\"10x\" is not a type or a range"},
        {withMap("cigi_type = \"1,,2\"\nmodel = \"x.obj\"\n"), "\"\" is not a type or a range"},
        {withMap("cigi_type = \"1-2-3\"\nmodel = \"x.obj\"\n"), "\"1-2-3\" is not a type or a range"},
        {withMap("cigi_type = \"\"\nmodel = \"x.obj\"\n"), "is not a type or a range"},
        {withMap("cigi_type = []\nmodel = \"x.obj\"\n"), "an empty array"},
        {withMap("cigi_type = 1.5\nmodel = \"x.obj\"\n"), "expected a CIGI entity type 0..65535"},
        {withMap("cigi_type = [1, [2]]\nmodel = \"x.obj\"\n"), "expected a CIGI entity type 0..65535"},
        {withMap("cigi_type = 5\ntype = \"Air\"\nmodel = \"x.obj\"\n"), "expected no 'type' or 'name' with it"},
        {withMap("cigi_type = 5\nname = \"F-15*\"\nmodel = \"x.obj\"\n"), "expected no 'type' or 'name' with it"},
        {withMap("cigi_type = 5\n"), "has no key 'model'"},
        {withMap("cigi_type = 5\ndraw = false\nmodel = \"x.obj\"\n"), "expected no model with draw = false"},
        {withMap("cigi_types = 5\nmodel = \"x.obj\"\n"), "did you mean 'cigi_type'"},
        {withMap("model = \"x.obj\"\n"), "nor 'cigi_type'"},
    });
    std::string many = "[";
    for (int i = 0; i < 257; ++i) many += std::to_string(i) + ",";
    many.back() = ']';
    const InputError e = errorOf(withMap("cigi_type = " + many + "\nmodel = \"x.obj\"\n"));
    EXPECT_NE(std::string(e.what()).find("kMaxModelCigiTypeRanges"), std::string::npos) << e.what();
    EXPECT_EQ(e.line(), 9);
}

}  // namespace
