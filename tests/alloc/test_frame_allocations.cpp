// "Later frames allocate nothing" (docs/rendering.md, Renderer::reserve; docs/run.md,
// "Memory on long runs"): after Renderer::reserve and the warm-up frames that bin the most,
// rendering the same scene again makes no heap allocation, on the calling thread or on the
// renderer's workers, in every shading mode, with one light or several.
//
// The same for switching a scene object's model by CIGI entity type
// (scene::World::setModelRule): after an object's first switch, switching it again among
// the rules' models, not drawn and its own model allocates nothing. And for the CIGI
// session's per-frame sample (sim::cigi::Session::sample into a kept vector), which the
// frame loop of `run --listen cigi:` calls every frame: entities with attached children,
// sampled again and again between host frames, allocate nothing.
//
// The global operator new and delete of this executable are replaced by counting ones,
// which is why it is a binary of its own (tests/CMakeLists.txt): the count is switched on
// only around the frames under test, and counts every thread.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <glm/gtc/matrix_transform.hpp>
#include <new>
#include <string>
#include <vector>

#include "cigi_bytes.h"
#include "render/renderer.h"
#include "scene/mesh.h"
#include "scene/scene_file.h"
#include "scene/world.h"
#include "sim/cigi_session.h"

namespace {

std::atomic<bool> gCounting{false};
std::atomic<long> gAllocations{0};
std::atomic<long> gBytes{0};

void* countedAlloc(std::size_t n, std::size_t align) {
    if (gCounting.load(std::memory_order_relaxed)) {
        gAllocations.fetch_add(1, std::memory_order_relaxed);
        gBytes.fetch_add(static_cast<long>(n), std::memory_order_relaxed);
    }
    if (n == 0) n = 1;
    void* p = nullptr;
    if (align <= alignof(std::max_align_t)) {
        p = std::malloc(n);
    } else {
        // aligned_alloc wants a size that is a multiple of the alignment.
        p = std::aligned_alloc(align, (n + align - 1) / align * align);
    }
    if (!p) throw std::bad_alloc();
    return p;
}

}  // namespace

void* operator new(std::size_t n) {
    return countedAlloc(n, 0);
}
void* operator new[](std::size_t n) {
    return countedAlloc(n, 0);
}
void* operator new(std::size_t n, std::align_val_t a) {
    return countedAlloc(n, static_cast<std::size_t>(a));
}
void* operator new[](std::size_t n, std::align_val_t a) {
    return countedAlloc(n, static_cast<std::size_t>(a));
}
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
    try {
        return countedAlloc(n, 0);
    } catch (...) {
        return nullptr;
    }
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
    try {
        return countedAlloc(n, 0);
    } catch (...) {
        return nullptr;
    }
}
void operator delete(void* p) noexcept {
    std::free(p);
}
void operator delete[](void* p) noexcept {
    std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
    std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
    std::free(p);
}
void operator delete(void* p, std::align_val_t) noexcept {
    std::free(p);
}
void operator delete[](void* p, std::align_val_t) noexcept {
    std::free(p);
}
void operator delete(void* p, std::size_t, std::align_val_t) noexcept {
    std::free(p);
}
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept {
    std::free(p);
}

namespace {

using skylit::render::ShadingMode;

struct Counted {
    long allocations = 0, bytes = 0;
};

// Counts the allocations made while fn runs (every thread).
template <class Fn>
Counted counting(Fn&& fn) {
    gAllocations = 0;
    gBytes = 0;
    gCounting = true;
    fn();
    gCounting = false;
    return {gAllocations.load(), gBytes.load()};
}

// A scene of `count` spheres of two meshes and two lobes in a row across the view, turned
// by `phase` so that an animation moves them; the first `lights` of three lights.
skylit::render::FrameDesc scene(const skylit::scene::TriangleMesh& a, const skylit::scene::TriangleMesh& b,
                                ShadingMode mode, int lights, float phase) {
    skylit::render::FrameDesc f;
    const glm::vec3 dirs[3] = {{-1, 1, 2}, {1, 0.5f, 1}, {0, -1, 0.3f}};
    for (int l = 0; l < lights; ++l) f.lights.push_back({glm::normalize(dirs[l]), glm::vec3(1.0f, 0.9f, 0.8f), 0.7f});
    for (int i = 0; i < 12; ++i) {
        const float x = (static_cast<float>(i) - 5.5f) * 0.9f + 0.2f * std::sin(phase + static_cast<float>(i));
        glm::mat4 m = glm::translate(glm::mat4(1.0f), glm::vec3(x, 0.3f * std::cos(phase * 0.7f), -6.0f));
        m = glm::rotate(m, phase + 0.5f * static_cast<float>(i), glm::normalize(glm::vec3(1.0f, 2.0f, 0.5f)));
        skylit::render::DrawItem item;
        item.mesh = i % 2 ? &a : &b;
        item.renderFromObject = m;
        item.material.colour = glm::vec3(0.3f + 0.05f * static_cast<float>(i), 0.6f, 0.8f);
        item.material.shininess = i % 3 ? 32.0f : 8.0f;
        item.mode = mode;
        item.id = static_cast<std::uint32_t>(i + 1);
        f.items.push_back(item);
    }
    return f;
}

struct Case {
    ShadingMode mode;
    int lights;
    int threads;
};

class FrameAllocations : public ::testing::TestWithParam<Case> {};

TEST_P(FrameAllocations, LaterFramesOfTheSameSceneAllocateNothing) {
    const Case c = GetParam();
    const skylit::scene::TriangleMesh a = skylit::scene::makeUvSphere(21, 40);
    const skylit::scene::TriangleMesh b = skylit::scene::makeUvSphere(8, 12);
    constexpr int kW = 320, kH = 180, kFrames = 24;
    std::vector<skylit::render::FrameDesc> frames;
    for (int k = 0; k < kFrames; ++k) frames.push_back(scene(a, b, c.mode, c.lights, 0.05f * static_cast<float>(k)));

    skylit::render::RenderOptions opt;
    opt.threads = c.threads;
    opt.keepDepth = false;  // as `skylit run`, `view` and the library render
    skylit::render::Renderer r(opt);
    skylit::render::RenderTarget target;
    r.reserve(frames[0], kW, kH, target);
    // Warm-up: the whole animation once, so every block's arenas and bins reach the size
    // of the frame that bins the most.
    for (const auto& f : frames) r.render(f, kW, kH, target);
    ASSERT_GT(r.lastStats().trianglesIn, 0u);

    const Counted again = counting([&] {
        for (int pass = 0; pass < 2; ++pass)
            for (const auto& f : frames) r.render(f, kW, kH, target);
    });
    EXPECT_EQ(again.allocations, 0) << again.bytes << " bytes in " << 2 * kFrames << " frames after the warm-up";
}

std::string caseName(const ::testing::TestParamInfo<Case>& info) {
    const char* modes[] = {"flat", "gouraud", "phong", "lighttex", "lighttex_split"};
    return std::string(modes[static_cast<int>(info.param.mode)]) + "_" + std::to_string(info.param.lights) + "lights_" +
           std::to_string(info.param.threads) + "threads";
}

INSTANTIATE_TEST_SUITE_P(ModesLightsThreads, FrameAllocations,
                         ::testing::Values(Case{ShadingMode::Flat, 1, 1}, Case{ShadingMode::Gouraud, 1, 1},
                                           Case{ShadingMode::Phong, 1, 1}, Case{ShadingMode::LightTex, 1, 1},
                                           Case{ShadingMode::LightTexSplit, 1, 1}, Case{ShadingMode::Phong, 3, 2},
                                           Case{ShadingMode::LightTex, 1, 2}, Case{ShadingMode::LightTex, 3, 2},
                                           Case{ShadingMode::LightTexSplit, 2, 2}),
                         caseName);

TEST(ModelSwitchAllocations, SwitchingAnObjectsModelAgainAllocatesNothing) {
    const std::string text = R"([origin]
lat_deg = 47.0
lon_deg = 8.0
[[models.map]]
cigi_type = 1001
model = "models/fighter.obj"
[[models.map]]
cigi_type = "2000-2099"
model = "models/ship.obj"
scale = 2.0
[[models.map]]
cigi_type = 9000
draw = false
[[objects]]
model = "models/airliner.obj"
count = 8
motion = { type = "static", lat_deg = 47.0, lon_deg = 8.0 }
)";
    skylit::scene::World w(skylit::scene::parseSceneText(text, "alloc.toml", SKYLIT_SOURCE_DIR));
    const std::size_t rules[] = {w.cigiRuleOf(1001), w.cigiRuleOf(2050), w.cigiRuleOf(9000), w.cigiRuleOf(7)};
    ASSERT_EQ(rules[3], skylit::scene::World::kOwnModel);
    for (std::uint32_t id = 0; id < 8; ++id) w.setModelRule(id, rules[0]);  // the first switch keeps the own model
    const Counted again = counting([&] {
        for (int k = 0; k < 400; ++k) w.setModelRule(static_cast<std::uint32_t>(k % 8), rules[(k / 8) % 4]);
    });
    EXPECT_EQ(again.allocations, 0) << again.bytes << " bytes in 400 switches";
    const skylit::scene::Snapshot s = w.snapshot(w.instantOfFrame(0));
    EXPECT_EQ(s.objects[0].mesh, w.ruleMesh(rules[1]));  // the last round (k / 8 = 49) was the ship
    EXPECT_DOUBLE_EQ(s.objects[0].scale, 2.0);
}

TEST(CigiSampleAllocations, SamplingTheSessionIntoAKeptVectorAllocatesNothing) {
    using skylit::test::cigi::Bytes;
    constexpr std::int64_t kMs = 1'000'000, kBaseNs = 1'700'000'000'000'000'000;
    skylit::sim::cigi::Session session;
    for (std::uint32_t f = 1; f <= 6; ++f) {
        Bytes b;
        b.igControl(f, f * 1667);
        for (std::uint16_t id = 0; id < 40; ++id) b.entity(id, 47.0 + id * 1e-3 + f * 1e-5, 8.0, 1000.0);
        for (std::uint16_t id = 40; id < 60; ++id) b.entity(id, 0, 5.0, 0, 0, 0, 0, 1, true, id - 40);  // attached
        session.ingest(b.data, kBaseNs + f * 17 * kMs);
    }
    std::vector<skylit::sim::cigi::EntityPose> poses;
    session.sample(kBaseNs + 100 * kMs, poses);  // sizes the vector
    ASSERT_EQ(poses.size(), 60U);
    const Counted again = counting([&] {
        for (int k = 0; k < 200; ++k) session.sample(kBaseNs + (100 + k) * kMs, poses);
    });
    EXPECT_EQ(again.allocations, 0) << again.bytes << " bytes in 200 samples";
    EXPECT_EQ(poses.size(), 60U);
}

// The counter itself: a test that fails if the replacement were not in effect.
TEST(FrameAllocationsCounter, CountsAnAllocationOnAnyThread) {
    const Counted c = counting([] {
        auto* p = new std::vector<int>(1000);
        delete p;
    });
    EXPECT_EQ(c.allocations, 2);
    EXPECT_GE(c.bytes, 4000);
}

}  // namespace
