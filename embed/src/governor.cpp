// The frame-budget governor: per-object tiers from screen size and an online-calibrated
// cost model, with hysteresis (embed/governor.h states the model and the policy).
#include "embed/governor.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <glm/geometric.hpp>
#include <numbers>

#include "base/check.h"
#include "render/snapshot.h"

namespace skylit::embed {

namespace {

// The screen error each tier's LOD may show, and the per-pixel weight of its mode
// (assumed relative costs; see governor.h).
constexpr double kTierThresholdPx[kGovernorTiers] = {0.5, 1.0, 2.0, 4.0};
constexpr double kTierPixelWeight[kGovernorTiers] = {1.0, 0.85, 0.65, 0.55};
constexpr render::ShadingMode kTierModes[kGovernorTiers] = {render::ShadingMode::LightTexSplit,
                                                            render::ShadingMode::LightTex, render::ShadingMode::Gouraud,
                                                            render::ShadingMode::Flat};
// An aircraft covers about a quarter of its bounding circle on screen.
constexpr double kCoverage = 0.25;

}  // namespace

void OnlineLine::add(double x, double y) {
    sw_ = forget_ * sw_ + 1.0;
    sx_ = forget_ * sx_ + x;
    sy_ = forget_ * sy_ + y;
    sxx_ = forget_ * sxx_ + x * x;
    sxy_ = forget_ * sxy_ + x * y;
}

double OnlineLine::slope() const {
    if (sw_ <= 0.0) return priorSlope_;
    const double mx = sx_ / sw_;
    const double varX = sxx_ / sw_ - mx * mx;
    // Under 1 % spread in x the fitted slope is noise: use the ratio through the origin,
    // which overestimates the slope by the fixed part and so errs on the side of caution.
    if (varX <= 1e-4 * mx * mx) return sx_ > 0.0 ? std::max(0.0, sy_ / sx_) : priorSlope_;
    const double b = (sw_ * sxy_ - sx_ * sy_) / (sw_ * sxx_ - sx_ * sx_);
    return std::max(0.0, b);
}

double OnlineLine::intercept() const {
    if (sw_ <= 0.0) return 0.0;
    const double mx = sx_ / sw_;
    const double varX = sxx_ / sw_ - mx * mx;
    if (varX <= 1e-4 * mx * mx) return 0.0;
    return std::max(0.0, (sy_ - slope() * sx_) / sw_);
}

Governor::Governor(const GovernorOptions& options) : options_(options), perTier_(kGovernorTiers, 0) {}
Governor::~Governor() = default;

std::string Governor::tierName(int tier) {
    const int t = std::clamp(tier, 0, kGovernorTiers - 1);
    char buf[64];
    std::snprintf(buf, sizeof buf, "%s, LOD <= %.1f px", std::string(render::toString(kTierModes[t])).c_str(),
                  kTierThresholdPx[t]);
    return buf;
}

render::ShadingMode Governor::tierMode(int tier) {
    return kTierModes[std::clamp(tier, 0, kGovernorTiers - 1)];
}

std::unique_ptr<Governor::MeshInfo> Governor::buildMeshInfo(const scene::TriangleMesh& mesh) {
    auto info = std::make_unique<MeshInfo>();
    info->chain = scene::buildLodChain(mesh);
    info->errors = info->chain.errors();
    for (const glm::vec3& p : mesh.positions) info->radius = std::max(info->radius, double(glm::length(p)));
    return info;
}

const Governor::MeshInfo& Governor::meshInfo(const scene::TriangleMesh* mesh) {
    if (mesh->id == 0) {
        // Within one frame an address names one mesh, so items sharing it share the chain.
        for (const auto& [m, info] : frameOnly_) {
            if (m == mesh) return *info;
        }
        frameOnly_.emplace_back(mesh, buildMeshInfo(*mesh));
        return *frameOnly_.back().second;
    }
    auto it = meshes_.find(mesh->id);
    if (it == meshes_.end()) it = meshes_.emplace(mesh->id, buildMeshInfo(*mesh)).first;
    it->second->lastUsed = applies_;
    return *it->second;
}

void Governor::prepare(const render::FrameDesc& frame) {
    for (const auto& item : frame.items) {
        if (item.id != render::kGroundObjectId && item.mesh != nullptr && item.mesh->id != 0) meshInfo(item.mesh);
    }
}

namespace {
// Items per chunk of the per-object pass: tens of microseconds of work, far above the
// cost of handing a chunk out, and fixed, so no result depends on the thread count.
constexpr std::size_t kChunk = 512;
// The sphere-against-frustum test is made on blocks of this many objects, laid out as
// arrays, so that the compiler evaluates the planes for several objects at once.
constexpr std::size_t kCullBlock = 8;
// LOD levels a chain may have for the governor's per-object arrays (LodOptions::levels
// is 4 for the chains the governor builds).
constexpr std::size_t kMaxLevels = 16;
// The objects in view are sorted in this many parts on the workers (a power of two, for
// the pairwise merges), where there are at least kParallelSortMin of them.
constexpr std::size_t kSortParts = 8;
constexpr std::size_t kParallelSortMin = 4096;
}  // namespace

void Governor::apply(render::FrameDesc& frame, std::int64_t frameIndex, double wallUs,
                     std::vector<GovernorEvent>& events, const ParallelFor& parallel) {
    const double tanHalfY = std::tan(0.5 * double(frame.camera.verticalFovRad));
    const double aspect = double(options_.viewportWidth) / options_.viewportHeight;
    const double halfY = std::atan(tanHalfY), halfX = std::atan(tanHalfY * aspect);
    const double fovYDeg = 2.0 * halfY * 180.0 / std::numbers::pi;
    // projectedErrorPx's own tangent (scene/lod.cpp), formed once: the shown errors below
    // are then those selectLod would compute, bit for bit.
    const double tanHalfLod = std::tan(0.5 * fovYDeg * std::numbers::pi / 180.0);
    const double heightPx = double(options_.viewportHeight);
    const double nearM = frame.camera.nearM;
    const double viewportPx = double(options_.viewportWidth) * options_.viewportHeight;
    const double cy = std::cos(halfY), sy = std::sin(halfY), cx = std::cos(halfX), sx = std::sin(halfX);
    const glm::dmat3 viewFromRender(frame.camera.viewFromRender);

    // The last frame's id-0 chains go: that frame has been drawn.
    frameOnly_.clear();
    ++applies_;
    if (meshes_.size() > kLodChainsKept && applies_ % kEvictAfterApplies == 0) {
        std::erase_if(meshes_, [this](const auto& e) { return applies_ - e.second->lastUsed > kEvictAfterApplies; });
    }

    // 1. Serial: each item's chain (one lookup per run of items sharing a mesh) and the
    //    state slot of its id, so that the pass below only reads shared structures and
    //    writes its own items' slots.
    const std::size_t n = frame.items.size();
    Candidates& c = cands_;
    c.info.assign(n, nullptr);
    c.px.resize(n);
    c.estPixels.resize(n);
    c.lod.resize(n);
    const scene::TriangleMesh* lastMesh = nullptr;
    const MeshInfo* lastInfo = nullptr;
    for (std::size_t i = 0; i < n; ++i) {
        const render::DrawItem& item = frame.items[i];
        if (item.id == render::kGroundObjectId || item.mesh == nullptr) continue;
        if (item.mesh != lastMesh) {
            lastMesh = item.mesh;
            lastInfo = &meshInfo(item.mesh);
            SKYLIT_CHECK_LE(lastInfo->errors.size(), kMaxLevels);
        }
        c.info[i] = lastInfo;
        if (item.id >= objects_.size()) objects_.resize(std::size_t(item.id) + 1);
        // The pass below writes each id's state from one thread: two items of one id would race.
        ObjectState& st = objects_[item.id];
        SKYLIT_CHECK(st.appliedAt != applies_);
        st.appliedAt = applies_;
    }

    // 2. Per object, on the workers: view test, size on screen, each tier's LOD, and for
    //    the objects out of view their mesh and mode. Every object's result depends on its
    //    own item and state alone (a World's ids are distinct within a frame); the objects
    //    in view are listed per chunk, so that their list in item order does not depend on
    //    the thread count.
    auto finish = [&](std::size_t i, ObjectState& st) {
        const MeshInfo* info = c.info[i];
        st.lod = c.lod[i][std::size_t(st.tier)];
        render::DrawItem& item = frame.items[i];
        item.mesh = &info->chain.levels[std::size_t(st.lod)].mesh;
        item.mode = kTierModes[st.tier];
    };
    const int chunks = int((n + kChunk - 1) / kChunk);
    c.inViewByChunk.resize(std::size_t(chunks));
    for (auto& v : c.inViewByChunk) v.clear();
    c.tiersByChunk.assign(std::size_t(chunks), {});
    auto pass = [&](int chunk) {
        const std::size_t begin = std::size_t(chunk) * kChunk, end = std::min(n, begin + kChunk);
        for (std::size_t b = begin; b < end; b += kCullBlock) {
            const std::size_t m = std::min(kCullBlock, end - b);
            double vx[kCullBlock] = {}, vy[kCullBlock] = {}, vz[kCullBlock] = {}, r[kCullBlock] = {},
                   len[kCullBlock] = {};
            for (std::size_t l = 0; l < m; ++l) {
                const render::DrawItem& item = frame.items[b + l];
                if (!c.info[b + l]) continue;
                const glm::dvec3 centre(item.renderFromObject[3]);
                const double scale = glm::length(glm::dvec3(item.renderFromObject[0]));
                r[l] = c.info[b + l]->radius * scale;
                const glm::dvec3 v = viewFromRender * centre;
                vx[l] = v.x, vy[l] = v.y, vz[l] = v.z;
                len[l] = glm::length(centre);
            }
            // Sphere against the frustum's planes through the eye and the near plane.
            bool in[kCullBlock];
            for (std::size_t l = 0; l < kCullBlock; ++l) {
                in[l] = (-vz[l] + r[l] >= nearM) & (vy[l] * cy + vz[l] * sy <= r[l]) &
                        (-vy[l] * cy + vz[l] * sy <= r[l]) & (vx[l] * cx + vz[l] * sx <= r[l]) &
                        (-vx[l] * cx + vz[l] * sx <= r[l]);
            }
            for (std::size_t l = 0; l < m; ++l) {
                const std::size_t i = b + l;
                const MeshInfo* info = c.info[i];
                if (!info) continue;
                const double d = std::max(len[l] - r[l], nearM);
                c.px[i] = r[l] / d * (0.5 * options_.viewportHeight) / tanHalfY;
                c.estPixels[i] = std::min(kCoverage * std::numbers::pi * c.px[i] * c.px[i], viewportPx);
                double shown[kMaxLevels];
                const std::size_t levels = info->errors.size();
                for (std::size_t k = 0; k < levels; ++k) shown[k] = info->errors[k] * heightPx / (2.0 * d * tanHalfLod);
                const std::span<const double> shownPx(shown, levels);
                ObjectState& st = objects_[frame.items[i].id];
                const int current = st.lod;
                for (int t = 0; t < kGovernorTiers; ++t) {
                    c.lod[i][std::size_t(t)] = std::int8_t(
                        scene::selectLodFromShown(shownPx, current, kTierThresholdPx[t]));
                }
                if (in[l]) {
                    c.inViewByChunk[std::size_t(chunk)].push_back(i);
                } else {
                    // Out of view its tier cannot change below (only objects in view are
                    // degraded or restored), so its mesh and mode are final here (step 4).
                    finish(i, st);
                    ++c.tiersByChunk[std::size_t(chunk)][std::size_t(st.tier)];
                }
            }
        }
    };
    if (parallel && chunks > 1) parallel(chunks, pass);
    else
        for (int k = 0; k < chunks; ++k) pass(k);

    // 3. Serial, in item order: the prediction, then the decisions over the objects in
    //    view (a few thousand at most on screen).
    auto triangles = [&](std::size_t i, int tier) {
        return double(c.info[i]->chain.levels[std::size_t(c.lod[i][std::size_t(tier)])].triangles);
    };
    auto state = [&](std::size_t i) -> ObjectState& { return objects_[frame.items[i].id]; };
    double sumTri = 0, sumPix = 0;
    std::vector<std::size_t>& order = c.order;
    order.clear();
    for (const std::vector<std::size_t>& inView : c.inViewByChunk)
        order.insert(order.end(), inView.begin(), inView.end());
    for (std::size_t i : order) {
        const int tier = state(i).tier;
        sumTri += triangles(i, tier);
        sumPix += kTierPixelWeight[tier] * c.estPixels[i];
    }
    auto predict = [&] { return otherMs_ + geometry_.predict(sumTri) + pixels_.predict(sumPix); };
    predictedMs_ = predict();

    // Far/small first when degrading, large first when restoring; ties by id so the order
    // is a function of the frame alone. The ids are distinct, so the order is strict and
    // total and there is one sorted sequence: the parts sorted on the workers and merged
    // give it as one sort does.
    const auto smaller = [&](std::size_t a, std::size_t b) {
        if (c.px[a] != c.px[b]) return c.px[a] < c.px[b];
        return frame.items[a].id < frame.items[b].id;
    };
    if (parallel && order.size() >= kParallelSortMin) {
        std::size_t bound[kSortParts + 1];
        for (std::size_t k = 0; k <= kSortParts; ++k) bound[k] = order.size() * k / kSortParts;
        parallel(int(kSortParts), [&](int k) {
            std::sort(order.begin() + std::ptrdiff_t(bound[k]), order.begin() + std::ptrdiff_t(bound[k + 1]), smaller);
        });
        // Runs of width parts merged pairwise from one buffer into the other.
        std::vector<std::size_t>* from = &order;
        std::vector<std::size_t>* to = &c.merged;
        to->resize(order.size());
        for (std::size_t width = 1; width < kSortParts; width *= 2) {
            for (std::size_t k = 0; k < kSortParts; k += 2 * width) {
                const std::size_t lo = bound[k], mid = bound[std::min(k + width, kSortParts)],
                                  hi = bound[std::min(k + 2 * width, kSortParts)];
                std::merge(from->begin() + std::ptrdiff_t(lo), from->begin() + std::ptrdiff_t(mid),
                           from->begin() + std::ptrdiff_t(mid), from->begin() + std::ptrdiff_t(hi),
                           to->begin() + std::ptrdiff_t(lo), smaller);
            }
            std::swap(from, to);
        }
        if (from != &order) order.swap(*from);
    } else {
        std::sort(order.begin(), order.end(), smaller);
    }
    // A change against the object's last direction waits holdFrames: that is what stops a
    // tier from flickering where the prediction hovers at a threshold.
    auto allowed = [&](const ObjectState& st, int dir) {
        return st.lastDir == dir || st.lastDir == 0 || frameIndex - st.changedAt >= options_.holdFrames;
    };
    auto change = [&](std::size_t i, int to, const char* reason) {
        ObjectState& st = state(i);
        const int from = st.tier;
        sumTri += triangles(i, to) - triangles(i, from);
        sumPix += (kTierPixelWeight[to] - kTierPixelWeight[from]) * c.estPixels[i];
        st.tier = std::int8_t(to);
        st.lastDir = std::int8_t(to > from ? 1 : -1);
        st.changedAt = frameIndex;
        predictedMs_ = predict();
        events.push_back({frameIndex, wallUs, frame.items[i].id, from, to, c.px[i], predictedMs_, reason});
    };
    const double high = options_.highWater * options_.budgetMs, low = options_.lowWater * options_.budgetMs;
    if (predictedMs_ > high) {
        for (std::size_t i : order) {
            if (predictedMs_ <= high) break;
            const ObjectState& st = state(i);
            if (st.tier < kGovernorTiers - 1 && allowed(st, 1)) change(i, st.tier + 1, "over budget");
        }
    } else if (predictedMs_ < low) {
        for (auto it = order.rbegin(); it != order.rend(); ++it) {
            const std::size_t i = *it;
            const ObjectState& st = state(i);
            if (st.tier == 0 || !allowed(st, -1)) continue;
            const int to = st.tier - 1;
            const double dTri = triangles(i, to) - triangles(i, st.tier);
            const double dPix = (kTierPixelWeight[to] - kTierPixelWeight[st.tier]) * c.estPixels[i];
            const double after = otherMs_ + geometry_.predict(sumTri + dTri) + pixels_.predict(sumPix + dPix);
            if (after <= low) change(i, to, "under budget");
        }
    }

    // 4. The mesh and mode of each object in view from its tier (those out of view have
    //    theirs from step 2), and the tier counts.
    std::fill(perTier_.begin(), perTier_.end(), 0u);
    for (const auto& counts : c.tiersByChunk)
        for (std::size_t t = 0; t < counts.size(); ++t) perTier_[t] += counts[t];
    for (std::size_t i : order) {
        ObjectState& st = state(i);
        finish(i, st);
        ++perTier_[std::size_t(st.tier)];
    }
    lastTriangles_ = sumTri;
    lastPixels_ = sumPix;
}

void Governor::observe(const render::FrameStats& stats, double nonRenderMs) {
    geometry_.add(lastTriangles_, stats.geometryMs);
    pixels_.add(lastPixels_, stats.tilesMs);
    const double stages = stats.objectsMs + stats.geometryMs + stats.tilesMs;
    const double other = stats.objectsMs + std::max(0.0, stats.totalMs - stages) + nonRenderMs;
    otherMs_ = 0.9 * otherMs_ + 0.1 * other;
}

}  // namespace skylit::embed
