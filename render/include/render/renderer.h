// The CPU renderer: one geometry path for every shading mode, in stages that hand plain
// data to each other (as llvmpipe; render/src/pipeline.h), one file each in render/src:
//   1. objects:  per object on the workers, frustum cull of its bounding sphere (8 at a
//                time), and for the drawn ones shading setup (the light-texture frame
//                texFromObject per light, once per object per frame, by
//                render/object_lighting.h, which the GL backend calls too) (setup.h);
//   2. geometry: per block of triangles, fused so that a vertex is used while it is in the
//                worker's cache: transform to clip space and snap to fixed point, clipping
//                (near plane, guard band), back-face cull, binning into 64x64 tiles in
//                submission order, and the mode's per-vertex attributes for the vertices
//                of binned triangles only (geometry.h);
//   3. tiles:    worker threads take rows of tiles; each clears a tile, then sets up and
//                rasterizes its triangles in submission order and shades the pixels
//                (tiles.h, kernels in raster.h).
// schedule.h partitions the blocks and splits the tile rows between threads; the fill rule
// is fill_rule.h; renderer.cpp orchestrates the stages behind this class.
// A pixel is written by one tile only, always in submission order, so the image is
// identical bit for bit whatever the thread count.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>

#include "render/light_texture.h"
#include "render/types.h"

namespace skylit::render {

struct RenderOptions {
    int threads = 0;  // 0: all hardware threads
    Interp interp = Interp::Perspective;
    bool cullBackFaces = true;
    bool depthTest = true;
    // Skip an object whose projected bounding sphere holds no pixel centre: it cannot cover
    // a sample, so the image is the same with it off (tests/render hold that), and a far,
    // sub-pixel aircraft then costs what a frustum-culled one does instead of its whole
    // vertex and binning work (bench/RESULTS.md, "culled and far objects").
    bool cullBetweenSamples = true;
    LightTextureDesc texture;  // layout, format and size of the bank's light textures
    // Where lighttex-split takes the view direction V. PerObject is the paper's (one V per
    // object, exact only at its centre, so the highlight drifts on objects of large angular
    // size); PerVertex keeps the one texture frame per object but turns each vertex normal
    // by the small rotation taking that vertex's half vector onto the object's, so the
    // lookup reads (n.H_vertex)^s: the limit of splitting the object into parts, each with
    // its own frame (docs/method.md), without seams. The faithful lighttex is always PerObject.
    enum class View : std::uint8_t { PerObject, PerVertex };
    View lightTexSplitView = View::PerVertex;
    // Keep the frame's depth in RenderTarget::depth. Off, each tile's depth lives in a
    // worker's own 16 KiB buffer for the length of the tile and target.depth is left
    // empty: the image is the same bit for bit, and the frame saves writing and
    // clearing 4 B a pixel (bench/RESULTS.md). The run and profile commands turn it off.
    bool keepDepth = true;
    // The background pass (sky, ground and haze; render/environment.h) in full at every
    // pixel instead of at the corners of 4-pixel cells with the cells interpolated between
    // (render/src/background.h): the slow reference, whose ground is textured at the pixel's
    // footprint rather than the cell's. The GL backend draws its background this way, so its
    // agreement test compares against this (tests/view).
    bool backgroundPerPixel = false;
    // Debug planes (cost a branch per pixel when on): object ids, fragment counts, and the
    // phong reference's specular term.
    bool writeObjectId = false;
    bool writeCoverageCount = false;
    bool writeSpecular = false;
};

// Per-frame counters, stage times in milliseconds of wall clock.
struct FrameStats {
    double objectsMs = 0, geometryMs = 0, tilesMs = 0, totalMs = 0;
    std::uint64_t objectsDrawn = 0, objectsCulled = 0;
    std::uint64_t objectsBetweenSamples = 0;  // of objectsCulled: in view, but covering no pixel centre
    std::uint64_t trianglesIn = 0, trianglesBinned = 0, trianglesClipped = 0;
    std::uint64_t trianglesBackfacing = 0, pixelsShaded = 0, verticesShaded = 0;
};

class Renderer {
public:
    explicit Renderer(const RenderOptions& options = {});
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    // Renders `frame` into `target` (resized as needed to width x height). Throws
    // InputError (base/error.h) if the size is outside [1, kMaxTargetPx], a mesh is null or
    // has inconsistent arrays, or more than kMaxLights lights are given.
    // Meshes are read-only inputs: a mesh's bounding sphere is cached by its id
    // (scene/mesh.h), so a mesh whose arrays change after it was drawn must take a new id
    // (scene::assignMeshId) or the frustum cull uses its old sphere. A mesh with id 0 is
    // measured afresh every frame (O(vertices)), edits in place included.
    const FrameStats& render(const FrameDesc& frame, int width, int height, RenderTarget& target);
    // The same for view `view` of several drawn each frame from one FrameDesc (display
    // channels, docs/channels.md: frames that differ in their camera): the renderer keeps
    // the state that predicts a frame from the last one (the split of tile rows between
    // threads, by each row's time) per view, so that views of different content do not
    // predict each other. The image does not depend on `view`; render() is view 0.
    // Domain: 0 <= view < kMaxViews.
    static constexpr int kMaxViews = 64;
    const FrameStats& render(const FrameDesc& frame, int width, int height, RenderTarget& target, int view);

    // Builds the light textures and bounding spheres (of meshes with an id) of every object
    // of `frame`, sizes the workers' vertex scratch for its largest mesh (44 B per vertex
    // per thread) and the target's arrays, so that later frames of the same scene allocate
    // nothing for textures or transformed vertices however many objects come into view.
    // The image of any later frame is unchanged. The geometry blocks' arenas and tile bins
    // still grow with what is binned (bounded by the triangles in view) and keep their
    // capacity. Throws as render() does for bad input.
    void reserve(const FrameDesc& frame, int width, int height, RenderTarget& target);

    // Runs fn(i) for every i in [0, count) on the renderer's workers and the calling thread,
    // returning when all are done: for the caller's own per-frame work between renders
    // (the scene's snapshot), which keeps the workers from going to sleep between frames
    // and shares that work out. Not while render() runs; fn must be safe to run
    // concurrently for different i.
    void parallelFor(int count, const std::function<void(int)>& fn);

    const RenderOptions& options() const;
    int threadCount() const;
    LightTextureBank& textures();
    const FrameStats& lastStats() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace skylit::render
