// The rasterizer's coverage rule, written once: which pixel centres a snapped triangle
// covers. Edge functions are exact in int64 on vertices snapped to 1/2^kSubpixelBits px
// (limits.h bounds every term); a centre exactly on an edge belongs to the triangle when
// the edge is a top or a left edge (the top-left rule, as D3D and GL), so two triangles
// sharing an edge never both cover, nor both miss, a centre on it. The tile kernels
// (raster_kernels.inl) and the geometry stage's early reject of small triangles
// (geometry.cpp) both read these, so they cannot disagree about a pixel.
//
// The functions have internal linkage on purpose: this header is compiled into both
// builds of the raster kernels (baseline x86-64 and -march=x86-64-v3), and an inline
// function with external linkage would leave one out-of-line copy for the whole program,
// possibly the AVX2 one.
#pragma once

#include <cstdint>

#include "render/limits.h"

namespace skylit::render::detail {

// Whether the edge from a vertex to the next, (dx, dy) in fixed point, is a top or left
// edge in y-down screen space, for a triangle whose interior is where the edge function
// below is positive: a left edge goes up (dy < 0), a top edge is horizontal going right.
static constexpr bool isTopLeftEdge(std::int64_t dx, std::int64_t dy) {
    return dy < 0 || (dy == 0 && dx > 0);
}

// C of the edge function E(x, y) = -dy x + dx y + C of the edge from (X, Y) by (dx, dy),
// all in fixed point (1/2^kSubpixelBits px), so that a pixel centre is covered iff E >= 0
// for all three edges of a triangle of positive area (interior positive). The -1 on the
// other edges excludes centres exactly on them; E is exact (integer), so this is the whole
// fill rule.
static constexpr std::int64_t edgeConstant(std::int64_t X, std::int64_t Y, std::int64_t dx, std::int64_t dy) {
    return dy * X - dx * Y - (isTopLeftEdge(dx, dy) ? 0 : 1);
}

// Integer division rounding toward -inf / +inf; b > 0.
static constexpr std::int64_t floorDiv(std::int64_t a, std::int64_t b) {
    return a >= 0 ? a / b : -((-a + b - 1) / b);
}
static constexpr std::int64_t ceilDiv(std::int64_t a, std::int64_t b) {
    return a >= 0 ? (a + b - 1) / b : -((-a) / b);
}

// The first pixel index whose centre (i + 1/2) is at or after the fixed-point coordinate
// v, and the last whose centre is at or before it: the pixel-centre range of [lo, hi] is
// [firstCentreAtOrAfter(lo), lastCentreAtOrBefore(hi)] (empty when first > last).
static constexpr std::int64_t firstCentreAtOrAfter(std::int64_t v) {
    return ceilDiv(v - kSubpixelOne / 2, kSubpixelOne);
}
static constexpr std::int64_t lastCentreAtOrBefore(std::int64_t v) {
    return floorDiv(v - kSubpixelOne / 2, kSubpixelOne);
}

// Kept from the formatter: the checks read as a table of cases.
// clang-format off
static_assert(isTopLeftEdge(0, -1) && isTopLeftEdge(1, 0) && !isTopLeftEdge(0, 1) && !isTopLeftEdge(-1, 0),
              "left edges go up, top edges go right");
static_assert(firstCentreAtOrAfter(kSubpixelOne / 2) == 0 && firstCentreAtOrAfter(kSubpixelOne / 2 + 1) == 1 &&
              lastCentreAtOrBefore(kSubpixelOne / 2 - 1) == -1 && firstCentreAtOrAfter(-kSubpixelOne) == -1,
              "pixel centres sit at i + 1/2");
// clang-format on

}  // namespace skylit::render::detail
