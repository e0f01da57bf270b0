// The share-out of a frame between workers: geometry blocks and tile-row shares (schedule.h).
#include "schedule.h"

#include <algorithm>

namespace skylit::render::detail {

namespace {
// Which blocks there are does not change the image; these sizes are for speed alone.
constexpr std::uint64_t kMaxTrianglesPerBlock = 8192;
constexpr std::uint64_t kMinTrianglesPerBlock = 256;
constexpr std::uint64_t kMinBlocks = 16;
}  // namespace

std::uint64_t trianglesPerBlock(std::uint64_t totalTris) {
    return std::clamp((totalTris + kMinBlocks - 1) / kMinBlocks, kMinTrianglesPerBlock, kMaxTrianglesPerBlock);
}

BlockPartition partitionBlocks(std::uint64_t totalTris) {
    BlockPartition p;
    p.perBlock = trianglesPerBlock(totalTris);
    p.totalTris = totalTris;
    p.count = static_cast<std::size_t>((totalTris + p.perBlock - 1) / p.perBlock);
    return p;
}

void prepareBlocks(const BlockPartition& partition, std::size_t nTiles, std::vector<Block>& blocks) {
    const std::size_t nBlocks = partition.count;
    if (blocks.size() < nBlocks) blocks.resize(nBlocks);
    for (std::size_t b = 0; b < nBlocks; ++b) {
        if (blocks[b].bins.size() != nTiles) blocks[b].bins.assign(nTiles, {});
    }
    blocks.resize(nBlocks);
}

const int* TileRowSchedule::plan(const FrameConstants& fc, const std::vector<Block>& blocks, int threads) {
    const auto rows = static_cast<std::size_t>(fc.tilesY);
    const std::size_t nTiles = static_cast<std::size_t>(fc.tilesX) * fc.tilesY;
    rowCost_.assign(rows, 0.0);
    if (rowNsWidth_ == fc.width && rowNsHeight_ == fc.height && rowNs_.size() == rows) {
        rowCost_ = rowNs_;
    } else {
        for (const Block& b : blocks) {
            for (std::size_t t = 0; t < nTiles; ++t)
                rowCost_[t / static_cast<std::size_t>(fc.tilesX)] += static_cast<double>(b.bins[t].size());
        }
    }
    rowSplit_.assign(static_cast<std::size_t>(threads) + 1, fc.tilesY);
    rowSplit_[0] = 0;
    double total = 0.0;
    for (double c : rowCost_) total += c;
    double cum = 0.0;
    int t = 1;
    for (int r = 0; r < fc.tilesY && t < threads; ++r) {
        cum += rowCost_[static_cast<std::size_t>(r)];
        // Row r ends share t-1 once the shares so far hold t/threads of the cost.
        while (t < threads && cum >= total * t / threads) rowSplit_[static_cast<std::size_t>(t++)] = r + 1;
    }
    rowNs_.assign(rows, 0.0);
    return rowSplit_.data();
}

}  // namespace skylit::render::detail
