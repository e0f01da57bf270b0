// The background pass (background.h): sky from the frame's table, the sun's disc, the
// ground sphere with its textures and haze, and the ground's depth.
#include "background.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include <glm/geometric.hpp>

#include "base/check.h"
#include "render/limits.h"
#include "render/shading.h"

namespace skylit::render::detail {

namespace {

constexpr double kPi = 3.14159265358979323846;

// A 32-bit integer hash (the "lowbias32" finalizer): the textures' only source of variety.
std::uint32_t hash32(std::uint32_t x) {
    x ^= x >> 16;
    x *= 0x7feb352du;
    x ^= x >> 15;
    x *= 0x846ca68bu;
    x ^= x >> 16;
    return x;
}
float unitHash(std::uint32_t a, std::uint32_t b, std::uint32_t seed) {
    return static_cast<float>(hash32(a * 0x9E3779B9u ^ hash32(b + seed)) >> 8) * (1.0f / 16777216.0f);
}

// Smooth value noise of period `cells` over a size x size grid, in [0, 1].
float valueNoise(int x, int y, int size, int cells, std::uint32_t seed) {
    const float cx = static_cast<float>(x) * static_cast<float>(cells) / static_cast<float>(size);
    const float cy = static_cast<float>(y) * static_cast<float>(cells) / static_cast<float>(size);
    const int ix = static_cast<int>(cx), iy = static_cast<int>(cy);
    float fx = cx - static_cast<float>(ix), fy = cy - static_cast<float>(iy);
    fx = fx * fx * (3.0f - 2.0f * fx);
    fy = fy * fy * (3.0f - 2.0f * fy);
    auto at = [&](int i, int j) {
        return unitHash(static_cast<std::uint32_t>(i % cells), static_cast<std::uint32_t>(j % cells), seed);
    };
    const float a = at(ix, iy) + (at(ix + 1, iy) - at(ix, iy)) * fx;
    const float b = at(ix, iy + 1) + (at(ix + 1, iy + 1) - at(ix, iy + 1)) * fx;
    return a + (b - a) * fy;
}

void buildMips(MipTexture& t) {
    for (int s = t.size; s > 1; s /= 2) {
        const std::vector<float>& src = t.levels.back();
        const int n = s / 2, c = t.channels;
        std::vector<float> dst(static_cast<std::size_t>(n) * n * c);
        for (int y = 0; y < n; ++y)
            for (int x = 0; x < n; ++x)
                for (int k = 0; k < c; ++k) {
                    auto at = [&](int xx, int yy) {
                        return src[(static_cast<std::size_t>(yy) * s + static_cast<std::size_t>(xx)) * c + k];
                    };
                    dst[(static_cast<std::size_t>(y) * n + x) * c + k] =
                        0.25f *
                        (at(2 * x, 2 * y) + at(2 * x + 1, 2 * y) + at(2 * x, 2 * y + 1) + at(2 * x + 1, 2 * y + 1));
                }
        t.levels.push_back(std::move(dst));
    }
}

GroundTextures makeGroundTextures() {
    GroundTextures g;
    // Fields: 512 x 512 texels of 16 m. Each 32-texel cell (512 m) is split into 1-4 strips
    // along x or y, each a field of its own brightness and crop (hue mix); low-frequency
    // noise darkens some areas (woods) and a thin darker line marks each field's edge.
    {
        MipTexture& t = g.fields;
        t.size = 512;
        t.channels = 3;
        t.texelM = 16.0f;
        std::vector<float> l0(static_cast<std::size_t>(t.size) * t.size * 3);
        const float crop[3] = {1.18f, 1.06f, 0.62f};  // ripe crops against the ground's own colour
        constexpr int kCell = 32;
        for (int y = 0; y < t.size; ++y)
            for (int x = 0; x < t.size; ++x) {
                const auto cx = static_cast<std::uint32_t>(x / kCell), cy = static_cast<std::uint32_t>(y / kCell);
                const int strips = 1 + static_cast<int>(unitHash(cx, cy, 11u) * 4.0f);
                const bool alongX = unitHash(cx, cy, 12u) < 0.5f;
                const int local = alongX ? (x % kCell) : (y % kCell);
                const int strip = local * strips / kCell;
                const int edge = (local * strips) % kCell;
                const auto s = static_cast<std::uint32_t>(strip);
                float b = 0.78f + 0.40f * unitHash(cx * 7u + s, cy, 13u);
                const float hue = unitHash(cx * 7u + s, cy, 14u) < 0.35f ? 1.0f : 0.0f;
                const float woods = valueNoise(x, y, t.size, 16, 15u);
                if (woods > 0.68f) b *= 0.62f;
                if (edge < strips || (x % kCell) == 0 || (y % kCell) == 0) b *= 0.8f;
                const std::size_t i = (static_cast<std::size_t>(y) * t.size + x) * 3;
                const bool ripe = woods <= 0.68f && hue > 0.5f;
                for (int k = 0; k < 3; ++k) l0[i + static_cast<std::size_t>(k)] = b * (ripe ? crop[k] : 1.0f);
            }
        t.levels.push_back(std::move(l0));
        buildMips(t);
        t.finish();
    }
    // Detail: 256 x 256 texels of 1 m, two octaves of value noise, brightness 0.8-1.2.
    {
        MipTexture& t = g.detail;
        t.size = 256;
        t.channels = 1;
        t.texelM = 1.0f;
        std::vector<float> l0(static_cast<std::size_t>(t.size) * t.size);
        for (int y = 0; y < t.size; ++y)
            for (int x = 0; x < t.size; ++x) {
                const float n = 0.6f * valueNoise(x, y, t.size, 32, 21u) + 0.4f * valueNoise(x, y, t.size, 128, 22u);
                l0[static_cast<std::size_t>(y) * t.size + x] = 0.8f + 0.4f * n;
            }
        t.levels.push_back(std::move(l0));
        buildMips(t);
        t.finish();
        g.detailMean = t.levels.back()[0];
    }
    return g;
}

}  // namespace

namespace {
// log2 for normal positive floats to within 0.0014 (a least-squares cubic in the mantissa): enough for a
// mip level (the blend between two levels moves by that much), and the same bits on every
// machine, which a library log2f is not bound to give.
inline float fastLog2(float x) {
    std::uint32_t bits;
    std::memcpy(&bits, &x, sizeof bits);
    const auto e = static_cast<float>(static_cast<int>((bits >> 23) & 0xFFu) - 127);
    bits = (bits & 0x007FFFFFu) | 0x3F800000u;
    float m;
    std::memcpy(&m, &bits, sizeof m);  // [1, 2)
    const float p = -2.1338866f + m * (3.0108510f + m * (-1.0295584f + m * 0.15392465f));
    return e + p;
}

// floor for |x| < 2^31, without the library call that std::floor is at baseline x86-64
// (roundss needs SSE4.1).
inline int floorToInt(float x) {
    const int i = static_cast<int>(x);
    return i - (x < static_cast<float>(i) ? 1 : 0);
}

// exp(x) for x in [-87, 0] to within 1e-6 relative (2^(x log2 e): the exponent's integer
// part into the float's exponent bits, a degree-5 polynomial for the fraction), and the
// same bits on every machine; the haze's transmittance.
inline float fastExp(float x) {
    x = std::max(x, -87.0f);
    const float y = x * 1.44269504f;
    const int fi = floorToInt(y);
    const float f = y - static_cast<float>(fi);  // [0, 1)
    // 2^f on [0, 1): a least-squares quintic in relative error (1.7e-7 in exact arithmetic).
    const float p = 0.99999983f +
                    f * (0.69315473f + f * (0.24014653f + f * (0.05583590f + f * (0.00898730f + f * 0.00187537f))));
    const auto bits = static_cast<std::uint32_t>(fi + 127) << 23;
    float scale;
    std::memcpy(&scale, &bits, sizeof scale);
    return p * scale;
}

#if defined(__SSE2__)
// fastExp on four lanes: the same float operations in the same order, so the same bits.
inline __m128 fastExp4(__m128 x) {
    x = _mm_max_ps(x, _mm_set1_ps(-87.0f));
    const __m128 y = _mm_mul_ps(x, _mm_set1_ps(1.44269504f));
    __m128i fi = _mm_cvttps_epi32(y);
    // floorToInt: one less where truncation rounded up (negative non-integers).
    fi = _mm_add_epi32(fi, _mm_castps_si128(_mm_cmplt_ps(y, _mm_cvtepi32_ps(fi))));
    const __m128 f = _mm_sub_ps(y, _mm_cvtepi32_ps(fi));
    __m128 p = _mm_set1_ps(0.00187537f);
    p = _mm_add_ps(_mm_set1_ps(0.00898730f), _mm_mul_ps(f, p));
    p = _mm_add_ps(_mm_set1_ps(0.05583590f), _mm_mul_ps(f, p));
    p = _mm_add_ps(_mm_set1_ps(0.24014653f), _mm_mul_ps(f, p));
    p = _mm_add_ps(_mm_set1_ps(0.69315473f), _mm_mul_ps(f, p));
    p = _mm_add_ps(_mm_set1_ps(0.99999983f), _mm_mul_ps(f, p));
    const __m128 scale = _mm_castsi128_ps(_mm_slli_epi32(_mm_add_epi32(fi, _mm_set1_epi32(127)), 23));
    return _mm_mul_ps(p, scale);
}
#endif

// The four texels about (xM, yM) metres in one level and the weights between them.
struct Taps {
    std::size_t i00, i10, i01, i11;  // texel indices (times channels for the address)
    float wu, wv;
};
inline Taps tapsAt(const MipTexture& t, int level, float xM, float yM) {
    const int s = t.size >> level;
    const float scale = t.invTexelM / static_cast<float>(1 << level);
    const float u = xM * scale - 0.5f, v = yM * scale - 0.5f;
    const int fu = floorToInt(u), fv = floorToInt(v);
    // Wrap in integers: the period is a power of two in texels.
    const int mask = s - 1;
    const auto iu = static_cast<std::size_t>(fu & mask), iv = static_cast<std::size_t>(fv & mask);
    const auto iu1 = static_cast<std::size_t>((fu + 1) & mask), iv1 = static_cast<std::size_t>((fv + 1) & mask);
    const auto stride = static_cast<std::size_t>(s);
    return {iv * stride + iu,   iv * stride + iu1,          iv1 * stride + iu,
            iv1 * stride + iu1, u - static_cast<float>(fu), v - static_cast<float>(fv)};
}

template <int C>
inline void bilinearAt(const MipTexture& t, int level, float xM, float yM, float* dst) {
    const Taps a = tapsAt(t, level, xM, yM);
    const float* p = t.levels[static_cast<std::size_t>(level)].data();
    const float *p00 = p + a.i00 * C, *p10 = p + a.i10 * C, *p01 = p + a.i01 * C, *p11 = p + a.i11 * C;
    for (int k = 0; k < C; ++k) {
        const float r0 = p00[k] + (p10[k] - p00[k]) * a.wu;
        const float r1 = p01[k] + (p11[k] - p01[k]) * a.wu;
        dst[k] = r0 + (r1 - r0) * a.wv;
    }
}

// The level about log2(footprint / texel) and the weight of the next one.
inline void lodOf(const MipTexture& t, float log2FootprintM, int& top, int& l0, float& wl) {
    top = static_cast<int>(t.levels.size()) - 1;
    const float lod = std::clamp(log2FootprintM - t.log2TexelM, 0.0f, static_cast<float>(top));
    l0 = std::min(static_cast<int>(lod), top);
    wl = lod - static_cast<float>(l0);
}

template <int C>
inline void trilinear(const MipTexture& t, float xM, float yM, float log2FootprintM, float* out) {
    int top = 0, l0 = 0;
    float wl = 0.0f;
    lodOf(t, log2FootprintM, top, l0, wl);
    bilinearAt<C>(t, l0, xM, yM, out);
    if (wl > 0.0f && l0 < top) {
        float b[C];
        bilinearAt<C>(t, l0 + 1, xM, yM, b);
        for (int k = 0; k < C; ++k) out[k] = out[k] + (b[k] - out[k]) * wl;
    }
}

#if defined(__SSE2__)
// bilinearAt<3> and trilinear<3> on the padded levels: the same float operations on each
// channel, the three channels in one register, so the same bits (lane 3 is 0).
inline __m128 bilinearPadded(const MipTexture& t, int level, float xM, float yM) {
    const Taps a = tapsAt(t, level, xM, yM);
    const float* p = t.padded[static_cast<std::size_t>(level)].data();
    const __m128 p00 = _mm_loadu_ps(p + a.i00 * 4), p10 = _mm_loadu_ps(p + a.i10 * 4);
    const __m128 p01 = _mm_loadu_ps(p + a.i01 * 4), p11 = _mm_loadu_ps(p + a.i11 * 4);
    const __m128 wu = _mm_set1_ps(a.wu);
    const __m128 r0 = _mm_add_ps(p00, _mm_mul_ps(_mm_sub_ps(p10, p00), wu));
    const __m128 r1 = _mm_add_ps(p01, _mm_mul_ps(_mm_sub_ps(p11, p01), wu));
    return _mm_add_ps(r0, _mm_mul_ps(_mm_sub_ps(r1, r0), _mm_set1_ps(a.wv)));
}
// bilinearAt<1> on the 1-channel padded level: one load for the four taps, the same float
// operations (r0 and r1 in two lanes, then the blend between them), so the same bits.
inline float bilinearQuad(const MipTexture& t, int level, float xM, float yM) {
    const Taps a = tapsAt(t, level, xM, yM);
    const __m128 q = _mm_loadu_ps(t.padded[static_cast<std::size_t>(level)].data() + a.i00 * 4);  // 00 10 01 11
    const __m128 left = _mm_shuffle_ps(q, q, _MM_SHUFFLE(2, 0, 2, 0)),
                 right = _mm_shuffle_ps(q, q, _MM_SHUFFLE(3, 1, 3, 1));
    const __m128 r = _mm_add_ps(left, _mm_mul_ps(_mm_sub_ps(right, left), _mm_set1_ps(a.wu)));  // r0 r1
    const __m128 r1 = _mm_shuffle_ps(r, r, _MM_SHUFFLE(1, 1, 1, 1));
    return _mm_cvtss_f32(_mm_add_ss(r, _mm_mul_ss(_mm_sub_ss(r1, r), _mm_set_ss(a.wv))));
}
// trilinear's two levels and their blend, for a bilinear tap returning float or __m128.
inline float blendLevels(float a, float b, float w) {
    return a + (b - a) * w;
}
inline __m128 blendLevels(__m128 a, __m128 b, float w) {
    return _mm_add_ps(a, _mm_mul_ps(_mm_sub_ps(b, a), _mm_set1_ps(w)));
}
template <class Bilinear>
inline auto trilinearBy(const MipTexture& t, float log2FootprintM, Bilinear bilinear) {
    int top = 0, l0 = 0;
    float wl = 0.0f;
    lodOf(t, log2FootprintM, top, l0, wl);
    auto out = bilinear(l0);
    if (wl > 0.0f && l0 < top) out = blendLevels(out, bilinear(l0 + 1), wl);
    return out;
}
inline float trilinearQuad(const MipTexture& t, float xM, float yM, float log2FootprintM) {
    return trilinearBy(t, log2FootprintM, [&](int level) { return bilinearQuad(t, level, xM, yM); });
}
inline __m128 trilinearPadded(const MipTexture& t, float xM, float yM, float log2FootprintM) {
    return trilinearBy(t, log2FootprintM, [&](int level) { return bilinearPadded(t, level, xM, yM); });
}
#endif
}  // namespace

void MipTexture::sampleLog2(float xM, float yM, float log2FootprintM, float* out) const {
    switch (channels) {
        case 1:
#if defined(__SSE2__)
            out[0] = trilinearQuad(*this, xM, yM, log2FootprintM);
#else
            trilinear<1>(*this, xM, yM, log2FootprintM, out);
#endif
            return;
        case 3: {
#if defined(__SSE2__)
            alignas(16) float v[4];
            _mm_store_ps(v, trilinearPadded(*this, xM, yM, log2FootprintM));
            std::memcpy(out, v, 3 * sizeof(float));
#else
            trilinear<3>(*this, xM, yM, log2FootprintM, out);
#endif
            return;
        }
        default: SKYLIT_CHECK(channels == 1 || channels == 3);
    }
}

const GroundTextures& groundTextures() {
    static const GroundTextures textures = makeGroundTextures();
    return textures;
}

void prepareBackground(const FrameDesc& frame, int width, int height, BackgroundFrame& bg) {
    const Environment& env = frame.environment;
    bg.env = env;
    bg.env.up = glm::normalize(env.up);
    bg.env.towardSun = glm::normalize(env.towardSun);
    const double cosZenith = static_cast<double>(glm::dot(bg.env.up, bg.env.towardSun));
    const double elevationDeg = std::asin(std::clamp(cosZenith, -1.0, 1.0)) * 180.0 / kPi;
    const long key = std::lround(elevationDeg / kSkyElevationStepDeg);
    if (key != bg.skyKey || env.turbidity != bg.skyTurbidity) {
        const double e = static_cast<double>(key) * kSkyElevationStepDeg * kPi / 180.0;
        bg.sky = SkyTable(SkyModel(std::sin(e), env.turbidity));
        bg.skyKey = key;
        bg.skyTurbidity = env.turbidity;
    }
    const Camera& cam = frame.camera;
    const glm::mat3 renderFromView = glm::transpose(cam.viewFromRender);
    const float w = static_cast<float>(width), h = static_cast<float>(height);
    if (!cam.offAxis) {
        const float f = 1.0f / std::tan(0.5f * cam.verticalFovRad);
        const float aspect = static_cast<float>(width) / static_cast<float>(height);
        bg.rayOrigin = renderFromView * glm::vec3(aspect / f * (1.0f / w - 1.0f), (1.0f - 1.0f / h) / f, -1.0f);
        bg.rayDx = renderFromView * glm::vec3(2.0f * aspect / (f * w), 0.0f, 0.0f);
        bg.rayDy = renderFromView * glm::vec3(0.0f, -2.0f / (f * h), 0.0f);
        bg.pixelAngleRad = 2.0f / (f * h);
    } else {
        // Off axis (render/types.h): pixel (i, j)'s centre ray is (-tanLeft + (tanLeft +
        // tanRight) (i + 1/2) / w, tanTop - (tanBottom + tanTop) (j + 1/2) / h, -1).
        const float sx = cam.tanLeft + cam.tanRight, sy = cam.tanBottom + cam.tanTop;
        bg.rayOrigin = renderFromView * glm::vec3(-cam.tanLeft + 0.5f * sx / w, cam.tanTop - 0.5f * sy / h, -1.0f);
        bg.rayDx = renderFromView * glm::vec3(sx / w, 0.0f, 0.0f);
        bg.rayDy = renderFromView * glm::vec3(0.0f, -sy / h, 0.0f);
        bg.pixelAngleRad = sy / h;  // at the axis, as the symmetric camera's
    }
    bg.viewForward = renderFromView * glm::vec3(0.0f, 0.0f, -1.0f);
    bg.nearM = std::max(cam.nearM, 1e-6f);
    const float eyeH = std::max(env.eyeHeightM, 0.01f);
    const float rh = env.groundRadiusM + eyeH;
    bg.horizonMu = -std::sqrt(eyeH * (2.0f * env.groundRadiusM + eyeH)) / rh;
    bg.skyMuOffset = env.drawGround ? bg.horizonMu : 0.0f;
    bg.skyMuScale = 1.0f / (1.0f - bg.skyMuOffset);
    bg.extinctionPerM = env.visibilityM > 0.0f ? 3.912f / env.visibilityM : 0.0f;
    const float halfPixel = 0.5f * bg.pixelAngleRad;
    bg.cosSunOuter = std::cos(kSunAngularRadiusRad + halfPixel);
    bg.cosSunInner = std::cos(std::max(kSunAngularRadiusRad - halfPixel, 0.0f));
}

namespace {

#if defined(__SSE2__)
// SkyTable::colour with an entry loaded as one register: the same float operations on each
// channel, so the same bits (lane 3 is 0).
inline __m128 skyColour4(const SkyTable& sky, float cosTheta, float cosGamma) {
    constexpr int kRows = SkyTable::kRows, kColumns = SkyTable::kColumns;
    const float fr = std::sqrt(std::clamp(cosTheta, 0.0f, 1.0f)) * static_cast<float>(kRows - 1);
    const float fc = std::sqrt(std::clamp(0.5f - 0.5f * cosGamma, 0.0f, 1.0f)) * static_cast<float>(kColumns - 1);
    const int r0 = std::min(static_cast<int>(fr), kRows - 2), c0 = std::min(static_cast<int>(fc), kColumns - 2);
    const __m128 wr = _mm_set1_ps(fr - static_cast<float>(r0)), wc = _mm_set1_ps(fc - static_cast<float>(c0));
    const float* p00 = sky.rgbaData() + (static_cast<std::size_t>(r0) * kColumns + static_cast<std::size_t>(c0)) * 4;
    const float* p10 = p00 + static_cast<std::size_t>(kColumns) * 4;
    const __m128 a = _mm_load_ps(p00), b = _mm_load_ps(p00 + 4), c = _mm_load_ps(p10), d = _mm_load_ps(p10 + 4);
    const __m128 top = _mm_add_ps(a, _mm_mul_ps(_mm_sub_ps(b, a), wc));
    const __m128 bottom = _mm_add_ps(c, _mm_mul_ps(_mm_sub_ps(d, c), wc));
    return _mm_add_ps(top, _mm_mul_ps(_mm_sub_ps(bottom, top), wr));
}
inline glm::vec3 toVec3(__m128 v) {
    alignas(16) float f[4];
    _mm_store_ps(f, v);
    return {f[0], f[1], f[2]};
}
// packRgba8 on lanes 0-2: the same clamp, scale and truncation.
inline std::uint32_t packLanes(__m128 c) {
    const __m128 v = _mm_min_ps(_mm_max_ps(c, _mm_setzero_ps()), _mm_set1_ps(1.0f));
    __m128i q = _mm_cvttps_epi32(_mm_add_ps(_mm_mul_ps(v, _mm_set1_ps(255.0f)), _mm_set1_ps(0.5f)));
    q = _mm_packs_epi32(q, q);
    q = _mm_packus_epi16(q, q);
    return (static_cast<std::uint32_t>(_mm_cvtsi128_si32(q)) & 0x00FFFFFFu) | 0xFF000000u;
}
#endif

// The ground's colour at (gx, gy) metres for a footprint of 2^log2Footprint metres.
#if defined(__SSE2__)
inline __m128 groundColour4(const Environment& env, float gx, float gy, float log2Footprint) {
    const GroundTextures& tex = groundTextures();
    const __m128 fields = trilinearPadded(tex.fields, gx, gy, log2Footprint);
#else
inline glm::vec3 groundColour(const Environment& env, float gx, float gy, float log2Footprint) {
    const GroundTextures& tex = groundTextures();
    float fields[3];
    trilinear<3>(tex.fields, gx, gy, log2Footprint, fields);
#endif
    float detail[1] = {tex.detailMean};
    // The detail fades to its mean over one level from kDetailFadeLod, where its filtered
    // contrast is gone (its coarser octave has 8 m cells), and is not sampled beyond.
    const float fade = std::clamp(kDetailFadeLod + 1.0f - (log2Footprint - tex.detail.log2TexelM), 0.0f, 1.0f);
    if (fade > 0.0f) {
#if defined(__SSE2__)
        detail[0] = trilinearQuad(tex.detail, gx, gy, log2Footprint);
#else
        trilinear<1>(tex.detail, gx, gy, log2Footprint, detail);
#endif
        detail[0] = tex.detailMean + (detail[0] - tex.detailMean) * fade;
    }
#if defined(__SSE2__)
    const __m128 lit = _mm_setr_ps(env.groundLitColour.r, env.groundLitColour.g, env.groundLitColour.b, 0.0f);
    return _mm_mul_ps(_mm_mul_ps(lit, fields), _mm_set1_ps(detail[0]));
}
inline glm::vec3 groundColour(const Environment& env, float gx, float gy, float log2Footprint) {
    return toVec3(groundColour4(env, gx, gy, log2Footprint));
}

// fastLog2 on four lanes: the same operations in the same order, so the same bits.
inline __m128 fastLog2x4(__m128 x) {
    const __m128i bits = _mm_castps_si128(x);
    const __m128 e = _mm_cvtepi32_ps(
        _mm_sub_epi32(_mm_and_si128(_mm_srli_epi32(bits, 23), _mm_set1_epi32(0xFF)), _mm_set1_epi32(127)));
    const __m128 m = _mm_castsi128_ps(
        _mm_or_si128(_mm_and_si128(bits, _mm_set1_epi32(0x007FFFFF)), _mm_set1_epi32(0x3F800000)));
    __m128 p = _mm_add_ps(_mm_set1_ps(-1.0295584f), _mm_mul_ps(m, _mm_set1_ps(0.15392465f)));
    p = _mm_add_ps(_mm_set1_ps(3.0108510f), _mm_mul_ps(m, p));
    p = _mm_add_ps(_mm_set1_ps(-2.1338866f), _mm_mul_ps(m, p));
    return _mm_add_ps(e, p);
}

// floorToInt on four lanes.
inline __m128i floorToInt4(__m128 x) {
    const __m128i i = _mm_cvttps_epi32(x);
    return _mm_add_epi32(i, _mm_castps_si128(_mm_cmplt_ps(x, _mm_cvtepi32_ps(i))));
}

// lodOf and tapsAt for four lanes of one texture: each lane's two levels (l0, and l1 = the
// next, or l0 at the top), the weight of l1 (0 where trilinear takes l0 alone) and, per
// level, the texel indices and weights of the bilinear tap. The same float operations as
// the scalar functions on each lane, so the same bits.
struct TapLanes {
    alignas(16) int level[2][4];
    alignas(16) float wl[4];
    alignas(16) int i00[2][4], i10[2][4], i01[2][4], i11[2][4];
    alignas(16) float wu[2][4], wv[2][4];
};
inline void tapLanes(const MipTexture& t, __m128 log2FootprintM, __m128 xM, __m128 yM, TapLanes& out) {
    const int top = static_cast<int>(t.levels.size()) - 1;
    const __m128 topF = _mm_set1_ps(static_cast<float>(top));
    const __m128 d = _mm_sub_ps(log2FootprintM, _mm_set1_ps(t.log2TexelM));
    // std::clamp(d, 0, top): d < 0 gives 0 (so -0 stays -0, as in the scalar code).
    const __m128 lod = _mm_min_ps(_mm_or_ps(_mm_andnot_ps(_mm_cmplt_ps(d, _mm_setzero_ps()), d), _mm_setzero_ps()),
                                  topF);
    const __m128i topI = _mm_set1_epi32(top);
    __m128i l0 = _mm_cvttps_epi32(lod);
    l0 = _mm_add_epi32(l0, _mm_and_si128(_mm_cmpgt_epi32(l0, topI), _mm_sub_epi32(topI, l0)));  // min(l0, top)
    const __m128 wl = _mm_sub_ps(lod, _mm_cvtepi32_ps(l0));
    const __m128i below = _mm_cmplt_epi32(l0, topI);
    const __m128 blend = _mm_and_ps(_mm_cmpgt_ps(wl, _mm_setzero_ps()), _mm_castsi128_ps(below));
    _mm_store_ps(out.wl, _mm_and_ps(blend, wl));
    const __m128i l1 = _mm_sub_epi32(l0, _mm_castps_si128(blend));  // l0 + 1 where blended
    for (int k = 0; k < 2; ++k) {
        const __m128i l = k == 0 ? l0 : l1;
        _mm_store_si128(reinterpret_cast<__m128i*>(out.level[k]), l);
        // 2^-l as a float, exactly; the scalar code's scale = invTexelM / 2^l is the same
        // number (a power of two divides exactly), without the division.
        const __m128 pow2inv = _mm_castsi128_ps(_mm_slli_epi32(_mm_sub_epi32(_mm_set1_epi32(127), l), 23));
        const __m128 scale = _mm_mul_ps(_mm_set1_ps(t.invTexelM), pow2inv);
        const __m128 u = _mm_sub_ps(_mm_mul_ps(xM, scale), _mm_set1_ps(0.5f));
        const __m128 v = _mm_sub_ps(_mm_mul_ps(yM, scale), _mm_set1_ps(0.5f));
        const __m128i fu = floorToInt4(u), fv = floorToInt4(v);
        _mm_store_ps(out.wu[k], _mm_sub_ps(u, _mm_cvtepi32_ps(fu)));
        _mm_store_ps(out.wv[k], _mm_sub_ps(v, _mm_cvtepi32_ps(fv)));
        // The level's size s = size / 2^l and the rows' offsets iv s in floats, exact (s^2 <=
        // 2^24); SSE2 has neither a per-lane shift nor a 32-bit multiply.
        const __m128 sizeF = _mm_mul_ps(_mm_set1_ps(static_cast<float>(t.size)), pow2inv);
        const __m128i mask = _mm_sub_epi32(_mm_cvttps_epi32(sizeF), _mm_set1_epi32(1)), one = _mm_set1_epi32(1);
        const __m128i iu = _mm_and_si128(fu, mask), iv = _mm_and_si128(fv, mask);
        const __m128i iu1 = _mm_and_si128(_mm_add_epi32(fu, one), mask);
        const __m128i iv1 = _mm_and_si128(_mm_add_epi32(fv, one), mask);
        const __m128i row0 = _mm_cvttps_epi32(_mm_mul_ps(_mm_cvtepi32_ps(iv), sizeF));
        const __m128i row1 = _mm_cvttps_epi32(_mm_mul_ps(_mm_cvtepi32_ps(iv1), sizeF));
        _mm_store_si128(reinterpret_cast<__m128i*>(out.i00[k]), _mm_add_epi32(row0, iu));
        _mm_store_si128(reinterpret_cast<__m128i*>(out.i10[k]), _mm_add_epi32(row0, iu1));
        _mm_store_si128(reinterpret_cast<__m128i*>(out.i01[k]), _mm_add_epi32(row1, iu));
        _mm_store_si128(reinterpret_cast<__m128i*>(out.i11[k]), _mm_add_epi32(row1, iu1));
    }
}

// bilinearPadded from a lane's precomputed taps.
inline __m128 bilinearPaddedLane(const MipTexture& t, const TapLanes& a, int k, int lane) {
    const float* p = t.padded[static_cast<std::size_t>(a.level[k][lane])].data();
    const __m128 p00 = _mm_loadu_ps(p + static_cast<std::size_t>(a.i00[k][lane]) * 4),
                 p10 = _mm_loadu_ps(p + static_cast<std::size_t>(a.i10[k][lane]) * 4);
    const __m128 p01 = _mm_loadu_ps(p + static_cast<std::size_t>(a.i01[k][lane]) * 4),
                 p11 = _mm_loadu_ps(p + static_cast<std::size_t>(a.i11[k][lane]) * 4);
    const __m128 wu = _mm_set1_ps(a.wu[k][lane]);
    const __m128 r0 = _mm_add_ps(p00, _mm_mul_ps(_mm_sub_ps(p10, p00), wu));
    const __m128 r1 = _mm_add_ps(p01, _mm_mul_ps(_mm_sub_ps(p11, p01), wu));
    return _mm_add_ps(r0, _mm_mul_ps(_mm_sub_ps(r1, r0), _mm_set1_ps(a.wv[k][lane])));
}

// bilinearQuad of the 1-channel texture at level k of all four lanes at once (the lanes
// are corners): the four taps of each lane transposed into one register per tap.
inline __m128 bilinearQuadLanes(const MipTexture& t, const TapLanes& a, int k) {
    __m128 q[4];
    for (int lane = 0; lane < 4; ++lane)
        q[lane] = _mm_loadu_ps(t.padded[static_cast<std::size_t>(a.level[k][lane])].data() +
                               static_cast<std::size_t>(a.i00[k][lane]) * 4);
    _MM_TRANSPOSE4_PS(q[0], q[1], q[2], q[3]);  // now p00, p10, p01, p11 over the lanes
    const __m128 wu = _mm_load_ps(a.wu[k]);
    const __m128 r0 = _mm_add_ps(q[0], _mm_mul_ps(_mm_sub_ps(q[1], q[0]), wu));
    const __m128 r1 = _mm_add_ps(q[2], _mm_mul_ps(_mm_sub_ps(q[3], q[2]), wu));
    return _mm_add_ps(r0, _mm_mul_ps(_mm_sub_ps(r1, r0), _mm_load_ps(a.wv[k])));
}

// The corner shading of fillBackgroundTile for ground corners, four at once: the ground's
// colour (groundColour4) at (gx, gy) for a footprint of 2^(fastLog2(lfp) + log2Spacing),
// and with haze, toward the horizon's colour in direction cg by fastExp(-extinction t).
// Lanes whose bit in `lanes` is clear are not written. Every lane takes the same float
// operations as groundColour4 and the haze do one corner at a time, so the same bits.
inline void shadeGround4(const BackgroundFrame& bg, const float* gx, const float* gy, const float* lfp, const float* t,
                         const float* cg, float log2Spacing, int lanes, __m128* out) {
    const GroundTextures& tex = groundTextures();
    const __m128 x = _mm_loadu_ps(gx), y = _mm_loadu_ps(gy);
    const __m128 log2Footprint = _mm_add_ps(fastLog2x4(_mm_loadu_ps(lfp)), _mm_set1_ps(log2Spacing));
    TapLanes fields;
    tapLanes(tex.fields, log2Footprint, x, y, fields);
    // The detail, as groundColour4: faded to its mean, not sampled where the fade is 0.
    const __m128 fade = _mm_min_ps(_mm_max_ps(_mm_sub_ps(_mm_set1_ps(kDetailFadeLod + 1.0f),
                                                         _mm_sub_ps(log2Footprint, _mm_set1_ps(tex.detail.log2TexelM))),
                                              _mm_setzero_ps()),
                                   _mm_set1_ps(1.0f));
    const __m128 mean = _mm_set1_ps(tex.detailMean);
    __m128 detail = mean;
    const __m128 sampled = _mm_cmpgt_ps(fade, _mm_setzero_ps());
    if (_mm_movemask_ps(sampled) & lanes) {
        TapLanes dt;
        tapLanes(tex.detail, log2Footprint, x, y, dt);
        const __m128 d0 = bilinearQuadLanes(tex.detail, dt, 0);
        const __m128 wl = _mm_load_ps(dt.wl);
        __m128 d = d0;
        if (_mm_movemask_ps(_mm_cmpgt_ps(wl, _mm_setzero_ps()))) {
            const __m128 d1 = bilinearQuadLanes(tex.detail, dt, 1);
            const __m128 blend = _mm_cmpgt_ps(wl, _mm_setzero_ps());
            const __m128 mixed = _mm_add_ps(d0, _mm_mul_ps(_mm_sub_ps(d1, d0), wl));
            d = _mm_or_ps(_mm_and_ps(blend, mixed), _mm_andnot_ps(blend, d0));
        }
        const __m128 faded = _mm_add_ps(mean, _mm_mul_ps(_mm_sub_ps(d, mean), fade));
        detail = _mm_or_ps(_mm_and_ps(sampled, faded), _mm_andnot_ps(sampled, mean));
    }
    alignas(16) float detailLane[4], keep[4], wc[4];
    alignas(16) int c0[4];
    _mm_store_ps(detailLane, detail);
    const bool haze = bg.extinctionPerM > 0.0f;
    if (haze) {
        _mm_store_ps(keep, fastExp4(_mm_mul_ps(_mm_set1_ps(-bg.extinctionPerM), _mm_loadu_ps(t))));
        // skyColour4(sky, 0, cg): row 0 (its weight toward row 1 is 0, which adds +-0 to a
        // positive colour, so the row alone has the same bits).
        constexpr int kColumns = SkyTable::kColumns;
        const __m128 s = _mm_sub_ps(_mm_set1_ps(0.5f), _mm_mul_ps(_mm_set1_ps(0.5f), _mm_loadu_ps(cg)));
        const __m128 fc = _mm_mul_ps(_mm_sqrt_ps(_mm_min_ps(_mm_max_ps(s, _mm_setzero_ps()), _mm_set1_ps(1.0f))),
                                     _mm_set1_ps(static_cast<float>(kColumns - 1)));
        __m128i c = _mm_cvttps_epi32(fc);
        const __m128i cmax = _mm_set1_epi32(kColumns - 2);
        c = _mm_add_epi32(c, _mm_and_si128(_mm_cmpgt_epi32(c, cmax), _mm_sub_epi32(cmax, c)));
        _mm_store_si128(reinterpret_cast<__m128i*>(c0), c);
        _mm_store_ps(wc, _mm_sub_ps(fc, _mm_cvtepi32_ps(c)));
    }
    const __m128 lit = _mm_setr_ps(bg.env.groundLitColour.r, bg.env.groundLitColour.g, bg.env.groundLitColour.b, 0.0f);
    for (int lane = 0; lane < 4; ++lane) {
        if (!(lanes >> lane & 1)) continue;
        __m128 f = bilinearPaddedLane(tex.fields, fields, 0, lane);
        if (fields.wl[lane] > 0.0f)
            f = blendLevels(f, bilinearPaddedLane(tex.fields, fields, 1, lane), fields.wl[lane]);
        __m128 colour = _mm_mul_ps(_mm_mul_ps(lit, f), _mm_set1_ps(detailLane[lane]));
        if (haze) {
            const float* p = bg.sky.rgbaData() + static_cast<std::size_t>(c0[lane]) * 4;
            const __m128 a = _mm_load_ps(p), b = _mm_load_ps(p + 4);
            const __m128 horizon = _mm_add_ps(a, _mm_mul_ps(_mm_sub_ps(b, a), _mm_set1_ps(wc[lane])));
            colour = _mm_add_ps(horizon, _mm_mul_ps(_mm_sub_ps(colour, horizon), _mm_set1_ps(keep[lane])));
        }
        out[lane] = colour;
    }
}
#else
    return env.groundLitColour * glm::vec3(fields[0], fields[1], fields[2]) * detail[0];
}
#endif

// The sky table's elevation cosine for a view direction of vertical cosine mu
// (BackgroundFrame::skyMuOffset says why).
inline float skyCosTheta(const BackgroundFrame& bg, float mu) {
    return std::max((mu - bg.skyMuOffset) * bg.skyMuScale, 0.0f);
}

// The haze's colour for a view direction at cosine cg to the sun: the sky at the (dipped)
// horizon at that angle to the sun. At the horizon it is the sky's own colour there, so the
// hazed ground meets the sky without a step.
inline glm::vec3 horizonColour(const BackgroundFrame& bg, float cg) {
    return bg.sky.colour(0.0f, cg);
}

// What a point of the background is, at pixel position (x, y) (pixel centres at integers).
// Ground: the values that the fast path interpolates across a block.
struct Point {
    bool ground = false;
    bool nearSun = false;          // within the sun's disc and a block's diagonal of it
    glm::vec3 sky{0.0f};           // sky: its colour (without the disc)
    float invW = 0.0f;             // ground: 1 / w (the view depth)
    float gxw = 0.0f, gyw = 0.0f;  // ground texture position times 1 / w
    float log2Footprint = 0.0f;
    float keep = 1.0f;        // the haze's transmittance
    glm::vec3 horizon{0.0f};  // the haze's colour
};

Point evaluate(const BackgroundFrame& bg, float x, float y, float nearSunCos) {
    const Environment& env = bg.env;
    Point p;
    const glm::vec3 d = glm::normalize(bg.rayOrigin + x * bg.rayDx + y * bg.rayDy);
    const float mu = glm::dot(d, env.up);
    const float cg = glm::dot(d, env.towardSun);
    p.nearSun = cg > nearSunCos;
    if (!env.drawGround || mu >= bg.horizonMu) {
        p.sky = bg.sky.colour(skyCosTheta(bg, mu), cg);
        return p;
    }
    p.ground = true;
    const float eyeH = std::max(env.eyeHeightM, 0.01f);
    const float rg = env.groundRadiusM, rh = rg + eyeH;
    // Ray against the ground sphere, in the form without cancellation (both terms of the
    // denominator are positive below the horizon).
    const float disc = std::max(rh * rh * (mu * mu - bg.horizonMu * bg.horizonMu), 0.0f);
    const float t = eyeH * (2.0f * rg + eyeH) / (-rh * mu + std::sqrt(disc));
    const float cosIncidence = std::max(-(rh * mu + t) / rg, 1e-4f);
    p.invW = 1.0f / (t * glm::dot(d, bg.viewForward));
    p.gxw = (env.eyeTextureM.x + t * d.x) * p.invW;
    p.gyw = (env.eyeTextureM.y + t * d.y) * p.invW;
    p.log2Footprint = fastLog2(std::max(t * bg.pixelAngleRad / cosIncidence, 1e-30f));
    if (bg.extinctionPerM > 0.0f) {
        p.horizon = horizonColour(bg, cg);
        p.keep = fastExp(-bg.extinctionPerM * t);
    }
    return p;
}

glm::vec3 shadeGround(const BackgroundFrame& bg, float invW, float gxw, float gyw, float log2Footprint, float keep,
                      const glm::vec3& horizon) {
    const float w = 1.0f / invW;
    const glm::vec3 c = groundColour(bg.env, gxw * w, gyw * w, log2Footprint);
    return bg.extinctionPerM > 0.0f ? horizon + (c - horizon) * keep : c;
}

glm::vec3 shadeSky(const BackgroundFrame& bg, const Point& p, float x, float y) {
    glm::vec3 c = p.sky;
    if (bg.env.drawSunDisc && p.nearSun) {
        const glm::vec3 d = glm::normalize(bg.rayOrigin + x * bg.rayDx + y * bg.rayDy);
        const float cg = glm::dot(d, bg.env.towardSun);
        if (cg > bg.cosSunOuter) {
            const float cover = std::min((cg - bg.cosSunOuter) / (bg.cosSunInner - bg.cosSunOuter), 1.0f);
            c += (bg.env.sunDiscColour - c) * cover;
        }
    }
    return c;
}

}  // namespace

// packRgba8(left + step * k) for k = 0..3, four pixels at once: the same float operations
// in the same order, so the same bytes.
static_assert(kBackgroundCellPx % 4 == 0, "packCellRow writes four pixels");
inline void packCellRow(const glm::vec3& left, const glm::vec3& step, std::uint32_t* out) {
#if defined(__SSE2__)
    const __m128 k = _mm_setr_ps(0.0f, 1.0f, 2.0f, 3.0f);
    const __m128 zero = _mm_setzero_ps(), one = _mm_set1_ps(1.0f), scale = _mm_set1_ps(255.0f),
                 half = _mm_set1_ps(0.5f);
    auto channel = [&](float l, float st) {
        __m128 v = _mm_add_ps(_mm_set1_ps(l), _mm_mul_ps(_mm_set1_ps(st), k));
        v = _mm_min_ps(_mm_max_ps(v, zero), one);
        return _mm_cvttps_epi32(_mm_add_ps(_mm_mul_ps(v, scale), half));
    };
    const __m128i r = channel(left.r, step.r), g = channel(left.g, step.g), b = channel(left.b, step.b);
    const __m128i rgba = _mm_or_si128(
        _mm_or_si128(r, _mm_slli_epi32(g, 8)),
        _mm_or_si128(_mm_slli_epi32(b, 16), _mm_set1_epi32(static_cast<int>(0xFF000000u))));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out), rgba);
#else
    for (int i = 0; i < 4; ++i) out[i] = packRgba8(left + step * static_cast<float>(i));
#endif
}

// The depth of the ground at pixel (x, y), which must see the ground: as evaluate's.
float groundDepth(const BackgroundFrame& bg, int x, int y) {
    const Environment& env = bg.env;
    const glm::vec3 d = glm::normalize(bg.rayOrigin + static_cast<float>(x) * bg.rayDx +
                                       static_cast<float>(y) * bg.rayDy);
    const float mu = glm::dot(d, env.up);
    const float eyeH = std::max(env.eyeHeightM, 0.01f);
    const float rg = env.groundRadiusM, rh = rg + eyeH;
    const float disc = std::max(rh * rh * (mu * mu - bg.horizonMu * bg.horizonMu), 0.0f);
    const float t = eyeH * (2.0f * rg + eyeH) / std::max(-rh * mu + std::sqrt(disc), 1e-30f);
    return bg.nearM / (t * glm::dot(d, bg.viewForward));
}

#if defined(__SSE2__)
// groundDepth at pixels (x .. x + 3, y): the same float operations in the same order on four
// lanes, so the same bits.
void groundDepth4(const BackgroundFrame& bg, int x, int y, float* out) {
    const Environment& env = bg.env;
    const __m128 fx = _mm_add_ps(_mm_set1_ps(static_cast<float>(x)), _mm_setr_ps(0.0f, 1.0f, 2.0f, 3.0f));
    const __m128 fy = _mm_set1_ps(static_cast<float>(y));
    auto comp = [&](float o, float dx, float dy) {
        return _mm_add_ps(_mm_add_ps(_mm_set1_ps(o), _mm_mul_ps(fx, _mm_set1_ps(dx))), _mm_mul_ps(fy, _mm_set1_ps(dy)));
    };
    const __m128 rx = comp(bg.rayOrigin.x, bg.rayDx.x, bg.rayDy.x), ry = comp(bg.rayOrigin.y, bg.rayDx.y, bg.rayDy.y),
                 rz = comp(bg.rayOrigin.z, bg.rayDx.z, bg.rayDy.z);
    const __m128 inv = _mm_div_ps(
        _mm_set1_ps(1.0f),
        _mm_sqrt_ps(_mm_add_ps(_mm_add_ps(_mm_mul_ps(rx, rx), _mm_mul_ps(ry, ry)), _mm_mul_ps(rz, rz))));
    const __m128 dx = _mm_mul_ps(rx, inv), dy = _mm_mul_ps(ry, inv), dz = _mm_mul_ps(rz, inv);
    auto dot = [&](const glm::vec3& v) {
        return _mm_add_ps(_mm_add_ps(_mm_mul_ps(dx, _mm_set1_ps(v.x)), _mm_mul_ps(dy, _mm_set1_ps(v.y))),
                          _mm_mul_ps(dz, _mm_set1_ps(v.z)));
    };
    const __m128 mu = dot(env.up);
    const float eyeH = std::max(env.eyeHeightM, 0.01f);
    const float rg = env.groundRadiusM, rh = rg + eyeH;
    const __m128 disc = _mm_max_ps(
        _mm_mul_ps(_mm_set1_ps(rh * rh), _mm_sub_ps(_mm_mul_ps(mu, mu), _mm_set1_ps(bg.horizonMu * bg.horizonMu))),
        _mm_setzero_ps());
    const __m128 den = _mm_max_ps(_mm_add_ps(_mm_mul_ps(_mm_set1_ps(-rh), mu), _mm_sqrt_ps(disc)), _mm_set1_ps(1e-30f));
    const __m128 t = _mm_div_ps(_mm_set1_ps(eyeH * (2.0f * rg + eyeH)), den);
    _mm_storeu_ps(out, _mm_div_ps(_mm_set1_ps(bg.nearM), _mm_mul_ps(t, dot(bg.viewForward))));
}
#endif

#if defined(__SSE2__)
// A 4 x 4 cell's colours, bilinear between its corners' RGBA8 colours a (top left), b (top
// right), c (bottom left), d (bottom right) in 1/16 steps of integer weights: each pixel is
// (sum of weight * corner + 8) / 16, weights (4 - u)(4 - v), u(4 - v), (4 - u)v, uv. Exact
// integer arithmetic, so the same bytes on every machine; within 1/255 of bilinear in float.
// N x N pixels from x0, y0 (N = 4 or 8: the weights' sum N^2 times 255 fits 16 bits).
template <int N>
// topLeft: the square's first pixel; stride: pixels from a row to the next.
inline void fillSquare(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d, std::uint32_t* topLeft,
                       std::size_t stride) {
    static_assert(N == 4 || N == 8, "N^2 * 255 must fit in 16 bits, four pixels a store");
    constexpr int kShift = N == 4 ? 2 : 3;  // log2 N
    const __m128i zero = _mm_setzero_si128();
    auto corner = [&](std::uint32_t v) {
        const __m128i p = _mm_unpacklo_epi8(_mm_cvtsi32_si128(static_cast<int>(v)), zero);  // 4 x u16
        return _mm_unpacklo_epi64(p, p);                                                    // two pixels' worth
    };
    const __m128i ca = corner(a), cb = corner(b), cc = corner(c), cd = corner(d);
    const __m128i round = _mm_set1_epi16(static_cast<short>(1 << (2 * kShift - 1)));
    // Pixel (u, v) is (left(v) N + u (right(v) - left(v))) / N^2, rounded, where left(v) =
    // a (N - v) + c v and right(v) = b (N - v) + d v are the row's ends times N (<= 255 N):
    // the bilinear weights, summed exactly. The sum is affine in u and in v, so it is
    // stepped by additions, a register per pixel pair (u, u + 1), down the rows: 16-bit
    // arithmetic wraps, so each sum is the exact value (< 2^16) as a product would give it.
    const __m128i left = _mm_slli_epi16(ca, kShift), step = _mm_sub_epi16(_mm_slli_epi16(cb, kShift), left);
    const __m128i leftStep = _mm_sub_epi16(cc, ca), stepStep = _mm_sub_epi16(_mm_sub_epi16(cd, cb), leftStep);
    // The low four lanes (pixel u of a pair) against the high four (u + 1).
    const __m128i oddHalf = _mm_setr_epi16(0, 0, 0, 0, -1, -1, -1, -1);
    __m128i pair[N / 2], down[N / 2];  // the sums of row 0, and their change a row
    pair[0] = _mm_add_epi16(_mm_add_epi16(_mm_slli_epi16(left, kShift), round), _mm_and_si128(step, oddHalf));
    down[0] = _mm_add_epi16(_mm_slli_epi16(leftStep, kShift), _mm_and_si128(stepStep, oddHalf));
    const __m128i step2 = _mm_add_epi16(step, step), stepStep2 = _mm_add_epi16(stepStep, stepStep);
    for (int h = 1; h < N / 2; ++h) {
        pair[h] = _mm_add_epi16(pair[h - 1], step2);
        down[h] = _mm_add_epi16(down[h - 1], stepStep2);
    }
    for (int v = 0; v < N; ++v) {
        std::uint32_t* row = topLeft + static_cast<std::size_t>(v) * stride;
        for (int h = 0; h < N / 2; h += 2) {
            const __m128i p0 = _mm_srli_epi16(pair[h], 2 * kShift), p1 = _mm_srli_epi16(pair[h + 1], 2 * kShift);
            _mm_storeu_si128(reinterpret_cast<__m128i*>(row + 2 * h), _mm_packus_epi16(p0, p1));
            pair[h] = _mm_add_epi16(pair[h], down[h]);
            pair[h + 1] = _mm_add_epi16(pair[h + 1], down[h + 1]);
        }
    }
}
static_assert(kBackgroundCellPx == 4, "fillCell is written for 4 x 4 cells");
inline void fillCell(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d, const BackgroundTarget& target,
                     int x0, int y0) {
    fillSquare<4>(a, b, c, d,
                  target.colour + static_cast<std::size_t>(y0) * static_cast<std::size_t>(target.width) + x0,
                  static_cast<std::size_t>(target.width));
}
inline void fillBlock8(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d,
                       const BackgroundTarget& target, int x0, int y0) {
    fillSquare<8>(a, b, c, d,
                  target.colour + static_cast<std::size_t>(y0) * static_cast<std::size_t>(target.width) + x0,
                  static_cast<std::size_t>(target.width));
}
#endif

glm::vec3 backgroundPixel(const BackgroundFrame& bg, int x, int y, float& depth) {
    const float fx = static_cast<float>(x), fy = static_cast<float>(y);
    const Point p = evaluate(bg, fx, fy, bg.cosSunOuter);
    if (!p.ground) {
        depth = 0.0f;
        return shadeSky(bg, p, fx, fy);
    }
    depth = bg.nearM * p.invW;
    return shadeGround(bg, p.invW, p.gxw, p.gyw, p.log2Footprint, p.keep, p.horizon);
}

namespace {

struct CornerConstants {
    glm::vec3 up, sun, forward;
    float rh, rg, k, mu2h, eyeTexX, eyeTexY, pixelAngle;
    bool drawGround;
    float horizonMu;
};

CornerConstants cornerConstants(const BackgroundFrame& bg) {
    const Environment& env = bg.env;
    const float eyeH = std::max(env.eyeHeightM, 0.01f);
    const float rg = env.groundRadiusM, rh = rg + eyeH, chord = eyeH * (2.0f * rg + eyeH);
    return {env.up,
            env.towardSun,
            bg.viewForward,
            rh,
            rg,
            chord,
            bg.horizonMu * bg.horizonMu,
            env.eyeTextureM.x,
            env.eyeTextureM.y,
            bg.pixelAngleRad,
            env.drawGround,
            bg.horizonMu};
}

// cornerGeometryN below for the one ray rowRay + x rayDx, in scalar code: the reference of
// its lanes (the same operations in the same order).
void cornerGeometry1(const glm::vec3& rowRay, const glm::vec3& rayDx, int x, const CornerConstants& c, float& mu,
                     float& cg, float& t, float& invW, float& gx, float& gy, float& lfp) {
    const auto fx = static_cast<float>(x);
    const float rx = rowRay.x + fx * rayDx.x, ry = rowRay.y + fx * rayDx.y, rz = rowRay.z + fx * rayDx.z;
    const float inv = 1.0f / std::sqrt(rx * rx + ry * ry + rz * rz);
    const float dx = rx * inv, dy = ry * inv, dz = rz * inv;
    mu = dx * c.up.x + dy * c.up.y + dz * c.up.z;
    cg = dx * c.sun.x + dy * c.sun.y + dz * c.sun.z;
    const float disc = std::max(c.rh * c.rh * (mu * mu - c.mu2h), 0.0f);
    t = c.k / std::max(-c.rh * mu + std::sqrt(disc), 1e-30f);
    const float cosIncidence = std::max(0.0f - (c.rh * mu + t) / c.rg, 1e-4f);
    invW = 1.0f / std::max(t * (dx * c.forward.x + dy * c.forward.y + dz * c.forward.z), 1e-30f);
    gx = c.eyeTexX + t * dx;
    gy = c.eyeTexY + t * dy;
    lfp = std::max(t * c.pixelAngle / cosIncidence, 1e-30f);
}

// A corner's colour from its geometry, one corner at a time (what fillBackgroundTile's
// lanes compute: the sky table, or the ground's textures filtered for the cell's spacing,
// 2^log2Spacing pixels, and the haze).
glm::vec3 cornerColour(const BackgroundFrame& bg, bool ground, float mu, float cg, float t, float gx, float gy,
                       float lfp, float log2Spacing) {
    if (!ground) return bg.sky.colour(skyCosTheta(bg, mu), cg);
    const glm::vec3 colour = groundColour(bg.env, gx, gy, fastLog2(lfp) + log2Spacing);
    if (!(bg.extinctionPerM > 0.0f)) return colour;
    const glm::vec3 horizon = horizonColour(bg, cg);
    return horizon + (colour - horizon) * fastExp(-bg.extinctionPerM * t);
}

// The geometry of N rays, four at a time, ray i (unnormalized) = rowRay + (x0 + i step) rayDx
// (a corner row's, as fillBackgroundTile's pixels take them): the cosines
// to the vertical (mu) and to the sun (cg), and for the ground its distance t, 1/w, texture
// position and footprint, by evaluate()'s formulas. Where a ray misses the ground the
// ground values are finite and unused.
template <int N>
void cornerGeometryN(const glm::vec3& rowRay, const glm::vec3& rayDx, int x0, int step, const CornerConstants& c,
                     float* mu, float* cg, float* t, float* invW, float* gx, float* gy, float* lfp) {
#if defined(__SSE2__)
    static_assert(N % 4 == 0, "four lanes");
    const __m128 one = _mm_set1_ps(1.0f), zero = _mm_setzero_ps(), tiny = _mm_set1_ps(1e-30f),
                 minInc = _mm_set1_ps(1e-4f);
    const __m128 rh = _mm_set1_ps(c.rh), negRh = _mm_set1_ps(-c.rh), rh2 = _mm_set1_ps(c.rh * c.rh),
                 rg = _mm_set1_ps(c.rg), k = _mm_set1_ps(c.k), mu2h = _mm_set1_ps(c.mu2h);
    auto dot = [](__m128 x, __m128 y, __m128 z, const glm::vec3& v) {
        return _mm_add_ps(_mm_add_ps(_mm_mul_ps(x, _mm_set1_ps(v.x)), _mm_mul_ps(y, _mm_set1_ps(v.y))),
                          _mm_mul_ps(z, _mm_set1_ps(v.z)));
    };
    const __m128i lanes = _mm_setr_epi32(0, step, 2 * step, 3 * step);
    for (int i = 0; i < N; i += 4) {
        const __m128 fx = _mm_cvtepi32_ps(_mm_add_epi32(_mm_set1_epi32(x0 + i * step), lanes));  // exact
        const __m128 x = _mm_add_ps(_mm_set1_ps(rowRay.x), _mm_mul_ps(fx, _mm_set1_ps(rayDx.x)));
        const __m128 y = _mm_add_ps(_mm_set1_ps(rowRay.y), _mm_mul_ps(fx, _mm_set1_ps(rayDx.y)));
        const __m128 z = _mm_add_ps(_mm_set1_ps(rowRay.z), _mm_mul_ps(fx, _mm_set1_ps(rayDx.z)));
        const __m128 len = _mm_sqrt_ps(_mm_add_ps(_mm_add_ps(_mm_mul_ps(x, x), _mm_mul_ps(y, y)), _mm_mul_ps(z, z)));
        const __m128 inv = _mm_div_ps(one, len);
        const __m128 dx = _mm_mul_ps(x, inv), dy = _mm_mul_ps(y, inv), dz = _mm_mul_ps(z, inv);
        const __m128 m = dot(dx, dy, dz, c.up);
        _mm_storeu_ps(mu + i, m);
        _mm_storeu_ps(cg + i, dot(dx, dy, dz, c.sun));
        if (!c.drawGround || _mm_movemask_ps(_mm_cmplt_ps(m, _mm_set1_ps(c.horizonMu))) == 0) {
            // No lane sees the ground: its values go unread (0 rather than left unset).
            for (float* out : {t, invW, gx, gy, lfp}) _mm_storeu_ps(out + i, zero);
            continue;
        }
        const __m128 disc = _mm_max_ps(_mm_mul_ps(rh2, _mm_sub_ps(_mm_mul_ps(m, m), mu2h)), zero);
        const __m128 den = _mm_max_ps(_mm_add_ps(_mm_mul_ps(negRh, m), _mm_sqrt_ps(disc)), tiny);
        const __m128 ti = _mm_div_ps(k, den);
        _mm_storeu_ps(t + i, ti);
        const __m128 cosInc = _mm_max_ps(_mm_sub_ps(zero, _mm_div_ps(_mm_add_ps(_mm_mul_ps(rh, m), ti), rg)), minInc);
        _mm_storeu_ps(invW + i, _mm_div_ps(one, _mm_max_ps(_mm_mul_ps(ti, dot(dx, dy, dz, c.forward)), tiny)));
        _mm_storeu_ps(gx + i, _mm_add_ps(_mm_set1_ps(c.eyeTexX), _mm_mul_ps(ti, dx)));
        _mm_storeu_ps(gy + i, _mm_add_ps(_mm_set1_ps(c.eyeTexY), _mm_mul_ps(ti, dy)));
        _mm_storeu_ps(lfp + i, _mm_max_ps(_mm_div_ps(_mm_mul_ps(ti, _mm_set1_ps(c.pixelAngle)), cosInc), tiny));
    }
#else
    for (int i = 0; i < N; ++i)
        cornerGeometry1(rowRay, rayDx, x0 + i * step, c, mu[i], cg[i], t[i], invW[i], gx[i], gy[i], lfp[i]);
#endif
}

}  // namespace

void fillBackgroundTile(const BackgroundFrame& bg, int x0, int x1, int y0, int y1, const BackgroundTarget& targetIn) {
    // A copy: the SSE stores below may alias anything, and would make the compiler reload
    // the target's fields after each one.
    const BackgroundTarget target = targetIn;
    constexpr int G = kBackgroundCellPx;
    constexpr int kMaxCorners = kTileSizePx / G + 1;
    constexpr int kPadded = (kMaxCorners + 3) / 4 * 4;
    SKYLIT_DCHECK(x0 % G == 0 && y0 % G == 0 && x1 - x0 <= kTileSizePx && y1 - y0 <= kTileSizePx);
    // A cell with a corner within the disc and a cell's diagonal of the sun may hold the
    // disc: the pixel angle is largest at the image centre, so the bound holds everywhere.
    const float nearSunCos = std::cos(kSunAngularRadiusRad + 1.5f * static_cast<float>(G) * bg.pixelAngleRad);
    const float log2Spacing = std::log2(static_cast<float>(G));
    const int nx = (x1 - x0 + G - 1) / G + 1, ny = (y1 - y0 + G - 1) / G + 1;
    struct Corner {
        glm::vec3 colour;
        std::uint32_t packed;  // colour as RGBA8
    };
    // The corners' geometry, a row of arrays a corner row (what shade() reads); invW is 0
    // where the corner sees the sky.
    struct RowGeometry {
        float mu[kPadded], cg[kPadded], t[kPadded], gx[kPadded], gy[kPadded], invW[kPadded], lfp[kPadded];
    };
    RowGeometry geometry[kMaxCorners];
    // The corners' flags, bit i of word j for corner (i, j): it sees the ground; it lies
    // within a cell's diagonal of the sun's disc (only where the disc is drawn); it lies in
    // the horizon's band (below); it is shaded. plainSky and plainGround: sky, or ground
    // outside the horizon's band, not near the sun (a sky or ground block's corner).
    std::uint32_t groundBits[kMaxCorners], sunBits[kMaxCorners], horizonBits[kMaxCorners], shadedBits[kMaxCorners];
    [[maybe_unused]] std::uint32_t plainSky[kMaxCorners], plainGround[kMaxCorners];  // read by the SSE2 blocks
    static_assert(kMaxCorners <= 32, "a row's flags in one word");
    auto bit = [](const std::uint32_t* word, int i, int j) { return (word[j] >> i & 1u) != 0; };
    // Near the horizon the ground's 1/w curves too fast (the sphere's, not a plane's) for
    // interpolation across a cell: there the depth is computed per pixel.
    const float horizonBand = kHorizonBandCells * static_cast<float>(G) * bg.pixelAngleRad;
    Corner corner[kMaxCorners][kMaxCorners];
    // The corners' geometry a row at a time, four rays at a time; a corner's shading (the
    // sky table, or the ground's textures and haze) is done when a cell needs it.
    const Environment& env = bg.env;
#if defined(__SSE2__)
    // The tile's colour rows are written whole below; asking for their lines now, while the
    // corners are computed, hides the misses of the stores (the image is larger than the cache).
    for (int y = y0; y < y1; ++y) {
        const char* row = reinterpret_cast<const char*>(target.colour + static_cast<std::size_t>(y) *
                                                                            static_cast<std::size_t>(target.width));
        for (int x = x0; x < x1; x += 16)
            _mm_prefetch(reinterpret_cast<const char*>(row + 4 * static_cast<std::size_t>(x)), _MM_HINT_T0);
    }
#endif
    const CornerConstants geo = cornerConstants(bg);
    for (int j = 0; j < ny; ++j) {
        RowGeometry& g = geometry[j];
        float *mu = g.mu, *cg = g.cg, *t = g.t, *gx = g.gx, *gy = g.gy, *invW = g.invW, *lfp = g.lfp;
        const glm::vec3 rowRay = bg.rayOrigin + static_cast<float>(y0 + j * G) * bg.rayDy;
        cornerGeometryN<kPadded>(rowRay, bg.rayDx, x0, G, geo, mu, cg, t, invW, gx, gy, lfp);
        std::uint32_t ground = 0, sun = 0, horizon = 0;
#if defined(__SSE2__)
        for (int i = 0; i < nx; i += 4) {
            const __m128 m = _mm_loadu_ps(mu + i);
            const __m128 sees = env.drawGround ? _mm_cmplt_ps(m, _mm_set1_ps(bg.horizonMu)) : _mm_setzero_ps();
            _mm_storeu_ps(invW + i, _mm_and_ps(sees, _mm_loadu_ps(invW + i)));
            ground |= static_cast<std::uint32_t>(_mm_movemask_ps(sees)) << i;
            sun |=
                static_cast<std::uint32_t>(_mm_movemask_ps(_mm_cmpgt_ps(_mm_loadu_ps(cg + i), _mm_set1_ps(nearSunCos))))
                << i;
            horizon |=
                static_cast<std::uint32_t>(_mm_movemask_ps(_mm_cmpgt_ps(m, _mm_set1_ps(bg.horizonMu - horizonBand))))
                << i;
        }
#else
        for (int i = 0; i < nx; ++i) {
            const bool sees = env.drawGround && mu[i] < bg.horizonMu;
            if (!sees) invW[i] = 0.0f;
            ground |= sees ? 1u << i : 0u;
            sun |= cg[i] > nearSunCos ? 1u << i : 0u;
            horizon |= mu[i] > bg.horizonMu - horizonBand ? 1u << i : 0u;
        }
#endif
        const std::uint32_t row = (1u << nx) - 1u;
        if (!env.drawSunDisc) sun = 0;
        groundBits[j] = ground & row;
        sunBits[j] = sun & row;
        horizonBits[j] = horizon & row;
        shadedBits[j] = 0;
        plainSky[j] = ~ground & ~sun & row;
        plainGround[j] = ground & ~sun & ~horizon & row;
#if defined(__SSE2__)
        // The ground corners are shaded here, four at a time (nearly every one is needed);
        // the sky's are shaded when a cell or block needs them (a sky block uses four of
        // its nine corners).
        for (int i = 0; i < nx; i += 4) {
            const auto lanes = static_cast<int>(groundBits[j] >> i & 15u);
            if (lanes == 0) continue;
            shadedBits[j] |= static_cast<std::uint32_t>(lanes) << i;
            __m128 colour[4];
            shadeGround4(bg, gx + i, gy + i, lfp + i, t + i, cg + i, log2Spacing, lanes, colour);
            for (int k = 0; k < 4; ++k) {
                if (!(lanes >> k & 1)) continue;
                Corner& c = corner[j][i + k];
                c.colour = toVec3(colour[k]);
                c.packed = packLanes(colour[k]);
            }
        }
#endif
    }
    auto shade = [&](int i, int j) {
        if (bit(shadedBits, i, j)) return;
        shadedBits[j] |= 1u << i;
        Corner& c = corner[j][i];
        const RowGeometry& g = geometry[j];
#if defined(__SSE2__)
        // The ground's corners were shaded with their row (shadeGround4).
        SKYLIT_DCHECK(!bit(groundBits, i, j));
        const __m128 colour = skyColour4(bg.sky, skyCosTheta(bg, g.mu[i]), g.cg[i]);
        c.colour = toVec3(colour);
        c.packed = packLanes(colour);
#else
        c.colour = cornerColour(bg, bit(groundBits, i, j), g.mu[i], g.cg[i], g.t[i], g.gx[i], g.gy[i], g.lfp[i],
                                log2Spacing);
        c.packed = packRgba8(c.colour);
#endif
    };
    constexpr float kInv = 1.0f / static_cast<float>(G);
#if defined(__SSE2__)
    // A full ground cell away from the horizon and the sun: the colours and 1/w bilinear
    // between its shaded corners.
    auto groundCell = [&](int i, int j) {
        const Corner &a = corner[j][i], &b = corner[j][i + 1], &c = corner[j + 1][i], &d = corner[j + 1][i + 1];
        const int cx0 = x0 + i * G, cy0 = y0 + j * G;
        fillCell(a.packed, b.packed, c.packed, d.packed, target, cx0, cy0);
        // The scalar loop of cell()'s wl, wr and wstep for the four rows at once (v = 0, 1/4, 2/4,
        // 3/4 exactly), then each row from its lane: the same operations, so the same bits.
        static_assert(G == 4, "one lane a cell row");
        const __m128 v = _mm_setr_ps(0.0f, kInv, 2.0f * kInv, 3.0f * kInv);
        const float *top = geometry[j].invW + i, *bottom = geometry[j + 1].invW + i;
        const __m128 aw = _mm_set1_ps(top[0]), bw = _mm_set1_ps(top[1]);
        const __m128 wl = _mm_add_ps(aw, _mm_mul_ps(_mm_sub_ps(_mm_set1_ps(bottom[0]), aw), v));
        const __m128 wr = _mm_add_ps(bw, _mm_mul_ps(_mm_sub_ps(_mm_set1_ps(bottom[1]), bw), v));
        const __m128 wstep = _mm_mul_ps(_mm_sub_ps(wr, wl), _mm_set1_ps(kInv));
        const __m128 lane = _mm_setr_ps(0.0f, 1.0f, 2.0f, 3.0f), nearM = _mm_set1_ps(bg.nearM);
        float* const depth0 = target.depthRow(cy0) + cx0;
        const auto depthStride = static_cast<std::size_t>(target.depthStride);
        auto row = [&](int k, __m128 l, __m128 st) {
            _mm_storeu_ps(depth0 + static_cast<std::size_t>(k) * depthStride,
                          _mm_mul_ps(nearM, _mm_add_ps(l, _mm_mul_ps(st, lane))));
        };
        row(0, _mm_shuffle_ps(wl, wl, _MM_SHUFFLE(0, 0, 0, 0)), _mm_shuffle_ps(wstep, wstep, _MM_SHUFFLE(0, 0, 0, 0)));
        row(1, _mm_shuffle_ps(wl, wl, _MM_SHUFFLE(1, 1, 1, 1)), _mm_shuffle_ps(wstep, wstep, _MM_SHUFFLE(1, 1, 1, 1)));
        row(2, _mm_shuffle_ps(wl, wl, _MM_SHUFFLE(2, 2, 2, 2)), _mm_shuffle_ps(wstep, wstep, _MM_SHUFFLE(2, 2, 2, 2)));
        row(3, _mm_shuffle_ps(wl, wl, _MM_SHUFFLE(3, 3, 3, 3)), _mm_shuffle_ps(wstep, wstep, _MM_SHUFFLE(3, 3, 3, 3)));
    };
#endif
    auto cell = [&](int i, int j) {
        Corner& a = corner[j][i];
        Corner& b = corner[j][i + 1];
        Corner& c = corner[j + 1][i];
        Corner& d = corner[j + 1][i + 1];
        const int cx0 = x0 + i * G, cy0 = y0 + j * G;
        const int cx1 = std::min(cx0 + G, x1), cy1 = std::min(cy0 + G, y1);
        const std::uint32_t seen = (groundBits[j] >> i & 3u) | (groundBits[j + 1] >> i & 3u) << 2;
        const bool same = seen == 0u || seen == 15u;
        const bool sun = ((sunBits[j] | sunBits[j + 1]) >> i & 3u) != 0u;
        if (!same || sun) {
            for (int y = cy0; y < cy1; ++y) {
                std::uint32_t* row = target.colour +
                                     static_cast<std::size_t>(y) * static_cast<std::size_t>(target.width);
                float* depthRow = target.depthRow(y);
                for (int x = cx0; x < cx1; ++x) row[x] = packRgba8(backgroundPixel(bg, x, y, depthRow[x]));
            }
            return;
        }
        shade(i, j), shade(i + 1, j), shade(i, j + 1), shade(i + 1, j + 1);
        const bool exactDepth = seen == 15u && ((horizonBits[j] | horizonBits[j + 1]) >> i & 3u) != 0u;
#if defined(__SSE2__)
        if (cx1 - cx0 == G && cy1 - cy0 == G) {
            if (exactDepth) {
                fillCell(a.packed, b.packed, c.packed, d.packed, target, cx0, cy0);
                static_assert(G == 4, "one groundDepth4 a cell row");
                for (int y = cy0; y < cy1; ++y) groundDepth4(bg, cx0, y, target.depthRow(y) + cx0);
                return;
            }
            groundCell(i, j);
            return;
        }
#endif
        for (int y = cy0; y < cy1; ++y) {
            const float v = static_cast<float>(y - cy0) * kInv;
            const glm::vec3 left = a.colour + (c.colour - a.colour) * v;
            const glm::vec3 right = b.colour + (d.colour - b.colour) * v;
            const glm::vec3 step = (right - left) * kInv;
            const float aw = geometry[j].invW[i], bw = geometry[j].invW[i + 1];
            const float cw = geometry[j + 1].invW[i], dw = geometry[j + 1].invW[i + 1];
            const float wl = aw + (cw - aw) * v, wr = bw + (dw - bw) * v;
            const float wstep = (wr - wl) * kInv;
            std::uint32_t* row = target.colour + static_cast<std::size_t>(y) * static_cast<std::size_t>(target.width);
            float* depthRow = target.depthRow(y);
            if (exactDepth) {
                for (int x = cx0; x < cx1; ++x) {
                    row[x] = packRgba8(left + step * static_cast<float>(x - cx0));
                    depthRow[x] = groundDepth(bg, x, y);
                }
                continue;
            }
            if (cx1 - cx0 == G) {
                for (int k = 0; k < G; k += 4) packCellRow(left + step * static_cast<float>(k), step, row + cx0 + k);
                for (int k = 0; k < G; ++k) depthRow[cx0 + k] = bg.nearM * (wl + wstep * static_cast<float>(k));
                continue;
            }
            for (int x = cx0; x < cx1; ++x) {
                const auto u = static_cast<float>(x - cx0);
                row[x] = packRgba8(left + step * u);
                depthRow[x] = bg.nearM * (wl + wstep * u);
            }
        }
    };
    // Blocks of 2 x 2 cells that are sky at all nine corners and not near the sun are
    // filled from their four outer corners alone: the sky is smooth, and its table lookups
    // are most of a sky cell's cost. Blocks of plain ground cells go without the per-cell
    // tests; other blocks go cell by cell.
    for (int j = 0; j + 1 < ny; j += 2)
        for (int i = 0; i + 1 < nx; i += 2) {
#if defined(__SSE2__)
            if (i + 2 < nx && j + 2 < ny && x0 + (i + 2) * G <= x1 && y0 + (j + 2) * G <= y1) {
                if (((plainSky[j] & plainSky[j + 1] & plainSky[j + 2]) >> i & 7u) == 7u) {
                    shade(i, j), shade(i + 2, j), shade(i, j + 2), shade(i + 2, j + 2);
                    const Corner &a = corner[j][i], &b = corner[j][i + 2], &c = corner[j + 2][i],
                                 &d = corner[j + 2][i + 2];
                    const int bx0 = x0 + i * G, by0 = y0 + j * G;
                    fillBlock8(a.packed, b.packed, c.packed, d.packed, target, bx0, by0);
                    float* depthRow = target.depthRow(by0) + bx0;
                    for (int k = 0; k < 2 * G; ++k, depthRow += target.depthStride) {
                        _mm_storeu_ps(depthRow, _mm_setzero_ps());
                        _mm_storeu_ps(depthRow + 4, _mm_setzero_ps());
                    }
                    continue;
                }
                if (((plainGround[j] & plainGround[j + 1] & plainGround[j + 2]) >> i & 7u) == 7u) {
                    groundCell(i, j), groundCell(i + 1, j), groundCell(i, j + 1), groundCell(i + 1, j + 1);
                    continue;
                }
            }
#endif
            for (int jj = j; jj < std::min(j + 2, ny - 1); ++jj)
                for (int ii = i; ii < std::min(i + 2, nx - 1); ++ii) cell(ii, jj);
        }
}

std::uint32_t backgroundCorner(const BackgroundFrame& bg, int x, int y, bool& ground) {
    float mu = 0.0f, cg = 0.0f, t = 0.0f, invW = 0.0f, gx = 0.0f, gy = 0.0f, lfp = 0.0f;
    cornerGeometry1(bg.rayOrigin + static_cast<float>(y) * bg.rayDy, bg.rayDx, x, cornerConstants(bg), mu, cg, t, invW,
                    gx, gy, lfp);
    ground = bg.env.drawGround && mu < bg.horizonMu;
    return packRgba8(
        cornerColour(bg, ground, mu, cg, t, gx, gy, lfp, std::log2(static_cast<float>(kBackgroundCellPx))));
}

void hazeObjects(const BackgroundFrame& bg, int x0, int x1, int y0, int y1, const BackgroundTarget& target,
                 const float* backgroundDepth) {
    if (!(bg.extinctionPerM > 0.0f)) return;
    // The haze's colour varies slowly across the image: it is taken every kStep pixels of a
    // row and interpolated between (within 1/255 of per pixel: the horizon's colour changes
    // by less than that over kStep pixels but within a few pixels of the sun's azimuth).
    constexpr int kStep = 4, kSamples = kTileSizePx / kStep + 1;
    for (int y = y0; y < y1; ++y) {
        std::uint32_t* row = target.colour + static_cast<std::size_t>(y) * static_cast<std::size_t>(target.width);
        const float* depthRow = target.depthRow(y);
        const float* before = backgroundDepth + static_cast<std::size_t>(y - y0) * kTileSizePx - x0;
        const glm::vec3 rowRay = bg.rayOrigin + static_cast<float>(y) * bg.rayDy;
        glm::vec3 horizon[kSamples];
        int sampled = -1;  // samples [0, sampled] are filled
        int x = x0;
#if defined(__SSE2__)
        static_assert(kStep == 4, "four lanes a step");
        for (; x + 4 <= x1; x += 4) {
            const __m128 depth = _mm_loadu_ps(depthRow + x);
            const __m128 drawn = _mm_and_ps(_mm_cmpneq_ps(depth, _mm_loadu_ps(before + x)),
                                            _mm_cmpgt_ps(depth, _mm_setzero_ps()));
            const int mask = _mm_movemask_ps(drawn);
            if (mask == 0) continue;
            const int i = (x - x0) / kStep;
            for (; sampled < i + 1; ++sampled) {
                const glm::vec3 d = glm::normalize(rowRay + static_cast<float>(x0 + (sampled + 1) * kStep) * bg.rayDx);
                horizon[sampled + 1] = horizonColour(bg, glm::dot(d, bg.env.towardSun));
            }
            const __m128 lane = _mm_setr_ps(0.0f, 1.0f, 2.0f, 3.0f);
            const __m128 u = _mm_mul_ps(lane, _mm_set1_ps(1.0f / kStep));
            const __m128 fx = _mm_add_ps(_mm_set1_ps(static_cast<float>(x)), lane);
            auto comp = [&](float o, float dx) { return _mm_add_ps(_mm_set1_ps(o), _mm_mul_ps(fx, _mm_set1_ps(dx))); };
            const __m128 rx = comp(rowRay.x, bg.rayDx.x), ry = comp(rowRay.y, bg.rayDx.y),
                         rz = comp(rowRay.z, bg.rayDx.z);
            const __m128 len = _mm_sqrt_ps(
                _mm_add_ps(_mm_add_ps(_mm_mul_ps(rx, rx), _mm_mul_ps(ry, ry)), _mm_mul_ps(rz, rz)));
            const __m128 distance = _mm_div_ps(_mm_mul_ps(_mm_set1_ps(bg.nearM), len), depth);
            const __m128 keep = fastExp4(_mm_mul_ps(_mm_set1_ps(-bg.extinctionPerM), distance));
            const __m128i c = _mm_loadu_si128(reinterpret_cast<const __m128i*>(row + x));
            const __m128i byte = _mm_set1_epi32(0xFF);
            const __m128 inv255 = _mm_set1_ps(1.0f / 255.0f);
            __m128i out = _mm_set1_epi32(static_cast<int>(0xFF000000u));
            for (int k = 0; k < 3; ++k) {
                const __m128 h0 = _mm_set1_ps(horizon[i][k]), h1 = _mm_set1_ps(horizon[i + 1][k]);
                const __m128 h = _mm_add_ps(h0, _mm_mul_ps(_mm_sub_ps(h1, h0), u));
                const __m128 v = _mm_mul_ps(_mm_cvtepi32_ps(_mm_and_si128(_mm_srli_epi32(c, 8 * k), byte)), inv255);
                __m128 m = _mm_add_ps(h, _mm_mul_ps(_mm_sub_ps(v, h), keep));
                m = _mm_min_ps(_mm_max_ps(m, _mm_setzero_ps()), _mm_set1_ps(1.0f));
                const __m128i q = _mm_cvttps_epi32(_mm_add_ps(_mm_mul_ps(m, _mm_set1_ps(255.0f)), _mm_set1_ps(0.5f)));
                out = _mm_or_si128(out, _mm_slli_epi32(q, 8 * k));
            }
            const __m128i keepMask = _mm_castps_si128(drawn);
            const __m128i blended = _mm_or_si128(_mm_and_si128(keepMask, out), _mm_andnot_si128(keepMask, c));
            _mm_storeu_si128(reinterpret_cast<__m128i*>(row + x), blended);
        }
#endif
        for (; x < x1; ++x) {
            const float depth = depthRow[x];
            if (depth == before[x] || !(depth > 0.0f)) continue;
            const int i = (x - x0) / kStep;
            for (; sampled < i + 1; ++sampled) {
                const glm::vec3 d = glm::normalize(rowRay + static_cast<float>(x0 + (sampled + 1) * kStep) * bg.rayDx);
                horizon[sampled + 1] = horizonColour(bg, glm::dot(d, bg.env.towardSun));
            }
            const glm::vec3 h = horizon[i] + (horizon[i + 1] - horizon[i]) *
                                                 (static_cast<float>(x - x0 - i * kStep) * (1.0f / kStep));
            // The ray's view-space z is -1, so its distance factor is its length.
            const glm::vec3 r = rowRay + static_cast<float>(x) * bg.rayDx;
            const float distance = bg.nearM * std::sqrt(r.x * r.x + r.y * r.y + r.z * r.z) / depth;
            const float keep = fastExp(-bg.extinctionPerM * distance);
            const std::uint32_t c = row[x];
            const glm::vec3 rgb(static_cast<float>(c & 0xFFu), static_cast<float>((c >> 8) & 0xFFu),
                                static_cast<float>((c >> 16) & 0xFFu));
            row[x] = packRgba8(h + (rgb * (1.0f / 255.0f) - h) * keep);
        }
    }
}

glm::dvec3 backgroundReference(const BackgroundFrame& bg, const SkyModel& model, double x, double y, double* depth) {
    const Environment& env = bg.env;
    const glm::dvec3 up = glm::normalize(glm::dvec3(env.up)), sun = glm::normalize(glm::dvec3(env.towardSun));
    const glm::dvec3 d = glm::normalize(glm::dvec3(bg.rayOrigin) + x * glm::dvec3(bg.rayDx) + y * glm::dvec3(bg.rayDy));
    const double mu = glm::dot(d, up), cg = glm::dot(d, sun);
    const double eyeH = std::max(static_cast<double>(env.eyeHeightM), 0.01);
    const double rg = env.groundRadiusM, rh = rg + eyeH;
    const double horizonMu = -std::sqrt(eyeH * (2.0 * rg + eyeH)) / rh;
    if (depth) *depth = 0.0;
    if (!env.drawGround || mu >= horizonMu) {
        const double offset = env.drawGround ? horizonMu : 0.0;
        glm::dvec3 c = model.displayRgb(std::max((mu - offset) / (1.0 - offset), 0.0), cg);
        const double gamma = std::acos(std::clamp(cg, -1.0, 1.0));
        if (env.drawSunDisc && gamma < kSunAngularRadiusRad) c = glm::dvec3(env.sunDiscColour);
        return c;
    }
    // |e + t d - c|^2 = rg^2 with e - c = rh up: the nearer root.
    const double b = rh * mu;
    const double t = -b - std::sqrt(b * b - eyeH * (2.0 * rg + eyeH));
    const glm::dvec3 n = glm::normalize(rh * up + t * d);
    const double footprint = t * bg.pixelAngleRad / std::max(-glm::dot(d, n), 1e-4);
    const double gx = env.eyeTextureM.x + t * d.x, gy = env.eyeTextureM.y + t * d.y;
    float fields[3], detail[1];
    const GroundTextures& tex = groundTextures();
    const auto fp = static_cast<float>(std::log2(footprint));
    tex.fields.sampleLog2(static_cast<float>(gx), static_cast<float>(gy), fp, fields);
    tex.detail.sampleLog2(static_cast<float>(gx), static_cast<float>(gy), fp, detail);
    const double fade = std::clamp(double(kDetailFadeLod) + 1.0 - (double(fp) - double(tex.detail.log2TexelM)), 0.0,
                                   1.0);
    detail[0] = static_cast<float>(double(tex.detailMean) + (double(detail[0]) - double(tex.detailMean)) * fade);
    glm::dvec3 c = glm::dvec3(env.groundLitColour) * glm::dvec3(fields[0], fields[1], fields[2]) * double(detail[0]);
    if (env.visibilityM > 0.0f) {
        const glm::dvec3 horizon = model.displayRgb(0.0, cg);
        c = horizon + (c - horizon) * std::exp(-3.912 / env.visibilityM * t);
    }
    if (depth) *depth = bg.nearM / (t * glm::dot(d, glm::dvec3(bg.viewForward)));
    return c;
}

}  // namespace skylit::render::detail
