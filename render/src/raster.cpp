// The per-pixel loops of every mode. One template holds the coverage walk, depth test and
// attribute planes; the shading of each mode is a small functor, so all modes share one
// geometry path and their images differ only in shading.
#include "raster.h"

#include <algorithm>
#include <cmath>

#include "render/shading.h"

namespace skylit::render::detail {

namespace {

struct Plane {
    float a0, dx, dy;  // value at the pixel (0,0) centre, and per-pixel steps
};

// Shading functors: colour from interpolated attributes a[].
struct ShadeFlat {
    std::uint32_t packed;
    std::uint32_t operator()(const float*, float*) const { return packed; }
};

struct ShadeGouraud {
    std::uint32_t operator()(const float* a, float*) const { return packRgba8({a[0], a[1], a[2]}); }
};

struct ShadePhong {
    const ObjectShading* sh;
    std::uint32_t operator()(const float* a, float* specOut) const {
        const glm::vec3 n = glm::normalize(glm::vec3(a[0], a[1], a[2]));
        const glm::vec3 v = glm::normalize(-glm::vec3(a[3], a[4], a[5]));
        glm::vec3 diffuse(sh->ambientTerm);
        glm::vec3 spec(0.0f);
        for (int l = 0; l < sh->lightCount; ++l) {
            diffuse += sh->kd * std::max(glm::dot(n, sh->towardLight[l]), 0.0f) * sh->lightColour[l];
            const HalfVector hv = halfVector(sh->towardLight[l], v);
            const float s = sh->ks * hv.weight * powLobe(std::max(glm::dot(n, hv.h), 0.0f), sh->shininess);
            if (l == 0 && specOut) *specOut = s;
            spec += s * sh->lightColour[l];
        }
        return packRgba8(sh->colour * diffuse + spec);
    }
};

// Texel index for texture coordinates (u, v) as transformVertices wrote them.
template <TextureLayout L>
inline int texIndex(float u, float v, int m, int side) {
    if constexpr (L == TextureLayout::Full) {
        const int i = std::min(static_cast<int>(u), m - 1);
        const int j = std::min(static_cast<int>(v), m - 1);
        return std::max(j, 0) * m + std::max(i, 0);
    } else if constexpr (L == TextureLayout::Quadrant) {
        const float o = (m & 1) ? 0.5f : 0.0f;
        const int i = std::min(static_cast<int>(std::fabs(u) + o), side - 1);
        const int j = std::min(static_cast<int>(std::fabs(v) + o), side - 1);
        return j * side + i;
    } else {
        return std::min(static_cast<int>(u * u + v * v), side);
    }
}

template <TextureFormat F>
inline float texFetch(const void* table, int k) {
    if constexpr (F == TextureFormat::F32) {
        return static_cast<const float*>(table)[k];
    } else {
        return static_cast<const std::uint8_t*>(table)[k] * (1.0f / 255.0f);
    }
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
    std::uint32_t operator()(const float* a, float*) const {
        glm::vec3 c = sh->colour * sh->ambientTerm;
        for (int l = 0; l < sh->lightCount; ++l) {
            const int k = texIndex<L>(a[2 * l], a[2 * l + 1], m, side);
            const float t = sh->kd * texFetch<F>(diff, k) + sh->specWeight[l] * texFetch<F>(spec, k);
            if (t >= sh->highlightThreshold) {
                c += sh->lightColour[l];
            } else {
                c += sh->colour * sh->lightColour[l] * std::max(t - sh->ambientTerm, 0.0f);
            }
        }
        return packRgba8(c);
    }
};

// The paper, corrected: diffuse exact per vertex (interpolated), specular from the texture.
template <TextureLayout L, TextureFormat F>
struct ShadeLightTexSplit {
    const ObjectShading* sh;
    const void* spec;
    int m, side;
    std::uint32_t operator()(const float* a, float*) const {
        glm::vec3 c(a[0], a[1], a[2]);
        for (int l = 0; l < sh->lightCount; ++l) {
            const int k = texIndex<L>(a[3 + 2 * l], a[4 + 2 * l], m, side);
            c += (sh->specWeight[l] * texFetch<F>(spec, k)) * sh->lightColour[l];
        }
        return packRgba8(c);
    }
};

// The shared geometry path: setup, coverage walk, depth test, attribute evaluation.
template <bool kPersp, class Shade>
std::uint64_t rasterWith(const PostVertex* const vin[3], const ObjectShading& sh, int nAttr,
                         const TileRect& rect, const RasterTarget& rt, const Shade& shade) {
    const PostVertex* v[3] = {vin[0], vin[1], vin[2]};
    std::int64_t area = (std::int64_t{v[1]->X} - v[0]->X) * (std::int64_t{v[2]->Y} - v[0]->Y) -
                        (std::int64_t{v[2]->X} - v[0]->X) * (std::int64_t{v[1]->Y} - v[0]->Y);
    if (area == 0) return 0;
    if (area < 0) {  // back face drawn with culling off: reverse so the interior is positive
        std::swap(v[1], v[2]);
        area = -area;
    }
    const std::int64_t X[3] = {v[0]->X, v[1]->X, v[2]->X};
    const std::int64_t Y[3] = {v[0]->Y, v[1]->Y, v[2]->Y};
    constexpr std::int64_t one = kSubpixelOne, half = kSubpixelOne / 2;

    // Edge k runs from vertex k to k+1: E = A*x + B*y + C, positive inside.
    std::int64_t A[3], B[3], C[3];
    for (int k = 0; k < 3; ++k) {
        const int k1 = (k + 1) % 3;
        const std::int64_t dx = X[k1] - X[k], dy = Y[k1] - Y[k];
        A[k] = -dy;
        B[k] = dx;
        C[k] = dy * X[k] - dx * Y[k];
        // Top-left rule in y-down screen space: a left edge goes up (dy < 0), a top edge is
        // horizontal going right. Others exclude centres exactly on them.
        const bool topLeft = dy < 0 || (dy == 0 && dx > 0);
        if (!topLeft) C[k] -= 1;
    }

    // Bounding box of covered pixel centres, inside the tile.
    auto ceilDiv = [](std::int64_t a, std::int64_t b) { return a >= 0 ? (a + b - 1) / b : -((-a) / b); };
    auto floorDiv = [](std::int64_t a, std::int64_t b) { return a >= 0 ? a / b : -((-a + b - 1) / b); };
    const int minX = std::max<int>(rect.x0, static_cast<int>(ceilDiv(std::min({X[0], X[1], X[2]}) - half, one)));
    const int maxX = std::min<int>(rect.x1 - 1, static_cast<int>(floorDiv(std::max({X[0], X[1], X[2]}) - half, one)));
    const int minY = std::max<int>(rect.y0, static_cast<int>(ceilDiv(std::min({Y[0], Y[1], Y[2]}) - half, one)));
    const int maxY = std::min<int>(rect.y1 - 1, static_cast<int>(floorDiv(std::max({Y[0], Y[1], Y[2]}) - half, one)));
    if (minX > maxX || minY > maxY) return 0;

    // Attribute planes in pixel units, from the snapped positions.
    const float inv256 = 1.0f / static_cast<float>(one);
    const float x0 = static_cast<float>(X[0]) * inv256, y0 = static_cast<float>(Y[0]) * inv256;
    const float x10 = static_cast<float>(X[1] - X[0]) * inv256, y10 = static_cast<float>(Y[1] - Y[0]) * inv256;
    const float x20 = static_cast<float>(X[2] - X[0]) * inv256, y20 = static_cast<float>(Y[2] - Y[0]) * inv256;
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
    Plane pa[kMaxAttrs];
    for (int q = 0; q < nAttr; ++q) {
        if constexpr (kPersp) {
            pa[q] = plane(v[0]->attr[q] * v[0]->invW, v[1]->attr[q] * v[1]->invW, v[2]->attr[q] * v[2]->invW);
        } else {
            pa[q] = plane(v[0]->attr[q], v[1]->attr[q], v[2]->attr[q]);
        }
    }

    std::uint64_t shaded = 0;
    const std::int64_t px0 = std::int64_t{minX} * one + half;
    float attrs[kMaxAttrs];
    for (int y = minY; y <= maxY; ++y) {
        const std::int64_t py = std::int64_t{y} * one + half;
        std::int64_t e0 = A[0] * px0 + B[0] * py + C[0];
        std::int64_t e1 = A[1] * px0 + B[1] * py + C[1];
        std::int64_t e2 = A[2] * px0 + B[2] * py + C[2];
        const std::int64_t sx0 = A[0] * one, sx1 = A[1] * one, sx2 = A[2] * one;
        const float yc = static_cast<float>(y) + 0.5f;
        const std::size_t row = static_cast<std::size_t>(y) * rt.width;
        bool inside = false;
        for (int x = minX; x <= maxX; ++x, e0 += sx0, e1 += sx1, e2 += sx2) {
            if ((e0 | e1 | e2) < 0) {
                if (inside) break;  // convex: the row's span has ended
                continue;
            }
            inside = true;
            const float xc = static_cast<float>(x) + 0.5f;
            const float invW = pw.a0 + pw.dx * xc + pw.dy * yc;
            const float z = invW * rt.nearM;
            const std::size_t idx = row + x;
            if (rt.depthTest && !(z > rt.depth[idx])) continue;
            if constexpr (kPersp) {
                const float w = 1.0f / invW;
                for (int q = 0; q < nAttr; ++q) attrs[q] = (pa[q].a0 + pa[q].dx * xc + pa[q].dy * yc) * w;
            } else {
                for (int q = 0; q < nAttr; ++q) attrs[q] = pa[q].a0 + pa[q].dx * xc + pa[q].dy * yc;
            }
            rt.depth[idx] = z;
            rt.colour[idx] = shade(attrs, rt.specular ? rt.specular + idx : nullptr);
            if (rt.objectId) rt.objectId[idx] = sh.id;
            if (rt.coverage && rt.coverage[idx] < 255) ++rt.coverage[idx];
            ++shaded;
        }
    }
    return shaded;
}

template <bool kPersp, TextureLayout L, TextureFormat F>
std::uint64_t rasterTextured(const PostVertex* const v[3], const ObjectShading& sh, const TileRect& rect,
                             const RasterTarget& rt) {
    const LightTexture& tex = *sh.texture;
    const bool f32 = F == TextureFormat::F32;
    const void* diff = f32 ? static_cast<const void*>(tex.diffuseF32()) : tex.diffuseU8();
    const void* spec = f32 ? static_cast<const void*>(tex.specularF32()) : tex.specularU8();
    if (sh.mode == ShadingMode::LightTex) {
        return rasterWith<kPersp>(v, sh, sh.attrCount, rect, rt,
                                  ShadeLightTex<L, F>{&sh, diff, spec, tex.desc().size, tex.side()});
    }
    return rasterWith<kPersp>(v, sh, sh.attrCount, rect, rt,
                              ShadeLightTexSplit<L, F>{&sh, spec, tex.desc().size, tex.side()});
}

template <bool kPersp>
std::uint64_t rasterMode(const PostVertex* const v[3], const ObjectShading& sh, std::uint32_t flatColour,
                         const TileRect& rect, const RasterTarget& rt) {
    switch (sh.mode) {
        case ShadingMode::Flat: return rasterWith<kPersp>(v, sh, 0, rect, rt, ShadeFlat{flatColour});
        case ShadingMode::Gouraud: return rasterWith<kPersp>(v, sh, 3, rect, rt, ShadeGouraud{});
        case ShadingMode::Phong: return rasterWith<true>(v, sh, 6, rect, rt, ShadePhong{&sh});
        case ShadingMode::LightTex:
        case ShadingMode::LightTexSplit: break;
    }
    const LightTextureDesc& d = sh.texture->desc();
    const bool f32 = d.format == TextureFormat::F32;
    switch (d.layout) {
        case TextureLayout::Full:
            return f32 ? rasterTextured<kPersp, TextureLayout::Full, TextureFormat::F32>(v, sh, rect, rt)
                       : rasterTextured<kPersp, TextureLayout::Full, TextureFormat::U8>(v, sh, rect, rt);
        case TextureLayout::Quadrant:
            return f32 ? rasterTextured<kPersp, TextureLayout::Quadrant, TextureFormat::F32>(v, sh, rect, rt)
                       : rasterTextured<kPersp, TextureLayout::Quadrant, TextureFormat::U8>(v, sh, rect, rt);
        case TextureLayout::Radial:
            return f32 ? rasterTextured<kPersp, TextureLayout::Radial, TextureFormat::F32>(v, sh, rect, rt)
                       : rasterTextured<kPersp, TextureLayout::Radial, TextureFormat::U8>(v, sh, rect, rt);
    }
    return 0;
}

}  // namespace

std::uint64_t rasterTriangle(const PostVertex* const v[3], const ObjectShading& sh, std::uint32_t flatColour,
                             Interp interp, const TileRect& rect, const RasterTarget& rt) {
    return interp == Interp::Perspective ? rasterMode<true>(v, sh, flatColour, rect, rt)
                                         : rasterMode<false>(v, sh, flatColour, rect, rt);
}

}  // namespace skylit::render::detail
