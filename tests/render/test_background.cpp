// The sky, the ground sphere and the haze (render/sky.h, render/environment.h,
// render/src/background.h): the table against Preetham's model evaluated in double, the
// fast tile fill against the per-pixel path and a double-precision reference, the ground's
// depth and horizon against closed forms, the haze on an object against Koschmieder's law,
// and the frame's bits against the thread count.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include <glm/geometric.hpp>

#include "background.h"
#include "render/limits.h"
#include "render/renderer.h"
#include "render/shading.h"
#include "render/sky.h"
#include "render_test_util.h"
#include "scene/mesh.h"

namespace skylit::test {
namespace {

using render::SkyModel;
using render::SkyTable;
using render::detail::BackgroundFrame;
using render::detail::BackgroundTarget;

constexpr double kPi = 3.14159265358979323846;

glm::vec3 towardSunAt(double elevationDeg, double azimuthDeg) {
    const double e = elevationDeg * kPi / 180.0, a = azimuthDeg * kPi / 180.0;
    return glm::vec3(glm::dvec3(std::cos(e) * std::sin(a), std::cos(e) * std::cos(a), std::sin(e)));
}

// A frame looking north (render +Y), pitched by pitchDeg, from heightM.
render::FrameDesc frameLookingNorth(double pitchDeg, double heightM, double sunElevationDeg, double sunAzimuthDeg,
                                    float visibilityM = 40000.0f) {
    render::FrameDesc f;
    const double p = pitchDeg * kPi / 180.0;
    f.camera.viewFromRender = viewLookingAlong(glm::vec3(glm::dvec3(0.0, std::cos(p), std::sin(p))), {0, 0, 1});
    f.camera.verticalFovRad = static_cast<float>(50.0 * kPi / 180.0);
    f.camera.nearM = 0.5f;
    render::Environment& e = f.environment;
    e.enabled = true;
    e.up = {0, 0, 1};
    e.towardSun = towardSunAt(sunElevationDeg, sunAzimuthDeg);
    e.eyeHeightM = static_cast<float>(heightM);
    e.visibilityM = visibilityM;
    e.groundLitColour = {0.3f, 0.36f, 0.24f};
    e.eyeTextureM = {1234.5f, 6789.25f};
    return f;
}

struct Image {
    int w, h;
    std::vector<std::uint32_t> colour;
    std::vector<float> depth;
};

Image fillFast(const BackgroundFrame& bg, int w, int h) {
    Image im{w, h, std::vector<std::uint32_t>(static_cast<std::size_t>(w) * h),
             std::vector<float>(static_cast<std::size_t>(w) * h)};
    const BackgroundTarget t{im.colour.data(), w, im.depth.data(), w, 0, 0};
    for (int y0 = 0; y0 < h; y0 += render::kTileSizePx)
        for (int x0 = 0; x0 < w; x0 += render::kTileSizePx)
            render::detail::fillBackgroundTile(bg, x0, std::min(x0 + render::kTileSizePx, w), y0,
                                               std::min(y0 + render::kTileSizePx, h), t);
    return im;
}

TEST(Sky, TableMatchesTheModel) {
    // Over elevations of the sun from -8 to 85 degrees and a grid of view directions, the
    // bilinear table against the model in double: at most 2/255 per channel.
    for (double sunElevation : {-8.0, -2.0, 0.0, 3.0, 10.0, 30.0, 60.0, 85.0}) {
        const SkyModel model(std::sin(sunElevation * kPi / 180.0), 3.0);
        const SkyTable table(model);
        double worst = 0.0;
        glm::dvec2 worstAt{0.0};
        for (int i = 0; i <= 90; ++i)
            for (int j = 0; j <= 180; j += 3) {
                const double ct = i / 90.0, cg = std::cos(j * kPi / 180.0);
                // Only directions that can lie at that angle from the sun.
                const double thetaSun = (90.0 - sunElevation) * kPi / 180.0;
                if (j * kPi / 180.0 < std::fabs(std::acos(ct) - thetaSun)) continue;
                const glm::dvec3 want = model.displayRgb(ct, cg);
                const glm::vec3 got = table.colour(static_cast<float>(ct), static_cast<float>(cg));
                for (int k = 0; k < 3; ++k) {
                    const double e = std::fabs(want[k] - got[k]) * 255.0;
                    if (e > worst) worst = e, worstAt = glm::dvec2(ct, j);
                }
            }
        EXPECT_LE(worst, 2.0) << "sun elevation " << sunElevation << " deg: worst " << worst << "/255 at cos(theta) "
                              << worstAt.x << ", gamma " << worstAt.y << " deg";
    }
}

TEST(Sky, PaddedTableHoldsTheSameEntries) {
    // The background pass reads rgbaData() (four floats an entry); the GL backend and
    // SkyTable::colour read data() (three): the same values, the fourth 0.
    const SkyTable table(SkyModel(std::sin(25.0 * kPi / 180.0), 3.0));
    const std::size_t n = static_cast<std::size_t>(SkyTable::kRows) * SkyTable::kColumns;
    std::size_t differ = 0;
    for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t k = 0; k < 3; ++k) differ += table.rgbaData()[4 * i + k] != table.data()[3 * i + k];
        differ += table.rgbaData()[4 * i + 3] != 0.0f;
    }
    EXPECT_EQ(differ, 0u);
    EXPECT_GT(table.data()[3 * (n - 1) + 2], 0.0f) << "the last entry is filled";
}

TEST(Sky, DaylightHasAGradientAndBrightensTowardTheSun) {
    const SkyModel noon(std::sin(60.0 * kPi / 180.0), 3.0);
    const glm::dvec3 zenith = noon.displayRgb(1.0, std::cos(30.0 * kPi / 180.0));
    EXPECT_GT(zenith.b, zenith.r + 0.1) << "a clear zenith is blue";
    // At 20 degrees of elevation: 10 degrees from the sun against 120 degrees from it.
    const double ct = std::sin(20.0 * kPi / 180.0);
    const glm::dvec3 nearSun = noon.displayRgb(ct, std::cos(10.0 * kPi / 180.0));
    const glm::dvec3 away = noon.displayRgb(ct, std::cos(120.0 * kPi / 180.0));
    EXPECT_GT(nearSun.r + nearSun.g + nearSun.b, away.r + away.g + away.b + 0.3);
    // Toward the horizon the sky whitens: less blue than red-and-green at the same azimuth.
    const double cgZenith = std::cos(30.0 * kPi / 180.0);  // the zenith's angle to the sun
    const glm::dvec3 horizon = noon.displayRgb(0.02, std::cos(95.0 * kPi / 180.0));
    EXPECT_LT(horizon.b - horizon.r, zenith.b - zenith.r - 0.05) << cgZenith;
}

TEST(Sky, TwilightDarkensToTheNightFloor) {
    double last = 1e9;
    for (double e : {5.0, 0.0, -3.0, -6.0, -12.0, -18.0}) {
        const SkyModel m(std::sin(e * kPi / 180.0), 3.0);
        const glm::dvec3 c = m.displayRgb(0.5, 0.5);
        const double sum = c.r + c.g + c.b;
        EXPECT_LT(sum, last) << "elevation " << e;
        last = sum;
    }
    const SkyModel night(std::sin(-18.0 * kPi / 180.0), 3.0);
    const glm::dvec3 c = night.displayRgb(1.0, 0.0);
    for (int k = 0; k < 3; ++k)
        EXPECT_NEAR(c[k], std::pow(SkyModel::kNightFloor[k], 1.0 / 2.2), 2.0 / 255.0) << "channel " << k;
}

// MipTexture's trilinear filter written out on its levels, texel by texel: the reference of
// its padded, one-load-a-tap path (render/src/background.cpp), which must give the same bits.
void trilinearReference(const render::MipTexture& t, float xM, float yM, float log2FootprintM, float* out) {
    const int top = static_cast<int>(t.levels.size()) - 1;
    const float lod = std::clamp(log2FootprintM - t.log2TexelM, 0.0f, static_cast<float>(top));
    const int l0 = std::min(static_cast<int>(lod), top);
    const float wl = lod - static_cast<float>(l0);
    auto bilinear = [&](int level, float* dst) {
        const int s = t.size >> level;
        const float scale = t.invTexelM / static_cast<float>(1 << level);
        const float u = xM * scale - 0.5f, v = yM * scale - 0.5f;
        const auto fu = static_cast<int>(std::floor(u)), fv = static_cast<int>(std::floor(v));
        const float wu = u - static_cast<float>(fu), wv = v - static_cast<float>(fv);
        const std::vector<float>& p = t.levels[static_cast<std::size_t>(level)];
        auto at = [&](int i, int j, int k) {
            const int iu = ((i % s) + s) % s, iv = ((j % s) + s) % s;
            return p[(static_cast<std::size_t>(iv) * static_cast<std::size_t>(s) + static_cast<std::size_t>(iu)) *
                         static_cast<std::size_t>(t.channels) +
                     static_cast<std::size_t>(k)];
        };
        for (int k = 0; k < t.channels; ++k) {
            const float r0 = at(fu, fv, k) + (at(fu + 1, fv, k) - at(fu, fv, k)) * wu;
            const float r1 = at(fu, fv + 1, k) + (at(fu + 1, fv + 1, k) - at(fu, fv + 1, k)) * wu;
            dst[k] = r0 + (r1 - r0) * wv;
        }
    };
    bilinear(l0, out);
    if (wl > 0.0f && l0 < top) {
        float b[4];
        bilinear(l0 + 1, b);
        for (int k = 0; k < t.channels; ++k) out[k] = out[k] + (b[k] - out[k]) * wl;
    }
}

TEST(Background, TextureLookupsAreTheTrilinearFilterBitForBit) {
    // Both ground textures at positions on and off texel centres (negative ones and ones
    // beyond the period, so the wrap is used) and footprints from below a texel to above
    // the top level: sampleLog2 gives the reference's bits.
    const render::GroundTextures& tex = render::groundTextures();
    int checked = 0;
    for (const render::MipTexture* t : {&tex.fields, &tex.detail})
        for (int i = 0; i < 400; ++i) {
            const float period = static_cast<float>(t->size) * t->texelM;
            const float x = (static_cast<float>((i * 7919) % 1000) / 1000.0f - 0.3f) * 2.5f * period;
            const float y = (static_cast<float>((i * 104729) % 1000) / 1000.0f - 0.3f) * 2.5f * period;
            const float lfp = -2.0f + 0.037f * static_cast<float>(i);
            float got[4] = {}, want[4] = {};
            t->sampleLog2(x, y, lfp, got);
            trilinearReference(*t, x, y, lfp, want);
            for (int k = 0; k < t->channels; ++k) {
                EXPECT_EQ(got[k], want[k]) << "channels " << t->channels << " at " << x << "," << y << " lod " << lfp;
                ++checked;
            }
        }
    EXPECT_EQ(checked, 400 * 4);
}

TEST(Background, CellCornersAreTheScalarCornerShadingBitForBit) {
    // The fast path shades its corners four at a time (SIMD over corners); the top-left
    // pixel of each ground cell it interpolates is its corner's colour, which must be the
    // scalar reference's bits: every such corner of five views (with and without haze,
    // ground textures from the detail's levels to the fields' top) is checked.
    struct Case {
        double pitch, height, sunE, sunA;
        float visibilityM;
    };
    int checked = 0;
    for (const Case c : {Case{5, 500, 40, 20, 40000.0f}, Case{-20, 3000, 8, 0, 40000.0f}, Case{10, 12000, -4, 30, 0.0f},
                         Case{-60, 150, 60, 180, 2000.0f}, Case{-10, 1000, 40, 60, 0.0f}}) {
        const int w = 320, h = 200, g = render::detail::kBackgroundCellPx;
        BackgroundFrame bg;
        render::detail::prepareBackground(frameLookingNorth(c.pitch, c.height, c.sunE, c.sunA, c.visibilityM), w, h,
                                          bg);
        const Image fast = fillFast(bg, w, h);
        for (int y = 0; y + g < h; y += g)
            for (int x = 0; x + g < w; x += g) {
                bool ground[4] = {};
                const std::uint32_t want = render::detail::backgroundCorner(bg, x, y, ground[0]);
                render::detail::backgroundCorner(bg, x + g, y, ground[1]);
                render::detail::backgroundCorner(bg, x, y + g, ground[2]);
                render::detail::backgroundCorner(bg, x + g, y + g, ground[3]);
                // A cell that sees the ground at all four corners is interpolated unless it
                // lies near the sun, which these views keep off the ground.
                if (!(ground[0] && ground[1] && ground[2] && ground[3])) continue;
                EXPECT_EQ(fast.colour[static_cast<std::size_t>(y) * w + x], want)
                    << "pitch " << c.pitch << " corner " << x << "," << y;
                ++checked;
            }
    }
    // 5 views of 79 x 49 cells, most of them ground.
    EXPECT_GT(checked, 8000);
}

TEST(Background, FastFillMatchesThePerPixelPath) {
    // The cell interpolation against the per-pixel path. The sky is smooth; the ground's
    // cells are textured at the cell's spacing, so they are softer than per-pixel: the
    // bound is on the mean and on the 99th percentile, 0-255 units, and depth to 1e-3.
    struct Case {
        double pitch, height, sunE, sunA;
    };
    for (const Case c :
         {Case{5, 500, 40, 20}, Case{-20, 3000, 8, 0}, Case{10, 12000, -4, 30}, Case{-60, 150, 60, 180}}) {
        const int w = 320, h = 200;
        BackgroundFrame bg;
        render::detail::prepareBackground(frameLookingNorth(c.pitch, c.height, c.sunE, c.sunA), w, h, bg);
        const Image fast = fillFast(bg, w, h);
        std::vector<int> diffs;
        double sum = 0.0;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                float depth = 0.0f;
                const std::uint32_t want = render::packRgba8(render::detail::backgroundPixel(bg, x, y, depth));
                const std::size_t i = static_cast<std::size_t>(y) * w + x;
                int d = 0;
                for (int k = 0; k < 3; ++k) d = std::max(d, std::abs(channel(want, k) - channel(fast.colour[i], k)));
                diffs.push_back(d);
                sum += d;
                if (depth > 0.0f) {
                    EXPECT_NEAR(fast.depth[i], depth, 1e-4 * depth) << "pixel " << x << "," << y;
                } else {
                    EXPECT_EQ(fast.depth[i], 0.0f) << "pixel " << x << "," << y;
                }
            }
        std::sort(diffs.begin(), diffs.end());
        const int p99 = diffs[diffs.size() * 99 / 100];
        std::printf("pitch %g height %g: mean %.2f p99 %d max %d (0-255)\n", c.pitch, c.height,
                    sum / static_cast<double>(diffs.size()), p99, diffs.back());
        // Measured (2026-12-17): mean 0.02-2.66, 99th percentile 1-14.
        EXPECT_LE(sum / static_cast<double>(diffs.size()), 3.0) << "pitch " << c.pitch << " height " << c.height;
        EXPECT_LE(p99, 16) << "pitch " << c.pitch << " height " << c.height;
    }
}

TEST(Background, PerPixelPathMatchesTheDoubleReference) {
    // The float path (table, fast exp and log2) against double precision and the model.
    for (double height : {2.0, 300.0, 12000.0}) {
        const int w = 160, h = 100;
        BackgroundFrame bg;
        render::detail::prepareBackground(frameLookingNorth(-3, height, 20, 10), w, h, bg);
        const SkyModel model(std::sin(static_cast<double>(render::detail::kSkyElevationStepDeg) *
                                      static_cast<double>(bg.skyKey) * kPi / 180.0),
                             3.0);
        int worst = 0, worstX = -1, worstY = -1;
        int horizonPixels = 0;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                float depth = 0.0f;
                const std::uint32_t got = render::packRgba8(render::detail::backgroundPixel(bg, x, y, depth));
                double refDepth = 0.0;
                const glm::dvec3 ref = render::detail::backgroundReference(bg, model, x, y, &refDepth);
                // The disc's edge is anti-aliased in the float path and hard in the reference.
                const glm::dvec3 dir = glm::normalize(glm::dvec3(bg.rayOrigin) + double(x) * glm::dvec3(bg.rayDx) +
                                                      double(y) * glm::dvec3(bg.rayDy));
                const double gamma = std::acos(std::clamp(glm::dot(dir, glm::dvec3(bg.env.towardSun)), -1.0, 1.0));
                if (std::fabs(gamma - double(render::kSunAngularRadiusRad)) < double(bg.pixelAngleRad)) continue;
                if ((depth > 0.0f) != (refDepth > 0.0)) {
                    ++horizonPixels;  // the float and double horizon may differ by a pixel
                    continue;
                }
                const std::uint32_t want = render::packRgba8(glm::vec3(ref));
                int e = 0;
                for (int k = 0; k < 3; ++k) e = std::max(e, std::abs(channel(want, k) - channel(got, k)));
                if (e > worst) worst = e, worstX = x, worstY = y;
                if (refDepth > 0.0) {
                    EXPECT_NEAR(depth, refDepth, 1e-4 * refDepth) << x << "," << y;
                }
            }
        EXPECT_LE(worst, 3) << "height " << height << " at " << worstX << "," << worstY;
        EXPECT_LE(horizonPixels, w) << "height " << height;  // at most one row's worth
    }
}

TEST(Background, GroundDepthStraightDownIsTheHeight) {
    // Looking straight down from h, the centre pixel's ground lies h away: depth = near / h.
    for (double h : {1.0, 100.0, 5000.0, 12000.0}) {
        render::FrameDesc f = frameLookingNorth(-90, h, 30, 0);
        BackgroundFrame bg;
        render::detail::prepareBackground(f, 64, 64, bg);
        float depth = 0.0f;
        // Pixel centres at 31 and 32 straddle the image centre; the ground there is within
        // h * (1 - cos(half a pixel)) of h.
        render::detail::backgroundPixel(bg, 32, 32, depth);
        const double distance = static_cast<double>(f.camera.nearM) / depth;
        EXPECT_NEAR(distance, h, 2e-4 * h) << "height " << h;
    }
}

TEST(Background, HorizonDipsWithHeight) {
    // The sky/ground boundary in the image's centre column lies at the dip acos(R / (R + h))
    // below the view's horizontal, within a pixel.
    const int w = 64, h = 720;
    for (double height : {10.0, 1000.0, 12000.0}) {
        render::FrameDesc f = frameLookingNorth(0, height, 30, 90);
        BackgroundFrame bg;
        render::detail::prepareBackground(f, w, h, bg);
        int firstGround = -1;
        for (int y = 0; y < h && firstGround < 0; ++y) {
            float depth = 0.0f;
            render::detail::backgroundPixel(bg, w / 2, y, depth);
            if (depth > 0.0f) firstGround = y;
        }
        const double r = bg.env.groundRadiusM;
        const double dip = std::acos(r / (r + height));
        const double fy = 1.0 / std::tan(0.5 * static_cast<double>(f.camera.verticalFovRad));
        const double expectedRow = (1.0 + std::tan(dip) * fy) * 0.5 * h - 0.5;
        EXPECT_NEAR(firstGround, expectedRow, 1.0) << "height " << height << " dip " << dip * 180 / kPi << " deg";
    }
}

TEST(Background, HazeFadesAnObjectByKoschmiedersLaw) {
    // A white flat-shaded square facing the camera at distance D: its pixels are the
    // horizon's colour plus (white - horizon) * exp(-3.912 D / V), within 1/255 plus the
    // 8-bit rounding of the shaded colour.
    scene::TriangleMesh quad;
    quad.positions = {{-50, -50, 0}, {50, -50, 0}, {50, 50, 0}, {-50, 50, 0}};
    quad.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
    quad.indices = {0, 1, 2, 0, 2, 3};
    for (double distance : {500.0, 5000.0, 20000.0}) {
        render::FrameDesc f = frameLookingNorth(0, 2000, 50, 90, 10000.0f);
        render::DrawItem item;
        item.mesh = &quad;
        // Facing the camera (its +Z toward -Y, the camera's back), straight ahead.
        item.renderFromObject = glm::mat4(glm::vec4(1, 0, 0, 0), glm::vec4(0, 0, 1, 0), glm::vec4(0, -1, 0, 0),
                                          glm::vec4(0, static_cast<float>(distance), 0, 1));
        item.material.colour = {1, 1, 1};
        item.material.ambient = 1.0f;
        item.material.diffuse = 0.0f;
        item.material.specular = 0.0f;
        item.mode = render::ShadingMode::Flat;
        f.items.push_back(item);
        f.ambient = 1.0f;
        render::RenderOptions opt;
        opt.threads = 1;
        render::Renderer r(opt);
        render::RenderTarget target;
        r.render(f, 64, 64, target);
        BackgroundFrame bg;
        render::detail::prepareBackground(f, 64, 64, bg);
        const glm::vec3 d = glm::normalize(bg.rayOrigin + 32.0f * bg.rayDx + 32.0f * bg.rayDy);
        // The haze's colour: the sky at the horizon at the pixel's angle to the sun.
        const glm::vec3 horizon = bg.sky.colour(0.0f, glm::dot(d, bg.env.towardSun));
        // The pixel's own distance: the square is a plane at y = D, so along d it is D / d.y.
        const double keep = std::exp(-3.912 / 10000.0 * distance / static_cast<double>(d.y));
        const std::uint32_t got = target.colour[32 * 64 + 32];
        for (int k = 0; k < 3; ++k) {
            const double want = (horizon[k] + (1.0 - horizon[k]) * keep) * 255.0;
            EXPECT_NEAR(channel(got, k), want, 1.5) << "distance " << distance << " channel " << k;
        }
    }
}

TEST(Background, PerPixelOptionIsBackgroundPixelAtEveryPixel) {
    // RenderOptions::backgroundPerPixel: the frame's colour and depth are backgroundPixel's
    // at every pixel, bit for bit (the reference the GL backend's agreement test uses), and
    // they are not the cell path's (so the option reaches the tiles). 333 x 211: partial
    // tiles and cells at the right and bottom edges.
    const int w = 333, h = 211;
    render::FrameDesc f = frameLookingNorth(-8, 600, 12, 5, 20000.0f);
    auto render = [&](bool perPixel) {
        render::RenderOptions opt;
        opt.threads = 2;
        opt.keepDepth = true;
        opt.backgroundPerPixel = perPixel;
        render::Renderer r(opt);
        render::RenderTarget t;
        r.render(f, w, h, t);
        return t;
    };
    const render::RenderTarget perPixel = render(true), cells = render(false);
    BackgroundFrame bg;
    render::prepareBackground(f, w, h, bg);
    std::size_t colourDiffers = 0, depthDiffers = 0, cellsDiffer = 0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            float depth = -1.0f;
            const std::uint32_t want = render::packRgba8(render::detail::backgroundPixel(bg, x, y, depth));
            const std::size_t i = static_cast<std::size_t>(y) * w + x;
            colourDiffers += perPixel.colour[i] != want;
            depthDiffers += perPixel.depth[i] != depth;
            cellsDiffer += cells.colour[i] != want;
        }
    EXPECT_EQ(colourDiffers, 0u) << "pixels whose colour is not backgroundPixel's";
    EXPECT_EQ(depthDiffers, 0u) << "pixels whose depth is not backgroundPixel's";
    EXPECT_GT(cellsDiffer, static_cast<std::size_t>(w) * h / 10) << "the cell path is not a tenth different";
}

TEST(Background, FramesDoNotDependOnTheThreadCount) {
    const scene::TriangleMesh sphere = scene::makeUvSphere(16, 24);
    auto render = [&](int threads) {
        render::FrameDesc f = frameLookingNorth(-5, 800, 25, 15, 20000.0f);
        for (int i = 0; i < 6; ++i) {
            render::DrawItem item;
            item.mesh = &sphere;
            item.renderFromObject = glm::mat4(30.0f);
            const auto fi = static_cast<float>(i);
            item.renderFromObject[3] = glm::vec4(-200.0f + 80.0f * fi, 400.0f + 300.0f * fi, -60.0f, 1.0f);
            item.mode = render::kAllModes[i % 5];
            f.items.push_back(item);
        }
        f.lights.push_back({f.environment.towardSun, {1, 1, 1}, 1.0f});
        render::RenderOptions opt;
        opt.threads = threads;
        opt.keepDepth = true;
        render::Renderer r(opt);
        render::RenderTarget t;
        r.render(f, 333, 211, t);
        return t;
    };
    const render::RenderTarget one = render(1), three = render(3);
    EXPECT_EQ(one.colour, three.colour);
    EXPECT_EQ(one.depth, three.depth);
}

}  // namespace
}  // namespace skylit::test
