// Display channels through the one frame loop (embed/frame_loop.h, docs/channels.md): a
// frame of config/three-channel.toml's three channels drawn from one snapshot gives, in
// channel k, the image of a frame drawn with channel k alone (a fresh World and FrameLoop,
// so nothing is carried over from the other channels), byte for byte and whatever the
// thread count; a scene's default channel draws what a request without channels draws;
// a channel placed from outside (World::setChannelViews: its own eye, axes and frustum, as
// a CIGI host's view) draws what a camera there with that frustum draws, beside channels
// that are not placed; and several channels are refused with the governor.
#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <vector>

#include "base/error.h"
#include "embed/frame_loop.h"
#include "scene/scene_file.h"
#include "scene/world.h"

namespace skylit {
namespace {

const std::filesystem::path kConfig = std::filesystem::path(SKYLIT_SOURCE_DIR) / "config";

// The three-channel scene at a tenth of the pixels: the channels keep their frusta (the
// pixels stop being square, which changes nothing here).
scene::SceneConfig smallThreeChannels() {
    scene::SceneConfig cfg = scene::loadSceneFile(kConfig / "three-channel.toml");
    for (scene::ChannelConfig& c : cfg.channels) {
        c.width = 400;
        c.height = 224;
    }
    return cfg;
}

// The frame `frame` of `cfg` drawn with `channels` on `threads` threads; every channel's colour.
// `before` (may be empty) is given the World before the frame.
std::vector<std::vector<std::uint32_t>> draw(const scene::SceneConfig& cfg,
                                             const std::vector<scene::ChannelConfig>* channels, int threads,
                                             std::int64_t frame,
                                             const std::function<void(scene::World&)>& before = {}) {
    scene::World world(cfg);
    if (before) before(world);
    embed::FrameLoop loop(embed::frameLoopOptions(threads, false, cfg.frameBudgetMs, 320, 180));
    embed::FrameRequest rq;
    rq.frame = frame;
    rq.t = world.instantOfFrame(frame);
    rq.width = 320;
    rq.height = 180;
    rq.channels = channels;
    const embed::FrameOutcome& out = loop.frame(world, rq);
    const std::size_t n = channels ? channels->size() : 1;
    EXPECT_EQ(out.channels.size(), n);
    std::vector<std::vector<std::uint32_t>> images;
    for (std::size_t k = 0; k < n; ++k) images.push_back(loop.channelTarget(k).colour);
    return images;
}

TEST(Channels, EachOfThreeChannelsIsThatChannelDrawnAlone) {
    const scene::SceneConfig cfg = smallThreeChannels();
    ASSERT_EQ(cfg.channels.size(), 3u);
    for (const std::int64_t frame : {0, 45}) {
        const auto all = draw(cfg, &cfg.channels, 2, frame);
        ASSERT_EQ(all.size(), 3u);
        for (std::size_t k = 0; k < 3; ++k) {
            const std::vector<scene::ChannelConfig> one = {cfg.channels[k]};
            const auto alone = draw(cfg, &one, 1, frame);
            ASSERT_EQ(all[k].size(), std::size_t(400) * 224);
            EXPECT_TRUE(all[k] == alone[0]) << "frame " << frame << ", channel " << k;
        }
        // The channels look different ways, so they are different images.
        EXPECT_FALSE(all[0] == all[1]);
        EXPECT_FALSE(all[1] == all[2]);
    }
}

TEST(Channels, DefaultChannelDrawsTheCamerasFrame) {
    const scene::SceneConfig cfg = scene::loadSceneFile(kConfig / "default.toml");
    ASSERT_EQ(cfg.channels.size(), 1u);
    const auto without = draw(cfg, nullptr, 2, 30);
    const auto with = draw(cfg, &cfg.channels, 2, 30);
    EXPECT_TRUE(without[0] == with[0]);
}

TEST(Channels, AChannelPlacedFromOutsideDrawsWhatACameraThereDraws) {
    const scene::SceneConfig cfg = smallThreeChannels();
    constexpr std::int64_t kFrame = 45;
    // The eye of channel 1 (the left one): 40 m to the right of the scene's camera and 6 m
    // up, turned 30 degrees right and 5 up, through an off-axis frustum of its own.
    scene::CameraPose eye;
    {
        scene::World w(cfg);
        eye = w.snapshot(w.instantOfFrame(kFrame)).camera;
        eye.ecefM += w.frame().ecefFromEnu * (40.0 * eye.enuFromView[0] + 6.0 * eye.enuFromView[1]);
        eye.enuFromView = eye.enuFromView * scene::viewFromChannel(30.0, 5.0, 0.0);
        eye.nearM = 0.8;
    }
    scene::ChannelView view;
    view.id = 1;
    view.camera = eye;
    view.frustumGiven = true;
    view.leftDeg = 20.0;
    view.rightDeg = 30.0;
    view.bottomDeg = 10.0;
    view.topDeg = 15.0;
    scene::ChannelView elsewhere = view;  // a view no channel of the request has
    elsewhere.id = 7;
    const auto place = [&](scene::World& w) { w.setChannelViews({elsewhere, view}); };
    const auto all = draw(cfg, &cfg.channels, 2, kFrame, place);
    ASSERT_EQ(cfg.channels[0].id, 1);

    // Channel 1 is the frame of a camera at the eye with the view's frustum: the entry's
    // heading offset of -50 degrees is not added to the view's axes.
    scene::ChannelConfig at = cfg.channels[0];
    at.headingDeg = 0.0;
    at.frustumGiven = true;
    at.leftDeg = 20.0;
    at.rightDeg = 30.0;
    at.bottomDeg = 10.0;
    at.topDeg = 15.0;
    const std::vector<scene::ChannelConfig> one = {at};
    const auto there = draw(cfg, &one, 1, kFrame, [&](scene::World& w) { w.setFixedCamera(eye); });
    EXPECT_TRUE(all[0] == there[0]) << "the placed channel";
    // The channels no view places are those of the scene's camera, as without views.
    for (std::size_t k = 1; k < 3; ++k) {
        const std::vector<scene::ChannelConfig> alone = {cfg.channels[k]};
        EXPECT_TRUE(all[k] == draw(cfg, &alone, 1, kFrame)[0]) << "channel " << k;
    }
    // And the placed channel is not what the entry alone draws.
    const std::vector<scene::ChannelConfig> entry = {cfg.channels[0]};
    EXPECT_FALSE(all[0] == draw(cfg, &entry, 1, kFrame)[0]);
    // One channel placed alone takes the same path as the frame's own conversion.
    const std::vector<scene::ChannelConfig> first = {cfg.channels[0]};
    EXPECT_TRUE(draw(cfg, &first, 2, kFrame, place)[0] == there[0]) << "one placed channel";
}

TEST(Channels, SeveralChannelsAreRefusedWithTheGovernor) {
    const scene::SceneConfig cfg = smallThreeChannels();
    scene::World world(cfg);
    embed::FrameLoop loop(embed::frameLoopOptions(1, true, cfg.frameBudgetMs, 320, 180));
    embed::FrameRequest rq;
    rq.t = world.instantOfFrame(0);
    rq.width = 320;
    rq.height = 180;
    rq.channels = &cfg.channels;
    EXPECT_THROW(loop.frame(world, rq), InputError);
}

}  // namespace
}  // namespace skylit
