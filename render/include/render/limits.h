// Fixed-point and size limits of the rasterizer, in one place (as llvmpipe's lp_limits.h).
//
// Vertices are snapped to kSubpixelBits = 8 fractional bits (1/256 px) after projection.
// Edge functions are evaluated exactly in int64: coordinates are at most kGuardBandPx *
// 256 = 2^22 in magnitude, differences 2^23, products 2^46, sums < 2^48, far inside int64.
// Triangles that reach beyond the guard band [-kGuardBandPx, kGuardBandPx] are clipped in
// homogeneous space against it (and always against the near plane), so the guard band
// bounds every coordinate the rasterizer sees. The render target must lie inside the
// guard band, so the largest supported target is kMaxTargetPx on each side.
#pragma once

#include <cstdint>

namespace skylit::render {

inline constexpr int kSubpixelBits = 8;
inline constexpr std::int64_t kSubpixelOne = std::int64_t{1} << kSubpixelBits;
// Slack of the cull of objects that cover no pixel centre (RenderOptions::
// cullBetweenSamples): more than the half step of the snapping, 1/512 px.
inline constexpr float kSnapMarginPx = 1.0f / 64.0f;
inline constexpr int kGuardBandPx = 1 << 14;           // +-16384 px around the origin
inline constexpr int kMaxTargetPx = kGuardBandPx / 2;  // 8192: the target sits in the band
inline constexpr int kTileSizePx = 64;                 // square tiles, one worker each
inline constexpr int kMaxLights = 4;                   // directional lights per frame

}  // namespace skylit::render
