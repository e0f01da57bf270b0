// The frame loop's culling before posing (FrameLoopOptions::cullBeforePosing,
// scene::ViewBound): frames of the traffic scene, which has most of its aircraft out of
// the chase camera's view, are the same byte for byte with it and without it, on 1 and
// 2 threads, and at the edges of the view too (a camera turned so that the aircraft
// cross the frame's sides), and with a channel placed from outside (a CIGI host's view)
// whose eye looks where the scene's camera does not.
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <vector>

#include "embed/frame_loop.h"
#include "scene/scene_file.h"
#include "scene/world.h"

namespace skylit {
namespace {

const std::filesystem::path kConfig = std::filesystem::path(SKYLIT_SOURCE_DIR) / "config";

// Frame `frame` of the traffic scene at `scale` of its counts, 320 x 180, as colour.
// `placed`: channel 0's eye, placed from outside (World::setChannelViews).
std::vector<std::uint32_t> draw(bool cull, int threads, std::int64_t frame, double scale,
                                const std::vector<std::string>& overrides = {},
                                const std::optional<scene::CameraPose>& placed = std::nullopt) {
    scene::SceneConfig cfg = scene::loadSceneFile(kConfig / "traffic-100k.toml", overrides, scale);
    if (placed) cfg.channels.assign(1, scene::ChannelConfig{});
    scene::World world(cfg);
    if (placed) {
        scene::ChannelView v;
        v.id = 0;
        v.camera = *placed;
        world.setChannelViews({v});
    }
    embed::FrameLoopOptions options = embed::frameLoopOptions(threads, false, cfg.frameBudgetMs, 320, 180);
    options.cullBeforePosing = cull;
    embed::FrameLoop loop(options);
    embed::FrameRequest rq;
    rq.frame = frame;
    rq.t = world.instantOfFrame(frame);
    rq.width = 320;
    rq.height = 180;
    rq.channels = &cfg.channels;
    const embed::FrameOutcome& out = loop.frame(world, rq);
    EXPECT_GT(out.render.objectsDrawn, 10u);  // the frame shows aircraft: the check means something
    return loop.target().colour;
}

TEST(FrameLoopCullBeforePosing, FramesAreTheSameByteForByte) {
    for (const std::int64_t frame : {0, 40}) {
        const std::vector<std::uint32_t> reference = draw(false, 1, frame, 0.05);
        EXPECT_EQ(draw(true, 1, frame, 0.05), reference) << frame;
        EXPECT_EQ(draw(true, 2, frame, 0.05), reference) << frame;
    }
}

TEST(FrameLoopCullBeforePosing, FramesAreTheSameWithTheViewTurnedAcrossTheTraffic) {
    // An orbit camera looking sideways across the airways puts many aircraft at the sides
    // of the frame, where a bound too tight would drop those that only partly show.
    const std::vector<std::string> side = {"camera.mode=orbit", "camera.orbit.azimuth_deg=80",
                                           "camera.orbit.elevation_deg=20", "camera.orbit.distance_m=30000"};
    for (const std::int64_t frame : {0, 90}) {
        EXPECT_EQ(draw(true, 2, frame, 0.1, side), draw(false, 1, frame, 0.1, side)) << frame;
    }
}

TEST(FrameLoopCullBeforePosing, AChannelPlacedFromOutsideIsDrawnWhole) {
    // The eye of the orbit camera above, placed as channel 0 of the chase scene: the
    // scene's own camera does not see what it sees, so a bound from that camera would
    // leave its aircraft unposed.
    const std::vector<std::string> side = {"camera.mode=orbit", "camera.orbit.azimuth_deg=80",
                                           "camera.orbit.elevation_deg=20", "camera.orbit.distance_m=30000"};
    scene::World orbit(scene::loadSceneFile(kConfig / "traffic-100k.toml", side, 0.1));
    const std::int64_t frame = 90;
    const scene::CameraPose eye = orbit.snapshot(orbit.instantOfFrame(frame)).camera;
    EXPECT_EQ(draw(true, 2, frame, 0.1, {}, eye), draw(false, 1, frame, 0.1, {}, eye));
}

}  // namespace
}  // namespace skylit
