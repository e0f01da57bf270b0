// The CPU renderer: one geometry path for every shading mode, in stages that hand plain
// data to each other (as llvmpipe):
//   1. objects:  per object, frustum cull of its bounding sphere, shading setup (the
//                light-texture frame texFromObject per light, once per object per frame);
//   2. vertices: transform to clip space and snap to fixed point;
//   3. binning:  per block of triangles, clipping (near plane, guard band), back-face cull,
//                and binning into 64x64 tiles in submission order; marks used vertices;
//   4. attributes: the mode's per-vertex attributes, for used vertices only;
//   5. tiles:    worker threads take rows of tiles; each clears a tile, then sets up and
//                rasterizes its triangles in submission order and shades the pixels.
// A pixel is written by one tile only, always in submission order, so the image is
// identical bit for bit whatever the thread count.
#pragma once

#include <cstdint>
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
    // its own frame (DESIGN.md), without seams. The faithful lighttex is always PerObject.
    enum class View : std::uint8_t { PerObject, PerVertex };
    View lightTexSplitView = View::PerVertex;
    // Debug planes (cost a branch per pixel when on): object ids, fragment counts, and the
    // phong reference's specular term.
    bool writeObjectId = false;
    bool writeCoverageCount = false;
    bool writeSpecular = false;
};

// Per-frame counters, stage times in milliseconds of wall clock.
struct FrameStats {
    double objectsMs = 0, verticesMs = 0, binningMs = 0, attributesMs = 0, tilesMs = 0, totalMs = 0;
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
    // std::invalid_argument if the size is outside [1, kMaxTargetPx], a mesh is null or
    // has inconsistent arrays, or more than kMaxLights lights are given.
    // Meshes are read-only inputs: a mesh's bounding sphere is cached by its address and
    // its positions' buffer, so replace a mesh (or its positions vector) to change it;
    // editing positions in place between frames is not seen by the frustum cull.
    const FrameStats& render(const FrameDesc& frame, int width, int height, RenderTarget& target);

    // Sizes every per-object buffer for `frame` with all of its objects drawn at once (no
    // cull), builds the light textures and bounding spheres it needs, and the target's
    // arrays, so that later frames of the same scene allocate nothing for vertices,
    // attributes or textures however many objects come into view: memory is then flat
    // after a warm-up instead of creeping up to the high-water mark of the visible set.
    // Costs 33 B + 4 B x (the most attributes any mode needs: 6 with one light) per
    // vertex of the scene. The image of any later frame is unchanged. Tile bins still grow with what is
    // binned (bounded by the triangles in view). Throws as render() does for bad input.
    void reserve(const FrameDesc& frame, int width, int height, RenderTarget& target);

    const RenderOptions& options() const;
    int threadCount() const;
    LightTextureBank& textures();
    const FrameStats& lastStats() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace skylit::render
