// The per-frame order of embed/frame_loop.h: poses, steps, snapshot, governor, render,
// stats. Each stage is timed on the steady clock around its own call.
#include "embed/frame_loop.h"

#include <algorithm>
#include <string>
#include <utility>

#include "base/error.h"

namespace skylit::embed {

namespace {
double msSince(std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
}

// a += b, stage times and counters.
void addStats(render::FrameStats& a, const render::FrameStats& b) {
    a.objectsMs += b.objectsMs;
    a.geometryMs += b.geometryMs;
    a.tilesMs += b.tilesMs;
    a.totalMs += b.totalMs;
    a.objectsDrawn += b.objectsDrawn;
    a.objectsCulled += b.objectsCulled;
    a.objectsBetweenSamples += b.objectsBetweenSamples;
    a.trianglesIn += b.trianglesIn;
    a.trianglesBinned += b.trianglesBinned;
    a.trianglesClipped += b.trianglesClipped;
    a.trianglesBackfacing += b.trianglesBackfacing;
    a.pixelsShaded += b.pixelsShaded;
    a.verticesShaded += b.verticesShaded;
}
}  // namespace

FrameLoopOptions frameLoopOptions(int threads, bool governor, double budgetMs, int width, int height) {
    FrameLoopOptions lo;
    lo.render.threads = threads;
    lo.render.keepDepth = false;
    lo.governor = governor;
    lo.governorOptions.budgetMs = budgetMs;
    lo.governorOptions.viewportWidth = width;
    lo.governorOptions.viewportHeight = height;
    return lo;
}

FrameLoop::FrameLoop(const FrameLoopOptions& options) : options_(options), renderer_(options.render) {
    if (options_.governor) governor_ = std::make_unique<Governor>(options_.governorOptions);
}

FrameLoop::~FrameLoop() = default;

void FrameLoop::skip(scene::World& world, sim::Instant t) {
    world.advanceTo(t);
}

const FrameOutcome& FrameLoop::frame(scene::World& world, const FrameRequest& rq) {
    FrameOutcome& out = outcome_;
    out = FrameOutcome{};
    out.frame = rq.frame;
    const auto t0 = Clock::now();
    out.wallStartUs = std::chrono::duration<double, std::micro>(t0 - created_).count();

    // 1. poses set from outside, before the steps so that the camera's steps follow them.
    if (poseSource_) poseSource_(world);
    out.poseMs = msSince(t0);

    // 2. sim: the fixed steps up to the frame's instant.
    const auto t1 = Clock::now();
    world.runStepsBefore(rq.t);
    out.simMs = msSince(t1);

    // 3. scene: the snapshot (the camera's update on t itself included) and its conversion.
    const auto t2 = Clock::now();
    // The renderer's workers, lent to the per-object stages before render() runs (posing,
    // the conversion to float, the governor); each gives the same result bit for bit
    // without them.
    const scene::World::ParallelFor workers = [this](int n, const std::function<void(int)>& fn) {
        renderer_.parallelFor(n, fn);
    };
    const scene::World::ParallelFor none;
    const scene::World::ParallelFor& perObject = options_.poseInParallel ? workers : none;
    const bool channelled = rq.channels && !rq.channels->empty();
    // The view bound holds where every view drawn looks along the camera's axis through a
    // symmetric frustum (the scene's default channel is one such): the widest of them.
    scene::ViewBound view;
    bool bounded = options_.cullBeforePosing && !rq.draw && !observer_ && rq.width > 0 && rq.height > 0;
    view.aspect = bounded ? double(rq.width) / double(rq.height) : 1.0;
    if (channelled && bounded) {
        view.aspect = 0.0;
        for (const scene::ChannelConfig& ch : *rq.channels) {
            const int w = ch.width > 0 ? ch.width : rq.width, h = ch.height > 0 ? ch.height : rq.height;
            bounded = bounded && scene::onCameraAxis(ch);
            view.aspect = std::max(view.aspect, double(w) / double(h));
        }
    }
    // A channel placed from outside (a CIGI host's view) may have an eye and a frustum of
    // its own, which the bound does not hold.
    bounded = bounded && !world.hasChannelViews();
    scene::Snapshot snap = world.snapshot(rq.t, perObject, bounded ? &view : nullptr);
    if (observer_) observer_(snap);
    // Each channel's camera. A channel the snapshot places (scene::ChannelView, a CIGI
    // host's view) takes its frustum and its own camera from there; the others turn from
    // the snapshot's camera by their offsets.
    const std::size_t nch = channelled ? rq.channels->size() : 1;
    if (nch > 1 && (rq.draw || governor_)) {
        throw InputError(std::to_string(nch) + " channels with " + (rq.draw ? "the GL backend" : "the governor") +
                         ": expected one channel (pick one with --channel)");
    }
    cameras_.resize(nch);
    eyes_.assign(nch, nullptr);
    widths_.assign(nch, rq.width);
    heights_.assign(nch, rq.height);
    std::vector<int>& widths = widths_;
    std::vector<int>& heights = heights_;
    for (std::size_t k = 0; channelled && k < nch; ++k) {
        scene::ChannelConfig ch = (*rq.channels)[k];
        if (ch.width > 0) widths[k] = ch.width;
        if (ch.height > 0) heights[k] = ch.height;
        const auto placed = std::find_if(snap.channelViews.begin(), snap.channelViews.end(),
                                         [&](const scene::ChannelView& v) { return v.id == ch.id; });
        if (placed == snap.channelViews.end()) {
            cameras_[k] = render::channelCamera(snap.camera, ch);
            continue;
        }
        if (placed->frustumGiven) {
            ch.frustumGiven = true;
            ch.leftDeg = placed->leftDeg;
            ch.rightDeg = placed->rightDeg;
            ch.bottomDeg = placed->bottomDeg;
            ch.topDeg = placed->topDeg;
        }
        if (!placed->camera) {
            cameras_[k] = render::channelCamera(snap.camera, ch);
            continue;
        }
        // The view's camera is the channel's whole orientation: the entry's offsets are not
        // added to it.
        ch.headingDeg = ch.pitchDeg = ch.rollDeg = 0.0;
        cameras_[k] = render::channelCamera(*placed->camera, ch);
        if (placed->camera->ecefM != snap.camera.ecefM) eyes_[k] = &*placed;
    }
    // The render frame has its origin at the eye: a channel with an eye of its own needs a
    // conversion of its own (the FrameDesc's items are camera-relative). With one channel
    // that is the frame's conversion; with several, each such channel gets one besides it.
    const auto convertAt = [&](scene::ChannelView& v, render::FrameDesc& into) {
        std::swap(snap.camera, *v.camera);
        std::swap(snap.environment, v.environment);
        into = render::frameFromSnapshot(snap, rq.shading, nullptr, perObject);
        std::swap(snap.camera, *v.camera);
        std::swap(snap.environment, v.environment);
    };
    if (nch == 1 && eyes_[0]) {
        convertAt(*eyes_[0], desc_);
        eyes_[0] = nullptr;
    } else {
        desc_ = render::frameFromSnapshot(snap, rq.shading, nullptr, perObject);
    }
    if (channelDescs_.size() < nch) channelDescs_.resize(nch);
    for (std::size_t k = 0; k < nch; ++k) {
        if (!channelled) cameras_[k] = desc_.camera;
        if (eyes_[k]) {
            convertAt(*eyes_[k], channelDescs_[k]);
            channelDescs_[k].camera = cameras_[k];
        }
    }
    out.objectsUnposed = snap.objectsUnposed;
    // Its object list's memory serves the next frame. From here eyes_ only says which
    // channels have a FrameDesc of their own (descOf): the views it pointed to are gone.
    world.recycle(std::move(snap));
    if (targets_.size() < nch) targets_.resize(nch);
    desc_.camera = cameras_[0];  // what the governor and the reference see
    out.sceneMs = msSince(t2);

    if (framesDrawn_ == 0 && options_.warmUp) {
        const auto tw = Clock::now();
        if (!rq.draw) {
            for (std::size_t k = 0; k < nch; ++k) {
                render::FrameDesc& d = descOf(k);
                d.camera = cameras_[k];
                renderer_.reserve(d, widths[k], heights[k], targets_[k]);
                renderer_.render(d, widths[k], heights[k], targets_[k], static_cast<int>(k));
            }
            desc_.camera = cameras_[0];
        }
        if (governor_) governor_->prepare(desc_);
        warmupMs_ = msSince(tw);
        if (options_.afterWarmUp) options_.afterWarmUp();
    }
    if (rq.reference) renderer_.render(desc_, widths[0], heights[0], *rq.reference);

    // 4. governor.
    if (governor_) {
        const auto tg = Clock::now();
        // Without the warm-up the first frame's governor time includes the LOD chains.
        if (framesDrawn_ == 0 && !options_.warmUp) governor_->prepare(desc_);
        const double wallUs = std::chrono::duration<double, std::micro>(tg - created_).count();
        governor_->apply(desc_, rq.frame, wallUs, out.decisions, perObject);
        out.governorMs = msSince(tg);
        out.objectsPerTier = governor_->objectsPerTier();
        out.predictedMs = governor_->predictedMs();
    } else {
        out.objectsPerTier.assign(kGovernorTiers, 0);
        for (const render::DrawItem& item : desc_.items) {
            if (item.id != render::kGroundObjectId) ++out.objectsPerTier[0];
        }
    }

    // 5. render.
    const double beforeRenderMs = out.poseMs + out.simMs + out.sceneMs + out.governorMs;
    if (rq.draw) {
        const auto tr = Clock::now();
        rq.draw(desc_, widths[0], heights[0]);
        out.render.totalMs = msSince(tr);
        out.channels.assign(1, out.render);
    } else {
        out.channels.resize(nch);
        for (std::size_t k = 0; k < nch; ++k) {
            render::FrameDesc& d = descOf(k);
            d.camera = cameras_[k];
            out.channels[k] = renderer_.render(d, widths[k], heights[k], targets_[k], static_cast<int>(k));
            addStats(out.render, out.channels[k]);
        }
        if (governor_) governor_->observe(out.render, beforeRenderMs);
    }

    // 6. stats.
    out.totalMs = beforeRenderMs + out.render.totalMs;
    ++framesDrawn_;
    return out;
}

}  // namespace skylit::embed
