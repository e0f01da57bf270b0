// Procedural meshes that scene builds itself, mesh normalisation for the bench, and the
// process-wide source of mesh ids.
#include "scene/mesh.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include "base/error.h"

namespace skylit::scene {

std::uint64_t assignMeshId(TriangleMesh& mesh) {
    // Relaxed is enough: the ids need only be distinct, and fetch_add on one atomic gives
    // every caller a different value whatever the ordering of other memory.
    static std::atomic<std::uint64_t> next{1};
    mesh.id = next.fetch_add(1, std::memory_order_relaxed);
    return mesh.id;
}

TriangleMesh makeUvSphere(int stacks, int slices) {
    if (stacks < 2 || slices < 3) {
        throw InputError("UV sphere needs stacks >= 2 and slices >= 3, got " + std::to_string(stacks) + "x" +
                         std::to_string(slices));
    }
    TriangleMesh m;
    m.name = "uvsphere-" + std::to_string(stacks) + "x" + std::to_string(slices);
    const auto S = static_cast<std::uint32_t>(stacks);
    const auto L = static_cast<std::uint32_t>(slices);
    m.positions.reserve(2 + (S - 1) * L);
    m.positions.emplace_back(0.0f, 1.0f, 0.0f);
    for (std::uint32_t i = 1; i < S; ++i) {
        const double theta = std::numbers::pi * i / S;
        for (std::uint32_t j = 0; j < L; ++j) {
            const double phi = 2.0 * std::numbers::pi * j / L;
            m.positions.emplace_back(static_cast<float>(std::sin(theta) * std::cos(phi)),
                                     static_cast<float>(std::cos(theta)),
                                     static_cast<float>(-std::sin(theta) * std::sin(phi)));
        }
    }
    m.positions.emplace_back(0.0f, -1.0f, 0.0f);
    m.normals = m.positions;

    const std::uint32_t south = 1 + (S - 1) * L;
    auto ring = [L](std::uint32_t i, std::uint32_t j) { return 1 + (i - 1) * L + (j % L); };
    m.indices.reserve(6 * L * (S - 1));
    // Counter-clockwise seen from outside (the outward-winding test holds this): with phi
    // growing toward -z, (pole, ring j, ring j+1) faces +y at the north cap.
    for (std::uint32_t j = 0; j < L; ++j) {
        m.indices.insert(m.indices.end(), {0u, ring(1, j), ring(1, j + 1)});
    }
    for (std::uint32_t i = 1; i + 1 < S; ++i) {
        for (std::uint32_t j = 0; j < L; ++j) {
            const std::uint32_t a = ring(i, j), b = ring(i, j + 1);
            const std::uint32_t c = ring(i + 1, j), d = ring(i + 1, j + 1);
            m.indices.insert(m.indices.end(), {a, c, d, a, d, b});
        }
    }
    for (std::uint32_t j = 0; j < L; ++j) {
        m.indices.insert(m.indices.end(), {south, ring(S - 1, j + 1), ring(S - 1, j)});
    }
    return m;
}

void normalizeToUnitRadius(TriangleMesh& mesh) {
    if (mesh.positions.empty()) return;
    glm::vec3 lo = mesh.positions[0], hi = mesh.positions[0];
    for (const auto& p : mesh.positions) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    const glm::vec3 centre = 0.5f * (lo + hi);
    float radius = 0.0f;
    for (const auto& p : mesh.positions) radius = std::max(radius, glm::length(p - centre));
    if (!(radius > 0.0f)) return;
    for (auto& p : mesh.positions) p = (p - centre) / radius;
}

}  // namespace skylit::scene
