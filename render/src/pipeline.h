// Plain data handed between the renderer's stages (see renderer.h for the stages): the
// frame's constants, the per-object frames that setup makes, and the geometry blocks that
// the tiles read. Each stage takes these as arguments; none keeps a pointer to another's.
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
#include "render/object_lighting.h"
#include "render/types.h"

namespace skylit::render::detail {

// What every stage reads of the frame, fixed for its length (setup.h: frameConstants).
struct FrameConstants {
    int width = 0, height = 0;   // the target, pixels
    int tilesX = 0, tilesY = 0;  // kTileSizePx tiles covering it (the last ones partial)
    float nearM = 0.1f;          // the near plane, metres in front of the eye
    // The guard band [-kGuardBandPx, kGuardBandPx] px in NDC x and y (clip x / w, y / w).
    float gxLo = 0, gxHi = 0, gyLo = 0, gyHi = 0;
    std::uint32_t clearColour = 0;  // RGBA8 (shading.h: packRgba8)
};

// Attributes per vertex: flat and gouraud rgb (3); phong normal + position (6); lighttex per light
// (x, y) in texture units (2 each); lighttex-split rgb diffuse + (x, y) per light.
inline constexpr int kMaxAttrs = 3 + 2 * kMaxLights;

// Outcode bits against the view frustum (for trivial reject) and the guard band (for the
// decision to clip).
enum : std::uint8_t {
    kOutLeft = 1,
    kOutRight = 2,
    kOutBottom = 4,
    kOutTop = 8,
    kOutNear = 16,
    kOutGuard = 32,  // beyond the guard band in x or y (only meaningful when not kOutNear)
};

// A vertex after projection: positions only. Attributes live beside it in the geometry
// block's arena and are computed only for vertices that a binned triangle uses: on scenes
// of many small objects most triangles are back-facing or cover no pixel centre, and
// their vertices never need shading.
struct PostVertex {
    glm::vec4 clip;        // clip space: x, y, z = near (reversed-Z), w = -z_view
    std::int32_t X, Y;     // screen position, 24.8 fixed point, valid if !(outcode & near|guard)
    float invW;            // 1 / w
    std::uint8_t outcode;  // kOut* bits
    std::uint8_t pad[3];
};
static_assert(sizeof(PostVertex) == 32, "PostVertex layout");

// The per-object constants that shading reads.
struct ObjectShading {
    ShadingMode mode;
    int lightCount;
    int attrCount;
    glm::vec3 colour;   // material colour C
    float ambientTerm;  // ka * ambient level
    float kd, ks, shininess, highlightThreshold;
    glm::vec3 lightColour[kMaxLights];  // colour * intensity
    float specWeight[kMaxLights];       // ks * half-vector fade weight (light-texture modes)
    glm::vec3 towardLight[kMaxLights];  // render frame (phong, gouraud, flat)
    glm::vec3 halfVector[kMaxLights];   // per-object H, render frame (light-texture modes)
    const LightTexture* texture;        // the lobe's shared texture (light-texture modes)
    // Faithful lighttex with one light and the radial layout: the paper's colour rules
    // applied once to every texel of the shared texture for this object's material and
    // light, so a pixel is one lookup (same arithmetic as the per-pixel rules, so the
    // same image). Null where the general path is used.
    const std::uint32_t* palette;
    std::uint32_t id;
};

// A drawn object's frame state: its transforms and where its triangles start. Made for
// the objects that survive the cull only (setup.h), so a culled object holds none.
struct ObjectFrame {
    const scene::TriangleMesh* mesh;
    glm::mat4 clipFromObject;
    glm::mat4 renderFromObject;
    // The normal matrix and, per light, texFromObject and frame(H) alone (texFromRender,
    // for the per-vertex view path): render/object_lighting.h, shared with the GL backend.
    ObjectLighting lighting;
    bool perVertexView;
    std::uint64_t firstTriangle;  // in the frame's global triangle numbering
    ObjectShading shading;
};

// A triangle binned into a tile: three vertices of its geometry block's arena, and its object.
struct BinnedTri {
    std::uint32_t v[3];
    std::uint32_t object;
};
static_assert(sizeof(BinnedTri) == 16, "BinnedTri layout");

// One geometry block's output: its binned triangles per tile, and the vertices they use
// (transformed, with attributes), each stored once per block. Vertices made by clipping
// are stored here too. Only what is binned is kept: on scenes of many small objects most
// triangles are back-facing or cover no pixel centre, so the frame's memory traffic is
// the binned set, not every transformed vertex. Cache-line aligned: two workers fill
// neighbouring blocks at once, and the counters and vector ends they bump per triangle
// would otherwise share a line (measured: 1.8x slower geometry on 2 threads).
struct alignas(64) Block {
    std::vector<std::vector<BinnedTri>> bins;  // per tile, tile index ty * tilesX + tx
    std::vector<PostVertex> verts;
    std::vector<float> attrs;  // kMaxAttrs per vertex of verts
    std::uint64_t binned = 0, clippedTris = 0, backfacing = 0, shaded = 0;
};

}  // namespace skylit::render::detail

#include "render/shading.h"

namespace skylit::render::detail {

// The faithful mode's colour rules for light `l` given the texture's diffuse (n.H) and
// specular ((n.H)^s) values, for one light; the same float operations, in the same order,
// as the 8-lane ShadeLightTex in raster_kernels.inl, so a palette built from it reproduces
// that image exactly.
inline std::uint32_t shadeLightTexFaithful(const ObjectShading& sh, float diffuse, float specular, int l) {
    const glm::vec3 c = sh.colour;
    const glm::vec3 lc = sh.lightColour[l];
    const float t = diffuse * sh.kd + specular * sh.specWeight[l];
    const float body = std::max(t - sh.ambientTerm, 0.0f);
    const bool highlight = t >= sh.highlightThreshold;
    const float r = c.r * sh.ambientTerm + (highlight ? lc.r : body * (c.r * lc.r));
    const float g = c.g * sh.ambientTerm + (highlight ? lc.g : body * (c.g * lc.g));
    const float b = c.b * sh.ambientTerm + (highlight ? lc.b : body * (c.b * lc.b));
    return packRgba8({r, g, b});
}

}  // namespace skylit::render::detail
