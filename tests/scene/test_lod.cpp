// LOD chains and the level selector. The chain's triangle counts must fall and its
// measured errors rise; the measured error of a decimated sphere is checked against the
// analytic distance to the unit sphere (an independent reference); the selector must keep
// the shown error under the threshold and must not flicker when an object sways across a
// level boundary.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <glm/geometric.hpp>

#include "scene/lod.h"
#include "scene/mesh.h"
#include "scene/mesh_io.h"

namespace skylit::scene {
namespace {

TEST(LodChain, TrianglesFallAndErrorsRise) {
    const LodChain chain = buildLodChain(makeUvSphere(64, 127));
    ASSERT_EQ(chain.levels.size(), 4u);
    EXPECT_EQ(chain.levels[0].triangles, 16002u);
    EXPECT_EQ(chain.levels[0].errorM(), 0.0);
    for (std::size_t i = 1; i < chain.levels.size(); ++i) {
        const LodLevel& l = chain.levels[i];
        SCOPED_TRACE(i);
        EXPECT_LT(l.triangles, chain.levels[i - 1].triangles);
        EXPECT_EQ(l.triangles, l.mesh.triangleCount());
        EXPECT_GT(l.errorM(), chain.levels[i - 1].errorM());
        EXPECT_LE(l.rmsToFull, l.maxToFull);
        // About a quarter each time (the decimater stops at the face target exactly or one
        // or two below it, since a collapse removes two faces).
        EXPECT_NEAR(static_cast<double>(l.triangles), 0.25 * static_cast<double>(chain.levels[i - 1].triangles), 3.0);
        // Still a closed, outward surface.
        EXPECT_EQ(countBoundaryEdges(l.mesh), 0u);
        EXPECT_GT(signedVolume(l.mesh), 0.0);
    }
    const auto e = chain.errors();
    for (std::size_t i = 1; i < e.size(); ++i) EXPECT_GE(e[i], e[i - 1]);
}

TEST(LodChain, MeasuredErrorMatchesDistanceToTheUnitSphere) {
    // The full 64x127 sphere's surface lies inside the unit sphere by at most its
    // sagitta, about 1e-3 model units; estimated here from triangle centroids (the
    // deepest point of a small near-equilateral triangle, to first order), doubled below.
    const TriangleMesh full = makeUvSphere(64, 127);
    double sagitta = 0.0;
    {
        for (std::size_t t = 0; t < full.triangleCount(); ++t) {
            const glm::dvec3 a(full.positions[full.indices[3 * t]]);
            const glm::dvec3 b(full.positions[full.indices[3 * t + 1]]);
            const glm::dvec3 c(full.positions[full.indices[3 * t + 2]]);
            sagitta = std::max(sagitta, 1.0 - glm::length((a + b + c) / 3.0));
        }
    }
    ASSERT_LT(sagitta, 1e-3);
    const LodChain chain = buildLodChain(full);
    for (std::size_t i = 1; i < chain.levels.size(); ++i) {
        const TriangleMesh& m = chain.levels[i].mesh;
        // Reference: max over a barycentric grid on each level triangle of | |p| - 1 |.
        double reference = 0.0;
        for (std::size_t t = 0; t < m.triangleCount(); ++t) {
            const glm::dvec3 a(m.positions[m.indices[3 * t]]);
            const glm::dvec3 b(m.positions[m.indices[3 * t + 1]]);
            const glm::dvec3 c(m.positions[m.indices[3 * t + 2]]);
            constexpr int n = 8;
            for (int u = 0; u <= n; ++u) {
                for (int v = 0; u + v <= n; ++v) {
                    const glm::dvec3 p = a + (b - a) * (u / double(n)) + (c - a) * (v / double(n));
                    reference = std::max(reference, std::fabs(glm::length(p) - 1.0));
                }
            }
        }
        SCOPED_TRACE(i);
        // The distance to the full mesh differs from the distance to the sphere by at most
        // the sagitta; sampling can miss the worst point by a few per cent of the error.
        EXPECT_NEAR(chain.levels[i].maxToFull, reference, 2.0 * sagitta + 0.05 * reference);
    }
}

TEST(LodChain, OctahedronIsTooSmallToDecimate) {
    // 8 triangles: a quarter is below minTriangles, so only the full level exists.
    const LodChain chain = buildLodChain(makeUvSphere(2, 4));
    EXPECT_EQ(chain.levels.size(), 1u);
}

TEST(ProjectedError, KnownValue) {
    // 1 m at 1000 m, 90 deg vertical field over 1000 px: 1000 / (2 * 1000 * tan 45) = 0.5 px.
    EXPECT_NEAR(projectedErrorPx(1.0, 1000.0, 90.0, 1000.0), 0.5, 1e-12);
    // Halving the distance doubles it.
    EXPECT_NEAR(projectedErrorPx(1.0, 500.0, 90.0, 1000.0), 1.0, 1e-12);
    EXPECT_TRUE(std::isinf(projectedErrorPx(1.0, 0.0, 90.0, 1000.0)));
}

// Errors of a made-up chain, metres.
const std::vector<double> kErrors = {0.0, 0.01, 0.04, 0.16};
constexpr double kFovDeg = 40.0, kHeightPx = 720.0, kThresholdPx = 1.0;

double distanceFor(double errorM, double px) {
    // Inverse of projectedErrorPx.
    return errorM * kHeightPx / (2.0 * px * std::tan(0.5 * kFovDeg * M_PI / 180.0));
}

TEST(SelectLod, ShownErrorNeverExceedsThreshold) {
    int level = 0;
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> logD(std::log(0.5), std::log(2000.0));
    for (int i = 0; i < 10000; ++i) {
        const double d = std::exp(logD(rng));
        level = selectLod(kErrors, level, d, kFovDeg, kHeightPx, kThresholdPx);
        ASSERT_LE(projectedErrorPx(kErrors[static_cast<std::size_t>(level)], d, kFovDeg, kHeightPx), kThresholdPx)
            << "distance " << d << " m, level " << level;
    }
}

TEST(SelectLod, NoFlickerWhenSwayingAcrossABoundary) {
    // At the distance where level 2 shows exactly 1 px, sway +-10 % (inside the 25 % band
    // that a 0.2 hysteresis gives) for many frames: at most one change, then none.
    const double boundary = distanceFor(kErrors[2], kThresholdPx);
    for (int start : {0, 1, 2, 3}) {
        int level = start, changes = 0;
        for (int frame = 0; frame < 1000; ++frame) {
            const double d = boundary * (1.0 + 0.1 * std::sin(frame * 0.37));
            const int next = selectLod(kErrors, level, d, kFovDeg, kHeightPx, kThresholdPx);
            if (next != level && frame > 0) ++changes;
            level = next;
        }
        EXPECT_LE(changes, 1) << "starting at level " << start;
    }
}

TEST(SelectLod, WithoutHysteresisTheSameSwayFlickers) {
    // The control for the test above: with zero hysteresis the sway does switch, so the
    // no-flicker result is the hysteresis's doing.
    const double boundary = distanceFor(kErrors[2], kThresholdPx);
    int level = 2, changes = 0;
    for (int frame = 0; frame < 1000; ++frame) {
        const double d = boundary * (1.0 + 0.1 * std::sin(frame * 0.37));
        const int next = selectLod(kErrors, level, d, kFovDeg, kHeightPx, kThresholdPx, 0.0);
        changes += next != level;
        level = next;
    }
    EXPECT_GT(changes, 100);
}

TEST(SelectLod, CoarsensAndRefinesAtDifferentDistances) {
    // Walk out slowly, then back in; record where level 2 is entered and left.
    const double boundary = distanceFor(kErrors[2], kThresholdPx);
    int level = 0;
    double entered = 0.0, left = 0.0;
    for (double d = 0.5 * boundary; d < 2.0 * boundary; d *= 1.001) {
        const int next = selectLod(kErrors, level, d, kFovDeg, kHeightPx, kThresholdPx);
        if (next >= 2 && level < 2) entered = d;
        level = next;
    }
    for (double d = 2.0 * boundary; d > 0.5 * boundary; d /= 1.001) {
        const int next = selectLod(kErrors, level, d, kFovDeg, kHeightPx, kThresholdPx);
        if (next < 2 && level >= 2) left = d;
        level = next;
    }
    // Entered where level 2 shows 0.8 px, left where it shows 1 px: a 1/0.8 band.
    EXPECT_NEAR(entered / boundary, 1.25, 0.002);
    EXPECT_NEAR(left / boundary, 1.0, 0.002);
}

TEST(SelectLod, ClampsCurrentAndHandlesEyeInside) {
    EXPECT_EQ(selectLod(kErrors, 99, 0.0, kFovDeg, kHeightPx, kThresholdPx), 0);
    EXPECT_EQ(selectLod(kErrors, -3, 1e9, kFovDeg, kHeightPx, kThresholdPx), 3);
}

}  // namespace
TEST(SelectLod, FromShownErrorsEqualsTheSelectorFromDistances) {
    // The governor forms the shown errors once per object; the choice must not change.
    const std::vector<double> errors = {0.0, 0.01, 0.05, 0.05, 0.4};
    for (double d : {0.5, 3.0, 17.0, 120.0, 900.0, 1e4, 1e6}) {
        const double tanHalf = std::tan(0.5 * 40.0 * 3.14159265358979323846 / 180.0);
        std::vector<double> shown;
        for (double e : errors) shown.push_back(e * 720.0 / (2.0 * d * tanHalf));
        for (int current = -1; current < 6; ++current)
            for (double px : {0.5, 1.0, 2.0, 4.0}) {
                EXPECT_EQ(selectLodFromShown(shown, current, px), selectLod(errors, current, d, 40.0, 720.0, px))
                    << d << " " << current << " " << px;
            }
    }
}

}  // namespace skylit::scene
