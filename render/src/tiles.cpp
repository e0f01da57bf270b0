// Stage 3, tiles: one tile cleared, rasterized and shaded (tiles.h).
#include "tiles.h"

#include <algorithm>

#include "raster.h"
#include "render/shading.h"

namespace skylit::render::detail {

std::uint64_t rasterTile(const FrameConstants& fc, const RenderOptions& options,
                         const std::vector<ObjectFrame>& objects, const std::vector<Block>& blocks, int tile,
                         const BackgroundFrame* background, RenderTarget& target, TileScratch& sc) {
    const int tx = tile % fc.tilesX, ty = tile / fc.tilesX;
    TileRect rect;
    rect.x0 = tx * kTileSizePx;
    rect.y0 = ty * kTileSizePx;
    rect.x1 = std::min(fc.width, rect.x0 + kTileSizePx);
    rect.y1 = std::min(fc.height, rect.y0 + kTileSizePx);
    RasterTarget rt;
    rt.width = fc.width;
    rt.colour = target.colour.data();
    if (options.keepDepth) {
        rt.depth = target.depth.data();
        rt.depthStride = fc.width;
        rt.depthX0 = rt.depthY0 = 0;
    } else {
        rt.depth = sc.depth.data();
        rt.depthStride = kTileSizePx;
        rt.depthX0 = rect.x0;
        rt.depthY0 = rect.y0;
    }
    rt.objectId = options.writeObjectId ? target.objectId.data() : nullptr;
    rt.coverage = options.writeCoverageCount ? target.coverageCount.data() : nullptr;
    rt.specular = options.writeSpecular ? target.specular.data() : nullptr;
    rt.nearM = fc.nearM;
    rt.depthTest = options.depthTest;
    const BackgroundTarget bgTarget{rt.colour, fc.width, rt.depth, rt.depthStride, rt.depthX0, rt.depthY0};
    bool haze = false;
    if (background) {
        if (options.backgroundPerPixel) {
            // The reference (renderer.h): every pixel in full, as the GL backend draws it.
            for (int y = rect.y0; y < rect.y1; ++y) {
                std::uint32_t* row = rt.colour + static_cast<std::size_t>(y) * fc.width;
                float* depthRow = bgTarget.depthRow(y);
                for (int x = rect.x0; x < rect.x1; ++x)
                    row[x] = packRgba8(backgroundPixel(*background, x, y, depthRow[x]));
            }
        } else {
            fillBackgroundTile(*background, rect.x0, rect.x1, rect.y0, rect.y1, bgTarget);
        }
        // The haze needs the background's depth to tell the objects' pixels from it; only
        // tiles with triangles keep a copy.
        if (background->extinctionPerM > 0.0f) {
            for (const Block& block : blocks) haze = haze || !block.bins[static_cast<std::size_t>(tile)].empty();
        }
        if (haze) {
            for (int y = rect.y0; y < rect.y1; ++y)
                std::copy(bgTarget.depthRow(y) + rect.x0, bgTarget.depthRow(y) + rect.x1,
                          sc.backgroundDepth.data() + static_cast<std::size_t>(y - rect.y0) * kTileSizePx);
        }
    }
    for (int y = rect.y0; y < rect.y1; ++y) {
        const std::size_t row = static_cast<std::size_t>(y) * fc.width;
        if (!background) {
            std::fill(rt.colour + row + rect.x0, rt.colour + row + rect.x1, fc.clearColour);
            float* const depthRow = rt.depth + static_cast<std::size_t>(y - rt.depthY0) * rt.depthStride - rt.depthX0;
            std::fill(depthRow + rect.x0, depthRow + rect.x1, 0.0f);
        }
        if (rt.objectId) std::fill(rt.objectId + row + rect.x0, rt.objectId + row + rect.x1, RenderTarget::kNoObject);
        if (rt.coverage) std::fill(rt.coverage + row + rect.x0, rt.coverage + row + rect.x1, std::uint8_t{0});
        if (rt.specular) std::fill(rt.specular + row + rect.x0, rt.specular + row + rect.x1, 0.0f);
    }
    std::uint64_t pixels = 0;
    for (const Block& block : blocks) {
        for (const BinnedTri& bt : block.bins[tile]) {
            const ObjectFrame& o = objects[bt.object];
            const PostVertex* pv[3];
            const float* pa[3];
            for (int k = 0; k < 3; ++k) {
                pv[k] = &block.verts[bt.v[k]];
                pa[k] = block.attrs.data() + static_cast<std::size_t>(bt.v[k]) * kMaxAttrs;
            }
            // Flat: the mean of the three vertex colours, which is close to the colour at
            // the centroid and costs nothing beyond the (lazily shaded) vertices. The
            // provoking-vertex rule of OpenGL measured 5 dB worse on the bench sphere.
            std::uint32_t flat = 0;
            if (o.shading.mode == ShadingMode::Flat) {
                const float third = 1.0f / 3.0f;
                flat = packRgba8({(pa[0][0] + pa[1][0] + pa[2][0]) * third, (pa[0][1] + pa[1][1] + pa[2][1]) * third,
                                  (pa[0][2] + pa[1][2] + pa[2][2]) * third});
            }
            pixels += rasterTriangle(pv, pa, o.shading, flat, options.interp, rect, rt);
        }
    }
    if (haze) hazeObjects(*background, rect.x0, rect.x1, rect.y0, rect.y1, bgTarget, sc.backgroundDepth.data());
    return pixels;
}

}  // namespace skylit::render::detail
