// Plain data handed between the renderer's stages (see renderer.h for the stages).
// Layouts on the hot path are pinned with static_assert so that a change that grows them
// shows up here rather than as a silent slowdown.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "render/light_texture.h"
#include "render/limits.h"
#include "render/types.h"

namespace skylit::render::detail {

// Attributes per vertex: gouraud rgb (3); phong normal + position (6); lighttex per light
// (x, y) in texture units (2 each); lighttex-split rgb diffuse + (x, y) per light.
inline constexpr int kMaxAttrs = 3 + 2 * kMaxLights;

// Outcode bits against the view frustum (for trivial reject) and the guard band (for the
// decision to clip).
enum : std::uint8_t {
    kOutLeft = 1, kOutRight = 2, kOutBottom = 4, kOutTop = 8, kOutNear = 16,
    kOutGuard = 32,  // beyond the guard band in x or y (only meaningful when not kOutNear)
};

struct PostVertex {
    glm::vec4 clip;        // clip space: x, y, z = near (reversed-Z), w = -z_view
    std::int32_t X, Y;     // screen position, 24.8 fixed point, valid if !(outcode & near|guard)
    float invW;            // 1 / w
    std::uint8_t outcode;  // kOut* bits
    std::uint8_t pad[3];
    float attr[kMaxAttrs];
};
static_assert(sizeof(PostVertex) == 16 + 8 + 4 + 4 + 4 * kMaxAttrs, "PostVertex layout");

// The per-object constants that shading reads.
struct ObjectShading {
    ShadingMode mode;
    int lightCount;
    int attrCount;
    glm::vec3 colour;     // material colour C
    float ambientTerm;    // ka * ambient level
    float kd, ks, shininess, highlightThreshold;
    glm::vec3 lightColour[kMaxLights];  // colour * intensity
    float specWeight[kMaxLights];       // ks * half-vector fade weight (light-texture modes)
    glm::vec3 towardLight[kMaxLights];  // render frame (phong, gouraud, flat)
    glm::vec3 halfVector[kMaxLights];   // per-object H, render frame (light-texture modes)
    const LightTexture* texture;        // the lobe's shared texture (light-texture modes)
    std::uint32_t id;
};

// One object's frame state: where its vertices are in the arena, its transforms.
struct ObjectFrame {
    const scene::TriangleMesh* mesh;
    glm::mat4 clipFromObject;
    glm::mat4 renderFromObject;
    glm::mat3 normalRenderFromObject;  // inverse-transpose, not normalised
    glm::mat3 texFromObject[kMaxLights];
    glm::mat3 texFromRender[kMaxLights];  // frame(H) alone, for the per-vertex view path
    bool perVertexView;
    std::uint32_t firstVertex;  // in the frame's vertex arena
    std::uint64_t firstTriangle;  // in the frame's global triangle numbering
    bool culled;
    ObjectShading shading;
};

// A triangle binned into a tile: three vertex references and its object. A reference with
// the top bit set points into the binning block's own arena of clipped vertices.
struct BinnedTri {
    std::uint32_t v[3];
    std::uint32_t object;
    std::uint32_t flatColour;  // packed RGBA8 face colour (flat mode only)
};
static_assert(sizeof(BinnedTri) == 20, "BinnedTri layout");
inline constexpr std::uint32_t kClippedBit = 0x80000000u;

}  // namespace skylit::render::detail
