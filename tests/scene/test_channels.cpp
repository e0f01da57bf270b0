// Display channels in scene files ([[channels]], docs/channels.md): the default is the one
// channel of today's camera, config/three-channel.toml says what its comments claim, each
// kind of bad channel is an InputError at the file line of the offending key, and the
// channel offsets turn the camera as documented (against rotations written out by hand).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "base/error.h"
#include "scene/camera.h"
#include "scene/scene_file.h"
#include "scene_test_util.h"

namespace {

using skylit::InputError;
using namespace skylit::scene;
using skylit::scene::testing::errorOf;
using skylit::scene::testing::kMinimal;

const std::filesystem::path kConfig = std::filesystem::path(SKYLIT_SOURCE_DIR) / "config";

SceneConfig parse(const std::string& text) {
    return parseSceneText(text, "scene.toml", "/base");
}

// Expects `text` to fail at `line` with `needle` in the message.
void expectErrorAt(const std::string& text, long line, const std::string& needle) {
    const InputError e = errorOf(text);
    EXPECT_EQ(e.line(), line) << e.what();
    const std::string msg = e.what();
    EXPECT_NE(msg.find("scene.toml:" + std::to_string(line) + ":"), std::string::npos) << msg;
    EXPECT_NE(msg.find(needle), std::string::npos) << msg;
}

TEST(SceneChannels, WithoutChannelsOneChannelIsTheCamera) {
    const SceneConfig c = parse(kMinimal);
    ASSERT_EQ(c.channels.size(), 1u);
    const ChannelConfig& ch = c.channels[0];
    EXPECT_EQ(ch.id, 0);
    EXPECT_EQ(ch.headingDeg, 0.0);
    EXPECT_EQ(ch.pitchDeg, 0.0);
    EXPECT_EQ(ch.rollDeg, 0.0);
    EXPECT_FALSE(ch.frustumGiven);
    EXPECT_EQ(ch.width, 0);  // the output's
    EXPECT_EQ(ch.height, 0);
    for (const char* f : {"default.toml", "formation.toml", "replay-acmi.toml", "stress.toml"})
        EXPECT_EQ(loadSceneFile(kConfig / f).channels.size(), 1u) << f;
}

TEST(SceneChannels, ThreeChannelSceneWrapsAround) {
    const SceneConfig c = loadSceneFile(kConfig / "three-channel.toml");
    ASSERT_EQ(c.channels.size(), 3u);
    const int ids[3] = {1, 0, 2};
    const double headings[3] = {-50.0, 0.0, 50.0};
    for (std::size_t k = 0; k < 3; ++k) {
        const ChannelConfig& ch = c.channels[k];
        EXPECT_EQ(ch.id, ids[k]);
        EXPECT_EQ(ch.headingDeg, headings[k]);
        EXPECT_TRUE(ch.frustumGiven);
        EXPECT_EQ(ch.width, 1280);
        EXPECT_EQ(ch.height, 720);
        // Edge to edge: each is as wide as the step between neighbours.
        EXPECT_DOUBLE_EQ(ch.leftDeg + ch.rightDeg, 50.0);
        // Square pixels, as its comment says: within 0.01 % of the horizontal pixel pitch.
        const double rad = 3.14159265358979323846 / 180.0;
        const double pitchX = (std::tan(ch.leftDeg * rad) + std::tan(ch.rightDeg * rad)) / ch.width;
        const double pitchY = (std::tan(ch.bottomDeg * rad) + std::tan(ch.topDeg * rad)) / ch.height;
        EXPECT_NEAR(pitchY / pitchX, 1.0, 1e-4);
    }
    // The rest is the default scene.
    const SceneConfig d = loadSceneFile(kConfig / "default.toml");
    EXPECT_EQ(c.objects.size(), d.objects.size());
    EXPECT_EQ(c.camera.mode, d.camera.mode);
    EXPECT_EQ(c.output.width, d.output.width);
}

TEST(SceneChannels, ReadsEveryKey) {
    const SceneConfig c = parse(kMinimal + R"(
[[channels]]
id = 7
heading_deg = -30.5
pitch_deg = 4.0
roll_deg = 1.5
left_deg = 20.0
right_deg = -5.0
bottom_deg = 10.0
top_deg = 12.0
width = 640
height = 400

[[channels]]
id = 3
)");
    ASSERT_EQ(c.channels.size(), 2u);
    const ChannelConfig& a = c.channels[0];
    EXPECT_EQ(a.id, 7);
    EXPECT_EQ(a.headingDeg, -30.5);
    EXPECT_EQ(a.pitchDeg, 4.0);
    EXPECT_EQ(a.rollDeg, 1.5);
    EXPECT_TRUE(a.frustumGiven);
    EXPECT_EQ(a.leftDeg, 20.0);
    EXPECT_EQ(a.rightDeg, -5.0);
    EXPECT_EQ(a.bottomDeg, 10.0);
    EXPECT_EQ(a.topDeg, 12.0);
    EXPECT_EQ(a.width, 640);
    EXPECT_EQ(a.height, 400);
    EXPECT_EQ(c.channels[1].id, 3);
    EXPECT_FALSE(c.channels[1].frustumGiven);
}

TEST(SceneChannels, OverrideSetsAChannelKey) {
    const SceneConfig c = parseSceneText(kMinimal + "\n[[channels]]\nid = 1\n", "scene.toml", "/base",
                                         {"channels.0.heading_deg=20"});
    EXPECT_EQ(c.channels[0].headingDeg, 20.0);
}

// The line numbers count from the start of kMinimal (7 lines, then a blank line).
TEST(SceneChannels, BadChannelsNameTheirLine) {
    const std::string head = kMinimal + "\n[[channels]]\n";  // [[channels]] on line 9
    expectErrorAt(head + "id = 1\nheading_deg = 181.0\n", 11, "channels[0].heading_deg");
    expectErrorAt(head + "pitch_deg = -95\n", 10, "[-90, 90]");
    expectErrorAt(head + "id = 70000\n", 10, "[0, 65535]");
    expectErrorAt(head + "width = 0\n", 10, "channels[0].width");
    expectErrorAt(head + "heading = 3.0\n", 10, "heading_deg");  // unknown key, with a suggestion
    expectErrorAt(head + "left_deg = 89.0\nright_deg = 1\nbottom_deg = 1\ntop_deg = 1\n", 10, "(-89, 89)");
    expectErrorAt(head + "left_deg = -10.0\nright_deg = 5.0\nbottom_deg = 10\ntop_deg = 10\n", 11,
                  "left_deg + right_deg");
    expectErrorAt(head + "left_deg = 10.0\nright_deg = 5.0\nbottom_deg = -10\ntop_deg = 10\n", 13,
                  "bottom_deg + top_deg");
    expectErrorAt(head + "id = 1\n\n[[channels]]\nid = 1\n", 13, "already used");
    expectErrorAt(head + "heading_deg = \"left\"\n", 10, "a number");
}

TEST(SceneChannels, SomeHalfAnglesButNotAllIsAnError) {
    const InputError e = errorOf(kMinimal + "\n[[channels]]\nleft_deg = 25.0\nright_deg = 25.0\n");
    const std::string msg = e.what();
    EXPECT_EQ(e.line(), 9) << msg;  // the table's header
    EXPECT_NE(msg.find("2 of the frustum's four half-angles"), std::string::npos) << msg;
    EXPECT_NE(msg.find("bottom_deg, top_deg"), std::string::npos) << msg;
}

TEST(SceneChannels, ChannelsMustBeTablesAndFew) {
    const InputError notTables = errorOf(kMinimal + "channels = 3\n");
    EXPECT_EQ(notTables.line(), 8) << notTables.what();
    std::string many = kMinimal;
    for (int i = 0; i <= kMaxChannels; ++i) many += "\n[[channels]]\nid = " + std::to_string(i) + "\n";
    const InputError tooMany = errorOf(many);
    EXPECT_NE(std::string(tooMany.what()).find("at most 16"), std::string::npos) << tooMany.what();
}

// viewFromChannel against the rotations written out by hand: the channel's line of sight
// (-Z) and up (+Y) in the camera's view frame, to 1e-15 per component.
TEST(SceneChannels, OffsetsTurnTheViewAsDocumented) {
    const double rad = 3.14159265358979323846 / 180.0;
    EXPECT_EQ(viewFromChannel(0, 0, 0), glm::dmat3(1.0));
    struct Case {
        double h, p, r;
    };
    for (const Case c : {Case{50, 0, 0}, Case{-50, 0, 0}, Case{0, 20, 0}, Case{0, 0, 30}, Case{35, -15, 10}}) {
        const glm::dmat3 m = viewFromChannel(c.h, c.p, c.r);
        const double h = c.h * rad, p = c.p * rad, r = c.r * rad;
        // Heading right, then pitch up: the line of sight.
        const glm::dvec3 fwd(std::sin(h) * std::cos(p), std::sin(p), -std::cos(h) * std::cos(p));
        const glm::dvec3 gotFwd = m * glm::dvec3(0, 0, -1);
        // Up before the roll: pitched back from +Y; right: the heading's right, level.
        const glm::dvec3 up0(-std::sin(h) * std::sin(p), std::cos(p), std::cos(h) * std::sin(p));
        const glm::dvec3 right0(std::cos(h), 0.0, std::sin(h));
        // Roll right side down: up tips toward right.
        const glm::dvec3 up = std::cos(r) * up0 + std::sin(r) * right0;
        const glm::dvec3 gotUp = m * glm::dvec3(0, 1, 0);
        const glm::dvec3 right = std::cos(r) * right0 - std::sin(r) * up0;
        const glm::dvec3 gotRight = m * glm::dvec3(1, 0, 0);
        for (int i = 0; i < 3; ++i) {
            EXPECT_NEAR(gotFwd[i], fwd[i], 1e-15) << c.h << " " << c.p << " " << c.r;
            EXPECT_NEAR(gotUp[i], up[i], 1e-15) << c.h << " " << c.p << " " << c.r;
            EXPECT_NEAR(gotRight[i], right[i], 1e-15) << c.h << " " << c.p << " " << c.r;
        }
    }
    CameraPose cam;
    cam.enuFromView = glm::dmat3(0.0, 1.0, 0.0, -1.0, 0.0, 0.0, 0.0, 0.0, 1.0);
    ChannelConfig none;
    EXPECT_EQ(channelPose(cam, none).enuFromView, cam.enuFromView);
}

}  // namespace
