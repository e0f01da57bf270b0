// The shipped models (models/*.obj, written by skylit_make_models): each loads, has the
// triangle count models/README.md states, and the closed ones are closed and wound
// outward (positive signed volume). The teapot is open (as Newell's data is), so only its
// count, its winding near the origin and its lack of repairs beyond three triangles are held.
#include <gtest/gtest.h>

#include <cctype>
#include <filesystem>
#include <string>

#include <glm/common.hpp>

#include "scene/mesh_io.h"

namespace skylit::scene {
namespace {

const std::filesystem::path kModels = std::filesystem::path(SKYLIT_SOURCE_DIR) / "models";

struct ModelCase {
    const char* file;
    std::size_t triangles;
    bool closed;
};

class ShippedModel : public ::testing::TestWithParam<ModelCase> {};

TEST_P(ShippedModel, LoadsWithStatedCountAndOrientation) {
    const auto c = GetParam();
    MeshImportReport r;
    const TriangleMesh m = loadMesh(kModels / c.file, {}, &r);
    EXPECT_EQ(m.triangleCount(), c.triangles);
    EXPECT_EQ(r.degenerateRepeated + r.degenerateZeroArea, 0u);
    EXPECT_GT(signedVolume(m), 0.0);
    if (c.closed) {
        EXPECT_EQ(countBoundaryEdges(m), 0u);
        EXPECT_EQ(r.nonManifoldTriangles, 0u);
    } else {
        // Where the handle's ends meet the body the data has a complex vertex.
        EXPECT_LE(r.nonManifoldTriangles, 3u);
    }
}

INSTANTIATE_TEST_SUITE_P(Models, ShippedModel,
                         ::testing::Values(ModelCase{"airliner.obj", 3456, true},
                                           ModelCase{"teapot-240.obj", 240, false},
                                           ModelCase{"teapot-992.obj", 992, false},
                                           ModelCase{"teapot-4032.obj", 4032, false}, ModelCase{"gear.obj", 768, true},
                                           ModelCase{"sphere-1600.obj", 1600, true}),
                         // Stable names: ctest discovers tests by name at build time.
                         [](const ::testing::TestParamInfo<ModelCase>& p) {
                             std::string name = p.param.file;
                             for (char& c : name)
                                 if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                             return name;
                         });

TEST(ShippedModel, AirlinerIsInMetresWithBodyAxes) {
    // +X forward (nose at x = +20 m), +Y right, +Z down: span 34 m, the fin reaches up
    // (negative z) about 7.5 m above the cabin axis.
    const TriangleMesh m = loadMesh(kModels / "airliner.obj");
    glm::vec3 lo(1e9f), hi(-1e9f);
    for (const auto& p : m.positions) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    EXPECT_NEAR(hi.x, 20.0f, 0.01f);  // metres
    EXPECT_NEAR(lo.x, -20.0f, 0.5f);
    EXPECT_NEAR(hi.y - lo.y, 34.0f, 0.5f);
    EXPECT_LT(lo.z, -7.0f);
    EXPECT_GT(hi.z, 2.0f);  // nacelle bottoms below the axis
}

}  // namespace
}  // namespace skylit::scene
