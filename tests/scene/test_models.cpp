// The shipped models (models/*.obj, written by skylit_make_models): each loads, has the
// triangle count models/README.md states, and the closed ones are closed and wound
// outward (positive signed volume); the vehicles have their stated size in metres, and
// every model the built-in model table names is shipped. The teapot is open (as Newell's data is), so only its
// count, its winding near the origin and its lack of repairs beyond three triangles are held.
#include <gtest/gtest.h>

#include <cctype>
#include <filesystem>
#include <string>
#include <utility>

#include <glm/common.hpp>

#include "scene/model_map.h"

#include "scene/mesh_io.h"

namespace skylit::scene {
namespace {

const std::filesystem::path kModels = std::filesystem::path(SKYLIT_SOURCE_DIR) / "models";

// A file name as a test name: every character but letters and digits becomes '_'.
std::string testNameOf(const char* file) {
    std::string name = file;
    for (char& c : name)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    return name;
}

// The mesh's axis-aligned bounds in model units: {lo, hi}.
std::pair<glm::vec3, glm::vec3> boundsOf(const TriangleMesh& m) {
    glm::vec3 lo(1e9f), hi(-1e9f);
    for (const auto& p : m.positions) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    return {lo, hi};
}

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

INSTANTIATE_TEST_SUITE_P(
    Models, ShippedModel,
    ::testing::Values(ModelCase{"airliner.obj", 3456, true}, ModelCase{"teapot-240.obj", 240, false},
                      ModelCase{"teapot-992.obj", 992, false}, ModelCase{"teapot-4032.obj", 4032, false},
                      ModelCase{"gear.obj", 768, true}, ModelCase{"sphere-1600.obj", 1600, true},
                      ModelCase{"fighter.obj", 944, true}, ModelCase{"fighter-delta.obj", 764, true},
                      ModelCase{"helicopter.obj", 712, true}, ModelCase{"light-aircraft.obj", 804, true},
                      ModelCase{"glider.obj", 804, true}, ModelCase{"ship.obj", 208, true},
                      ModelCase{"ground-vehicle.obj", 64, true}, ModelCase{"missile.obj", 396, true},
                      ModelCase{"marker.obj", 8, true}, ModelCase{"airliner-864.obj", 864, true}),
    // Stable names: ctest discovers tests by name at build time.
    [](const ::testing::TestParamInfo<ModelCase>& p) { return testNameOf(p.param.file); });

TEST(ShippedModel, AirlinerIsInMetresWithBodyAxes) {
    // +X forward (nose at x = +20 m), +Y right, +Z down: span 34 m, the fin reaches up
    // (negative z) about 7.5 m above the cabin axis.
    const TriangleMesh m = loadMesh(kModels / "airliner.obj");
    const auto [lo, hi] = boundsOf(m);
    EXPECT_NEAR(hi.x, 20.0f, 0.01f);  // metres
    EXPECT_NEAR(lo.x, -20.0f, 0.5f);
    EXPECT_NEAR(hi.y - lo.y, 34.0f, 0.5f);
    EXPECT_LT(lo.z, -7.0f);
    EXPECT_GT(hi.z, 2.0f);  // nacelle bottoms below the axis
}

struct Extent {
    const char* file;
    glm::vec3 size;   // metres, body axes: length (x), span (y), height (z)
    float tolerance;  // metres
};

class ShippedModelSize : public ::testing::TestWithParam<Extent> {};

// Real-world sizes in metres with body axes: a model loaded at scale 1 is its type's size
// (models/README.md states each), so a replay shows a fighter beside a ship at their ratio.
TEST_P(ShippedModelSize, IsInMetresWithBodyAxes) {
    const auto c = GetParam();
    const TriangleMesh m = loadMesh(kModels / c.file);
    const auto [lo, hi] = boundsOf(m);
    EXPECT_NEAR(hi.x - lo.x, c.size.x, c.tolerance) << c.file;
    EXPECT_NEAR(hi.y - lo.y, c.size.y, c.tolerance) << c.file;
    EXPECT_NEAR(hi.z - lo.z, c.size.z, c.tolerance) << c.file;
}

INSTANTIATE_TEST_SUITE_P(Models, ShippedModelSize,
                         ::testing::Values(Extent{"fighter.obj", {18.9f, 13.0f, 5.1f}, 0.1f},
                                           Extent{"fighter-delta.obj", {19.0f, 11.4f, 5.5f}, 0.1f},
                                           Extent{"helicopter.obj", {23.1f, 21.2f, 4.35f}, 0.1f},
                                           Extent{"light-aircraft.obj", {8.85f, 11.0f, 2.85f}, 0.1f},
                                           Extent{"glider.obj", {8.7f, 17.0f, 1.97f}, 0.1f},
                                           Extent{"ship.obj", {130.0f, 14.0f, 35.0f}, 0.1f},
                                           Extent{"ground-vehicle.obj", {9.7f, 3.5f, 2.4f}, 0.1f},
                                           Extent{"missile.obj", {3.74f, 0.88f, 0.88f}, 0.1f},
                                           Extent{"marker.obj", {1.0f, 1.0f, 1.0f}, 0.01f}),
                         [](const ::testing::TestParamInfo<Extent>& p) { return testNameOf(p.param.file); });

// Every model the built-in table names is shipped, and the marker is small.
TEST(ShippedModel, EveryBuiltInRuleNamesAShippedModel) {
    for (const ModelRule& r : builtinModelRules()) {
        if (!r.drawn()) continue;
        EXPECT_TRUE(std::filesystem::exists(kModels / r.model)) << r.model;
    }
    EXPECT_LE(loadMesh(kModels / "marker.obj").triangleCount(), 20u);
}

}  // namespace
}  // namespace skylit::scene
