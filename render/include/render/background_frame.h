// The constants of one frame's background (the sky, the sun's disc, the ground sphere and
// its haze; render/environment.h says what is drawn) and the ground's textures, as the CPU
// background pass computes and reads them. Public so that another backend (the GL backend
// of app/gl_backend.h) draws the same background from the same numbers, computed once, by
// the same code: it calls prepareBackground per frame, uploads BackgroundFrame::sky and the
// levels of groundTextures(), and evaluates per pixel what render/src/background.h's
// backgroundPixel does. The pass itself (tile fill, haze on objects) stays private to render.
// The declarations live in render::detail, beside their definitions in
// render/src/background.cpp, and are named in render by the using-declarations below.
#pragma once

#include <cmath>
#include <vector>

#include <glm/vec3.hpp>

#include "render/environment.h"
#include "render/sky.h"
#include "render/types.h"

namespace skylit::render {
namespace detail {

// A square tiling texture with its box-filtered mip chain. `channels` floats per texel.
// levels[l] is (size >> l) squared texels, row-major (texel (u, v) at v * (size >> l) + u),
// down to 1 x 1; texel u spans [u, u + 1) * texelM * 2^l metres, so its centre is at
// (u + 0.5) * texelM * 2^l.
struct MipTexture {
    int size = 0;  // level 0 is size x size, a power of two
    int channels = 1;
    float texelM = 1.0f;  // metres per texel at level 0
    std::vector<std::vector<float>> levels;
    float invTexelM = 1.0f, log2TexelM = 0.0f;  // set by finish()
    // Set by finish(), four floats a texel, so that the CPU path loads what one bilinear tap
    // reads as one SSE register (the same values, so the same bits): with 3 channels the
    // texel's and a 0; with 1 channel the texel (u, v) and its neighbours (u + 1, v),
    // (u, v + 1), (u + 1, v + 1), wrapped.
    std::vector<std::vector<float>> padded;
    void finish() {
        invTexelM = 1.0f / texelM;
        log2TexelM = std::log2(texelM);
        padded.clear();
        for (std::size_t l = 0; l < levels.size(); ++l) {
            const std::vector<float>& src = levels[l];
            const std::size_t s = static_cast<std::size_t>(size) >> l, n = s * s, m = s - 1;
            std::vector<float>& p = padded.emplace_back(n * 4, 0.0f);
            for (std::size_t i = 0; i < n; ++i) {
                if (channels == 3) {
                    for (std::size_t k = 0; k < 3; ++k) p[4 * i + k] = src[3 * i + k];
                } else if (channels == 1) {
                    const std::size_t u = i % s, v = i / s, u1 = (u + 1) & m, v1 = ((v + 1) & m) * s;
                    p[4 * i] = src[i];
                    p[4 * i + 1] = src[v * s + u1];
                    p[4 * i + 2] = src[v1 + u];
                    p[4 * i + 3] = src[v1 + u1];
                }
            }
        }
    }
    // Trilinear lookup at (xM, yM) metres for a footprint of 2^log2FootprintM metres per pixel:
    // bilinear in the two levels about log2(footprint / texel), weighted between them
    // (lod = clamp(log2FootprintM - log2TexelM, 0, top level), level floor(lod) and the next
    // weighted by its fraction). Wraps at the period size * texelM. out: `channels` floats.
    void sampleLog2(float xM, float yM, float log2FootprintM, float* out) const;
};

// The ground's two textures, made once per process from a fixed seed: `fields` (16 m
// texels, period 8192 m: an RGB factor on the ground's colour, fields 100-500 m wide) and
// `detail` (1 m texels, period 256 m: brightness noise, the cue of motion low over it).
// The ground's colour is Environment::groundLitColour * fields * detail, the detail faded
// to its mean (detailMean, its 1 x 1 level) over one level from kDetailFadeLod: detail' =
// mean + (detail - mean) * clamp(kDetailFadeLod + 1 - lod, 0, 1), lod = log2 footprint -
// log2 texel; it is not sampled where the weight is 0.
struct GroundTextures {
    MipTexture fields, detail;
    float detailMean = 1.0f;
};
inline constexpr float kDetailFadeLod = 4.0f;
const GroundTextures& groundTextures();

// One frame's background constants. All vectors in the render frame (camera-relative).
struct BackgroundFrame {
    Environment env;  // the frame's, with up and towardSun normalized
    SkyTable sky;
    // The unnormalized ray through pixel (x, y)'s centre is rayOrigin + x * rayDx + y * rayDy
    // (pixel centres at integers, y down from the image's top row); viewForward is the
    // view's -Z in the render frame. A point at distance t along the unit ray d has the view
    // depth w = t * dot(d, viewForward) and the reversed-Z depth nearM / w.
    glm::vec3 rayOrigin{0.0f}, rayDx{0.0f}, rayDy{0.0f}, viewForward{0.0f, 0.0f, -1.0f};
    float nearM = 0.1f;
    float pixelAngleRad = 0.001f;  // angle one pixel spans at the image centre
    float horizonMu = 0.0f;        // up . dir at the ground's horizon (negative: it dips)
    // The sky's elevation cosine for the table: max((mu - skyMuOffset) * skyMuScale, 0), so
    // that the sky's horizon lies on the ground's dipped horizon (offset = horizonMu with the
    // ground drawn, else 0; scale = 1 / (1 - offset)). Without it the sky would be the flat
    // horizon colour between the geometric and the dipped horizon, a visible band from altitude.
    float skyMuOffset = 0.0f, skyMuScale = 1.0f;
    float extinctionPerM = 0.0f;                   // 3.912 / visibility, 0 for none
    float cosSunOuter = 1.0f, cosSunInner = 1.0f;  // the disc's anti-aliased edge
    // What the table was built for (prepareBackground rebuilds it when these change; a
    // caller that uploads the table compares them to know when).
    long skyKey = -1000000;
    float skyTurbidity = -1.0f;
};

// The frame's constants for a width x height image; the sky table is built anew only when
// the sun's elevation moves by more than kSkyElevationStepDeg (the table is a function of
// the elevation rounded to it, so frames do not depend on which frame came first). Pass the
// same `out` every frame to keep the table.
inline constexpr double kSkyElevationStepDeg = 0.05;
void prepareBackground(const FrameDesc& frame, int width, int height, BackgroundFrame& out);

}  // namespace detail

using detail::BackgroundFrame;
using detail::GroundTextures;
using detail::groundTextures;
using detail::kDetailFadeLod;
using detail::kSkyElevationStepDeg;
using detail::MipTexture;
using detail::prepareBackground;

}  // namespace skylit::render
