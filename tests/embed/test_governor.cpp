// The frame-budget governor (embed/governor.h): the online cost line, far/small objects
// degraded first, hysteresis (a reversal waits holdFrames), and nothing changed while the
// frame fits.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <vector>

#include "embed/governor.h"
#include "scene/world.h"
#include "three_threads.h"

namespace skylit::embed {
namespace {

TEST(OnlineLine, RecoversAStraightLineAndFallsBackToTheRatio) {
    OnlineLine line(0.9, 1.0);
    EXPECT_EQ(line.slope(), 1.0) << "the prior before any sample";
    for (int i = 0; i < 50; ++i) {
        const double x = 100.0 + 10.0 * (i % 7);
        line.add(x, 2.0 + 3.0 * x);
    }
    EXPECT_NEAR(line.slope(), 3.0, 1e-6);
    EXPECT_NEAR(line.intercept(), 2.0, 1e-3);
    OnlineLine flat(0.9, 1.0);
    for (int i = 0; i < 10; ++i) flat.add(50.0, 100.0);
    EXPECT_DOUBLE_EQ(flat.slope(), 2.0) << "no spread in x: y / x through the origin";
    EXPECT_EQ(flat.intercept(), 0.0);
}

// A bumpy square, so that its coarser LOD levels show an error (a flat grid decimates
// for free and would hide whether tier 0 keeps the full mesh).
scene::TriangleMesh bumpyMesh() {
    scene::TriangleMesh m = scene::makeGroundGrid(1.0, 16);
    for (auto& p : m.positions) p.z = 0.2f * std::sin(3.0f * p.x) * std::cos(3.0f * p.y);
    return m;
}

struct TwoObjects {
    TwoObjects() { scene::assignMeshId(mesh); }
    scene::TriangleMesh mesh = bumpyMesh();
    render::FrameDesc frame() const {
        render::FrameDesc f;
        for (std::uint32_t id = 0; id < 2; ++id) {
            render::DrawItem item;
            item.mesh = &mesh;
            // id 0 near, id 1 far, both straight ahead (view looks down -Z).
            item.renderFromObject[3] = glm::vec4(0.0f, 0.0f, id == 0 ? -10.0f : -2000.0f, 1.0f);
            item.id = id;
            f.items.push_back(item);
        }
        return f;
    }
};

GovernorOptions options(double budgetMs) {
    GovernorOptions o;
    o.budgetMs = budgetMs;
    o.holdFrames = 30;
    o.viewportWidth = 640;
    o.viewportHeight = 360;
    return o;
}

TEST(Governor, NothingChangesWhileTheFrameFits) {
    TwoObjects s;
    Governor g(options(1e6));
    std::vector<GovernorEvent> events;
    for (int f = 0; f < 5; ++f) {
        render::FrameDesc d = s.frame();
        g.apply(d, f, 0.0, events);
        EXPECT_EQ(d.items[0].mode, render::ShadingMode::LightTexSplit);
        EXPECT_EQ(d.items[0].mesh->triangleCount(), s.mesh.triangleCount()) << "the near object keeps its full mesh";
    }
    EXPECT_TRUE(events.empty());
}

TEST(Governor, FarAndSmallObjectsLoseFirstAndReversalsWaitTheHold) {
    TwoObjects s;
    Governor g(options(1e-6));  // no frame fits
    std::vector<GovernorEvent> events;
    render::FrameDesc d = s.frame();
    g.apply(d, 0, 0.0, events);
    ASSERT_FALSE(events.empty());
    EXPECT_EQ(events.front().objectId, 1u) << "the far object is degraded first";
    EXPECT_EQ(events.front().toTier, 1);
    // Under lasting overload both reach the last tier, one step per frame, and stay there.
    for (int f = 1; f < 10; ++f) {
        d = s.frame();
        g.apply(d, f, 0.0, events);
    }
    EXPECT_EQ(g.objectsPerTier()[kGovernorTiers - 1], 2u);
    EXPECT_EQ(d.items[1].mode, render::ShadingMode::Flat);
    const std::size_t degradeEvents = events.size();
    EXPECT_EQ(degradeEvents, 2u * (kGovernorTiers - 1));
    // The budget is lifted: restoring reverses the last change, so it waits 30 frames
    // from that change (frame 2, the third step) before the first restore.
    g.setBudgetMs(1e6);
    int firstRestore = -1;
    for (int f = 10; f < 40 && firstRestore < 0; ++f) {
        d = s.frame();
        g.apply(d, f, 0.0, events);
        if (events.size() > degradeEvents) firstRestore = f;
    }
    EXPECT_EQ(firstRestore, 32);
    EXPECT_EQ(events[degradeEvents].objectId, 0u) << "the near (large) object is restored first";
    EXPECT_EQ(events[degradeEvents].reason, "under budget");
}

// One object straight ahead, 10 m away: near enough that the governor keeps tier 0 and the
// full mesh, whose level 0 is a copy of the mesh it was given.
render::FrameDesc oneNearObject(const scene::TriangleMesh* mesh) {
    render::FrameDesc f;
    render::DrawItem item;
    item.mesh = mesh;
    item.renderFromObject[3] = glm::vec4(0.0f, 0.0f, -10.0f, 1.0f);
    item.id = 0;
    f.items.push_back(item);
    return f;
}

// Two meshes made one after the other in the same storage (the second from the first's
// positions buffer, moved up by 0.5 m): a LOD-chain cache keyed by address handed the second
// the first's chain, so it was drawn with the first's vertices. Keyed by id it is not.
TEST(Governor, AMeshMadeWhereAnotherWasFreedGetsItsOwnLodChain) {
    std::optional<scene::TriangleMesh> slot(bumpyMesh());
    scene::assignMeshId(*slot);
    Governor g(options(1e6));
    std::vector<GovernorEvent> events;
    render::FrameDesc d = oneNearObject(&*slot);
    g.apply(d, 0, 0.0, events);
    ASSERT_EQ(d.items[0].mesh->positions, slot->positions);

    const scene::TriangleMesh* const address = &*slot;
    std::vector<glm::vec3> positions = std::move(slot->positions);
    slot.reset();
    for (auto& p : positions) p.z += 0.5f;
    scene::TriangleMesh second = bumpyMesh();
    second.positions = std::move(positions);
    slot.emplace(std::move(second));
    scene::assignMeshId(*slot);
    ASSERT_EQ(&*slot, address) << "the premise: the second mesh lives where the first did";

    d = oneNearObject(&*slot);
    g.apply(d, 1, 0.0, events);
    EXPECT_EQ(d.items[0].mesh->positions, slot->positions) << "drawn from the first mesh's LOD chain";
}

// A mesh without an id (0) is not cached: its chain is built for the frame, so an edit in
// place between frames is seen, and the meshes the governor put into the frame stay valid
// until the next apply().
TEST(Governor, AMeshWithoutAnIdIsTakenAfreshEachFrame) {
    scene::TriangleMesh mesh = bumpyMesh();
    ASSERT_EQ(mesh.id, 0u);
    Governor g(options(1e6));
    std::vector<GovernorEvent> events;
    render::FrameDesc d = oneNearObject(&mesh);
    g.apply(d, 0, 0.0, events);
    EXPECT_EQ(d.items[0].mesh->positions, mesh.positions);
    for (auto& p : mesh.positions) p.z += 0.5f;
    render::FrameDesc d2 = oneNearObject(&mesh);
    g.apply(d2, 1, 0.0, events);
    EXPECT_EQ(d2.items[0].mesh->positions, mesh.positions);
    EXPECT_EQ(d2.items[0].mesh->triangleCount(), mesh.triangleCount());
}

TEST(Governor, TheChoiceOnLentWorkersEqualsTheSerialOneBitForBit) {
    // 12000 objects in a cone ahead and behind, near and far, over several frames with a
    // budget that forces changes: the per-object pass (and, with over 4096 objects in view,
    // the sort in parts) on three threads in reverse order must give the same tiers,
    // meshes, modes and decisions as the serial one.
    scene::TriangleMesh mesh = bumpyMesh();
    scene::assignMeshId(mesh);
    render::FrameDesc base;
    for (std::uint32_t id = 0; id < 12000; ++id) {
        render::DrawItem item;
        item.mesh = &mesh;
        const float a = 0.37f * float(id), d = 5.0f + 3.0f * float(id % 700);
        item.renderFromObject[3] = glm::vec4(d * 0.3f * std::cos(a), d * 0.2f * std::sin(a), id % 5 ? -d : d, 1.0f);
        item.id = id;
        base.items.push_back(item);
    }
    Governor serial(options(2.0)), parallel(options(2.0));
    for (std::int64_t f = 0; f < 40; ++f) {
        render::FrameDesc a = base, b = base;
        std::vector<GovernorEvent> ea, eb;
        serial.apply(a, f, 0.0, ea);
        parallel.apply(b, f, 0.0, eb, skylit::test::threeThreadsReversed);
        ASSERT_EQ(ea.size(), eb.size()) << "frame " << f;
        for (std::size_t k = 0; k < ea.size(); ++k) {
            ASSERT_EQ(ea[k].objectId, eb[k].objectId);
            ASSERT_EQ(ea[k].toTier, eb[k].toTier);
            ASSERT_EQ(ea[k].predictedMs, eb[k].predictedMs);
        }
        for (std::size_t i = 0; i < a.items.size(); ++i) {
            // Each governor builds its own chains: a level is known by its triangles (they
            // strictly fall along a chain).
            ASSERT_EQ(a.items[i].mesh->indices.size(), b.items[i].mesh->indices.size())
                << "frame " << f << " item " << i;
            ASSERT_EQ(a.items[i].mode, b.items[i].mode) << "frame " << f << " item " << i;
        }
        EXPECT_EQ(serial.objectsPerTier(), parallel.objectsPerTier());
        render::FrameStats stats;
        stats.geometryMs = 3.0, stats.tilesMs = 1.0, stats.totalMs = 4.5;
        serial.observe(stats, 0.5);
        parallel.observe(stats, 0.5);
        if (f == 39) {
            EXPECT_GT(serial.objectsPerTier()[0], 0u);
        }
    }
    EXPECT_LT(serial.objectsPerTier()[0], 12000u) << "the budget must have forced changes";
}

TEST(GovernorDeathTest, TwoItemsOfOneIdAreACallersBug) {
    // The per-object pass writes each id's state from one thread: a repeated id would race.
    scene::TriangleMesh mesh = bumpyMesh();
    scene::assignMeshId(mesh);
    render::FrameDesc frame;
    for (int k = 0; k < 2; ++k) {
        render::DrawItem item;
        item.mesh = &mesh;
        item.renderFromObject[3] = glm::vec4(0.0f, 0.0f, -20.0f, 1.0f);
        item.id = 7;
        frame.items.push_back(item);
    }
    Governor g(options(2.0));
    std::vector<GovernorEvent> events;
    EXPECT_DEATH(g.apply(frame, 0, 0.0, events), "");
}

}  // namespace
}  // namespace skylit::embed
