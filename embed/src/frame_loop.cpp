// The per-frame order of embed/frame_loop.h: poses, steps, snapshot, governor, render,
// stats. Each stage is timed on the steady clock around its own call.
#include "embed/frame_loop.h"

#include <algorithm>
#include <string>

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
    // Each channel's camera, from the one eye: the FrameDesc is shared but for it.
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
            bounded = bounded && !ch.frustumGiven && ch.headingDeg == 0.0 && ch.pitchDeg == 0.0 && ch.rollDeg == 0.0;
            view.aspect = std::max(view.aspect, double(w) / double(h));
        }
    }
    scene::Snapshot snap = world.snapshot(rq.t, perObject, bounded ? &view : nullptr);
    if (observer_) observer_(snap);
    desc_ = render::frameFromSnapshot(snap, rq.shading, nullptr, perObject);
    const std::size_t nch = channelled ? rq.channels->size() : 1;
    if (nch > 1 && (rq.draw || governor_)) {
        throw InputError(std::to_string(nch) + " channels with " + (rq.draw ? "the GL backend" : "the governor") +
                         ": expected one channel (pick one with --channel)");
    }
    cameras_.resize(nch);
    widths_.assign(nch, rq.width);
    heights_.assign(nch, rq.height);
    std::vector<int>& widths = widths_;
    std::vector<int>& heights = heights_;
    for (std::size_t k = 0; k < nch; ++k) {
        if (!channelled) {
            cameras_[k] = desc_.camera;
            continue;
        }
        const scene::ChannelConfig& ch = (*rq.channels)[k];
        cameras_[k] = render::channelCamera(snap.camera, ch);
        if (ch.width > 0) widths[k] = ch.width;
        if (ch.height > 0) heights[k] = ch.height;
    }
    out.objectsUnposed = snap.objectsUnposed;
    world.recycle(std::move(snap));  // its object list's memory serves the next frame
    if (targets_.size() < nch) targets_.resize(nch);
    desc_.camera = cameras_[0];  // what the governor and the reference see
    out.sceneMs = msSince(t2);

    if (framesDrawn_ == 0 && options_.warmUp) {
        const auto tw = Clock::now();
        if (!rq.draw) {
            for (std::size_t k = 0; k < nch; ++k) {
                desc_.camera = cameras_[k];
                renderer_.reserve(desc_, widths[k], heights[k], targets_[k]);
                renderer_.render(desc_, widths[k], heights[k], targets_[k], static_cast<int>(k));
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
            desc_.camera = cameras_[k];
            out.channels[k] = renderer_.render(desc_, widths[k], heights[k], targets_[k], static_cast<int>(k));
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
