// The per-pixel loops of every mode, included once per instruction set by raster.cpp
// (baseline x86-64) and raster_avx2.cpp (x86-64-v3), inside namespace SKYLIT_RASTER_NS. One template holds the coverage walk, depth test and
// attribute planes; the shading of each mode is a small functor, so all modes share one
// geometry path and their images differ only in shading.
//
// Rows are walked as exact spans: per edge, the first (or last) covered pixel centre is
// tracked from row to row with exact int64 edge evaluations, so no pixel outside the span
// is visited. Spans are shaded 8 pixels at a time with GCC vector extensions (one AVX2
// register, or two SSE registers on a baseline x86-64 build); every lane does the same
// IEEE operations a scalar loop would, so results do not depend on the vector width.

// Included by raster.cpp and raster_avx2.cpp only; not a header of its own.
#include <algorithm>
#include <cmath>
#include <cstring>

#include <immintrin.h>

#include "fill_rule.h"
#include "render/shading.h"

namespace skylit::render::detail::SKYLIT_RASTER_NS {

namespace {

constexpr int kLanes = 8;
typedef float vf __attribute__((vector_size(kLanes * 4)));
typedef std::int32_t vi __attribute__((vector_size(kLanes * 4)));
typedef std::uint32_t vu __attribute__((vector_size(kLanes * 4)));
const vi kLaneIndexConst = {0, 1, 2, 3, 4, 5, 6, 7};

inline vf splat(float x) { return vf{} + x; }
inline vf vmax(vf a, vf b) { return a > b ? a : b; }
inline vf vmin(vf a, vf b) { return a < b ? a : b; }
inline vf vsqrt(vf a) {
#if defined(__AVX2__)
    __m256 r;
    std::memcpy(&r, &a, sizeof r);
    r = _mm256_sqrt_ps(r);
    std::memcpy(&a, &r, sizeof r);
#else
    __m128 lo, hi;
    std::memcpy(&lo, &a, 16);
    std::memcpy(&hi, reinterpret_cast<const char*>(&a) + 16, 16);
    lo = _mm_sqrt_ps(lo);
    hi = _mm_sqrt_ps(hi);
    std::memcpy(&a, &lo, 16);
    std::memcpy(reinterpret_cast<char*>(&a) + 16, &hi, 16);
#endif
    return a;  // IEEE sqrt, correctly rounded in both builds
}
const vf kLaneOffsets = {0.5f, 1.5f, 2.5f, 3.5f, 4.5f, 5.5f, 6.5f, 7.5f};

// One bit per lane of a comparison mask (lane i -> bit i).
inline unsigned laneBits(vi m) {
#if defined(__AVX2__)
    return static_cast<unsigned>(_mm256_movemask_ps(_mm256_castsi256_ps(reinterpret_cast<__m256i>(m))));
#else
    __m128 lo, hi;
    std::memcpy(&lo, &m, 16);
    std::memcpy(&hi, reinterpret_cast<const char*>(&m) + 16, 16);
    return static_cast<unsigned>(_mm_movemask_ps(lo)) | (static_cast<unsigned>(_mm_movemask_ps(hi)) << 4);
#endif
}

template <class V, class T>
inline V loadFull(const T* p) {
    V v;
    std::memcpy(&v, p, sizeof v);
    return v;
}
template <class V, class T>
inline void storeFull(T* p, V v) {
    std::memcpy(p, &v, sizeof v);
}

// Loads and stores of the first n < 8 lanes; lanes past n are never touched in memory
// (they may belong to a neighbouring tile that another thread is writing).
template <class V, class T>
inline V loadPartial(const T* p, int n) {
    V v{};
#if defined(__AVX2__)
    const vi mask = kLaneIndexConst < n;
    __m256 r = _mm256_maskload_ps(reinterpret_cast<const float*>(p), reinterpret_cast<__m256i>(mask));
    std::memcpy(&v, &r, sizeof v);
#else
    for (int i = 0; i < n; ++i) v[i] = p[i];
#endif
    return v;
}
template <class V, class T>
inline void storePartial(T* p, V v, vi keep, int n) {
#if defined(__AVX2__)
    const vi mask = keep & (kLaneIndexConst < n);
    __m256 r;
    std::memcpy(&r, &v, sizeof r);
    _mm256_maskstore_ps(reinterpret_cast<float*>(p), reinterpret_cast<__m256i>(mask), r);
#else
    for (int i = 0; i < n; ++i)
        if (keep[i]) p[i] = v[i];
#endif
}


// Linear [0,1] RGB to RGBA8 exactly as packRgba8 does, per lane.
inline vu packRgba8v(vf r, vf g, vf b) {
    auto q = [](vf v) {
        v = vmin(vmax(v, splat(0.0f)), splat(1.0f));
        return __builtin_convertvector(v * 255.0f + 0.5f, vu);
    };
    return q(r) | (q(g) << 8) | (q(b) << 16) | 0xFF000000u;
}

struct Plane {
    float a0, dx, dy;  // value at pixel-space origin, and steps per pixel
};

// Shading functors: packed colours for 8 pixels from their interpolated attributes.
struct ShadeFlat {
    std::uint32_t packed;
    vu operator()(const vf*, vf*) const { return vu{} + packed; }
};

struct ShadeGouraud {
    vu operator()(const vf* a, vf*) const { return packRgba8v(a[0], a[1], a[2]); }
};

// x^s per lane with the exponent uniform across lanes, as powLobe.
inline vf powLobeV(vf x, float s) {
    const float r = std::nearbyint(s);
    if (r == s && s >= 1.0f && s <= 1024.0f) {
        unsigned e = static_cast<unsigned>(r);
        vf result = splat(1.0f), base = x;
        while (e) {
            if (e & 1u) result *= base;
            base *= base;
            e >>= 1u;
        }
        return result;
    }
    vf out = x;
    for (int i = 0; i < kLanes; ++i) out[i] = std::pow(x[i], s);
    return out;
}

// Per-pixel Blinn-Phong with the normalised interpolated normal and per-pixel V: the same
// operations as blinnPhong() in shading.h, lane by lane (the tests compare the two).
struct ShadePhong {
    const ObjectShading* sh;
    vu operator()(const vf* a, vf* specOut) const {
        // Normalised as glm::normalize does, v * (1 / sqrt(v.v)).
        const vf nInv = 1.0f / vsqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
        const vf nx = a[0] * nInv, ny = a[1] * nInv, nz = a[2] * nInv;
        const vf pInv = -1.0f / vsqrt(a[3] * a[3] + a[4] * a[4] + a[5] * a[5]);
        const vf vx = a[3] * pInv, vy = a[4] * pInv, vz = a[5] * pInv;
        vf dr = splat(sh->ambientTerm), dg = dr, db = dr;
        vf sr = splat(0.0f), sg = sr, sb = sr;
        for (int l = 0; l < sh->lightCount; ++l) {
            const glm::vec3 L = sh->towardLight[l], ic = sh->lightColour[l];
            const vf ndl = vmax(nx * L.x + ny * L.y + nz * L.z, splat(0.0f)) * sh->kd;
            dr += ndl * ic.r;
            dg += ndl * ic.g;
            db += ndl * ic.b;
            const vf hx = vx + L.x, hy = vy + L.y, hz = vz + L.z;
            const vf hl = vsqrt(hx * hx + hy * hy + hz * hz);
            // halfVector(): fade below kHalfVectorFade, zero (and no NaN) at |L+V| = 0.
            const vf weight = hl < kHalfVectorFade ? hl / kHalfVectorFade : splat(1.0f);
            const vf safe = hl > 0.0f ? hl : splat(1.0f);
            const vf ndh = vmax((nx * hx + ny * hy + nz * hz) / safe, splat(0.0f));
            const vf s = (hl > 0.0f ? splat(sh->ks) * weight : splat(0.0f)) * powLobeV(ndh, sh->shininess);
            if (l == 0 && specOut) *specOut = s;
            sr += s * ic.r;
            sg += s * ic.g;
            sb += s * ic.b;
        }
        const glm::vec3 c = sh->colour;
        return packRgba8v(dr * c.r + sr, dg * c.g + sg, db * c.b + sb);
    }
};

// Texel index for texture coordinates (u, v) as transformVertices wrote them.
template <TextureLayout L>
inline vi texIndex(vf u, vf v, int m, int side) {
    if constexpr (L == TextureLayout::Full) {
        const vf hi = splat(static_cast<float>(m - 1));
        const vi i = __builtin_convertvector(vmin(vmax(u, splat(0.0f)), hi), vi);
        const vi j = __builtin_convertvector(vmin(vmax(v, splat(0.0f)), hi), vi);
        return j * m + i;
    } else if constexpr (L == TextureLayout::Quadrant) {
        const float o = (m & 1) ? 0.5f : 0.0f;
        const vf hi = splat(static_cast<float>(side - 1));
        const vf au = u < 0.0f ? -u : u, av = v < 0.0f ? -v : v;
        const vi i = __builtin_convertvector(vmin(au + o, hi), vi);
        const vi j = __builtin_convertvector(vmin(av + o, hi), vi);
        return j * side + i;
    } else {
        return __builtin_convertvector(vmin(u * u + v * v, splat(static_cast<float>(side))), vi);
    }
}

template <TextureFormat F>
inline vf texFetch(const void* table, vi k) {
    vf r = vf{};
    if constexpr (F == TextureFormat::F32) {
        const float* t = static_cast<const float*>(table);
#if defined(__AVX2__)
        const __m256 g = _mm256_i32gather_ps(t, reinterpret_cast<__m256i>(k), 4);
        std::memcpy(&r, &g, sizeof r);
#else
        for (int i = 0; i < kLanes; ++i) r[i] = t[k[i]];
#endif
    } else {
        const std::uint8_t* t = static_cast<const std::uint8_t*>(table);
        for (int i = 0; i < kLanes; ++i) r[i] = static_cast<float>(t[k[i]]);
        r *= 1.0f / 255.0f;
    }
    return r;
}

// The paper, faithful: t = kd*(n.H) + ks*(n.H)^s from the texture; per light, the light's
// colour where t reaches the highlight threshold, else the surface colour scaled by t with
// the ambient level as a floor (for one light: C * max(t, ka)); lights add.
template <TextureLayout L, TextureFormat F>
struct ShadeLightTex {
    const ObjectShading* sh;
    const void* diff;
    const void* spec;
    int m, side;
    vu operator()(const vf* a, vf*) const {
        const glm::vec3 c = sh->colour;
        vf r = splat(c.r * sh->ambientTerm), g = splat(c.g * sh->ambientTerm), b = splat(c.b * sh->ambientTerm);
        for (int l = 0; l < sh->lightCount; ++l) {
            const vi k = texIndex<L>(a[2 * l], a[2 * l + 1], m, side);
            const vf t = texFetch<F>(diff, k) * sh->kd + texFetch<F>(spec, k) * sh->specWeight[l];
            const vf body = vmax(t - sh->ambientTerm, splat(0.0f));
            const glm::vec3 lc = sh->lightColour[l];
            const auto hl = t >= sh->highlightThreshold;
            r += hl ? splat(lc.r) : body * (c.r * lc.r);
            g += hl ? splat(lc.g) : body * (c.g * lc.g);
            b += hl ? splat(lc.b) : body * (c.b * lc.b);
        }
        return packRgba8v(r, g, b);
    }
};

// The faithful mode through its palette (one light, radial layout): one lookup per pixel.
struct ShadeLightTexPalette {
    const std::uint32_t* palette;
    int side;
    vu operator()(const vf* a, vf*) const {
        const vi k = texIndex<TextureLayout::Radial>(a[0], a[1], 0, side);
        vu r;
#if defined(__AVX2__)
        const __m256i g = _mm256_i32gather_epi32(reinterpret_cast<const int*>(palette), reinterpret_cast<__m256i>(k), 4);
        std::memcpy(&r, &g, sizeof r);
#else
        r = vu{};
        for (int i = 0; i < kLanes; ++i) r[i] = palette[k[i]];
#endif
        return r;
    }
};

// The paper, corrected: diffuse exact per vertex (interpolated), specular from the texture.
template <TextureLayout L, TextureFormat F>
struct ShadeLightTexSplit {
    const ObjectShading* sh;
    const void* spec;
    int m, side;
    vu operator()(const vf* a, vf*) const {
        vf r = a[0], g = a[1], b = a[2];
        for (int l = 0; l < sh->lightCount; ++l) {
            const vi k = texIndex<L>(a[3 + 2 * l], a[4 + 2 * l], m, side);
            const vf s = texFetch<F>(spec, k) * sh->specWeight[l];
            const glm::vec3 lc = sh->lightColour[l];
            r += s * lc.r;
            g += s * lc.g;
            b += s * lc.b;
        }
        return packRgba8v(r, g, b);
    }
};

// The shared geometry path: setup, span walk, depth test, attribute evaluation. kAttrs is
// the mode's attribute count (for light-texture modes, with one light; more lights use
// kAttrs = kMaxAttrs and the functor reads only what it needs).
template <bool kPersp, int kAttrs, class Shade>
std::uint64_t rasterWith(const PostVertex* const vin[3], const float* const ain[3], const ObjectShading& sh, const TileRect& rect,
                         const RasterTarget& rt, const Shade& shade) {
    const PostVertex* v[3] = {vin[0], vin[1], vin[2]};
    const float* at[3] = {ain[0], ain[1], ain[2]};
    std::int64_t area = (std::int64_t{v[1]->X} - v[0]->X) * (std::int64_t{v[2]->Y} - v[0]->Y) -
                        (std::int64_t{v[2]->X} - v[0]->X) * (std::int64_t{v[1]->Y} - v[0]->Y);
    if (area == 0) return 0;
    if (area < 0) {  // make the interior positive (front faces arrive clockwise on screen)
        std::swap(v[1], v[2]);
        std::swap(at[1], at[2]);
        area = -area;
    }
    const std::int64_t X[3] = {v[0]->X, v[1]->X, v[2]->X};
    const std::int64_t Y[3] = {v[0]->Y, v[1]->Y, v[2]->Y};
    constexpr std::int64_t one = kSubpixelOne, half = kSubpixelOne / 2;

    // Edge k runs from vertex k to k+1: E = A*x + B*y + C at fixed-point pixel centres,
    // positive inside.
    std::int64_t A[3], B[3], C[3];
    for (int k = 0; k < 3; ++k) {
        const int k1 = (k + 1) % 3;
        const std::int64_t dx = X[k1] - X[k], dy = Y[k1] - Y[k];
        A[k] = -dy;
        B[k] = dx;
        C[k] = edgeConstant(X[k], Y[k], dx, dy);  // with the top-left rule (fill_rule.h)
    }

    const int minX = std::max<int>(rect.x0, static_cast<int>(firstCentreAtOrAfter(std::min({X[0], X[1], X[2]}))));
    const int maxX = std::min<int>(rect.x1 - 1, static_cast<int>(lastCentreAtOrBefore(std::max({X[0], X[1], X[2]}))));
    const int minY = std::max<int>(rect.y0, static_cast<int>(firstCentreAtOrAfter(std::min({Y[0], Y[1], Y[2]}))));
    const int maxY = std::min<int>(rect.y1 - 1, static_cast<int>(lastCentreAtOrBefore(std::max({Y[0], Y[1], Y[2]}))));
    if (minX > maxX || minY > maxY) return 0;

    // Attribute planes in pixel units, from the snapped positions.
    const float inv = 1.0f / static_cast<float>(one);
    const float x0 = static_cast<float>(X[0]) * inv, y0 = static_cast<float>(Y[0]) * inv;
    const float x10 = static_cast<float>(X[1] - X[0]) * inv, y10 = static_cast<float>(Y[1] - Y[0]) * inv;
    const float x20 = static_cast<float>(X[2] - X[0]) * inv, y20 = static_cast<float>(Y[2] - Y[0]) * inv;
    const float invDet = 1.0f / (x10 * y20 - x20 * y10);
    auto plane = [&](float a0, float a1, float a2) {
        const float d1 = a1 - a0, d2 = a2 - a0;
        Plane p;
        p.dx = (d1 * y20 - d2 * y10) * invDet;
        p.dy = (d2 * x10 - d1 * x20) * invDet;
        p.a0 = a0 - p.dx * x0 - p.dy * y0;
        return p;
    };
    const Plane pw = plane(v[0]->invW, v[1]->invW, v[2]->invW);
    Plane pa[kAttrs > 0 ? kAttrs : 1];
    for (int q = 0; q < kAttrs; ++q) {
        if constexpr (kPersp) {
            pa[q] = plane(at[0][q] * v[0]->invW, at[1][q] * v[1]->invW, at[2][q] * v[2]->invW);
        } else {
            pa[q] = plane(at[0][q], at[1][q], at[2][q]);
        }
    }

    // Per edge, the span bound it imposes: A > 0 gives a first pixel, A < 0 a last one,
    // A == 0 all or nothing. Each bound and its edge value are carried from row to row
    // with exact integer steps (B per row, A per pixel), so a row costs a few additions.
    std::int64_t bound[3], eb[3];
    const std::int64_t stepX[3] = {A[0] * one, A[1] * one, A[2] * one};
    const std::int64_t stepY[3] = {B[0] * one, B[1] * one, B[2] * one};
    for (int k = 0; k < 3; ++k) {
        bound[k] = A[k] > 0 ? minX : maxX;
        eb[k] = A[k] * (bound[k] * one + half) + B[k] * (std::int64_t{minY} * one + half) + C[k] - stepY[k];
    }

    std::uint64_t shaded = 0;
    const bool debugPlanes = rt.objectId || rt.coverage || rt.specular;
    vf attrs[kAttrs > 0 ? kAttrs : 1];
    vf specLanes = splat(0.0f);
    for (int y = minY; y <= maxY; ++y) {
        std::int64_t xs = minX, xe = maxX;
        bool empty = false;
        for (int k = 0; k < 3; ++k) {
            std::int64_t& b = bound[k];
            std::int64_t& e = eb[k];
            e += stepY[k];
            if (A[k] > 0) {  // E grows with x: the first x with E >= 0, or maxX + 1
                while (b <= maxX && e < 0) { ++b; e += stepX[k]; }
                while (b > minX && e - stepX[k] >= 0) { --b; e -= stepX[k]; }
                xs = std::max(xs, b);
            } else if (A[k] < 0) {  // E falls with x: the last x with E >= 0, or minX - 1
                while (b >= minX && e < 0) { --b; e -= stepX[k]; }
                while (b < maxX && e + stepX[k] >= 0) { ++b; e += stepX[k]; }
                xe = std::min(xe, b);
            } else if (e < 0) {
                empty = true;
            }
        }
        if (empty || xs > xe) continue;

        const float yc = static_cast<float>(y) + 0.5f;
        const std::size_t row = static_cast<std::size_t>(y) * rt.width;
        float* const depthRow = rt.depth + static_cast<std::size_t>(y - rt.depthY0) * rt.depthStride - rt.depthX0;
        const float wRow = pw.a0 + pw.dy * yc;
        float aRow[kAttrs > 0 ? kAttrs : 1];
        for (int q = 0; q < kAttrs; ++q) aRow[q] = pa[q].a0 + pa[q].dy * yc;
        for (std::int64_t x = xs; x <= xe; x += kLanes) {
            const int n = static_cast<int>(std::min<std::int64_t>(kLanes, xe - x + 1));
            const vf xc = splat(static_cast<float>(x)) + kLaneOffsets;
            const vf invW = wRow + pw.dx * xc;
            const vf z = invW * rt.nearM;
            const std::size_t idx = row + static_cast<std::size_t>(x);
            float* const d = depthRow + x;
            const vf old = n == kLanes ? loadFull<vf>(d) : loadPartial<vf>(d, n);
            vi pass = rt.depthTest ? (z > old) : (vi{} - 1);
            if (n < kLanes) pass &= kLaneIndexConst < n;
            const unsigned bits = laneBits(pass);
            if (!bits) continue;
            if constexpr (kPersp) {
                const vf w = 1.0f / invW;
                for (int q = 0; q < kAttrs; ++q) attrs[q] = (aRow[q] + pa[q].dx * xc) * w;
            } else {
                for (int q = 0; q < kAttrs; ++q) attrs[q] = aRow[q] + pa[q].dx * xc;
            }
            const vu colour = shade(attrs, rt.specular ? &specLanes : nullptr);
            if (n == kLanes) {
                const vu oldColour = loadFull<vu>(rt.colour + idx);
                storeFull(d, pass ? z : old);
                storeFull(rt.colour + idx, pass ? colour : oldColour);
            } else {
                storePartial(d, z, pass, n);
                storePartial(rt.colour + idx, colour, pass, n);
            }
            shaded += static_cast<unsigned>(__builtin_popcount(bits));
            if (debugPlanes) {
                for (int i = 0; i < n; ++i) {
                    if (!pass[i]) continue;
                    if (rt.objectId) rt.objectId[idx + i] = sh.id;
                    if (rt.coverage && rt.coverage[idx + i] < 255) ++rt.coverage[idx + i];
                    if (rt.specular) rt.specular[idx + i] = specLanes[i];
                }
            }
        }
    }
    return shaded;
}

template <bool kPersp, TextureLayout L, TextureFormat F>
std::uint64_t rasterTextured(const PostVertex* const v[3], const float* const a[3], const ObjectShading& sh, const TileRect& rect,
                             const RasterTarget& rt) {
    const LightTexture& tex = *sh.texture;
    const bool f32 = F == TextureFormat::F32;
    const void* diff = f32 ? static_cast<const void*>(tex.diffuseF32()) : tex.diffuseU8();
    const void* spec = f32 ? static_cast<const void*>(tex.specularF32()) : tex.specularU8();
    const int m = tex.desc().size, side = tex.side();
    const bool one = sh.lightCount <= 1;
    if (sh.mode == ShadingMode::LightTex) {
        if constexpr (L == TextureLayout::Radial) {
            if (sh.palette) return rasterWith<kPersp, 2>(v, a, sh, rect, rt, ShadeLightTexPalette{sh.palette, side});
        }
        const ShadeLightTex<L, F> s{&sh, diff, spec, m, side};
        return one ? rasterWith<kPersp, 2>(v, a, sh, rect, rt, s) : rasterWith<kPersp, kMaxAttrs>(v, a, sh, rect, rt, s);
    }
    const ShadeLightTexSplit<L, F> s{&sh, spec, m, side};
    return one ? rasterWith<kPersp, 5>(v, a, sh, rect, rt, s) : rasterWith<kPersp, kMaxAttrs>(v, a, sh, rect, rt, s);
}

template <bool kPersp>
std::uint64_t rasterMode(const PostVertex* const v[3], const float* const a[3], const ObjectShading& sh, std::uint32_t flatColour,
                         const TileRect& rect, const RasterTarget& rt) {
    switch (sh.mode) {
        case ShadingMode::Flat: return rasterWith<kPersp, 0>(v, a, sh, rect, rt, ShadeFlat{flatColour});
        case ShadingMode::Gouraud: return rasterWith<kPersp, 3>(v, a, sh, rect, rt, ShadeGouraud{});
        case ShadingMode::Phong: return rasterWith<true, 6>(v, a, sh, rect, rt, ShadePhong{&sh});
        case ShadingMode::LightTex:
        case ShadingMode::LightTexSplit: break;
    }
    const LightTextureDesc& d = sh.texture->desc();
    const bool f32 = d.format == TextureFormat::F32;
    switch (d.layout) {
        case TextureLayout::Full:
            return f32 ? rasterTextured<kPersp, TextureLayout::Full, TextureFormat::F32>(v, a, sh, rect, rt)
                       : rasterTextured<kPersp, TextureLayout::Full, TextureFormat::U8>(v, a, sh, rect, rt);
        case TextureLayout::Quadrant:
            return f32 ? rasterTextured<kPersp, TextureLayout::Quadrant, TextureFormat::F32>(v, a, sh, rect, rt)
                       : rasterTextured<kPersp, TextureLayout::Quadrant, TextureFormat::U8>(v, a, sh, rect, rt);
        case TextureLayout::Radial:
            return f32 ? rasterTextured<kPersp, TextureLayout::Radial, TextureFormat::F32>(v, a, sh, rect, rt)
                       : rasterTextured<kPersp, TextureLayout::Radial, TextureFormat::U8>(v, a, sh, rect, rt);
    }
    return 0;
}

}  // namespace

std::uint64_t rasterTriangleKernel(const PostVertex* const v[3], const float* const a[3], const ObjectShading& sh, std::uint32_t flatColour,
                                   Interp interp, const TileRect& rect, const RasterTarget& rt) {
    return interp == Interp::Perspective ? rasterMode<true>(v, a, sh, flatColour, rect, rt)
                                         : rasterMode<false>(v, a, sh, flatColour, rect, rt);
}

}  // namespace skylit::render::detail::SKYLIT_RASTER_NS
