// The cull of objects that cover no pixel centre (RenderOptions::cullBetweenSamples) and
// Renderer::reserve: both are pure speed and memory measures, so the image must be the
// same bit for bit with them as without. Far, sub-pixel spheres are scattered at random
// sub-pixel offsets, so that some of them do cover a pixel centre (and must be drawn) and
// most do not; the pixels with coverage show which.
#include <gtest/gtest.h>

#include <random>

#include <glm/gtc/matrix_transform.hpp>

#include "render/renderer.h"
#include "render_test_util.h"
#include "scene/mesh.h"

namespace skylit::test {
namespace {

using render::RenderOptions;
using render::RenderTarget;
using render::ShadingMode;

constexpr int kW = 160, kH = 96;

// Spheres of radius `radiusM` spread over the view at `distanceM`, at random positions.
render::FrameDesc farSpheres(const scene::TriangleMesh& mesh, int count, float radiusM, float distanceM,
                             std::uint64_t seed) {
    render::FrameDesc f;
    f.camera.viewFromRender = glm::mat3(1.0f);
    f.camera.verticalFovRad = 0.8f;
    f.lights.push_back({glm::normalize(glm::vec3(-1.0f, 1.0f, 2.0f)), glm::vec3(1.0f), 1.0f});
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<float> u(-0.95f, 0.95f);
    const float halfH = distanceM * std::tan(0.4f), halfW = halfH * kW / kH;
    for (int i = 0; i < count; ++i) {
        render::DrawItem item;
        item.mesh = &mesh;
        const float d = distanceM * (1.0f + 0.2f * u(rng));
        item.renderFromObject = glm::scale(
            glm::translate(glm::mat4(1.0f), glm::vec3(u(rng) * halfW, u(rng) * halfH, -d)), glm::vec3(radiusM));
        item.material = benchMaterial();
        item.mode = ShadingMode::LightTexSplit;
        item.id = static_cast<std::uint32_t>(i);
        f.items.push_back(item);
    }
    return f;
}

TEST(FarObjects, CullingThoseBetweenPixelCentresLeavesTheImageUnchanged) {
    const scene::TriangleMesh mesh = scene::makeUvSphere(21, 40);
    // Radii from a tenth of a pixel to about two pixels on screen.
    for (const float radiusM : {0.05f, 0.2f, 0.6f, 1.5f}) {
        SCOPED_TRACE(radiusM);
        const render::FrameDesc f = farSpheres(mesh, 400, radiusM, 300.0f, 11);
        RenderOptions on, off;
        on.writeCoverageCount = off.writeCoverageCount = true;
        off.cullBetweenSamples = false;
        render::Renderer a(on), b(off);
        RenderTarget ta, tb;
        const render::FrameStats sa = a.render(f, kW, kH, ta);
        const render::FrameStats sb = b.render(f, kW, kH, tb);
        EXPECT_EQ(frameHash(ta), frameHash(tb));
        EXPECT_EQ(ta.coverageCount, tb.coverageCount);
        EXPECT_EQ(sa.pixelsShaded, sb.pixelsShaded);
        EXPECT_EQ(sb.objectsBetweenSamples, 0u);
        // The test means something only if both kinds occur: some skipped, some drawn.
        if (radiusM < 0.5f) {
            EXPECT_GT(sa.objectsBetweenSamples, 100u);
        }
        EXPECT_GT(sa.objectsDrawn, 0u);
        EXPECT_GT(sa.pixelsShaded, 0u);
        EXPECT_EQ(sa.objectsDrawn + sa.objectsCulled, sb.objectsDrawn + sb.objectsCulled);
    }
}

TEST(FarObjects, ObjectsCoveringAPixelCentreAreNeverSkipped) {
    // A sphere centred exactly on a pixel centre, far enough to be a tenth of a pixel wide.
    const scene::TriangleMesh mesh = scene::makeUvSphere(9, 16);
    render::FrameDesc f = farSpheres(mesh, 1, 0.05f, 1000.0f, 1);
    const float fy = 1.0f / std::tan(0.4f), fx = fy * kH / kW;
    // Pixel (80, 48)'s centre in NDC, at depth 1000 m.
    const float ndcX = (80.5f / kW) * 2.0f - 1.0f, ndcY = 1.0f - (48.5f / kH) * 2.0f;
    f.items[0].renderFromObject = glm::scale(
        glm::translate(glm::mat4(1.0f), glm::vec3(ndcX / fx * 1000.0f, ndcY / fy * 1000.0f, -1000.0f)),
        glm::vec3(0.05f));
    render::Renderer r;
    RenderTarget t;
    const render::FrameStats s = r.render(f, kW, kH, t);
    EXPECT_EQ(s.objectsBetweenSamples, 0u);
    EXPECT_EQ(s.objectsDrawn, 1u);
    EXPECT_GE(s.pixelsShaded, 1u);
}

TEST(Reserve, LeavesLaterFramesUnchanged) {
    const scene::TriangleMesh mesh = scene::makeUvSphere(21, 40);
    for (ShadingMode mode : render::kAllModes) {
        const render::FrameDesc f = rowOfMeshes(mesh, 7, mode);
        render::Renderer a, b;
        RenderTarget ta, tb;
        // Reserve for a frame with more objects than the one drawn, as a run does.
        a.reserve(farSpheres(mesh, 50, 1.0f, 10.0f, 3), 200, 120, ta);
        a.render(f, 200, 120, ta);
        b.render(f, 200, 120, tb);
        EXPECT_EQ(frameHash(ta), frameHash(tb));
    }
}

}  // namespace
}  // namespace skylit::test
