// LOD chains: incremental quadric decimation in OpenMesh, then a measured error per level.
// The error is found by brute geometry rather than taken from the quadrics (which bound
// squared distance to planes, not to the surface): point samples of one mesh are
// projected onto the other through a small bounding-volume hierarchy, both ways.
#include "scene/lod.h"

#include <OpenMesh/Tools/Decimater/DecimaterT.hh>
#include <OpenMesh/Tools/Decimater/ModNormalFlippingT.hh>
#include <OpenMesh/Tools/Decimater/ModQuadricT.hh>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include <glm/geometric.hpp>

#include "base/check.h"
#include "base/error.h"
#include "openmesh_bridge.h"

namespace skylit::scene {
namespace {

struct Triangle {
    glm::dvec3 a, b, c;
};

// Closest point on triangle abc to p (Ericson, Real-Time Collision Detection, 5.1.5):
// classify p against the Voronoi regions of the vertices, then the edges, else the face.
// Exact up to double rounding for any non-degenerate triangle.
glm::dvec3 closestOnTriangle(const glm::dvec3& p, const Triangle& t) {
    const glm::dvec3 ab = t.b - t.a, ac = t.c - t.a, ap = p - t.a;
    const double d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
    if (d1 <= 0.0 && d2 <= 0.0) return t.a;
    const glm::dvec3 bp = p - t.b;
    const double d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
    if (d3 >= 0.0 && d4 <= d3) return t.b;
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return t.a + ab * (d1 / (d1 - d3));
    const glm::dvec3 cp = p - t.c;
    const double d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
    if (d6 >= 0.0 && d5 <= d6) return t.c;
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return t.a + ac * (d2 / (d2 - d6));
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
        return t.b + (t.c - t.b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
    }
    const double denom = 1.0 / (va + vb + vc);
    return t.a + ab * (vb * denom) + ac * (vc * denom);
}

// Median-split AABB tree over a mesh's triangles, for nearest-surface queries.
class SurfaceBvh {
public:
    explicit SurfaceBvh(const TriangleMesh& m) {
        tris_.reserve(m.triangleCount());
        for (std::size_t t = 0; t < m.triangleCount(); ++t) {
            tris_.push_back({glm::dvec3(m.positions[m.indices[3 * t]]), glm::dvec3(m.positions[m.indices[3 * t + 1]]),
                             glm::dvec3(m.positions[m.indices[3 * t + 2]])});
        }
        SKYLIT_CHECK(!tris_.empty());
        order_.resize(tris_.size());
        for (std::size_t i = 0; i < order_.size(); ++i) order_[i] = static_cast<std::uint32_t>(i);
        nodes_.reserve(2 * tris_.size());
        nodes_.emplace_back();
        build(0, 0, order_.size());
    }

    // Distance from p to the nearest point of the surface, in mesh units.
    double distance(const glm::dvec3& p) const {
        double best2 = std::numeric_limits<double>::infinity();
        std::array<std::uint32_t, 128> stack;
        std::size_t top = 0;
        stack[top++] = 0;
        while (top > 0) {
            const Node& n = nodes_[stack[--top]];
            if (boxDistance2(n, p) >= best2) continue;
            if (n.count > 0) {
                for (std::uint32_t i = n.first; i < n.first + n.count; ++i) {
                    const glm::dvec3 q = closestOnTriangle(p, tris_[order_[i]]);
                    best2 = std::min(best2, glm::dot(q - p, q - p));
                }
                continue;
            }
            // Nearer child last, so it is popped first and prunes the other.
            const std::uint32_t l = n.first, r = n.first + 1;
            const bool leftNearer = boxDistance2(nodes_[l], p) < boxDistance2(nodes_[r], p);
            SKYLIT_CHECK_LE(top + 2, stack.size());
            stack[top++] = leftNearer ? r : l;
            stack[top++] = leftNearer ? l : r;
        }
        return std::sqrt(best2);
    }

private:
    struct Node {
        glm::dvec3 lo, hi;
        std::uint32_t first = 0;  // leaf: first index into order_; inner: left child
        std::uint32_t count = 0;  // triangles in a leaf, 0 for an inner node
    };

    static double boxDistance2(const Node& n, const glm::dvec3& p) {
        const glm::dvec3 d = glm::max(glm::max(n.lo - p, p - n.hi), glm::dvec3(0.0));
        return glm::dot(d, d);
    }

    // Fills node `node` for triangles order_[begin, end); children go to two adjacent
    // new slots, so an inner node needs one index. Indices, not references: nodes_ grows.
    void build(std::uint32_t node, std::size_t begin, std::size_t end) {
        glm::dvec3 lo(std::numeric_limits<double>::infinity()), hi(-lo);
        for (std::size_t i = begin; i < end; ++i) {
            const Triangle& t = tris_[order_[i]];
            lo = glm::min(lo, glm::min(t.a, glm::min(t.b, t.c)));
            hi = glm::max(hi, glm::max(t.a, glm::max(t.b, t.c)));
        }
        nodes_[node].lo = lo;
        nodes_[node].hi = hi;
        if (end - begin <= 4) {
            nodes_[node].first = static_cast<std::uint32_t>(begin);
            nodes_[node].count = static_cast<std::uint32_t>(end - begin);
            return;
        }
        const glm::dvec3 size = hi - lo;
        const int axis = size.x >= size.y && size.x >= size.z ? 0 : (size.y >= size.z ? 1 : 2);
        const std::size_t mid = begin + (end - begin) / 2;
        auto centroid = [&](std::uint32_t t) { return tris_[t].a[axis] + tris_[t].b[axis] + tris_[t].c[axis]; };
        std::nth_element(order_.begin() + static_cast<std::ptrdiff_t>(begin),
                         order_.begin() + static_cast<std::ptrdiff_t>(mid),
                         order_.begin() + static_cast<std::ptrdiff_t>(end),
                         [&](std::uint32_t x, std::uint32_t y) { return centroid(x) < centroid(y); });
        const auto left = static_cast<std::uint32_t>(nodes_.size());
        nodes_.emplace_back();
        nodes_.emplace_back();
        nodes_[node].first = left;
        nodes_[node].count = 0;
        build(left, begin, mid);
        build(left + 1, mid, end);
    }

    std::vector<Triangle> tris_;
    std::vector<std::uint32_t> order_;
    std::vector<Node> nodes_;
};

// The mesh's vertices, then `count` points uniform by area over its triangles.
std::vector<glm::dvec3> surfaceSamples(const TriangleMesh& m, std::size_t count, std::uint64_t seed) {
    std::vector<glm::dvec3> out;
    out.reserve(m.vertexCount() + count);
    for (const auto& p : m.positions) out.emplace_back(p);
    std::vector<double> areas(m.triangleCount());
    for (std::size_t t = 0; t < areas.size(); ++t) {
        const glm::dvec3 a(m.positions[m.indices[3 * t]]), b(m.positions[m.indices[3 * t + 1]]),
            c(m.positions[m.indices[3 * t + 2]]);
        areas[t] = 0.5 * glm::length(glm::cross(b - a, c - a));
    }
    std::mt19937_64 rng(seed);
    std::discrete_distribution<std::size_t> pick(areas.begin(), areas.end());
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (std::size_t i = 0; i < count; ++i) {
        const std::size_t t = pick(rng);
        const glm::dvec3 a(m.positions[m.indices[3 * t]]), b(m.positions[m.indices[3 * t + 1]]),
            c(m.positions[m.indices[3 * t + 2]]);
        // Square-root warp: uniform density over the triangle.
        const double s = std::sqrt(u(rng)), r = u(rng);
        out.push_back((1.0 - s) * a + s * (1.0 - r) * b + s * r * c);
    }
    return out;
}

struct OneSided {
    double max = 0.0, rms = 0.0;
};

OneSided distances(const std::vector<glm::dvec3>& samples, const SurfaceBvh& to) {
    OneSided d;
    double sum2 = 0.0;
    for (const auto& p : samples) {
        const double e = to.distance(p);
        d.max = std::max(d.max, e);
        sum2 += e * e;
    }
    d.rms = samples.empty() ? 0.0 : std::sqrt(sum2 / static_cast<double>(samples.size()));
    return d;
}

}  // namespace

std::vector<double> LodChain::errors() const {
    std::vector<double> e;
    double running = 0.0;
    for (const auto& l : levels) {
        running = std::max(running, l.errorM());
        e.push_back(running);
    }
    return e;
}

LodChain buildLodChain(const TriangleMesh& full, const LodOptions& options) {
    if (options.levels < 1 || !(options.keepFraction > 0.0 && options.keepFraction < 1.0) ||
        !(options.creaseAngleDeg >= 0.0 && options.creaseAngleDeg <= 180.0)) {
        throw InputError(
            "LOD options out of range: expected levels >= 1, keepFraction in (0, 1) "
            "and creaseAngleDeg in [0, 180]");
    }
    if (full.triangleCount() == 0) throw InputError("LOD of an empty mesh: expected triangles");

    LodChain chain;
    LodLevel base;
    base.mesh = full;
    base.triangles = full.triangleCount();
    chain.levels.push_back(std::move(base));

    MeshImportReport report;
    std::vector<std::uint32_t> sourceVertex;
    detail::OmMesh mesh = detail::buildOmMesh(detail::weldExactPositions(full), report, sourceVertex);
    mesh.update_face_normals();

    using Decimater = OpenMesh::Decimater::DecimaterT<detail::OmMesh>;
    Decimater decimater(mesh);
    OpenMesh::Decimater::ModQuadricT<detail::OmMesh>::Handle quadric;
    OpenMesh::Decimater::ModNormalFlippingT<detail::OmMesh>::Handle flipping;
    decimater.add(quadric);
    decimater.add(flipping);
    // Priority by quadric error, no cap: the chain is defined by triangle counts, and the
    // error is measured afterwards.
    decimater.module(quadric).unset_max_err();
    decimater.module(flipping).set_max_normal_deviation(60.0);
    SKYLIT_CHECK(decimater.initialize());

    const SurfaceBvh fullSurface(full);
    const std::vector<glm::dvec3> fullSamples = surfaceSamples(full, options.errorSamples, options.seed);

    std::size_t faces = mesh.n_faces();
    for (int level = 1; level < options.levels; ++level) {
        const auto target = static_cast<std::size_t>(std::llround(static_cast<double>(faces) * options.keepFraction));
        if (target < options.minTriangles) break;
        // OpenMesh counts from n_faces(), which still includes the faces the previous
        // level deleted (no garbage collection, so handles stay valid): offset by them.
        const std::size_t deleted = mesh.n_faces() - faces;
        decimater.decimate_to_faces(0, target + deleted);
        std::size_t live = 0;
        for (const auto f : mesh.faces()) live += mesh.status(f).deleted() ? 0 : 1;
        if (static_cast<double>(live) > 0.9 * static_cast<double>(chain.levels.back().triangles)) {
            break;  // the decimater is stuck (flip guard, topology): no useful level
        }
        faces = live;

        LodLevel l;
        MeshImportReport levelReport;
        l.mesh = detail::omToTriangleMesh(mesh, options.creaseAngleDeg, nullptr, levelReport);
        l.mesh.name = full.name + "-lod" + std::to_string(level);
        assignMeshId(l.mesh);
        l.triangles = l.mesh.triangleCount();
        const SurfaceBvh levelSurface(l.mesh);
        const OneSided to = distances(
            surfaceSamples(l.mesh, options.errorSamples, options.seed + static_cast<std::uint64_t>(level)),
            fullSurface);
        l.maxToFull = to.max;
        l.rmsToFull = to.rms;
        l.maxFromFull = distances(fullSamples, levelSurface).max;
        chain.levels.push_back(std::move(l));
    }
    return chain;
}

double projectedErrorPx(double errorM, double distanceM, double fovYDeg, double viewportHeightPx) {
    if (!(distanceM > 0.0)) return std::numeric_limits<double>::infinity();
    const double halfFov = 0.5 * fovYDeg * std::numbers::pi / 180.0;
    // Pixels per unit at distance d on the image centre: H / (2 d tan(fov/2)).
    return errorM * viewportHeightPx / (2.0 * distanceM * std::tan(halfFov));
}

namespace {
// The selector's rule over levels 0..last, whose shown errors in pixels shown(k) gives.
template <typename Shown>
int selectLodBy(int last, int current, const Shown& shown, double thresholdPx, double hysteresis) {
    SKYLIT_CHECK(last >= 0);
    SKYLIT_CHECK(thresholdPx > 0.0 && hysteresis >= 0.0 && hysteresis < 1.0);
    current = std::clamp(current, 0, last);
    auto coarsestWithin = [&](double limitPx) {
        int best = 0;
        for (int k = 0; k <= last; ++k) {
            if (shown(k) <= limitPx) best = k;
        }
        return best;
    };
    if (shown(current) > thresholdPx) return coarsestWithin(thresholdPx);
    return std::max(current, coarsestWithin((1.0 - hysteresis) * thresholdPx));
}
}  // namespace

int selectLod(std::span<const double> levelErrorsM, int current, double distanceM, double fovYDeg,
              double viewportHeightPx, double thresholdPx, double hysteresis) {
    SKYLIT_CHECK(!levelErrorsM.empty());
    auto shown = [&](int level) {
        return projectedErrorPx(levelErrorsM[static_cast<std::size_t>(level)], distanceM, fovYDeg, viewportHeightPx);
    };
    return selectLodBy(static_cast<int>(levelErrorsM.size()) - 1, current, shown, thresholdPx, hysteresis);
}

int selectLodFromShown(std::span<const double> shownPx, int current, double thresholdPx, double hysteresis) {
    SKYLIT_CHECK(!shownPx.empty());
    auto shown = [&](int level) { return shownPx[static_cast<std::size_t>(level)]; };
    return selectLodBy(static_cast<int>(shownPx.size()) - 1, current, shown, thresholdPx, hysteresis);
}

}  // namespace skylit::scene
