// Mesh ids (scene/mesh.h): the key of every cache that outlives a frame, so they must never
// repeat in the process: not across threads taking them at once, not across Worlds made
// from the same scene, and never 0 (which means "no id, do not cache"). A World gives each of
// its meshes one, the loaded models, the ground grid and objects added in code alike.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <set>
#include <thread>
#include <vector>

#include "scene/mesh.h"
#include "scene/scene_file.h"
#include "scene/world.h"

namespace skylit::scene {
namespace {

TEST(MeshId, IdsTakenOnManyThreadsAtOnceAreAllDistinctAndNeverZero) {
    constexpr int kThreads = 8, kPerThread = 20000;
    std::vector<std::vector<std::uint64_t>> ids(kThreads);
    std::vector<std::thread> workers;
    for (int t = 0; t < kThreads; ++t) {
        workers.emplace_back([&ids, t] {
            TriangleMesh m;
            for (int i = 0; i < kPerThread; ++i) ids[static_cast<std::size_t>(t)].push_back(assignMeshId(m));
        });
    }
    for (auto& w : workers) w.join();
    std::set<std::uint64_t> all;
    for (const auto& list : ids) {
        EXPECT_TRUE(std::is_sorted(list.begin(), list.end())) << "one thread's ids rise";
        all.insert(list.begin(), list.end());
    }
    EXPECT_EQ(all.size(), static_cast<std::size_t>(kThreads) * kPerThread) << "an id was handed out twice";
    EXPECT_EQ(all.count(0u), 0u);
}

TEST(MeshId, AMeshHasNoneUntilGivenOneAndACopyKeepsIt) {
    TriangleMesh m = makeUvSphere(3, 4);
    EXPECT_EQ(m.id, 0u);
    const std::uint64_t id = assignMeshId(m);
    EXPECT_EQ(m.id, id);
    const TriangleMesh copy = m;
    EXPECT_EQ(copy.id, id) << "equal arrays, same id: the caches may share what they hold";
    EXPECT_NE(assignMeshId(m), id) << "a mesh changed after drawing takes a new one";
}

TEST(MeshId, TwoWorldsOfOneSceneGiveTheirMeshesDistinctIds) {
    const std::string text =
        "[origin]\nlat_deg = 47.0\nlon_deg = 8.0\n"
        "[[objects]]\nmodel = \"models/sphere-1600.obj\"\n"
        "motion = { type = \"static\", lat_deg = 47.0, lon_deg = 8.0 }\n"
        "[ground]\nenabled = true\n";
    const SceneConfig config = parseSceneText(text, "test.toml", std::filesystem::path(SKYLIT_SOURCE_DIR));
    std::set<std::uint64_t> ids;
    for (int k = 0; k < 2; ++k) {
        World w(config);
        const Snapshot s = w.snapshot(w.instantOfFrame(0));
        ASSERT_EQ(s.objects.size(), 1u);
        ASSERT_NE(s.ground.mesh, nullptr);
        EXPECT_NE(s.objects[0].mesh->id, 0u) << "the loaded model";
        EXPECT_NE(s.ground.mesh->id, 0u) << "the ground grid";
        ids.insert(s.objects[0].mesh->id);
        ids.insert(s.ground.mesh->id);
    }
    EXPECT_EQ(ids.size(), 4u);
}

TEST(MeshId, AnObjectAddedInCodeGetsAnIdForItsMesh) {
    const std::string text =
        "[origin]\nlat_deg = 47.0\nlon_deg = 8.0\n"
        "[[objects]]\nmodel = \"models/sphere-1600.obj\"\n"
        "motion = { type = \"static\", lat_deg = 47.0, lon_deg = 8.0 }\n";
    World w(parseSceneText(text, "test.toml", std::filesystem::path(SKYLIT_SOURCE_DIR)));
    const std::uint32_t added = w.addObject("added", makeUvSphere(3, 4), Material{}, 1.0);
    const Snapshot s = w.snapshot(w.instantOfFrame(0));
    ASSERT_EQ(s.objects.size(), 2u);
    EXPECT_NE(s.objects[added].mesh->id, 0u) << "the library's addObject meshes are cached like the file's";
    EXPECT_NE(s.objects[added].mesh->id, s.objects[0].mesh->id);
}

}  // namespace
}  // namespace skylit::scene
