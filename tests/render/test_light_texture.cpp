// The light textures (render/light_texture.h): one per lobe in the bank (1000 objects with
// 3 shininess values hold 3 textures after a frame); stored values equal the analytic
// diffuse z and specular z^s at texel centres (float: the double value rounded once; u8:
// within 0.5/255 plus rounding); M = 2 and odd M work; the Full, Quadrant and Radial
// layouts sample the same function within the nearest-texel bound stated below; and
// everything outside the unit disc is zero.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "base/error.h"
#include "render/light_texture.h"
#include "render/renderer.h"
#include "render_test_util.h"
#include "scene/mesh.h"

namespace skylit::render {
namespace {

TEST(LightTexture, BankHoldsOneTexturePerLobeFor1000ObjectsWith3Materials) {
    const scene::TriangleMesh mesh = scene::makeUvSphere(6, 16);
    FrameDesc f;
    f.lights.push_back({glm::normalize(glm::vec3(-1.0f, 1.0f, 2.0f)), glm::vec3(1.0f), 1.0f});
    const float lobes[3] = {8.0f, 32.0f, 100.0f};
    for (int i = 0; i < 1000; ++i) {
        DrawItem item;
        item.mesh = &mesh;
        item.renderFromObject = glm::translate(glm::mat4(1.0f),
                                               glm::vec3(float(i % 40 - 20) * 0.6f, float(i / 40 - 12) * 0.6f, -30.0f));
        item.renderFromObject = glm::scale(item.renderFromObject, glm::vec3(0.25f));
        item.material = test::benchMaterial();
        item.material.shininess = lobes[i % 3];
        item.mode = i % 2 ? ShadingMode::LightTex : ShadingMode::LightTexSplit;
        f.items.push_back(item);
    }
    Renderer r;
    RenderTarget t;
    EXPECT_EQ(r.textures().size(), 0u);
    r.render(f, 160, 120, t);
    EXPECT_EQ(r.lastStats().objectsDrawn, 1000u);
    EXPECT_EQ(r.textures().size(), 3u);
    r.render(f, 160, 120, t);  // a second frame makes no new textures
    EXPECT_EQ(r.textures().size(), 3u);
    EXPECT_EQ(&r.textures().get(32.0f), &r.textures().get(32.0f));  // shared, not copied
}

// The analytic value at disc point (x, y): z or z^s, zero outside the disc.
double analytic(double x, double y, double s, bool specular) {
    const double r2 = x * x + y * y;
    if (r2 >= 1.0) return 0.0;
    const double z = std::sqrt(1.0 - r2);
    return specular ? std::pow(z, s) : z;
}

TEST(LightTexture, TexelsEqualAnalyticValuesAtTexelCentres) {
    for (int m : {2, 3, 16, 255, 256}) {
        for (TextureFormat fmt : {TextureFormat::F32, TextureFormat::U8}) {
            for (TextureLayout lay : {TextureLayout::Full, TextureLayout::Quadrant, TextureLayout::Radial}) {
                const float s = 32.0f;
                const LightTexture tex(s, {m, lay, fmt});
                for (int k = 0; k < tex.entries(); ++k) {
                    double x = 0, y = 0;  // the texel centre, from the layout's definition
                    if (lay == TextureLayout::Full) {
                        x = ((k % m) + 0.5) * 2.0 / m - 1.0;
                        y = ((k / m) + 0.5) * 2.0 / m - 1.0;
                    } else if (lay == TextureLayout::Quadrant) {
                        const int i = k % tex.side(), j = k / tex.side();
                        x = (m % 2 ? i : i + 0.5) * 2.0 / m;
                        y = (m % 2 ? j : j + 0.5) * 2.0 / m;
                    } else {
                        x = std::sqrt((k + 0.5) / tex.side());
                    }
                    for (bool spec : {false, true}) {
                        const double want = analytic(x, y, s, spec);
                        if (fmt == TextureFormat::F32) {
                            const float got = spec ? tex.specularF32()[k] : tex.diffuseF32()[k];
                            // Float: the double value rounded once (so exactly equal).
                            ASSERT_EQ(got, static_cast<float>(want)) << m << " " << toString(lay) << " " << k;
                        } else {
                            const int got = spec ? tex.specularU8()[k] : tex.diffuseU8()[k];
                            ASSERT_LE(std::abs(got / 255.0 - want), 0.5 / 255.0 + 1e-12) << m << " " << k;
                        }
                    }
                }
            }
        }
    }
    // M = 2, Full: four texels at (+-1/2, +-1/2), z = sqrt(1/2).
    const LightTexture two(1.0f, {2, TextureLayout::Full, TextureFormat::F32});
    ASSERT_EQ(two.entries(), 4);
    for (int k = 0; k < 4; ++k) EXPECT_FLOAT_EQ(two.diffuseF32()[k], std::sqrt(0.5f));
    EXPECT_THROW(LightTexture(1.0f, {1, TextureLayout::Full, TextureFormat::F32}), skylit::InputError);
    EXPECT_THROW(LightTexture(0.0f, {8, TextureLayout::Full, TextureFormat::F32}), skylit::InputError);
}

// Nearest-texel sampling error bound, in intensity units [0,1]: |d(z^s)/dr| <= 3.6 for s = 32
// (max of s r (1-r^2)^(s/2-1)), times the largest distance to a texel centre (Full and
// Quadrant: half a texel diagonal, sqrt(2)/M; Radial: dr for half an r^2 step of 1/(4M),
// bounded by |d(z^s)/d(r^2)| <= s/2 = 16 times 1/(8M)). For M = 256: 0.020 and 0.0079; the
// test holds each layout to 0.021 of the analytic value, and the layouts to 0.03 of each other.
TEST(LightTexture, LayoutsSampleTheSameFunction) {
    const int m = 256;
    const float s = 32.0f;
    const LightTexture full(s, {m, TextureLayout::Full, TextureFormat::F32});
    const LightTexture quad(s, {m, TextureLayout::Quadrant, TextureFormat::F32});
    const LightTexture radial(s, {m, TextureLayout::Radial, TextureFormat::F32});
    std::mt19937 rng(9);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    double worst[3] = {0, 0, 0}, worstPair = 0;
    for (int i = 0; i < 200000; ++i) {
        const float x = u(rng), y = u(rng);
        if (x * x + y * y >= 0.98f) continue;  // the rim is checked below
        const double want = analytic(x, y, s, true);
        const double got[3] = {full.sampleSpecular(x, y), quad.sampleSpecular(x, y), radial.sampleSpecular(x, y)};
        for (int k = 0; k < 3; ++k) worst[k] = std::max(worst[k], std::abs(got[k] - want));
        worstPair = std::max({worstPair, std::abs(got[0] - got[1]), std::abs(got[0] - got[2])});
        const double wantD = analytic(x, y, s, false);
        // Diffuse z: |dz/dr| = r/z <= 7.1 for r^2 < 0.98, times the same distances (0.0055
        // Full) plus curvature there: within 0.05.
        EXPECT_NEAR(full.sampleDiffuse(x, y), wantD, 0.05);
        EXPECT_NEAR(radial.sampleDiffuse(x, y), wantD, 0.05);
    }
    EXPECT_LT(worst[0], 0.021);
    EXPECT_LT(worst[1], 0.021);
    EXPECT_LT(worst[2], 0.0085);
    EXPECT_LT(worstPair, 0.03);
}

TEST(LightTexture, ZeroOutsideTheDisc) {
    for (TextureLayout lay : {TextureLayout::Full, TextureLayout::Quadrant, TextureLayout::Radial}) {
        for (int m : {2, 7, 64}) {
            const LightTexture tex(8.0f, {m, lay, TextureFormat::F32});
            // Points further than one texel diagonal outside the rim read texels whose
            // centres are outside the disc.
            const float margin = 2.0f * 1.5f / static_cast<float>(m);
            for (int k = 0; k < 360; ++k) {
                const float a = static_cast<float>(k) * 0.0174533f;
                for (float r : {1.0f + margin, 1.3f + margin, 1.5f + margin}) {
                    const float x = std::clamp(r * std::cos(a), -1.0f, 1.0f),
                                y = std::clamp(r * std::sin(a), -1.0f, 1.0f);
                    if (x * x + y * y < (1.0f + margin) * (1.0f + margin)) continue;
                    EXPECT_EQ(tex.sampleDiffuse(x, y), 0.0f) << toString(lay) << " " << m << " " << x << " " << y;
                    EXPECT_EQ(tex.sampleSpecular(x, y), 0.0f);
                }
            }
            // At M = 2 every texel centre of the square layouts is inside the disc, so
            // only from M = 3 on does the corner read a dark texel.
            if (m >= 3 || lay == TextureLayout::Radial) {
                EXPECT_EQ(tex.sampleDiffuse(1.0f, 1.0f), 0.0f) << toString(lay) << " " << m;
                EXPECT_EQ(tex.sampleSpecular(-1.0f, -1.0f), 0.0f);
            }
        }
    }
}

// M = 2 and odd M render: the smallest texture is coarse but valid (no NaN, no crash, a
// finite covered depth), in both light-texture modes and every layout.
TEST(LightTexture, TinyAndOddTexturesRender) {
    const scene::TriangleMesh mesh = scene::makeUvSphere(21, 40);
    for (int m : {2, 3}) {
        for (TextureLayout lay : {TextureLayout::Full, TextureLayout::Quadrant, TextureLayout::Radial}) {
            RenderOptions opt;
            opt.texture = {m, lay, TextureFormat::U8};
            opt.writeObjectId = true;
            Renderer r(opt);
            RenderTarget t;
            for (ShadingMode mode : {ShadingMode::LightTex, ShadingMode::LightTexSplit}) {
                r.render(test::rowOfMeshes(mesh, 3, mode), 96, 64, t);
                int covered = 0;
                for (std::size_t i = 0; i < t.depth.size(); ++i) {
                    ASSERT_TRUE(std::isfinite(t.depth[i]));
                    covered += t.objectId[i] != RenderTarget::kNoObject;
                }
                EXPECT_GT(covered, 500);
            }
        }
    }
}

}  // namespace
}  // namespace skylit::render
