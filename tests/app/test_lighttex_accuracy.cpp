// The accuracy floor of the corrected light texture on the docs/bench-scenes.md scenes: on the
// one-sphere scene at 640x480, lighttex-split against per-pixel phong (the error reference)
// over covered pixels reaches PSNR >= 45 dB with max absolute error <= 8 (0-255 units) at
// 1600 triangles, and >= 40 dB over the highlight (pixels where phong's specular term is at
// least 0.02, as the bench defines it); and it has less error than gouraud at 16, 160 and
// 1600 triangles. These are the method's error targets, held as accuracy (never timing).
#include <gtest/gtest.h>

#include "app/bench_scene.h"
#include "app/image_error.h"
#include "render/renderer.h"
#include "scene/mesh.h"

namespace skylit::app {
namespace {

struct Errors {
    ImageError split, gouraud, splitHighlight;
};

Errors errorsAt(int triangles) {
    int stacks = 0, slices = 0;
    EXPECT_TRUE(sphereForTarget(triangles, stacks, slices));
    const scene::TriangleMesh mesh = scene::makeUvSphere(stacks, slices);
    const BenchScene bs = makeBenchScene(1, 1, 640, 480);
    render::RenderOptions refOpt;
    refOpt.writeObjectId = true;
    refOpt.writeSpecular = true;
    render::Renderer refR(refOpt);
    render::RenderTarget ref;
    refR.render(makeBenchFrame(bs, mesh, 0, render::ShadingMode::Phong), 640, 480, ref);
    std::vector<std::uint8_t> covered(ref.objectId.size()), highlight(ref.objectId.size());
    for (std::size_t i = 0; i < covered.size(); ++i) {
        covered[i] = ref.objectId[i] != render::RenderTarget::kNoObject;
        highlight[i] = covered[i] && ref.specular[i] >= 0.02f;
    }
    render::Renderer r;
    render::RenderTarget split, gouraud;
    r.render(makeBenchFrame(bs, mesh, 0, render::ShadingMode::LightTexSplit), 640, 480, split);
    r.render(makeBenchFrame(bs, mesh, 0, render::ShadingMode::Gouraud), 640, 480, gouraud);
    Errors e;
    e.split = compareImages(ref.colour, split.colour, covered);
    e.gouraud = compareImages(ref.colour, gouraud.colour, covered);
    e.splitHighlight = compareImages(ref.colour, split.colour, highlight);
    EXPECT_GT(e.split.pixels, 10000u);
    EXPECT_GT(e.splitHighlight.pixels, 100u);
    return e;
}

TEST(LightTexAccuracy, SplitMeetsTheFloorAt1600Triangles) {
    const Errors e = errorsAt(1600);
    EXPECT_GE(e.split.psnrDb, 45.0);
    EXPECT_LE(e.split.maxAbs, 8);
    EXPECT_GE(e.splitHighlight.psnrDb, 40.0);
}

TEST(LightTexAccuracy, SplitBeatsGouraudAtEveryTessellation) {
    for (int triangles : {16, 160, 1600}) {
        const Errors e = errorsAt(triangles);
        EXPECT_GT(e.split.psnrDb, e.gouraud.psnrDb) << triangles << " triangles";
        EXPECT_LT(e.split.meanAbs, e.gouraud.meanAbs) << triangles << " triangles";
    }
}

}  // namespace
}  // namespace skylit::app
