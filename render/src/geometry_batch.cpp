// The geometry stage's inner loops (geometry_batch.h): the scalar references (vertex
// transform and snap, triangle cull in int64, lighttex texture coordinates), and the
// 8-lane AVX2 batches that must agree with them bit for bit. The batches are compiled
// with a target attribute rather than a -march build of a file of their own: they and
// their helpers read only intrinsics, so no inline function of a shared header gets an
// AVX2 body that the linker could pick for the baseline build. -ffp-contract=off (every
// target) keeps FMA out, so the float batches round as the references do.
#include "geometry_batch.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <limits>

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#define SKYLIT_CULL_AVX2 1
// The 8-lane vector types are internal to this file; GCC's ABI note does not apply.
#pragma GCC diagnostic ignored "-Wpsabi"
#endif

#include <glm/geometric.hpp>

#include "fill_rule.h"
#include "render/projection.h"

namespace skylit::render::detail {

void finishVertex(const FrameConstants& fc, PostVertex& v) {
    const glm::vec4& c = v.clip;
    std::uint8_t oc = 0;
    if (c.x < -c.w) oc |= kOutLeft;
    if (c.x > c.w) oc |= kOutRight;
    if (c.y < -c.w) oc |= kOutBottom;
    if (c.y > c.w) oc |= kOutTop;
    if (c.w < fc.nearM) oc |= kOutNear;
    if (!(oc & kOutNear)) {
        if (c.x < fc.gxLo * c.w || c.x > fc.gxHi * c.w || c.y < fc.gyLo * c.w || c.y > fc.gyHi * c.w) {
            oc |= kOutGuard;
        }
    }
    // NaN positions (non-finite input) go to the clip path, which drops them.
    if (!(c.w == c.w) || !(c.x == c.x) || !(c.y == c.y)) oc |= kOutNear;
    v.outcode = oc;
    if (!(oc & (kOutNear | kOutGuard))) {
        v.invW = 1.0f / c.w;
        const glm::vec2 s = screenFromNdc(c.x * v.invW, c.y * v.invW, fc.width, fc.height);
        v.X = roundToInt(s.x * static_cast<float>(kSubpixelOne));
        v.Y = roundToInt(s.y * static_cast<float>(kSubpixelOne));
    } else {
        v.invW = 0.0f;
        v.X = v.Y = 0;
    }
}

void transformVertex(const FrameConstants& fc, const glm::mat4& clipFromObject, const glm::vec3& p, PostVertex& v) {
    v.clip = clipFromObject * glm::vec4(p, 1.0f);
    finishVertex(fc, v);
}

TexMapping texMapping(const LightTexture* tex) {
    TexMapping map;
    if (!tex) return map;
    const float m = static_cast<float>(tex->desc().size);
    switch (tex->desc().layout) {
        // Kept from the formatter: one row per layout.
        // clang-format off
        case TextureLayout::Full: map = {0.5f * m, 0.5f * m}; break;
        case TextureLayout::Quadrant: map = {0.5f * m, 0.0f}; break;
        // clang-format on
        case TextureLayout::Radial: map = {std::sqrt(static_cast<float>(tex->side())), 0.0f}; break;
    }
    return map;
}

void texCoords(glm::vec3 t, const TexMapping& map, float out[2]) {
    const float len = glm::length(t);
    t = len > 0.0f ? t / len : glm::vec3(0.0f, 0.0f, 1.0f);
    if (t.z < 0.0f) {
        const float r = std::sqrt(t.x * t.x + t.y * t.y);
        // Kept from the formatter: the two cases side by side.
        // clang-format off
        if (r > 0.0f) { t.x /= r; t.y /= r; } else { t.x = 1.0f; t.y = 0.0f; }
        // clang-format on
    }
    out[0] = t.x * map.scale + map.offset;
    out[1] = t.y * map.scale + map.offset;
}

TriangleFate coverageFate(const PostVertex* const pv[3], const CullParams& p, TileSpan& span) {
    const std::int64_t X0 = pv[0]->X, Y0 = pv[0]->Y, X1 = pv[1]->X, Y1 = pv[1]->Y;
    const std::int64_t X2 = pv[2]->X, Y2 = pv[2]->Y;
    const std::int64_t area = (X1 - X0) * (Y2 - Y0) - (X2 - X0) * (Y1 - Y0);
    if (area == 0) return TriangleFate::ZeroArea;
    // Counter-clockwise in NDC (y up) is front; the y flip to screen rows makes a front
    // face's area negative in this formula.
    if (area > 0 && p.cullBackFaces) return TriangleFate::BackFacing;
    // Pixels whose centre (i + 1/2) lies in [min, max] of the snapped vertices.
    const std::int64_t half = kSubpixelOne / 2;
    const std::int64_t minX = std::max<std::int64_t>(0, firstCentreAtOrAfter(std::min({X0, X1, X2})));
    const std::int64_t maxX = std::min<std::int64_t>(p.width - 1, lastCentreAtOrBefore(std::max({X0, X1, X2})));
    const std::int64_t minY = std::max<std::int64_t>(0, firstCentreAtOrAfter(std::min({Y0, Y1, Y2})));
    const std::int64_t maxY = std::min<std::int64_t>(p.height - 1, lastCentreAtOrBefore(std::max({Y0, Y1, Y2})));
    if (minX > maxX || minY > maxY) return TriangleFate::NoCentre;
    // Small triangles (a box of at most 4 pixel centres) often cover none of them: test the
    // centres with the rasterizer's exact edge functions and top-left rule (fill_rule.h), and
    // drop the triangle here so that neither its vertices nor a tile ever see it. On the
    // 1000-sphere bench scene most binned triangles are of this size.
    if ((maxX - minX + 1) * (maxY - minY + 1) <= 4) {
        std::int64_t X[3] = {X0, X1, X2}, Y[3] = {Y0, Y1, Y2};
        if (area < 0) {  // the interior is where the edge functions are positive
            std::swap(X[1], X[2]);
            std::swap(Y[1], Y[2]);
        }
        bool any = false;
        for (std::int64_t py = minY; py <= maxY && !any; ++py) {
            for (std::int64_t px = minX; px <= maxX && !any; ++px) {
                const std::int64_t cx = px * kSubpixelOne + half, cy = py * kSubpixelOne + half;
                bool inside = true;
                for (int k = 0; k < 3 && inside; ++k) {
                    const int k1 = (k + 1) % 3;
                    const std::int64_t dx = X[k1] - X[k], dy = Y[k1] - Y[k];
                    const std::int64_t e = -dy * cx + dx * cy + edgeConstant(X[k], Y[k], dx, dy);
                    inside = e >= 0;
                }
                any = inside;
            }
        }
        if (!any) return TriangleFate::NoCentre;
    }
    span = {static_cast<int>(minX) / kTileSizePx, static_cast<int>(maxX) / kTileSizePx,
            static_cast<int>(minY) / kTileSizePx, static_cast<int>(maxY) / kTileSizePx};
    return TriangleFate::Binned;
}

TriangleFate cullTriangle(const PostVertex* const pv[3], const CullParams& p, TileSpan& span) {
    const std::uint8_t all = pv[0]->outcode & pv[1]->outcode & pv[2]->outcode;
    if (all & (kOutLeft | kOutRight | kOutBottom | kOutTop | kOutNear)) return TriangleFate::Outside;
    const std::uint8_t any = pv[0]->outcode | pv[1]->outcode | pv[2]->outcode;
    if (any & (kOutNear | kOutGuard)) return TriangleFate::Clip;
    return coverageFate(pv, p, span);
}

#if defined(SKYLIT_CULL_AVX2)

namespace {

#define SKYLIT_AVX2_FN __attribute__((target("avx2,popcnt"), always_inline)) inline

// Vertex k of each of the 8 triangles as lanes: X, Y and the outcode word (whose low
// byte is the outcode). Each vertex's X, Y, invW, outcode (bytes 16..31 of PostVertex)
// is one 16-byte load, triangles j and j + 4 sharing a register, and two rounds of
// unpacks transpose the four registers into lanes 0..7 in triangle order. Zen 2's
// vpgatherdd costs about as much per element as a scalar load plus its share of a
// shuffle, and measured slower here than these loads (the batch's 9 gathers were 43 % of
// the stage).
SKYLIT_AVX2_FN void loadVertex(const PostVertex* pv, const std::uint32_t* idx, int k, __m256i& X, __m256i& Y,
                               __m256i& oc) {
    __m256i r[4];
    for (int j = 0; j < 4; ++j) {
        const auto* lo = reinterpret_cast<const __m128i*>(reinterpret_cast<const char*>(pv + idx[3 * j + k]) + 16);
        const auto* hi = reinterpret_cast<const __m128i*>(reinterpret_cast<const char*>(pv + idx[3 * (j + 4) + k]) +
                                                          16);
        r[j] = _mm256_inserti128_si256(_mm256_castsi128_si256(_mm_loadu_si128(lo)), _mm_loadu_si128(hi), 1);
    }
    const __m256i xy01 = _mm256_unpacklo_epi32(r[0], r[1]), xy23 = _mm256_unpacklo_epi32(r[2], r[3]);
    const __m256i wo01 = _mm256_unpackhi_epi32(r[0], r[1]), wo23 = _mm256_unpackhi_epi32(r[2], r[3]);
    X = _mm256_unpacklo_epi64(xy01, xy23);
    Y = _mm256_unpackhi_epi64(xy01, xy23);
    oc = _mm256_unpackhi_epi64(wo01, wo23);
}

// Per lane, a * b - c * d exactly (int64) of int32 inputs whose products fit in 47 bits,
// as the masks (all ones or zero per 32-bit lane) of > 0 and == 0.
SKYLIT_AVX2_FN void signOfCross(__m256i a, __m256i b, __m256i c, __m256i d, __m256i& positive, __m256i& zero) {
    const __m256i zero64 = _mm256_setzero_si256();
    const __m256i even = _mm256_sub_epi64(_mm256_mul_epi32(a, b), _mm256_mul_epi32(c, d));
    const __m256i odd = _mm256_sub_epi64(_mm256_mul_epi32(_mm256_srli_epi64(a, 32), _mm256_srli_epi64(b, 32)),
                                         _mm256_mul_epi32(_mm256_srli_epi64(c, 32), _mm256_srli_epi64(d, 32)));
    // A 64-bit mask is all ones or zero, so its low half serves the even lane and its high
    // half the odd one.
    positive = _mm256_blend_epi32(_mm256_cmpgt_epi64(even, zero64), _mm256_cmpgt_epi64(odd, zero64), 0xAA);
    zero = _mm256_blend_epi32(_mm256_cmpeq_epi64(even, zero64), _mm256_cmpeq_epi64(odd, zero64), 0xAA);
}

SKYLIT_AVX2_FN std::uint32_t laneMask(__m256i m) {
    return static_cast<std::uint32_t>(_mm256_movemask_ps(_mm256_castsi256_ps(m)));
}

// The 8-lane cull (cullBatch8's contract) with the spans of the Binned lanes packed one
// byte a bound: tx0 | tx1 << 8 | ty0 << 16 | ty1 << 24 (tiles number at most
// kMaxTargetPx / kTileSizePx = 128 a side).
struct LaneResult {
    std::uint32_t binMask, scalarMask, backFacing;
    __m256i span;
};

SKYLIT_AVX2_FN void cullLanes(const PostVertex* pv, const std::uint32_t* idx, const CullParams& p, LaneResult& out) {
    static_assert(kMaxTargetPx / kTileSizePx <= 255, "a tile index fits a byte");
    static_assert(sizeof(PostVertex) == 32 && offsetof(PostVertex, X) == 16 && offsetof(PostVertex, Y) == 20 &&
                      offsetof(PostVertex, outcode) == 28,
                  "loadVertex reads X, Y and outcode at these offsets");
    __m256i X0, Y0, X1, Y1, X2, Y2, oc0, oc1, oc2;
    loadVertex(pv, idx, 0, X0, Y0, oc0);
    loadVertex(pv, idx, 1, X1, Y1, oc1);
    loadVertex(pv, idx, 2, X2, Y2, oc2);
    const __m256i byte = _mm256_set1_epi32(0xff);
    oc0 = _mm256_and_si256(oc0, byte);
    oc1 = _mm256_and_si256(oc1, byte);
    oc2 = _mm256_and_si256(oc2, byte);
    const __m256i all = _mm256_and_si256(_mm256_and_si256(oc0, oc1), oc2);
    const __m256i any = _mm256_or_si256(_mm256_or_si256(oc0, oc1), oc2);
    const __m256i zeroV = _mm256_setzero_si256();
    const __m256i outside = _mm256_cmpgt_epi32(
        _mm256_and_si256(all, _mm256_set1_epi32(kOutLeft | kOutRight | kOutBottom | kOutTop | kOutNear)), zeroV);
    const __m256i clip = _mm256_andnot_si256(
        outside, _mm256_cmpgt_epi32(_mm256_and_si256(any, _mm256_set1_epi32(kOutNear | kOutGuard)), zeroV));
    const std::uint32_t outsideMask = laneMask(outside), clipMask = laneMask(clip);
    out.binMask = 0;
    out.scalarMask = clipMask;
    out.backFacing = 0;
    out.span = _mm256_setzero_si256();
    if ((outsideMask | clipMask) == 0xff) return;
    // Vertices that are not snapped (clip lanes) hold X = Y = 0: their lanes are masked.
    const __m256i dx1 = _mm256_sub_epi32(X1, X0), dy1 = _mm256_sub_epi32(Y1, Y0);
    const __m256i dx2 = _mm256_sub_epi32(X2, X0), dy2 = _mm256_sub_epi32(Y2, Y0);
    __m256i areaPositive, areaZero;
    signOfCross(dx1, dy2, dx2, dy1, areaPositive, areaZero);
    const std::uint32_t decided = ~(outsideMask | clipMask) & 0xffu;
    const __m256i back = p.cullBackFaces ? areaPositive : zeroV;
    const std::uint32_t backMask = laneMask(back) & ~laneMask(areaZero) & decided;
    out.backFacing = static_cast<std::uint32_t>(__builtin_popcount(backMask));
    std::uint32_t live = decided & ~laneMask(_mm256_or_si256(areaZero, back));
    if (live == 0) return;
    // The pixel-centre box: firstCentreAtOrAfter(v) = ceil((v - 128) / 256) = (v + 127) >> 8
    // and lastCentreAtOrBefore(v) = (v - 128) >> 8 (arithmetic shifts floor), clamped to
    // the target.
    const __m256i loX = _mm256_min_epi32(_mm256_min_epi32(X0, X1), X2);
    const __m256i hiX = _mm256_max_epi32(_mm256_max_epi32(X0, X1), X2);
    const __m256i loY = _mm256_min_epi32(_mm256_min_epi32(Y0, Y1), Y2);
    const __m256i hiY = _mm256_max_epi32(_mm256_max_epi32(Y0, Y1), Y2);
    const int half = static_cast<int>(kSubpixelOne / 2);
    const __m256i toFirst = _mm256_set1_epi32(half - 1), toLast = _mm256_set1_epi32(half);
    const __m256i minX = _mm256_max_epi32(_mm256_srai_epi32(_mm256_add_epi32(loX, toFirst), kSubpixelBits), zeroV);
    const __m256i minY = _mm256_max_epi32(_mm256_srai_epi32(_mm256_add_epi32(loY, toFirst), kSubpixelBits), zeroV);
    const __m256i maxX = _mm256_min_epi32(_mm256_srai_epi32(_mm256_sub_epi32(hiX, toLast), kSubpixelBits),
                                          _mm256_set1_epi32(p.width - 1));
    const __m256i maxY = _mm256_min_epi32(_mm256_srai_epi32(_mm256_sub_epi32(hiY, toLast), kSubpixelBits),
                                          _mm256_set1_epi32(p.height - 1));
    const __m256i one = _mm256_set1_epi32(1);
    const __m256i w = _mm256_add_epi32(_mm256_sub_epi32(maxX, minX), one);
    const __m256i h = _mm256_add_epi32(_mm256_sub_epi32(maxY, minY), one);
    // Empty when w or h < 1; w, h <= 8192 (kMaxTargetPx), so w * h fits in int32.
    const __m256i empty = _mm256_or_si256(_mm256_cmpgt_epi32(one, w), _mm256_cmpgt_epi32(one, h));
    live &= ~laneMask(empty);
    if (live == 0) return;
    const __m256i small = _mm256_andnot_si256(empty,
                                              _mm256_cmpgt_epi32(_mm256_set1_epi32(5), _mm256_mullo_epi32(w, h)));
    std::uint32_t smallMask = laneMask(small) & live;
    if (smallMask) {
        // The reference's int64 edge functions fit in int32 when both extents are under
        // 2^15 fixed-point units (128 px): every centre tested lies within the vertices'
        // box, so each product is under 2^30. Wider triangles (only where the screen edge
        // clamps their box) go to the reference.
        const __m256i limit = _mm256_set1_epi32((1 << 15) - 1);
        const __m256i wide = _mm256_or_si256(_mm256_cmpgt_epi32(_mm256_sub_epi32(hiX, loX), limit),
                                             _mm256_cmpgt_epi32(_mm256_sub_epi32(hiY, loY), limit));
        const std::uint32_t wideMask = laneMask(wide) & smallMask;
        out.scalarMask |= wideMask;
        live &= ~wideMask;
        smallMask &= ~wideMask;
    }
    if (smallMask) {
        // Interior positive: vertices 1 and 2 swapped where the area is negative.
        const __m256i neg = _mm256_andnot_si256(_mm256_or_si256(areaPositive, areaZero), _mm256_set1_epi32(-1));
        const __m256i ax = X0, ay = Y0;
        const __m256i bx = _mm256_blendv_epi8(X1, X2, neg), by = _mm256_blendv_epi8(Y1, Y2, neg);
        const __m256i cx = _mm256_blendv_epi8(X2, X1, neg), cy = _mm256_blendv_epi8(Y2, Y1, neg);
        const __m256i ex[3] = {_mm256_sub_epi32(bx, ax), _mm256_sub_epi32(cx, bx), _mm256_sub_epi32(ax, cx)};
        const __m256i ey[3] = {_mm256_sub_epi32(by, ay), _mm256_sub_epi32(cy, by), _mm256_sub_epi32(ay, cy)};
        const __m256i ox[3] = {ax, bx, cx}, oy[3] = {ay, by, cy};
        __m256i bias[3];
        for (int k = 0; k < 3; ++k) {
            // Not top-left (fill_rule.h: isTopLeftEdge) = dy > 0 || (dy == 0 && dx <= 0).
            const __m256i notTopLeft = _mm256_or_si256(
                _mm256_cmpgt_epi32(ey[k], zeroV),
                _mm256_andnot_si256(_mm256_cmpgt_epi32(ex[k], zeroV), _mm256_cmpeq_epi32(ey[k], zeroV)));
            bias[k] = _mm256_and_si256(notTopLeft, one);
        }
        // The box's up to 4 centres, in the order a 2x2 box (0,0) (1,0) (0,1) (1,1), a row
        // (k, 0), a column (0, k); sample k counts where k < w h. Each edge function is
        // E = dx (cy - y) - dy (cx - x) - bias (bias 0 on top-left edges, else 1), the
        // reference's -dy cx + dx cy + edgeConstant rearranged, evaluated at the first
        // centre and stepped to the others: A = -256 dy per pixel right, B = 256 dx per
        // pixel down, so sample 1 is +A on a row or the square, +B on a column; sample 2
        // adds the same step again, or B - A on the square; sample 3 the first step once
        // more. At every sample that counts, E is the true value of the reference's int64
        // function and under 2^31 in magnitude (both extents under 2^15, every centre
        // within the vertices' box), so the int32 lanes are exact there; the steps may
        // wrap only in lanes and samples that do not count.
        const __m256i two = _mm256_set1_epi32(2);
        const __m256i square = _mm256_and_si256(_mm256_cmpeq_epi32(w, two), _mm256_cmpeq_epi32(h, two));
        const __m256i alongX = _mm256_or_si256(square, _mm256_cmpeq_epi32(h, one));
        const __m256i centres = _mm256_mullo_epi32(w, h);
        const __m256i centreX0 = _mm256_add_epi32(_mm256_slli_epi32(minX, kSubpixelBits), toLast);
        const __m256i centreY0 = _mm256_add_epi32(_mm256_slli_epi32(minY, kSubpixelBits), toLast);
        // OR of the three edge functions per sample: its sign bit is clear iff all are >= 0.
        __m256i signs[4] = {zeroV, zeroV, zeroV, zeroV};
        for (int e = 0; e < 3; ++e) {
            const __m256i e0 = _mm256_sub_epi32(
                _mm256_sub_epi32(_mm256_mullo_epi32(ex[e], _mm256_sub_epi32(centreY0, oy[e])),
                                 _mm256_mullo_epi32(ey[e], _mm256_sub_epi32(centreX0, ox[e]))),
                bias[e]);
            const __m256i stepA = _mm256_slli_epi32(_mm256_sub_epi32(zeroV, ey[e]), kSubpixelBits);
            const __m256i stepB = _mm256_slli_epi32(ex[e], kSubpixelBits);
            const __m256i step1 = _mm256_blendv_epi8(stepB, stepA, alongX);
            const __m256i step2 = _mm256_blendv_epi8(step1, _mm256_sub_epi32(stepB, stepA), square);
            const __m256i e1 = _mm256_add_epi32(e0, step1);
            const __m256i e2 = _mm256_add_epi32(e1, step2);
            const __m256i e3 = _mm256_add_epi32(e2, step1);
            signs[0] = _mm256_or_si256(signs[0], e0);
            signs[1] = _mm256_or_si256(signs[1], e1);
            signs[2] = _mm256_or_si256(signs[2], e2);
            signs[3] = _mm256_or_si256(signs[3], e3);
        }
        // Sign bit of `covered` set where a counting sample has every edge >= 0.
        __m256i covered = _mm256_andnot_si256(signs[0], _mm256_set1_epi32(-1));
        for (int k = 1; k < 4; ++k) {
            covered = _mm256_or_si256(covered,
                                      _mm256_andnot_si256(signs[k], _mm256_cmpgt_epi32(centres, _mm256_set1_epi32(k))));
        }
        live &= ~(smallMask & ~laneMask(covered));
    }
    out.binMask = live;
    if (live == 0) return;
    const int tileShift = 6;
    static_assert(kTileSizePx == 1 << tileShift, "tile index by shift");
    out.span = _mm256_or_si256(
        _mm256_or_si256(_mm256_srai_epi32(minX, tileShift), _mm256_slli_epi32(_mm256_srai_epi32(maxX, tileShift), 8)),
        _mm256_or_si256(_mm256_slli_epi32(_mm256_srai_epi32(minY, tileShift), 16),
                        _mm256_slli_epi32(_mm256_srai_epi32(maxY, tileShift), 24)));
}

// For each 8-bit lane mask, the indices of its set lanes in order, 4 bits each (the
// permutation that packs those lanes to the front).
constexpr std::array<std::uint32_t, 256> makePackTable() {
    std::array<std::uint32_t, 256> t{};
    for (unsigned m = 0; m < 256; ++m) {
        std::uint32_t v = 0;
        int n = 0;
        for (unsigned k = 0; k < 8; ++k) {
            if ((m >> k) & 1u) v |= k << (4 * n++);
        }
        t[m] = v;
    }
    return t;
}
constexpr std::array<std::uint32_t, 256> kPackTable = makePackTable();

}  // namespace

__attribute__((target("avx2,popcnt"))) void cullBatch8(const PostVertex* pv, const std::uint32_t* idx,
                                                       const CullParams& p, CullBatch& out) {
    LaneResult r;
    cullLanes(pv, idx, p, r);
    out.binMask = r.binMask;
    out.scalarMask = r.scalarMask;
    out.backFacing = r.backFacing;
    alignas(32) std::uint32_t span[8];
    _mm256_store_si256(reinterpret_cast<__m256i*>(span), r.span);
    for (int k = 0; k < 8; ++k) {
        out.tx0[k] = static_cast<std::int32_t>(span[k] & 0xffu);
        out.tx1[k] = static_cast<std::int32_t>((span[k] >> 8) & 0xffu);
        out.ty0[k] = static_cast<std::int32_t>((span[k] >> 16) & 0xffu);
        out.ty1[k] = static_cast<std::int32_t>(span[k] >> 24);
    }
}

__attribute__((target("avx2,popcnt"))) std::size_t cullRange(const PostVertex* pv, const std::uint32_t* idx,
                                                             std::size_t count, const CullParams& p, std::uint32_t* tri,
                                                             std::uint32_t* span, std::uint32_t& backFacing) {
    std::size_t n = 0;
    std::uint32_t back = 0;
    const __m256i lane = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
    const __m256i nibble = _mm256_setr_epi32(0, 4, 8, 12, 16, 20, 24, 28);
    const __m256i reference = _mm256_set1_epi32(static_cast<int>(kNeedsReference));
    for (std::size_t t = 0; t + 8 <= count; t += 8) {
        LaneResult r;
        cullLanes(pv, idx + 3 * t, p, r);
        back += r.backFacing;
        const std::uint32_t keep = r.binMask | r.scalarMask;
        // The kept lanes packed to the front and stored whole; n advances by their count.
        const __m256i order = _mm256_and_si256(
            _mm256_srlv_epi32(_mm256_set1_epi32(static_cast<int>(kPackTable[keep])), nibble), _mm256_set1_epi32(7));
        const __m256i isScalar = _mm256_cmpgt_epi32(_mm256_and_si256(_mm256_set1_epi32(static_cast<int>(r.scalarMask)),
                                                                     _mm256_sllv_epi32(_mm256_set1_epi32(1), lane)),
                                                    _mm256_setzero_si256());
        const __m256i ids = _mm256_or_si256(_mm256_add_epi32(_mm256_set1_epi32(static_cast<int>(t)), lane),
                                            _mm256_and_si256(isScalar, reference));
        _mm256_storeu_si256(reinterpret_cast<__m256i*>(tri + n), _mm256_permutevar8x32_epi32(ids, order));
        _mm256_storeu_si256(reinterpret_cast<__m256i*>(span + n), _mm256_permutevar8x32_epi32(r.span, order));
        n += static_cast<std::size_t>(__builtin_popcount(keep));
    }
    backFacing += back;
    return n;
}

namespace {

// Lanes of a, b, c (8 floats each, 24 consecutive) picked by the blend masks and put in
// order: one component of 8 consecutive vec3.
template <int BlendB, int BlendC>
SKYLIT_AVX2_FN __m256 pick3(__m256 a, __m256 b, __m256 c, __m256i order) {
    const __m256 t = _mm256_blend_ps(_mm256_blend_ps(a, b, BlendB), c, BlendC);
    return _mm256_permutevar8x32_ps(t, order);
}

// out[j] = lane j of the 8 rows r[0..7] (an 8x8 transpose of 32-bit words, rows in, rows out).
SKYLIT_AVX2_FN void storeTransposed(const __m256 r[8], PostVertex* out) {
    const __m256 t0 = _mm256_unpacklo_ps(r[0], r[1]), t1 = _mm256_unpackhi_ps(r[0], r[1]);
    const __m256 t2 = _mm256_unpacklo_ps(r[2], r[3]), t3 = _mm256_unpackhi_ps(r[2], r[3]);
    const __m256 t4 = _mm256_unpacklo_ps(r[4], r[5]), t5 = _mm256_unpackhi_ps(r[4], r[5]);
    const __m256 t6 = _mm256_unpacklo_ps(r[6], r[7]), t7 = _mm256_unpackhi_ps(r[6], r[7]);
    const __m256 u0 = _mm256_shuffle_ps(t0, t2, 0x44), u1 = _mm256_shuffle_ps(t0, t2, 0xEE);
    const __m256 u2 = _mm256_shuffle_ps(t1, t3, 0x44), u3 = _mm256_shuffle_ps(t1, t3, 0xEE);
    const __m256 u4 = _mm256_shuffle_ps(t4, t6, 0x44), u5 = _mm256_shuffle_ps(t4, t6, 0xEE);
    const __m256 u6 = _mm256_shuffle_ps(t5, t7, 0x44), u7 = _mm256_shuffle_ps(t5, t7, 0xEE);
    float* o = reinterpret_cast<float*>(out);
    // Vertex j is words 0..3 of rows' lane j (u*, low half for j < 4) then words 4..7.
    _mm256_storeu_ps(o + 0, _mm256_permute2f128_ps(u0, u4, 0x20));
    _mm256_storeu_ps(o + 8, _mm256_permute2f128_ps(u1, u5, 0x20));
    _mm256_storeu_ps(o + 16, _mm256_permute2f128_ps(u2, u6, 0x20));
    _mm256_storeu_ps(o + 24, _mm256_permute2f128_ps(u3, u7, 0x20));
    _mm256_storeu_ps(o + 32, _mm256_permute2f128_ps(u0, u4, 0x31));
    _mm256_storeu_ps(o + 40, _mm256_permute2f128_ps(u1, u5, 0x31));
    _mm256_storeu_ps(o + 48, _mm256_permute2f128_ps(u2, u6, 0x31));
    _mm256_storeu_ps(o + 56, _mm256_permute2f128_ps(u3, u7, 0x31));
}

// The lanes of mask m (all ones or zero) as the outcode bit `bit`.
SKYLIT_AVX2_FN __m256i bit(__m256 m, int bitValue) {
    return _mm256_and_si256(_mm256_castps_si256(m), _mm256_set1_epi32(bitValue));
}

}  // namespace

__attribute__((target("avx2,popcnt"))) void transformBatch8(const FrameConstants& fc, const glm::mat4& clipFromObject,
                                                            const glm::vec3* positions, PostVertex* out) {
    static_assert(sizeof(glm::vec3) == 12 && sizeof(glm::mat4) == 64, "packed vec3 and mat4");
    const float* src = &positions[0].x;
    const __m256 a = _mm256_loadu_ps(src), b = _mm256_loadu_ps(src + 8), c = _mm256_loadu_ps(src + 16);
    const __m256 px = pick3<0x92, 0x24>(a, b, c, _mm256_setr_epi32(0, 3, 6, 1, 4, 7, 2, 5));
    const __m256 py = pick3<0x24, 0x49>(a, b, c, _mm256_setr_epi32(1, 4, 7, 2, 5, 0, 3, 6));
    const __m256 pz = pick3<0x49, 0x92>(a, b, c, _mm256_setr_epi32(2, 5, 0, 3, 6, 1, 4, 7));
    const __m256 oneF = _mm256_set1_ps(1.0f);
    // glm's mat4 * vec4: (m[0] x + m[1] y) + (m[2] z + m[3] w), w = 1, without contraction.
    __m256 clip[4];
    for (int r = 0; r < 4; ++r) {
        const __m256 m0 = _mm256_set1_ps(clipFromObject[0][r]), m1 = _mm256_set1_ps(clipFromObject[1][r]);
        const __m256 m2 = _mm256_set1_ps(clipFromObject[2][r]), m3 = _mm256_set1_ps(clipFromObject[3][r]);
        clip[r] = _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(m0, px), _mm256_mul_ps(m1, py)),
                                _mm256_add_ps(_mm256_mul_ps(m2, pz), _mm256_mul_ps(m3, oneF)));
    }
    const __m256 x = clip[0], y = clip[1], w = clip[3];
    const __m256 negW = _mm256_sub_ps(_mm256_setzero_ps(), w);
    const __m256 nearPlane = _mm256_cmp_ps(w, _mm256_set1_ps(fc.nearM), _CMP_LT_OQ);
    __m256i oc = _mm256_or_si256(_mm256_or_si256(bit(_mm256_cmp_ps(x, negW, _CMP_LT_OQ), kOutLeft),
                                                 bit(_mm256_cmp_ps(x, w, _CMP_GT_OQ), kOutRight)),
                                 _mm256_or_si256(bit(_mm256_cmp_ps(y, negW, _CMP_LT_OQ), kOutBottom),
                                                 bit(_mm256_cmp_ps(y, w, _CMP_GT_OQ), kOutTop)));
    const __m256 guard = _mm256_or_ps(
        _mm256_or_ps(_mm256_cmp_ps(x, _mm256_mul_ps(_mm256_set1_ps(fc.gxLo), w), _CMP_LT_OQ),
                     _mm256_cmp_ps(x, _mm256_mul_ps(_mm256_set1_ps(fc.gxHi), w), _CMP_GT_OQ)),
        _mm256_or_ps(_mm256_cmp_ps(y, _mm256_mul_ps(_mm256_set1_ps(fc.gyLo), w), _CMP_LT_OQ),
                     _mm256_cmp_ps(y, _mm256_mul_ps(_mm256_set1_ps(fc.gyHi), w), _CMP_GT_OQ)));
    const __m256 nan = _mm256_or_ps(_mm256_or_ps(_mm256_cmp_ps(w, w, _CMP_UNORD_Q), _mm256_cmp_ps(x, x, _CMP_UNORD_Q)),
                                    _mm256_cmp_ps(y, y, _CMP_UNORD_Q));
    const __m256 behind = _mm256_or_ps(nearPlane, nan);
    const __m256 guardOnly = _mm256_andnot_ps(nearPlane, guard);
    oc = _mm256_or_si256(oc, _mm256_or_si256(bit(behind, kOutNear), bit(guardOnly, kOutGuard)));
    const __m256 snapped = _mm256_andnot_ps(_mm256_or_ps(behind, guardOnly),
                                            _mm256_castsi256_ps(_mm256_set1_epi32(-1)));
    const __m256 invW = _mm256_and_ps(_mm256_div_ps(oneF, w), snapped);
    // screenFromNdc: (ndc x + 1) / 2 * width, (1 - ndc y) / 2 * height, then 256 per px.
    const __m256 halfF = _mm256_set1_ps(0.5f), sub = _mm256_set1_ps(static_cast<float>(kSubpixelOne));
    const __m256 sx = _mm256_mul_ps(_mm256_mul_ps(_mm256_mul_ps(_mm256_add_ps(_mm256_mul_ps(x, invW), oneF), halfF),
                                                  _mm256_set1_ps(static_cast<float>(fc.width))),
                                    sub);
    const __m256 sy = _mm256_mul_ps(_mm256_mul_ps(_mm256_mul_ps(_mm256_sub_ps(oneF, _mm256_mul_ps(y, invW)), halfF),
                                                  _mm256_set1_ps(static_cast<float>(fc.height))),
                                    sub);
    const __m256i snapMask = _mm256_castps_si256(snapped);
    const __m256 X = _mm256_castsi256_ps(_mm256_and_si256(_mm256_cvtps_epi32(sx), snapMask));
    const __m256 Y = _mm256_castsi256_ps(_mm256_and_si256(_mm256_cvtps_epi32(sy), snapMask));
    const __m256 rows[8] = {clip[0], clip[1], clip[2], clip[3], X, Y, invW, _mm256_castsi256_ps(oc)};
    storeTransposed(rows, out);
}

__attribute__((target("avx2,popcnt"))) std::uint32_t lightTexAttributes8(const glm::mat3* texFromObject, int lightCount,
                                                                         const TexMapping& map,
                                                                         const glm::vec3* normals,
                                                                         const std::uint32_t* vertex,
                                                                         const std::uint32_t* slot, float* attrs) {
    alignas(32) float n[3][8];
    for (int k = 0; k < 8; ++k) {
        const glm::vec3& q = normals[vertex[k]];
        n[0][k] = q.x;
        n[1][k] = q.y;
        n[2][k] = q.z;
    }
    const __m256 nx = _mm256_load_ps(n[0]), ny = _mm256_load_ps(n[1]), nz = _mm256_load_ps(n[2]);
    const __m256 zero = _mm256_setzero_ps(), oneF = _mm256_set1_ps(1.0f);
    // glm::dot: (x x + y y) + z z.
    const __m256 n2 = _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(nx, nx), _mm256_mul_ps(ny, ny)), _mm256_mul_ps(nz, nz));
    const __m256 good = _mm256_and_ps(_mm256_cmp_ps(n2, zero, _CMP_GT_OQ),
                                      _mm256_cmp_ps(n2, _mm256_set1_ps(std::numeric_limits<float>::max()), _CMP_LE_OQ));
    const std::uint32_t bad = ~static_cast<std::uint32_t>(_mm256_movemask_ps(good)) & 0xffu;
    const __m256 scale = _mm256_set1_ps(map.scale), offset = _mm256_set1_ps(map.offset);
    for (int l = 0; l < lightCount; ++l) {
        const glm::mat3& m = texFromObject[l];
        __m256 t[3];
        for (int r = 0; r < 3; ++r) {
            // glm's mat3 * vec3: (m[0][r] x + m[1][r] y) + m[2][r] z.
            t[r] = _mm256_add_ps(
                _mm256_add_ps(_mm256_mul_ps(_mm256_set1_ps(m[0][r]), nx), _mm256_mul_ps(_mm256_set1_ps(m[1][r]), ny)),
                _mm256_mul_ps(_mm256_set1_ps(m[2][r]), nz));
        }
        const __m256 len = _mm256_sqrt_ps(_mm256_add_ps(
            _mm256_add_ps(_mm256_mul_ps(t[0], t[0]), _mm256_mul_ps(t[1], t[1])), _mm256_mul_ps(t[2], t[2])));
        const __m256 some = _mm256_cmp_ps(len, zero, _CMP_GT_OQ);
        const __m256 ux = _mm256_and_ps(_mm256_div_ps(t[0], len), some);
        const __m256 uy = _mm256_and_ps(_mm256_div_ps(t[1], len), some);
        const __m256 uz = _mm256_blendv_ps(oneF, _mm256_div_ps(t[2], len), some);
        const __m256 backSide = _mm256_cmp_ps(uz, zero, _CMP_LT_OQ);
        const __m256 r = _mm256_sqrt_ps(_mm256_add_ps(_mm256_mul_ps(ux, ux), _mm256_mul_ps(uy, uy)));
        const __m256 onRim = _mm256_cmp_ps(r, zero, _CMP_GT_OQ);
        const __m256 rimX = _mm256_blendv_ps(oneF, _mm256_div_ps(ux, r), onRim);
        const __m256 rimY = _mm256_and_ps(_mm256_div_ps(uy, r), onRim);
        const __m256 x = _mm256_blendv_ps(ux, rimX, backSide), y = _mm256_blendv_ps(uy, rimY, backSide);
        alignas(32) float ox[8], oy[8];
        _mm256_store_ps(ox, _mm256_add_ps(_mm256_mul_ps(x, scale), offset));
        _mm256_store_ps(oy, _mm256_add_ps(_mm256_mul_ps(y, scale), offset));
        for (int k = 0; k < 8; ++k) {
            if ((bad >> k) & 1u) continue;
            float* a = attrs + static_cast<std::size_t>(slot[k]) * kMaxAttrs + 2 * l;
            a[0] = ox[k];
            a[1] = oy[k];
        }
    }
    return bad;
}

static bool chooseBatch() {
    const char* force = std::getenv("SKYLIT_GEOMETRY");
    if (force && std::strcmp(force, "scalar") == 0) return false;
    return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("popcnt");
}

bool batchAvailable() {
    static const bool available = chooseBatch();
    return available;
}

#else

bool batchAvailable() {
    return false;
}
void cullBatch8(const PostVertex*, const std::uint32_t*, const CullParams&, CullBatch& out) {
    out = CullBatch{};
}
void transformBatch8(const FrameConstants&, const glm::mat4&, const glm::vec3*, PostVertex*) {}
std::size_t cullRange(const PostVertex*, const std::uint32_t*, std::size_t, const CullParams&, std::uint32_t*,
                      std::uint32_t*, std::uint32_t&) {
    return 0;
}
std::uint32_t lightTexAttributes8(const glm::mat3*, int, const TexMapping&, const glm::vec3*, const std::uint32_t*,
                                  const std::uint32_t*, float*) {
    return 0xffu;
}

#endif

}  // namespace skylit::render::detail
