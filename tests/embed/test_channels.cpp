// Display channels through the one frame loop (embed/frame_loop.h, docs/channels.md): a
// frame of config/three-channel.toml's three channels drawn from one snapshot gives, in
// channel k, the image of a frame drawn with channel k alone (a fresh World and FrameLoop,
// so nothing is carried over from the other channels), byte for byte and whatever the
// thread count; a scene's default channel draws what a request without channels draws;
// and several channels are refused with the governor.
#include <gtest/gtest.h>

#include <filesystem>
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
std::vector<std::vector<std::uint32_t>> draw(const scene::SceneConfig& cfg,
                                             const std::vector<scene::ChannelConfig>* channels, int threads,
                                             std::int64_t frame) {
    scene::World world(cfg);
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
