// How the renderer's frame is shared out between its workers: the partition of the
// frame's triangles into geometry blocks, and the split of the tile rows between threads
// by predicted cost. Neither changes the image: every tile takes its triangles in the
// global order whatever the blocks, and rows are disjoint, so who draws which does not
// matter. The schedule owns its state across frames (the last frame's row times).
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "pipeline.h"

namespace skylit::render::detail {

// Triangles per geometry block for a frame of totalTris triangles: blocks are contiguous
// ranges of the frame's global triangle numbering, so small objects share a block and
// large ones span several. A frame of few triangles gets smaller blocks, so that it still
// has a block for every worker.
std::uint64_t trianglesPerBlock(std::uint64_t totalTris);

// The frame's geometry blocks: block b holds triangles [b * perBlock, min(total, (b + 1) * perBlock)).
struct BlockPartition {
    std::uint64_t perBlock = 0, totalTris = 0;
    std::size_t count = 0;
    std::uint64_t begin(std::size_t b) const { return static_cast<std::uint64_t>(b) * perBlock; }
    std::uint64_t end(std::size_t b) const { return std::min(totalTris, begin(b) + perBlock); }
};
BlockPartition partitionBlocks(std::uint64_t totalTris);

// Sizes `blocks` to the partition, each with nTiles bins; blocks and bins kept from the
// previous frame keep their capacity.
void prepareBlocks(const BlockPartition& partition, std::size_t nTiles, std::vector<Block>& blocks);

// The split of the tile rows between threads. Workers take whole rows of tiles: handing
// out single tiles interleaves the threads along each pixel row, which measured 2x slower
// than one thread on this 2-core VM (a 1280x720 clear: 0.84 ms on 2 threads against
// 0.13 ms on 1), while rows scale. Each thread's share is a contiguous run of rows of
// about equal predicted cost (the pool's shares keep a row on one thread from frame to
// frame, so its pixels stay in that core's cache; a thread that finishes early takes rows
// from the others). The cost of a row is its time in the previous frame at the same size
// (frames change little from one to the next, and a row's time is mostly its pixels,
// which the triangle count does not tell: a row of sky and one of ground differ 5x with a
// handful of triangles each); on a first frame, the row's binned triangles.
class TileRowSchedule {
public:
    // Predicts each row's cost for this frame and splits the rows into `threads` shares.
    // Returns threads + 1 boundaries (share t is rows [r[t], r[t + 1])), for
    // ThreadPool::parallelFor, valid until the next plan(). Clears the row times.
    const int* plan(const FrameConstants& fc, const std::vector<Block>& blocks, int threads);
    // The time row `row` took this frame, in nanoseconds; safe from any thread for distinct rows.
    void recordRow(int row, double ns) { rowNs_[static_cast<std::size_t>(row)] = ns; }
    // Ends the frame: its row times are the next frame's prediction at this size.
    void finish(const FrameConstants& fc) {
        rowNsWidth_ = fc.width;
        rowNsHeight_ = fc.height;
    }

private:
    std::vector<int> rowSplit_;             // each thread's share of the tile rows (pool boundaries)
    std::vector<double> rowCost_;           // predicted cost per tile row
    std::vector<double> rowNs_;             // measured time per tile row, last frame
    int rowNsWidth_ = 0, rowNsHeight_ = 0;  // the target size rowNs_ was measured at
};

}  // namespace skylit::render::detail
