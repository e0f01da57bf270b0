// The geometry stage's 8-lane batches (render/src/geometry_batch.h) against their scalar
// references: the vertex transform and snap bit for bit (random points and matrices,
// points on the near plane, at the guard band, beyond it, infinite and NaN), and the
// triangle cull triangle for triangle (random sub-pixel, small, large and huge triangles
// within the guard band, vertices exactly on pixel centres and on the fill rule's edges,
// zero area, both windings, back faces kept and culled, outcodes that reject or clip):
// the same fate, the same span, the same back-face count, and the batch leaves to the
// reference only the triangles its contract names; the compaction of the kept triangles
// over a range in order; and the faithful lighttex attributes
// bit for bit (normals of any length, on the texture's axes, behind it, zero, NaN); and
// the whole stage with its batches against the stage on the references, block for block.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "geometry.h"
#include "geometry_batch.h"
#include "render/renderer.h"
#include "render_test_util.h"
#include "scene/mesh.h"
#include "setup.h"
#include "skip.h"

namespace skylit::test {
namespace {

using namespace render;
using namespace render::detail;

FrameConstants makeFrame(int width, int height) {
    FrameConstants fc;
    fc.width = width;
    fc.height = height;
    fc.nearM = 0.25f;
    // As setup.h's frameConstants: the guard band in NDC.
    fc.gxLo = -2.0f * kGuardBandPx / static_cast<float>(width) - 1.0f;
    fc.gxHi = 2.0f * kGuardBandPx / static_cast<float>(width) - 1.0f;
    fc.gyLo = 1.0f - 2.0f * kGuardBandPx / static_cast<float>(height);
    fc.gyHi = 1.0f + 2.0f * kGuardBandPx / static_cast<float>(height);
    return fc;
}

bool sameBytes(const PostVertex& a, const PostVertex& b) {
    return std::memcmp(&a, &b, sizeof(PostVertex)) == 0;
}

TEST(GeometryBatch, TransformMatchesReferenceBitForBit) {
    if (!batchAvailable()) SKYLIT_SKIP() << "no AVX2 batch on this build or processor";
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
    const FrameConstants frames[] = {makeFrame(640, 480), makeFrame(1279, 719), makeFrame(1, 1)};
    int snapped = 0, guard = 0, nearCount = 0;
    for (const FrameConstants& fc : frames) {
        for (int trial = 0; trial < 1200; ++trial) {
            glm::mat4 m(1.0f);
            for (int c = 0; c < 4; ++c)
                for (int r = 0; r < 4; ++r) m[c][r] = u(rng) * (trial % 3 == 0 ? 100.0f : 2.0f);
            // A projection-like w (so most points land in front of the near plane) for most
            // trials, a random one for the rest.
            if (trial % 4 != 0) m[3][3] = 3.0f + 2.0f * u(rng);
            glm::vec3 p[8];
            for (auto& q : p) q = glm::vec3(u(rng), u(rng), u(rng)) * (trial % 5 == 0 ? 1e4f : 1.0f);
            if (trial % 7 == 0) p[trial % 8].x = inf;
            if (trial % 11 == 0) p[(trial + 3) % 8].y = nan;
            if (trial % 13 == 0) p[(trial + 5) % 8].z = -inf;
            PostVertex ref[8], got[8];
            std::memset(got, 0xab, sizeof got);
            for (int k = 0; k < 8; ++k) {
                ref[k] = PostVertex{};
                transformVertex(fc, m, p[k], ref[k]);
            }
            transformBatch8(fc, m, p, got);
            for (int k = 0; k < 8; ++k) {
                ASSERT_TRUE(sameBytes(ref[k], got[k]))
                    << "trial " << trial << " lane " << k << ": outcode " << int(ref[k].outcode) << " vs "
                    << int(got[k].outcode) << ", X " << ref[k].X << " vs " << got[k].X << ", Y " << ref[k].Y << " vs "
                    << got[k].Y;
                snapped += !(ref[k].outcode & (kOutNear | kOutGuard));
                guard += (ref[k].outcode & kOutGuard) != 0;
                nearCount += (ref[k].outcode & kOutNear) != 0;
            }
        }
    }
    // Every branch of the reference was taken.
    EXPECT_GT(snapped, 1000);
    EXPECT_GT(guard, 50);
    EXPECT_GT(nearCount, 50);
}

TEST(GeometryBatch, TransformOnTheNearPlaneAndTheGuardBand) {
    if (!batchAvailable()) SKYLIT_SKIP() << "no AVX2 batch on this build or processor";
    const FrameConstants fc = makeFrame(640, 480);
    // Identity rows for x, y, z and w taken from z: clip = (x, y, z, z), so points sit
    // exactly on the near plane (w = nearM) and on the guard band (x = gxHi w).
    glm::mat4 m(0.0f);
    m[0][0] = 1.0f;
    m[1][1] = 1.0f;
    m[2][2] = 1.0f;
    m[2][3] = 1.0f;
    const float w = 2.0f;
    const glm::vec3 p[8] = {{0.0f, 0.0f, fc.nearM},
                            {0.0f, 0.0f, std::nextafter(fc.nearM, 0.0f)},
                            {fc.gxHi * w, 0.0f, w},
                            {std::nextafter(fc.gxHi * w, 1e9f), 0.0f, w},
                            {fc.gxLo * w, fc.gyLo * w, w},
                            {w, -w, w},
                            {0.5f, 0.5f, 0.0f},
                            {0.0f, 0.0f, -1.0f}};
    PostVertex ref[8], got[8];
    for (int k = 0; k < 8; ++k) {
        ref[k] = PostVertex{};
        transformVertex(fc, m, p[k], ref[k]);
    }
    transformBatch8(fc, m, p, got);
    for (int k = 0; k < 8; ++k) EXPECT_TRUE(sameBytes(ref[k], got[k])) << "lane " << k;
    EXPECT_FALSE(ref[0].outcode & kOutNear);
    EXPECT_TRUE(ref[1].outcode & kOutNear);
    EXPECT_FALSE(ref[2].outcode & kOutGuard);
    EXPECT_TRUE(ref[3].outcode & kOutGuard);
}

// A triangle's three vertices, set directly in fixed point with outcodes.
struct Tri {
    PostVertex v[3];
};

PostVertex vertexAt(std::int32_t X, std::int32_t Y, std::uint8_t outcode = 0) {
    PostVertex v{};
    v.X = X;
    v.Y = Y;
    v.outcode = outcode;
    if (outcode & (kOutNear | kOutGuard)) v.X = v.Y = 0;
    return v;
}

// Runs the batch on 8 triangles against cullTriangle on each and checks the contract of
// cullBatch8; counts the fates seen and the triangles left to the reference.
void checkBatch(const Tri tris[8], const CullParams& p, int fates[6], int& leftToReference) {
    std::vector<PostVertex> pv;
    std::uint32_t idx[24];
    for (int j = 0; j < 8; ++j) {
        for (int k = 0; k < 3; ++k) {
            idx[3 * j + k] = static_cast<std::uint32_t>(pv.size());
            pv.push_back(tris[j].v[k]);
        }
    }
    CullBatch got;
    cullBatch8(pv.data(), idx, p, got);
    std::uint32_t backFacing = 0;
    for (int j = 0; j < 8; ++j) {
        const PostVertex* v[3] = {&tris[j].v[0], &tris[j].v[1], &tris[j].v[2]};
        TileSpan span{};
        const TriangleFate fate = cullTriangle(v, p, span);
        ++fates[static_cast<int>(fate)];
        const bool bin = (got.binMask >> j) & 1u, scalar = (got.scalarMask >> j) & 1u;
        ASSERT_FALSE(bin && scalar) << "triangle " << j;
        if (scalar) {
            ++leftToReference;
            // Only clipping and the wide triangle with a box of at most 4 centres.
            if (fate != TriangleFate::Clip) {
                const auto ext = [&](int axis) {
                    std::int32_t lo = axis ? v[0]->Y : v[0]->X, hi = lo;
                    for (const PostVertex* q : v) {
                        lo = std::min(lo, axis ? q->Y : q->X);
                        hi = std::max(hi, axis ? q->Y : q->X);
                    }
                    return hi - lo;
                };
                EXPECT_TRUE(ext(0) >= (1 << 15) || ext(1) >= (1 << 15))
                    << "triangle " << j << " left to the reference without cause, fate " << static_cast<int>(fate);
            }
            continue;
        }
        EXPECT_EQ(bin, fate == TriangleFate::Binned) << "triangle " << j << " fate " << static_cast<int>(fate);
        EXPECT_NE(fate, TriangleFate::Clip) << "triangle " << j;
        if (bin && fate == TriangleFate::Binned) {
            EXPECT_EQ(got.tx0[j], span.tx0);
            EXPECT_EQ(got.tx1[j], span.tx1);
            EXPECT_EQ(got.ty0[j], span.ty0);
            EXPECT_EQ(got.ty1[j], span.ty1);
        }
        backFacing += fate == TriangleFate::BackFacing;
    }
    EXPECT_EQ(got.backFacing, backFacing);
}

TEST(GeometryBatch, CullMatchesReferenceOnRandomTriangles) {
    if (!batchAvailable()) SKYLIT_SKIP() << "no AVX2 batch on this build or processor";
    std::mt19937 rng(11);
    const std::int32_t one = static_cast<std::int32_t>(kSubpixelOne), half = one / 2;
    const std::int32_t band = kGuardBandPx * one;
    int fates[6] = {}, left = 0, batches = 0;
    const CullParams params[] = {{640, 480, true}, {640, 480, false}, {97, 61, true}, {8192, 8192, false}};
    for (const CullParams& p : params) {
        for (int trial = 0; trial < 6000; ++trial) {
            Tri tris[8];
            for (Tri& t : tris) {
                const int kind = static_cast<int>(rng() % 8);
                // The anchor: anywhere on the target and a little beyond, often exactly on
                // a pixel centre or a pixel corner.
                std::int32_t ax = static_cast<std::int32_t>(rng() % ((p.width + 8) * one)) - 4 * one;
                std::int32_t ay = static_cast<std::int32_t>(rng() % ((p.height + 8) * one)) - 4 * one;
                if (rng() % 3 == 0) {
                    ax = ax / one * one + (rng() % 2 ? half : 0);
                    ay = ay / one * one + (rng() % 2 ? half : 0);
                }
                // The spread of the other two vertices: sub-pixel, a few pixels, large, or
                // across the guard band.
                const std::int32_t spread[] = {one / 2, one, 3 * one, 40 * one, 2000 * one, band};
                const std::int32_t s = spread[rng() % 6];
                for (int k = 0; k < 3; ++k) {
                    std::int32_t x = ax, y = ay;
                    if (k > 0) {
                        x += static_cast<std::int32_t>(rng() % (2 * s + 1)) - s;
                        y += static_cast<std::int32_t>(rng() % (2 * s + 1)) - s;
                        if (rng() % 4 == 0) {  // on a pixel centre
                            x = x / one * one + half;
                            y = y / one * one + half;
                        }
                    }
                    x = std::clamp(x, -band, band);
                    y = std::clamp(y, -band, band);
                    t.v[k] = vertexAt(x, y);
                }
                if (kind == 1) t.v[2] = t.v[1];  // zero area: two vertices equal
                if (kind == 2) {                 // zero area: collinear
                    t.v[2].X = 2 * t.v[1].X - t.v[0].X;
                    t.v[2].Y = 2 * t.v[1].Y - t.v[0].Y;
                    if (std::abs(t.v[2].X) > band || std::abs(t.v[2].Y) > band) t.v[2] = t.v[1];
                }
                if (kind == 3) {  // an axis-aligned edge through pixel centres (the top-left rule)
                    t.v[1].Y = t.v[0].Y;
                    if (rng() % 2) t.v[2].X = t.v[0].X;
                }
                if (kind == 4) {  // outcodes: frustum bits (may reject) or clipping
                    const std::uint8_t bits[] = {kOutLeft, kOutRight, kOutBottom, kOutTop, kOutNear, kOutGuard};
                    for (PostVertex& v : t.v) {
                        if (rng() % 2) v = vertexAt(v.X, v.Y, bits[rng() % 6] | (rng() % 2 ? kOutLeft : 0));
                    }
                }
            }
            checkBatch(tris, p, fates, left);
            ++batches;
        }
    }
    // Every fate was seen, so a batch that got any of them wrong would have failed above;
    // and the batch decided almost every triangle itself.
    for (int f = 0; f < 6; ++f) EXPECT_GT(fates[f], 100) << "fate " << f;
    EXPECT_LT(left, batches * 8 / 4);
}

TEST(GeometryBatch, CullOfTrianglesTouchingPixelCentresExactly) {
    if (!batchAvailable()) SKYLIT_SKIP() << "no AVX2 batch on this build or processor";
    // Eight triangles around the centre of pixel (10, 10) whose edges pass through it and
    // through the centres of its neighbours: each centre on an edge belongs to exactly one
    // of two neighbours by the top-left rule, and the batch must agree with the reference
    // on which, in both windings.
    const std::int32_t one = static_cast<std::int32_t>(kSubpixelOne), half = one / 2;
    const std::int32_t cx = 10 * one + half, cy = 10 * one + half;
    const int ring[9][2] = {{-1, -1}, {0, -1}, {1, -1}, {1, 0}, {1, 1}, {0, 1}, {-1, 1}, {-1, 0}, {-1, -1}};
    int fates[6] = {}, left = 0;
    for (int scale = 1; scale <= 3; ++scale) {
        for (int winding = 0; winding < 2; ++winding) {
            for (bool cull : {true, false}) {
                Tri tris[8];
                for (int j = 0; j < 8; ++j) {
                    const PostVertex a = vertexAt(cx, cy);
                    const PostVertex b = vertexAt(cx + scale * ring[j][0] * one, cy + scale * ring[j][1] * one);
                    const PostVertex c = vertexAt(cx + scale * ring[j + 1][0] * one, cy + scale * ring[j + 1][1] * one);
                    tris[j] = winding ? Tri{{a, c, b}} : Tri{{a, b, c}};
                }
                checkBatch(tris, CullParams{64, 64, cull}, fates, left);
            }
        }
    }
    EXPECT_EQ(left, 0);
    EXPECT_GT(fates[static_cast<int>(TriangleFate::Binned)], 0);
}

TEST(GeometryBatch, CullOfWideTrianglesClampedByTheScreenEdge) {
    if (!batchAvailable()) SKYLIT_SKIP() << "no AVX2 batch on this build or processor";
    // Thin triangles reaching far beyond the left edge, with a box of one or two pixel
    // centres on the target: the int32 lanes would overflow, so the batch must leave them
    // to the reference, whose answer stands.
    const std::int32_t one = static_cast<std::int32_t>(kSubpixelOne), half = one / 2;
    const std::int32_t far = -(kGuardBandPx - 1) * one;
    Tri tris[8];
    for (int j = 0; j < 8; ++j) {
        const std::int32_t y = (5 + j) * one + half;
        tris[j] = Tri{{vertexAt(far, y - one / 4), vertexAt(one + j * 16, y + (j % 2 ? one / 4 : -one / 8)),
                       vertexAt(far, y + one / 3)}};
    }
    int fates[6] = {}, left = 0;
    checkBatch(tris, CullParams{640, 480, false}, fates, left);
    EXPECT_GT(left, 0);
}

TEST(GeometryBatch, CullRangeKeepsTheBatchesTrianglesInOrder) {
    if (!batchAvailable()) SKYLIT_SKIP() << "no AVX2 batch on this build or processor";
    // A shared pool of vertices (small triangles around the target, some clipped) and
    // 64 batches of random triangles over it: cullRange's compacted records must be
    // cullBatch8's kept lanes, batch after batch, in order.
    std::mt19937 rng(3);
    const std::int32_t one = static_cast<std::int32_t>(kSubpixelOne);
    std::vector<PostVertex> pv;
    for (int i = 0; i < 300; ++i) {
        const std::int32_t x = static_cast<std::int32_t>(rng() % (70 * one)) - 3 * one;
        const std::int32_t y = static_cast<std::int32_t>(rng() % (50 * one)) - 3 * one;
        pv.push_back(vertexAt(x, y, i % 37 == 0 ? kOutGuard : 0));
    }
    const int batches = 64;
    std::vector<std::uint32_t> idx(24 * batches);
    for (std::uint32_t& i : idx) i = static_cast<std::uint32_t>(rng() % pv.size());
    for (bool cullBack : {true, false}) {
        const CullParams p{64, 48, cullBack};
        std::vector<std::uint32_t> tri(8 * batches + 8, 0xdeadu), span(8 * batches + 8, 0xdeadu);
        std::uint32_t back = 5;
        const std::size_t n = cullRange(pv.data(), idx.data(), 8 * batches, p, tri.data(), span.data(), back);
        std::size_t k = 0;
        std::uint32_t wantBack = 5;
        for (int b = 0; b < batches; ++b) {
            CullBatch cb;
            cullBatch8(pv.data(), idx.data() + 24 * b, p, cb);
            wantBack += cb.backFacing;
            for (int j = 0; j < 8; ++j) {
                const bool scalar = (cb.scalarMask >> j) & 1u, bin = (cb.binMask >> j) & 1u;
                if (!scalar && !bin) continue;
                ASSERT_LT(k, n);
                EXPECT_EQ(tri[k], static_cast<std::uint32_t>(8 * b + j) | (scalar ? kNeedsReference : 0u));
                if (bin) {
                    const std::uint32_t want = static_cast<std::uint32_t>(cb.tx0[j]) | cb.tx1[j] << 8 |
                                               cb.ty0[j] << 16 | static_cast<std::uint32_t>(cb.ty1[j]) << 24;
                    EXPECT_EQ(span[k], want);
                }
                ++k;
            }
        }
        EXPECT_EQ(k, n);
        EXPECT_EQ(back, wantBack);
        EXPECT_GT(n, 10u);
    }
}

// Two blocks the same: counters, bins triangle for triangle, vertices field for field
// (PostVertex's padding aside) and attributes bit for bit.
void expectSameBlock(const Block& a, const Block& b, const char* what) {
    EXPECT_EQ(a.binned, b.binned) << what;
    EXPECT_EQ(a.clippedTris, b.clippedTris) << what;
    EXPECT_EQ(a.backfacing, b.backfacing) << what;
    EXPECT_EQ(a.shaded, b.shaded) << what;
    ASSERT_EQ(a.bins.size(), b.bins.size()) << what;
    for (std::size_t t = 0; t < a.bins.size(); ++t) {
        ASSERT_EQ(a.bins[t].size(), b.bins[t].size()) << what << " tile " << t;
        for (std::size_t k = 0; k < a.bins[t].size(); ++k) {
            ASSERT_EQ(std::memcmp(&a.bins[t][k], &b.bins[t][k], sizeof(BinnedTri)), 0) << what << " tile " << t;
        }
    }
    ASSERT_EQ(a.verts.size(), b.verts.size()) << what;
    for (std::size_t k = 0; k < a.verts.size(); ++k) {
        const PostVertex &u = a.verts[k], &v = b.verts[k];
        ASSERT_TRUE(std::memcmp(&u.clip, &v.clip, sizeof u.clip) == 0 && u.X == v.X && u.Y == v.Y &&
                    std::memcmp(&u.invW, &v.invW, sizeof u.invW) == 0 && u.outcode == v.outcode)
            << what << " vertex " << k;
    }
    ASSERT_EQ(a.attrs.size(), b.attrs.size()) << what;
    EXPECT_EQ(std::memcmp(a.attrs.data(), b.attrs.data(), a.attrs.size() * sizeof(float)), 0) << what;
}

TEST(GeometryBatch, StageGivesTheReferencePathsBlocks) {
    if (!batchAvailable()) SKYLIT_SKIP() << "no AVX2 batch on this build or processor";
    // Rows of the bench sphere in every mode, back faces culled and kept, with blocks
    // smaller than a sphere (objects spanning blocks), one sphere through the near plane
    // (the clip path) and one seen close enough for lighttex's per-vertex view: the whole
    // stage with its batches against the same stage on the scalar references.
    scene::TriangleMesh mesh = scene::makeUvSphere(21, 40);
    scene::assignMeshId(mesh);
    const render::ShadingMode modes[] = {render::ShadingMode::LightTex, render::ShadingMode::LightTexSplit,
                                         render::ShadingMode::Phong, render::ShadingMode::Gouraud,
                                         render::ShadingMode::Flat};
    int clipped = 0, binned = 0;
    for (render::ShadingMode mode : modes) {
        for (bool cullBack : {true, false}) {
            render::FrameDesc frame = rowOfMeshes(mesh, 24, mode);
            for (auto& item : frame.items) item.renderFromObject[3].z -= 20.0f;  // small on screen
            render::DrawItem nearItem = frame.items[0];
            nearItem.renderFromObject = glm::translate(glm::mat4(1.0f), glm::vec3(0.9f, 0.1f, -0.5f));
            frame.items.push_back(nearItem);
            render::DrawItem closeItem = frame.items[1];
            closeItem.renderFromObject = glm::translate(glm::mat4(1.0f), glm::vec3(-1.5f, 0.0f, -3.0f));
            frame.items.push_back(closeItem);
            render::RenderOptions options;
            options.cullBackFaces = cullBack;
            const FrameConstants fc = frameConstants(frame, 320, 240);
            render::LightTextureBank bank(options.texture);
            ObjectSetup setup;
            std::vector<ObjectFrame> objects;
            setup.run(frame, fc, options, bank, objects);
            std::uint64_t tris = 0;
            for (const ObjectFrame& o : objects) tris += o.mesh->triangleCount();
            ASSERT_GT(tris, 0u);
            const std::uint64_t perBlock = 1000;  // not a multiple of 8, nor of a sphere's 1600
            GeometryScratch withBatch, reference;
            const std::size_t nTiles = static_cast<std::size_t>(fc.tilesX) * fc.tilesY;
            for (std::uint64_t begin = 0; begin < tris; begin += perBlock) {
                const std::uint64_t end = std::min(tris, begin + perBlock);
                Block a, b;
                a.bins.assign(nTiles, {});
                b.bins.assign(nTiles, {});
                geometryBlock(fc, cullBack, objects, begin, end, withBatch, a, true);
                geometryBlock(fc, cullBack, objects, begin, end, reference, b, false);
                expectSameBlock(a, b, std::string(render::toString(mode)).c_str());
                clipped += static_cast<int>(b.clippedTris);
                binned += static_cast<int>(b.binned);
            }
        }
    }
    EXPECT_GT(clipped, 0);
    EXPECT_GT(binned, 1000);
}

TEST(GeometryBatch, LightTexAttributesMatchReferenceBitForBit) {
    if (!batchAvailable()) SKYLIT_SKIP() << "no AVX2 batch on this build or processor";
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
    // Normals of every kind: unit, long and short, back side of the texture frame,
    // exactly on its axis (the rim's r = 0 case), zero, infinite and NaN.
    std::vector<glm::vec3> normals;
    for (int i = 0; i < 2000; ++i) normals.push_back(glm::vec3(u(rng), u(rng), u(rng)) * (i % 3 == 0 ? 1e-3f : 1.0f));
    const glm::vec3 special[] = {{0, 0, 1},   {0, 0, -1},  {0, 0, -5}, {0, 0, 0},
                                 {inf, 0, 0}, {nan, 1, 0}, {1, 0, 0},  {0, -1, 0}};
    normals.insert(normals.end(), std::begin(special), std::end(special));
    // In the texture frame's z = 0 plane (tex[0] is the identity): the back-side test's edge.
    for (int i = 0; i < 64; ++i) normals.push_back(glm::vec3(u(rng), u(rng), 0.0f));
    const TexMapping maps[] = {{16.0f, 0.0f}, {128.0f, 128.0f}, {0.0f, 0.0f}};
    int badLanes = 0;
    for (const TexMapping& map : maps) {
        for (int lights = 1; lights <= kMaxLights; ++lights) {
            glm::mat3 tex[kMaxLights];
            for (auto& m : tex)
                for (int c = 0; c < 3; ++c)
                    for (int r = 0; r < 3; ++r) m[c][r] = u(rng);
            tex[0] = glm::mat3(1.0f);  // the special normals on the texture's own axes
            for (std::size_t start = 0; start + 8 <= normals.size(); start += 8) {
                std::uint32_t vertex[8], slot[8];
                for (std::uint32_t k = 0; k < 8; ++k) {
                    vertex[k] = static_cast<std::uint32_t>(start) + (k * 5) % 8;  // out of order
                    slot[k] = 7 - k;
                }
                std::vector<float> got(8 * kMaxAttrs, -7.0f);
                const std::uint32_t bad = lightTexAttributes8(tex, lights, map, normals.data(), vertex, slot,
                                                              got.data());
                for (int k = 0; k < 8; ++k) {
                    const glm::vec3 n = normals[vertex[k]];
                    const float n2 = glm::dot(n, n);
                    const bool expectBad = !(n2 > 0.0f && n2 <= std::numeric_limits<float>::max());
                    ASSERT_EQ(((bad >> k) & 1u) != 0, expectBad) << "lane " << k;
                    badLanes += expectBad;
                    for (int l = 0; l < lights; ++l) {
                        float want[2] = {-7.0f, -7.0f};
                        if (!expectBad) texCoords(tex[l] * n, map, want);
                        const float* a = got.data() + slot[k] * kMaxAttrs + 2 * l;
                        ASSERT_EQ(std::memcmp(a, want, sizeof want), 0)
                            << "lane " << k << " light " << l << ": " << a[0] << ", " << a[1] << " vs " << want[0]
                            << ", " << want[1];
                    }
                }
            }
        }
    }
    EXPECT_GT(badLanes, 0);
}

}  // namespace
}  // namespace skylit::test
