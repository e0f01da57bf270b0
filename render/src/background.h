// The background pass: per pixel, the sky or the ground (with its haze) and the ground's
// depth, written before a tile's triangles (render/environment.h says what is drawn).
// BackgroundFrame holds the constants of one frame; fillBackgroundRow fills one pixel row
// of a tile. Every pixel is a function of its own coordinates and the frame's constants
// alone, so the image does not depend on the tiling or the thread count.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include "render/environment.h"
#include "render/limits.h"
#include "render/sky.h"
#include "render/types.h"

namespace skylit::render::detail {

// A square tiling texture with its box-filtered mip chain. `channels` floats per texel.
struct MipTexture {
    int size = 0;  // level 0 is size x size, a power of two
    int channels = 1;
    float texelM = 1.0f;  // metres per texel at level 0
    std::vector<std::vector<float>> levels;
    float invTexelM = 1.0f, log2TexelM = 0.0f;  // set by finish()
    void finish() {
        invTexelM = 1.0f / texelM;
        log2TexelM = std::log2(texelM);
    }
    // Trilinear lookup at (xM, yM) metres for a footprint of footprintM metres per pixel:
    // bilinear in the two levels about log2(footprint / texel), weighted between them.
    // Wraps at the period size * texelM. out: `channels` floats.
    void sample(float xM, float yM, float footprintM, float* out) const;
    void sampleLog2(float xM, float yM, float log2FootprintM, float* out) const;
};

// The ground's two textures, made once per process from a fixed seed: `fields` (16 m
// texels, period 8192 m: an RGB factor on the ground's colour, fields 100-500 m wide) and
// `detail` (1 m texels, period 256 m: brightness noise, the cue of motion low over it).
struct GroundTextures {
    MipTexture fields, detail;
    float detailMean = 1.0f;  // the detail's 1 x 1 level
};
// The detail texture's level from which it fades, over one level, to its mean.
inline constexpr float kDetailFadeLod = 4.0f;
const GroundTextures& groundTextures();

struct BackgroundFrame {
    Environment env;
    SkyTable sky;
    // The unnormalized ray through pixel (x, y)'s centre is rayOrigin + x * rayDx + y * rayDy
    // (render frame); viewForward is the view's -Z in the render frame.
    glm::vec3 rayOrigin{0.0f}, rayDx{0.0f}, rayDy{0.0f}, viewForward{0.0f, 0.0f, -1.0f};
    float nearM = 0.1f;
    float pixelAngleRad = 0.001f;                  // angle one pixel spans at the image centre
    float horizonMu = 0.0f;                        // up . dir at the ground's horizon (negative: it dips)
    float extinctionPerM = 0.0f;                   // 3.912 / visibility, 0 for none
    float cosSunOuter = 1.0f, cosSunInner = 1.0f;  // the disc's anti-aliased edge
    // What the table was built for (prepareBackground rebuilds it when these change).
    long skyKey = -1000000;
    float skyTurbidity = -1.0f;
};

// The frame's constants; the sky table is built anew only when the sun's elevation moves by
// more than kSkyElevationStepDeg (the table is a function of the elevation rounded to it,
// so frames do not depend on which frame came first).
inline constexpr double kSkyElevationStepDeg = 0.05;
void prepareBackground(const FrameDesc& frame, int width, int height, BackgroundFrame& out);

// One pixel, evaluated in full (float): its display colour and reversed-Z depth (0 for the sky).
glm::vec3 backgroundPixel(const BackgroundFrame& bg, int x, int y, float& depth);

// The pixels [x0, x1) x [y0, y1) of one tile, x0 and y0 multiples of kBackgroundCellPx.
// The fast path: the background is shaded in full at the corners of kBackgroundCellPx-square
// cells (the ground's textures filtered for the cell's spacing, not the pixel's, so that
// the samples do not alias), and each cell's colours and 1/w are interpolated bilinearly
// (1/w is affine in screen space on a plane, so the depth is exact there). A cell that
// holds the horizon or lies near the sun's disc is shaded per pixel (backgroundPixel).
// The cost: the ground's texture detail is that of a quarter-resolution image, upsampled.
// Error against backgroundPixel: tests/render/test_background.cpp.
inline constexpr int kBackgroundCellPx = 4;
// Cells within this many cell heights of the horizon take the ground's depth per pixel.
inline constexpr float kHorizonBandCells = 6.0f;
struct BackgroundTarget {
    std::uint32_t* colour = nullptr;
    int width = 0;
    float* depth = nullptr;
    int depthStride = 0, depthX0 = 0, depthY0 = 0;
    float* depthRow(int y) const { return depth + static_cast<std::ptrdiff_t>(y - depthY0) * depthStride - depthX0; }
};
void fillBackgroundTile(const BackgroundFrame& bg, int x0, int x1, int y0, int y1, const BackgroundTarget& target);

// Aerial perspective on what the tile's triangles drew: each pixel whose depth differs from
// the background's (backgroundDepth, the tile's depth as fillBackgroundTile left it, row
// stride kTileSizePx) is faded toward the horizon's colour in its direction by
// exp(-extinction * distance), the distance taken from its depth. Per pixel, so it is the
// same for every shading mode and exact across a triangle (a per-vertex haze would be
// interpolated); it costs only where objects are drawn.
void hazeObjects(const BackgroundFrame& bg, int x0, int x1, int y0, int y1, const BackgroundTarget& target,
                 const float* backgroundDepth);

// The same pixel, slowly: double precision, SkyModel instead of the table, for tests.
glm::dvec3 backgroundReference(const BackgroundFrame& bg, const SkyModel& model, double x, double y,
                               double* depth = nullptr);

}  // namespace skylit::render::detail
