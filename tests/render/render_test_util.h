// Small helpers shared by the render tests: camera orientation, per-channel image
// differences in 0-255 units, a bitwise hash of a frame, and a scene of a few spheres.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/mat3x3.hpp>

#include "render/renderer.h"
#include "render/types.h"
#include "scene/mesh.h"

namespace skylit::test {

// viewFromRender for a camera looking along unit `forward` (render frame) with `up` as the
// rough up direction: rows are right, up, back (view looks down -Z).
inline glm::mat3 viewLookingAlong(const glm::vec3& forward, const glm::vec3& upHint = {0, 1, 0}) {
    const glm::vec3 back = -glm::normalize(forward);
    glm::vec3 up0 = std::abs(glm::dot(upHint, back)) > 0.99f ? glm::vec3(1, 0, 0) : upHint;
    const glm::vec3 right = glm::normalize(glm::cross(up0, back));
    const glm::vec3 up = glm::cross(back, right);
    return glm::transpose(glm::mat3(right, up, back));  // rows right, up, back
}

inline int channel(std::uint32_t c, int k) {
    return static_cast<int>((c >> (8 * k)) & 0xFFu);
}

// Largest R, G or B difference in 0-255 units over pixels where mask is nonzero (or all).
inline int maxChannelDiff(const std::vector<std::uint32_t>& a, const std::vector<std::uint32_t>& b,
                          const std::vector<std::uint8_t>& mask = {}) {
    int worst = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        if (!mask.empty() && !mask[i]) continue;
        for (int k = 0; k < 3; ++k) worst = std::max(worst, std::abs(channel(a[i], k) - channel(b[i], k)));
    }
    return worst;
}

// FNV-1a over the bytes of the colour and depth buffers: equal hashes mean equal bits.
inline std::uint64_t frameHash(const render::RenderTarget& t, std::uint64_t h = 1469598103934665603ull) {
    auto mix = [&h](const void* p, std::size_t n) {
        const auto* b = static_cast<const unsigned char*>(p);
        for (std::size_t i = 0; i < n; ++i) h = (h ^ b[i]) * 1099511628211ull;
    };
    mix(t.colour.data(), t.colour.size() * sizeof(std::uint32_t));
    mix(t.depth.data(), t.depth.size() * sizeof(float));
    return h;
}

inline scene::Material benchMaterial(glm::vec3 colour = {0.8f, 0.5f, 0.3f}) {
    scene::Material m;
    m.colour = colour;
    m.ambient = 0.1f;
    m.diffuse = 0.7f;
    m.specular = 0.6f;
    m.shininess = 32.0f;
    return m;
}

// A frame of one mesh drawn `count` times in a row across the view at distance ~4 m, each
// instance turned differently, with the light of docs/bench-scenes.md.
inline render::FrameDesc rowOfMeshes(const scene::TriangleMesh& mesh, int count, render::ShadingMode mode) {
    render::FrameDesc f;
    f.lights.push_back({glm::normalize(glm::vec3(-1.0f, 1.0f, 2.0f)), glm::vec3(1.0f), 1.0f});
    for (int i = 0; i < count; ++i) {
        const float x = (static_cast<float>(i) - 0.5f * static_cast<float>(count - 1)) * 1.1f;
        glm::mat4 m = glm::translate(glm::mat4(1.0f), glm::vec3(x, 0.15f * static_cast<float>(i % 2), -4.0f));
        m = glm::rotate(m, 0.7f * static_cast<float>(i), glm::normalize(glm::vec3(1.0f, 2.0f, 0.5f)));
        render::DrawItem item;
        item.mesh = &mesh;
        item.renderFromObject = m;
        item.material = benchMaterial(glm::vec3(0.3f + 0.2f * static_cast<float>(i % 3), 0.6f, 0.8f));
        item.material.shininess = i % 2 ? 32.0f : 8.0f;
        item.mode = mode;
        item.id = static_cast<std::uint32_t>(i);
        f.items.push_back(item);
    }
    return f;
}

}  // namespace skylit::test
