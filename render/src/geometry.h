// Stage 2 of the renderer's frame, geometry: per block of triangles of the frame's global
// numbering, fused so that a vertex is used while it is in the worker's cache: transform
// to clip space and snap to fixed point, trivial reject, clipping (near plane, guard
// band), back-face cull, the early reject of small triangles that cover no pixel centre
// (fill_rule.h), binning into kTileSizePx tiles in submission order, and the mode's
// per-vertex attributes for the vertices of binned triangles only. The transform, the cull
// and the faithful lighttex attributes run 8 at a time where the processor has AVX2
// (geometry_batch.h), with the same result. A block is written by one worker, which reads
// the object frames and writes only that block and its own scratch.
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "pipeline.h"

namespace skylit::render::detail {

// A worker's view of the object it is binning: the transformed vertices, and where each
// already stands in the current block. Entries are valid where their generation stamp
// equals `gen`, so nothing is cleared between objects.
struct GeometryScratch {
    std::vector<PostVertex> pv;
    std::vector<std::uint32_t> transformedGen, slotGen, slot;
    std::uint32_t gen = 0;
    // Vertices of the current object whose attributes are computed 8 at a time once its
    // triangles are binned (the mode's batch, geometry_batch.h), with their block slots.
    bool deferAttributes = false;
    std::vector<std::uint32_t> pendingVertex, pendingSlot;
    // The triangles of the current object that the batch cull kept, and their spans
    // (geometry_batch.h: cullRange).
    std::vector<std::uint32_t> keptTri, keptSpan;
    // Starts an object of vertexCount vertices and triangleCount triangles (grows the
    // arrays, never shrinks them). Everything is sized by the object's mesh here, not by
    // the part of it a block holds: a worker's scratch then stops growing once it has met
    // each mesh, whichever blocks the schedule hands it, so a steady scene allocates
    // nothing per frame (tests/alloc) at any thread count.
    void begin(std::size_t vertexCount, std::size_t triangleCount) {
        if (pv.size() < vertexCount) {
            pv.resize(vertexCount);
            transformedGen.resize(vertexCount, 0);
            slotGen.resize(vertexCount, 0);
            slot.resize(vertexCount, 0);
            pendingVertex.reserve(vertexCount);
            pendingSlot.reserve(vertexCount);
        }
        // binRange's batch writes up to 8 past its whole batches.
        if (keptTri.size() < triangleCount + 8) {
            keptTri.resize(triangleCount + 8);
            keptSpan.resize(triangleCount + 8);
        }
        if (++gen == 0) {  // wrapped: stale stamps could match again
            std::fill(transformedGen.begin(), transformedGen.end(), 0u);
            std::fill(slotGen.begin(), slotGen.end(), 0u);
            gen = 1;
        }
    }
};

// Transforms, clips, bins and shades the vertices of the triangles [begin, end) of the
// frame's numbering (ObjectFrame::firstTriangle over the drawn objects) into `block`,
// whose bins must number fc.tilesX * fc.tilesY; the block's previous contents are
// dropped (capacity kept). cullBackFaces: RenderOptions::cullBackFaces. allowBatch off
// keeps to the scalar references (geometry_batch.h), which give the same block; for the
// tests that hold the two paths to that.
void geometryBlock(const FrameConstants& fc, bool cullBackFaces, const std::vector<ObjectFrame>& objects,
                   std::uint64_t begin, std::uint64_t end, GeometryScratch& sc, Block& block, bool allowBatch = true);

}  // namespace skylit::render::detail
