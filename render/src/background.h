// The background pass: per pixel, the sky or the ground (with its haze) and the ground's
// depth, written before a tile's triangles (render/environment.h says what is drawn).
// BackgroundFrame (render/background_frame.h, public for the GL backend) holds the
// constants of one frame; fillBackgroundTile fills a tile. Every pixel is a function of its
// own coordinates and the frame's constants alone, so the image does not depend on the
// tiling or the thread count.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include "render/background_frame.h"
#include "render/environment.h"
#include "render/limits.h"
#include "render/sky.h"
#include "render/types.h"

namespace skylit::render::detail {

// One pixel, evaluated in full (float): its display colour and reversed-Z depth (0 for the
// sky). The reference of the fast path below, the whole pass with
// RenderOptions::backgroundPerPixel, and what the GL backend's background shader computes.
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

// The reference of the fast path's corner shading, one corner at a time in scalar code: the
// RGBA8 colour of the corner at pixel (x, y) (multiples of kBackgroundCellPx) and whether
// it sees the ground. fillBackgroundTile shades the corners four at a time; the top-left
// pixel of each cell it interpolates is its corner's colour, and must be this, bit for bit.
std::uint32_t backgroundCorner(const BackgroundFrame& bg, int x, int y, bool& ground);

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
