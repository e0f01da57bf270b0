// The renderer's object stage (render/src/setup.h): the 8-lane sphere cull against its
// scalar reference (random spheres, spheres touching each plane, behind the eye, huge and
// infinite coordinates, NaN), and the chunked stage on one, two and three threads against
// a plain per-item walk of the reference tests: the same drawn objects, in item order,
// with the same frames bit for bit, and the first bad item reported whichever chunk it is in.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <thread>
#include <vector>

#include "base/error.h"
#include "render/renderer.h"
#include "scene/mesh.h"
#include "setup.h"
#include "three_threads.h"

namespace skylit::test {
namespace {

using namespace render::detail;

// Runs the chunks on `threads` threads, each taking every threads-th chunk from the end.
ParallelChunks onThreads(int threads) {
    return [threads](int n, const std::function<void(int)>& fn) {
        std::vector<std::thread> ts;
        for (int k = 0; k < threads; ++k) {
            ts.emplace_back([&, k] {
                for (int i = n - 1 - k; i >= 0; i -= threads) fn(i);
            });
        }
        for (auto& t : ts) t.join();
    };
}

std::uint32_t referenceMask(const FrustumPlanes& p, const SphereLanes& s) {
    std::uint32_t m = 0;
    for (int l = 0; l < kCullLanes; ++l)
        m |= static_cast<std::uint32_t>(sphereOutsideFrustum(p, {s.x[l], s.y[l], s.z[l]}, s.r[l])) << l;
    return m;
}

const FrustumPlanes kPlanes = frustumPlanes(1280.0f / 720.0f * 0.36397f, 0.36397f, 0.1f);

TEST(SphereCull, EightLanesEqualTheReferenceOnRandomSpheres) {
    std::mt19937 rng(15);
    std::uniform_real_distribution<float> pos(-2000.0f, 2000.0f), depth(-4000.0f, 100.0f), rad(0.0f, 300.0f);
    int outside = 0;
    for (int trial = 0; trial < 20000; ++trial) {
        SphereLanes s{};
        for (int l = 0; l < kCullLanes; ++l)
            s.x[l] = pos(rng), s.y[l] = pos(rng), s.z[l] = depth(rng), s.r[l] = rad(rng);
        const std::uint32_t ref = referenceMask(kPlanes, s);
        ASSERT_EQ(spheresOutsideFrustum(kPlanes, s), ref) << "trial " << trial;
        outside += __builtin_popcount(ref);
    }
    // Both answers occur (a test that always culls or never would pass vacuously).
    EXPECT_GT(outside, 20000);
    EXPECT_LT(outside, 8 * 20000 - 20000);
}

TEST(SphereCull, SpheresTouchingEachPlaneAreKeptAndOneUlpBeyondAreCulled) {
    // A sphere whose centre's signed distance to the plane (computed as the cull computes
    // it) equals its radius touches the plane and is kept; with the radius one ulp smaller
    // it is outside.
    for (int k = 0; k < 4; ++k) {
        const glm::vec3 n = kPlanes.side[k];
        SphereLanes s{};
        for (int l = 0; l < kCullLanes; ++l) {
            const glm::vec3 c = n * (60.0f + 37.0f * static_cast<float>(l));
            const float d = glm::dot(n, c);
            ASSERT_GT(d, 0.0f);
            s.x[l] = c.x, s.y[l] = c.y, s.z[l] = c.z;
            s.r[l] = (l % 2) ? d : std::nextafter(d, 0.0f);
        }
        const std::uint32_t got = spheresOutsideFrustum(kPlanes, s);
        EXPECT_EQ(got, referenceMask(kPlanes, s)) << "plane " << k;
        EXPECT_EQ(got, 0x55u) << "plane " << k << ": even lanes one ulp short of touching";
    }
    // The near plane: a sphere centred on the eye's plane (z = 0) whose radius is the near
    // distance reaches it exactly and is kept; one ulp less is wholly behind.
    SphereLanes s{};
    for (int l = 0; l < kCullLanes; ++l) s.r[l] = (l % 2) ? kPlanes.nearM : std::nextafter(kPlanes.nearM, 0.0f);
    EXPECT_EQ(spheresOutsideFrustum(kPlanes, s), referenceMask(kPlanes, s));
    EXPECT_EQ(spheresOutsideFrustum(kPlanes, s), 0x55u);
}

TEST(SphereCull, BehindTheEyeHugeInfiniteAndNaNAgreeWithTheReference) {
    const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
    const float big = std::numeric_limits<float>::max();
    const float cases[][4] = {
        {0, 0, 10, 1},           // behind the eye
        {0, 0, 10, 10.05f},      // behind, its front face at the near plane
        {0, 0, 0, 0},            // on the eye, no radius
        {0, 0, -1e30f, 1e29f},   // far ahead, huge
        {1e30f, 0, -1e30f, 1},   // huge, off to the side
        {big, big, -big, big},   // at the float limit (products overflow to inf)
        {0, 0, -inf, 1},         // infinitely far ahead
        {inf, 0, -1, 1},         // infinitely far right
        {0, 0, -10, inf},        // infinite radius
        {nan, 0, -10, 1},        // NaN: every comparison is false, kept
        {0, 0, -10, nan},        // NaN radius
        {-inf, inf, -inf, inf},  // inf - inf
        {0, 0, -10, -1},         // negative radius
    };
    std::vector<float> flat;
    for (const auto& c : cases) flat.insert(flat.end(), c, c + 4);
    const std::size_t n = sizeof cases / sizeof cases[0];
    // Every case in every lane, beside every other.
    for (std::size_t shift = 0; shift < n; ++shift) {
        SphereLanes s{};
        for (int l = 0; l < kCullLanes; ++l) {
            const float* c = &flat[4 * ((shift + static_cast<std::size_t>(l)) % n)];
            s.x[l] = c[0], s.y[l] = c[1], s.z[l] = c[2], s.r[l] = c[3];
        }
        ASSERT_EQ(spheresOutsideFrustum(kPlanes, s), referenceMask(kPlanes, s)) << "shift " << shift;
    }
    // The answers the cases are there for.
    EXPECT_TRUE(sphereOutsideFrustum(kPlanes, {0, 0, 10}, 1));
    EXPECT_FALSE(sphereOutsideFrustum(kPlanes, {0, 0, -1e30f}, 1e29f));
    EXPECT_FALSE(sphereOutsideFrustum(kPlanes, {nan, 0, -10}, 1));
}

// A frame of many small objects across and around the view: several meshes (one with id
// 0, one empty), some behind the eye, some far enough to fall between pixel centres.
struct ManyObjects {
    std::vector<scene::TriangleMesh> meshes;
    render::FrameDesc frame;
    ManyObjects(std::size_t count, std::uint32_t seed) {
        meshes.push_back(scene::makeUvSphere(6, 8));
        meshes.push_back(scene::makeUvSphere(4, 6));
        meshes.push_back(scene::makeUvSphere(3, 4));  // keeps id 0: measured every frame
        meshes.push_back(scene::TriangleMesh{});      // empty: always culled
        scene::assignMeshId(meshes[0]);
        scene::assignMeshId(meshes[1]);
        scene::assignMeshId(meshes[3]);
        frame.lights.push_back({glm::normalize(glm::vec3(0.3f, 0.8f, 0.5f)), glm::vec3(1.0f), 1.0f});
        std::mt19937 rng(seed);
        std::uniform_real_distribution<float> u(-1.0f, 1.0f);
        const render::ShadingMode modes[] = {render::ShadingMode::LightTex, render::ShadingMode::LightTexSplit,
                                             render::ShadingMode::Phong, render::ShadingMode::Flat};
        for (std::size_t i = 0; i < count; ++i) {
            render::DrawItem item;
            // Runs of one mesh, as the scenes' groups give, with changes between.
            item.mesh = &meshes[(i / 37 + (i % 11 == 0 ? 1 : 0)) % meshes.size()];
            const float depth = (i % 5 == 0) ? 3000.0f + 5000.0f * std::fabs(u(rng))
                                             : 2.0f + 200.0f * std::fabs(u(rng));
            const float z = (i % 9 == 0) ? depth : -depth;  // some behind the eye
            item.renderFromObject = glm::mat4(1.0f + 0.5f * u(rng));
            item.renderFromObject[3] = glm::vec4(u(rng) * depth, u(rng) * depth * 0.6f, z, 1.0f);
            item.material.colour = glm::vec3(0.5f + 0.4f * u(rng), 0.5f, 0.4f);
            item.material.shininess = (i % 3 == 0) ? 20.0f : 60.0f;
            item.mode = modes[i % 4];
            item.id = static_cast<std::uint32_t>(i);
            frame.items.push_back(item);
        }
    }
};

void expectSameFrame(const ObjectFrame& a, const ObjectFrame& b, std::size_t k) {
    EXPECT_EQ(a.mesh, b.mesh) << k;
    EXPECT_EQ(std::memcmp(&a.clipFromObject, &b.clipFromObject, sizeof a.clipFromObject), 0) << k;
    EXPECT_EQ(std::memcmp(&a.renderFromObject, &b.renderFromObject, sizeof a.renderFromObject), 0) << k;
    const render::ObjectLighting &la = a.lighting, &lb = b.lighting;
    EXPECT_EQ(std::memcmp(&la.centreRender, &lb.centreRender, sizeof la.centreRender), 0) << k;
    EXPECT_EQ(std::memcmp(&la.normalRenderFromObject, &lb.normalRenderFromObject, sizeof la.normalRenderFromObject), 0)
        << k;
    EXPECT_EQ(std::memcmp(la.texFromObject, lb.texFromObject, sizeof la.texFromObject), 0) << k;
    EXPECT_EQ(std::memcmp(la.halfVector, lb.halfVector, sizeof la.halfVector), 0) << k;
    const ObjectShading &sa = a.shading, &sb = b.shading;
    EXPECT_EQ(sa.mode, sb.mode) << k;
    EXPECT_EQ(sa.id, sb.id) << k;
    EXPECT_EQ(sa.texture, sb.texture) << k;
    EXPECT_EQ(sa.palette, sb.palette) << k;
    EXPECT_EQ(std::memcmp(sa.specWeight, sb.specWeight, sizeof sa.specWeight), 0) << k;
    EXPECT_EQ(a.perVertexView, b.perVertexView) << k;
    EXPECT_EQ(a.firstTriangle, b.firstTriangle) << k;
}

TEST(ObjectSetup, ChunksOnOneTwoAndThreeThreadsEqualTheReferenceWalk) {
    const ManyObjects scene(5 * ObjectSetup::kChunk + 321, 7);
    render::RenderOptions options;
    const FrameConstants fc = frameConstants(scene.frame, 640, 360);
    render::LightTextureBank bank(options.texture);

    // The reference: each item in order through the scalar tests.
    const auto& cam = scene.frame.camera;
    const float f = 1.0f / std::tan(0.5f * cam.verticalFovRad), aspect = 640.0f / 360.0f;
    const FrustumPlanes planes = frustumPlanes(aspect / f, 1.0f / f, fc.nearM);
    std::vector<std::uint32_t> expectedIds;
    ObjectCounts expected;
    for (const render::DrawItem& item : scene.frame.items) {
        const render::BoundingSphere bs = render::boundingSphere(*item.mesh);
        const glm::vec3 c = cam.viewFromRender * glm::vec3(item.renderFromObject * glm::vec4(bs.centre, 1.0f));
        const glm::mat3 lin(item.renderFromObject);
        const float r = bs.radius * std::max({glm::length(lin[0]), glm::length(lin[1]), glm::length(lin[2])});
        if (item.mesh->indices.empty() || sphereOutsideFrustum(planes, c, r)) {
            ++expected.culled;
        } else if (coversNoPixelCentre(fc, c, r, f / aspect, f)) {
            ++expected.culled, ++expected.betweenSamples;
        } else {
            ++expected.drawn;
            expected.triangles += item.mesh->triangleCount();
            expectedIds.push_back(item.id);
        }
    }
    ASSERT_GT(expected.drawn, 100u);
    ASSERT_GT(expected.betweenSamples, 10u);
    ASSERT_GT(expected.culled - expected.betweenSamples, 100u);

    ObjectSetup serialSetup;
    std::vector<ObjectFrame> serial;
    const ObjectCounts got = serialSetup.run(scene.frame, fc, options, bank, serial);
    EXPECT_EQ(got.drawn, expected.drawn);
    EXPECT_EQ(got.culled, expected.culled);
    EXPECT_EQ(got.betweenSamples, expected.betweenSamples);
    EXPECT_EQ(got.triangles, expected.triangles);
    ASSERT_EQ(serial.size(), expectedIds.size());
    std::uint64_t cursor = 0;
    for (std::size_t k = 0; k < serial.size(); ++k) {
        EXPECT_EQ(serial[k].shading.id, expectedIds[k]);
        EXPECT_EQ(serial[k].firstTriangle, cursor);
        cursor += serial[k].mesh->triangleCount();
    }

    for (int threads : {1, 2, 3}) {
        // A fresh stage (its caches filled on the workers' first frame) and a warm one (the
        // serial stage's caches, second frame).
        ObjectSetup fresh;
        std::vector<ObjectFrame> a, b;
        const ObjectCounts ca = fresh.run(scene.frame, fc, options, bank, a, onThreads(threads));
        const ObjectCounts cb = serialSetup.run(scene.frame, fc, options, bank, b, onThreads(threads));
        for (const ObjectCounts& c : {ca, cb}) {
            EXPECT_EQ(c.drawn, got.drawn) << threads;
            EXPECT_EQ(c.culled, got.culled) << threads;
            EXPECT_EQ(c.triangles, got.triangles) << threads;
        }
        ASSERT_EQ(a.size(), serial.size());
        ASSERT_EQ(b.size(), serial.size());
        for (std::size_t k = 0; k < serial.size(); ++k) {
            ObjectFrame sa = serial[k], sb = serial[k];
            // Palettes are cached per stage: compare contents' owner only within one stage.
            sa.shading.palette = a[k].shading.palette;
            expectSameFrame(a[k], sa, k);
            expectSameFrame(b[k], sb, k);
            if (serial[k].shading.palette) {
                ASSERT_NE(a[k].shading.palette, nullptr);
                EXPECT_EQ(std::memcmp(a[k].shading.palette, serial[k].shading.palette,
                                      (serial[k].shading.texture->entries() + 1) * sizeof(std::uint32_t)),
                          0);
            }
        }
    }
    // The reversed three-thread order of the other per-object stages' tests, too.
    std::vector<ObjectFrame> c;
    serialSetup.run(scene.frame, fc, options, bank, c, threeThreadsReversed);
    ASSERT_EQ(c.size(), serial.size());
    for (std::size_t k = 0; k < serial.size(); ++k) expectSameFrame(c[k], serial[k], k);
}

TEST(ObjectSetup, TheFirstBadItemInItemOrderIsReportedWhicheverChunkRunsFirst) {
    ManyObjects scene(4 * ObjectSetup::kChunk, 3);
    scene::TriangleMesh broken = scene::makeUvSphere(3, 4);
    broken.normals.pop_back();
    scene.frame.items[3 * ObjectSetup::kChunk + 5].mesh = &broken;
    scene.frame.items[ObjectSetup::kChunk + 17].mesh = nullptr;
    render::RenderOptions options;
    const FrameConstants fc = frameConstants(scene.frame, 320, 240);
    render::LightTextureBank bank(options.texture);
    for (int threads : {1, 3}) {
        ObjectSetup setup;
        std::vector<ObjectFrame> out;
        try {
            setup.run(scene.frame, fc, options, bank, out, onThreads(threads));
            ADD_FAILURE() << "no error";
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find("draw item " + std::to_string(ObjectSetup::kChunk + 17)),
                      std::string::npos)
                << e.what();
        }
    }
    scene.frame.items[ObjectSetup::kChunk + 17].mesh = &scene.meshes[0];
    ObjectSetup setup;
    std::vector<ObjectFrame> out;
    EXPECT_THROW(setup.run(scene.frame, fc, options, bank, out, onThreads(3)), InputError);
}

}  // namespace
}  // namespace skylit::test
