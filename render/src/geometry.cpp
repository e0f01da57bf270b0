// Stage 2, geometry: one block of triangles transformed, clipped, binned and shaded
// (geometry.h).
#include "geometry.h"

#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

#include "base/check.h"
#include "geometry_batch.h"
#include "render/projection.h"
#include "render/shading.h"

namespace skylit::render::detail {

namespace {

// A clip-space vertex with attributes, for the clipping path only.
struct ClipVertex {
    glm::vec4 clip;
    float attr[kMaxAttrs];
};

// The geometry of one block: the frame's inputs, read only; the block and the scratch it
// writes are passed to each call.
struct BlockBuilder {
    const FrameConstants fc;  // a copy: read per vertex, kept beside the code that reads it
    const bool cullBackFaces;
    const std::vector<ObjectFrame>& objects;
    const CullParams cull{fc.width, fc.height, cullBackFaces};

    void computeAttributes(const ObjectFrame& o, std::uint32_t local, float* out) const;
    void binTriangle(Block& block, std::uint32_t objectIndex, GeometryScratch& sc, const std::uint32_t idx[3]) const;
    void binCovered(Block& block, std::uint32_t objectIndex, GeometryScratch& sc, const std::uint32_t idx[3],
                    const TileSpan& span) const;
    void binRange(Block& block, std::uint32_t objectIndex, GeometryScratch& sc, const std::uint32_t* idx,
                  std::size_t count, bool batch) const;
    void flushAttributes(Block& block, const ObjectFrame& o, GeometryScratch& sc) const;
    void clipAndBin(Block& block, std::uint32_t objectIndex, const PostVertex* src[3],
                    const std::uint32_t idx[3]) const;
    bool coverage(Block& block, const PostVertex* const pv[3], TileSpan& span) const;
    void pushBins(Block& block, const TileSpan& span, const BinnedTri& bt) const;
};

// x turned by the rotation that takes unit `from` onto unit `to` about from x to
// (Rodrigues). Accurate to float rounding for angles up to ~170 degrees; beyond that (an
// eye almost inside the object, where one frame cannot serve it) x is returned unturned.
glm::vec3 rotateOnto(const glm::vec3& x, const glm::vec3& from, const glm::vec3& to) {
    const float c = glm::dot(from, to);
    if (c < -0.985f) return x;
    const glm::vec3 k = glm::cross(from, to);
    return x * c + glm::cross(k, x) + k * (glm::dot(k, x) / (1.0f + c));
}

// Per-vertex attributes of each mode (see pipeline.h for the layout).
void BlockBuilder::computeAttributes(const ObjectFrame& o, std::uint32_t i, float* attr) const {
    const ObjectShading& sh = o.shading;
    const scene::TriangleMesh& mesh = *o.mesh;
    const LightTexture* tex = sh.texture;
    const TexMapping map = texMapping(tex);
    const glm::vec4 p(mesh.positions[i], 1.0f);
    glm::vec3 nObj = mesh.normals[i];
    // A zero, NaN or infinite normal (scene's loaders repair them; other callers may not) is
    // taken as facing the viewer, so no NaN reaches the attributes. transpose(linear part)
    // maps a render-frame direction d to an object normal that the normal matrix maps to d.
    if (const float n2 = glm::dot(nObj, nObj); !(n2 > 0.0f && n2 <= std::numeric_limits<float>::max())) {
        const glm::vec3 pr(o.renderFromObject * p);
        const float len = glm::length(pr);
        nObj = glm::transpose(glm::mat3(o.renderFromObject)) * (len > 0.0f ? -pr / len : glm::vec3(0.0f, 0.0f, 1.0f));
    }
    switch (sh.mode) {
        case ShadingMode::Flat:
        case ShadingMode::Gouraud: {
            DirectionalLight lights[kMaxLights];
            for (int l = 0; l < sh.lightCount; ++l) lights[l] = {sh.towardLight[l], sh.lightColour[l], 1.0f};
            scene::Material mat;
            mat.colour = sh.colour;
            mat.ambient = sh.ambientTerm;
            mat.diffuse = sh.kd;
            mat.specular = sh.ks;
            mat.shininess = sh.shininess;
            const glm::vec3 pr(o.renderFromObject * p);
            const glm::vec3 n = glm::normalize(o.lighting.normalRenderFromObject * nObj);
            const glm::vec3 c = blinnPhong(n, glm::normalize(-pr), lights, sh.lightCount, mat, 1.0f);
            // Kept from the formatter: three channels to a line.
            // clang-format off
            attr[0] = c.r; attr[1] = c.g; attr[2] = c.b;
            // clang-format on
            break;
        }
        case ShadingMode::Phong: {
            const glm::vec3 pr(o.renderFromObject * p);
            const glm::vec3 n = glm::normalize(o.lighting.normalRenderFromObject * nObj);
            // Kept from the formatter: three channels to a line.
            // clang-format off
            attr[0] = n.x; attr[1] = n.y; attr[2] = n.z;
            // clang-format on
            attr[3] = pr.x;
            attr[4] = pr.y;
            attr[5] = pr.z;
            break;
        }
        case ShadingMode::LightTex:
        case ShadingMode::LightTexSplit: {
            int a = 0;
            glm::vec3 n(0.0f), towardEye(0.0f);
            if (sh.mode == ShadingMode::LightTexSplit) {
                n = glm::normalize(o.lighting.normalRenderFromObject * nObj);
                if (o.perVertexView) {
                    const glm::vec3 pr(o.renderFromObject * p);
                    const float len = glm::length(pr);
                    towardEye = len > 0.0f ? -pr / len : glm::vec3(0.0f, 0.0f, 1.0f);
                }
                glm::vec3 d(sh.ambientTerm);
                for (int l = 0; l < sh.lightCount; ++l) {
                    d += sh.kd * std::max(glm::dot(n, sh.towardLight[l]), 0.0f) * sh.lightColour[l];
                }
                d *= sh.colour;
                // Kept from the formatter: three channels to a line.
                // clang-format off
                attr[0] = d.r; attr[1] = d.g; attr[2] = d.b;
                // clang-format on
                a = 3;
            }
            for (int l = 0; l < sh.lightCount; ++l) {
                glm::vec3 t;
                if (o.perVertexView) {
                    t = o.lighting.texFromRender[l] *
                        rotateOnto(n, halfVector(sh.towardLight[l], towardEye).h, sh.halfVector[l]);
                } else {
                    t = o.lighting.texFromObject[l] * nObj;
                }
                texCoords(t, map, attr + a + 2 * l);
            }
            break;
        }
    }
}

// Whether a snapped triangle (no vertex behind the near plane or beyond the guard band)
// covers a pixel centre, and if so the tiles its pixel-centre box touches
// (geometry_batch.h: coverageFate). Counts back faces in the block.
bool BlockBuilder::coverage(Block& block, const PostVertex* const pv[3], TileSpan& span) const {
    const TriangleFate fate = coverageFate(pv, cull, span);
    if (fate == TriangleFate::BackFacing) ++block.backfacing;
    return fate == TriangleFate::Binned;
}

void BlockBuilder::pushBins(Block& block, const TileSpan& span, const BinnedTri& bt) const {
    for (int ty = span.ty0; ty <= span.ty1; ++ty)
        for (int tx = span.tx0; tx <= span.tx1; ++tx) block.bins[ty * fc.tilesX + tx].push_back(bt);
    ++block.binned;
}

// idx: the triangle's vertices, local to the object, all transformed in sc.pv. The
// reference path, one triangle at a time (geometry_batch.h: cullTriangle).
void BlockBuilder::binTriangle(Block& block, std::uint32_t objectIndex, GeometryScratch& sc,
                               const std::uint32_t idx[3]) const {
    const PostVertex* pv[3] = {&sc.pv[idx[0]], &sc.pv[idx[1]], &sc.pv[idx[2]]};
    TileSpan span;
    switch (cullTriangle(pv, cull, span)) {
        case TriangleFate::Clip: clipAndBin(block, objectIndex, pv, idx); return;
        case TriangleFate::BackFacing: ++block.backfacing; return;
        case TriangleFate::Binned: binCovered(block, objectIndex, sc, idx, span); return;
        default: return;
    }
}

// The triangles idx[0 .. 3 count) of object objectIndex, all transformed in sc.pv: whole
// batches of 8 culled at once (cullRange) where there is the batch, then the kept ones,
// and those the batch leaves to the reference, taken in their order, then the rest one
// at a time; so the bins and the block's vertices come out as binTriangle alone would
// leave them.
void BlockBuilder::binRange(Block& block, std::uint32_t objectIndex, GeometryScratch& sc, const std::uint32_t* idx,
                            std::size_t count, bool batch) const {
    std::size_t done = 0;
    if (batch) {
        done = count & ~std::size_t{7};
        // GeometryScratch::begin sized the kept lists for the whole object (count is a part of it).
        SKYLIT_CHECK_LE(done + 8, sc.keptTri.size());
        std::uint32_t backFacing = 0;
        const std::size_t kept = cullRange(sc.pv.data(), idx, done, cull, sc.keptTri.data(), sc.keptSpan.data(),
                                           backFacing);
        block.backfacing += backFacing;
        for (std::size_t k = 0; k < kept; ++k) {
            const std::uint32_t tri = sc.keptTri[k];
            const std::uint32_t* v = idx + 3 * static_cast<std::size_t>(tri & ~kNeedsReference);
            if (tri & kNeedsReference) {
                binTriangle(block, objectIndex, sc, v);
            } else {
                const std::uint32_t sp = sc.keptSpan[k];
                binCovered(block, objectIndex, sc, v,
                           TileSpan{static_cast<int>(sp & 0xffu), static_cast<int>((sp >> 8) & 0xffu),
                                    static_cast<int>((sp >> 16) & 0xffu), static_cast<int>(sp >> 24)});
            }
        }
    }
    for (std::size_t k = done; k < count; ++k) binTriangle(block, objectIndex, sc, idx + 3 * k);
}

// The block keeps each vertex it uses once, shaded when first used.
void BlockBuilder::binCovered(Block& block, std::uint32_t objectIndex, GeometryScratch& sc, const std::uint32_t idx[3],
                              const TileSpan& span) const {
    const ObjectFrame& o = objects[objectIndex];
    BinnedTri bt{{0, 0, 0}, objectIndex};
    for (int k = 0; k < 3; ++k) {
        const std::uint32_t i = idx[k];
        if (sc.slotGen[i] != sc.gen) {
            sc.slotGen[i] = sc.gen;
            sc.slot[i] = static_cast<std::uint32_t>(block.verts.size());
            block.verts.push_back(sc.pv[i]);
            block.attrs.resize(block.attrs.size() + kMaxAttrs);
            if (sc.deferAttributes) {
                sc.pendingVertex.push_back(i);
                sc.pendingSlot.push_back(sc.slot[i]);
            } else if (o.shading.attrCount > 0) {
                computeAttributes(o, i, block.attrs.data() + block.attrs.size() - kMaxAttrs);
            }
            ++block.shaded;
        }
        bt.v[k] = sc.slot[i];
    }
    pushBins(block, span, bt);
}

// The attributes that binCovered deferred for object o, 8 vertices at a time, the rest
// and any lane the batch declines (a normal to repair) by the reference.
void BlockBuilder::flushAttributes(Block& block, const ObjectFrame& o, GeometryScratch& sc) const {
    const std::size_t n = sc.pendingVertex.size();
    const TexMapping map = texMapping(o.shading.texture);
    std::size_t k = 0;
    for (; k + 8 <= n; k += 8) {
        const std::uint32_t* vertex = sc.pendingVertex.data() + k;
        const std::uint32_t* slot = sc.pendingSlot.data() + k;
        std::uint32_t redo = lightTexAttributes8(o.lighting.texFromObject, o.shading.lightCount, map,
                                                 o.mesh->normals.data(), vertex, slot, block.attrs.data());
        for (; redo != 0; redo &= redo - 1) {
            const int j = __builtin_ctz(redo);
            computeAttributes(o, vertex[j], block.attrs.data() + static_cast<std::size_t>(slot[j]) * kMaxAttrs);
        }
    }
    for (; k < n; ++k) {
        computeAttributes(o, sc.pendingVertex[k],
                          block.attrs.data() + static_cast<std::size_t>(sc.pendingSlot[k]) * kMaxAttrs);
    }
    sc.pendingVertex.clear();
    sc.pendingSlot.clear();
}

// Sutherland-Hodgman in homogeneous clip space against the near plane and the guard band.
// An intersection is always computed from the inside vertex toward the outside one, so a
// shared edge clipped by two triangles yields the same point: the mesh stays watertight.
void BlockBuilder::clipAndBin(Block& block, std::uint32_t objectIndex, const PostVertex* src[3],
                              const std::uint32_t idx[3]) const {
    const ObjectFrame& obj = objects[objectIndex];
    const int nAttr = obj.shading.attrCount;
    constexpr int kMaxPoly = 3 + 5;
    ClipVertex bufA[kMaxPoly + 1] = {}, bufB[kMaxPoly + 1] = {};
    int n = 3;
    for (int k = 0; k < 3; ++k) {
        const PostVertex& v = *src[k];
        bufA[k].clip = v.clip;
        // The clip path is rare: it shades its source vertices itself.
        if (nAttr > 0) computeAttributes(obj, idx[k], bufA[k].attr);
        for (int a = 0; a < 4; ++a) {
            if (!std::isfinite(v.clip[a])) return;  // non-finite input never reaches pixels
        }
    }
    // Plane distances: inside when >= 0.
    auto dist = [this](int plane, const glm::vec4& c) {
        switch (plane) {
            case 0: return c.w - fc.nearM;
            case 1: return c.x - fc.gxLo * c.w;
            case 2: return fc.gxHi * c.w - c.x;
            case 3: return c.y - fc.gyLo * c.w;
            default: return fc.gyHi * c.w - c.y;
        }
    };
    if (obj.shading.mode == ShadingMode::Flat) {
        // Sub-triangles of a clipped face keep the face's colour: every polygon vertex
        // carries the mean of the three original ones.
        for (int q = 0; q < nAttr; ++q) {
            const float mean = (bufA[0].attr[q] + bufA[1].attr[q] + bufA[2].attr[q]) * (1.0f / 3.0f);
            for (int k = 0; k < 3; ++k) bufA[k].attr[q] = mean;
        }
    }
    ClipVertex* in = bufA;
    ClipVertex* out = bufB;
    for (int plane = 0; plane < 5; ++plane) {
        int m = 0;
        for (int k = 0; k < n; ++k) {
            const ClipVertex& a = in[k];
            const ClipVertex& b = in[(k + 1) % n];
            const float da = dist(plane, a.clip), db = dist(plane, b.clip);
            if (da >= 0.0f) out[m++] = a;
            if ((da >= 0.0f) != (db >= 0.0f)) {
                const ClipVertex& inside = da >= 0.0f ? a : b;
                const ClipVertex& outside = da >= 0.0f ? b : a;
                const float di = da >= 0.0f ? da : db, dout = da >= 0.0f ? db : da;
                const float t = di / (di - dout);
                ClipVertex& r = out[m++];
                r.clip = inside.clip + t * (outside.clip - inside.clip);
                for (int q = 0; q < nAttr; ++q) {
                    r.attr[q] = inside.attr[q] + t * (outside.attr[q] - inside.attr[q]);
                }
            }
            if (m > kMaxPoly) return;  // cannot happen for a triangle and 5 planes
        }
        std::swap(in, out);
        n = m;
        if (n < 3) return;
    }
    ++block.clippedTris;
    const std::uint32_t base = static_cast<std::uint32_t>(block.verts.size());
    for (int k = 0; k < n; ++k) {
        PostVertex v{};
        v.clip = in[k].clip;
        block.attrs.insert(block.attrs.end(), in[k].attr, in[k].attr + kMaxAttrs);
        finishVertex(fc, v);
        // On the guard band or near plane by construction; rounding may set the bit.
        v.outcode &= static_cast<std::uint8_t>(~(kOutGuard | kOutNear));
        if (!(v.invW > 0.0f)) {
            v.invW = 1.0f / std::max(v.clip.w, fc.nearM);
            const glm::vec2 s = screenFromNdc(v.clip.x * v.invW, v.clip.y * v.invW, fc.width, fc.height);
            v.X = roundToInt(std::clamp(s.x, -1.0f * kGuardBandPx, 1.0f * kGuardBandPx) * kSubpixelOne);
            v.Y = roundToInt(std::clamp(s.y, -1.0f * kGuardBandPx, 1.0f * kGuardBandPx) * kSubpixelOne);
        }
        block.verts.push_back(v);
    }
    for (int k = 1; k + 1 < n; ++k) {
        const PostVertex* pv[3] = {&block.verts[base], &block.verts[base + k], &block.verts[base + k + 1]};
        TileSpan span;
        if (coverage(block, pv, span)) pushBins(block, span, BinnedTri{{base, base + k, base + k + 1}, objectIndex});
    }
}

}  // namespace

// Transforms, clips, bins and shades the vertices of the triangles [begin, end) of the
// frame's numbering. An object wholly inside the block is transformed in one pass over its
// vertices; one that spans blocks has only the vertices its triangles here use
// transformed, so a large mesh costs each block its share and not the whole mesh.
void geometryBlock(const FrameConstants& fc, bool cullBackFaces, const std::vector<ObjectFrame>& objects,
                   std::uint64_t begin, std::uint64_t end, GeometryScratch& sc, Block& block, bool allowBatch) {
    const BlockBuilder builder{fc, cullBackFaces, objects};
    const bool batch = allowBatch && batchAvailable();
    for (auto& b : block.bins) b.clear();
    block.verts.clear();
    block.attrs.clear();
    block.binned = block.clippedTris = block.backfacing = block.shaded = 0;
    // Find the first object whose triangles overlap [begin, end).
    auto it = std::upper_bound(objects.begin(), objects.end(), begin,
                               [](std::uint64_t t, const ObjectFrame& o) { return t < o.firstTriangle; });
    std::size_t oi = static_cast<std::size_t>(it - objects.begin()) - 1;
    for (std::uint64_t t = begin; t < end;) {
        while (t >= objects[oi].firstTriangle + objects[oi].mesh->triangleCount()) ++oi;
        const ObjectFrame& o = objects[oi];
        const std::uint64_t objTris = o.mesh->triangleCount();
        const std::uint64_t objEnd = std::min(end, o.firstTriangle + objTris);
        const bool whole = t == o.firstTriangle && objEnd == o.firstTriangle + objTris;
        const auto& ind = o.mesh->indices;
        const glm::vec3* positions = o.mesh->positions.data();
        const std::size_t nv = o.mesh->positions.size();
        const glm::mat4 clipFromObject = o.clipFromObject;
        sc.begin(nv, objTris);
        // Faithful lighttex with one frame per object has a batch for its attributes.
        sc.deferAttributes = batch && o.shading.mode == ShadingMode::LightTex && !o.perVertexView &&
                             o.shading.attrCount > 0;
        // The vertices to transform up front: all of an object wholly in the block; of one
        // that spans blocks, the index range its triangles here use, when that range is
        // not much more than the vertices they need (as on meshes whose triangles and
        // vertices run in the same order), so that it too goes 8 at a time. Otherwise
        // each vertex is transformed when a triangle first needs it.
        std::size_t lo = 0, hi = whole ? nv : 0;
        if (!whole && batch) {
            const std::uint32_t* first = ind.data() + 3 * static_cast<std::size_t>(t - o.firstTriangle);
            const auto [mn, mx] = std::minmax_element(first, first + 3 * static_cast<std::size_t>(objEnd - t));
            if (static_cast<std::uint64_t>(*mx - *mn) < 2 * (objEnd - t) + 64) {
                lo = *mn;
                hi = static_cast<std::size_t>(*mx) + 1;
            }
        }
        const bool upFront = hi > lo;
        if (upFront) {
            PostVertex* out = sc.pv.data();
            std::size_t i = lo;
            if (batch) {
                for (; i + 8 <= hi; i += 8) transformBatch8(fc, clipFromObject, positions + i, out + i);
            }
            for (; i < hi; ++i) transformVertex(fc, clipFromObject, positions[i], out[i]);
        }
        const std::size_t count = static_cast<std::size_t>(objEnd - t);
        const std::uint32_t* tris = ind.data() + 3 * static_cast<std::size_t>(t - o.firstTriangle);
        if (!upFront) {
            for (std::size_t k = 0; k < 3 * count; ++k) {
                const std::uint32_t i = tris[k];
                if (sc.transformedGen[i] != sc.gen) {
                    sc.transformedGen[i] = sc.gen;
                    transformVertex(fc, clipFromObject, positions[i], sc.pv[i]);
                }
            }
        }
        builder.binRange(block, static_cast<std::uint32_t>(oi), sc, tris, count, batch);
        t = objEnd;
        if (sc.deferAttributes) builder.flushAttributes(block, o, sc);
    }
}

}  // namespace skylit::render::detail
