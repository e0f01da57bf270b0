// The renderer's frame, as an orchestrator of its stages: setup (setup.h), geometry per
// block of triangles (geometry.h), tiles (tiles.h), shared out between the thread pool's
// workers by schedule.h. This file owns the state that lives across frames (the stages'
// caches, the blocks' and scratches' capacity, the pool), hands each stage its inputs
// explicitly, and keeps the frame's counters and stage times.
#include "render/renderer.h"

#include <algorithm>
#include <chrono>
#include <string>

#include "base/check.h"
#include "geometry.h"
#include "pipeline.h"
#include "schedule.h"
#include "setup.h"
#include "thread_pool.h"
#include "tiles.h"

namespace skylit::render {

std::string_view toString(ShadingMode m) {
    switch (m) {
        case ShadingMode::Flat: return "flat";
        case ShadingMode::Gouraud: return "gouraud";
        case ShadingMode::Phong: return "phong";
        case ShadingMode::LightTex: return "lighttex";
        case ShadingMode::LightTexSplit: return "lighttex-split";
    }
    return "?";
}

bool parseShadingMode(std::string_view s, ShadingMode& out) {
    for (ShadingMode m : kAllModes) {
        if (s == toString(m)) {
            out = m;
            return true;
        }
    }
    return false;
}

void RenderTarget::resize(int w, int h) {
    width = w;
    height = h;
    const auto n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
    colour.resize(n);
    depth.resize(n);
}

using namespace detail;

namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// A pool thread's buffers for both parallel stages. Cache-line aligned: two workers use
// neighbouring entries at once, and the counters and vector ends they bump per triangle
// would otherwise share a line.
struct alignas(64) WorkerScratch {
    TileScratch tile;
    GeometryScratch geometry;
};

}  // namespace

struct Renderer::Impl {
    RenderOptions options;
    std::unique_ptr<ThreadPool> pool;
    LightTextureBank bank;
    FrameStats stats;

    // The frame's data, stage to stage (pipeline.h); capacity kept across frames.
    FrameConstants fc;
    ObjectSetup setup;
    ParallelChunks chunks;               // setup's chunks on the pool
    std::vector<ObjectFrame> objects;    // the drawn objects
    std::vector<WorkerScratch> scratch;  // per pool thread
    std::vector<Block> blocks;
    std::vector<std::uint64_t> pixelsPerTile;
    std::vector<TileRowSchedule> rows = std::vector<TileRowSchedule>(1);  // per view
    // The sky, ground and haze (background.h), when the frame's environment is enabled;
    // its sky table is kept across frames while the sun's elevation stays put.
    BackgroundFrame backgroundFrame;
    TileRowSchedule* rowsNow = nullptr;  // the view's schedule, while its tiles run
    bool background = false;

    explicit Impl(const RenderOptions& o) : options(o), bank(o.texture) {
        int n = o.threads;
        if (n <= 0) n = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
        pool = std::make_unique<ThreadPool>(n);
        scratch.resize(static_cast<std::size_t>(pool->size()));
        chunks = [p = pool.get()](int count, const std::function<void(int)>& fn) {
            p->parallelFor(count, [&fn](int i, int) { fn(i); });
        };
    }

    // The frame's constants, and the target sized to them with the planes options ask for.
    void beginFrame(const FrameDesc& desc, int width, int height, RenderTarget& target);
};

Renderer::Renderer(const RenderOptions& options) : impl_(std::make_unique<Impl>(options)) {}
Renderer::~Renderer() = default;
const RenderOptions& Renderer::options() const {
    return impl_->options;
}
int Renderer::threadCount() const {
    return impl_->pool->size();
}
void Renderer::parallelFor(int count, const std::function<void(int)>& fn) {
    impl_->pool->parallelFor(count, [&fn](int i, int) { fn(i); });
}
LightTextureBank& Renderer::textures() {
    return impl_->bank;
}
const FrameStats& Renderer::lastStats() const {
    return impl_->stats;
}

void Renderer::Impl::beginFrame(const FrameDesc& desc, int w, int h, RenderTarget& target) {
    fc = frameConstants(desc, w, h);
    background = desc.environment.enabled;
    if (background) prepareBackground(desc, w, h, backgroundFrame);
    stats = FrameStats{};
    const std::size_t npx = static_cast<std::size_t>(w) * h;
    target.width = w;
    target.height = h;
    target.colour.resize(npx);
    if (options.keepDepth) target.depth.resize(npx);
    else target.depth = {};
    if (options.writeObjectId) target.objectId.resize(npx);
    if (options.writeCoverageCount) target.coverageCount.resize(npx);
    if (options.writeSpecular) target.specular.resize(npx);
}

void Renderer::reserve(const FrameDesc& frame, int width, int height, RenderTarget& target) {
    Impl& s = *impl_;
    s.beginFrame(frame, width, height, target);
    // Builds the bounding spheres of every object and the palettes of those in view, and
    // the light textures of every object in a light-texture mode, drawn or not.
    s.setup.run(frame, s.fc, s.options, s.bank, s.objects, s.chunks);
    std::size_t most = 0, mostTriangles = 0;
    for (const DrawItem& item : frame.items) {
        most = std::max(most, item.mesh->positions.size());
        mostTriangles = std::max<std::size_t>(mostTriangles, item.mesh->triangleCount());
        if (item.mode == ShadingMode::LightTex || item.mode == ShadingMode::LightTexSplit)
            s.bank.get(item.material.shininess);
    }
    for (WorkerScratch& sc : s.scratch) sc.geometry.begin(most, mostTriangles);
    s.stats = FrameStats{};
}

const FrameStats& Renderer::render(const FrameDesc& frame, int width, int height, RenderTarget& target) {
    return render(frame, width, height, target, 0);
}

const FrameStats& Renderer::render(const FrameDesc& frame, int width, int height, RenderTarget& target, int view) {
    SKYLIT_CHECK_GE(view, 0);
    SKYLIT_CHECK_LT(view, kMaxViews);
    Impl& s = *impl_;
    if (s.rows.size() <= static_cast<std::size_t>(view)) s.rows.resize(static_cast<std::size_t>(view) + 1);
    TileRowSchedule& rows = s.rows[static_cast<std::size_t>(view)];
    const auto t0 = Clock::now();
    s.beginFrame(frame, width, height, target);
    const ObjectCounts counts = s.setup.run(frame, s.fc, s.options, s.bank, s.objects, s.chunks);
    s.stats.objectsMs = msSince(t0);
    s.stats.objectsDrawn = counts.drawn;
    s.stats.objectsCulled = counts.culled;
    s.stats.objectsBetweenSamples = counts.betweenSamples;
    const std::uint64_t totalTris = counts.triangles;
    s.stats.trianglesIn = totalTris;

    // Geometry: blocks of the global triangle numbering, each transformed, clipped, binned
    // and shaded by one worker, so that a vertex is used while it is still in that
    // worker's cache.
    const auto t1 = Clock::now();
    const BlockPartition partition = partitionBlocks(totalTris);
    const std::size_t nTiles = static_cast<std::size_t>(s.fc.tilesX) * s.fc.tilesY;
    prepareBlocks(partition, nTiles, s.blocks);
    // The jobs capture at most two references: std::function keeps a callable of up to 16
    // bytes in place, and a larger one (three references) is a heap allocation per frame
    // (tests/alloc/test_frame_allocations.cpp holds later frames to none).
    s.pool->parallelFor(static_cast<int>(partition.count), [&s, &partition](int b, int thread) {
        const auto bi = static_cast<std::size_t>(b);
        geometryBlock(s.fc, s.options.cullBackFaces, s.objects, partition.begin(bi), partition.end(bi),
                      s.scratch[static_cast<std::size_t>(thread)].geometry, s.blocks[bi]);
    });
    for (const Block& b : s.blocks) {
        s.stats.trianglesBinned += b.binned;
        s.stats.trianglesClipped += b.clippedTris;
        s.stats.trianglesBackfacing += b.backfacing;
        s.stats.verticesShaded += b.shaded;
    }
    s.stats.geometryMs = msSince(t1);

    // Tiles: each worker clears, rasterizes and shades whole rows of tiles, its share
    // planned by schedule.h.
    const auto t3 = Clock::now();
    s.pixelsPerTile.assign(nTiles, 0);
    const int* rowSplit = rows.plan(s.fc, s.blocks, s.pool->size());
    s.rowsNow = &rows;
    s.pool->parallelFor(
        s.fc.tilesY,
        [&s, &target](int ty, int thread) {
            const auto tr = Clock::now();
            TileScratch& sc = s.scratch[static_cast<std::size_t>(thread)].tile;
            for (int tx = 0; tx < s.fc.tilesX; ++tx) {
                const int tile = ty * s.fc.tilesX + tx;
                s.pixelsPerTile[static_cast<std::size_t>(tile)] = rasterTile(
                    s.fc, s.options, s.objects, s.blocks, tile, s.background ? &s.backgroundFrame : nullptr, target,
                    sc);
            }
            s.rowsNow->recordRow(ty, std::chrono::duration<double, std::nano>(Clock::now() - tr).count());
        },
        rowSplit);
    rows.finish(s.fc);
    for (auto p : s.pixelsPerTile) s.stats.pixelsShaded += p;
    s.stats.tilesMs = msSince(t3);
    s.stats.totalMs = msSince(t0);
    return s.stats;
}

}  // namespace skylit::render
