// The one frame loop. `skylit run` and `skylit profile` (app/run.h), `skylit view`
// (app/src/cmd_view.cpp) and the library's Viewer (include/skylit/skylit.h) each hand a
// World and an instant to FrameLoop::frame, which owns the order of a frame:
//
//   1. poses:    the pose source, if any (live streams), sets held poses in the World
//                (scripted, recorded and API-set poses are already World motions);
//   2. sim:      World::runStepsBefore(t), the fixed steps up to t (the chase camera's lag);
//   3. scene:    World::snapshot(t) (every object, the camera, the sun, the lights), then
//                render::frameFromSnapshot, the one double-to-float conversion;
//   4. governor: when on, each object's tier (mode and LOD) from the frame budget;
//   5. render:   the CPU renderer, or the caller's drawer (the GL backend) in its place;
//   6. stats:    the stage times, the tiers and the governor's decisions of this frame.
//
// None of the callers assembles a frame itself, so a scene gives the same frame through
// any of them: under the virtual clock with the governor off, frame f of `skylit run` is
// the library's frame at the same instant, byte for byte
// (EmbedApi.SmoothedChaseFramesEqualThoseOfSkylitRunByteForByte, tests/embed/test_api.cpp),
// and `skylit view --frames N` shows run's frame N-1. The governor decides from measured
// times, so with it on frames depend on the machine's speed.
//
// The stepping state is each World's own; the governor's per-object tiers, the warm-up and
// the light textures are the FrameLoop's, so one FrameLoop per World is the rule (the view
// keeps its FrameLoop when it rebuilds the World, whose object ids stay the same). Not
// thread-safe, as the renderer it owns.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "embed/governor.h"
#include "render/renderer.h"
#include "render/snapshot.h"
#include "render/types.h"
#include "scene/world.h"

namespace skylit::embed {

struct FrameLoopOptions {
    render::RenderOptions render;  // threads, interpolation, texture, depth plane
    bool governor = false;
    GovernorOptions governorOptions;  // with `governor`
    // The first drawn frame is rendered once untimed before it is timed (it builds the
    // light-texture bank, and with the governor the LOD chains): a profile's first frame
    // is then no outlier. The frame drawn is the same either way (the textures are pure
    // functions of their lobe). Off (the library): the first frame pays for them.
    bool warmUp = false;
    // Lend the renderer's workers to the per-object stages: World::snapshot's posing,
    // frameFromSnapshot and the governor's choice (each result is the same bit for bit).
    bool poseInParallel = true;
    // Leave unposed the objects that certainly lie outside the one view drawn
    // (scene::ViewBound): only for one view drawn by the CPU renderer and no snapshot
    // observer (which may read every pose). The frames are the same bit for bit.
    bool cullBeforePosing = true;
    // Called right after the warm-up, before the first frame is timed (run samples its
    // baseline memory and starts --realtime pacing there). May be empty.
    std::function<void()> afterWarmUp;
};

// The options `skylit run`, `skylit view` and the Viewer share: `threads` render workers (0:
// all cores), colour only (no caller reads the depth plane), and the governor on or off,
// holding budgetMs for a width x height output.
FrameLoopOptions frameLoopOptions(int threads, bool governor, double budgetMs, int width, int height);

struct FrameRequest {
    std::int64_t frame = 0;  // the frame's number, for the governor's decisions and log
    sim::Instant t;          // the frame's sim instant
    int width = 0, height = 0;
    render::SnapshotToFrameOptions shading;  // every object's mode (the governor may lower it)
    // Also render the frame before the governor changes it into this target, untimed
    // (run's PSNR of the governor's frames against ungoverned ones; without the governor
    // it is the frame itself).
    render::RenderTarget* reference = nullptr;
    // Draws the frame instead of the CPU renderer (the GL backend); its time is the render
    // stage's total. Empty: the CPU renderer draws into target().
    std::function<void(const render::FrameDesc&, int width, int height)> draw;
    // The display channels to draw from the frame's one snapshot (scene_file.h,
    // ChannelConfig; docs/channels.md), channel k into channelTarget(k) at its own size
    // (a channel's width or height of 0 takes width or height above). What does not
    // depend on the view is done once for all of them: the poses, the steps, the
    // snapshot and its conversion to float, the governor, the light textures; each
    // channel then costs a render (cull, setup, geometry, tiles, background). Null or
    // empty: the one view of the snapshot's camera at width x height, into target(), the
    // same bits as one channel with no offset and no frustum. A channel whose id one of
    // the snapshot's channelViews has (World::setChannelViews) takes that view's frustum
    // and camera in place of its entry's, read from the frame's snapshot; one with an eye
    // other than the snapshot camera's gets its own conversion to float (its items are
    // relative to its eye), so it costs that conversion too. With `draw` (the GL backend)
    // or the governor, at most one channel (InputError otherwise).
    const std::vector<scene::ChannelConfig>* channels = nullptr;
};

// What one frame cost and what the governor did. Milliseconds of the steady clock.
struct FrameOutcome {
    std::int64_t frame = 0;
    double wallStartUs = 0;  // the frame's start, from the FrameLoop's creation
    double poseMs = 0, simMs = 0, sceneMs = 0, governorMs = 0;
    render::FrameStats render;  // the CPU renderer's stages; with `draw`, only totalMs
    // Per channel of the request, in its order (one entry without channels): that
    // channel's render. `render` is their sum (stage times and counters alike).
    std::vector<render::FrameStats> channels;
    double totalMs = 0;                         // pose + sim + scene + governor + render
    double predictedMs = 0;                     // the governor's prediction of totalMs (0 when off)
    std::vector<std::uint32_t> objectsPerTier;  // objects (not the ground) per tier; all at 0 when off
    // Objects the snapshot left unposed, certainly outside the view (cullBeforePosing): in
    // neither the tiers nor the renderer's drawn and culled counts.
    std::uint64_t objectsUnposed = 0;
    std::vector<GovernorEvent> decisions;  // this frame's, empty when off
};

class FrameLoop {
public:
    explicit FrameLoop(const FrameLoopOptions& options);
    ~FrameLoop();
    FrameLoop(const FrameLoop&) = delete;
    FrameLoop& operator=(const FrameLoop&) = delete;

    // Called at the start of each frame, before the steps (live streams set their poses).
    void setPoseSource(std::function<void(scene::World&)> source) { poseSource_ = std::move(source); }
    // Sees each drawn frame's Snapshot before it is converted (tests, the live input's
    // checks); may be empty.
    void setSnapshotObserver(std::function<void(const scene::Snapshot&)> observer) { observer_ = std::move(observer); }

    // Draws `world` at request.t through the steps above. Throws InputError for a bad
    // size or a frame render refuses (render/renderer.h); World's own input was checked
    // when it was built.
    const FrameOutcome& frame(scene::World& world, const FrameRequest& request);
    // A frame nobody draws: the steps and the camera up to t (World::advanceTo), so that
    // the frames drawn after it have the history of a run that drew it. The pose source is
    // not called (a live stream's counters count drawn frames).
    void skip(scene::World& world, sim::Instant t);

    const FrameOutcome& last() const { return outcome_; }
    const render::RenderTarget& target() const { return targets_[0]; }
    // Channel k's image of the last frame (k below the request's channel count).
    const render::RenderTarget& channelTarget(std::size_t k) const { return targets_.at(k); }
    render::Renderer& renderer() { return renderer_; }
    const Governor* governor() const { return governor_.get(); }
    double warmupMs() const { return warmupMs_; }  // the untimed first render (warmUp)
    std::int64_t framesDrawn() const { return framesDrawn_; }

private:
    using Clock = std::chrono::steady_clock;
    FrameLoopOptions options_;
    render::Renderer renderer_;
    std::unique_ptr<Governor> governor_;
    std::vector<render::RenderTarget> targets_ = std::vector<render::RenderTarget>(1);  // per channel
    render::FrameDesc desc_;
    std::vector<render::Camera> cameras_;  // per channel, this frame's
    // Per channel, this frame's: the snapshot's view of a channel with an eye of its own
    // (null: it shares desc_; valid inside frame() only), and that channel's own
    // conversion (channelDescs_[k]).
    std::vector<scene::ChannelView*> eyes_;
    std::vector<render::FrameDesc> channelDescs_;
    render::FrameDesc& descOf(std::size_t k) { return eyes_[k] ? channelDescs_[k] : desc_; }
    std::vector<int> widths_, heights_;  // per channel, this frame's size (capacity kept)
    FrameOutcome outcome_;
    std::function<void(scene::World&)> poseSource_;
    std::function<void(const scene::Snapshot&)> observer_;
    Clock::time_point created_ = Clock::now();
    double warmupMs_ = 0;
    std::int64_t framesDrawn_ = 0;
};

}  // namespace skylit::embed
