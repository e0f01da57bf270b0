// Triangle setup and the per-pixel loops, templated on shading mode, interpolation,
// texture layout and format, so that each combination compiles to branch-free code.
//
// Coverage is exact, by the rule of fill_rule.h (written there once, and read by the
// geometry stage too): edge functions are evaluated in int64 at pixel centres from
// vertices snapped to 1/256 px (limits.h), with the top-left rule (a pixel centre exactly
// on an edge belongs to the triangle if the edge is a top edge or a left edge), so
// triangles sharing an edge never both cover, nor both miss, a pixel centre on it.
// Attributes are planes in float: affine (a), or perspective-correct (a/w and 1/w,
// divided per pixel).
#pragma once

#include <cstdint>
#include <string_view>

#include "pipeline.h"

namespace skylit::render::detail {

struct TileRect {
    int x0, y0, x1, y1;  // pixels, half-open
};

struct RasterTarget {
    int width;  // the stride of colour and the debug planes
    std::uint32_t* colour;
    // Depth of pixel (x, y) is depth[(y - depthY0) * depthStride + (x - depthX0)]: the
    // frame's depth plane (origin 0, stride width) or a tile's own buffer.
    float* depth;
    int depthStride, depthX0, depthY0;
    std::uint32_t* objectId;  // optional
    std::uint8_t* coverage;   // optional
    float* specular;          // optional (phong)
    float nearM;
    bool depthTest;
};

// The kernel build in use: "avx2" or "baseline" (SKYLIT_RASTER=baseline forces the latter).
std::string_view rasterKernelName();

// Rasterizes one triangle (any orientation; zero area draws nothing) inside `rect`.
// Returns the number of pixels that passed the depth test and were shaded.
std::uint64_t rasterTriangle(const PostVertex* const v[3], const float* const a[3], const ObjectShading& sh,
                             std::uint32_t flatColour, Interp interp, const TileRect& rect, const RasterTarget& rt);

}  // namespace skylit::render::detail
