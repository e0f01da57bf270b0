// The bench UV sphere of docs/bench-scenes.md: its triangle count for each size the bench uses,
// its winding (counter-clockwise seen from outside, which back-face culling relies on), and
// that its vertices lie on the unit sphere with normals equal to positions.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>

#include "base/error.h"
#include "scene/mesh.h"
#include "scene/mesh_io.h"

namespace skylit::scene {
namespace {

struct SphereCase {
    int stacks, slices;
    std::size_t triangles;
};

class UvSphereCounts : public ::testing::TestWithParam<SphereCase> {};

TEST_P(UvSphereCounts, MatchesBenchScenesTable) {
    const auto c = GetParam();
    const TriangleMesh m = makeUvSphere(c.stacks, c.slices);
    EXPECT_EQ(m.triangleCount(), c.triangles);
    EXPECT_EQ(m.vertexCount(), 2u + static_cast<std::size_t>((c.stacks - 1) * c.slices));
    EXPECT_EQ(m.normals.size(), m.positions.size());
}

INSTANTIATE_TEST_SUITE_P(BenchScenes, UvSphereCounts,
                         ::testing::Values(SphereCase{3, 4, 16}, SphereCase{6, 16, 160}, SphereCase{21, 40, 1600},
                                           SphereCase{64, 127, 16002}, SphereCase{201, 400, 160000},
                                           SphereCase{633, 1266, 1600224}),
                         // Stable names: ctest discovers tests by name at build time.
                         [](const ::testing::TestParamInfo<SphereCase>& p) {
                             return "tris" + std::to_string(p.param.triangles);
                         });

TEST(UvSphere, EveryTriangleFacesOutward) {
    for (const auto& [s, l] : {std::pair{3, 4}, std::pair{6, 16}, std::pair{21, 40}}) {
        const TriangleMesh m = makeUvSphere(s, l);
        for (std::size_t t = 0; t < m.triangleCount(); ++t) {
            const glm::vec3 a = m.positions[m.indices[3 * t]];
            const glm::vec3 b = m.positions[m.indices[3 * t + 1]];
            const glm::vec3 c = m.positions[m.indices[3 * t + 2]];
            // The face normal must point away from the centre: its dot with the centroid.
            EXPECT_GT(glm::dot(glm::cross(b - a, c - a), a + b + c), 0.0f) << s << "x" << l << " triangle " << t;
        }
        EXPECT_GT(signedVolume(m), 0.0);
        EXPECT_EQ(countBoundaryEdges(m), 0u);
    }
}

TEST(UvSphere, VerticesOnUnitSphereWithRadialNormals) {
    const TriangleMesh m = makeUvSphere(21, 40);
    for (std::size_t i = 0; i < m.vertexCount(); ++i) {
        EXPECT_NEAR(glm::length(m.positions[i]), 1.0f, 1e-6f);  // model units, float rounding
        EXPECT_EQ(m.normals[i], m.positions[i]);
    }
}

TEST(UvSphere, VolumeApproachesFourThirdsPi) {
    // An inscribed polyhedron is smaller than the sphere and converges from below.
    const double sphere = 4.0 / 3.0 * M_PI;
    const double coarse = signedVolume(makeUvSphere(21, 40));
    const double fine = signedVolume(makeUvSphere(201, 400));
    EXPECT_LT(coarse, fine);
    EXPECT_LT(fine, sphere);
    EXPECT_NEAR(fine, sphere, 1e-3);  // cubic model units
}

TEST(UvSphere, RejectsTooFewStacksOrSlices) {
    EXPECT_THROW(makeUvSphere(1, 8), InputError);
    EXPECT_THROW(makeUvSphere(8, 2), InputError);
}

}  // namespace
}  // namespace skylit::scene
