// The frame-budget governor: per-object tiers from screen size and an online-calibrated
// cost model, with hysteresis (embed/governor.h states the model and the policy).
#include "embed/governor.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <glm/geometric.hpp>
#include <numbers>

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

void Governor::apply(render::FrameDesc& frame, std::int64_t frameIndex, double wallUs,
                     std::vector<GovernorEvent>& events) {
    struct Candidate {
        std::size_t item;
        ObjectState* state;
        const MeshInfo* info;
        double px, estPixels;
        int lod[kGovernorTiers];
        bool inView;
    };
    const double tanHalfY = std::tan(0.5 * double(frame.camera.verticalFovRad));
    const double aspect = double(options_.viewportWidth) / options_.viewportHeight;
    const double halfY = std::atan(tanHalfY), halfX = std::atan(tanHalfY * aspect);
    const double fovYDeg = 2.0 * halfY * 180.0 / std::numbers::pi;
    const double nearM = frame.camera.nearM;
    const double viewportPx = double(options_.viewportWidth) * options_.viewportHeight;

    // The last frame's id-0 chains go: that frame has been drawn.
    frameOnly_.clear();
    ++applies_;
    if (meshes_.size() > kLodChainsKept && applies_ % kEvictAfterApplies == 0) {
        std::erase_if(meshes_, [this](const auto& e) { return applies_ - e.second->lastUsed > kEvictAfterApplies; });
    }

    std::vector<Candidate> cands;
    cands.reserve(frame.items.size());
    for (std::size_t i = 0; i < frame.items.size(); ++i) {
        render::DrawItem& item = frame.items[i];
        if (item.id == render::kGroundObjectId || item.mesh == nullptr) continue;
        Candidate c{};
        c.item = i;
        c.info = &meshInfo(item.mesh);
        c.state = &objects_[item.id];
        const glm::dvec3 centre(item.renderFromObject[3]);
        const double scale = glm::length(glm::dvec3(item.renderFromObject[0]));
        const double r = c.info->radius * scale;
        const glm::dvec3 v = glm::dmat3(frame.camera.viewFromRender) * centre;
        // Sphere against the frustum's planes through the eye and the near plane.
        const double cy = std::cos(halfY), sy = std::sin(halfY), cx = std::cos(halfX), sx = std::sin(halfX);
        c.inView = -v.z + r >= nearM && v.y * cy + v.z * sy <= r && -v.y * cy + v.z * sy <= r &&
                   v.x * cx + v.z * sx <= r && -v.x * cx + v.z * sx <= r;
        const double d = std::max(glm::length(centre) - r, nearM);
        c.px = r / d * (0.5 * options_.viewportHeight) / tanHalfY;
        c.estPixels = std::min(kCoverage * std::numbers::pi * c.px * c.px, viewportPx);
        for (int t = 0; t < kGovernorTiers; ++t) {
            c.lod[t] = scene::selectLod(c.info->errors, c.state->lod, d, fovYDeg, options_.viewportHeight,
                                        kTierThresholdPx[t]);
        }
        cands.push_back(c);
    }

    auto triangles = [](const Candidate& c, int tier) {
        return double(c.info->chain.levels[std::size_t(c.lod[tier])].triangles);
    };
    double sumTri = 0, sumPix = 0;
    for (const Candidate& c : cands) {
        if (!c.inView) continue;
        sumTri += triangles(c, c.state->tier);
        sumPix += kTierPixelWeight[c.state->tier] * c.estPixels;
    }
    auto predict = [&] { return otherMs_ + geometry_.predict(sumTri) + pixels_.predict(sumPix); };
    predictedMs_ = predict();

    // Far/small first when degrading, large first when restoring; ties by id so the order
    // is a function of the frame alone.
    std::vector<std::size_t> order;
    for (std::size_t k = 0; k < cands.size(); ++k) {
        if (cands[k].inView) order.push_back(k);
    }
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        if (cands[a].px != cands[b].px) return cands[a].px < cands[b].px;
        return frame.items[cands[a].item].id < frame.items[cands[b].item].id;
    });
    // A change against the object's last direction waits holdFrames: that is what stops a
    // tier from flickering where the prediction hovers at a threshold.
    auto allowed = [&](const Candidate& c, int dir) {
        return c.state->lastDir == dir || c.state->lastDir == 0 ||
               frameIndex - c.state->changedAt >= options_.holdFrames;
    };
    auto change = [&](Candidate& c, int to, const char* reason) {
        const int from = c.state->tier;
        sumTri += triangles(c, to) - triangles(c, from);
        sumPix += (kTierPixelWeight[to] - kTierPixelWeight[from]) * c.estPixels;
        c.state->tier = to;
        c.state->lastDir = to > from ? 1 : -1;
        c.state->changedAt = frameIndex;
        predictedMs_ = predict();
        events.push_back({frameIndex, wallUs, frame.items[c.item].id, from, to, c.px, predictedMs_, reason});
    };
    const double high = options_.highWater * options_.budgetMs, low = options_.lowWater * options_.budgetMs;
    if (predictedMs_ > high) {
        for (std::size_t k : order) {
            if (predictedMs_ <= high) break;
            Candidate& c = cands[k];
            if (c.state->tier < kGovernorTiers - 1 && allowed(c, 1)) change(c, c.state->tier + 1, "over budget");
        }
    } else if (predictedMs_ < low) {
        for (auto it = order.rbegin(); it != order.rend(); ++it) {
            Candidate& c = cands[*it];
            if (c.state->tier == 0 || !allowed(c, -1)) continue;
            const int to = c.state->tier - 1;
            const double dTri = triangles(c, to) - triangles(c, c.state->tier);
            const double dPix = (kTierPixelWeight[to] - kTierPixelWeight[c.state->tier]) * c.estPixels;
            const double after = otherMs_ + geometry_.predict(sumTri + dTri) + pixels_.predict(sumPix + dPix);
            if (after <= low) change(c, to, "under budget");
        }
    }

    std::fill(perTier_.begin(), perTier_.end(), 0u);
    for (Candidate& c : cands) {
        const int tier = c.state->tier;
        c.state->lod = c.lod[tier];
        render::DrawItem& item = frame.items[c.item];
        item.mesh = &c.info->chain.levels[std::size_t(c.state->lod)].mesh;
        item.mode = kTierModes[tier];
        ++perTier_[std::size_t(tier)];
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
