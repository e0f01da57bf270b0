// The frame-budget governor (docs/architecture.md): per object a tier, a LOD level
// and a shading mode, chosen so that the frame's predicted cost fits its budget.
//
// Tiers, best first (a tier couples a mode with the screen error its LOD may show):
//   0 lighttex-split, LOD at <= 0.5 px      2 gouraud, LOD at <= 2 px
//   1 lighttex,       LOD at <= 1 px        3 flat,    LOD at <= 4 px
// LOD levels come from scene::buildLodChain (built once per mesh id, on first sight; a mesh
// with id 0 gets a chain for the frame only, rebuilt every apply(), which is slow but right)
// and scene::selectLod with its own 20 % distance hysteresis. Ids are never reused, so the
// chains of meshes that come and go would pile up: beyond kLodChainsKept chains, those that
// no apply() took in the last kEvictAfterApplies calls are dropped.
//
// Cost model: predicted frame ms = fixed + msPerTriangle * sum(triangles of the chosen
// levels of objects in view) + msPerPixel * sum(modeWeight * estimated pixels). The
// estimated pixels of an object are a quarter of its bounding circle's area on screen
// (an aircraft fills about that much of it), clamped to the viewport. The two slopes
// and the fixed part are calibrated online: after each frame, an exponentially weighted
// (forgetting factor 0.9 per frame) least-squares line through (triangles, vertex +
// binning + attribute ms) and one through (weighted pixels, tile ms). The relative weights
// of the modes (flat 0.55, gouraud 0.65, lighttex 0.85, lighttex-split 1.0 per pixel) are
// fixed assumptions, not calibrated: one measured tile time per frame cannot separate
// four modes drawn in the same frame.
//
// Policy with hysteresis: nothing changes while the prediction lies between lowWater
// (70 %) and highWater (90 %) of the budget. Above highWater, objects in view are
// degraded one tier at a time, smallest on screen first (far and small objects lose
// first), until the prediction is under highWater; below lowWater, they are restored one
// tier at a time, largest first, while the prediction stays under lowWater. An object
// whose tier changed is held for holdFrames frames before it may change again, so tiers
// do not flicker. Every change is reported as a GovernorEvent (the trace shows them).
//
// The governor decides from measured times, so the frames it produces depend on the
// machine's speed and load: they are not part of the bit-identical guarantee.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "render/renderer.h"
#include "render/types.h"
#include "scene/lod.h"

namespace skylit::embed {

inline constexpr int kGovernorTiers = 4;
// Up to this many LOD chains are kept however long unused: decimating a mesh again costs a
// frame spike, so a scene's own meshes (a hidden object's included) are never dropped.
inline constexpr std::size_t kLodChainsKept = 256;
// Beyond that, a chain no apply() has taken for this many calls is dropped.
inline constexpr std::int64_t kEvictAfterApplies = 600;

struct GovernorEvent {
    std::int64_t frame = 0;
    double wallUs = 0;  // from the run's start, for the trace
    std::uint32_t objectId = 0;
    int fromTier = 0, toTier = 0;
    double projectedPx = 0;  // the object's bounding radius on screen
    double predictedMs = 0;  // the frame's predicted total after the decision
    std::string reason;      // "over budget" / "under budget"
};

struct GovernorOptions {
    double budgetMs = 16.7;
    double highWater = 0.9;  // degrade above this share of the budget
    double lowWater = 0.7;   // restore below this share
    int holdFrames = 30;     // frames an object keeps a tier after a change
    int viewportWidth = 1280, viewportHeight = 720;
};

// One straight line y = a + b x through exponentially weighted samples (forgetting factor
// per sample); falls back to the ratio through the origin while x has (almost) no spread.
// a and b are clamped to >= 0: a cost is never negative.
class OnlineLine {
public:
    explicit OnlineLine(double forget, double priorSlope) : forget_(forget), priorSlope_(priorSlope) {}
    void add(double x, double y);
    double slope() const;
    double intercept() const;
    double predict(double x) const { return intercept() + slope() * x; }

private:
    double forget_, priorSlope_;
    double sw_ = 0, sx_ = 0, sy_ = 0, sxx_ = 0, sxy_ = 0;
};

class Governor {
public:
    explicit Governor(const GovernorOptions& options);
    ~Governor();

    // Chooses a tier for each object of `frame` (the ground is left alone) and rewrites its
    // mesh and mode. Decisions are appended to `events`. The meshes it puts into the frame
    // belong to the governor: those of meshes with an id stay valid for at least
    // kEvictAfterApplies further calls (longer while few), those of meshes with id 0 until
    // the next call.
    //
    // With `parallel` (the renderer's workers, lent by FrameLoop), the per-object part
    // (view test, size on screen, each tier's LOD) runs in fixed chunks on the workers;
    // the choice is the same bit for bit with or without it, at any thread count. The
    // objects' ids index the governor's state (a World's ids are 0..n-1), so its memory
    // grows with the largest id seen; they must be distinct within a frame, as a World's
    // are (checked: two items of one id abort, a caller's bug).
    using ParallelFor = std::function<void(int count, const std::function<void(int)>& fn)>;
    void apply(render::FrameDesc& frame, std::int64_t frameIndex, double wallUs, std::vector<GovernorEvent>& events,
               const ParallelFor& parallel = {});
    // Builds the LOD chains of the frame's meshes now, so that apply() does not (untimed
    // warm-up; apply() builds any mesh it has not seen). Meshes with id 0 are skipped: their
    // chains are never kept.
    void prepare(const render::FrameDesc& frame);
    // Calibrates the cost model from the stats of the frame just rendered after apply();
    // nonRenderMs: the frame's sim, scene and governor time, part of the fixed cost.
    void observe(const render::FrameStats& stats, double nonRenderMs);

    void setBudgetMs(double budgetMs) { options_.budgetMs = budgetMs; }
    double predictedMs() const { return predictedMs_; }
    // Objects in each tier in the last apply() (the frame's items culled from view included,
    // at their tier; objects the World left unposed, outside the view, are not items).
    const std::vector<std::uint32_t>& objectsPerTier() const { return perTier_; }
    static std::string tierName(int tier);
    static render::ShadingMode tierMode(int tier);

private:
    struct ObjectState {
        std::int8_t tier = 0;
        std::int8_t lod = 0;
        std::int8_t lastDir = 0;  // +1 degraded, -1 restored, 0 never changed
        std::int64_t changedAt = 0;
        std::int64_t appliedAt = 0;  // applies_ of the last apply() whose frame held the id
    };
    struct MeshInfo {
        scene::LodChain chain;
        std::vector<double> errors;
        double radius = 0;          // bounding sphere about the object origin, mesh units
        std::int64_t lastUsed = 0;  // applies_ when an apply() last took it
    };
    // apply()'s per-item arrays, kept between calls so that a frame allocates nothing.
    struct Candidates {
        std::vector<const MeshInfo*> info;  // null: the ground, or no mesh
        std::vector<double> px, estPixels;  // bounding radius on screen; estimated pixels
        std::vector<std::array<std::int8_t, kGovernorTiers>> lod;
        std::vector<std::size_t> order;                                       // the objects in view, by size on screen
        std::vector<std::size_t> merged;                                      // the sort's second buffer
        std::vector<std::vector<std::size_t>> inViewByChunk;                  // per chunk, in item order
        std::vector<std::array<std::uint32_t, kGovernorTiers>> tiersByChunk;  // out of view, per tier
    };
    static std::unique_ptr<MeshInfo> buildMeshInfo(const scene::TriangleMesh& mesh);
    const MeshInfo& meshInfo(const scene::TriangleMesh* mesh);

    GovernorOptions options_;
    // Keyed by mesh id, never by address: a mesh freed and another made at its address
    // would otherwise be drawn from the first one's chain.
    std::unordered_map<std::uint64_t, std::unique_ptr<MeshInfo>> meshes_;
    // This apply()'s chains of meshes with id 0, by address (valid for the one frame).
    std::vector<std::pair<const scene::TriangleMesh*, std::unique_ptr<MeshInfo>>> frameOnly_;
    std::int64_t applies_ = 0;
    std::vector<ObjectState> objects_;  // by object id
    Candidates cands_;
    OnlineLine geometry_{0.9, 3e-5};  // ms per triangle
    OnlineLine pixels_{0.9, 2e-6};    // ms per weighted pixel
    double otherMs_ = 0.5;            // objects stage, smoothed
    double lastTriangles_ = 0, lastPixels_ = 0, predictedMs_ = 0;
    std::vector<std::uint32_t> perTier_;
};

}  // namespace skylit::embed
