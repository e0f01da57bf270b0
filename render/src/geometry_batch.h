// The geometry stage's inner loops, each as a slow obvious reference and an 8-lane AVX2
// batch that gives the reference's answer bit for bit (chosen at run time, where the
// processor has AVX2): the vertex transform to clip space and the snap to fixed point
// (transformVertex, transformBatch8), and the per-triangle cull decided before any
// per-triangle setup: trivial reject on the outcodes, the hand-off to clipping, zero
// area, back faces, and the early reject of triangles that cover no pixel centre
// (fill_rule.h; cullTriangle, cullBatch8). On scenes of many small objects about nine in
// ten triangles end in the cull, so these two are most of the stage.
#pragma once

#include <cstddef>
#include <cstdint>

#if defined(__x86_64__) || defined(__i386__)
#include <xmmintrin.h>
#endif

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>

#include "pipeline.h"

namespace skylit::render::detail {

// float to the nearest int, ties to even (the default rounding mode), as std::lrint; the
// library call it compiles to otherwise spills the whole vertex loop's state around it.
// In range for every caller: snapped coordinates lie within the guard band.
static inline std::int32_t roundToInt(float x) {
#if defined(__SSE__) || defined(__x86_64__)
    return _mm_cvtss_si32(_mm_set_ss(x));
#else
    return static_cast<std::int32_t>(std::lrint(x));
#endif
}

// Fills v's outcode (frustum, guard band; NaN as behind the near plane, so the clip path
// drops it) from v.clip and, where neither near nor guard is set, its 1 / w and the
// screen position snapped to 24.8 fixed point (round to nearest even); otherwise invW =
// 0, X = Y = 0. The reference the batch below matches.
void finishVertex(const FrameConstants& fc, PostVertex& v);

// v = the object-space point p taken to clip space (glm's mat4 * vec4, in its order of
// operations) and finished (finishVertex). The reference.
void transformVertex(const FrameConstants& fc, const glm::mat4& clipFromObject, const glm::vec3& p, PostVertex& v);

// transformVertex on positions[0..7] into out[0..7], 8 at a time, bit for bit the same
// (padding bytes zero). Only when batchAvailable().
void transformBatch8(const FrameConstants& fc, const glm::mat4& clipFromObject, const glm::vec3* positions,
                     PostVertex* out);

// The pixel-centre box of a binned triangle, in tiles (inclusive).
struct TileSpan {
    int tx0, tx1, ty0, ty1;
};

// What the cull reads of the frame: the target in pixels and RenderOptions::cullBackFaces.
struct CullParams {
    int width = 0, height = 0;
    bool cullBackFaces = true;
};

// The fate of one triangle in the geometry stage.
enum class TriangleFate : std::uint8_t {
    Outside,     // every vertex beyond one frustum plane (outcodes)
    Clip,        // a vertex behind the near plane or beyond the guard band: the clip path
    ZeroArea,    // snapped to a line or a point
    BackFacing,  // culled as a back face (counted in Block::backfacing)
    NoCentre,    // covers no pixel centre (of the target)
    Binned,      // covers a pixel centre: binned to the tiles of its span
};

// The reference cull of a snapped triangle whose three vertices are all in front of the
// near plane and inside the guard band (no kOutNear, kOutGuard): ZeroArea, BackFacing,
// NoCentre or Binned, with `span` set for Binned. Exact (int64 edge functions, the
// top-left rule of fill_rule.h), as the tile kernels decide coverage.
TriangleFate coverageFate(const PostVertex* const pv[3], const CullParams& p, TileSpan& span);

// The reference cull of any triangle of transformed vertices: Outside or Clip from the
// outcodes, otherwise coverageFate.
TriangleFate cullTriangle(const PostVertex* const pv[3], const CullParams& p, TileSpan& span);

// cullBatch8 over the triangles [0, count) of idx, count a multiple of 8, with the kept
// triangles compacted in order: for each triangle that is Binned or left to the reference
// (cullBatch8's binMask and scalarMask), tri[n] = its index, with kNeedsReference set for
// the latter, and span[n] = its tile span packed a byte a bound (tx0 | tx1 << 8 | ty0 <<
// 16 | ty1 << 24; meaningless for the latter). tri and span need room for count + 8
// (whole vectors are stored). Returns n; adds the back faces to backFacing. Only when
// batchAvailable().
inline constexpr std::uint32_t kNeedsReference = 0x80000000u;
std::size_t cullRange(const PostVertex* pv, const std::uint32_t* idx, std::size_t count, const CullParams& p,
                      std::uint32_t* tri, std::uint32_t* span, std::uint32_t& backFacing);

// The light texture's mapping of a unit texture-frame direction's (x, y) to texel units
// (the layouts of light_texture.h); zero without a texture.
struct TexMapping {
    float scale = 0.0f, offset = 0.0f;
};
TexMapping texMapping(const LightTexture* tex);

// A vertex's light-texture coordinates out[0..1] from its direction t in the texture
// frame (any length): t normalised (+Z where zero), a back-side direction (t.z < 0)
// clamped to the rim, where the texture is dark, so that interpolation toward a front
// vertex never crosses bright texels; then mapped. Float rounding; the reference.
void texCoords(glm::vec3 t, const TexMapping& map, float out[2]);

// The faithful lighttex attributes with one frame per object (ObjectFrame::perVertexView
// off) of 8 vertices at once: for lane k, attrs + slot[k] * kMaxAttrs gets, for each
// light l, texCoords(texFromObject[l] * normals[vertex[k]], map), bit for bit. Returns the
// lanes whose normal is zero, NaN or infinite, whose attributes are left unwritten for
// the caller's reference path (which repairs the normal). Only when batchAvailable().
std::uint32_t lightTexAttributes8(const glm::mat3* texFromObject, int lightCount, const TexMapping& map,
                                  const glm::vec3* normals, const std::uint32_t* vertex, const std::uint32_t* slot,
                                  float* attrs);

// 8 triangles culled at once. binMask bit k: triangle k is Binned, its span in the
// arrays; scalarMask bit k: triangle k is not decided here (Clip, or a rare case the
// 8-lane arithmetic does not cover exactly: a pixel-centre box of at most 4 centres on a
// triangle more than 128 px across, possible where the screen edge clamps the box) and
// must go through cullTriangle and the clip path; backFacing: how many of the others were
// BackFacing. Every other triangle is Outside, ZeroArea, BackFacing or NoCentre.
struct CullBatch {
    std::uint32_t binMask = 0, scalarMask = 0, backFacing = 0;
    std::int32_t tx0[8], tx1[8], ty0[8], ty1[8];
};

// Whether the batches may be called: built with them and the processor has AVX2 (and
// SKYLIT_GEOMETRY=scalar is not set, which forces the references, for comparisons).
bool batchAvailable();

// Culls the 8 triangles whose vertex indices are idx[3k], idx[3k + 1], idx[3k + 2]
// (k = 0..7) into pv, every one transformed. Only when batchAvailable().
void cullBatch8(const PostVertex* pv, const std::uint32_t* idx, const CullParams& p, CullBatch& out);

}  // namespace skylit::render::detail
