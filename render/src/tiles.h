// Stage 3 of the renderer's frame, tiles: one kTileSizePx tile cleared (or filled with the
// sky and ground of background.h), then the
// triangles binned to it by every geometry block, taken in the frame's submission order
// (blocks in order, each block's bin in order), set up, rasterized and shaded by the
// kernels of raster.h. A tile writes only its own pixels of the target (and its worker's
// scratch), so tiles run on any threads in any order and the image is the same.
#pragma once

#include <cstdint>
#include <vector>

#include "background.h"
#include "pipeline.h"
#include "render/renderer.h"

namespace skylit::render::detail {

// A worker's buffer for the tile it is rasterizing.
struct TileScratch {
    // The depth of the tile, when the frame's depth is not kept (RenderOptions::keepDepth
    // off): it stays in the worker's cache instead of streaming 4 B a pixel to memory and back.
    std::vector<float> depth = std::vector<float>(static_cast<std::size_t>(kTileSizePx) * kTileSizePx);
    // The tile's background depth, for the haze (background.h, hazeObjects).
    std::vector<float> backgroundDepth = std::vector<float>(static_cast<std::size_t>(kTileSizePx) * kTileSizePx);
};

// Rasterizes tile `tile` (index ty * fc.tilesX + tx) of `target`, already sized to fc's
// width and height with the planes `options` asks for. With `background` the tile starts
// from the frame's sky and ground and its objects are hazed (background.h); without, it
// is cleared to fc.clearColour. Returns the number of pixels that passed the depth test
// and were shaded.
std::uint64_t rasterTile(const FrameConstants& fc, const RenderOptions& options,
                         const std::vector<ObjectFrame>& objects, const std::vector<Block>& blocks, int tile,
                         const BackgroundFrame* background, RenderTarget& target, TileScratch& sc);

}  // namespace skylit::render::detail
