// Stage 1, setup: the frame's constants, the cull of every draw item, and one ObjectFrame
// per drawn item (setup.h).
#include "setup.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <string>

#include <glm/geometric.hpp>

#include "base/error.h"
#include "render/object_lighting.h"
#include "render/projection.h"
#include "render/shading.h"

namespace skylit::render::detail {

namespace {
// Interpolated floats per vertex for a mode.
int attributeCount(ShadingMode mode, int lightCount) {
    switch (mode) {
        case ShadingMode::Flat: return 3;  // vertex colours, averaged per face
        case ShadingMode::Gouraud: return 3;
        case ShadingMode::Phong: return 6;
        case ShadingMode::LightTex: return 2 * lightCount;
        case ShadingMode::LightTexSplit: return 3 + 2 * lightCount;
    }
    return 3 + 2 * kMaxLights;
}
}  // namespace

FrameConstants frameConstants(const FrameDesc& frame, int width, int height) {
    if (width < 1 || height < 1 || width > kMaxTargetPx || height > kMaxTargetPx) {
        throw InputError("render target " + std::to_string(width) + "x" + std::to_string(height) + ": expected 1.." +
                         std::to_string(kMaxTargetPx) + " pixels per side");
    }
    if (frame.lights.size() > static_cast<std::size_t>(kMaxLights)) {
        throw InputError(std::to_string(frame.lights.size()) + " lights in the frame; expected at most " +
                         std::to_string(kMaxLights));
    }
    FrameConstants fc;
    fc.width = width;
    fc.height = height;
    fc.tilesX = (fc.width + kTileSizePx - 1) / kTileSizePx;
    fc.tilesY = (fc.height + kTileSizePx - 1) / kTileSizePx;
    fc.nearM = std::max(frame.camera.nearM, 1e-6f);
    fc.gxHi = 2.0f * kGuardBandPx / static_cast<float>(width) - 1.0f;
    fc.gxLo = -2.0f * kGuardBandPx / static_cast<float>(width) - 1.0f;
    fc.gyLo = 1.0f - 2.0f * kGuardBandPx / static_cast<float>(height);
    fc.gyHi = 1.0f + 2.0f * kGuardBandPx / static_cast<float>(height);
    fc.clearColour = packRgba8(frame.clearColour);
    return fc;
}

// True when the sphere (view space, looking down -Z; radius in metres) lies wholly in
// front of the near plane and its projection holds no pixel centre, so no triangle inside
// it can cover a sample. Conservative: the projection of the sphere's view-space box
// (the convex hull of its eight projected corners) bounds the sphere's, and a margin of
// kSnapMarginPx covers the 1/2^kSubpixelBits snapping of the vertices and the float
// rounding between this path and the vertex path (about 1e-6 of the coordinate).
// xScale, yScale: clip x and y per unit of view x and y at unit depth.
bool coversNoPixelCentre(const FrameConstants& fc, const glm::vec3& c, float radius, float xScale, float yScale,
                         float xShift, float yShift) {
    const float zNear = -c.z - radius;  // distance in front of the eye of the nearest face
    if (!(zNear >= fc.nearM)) return false;
    float x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
    for (int k = 0; k < 8; ++k) {
        const float x = c.x + ((k & 1) ? radius : -radius);
        const float y = c.y + ((k & 2) ? radius : -radius);
        const float w = -c.z + ((k & 4) ? radius : -radius);
        // A zero shift adds nothing (a + 0 is a, and -0 + 0 = +0 only changes a zero's sign
        // before the 1 is added), so a symmetric camera gets the bits it always had.
        const float sx = (xScale * x / w + xShift + 1.0f) * 0.5f * static_cast<float>(fc.width);
        const float sy = (1.0f - (yScale * y / w + yShift)) * 0.5f * static_cast<float>(fc.height);
        x0 = std::min(x0, sx);
        x1 = std::max(x1, sx);
        y0 = std::min(y0, sy);
        y1 = std::max(y1, sy);
    }
    const float mx = kSnapMarginPx + 1e-5f * std::max(std::fabs(x0), std::fabs(x1));
    const float my = kSnapMarginPx + 1e-5f * std::max(std::fabs(y0), std::fabs(y1));
    // Pixel centres are at i + 0.5; the box holds one on an axis iff this range of i is not empty.
    const bool noColumn = std::floor(x1 + mx - 0.5f) < std::ceil(x0 - mx - 0.5f);
    const bool noRow = std::floor(y1 + my - 0.5f) < std::ceil(y0 - my - 0.5f);
    return noColumn || noRow;
}

FrustumPlanes frustumPlanes(float tx, float ty, float nearM) {
    return frustumPlanes(tx, tx, ty, ty, nearM);
}

FrustumPlanes frustumPlanes(float tanLeft, float tanRight, float tanBottom, float tanTop, float nearM) {
    FrustumPlanes p;
    p.side[0] = glm::normalize(glm::vec3(1.0f, 0.0f, tanRight));
    p.side[1] = glm::normalize(glm::vec3(-1.0f, 0.0f, tanLeft));
    p.side[2] = glm::normalize(glm::vec3(0.0f, 1.0f, tanTop));
    p.side[3] = glm::normalize(glm::vec3(0.0f, -1.0f, tanBottom));
    p.nearM = nearM;
    return p;
}

bool sphereOutsideFrustum(const FrustumPlanes& planes, const glm::vec3& c, float radius) {
    bool outside = -c.z + radius < planes.nearM;
    for (const auto& n : planes.side) outside = outside || glm::dot(n, c) > radius;
    return outside;
}

std::uint32_t spheresOutsideFrustum(const FrustumPlanes& planes, const SphereLanes& s) {
    // glm::dot(n, c) is (n.x c.x + n.y c.y) + n.z c.z; the zero components are multiplied
    // too, as there, so that an infinite coordinate gives the same NaN and the same answer.
    const FrustumPlanes p = planes;
    std::int32_t out[kCullLanes];
    for (int l = 0; l < kCullLanes; ++l) {
        const float x = s.x[l], y = s.y[l], z = s.z[l], r = s.r[l];
        bool o = -z + r < p.nearM;
        for (int k = 0; k < 4; ++k) o |= (p.side[k].x * x + p.side[k].y * y) + p.side[k].z * z > r;
        out[l] = o ? 1 : 0;
    }
    std::uint32_t mask = 0;
    for (int l = 0; l < kCullLanes; ++l) mask |= static_cast<std::uint32_t>(out[l]) << l;
    return mask;
}

namespace {
enum Fate : std::uint8_t { kDrawn = 0, kCulled = 1, kBetweenSamples = 2 };

bool meshConsistent(const scene::TriangleMesh& mesh) {
    return mesh.normals.size() == mesh.positions.size() && mesh.indices.size() % 3 == 0;
}

bool wantsPalette(const ObjectShading& sh) {
    return sh.mode == ShadingMode::LightTex && sh.lightCount == 1 && sh.texture->desc().layout == TextureLayout::Radial;
}
}  // namespace

struct ObjectSetup::Pass {
    const FrameDesc& frame;
    const FrameConstants& fc;
    const RenderOptions& options;
    FrustumPlanes planes;
    glm::mat4 clipFromRender;
    float xScale, yScale;  // clip x, y per unit of view x, y at unit depth
    float xShift, yShift;  // the off-axis frustum's NDC shift (0 when symmetric)
    int lightCount;
    std::size_t items, chunks;
};

ObjectSetup::PaletteKey ObjectSetup::paletteKey(const ObjectShading& sh) {
    const glm::vec3 c = sh.colour, lc = sh.lightColour[0];
    return {sh.texture,
            {c.r, c.g, c.b, sh.ambientTerm, sh.kd, sh.specWeight[0], sh.highlightThreshold, lc.r, lc.g, lc.b}};
}

const std::uint32_t* ObjectSetup::cachedPalette(const ObjectShading& sh) const {
    const auto it = palettes_.find(paletteKey(sh));
    return it == palettes_.end() ? nullptr : it->second.data();
}

const std::uint32_t* ObjectSetup::paletteFor(const ObjectShading& sh) {
    const PaletteKey key = paletteKey(sh);
    auto it = palettes_.find(key);
    if (it != palettes_.end()) return it->second.data();
    const LightTexture& tex = *sh.texture;
    std::vector<std::uint32_t> pal(static_cast<std::size_t>(tex.entries()) + 1);
    const bool f32 = tex.desc().format == TextureFormat::F32;
    for (std::size_t k = 0; k < pal.size(); ++k) {
        const float d = f32 ? tex.diffuseF32()[k] : static_cast<float>(tex.diffuseU8()[k]) * (1.0f / 255.0f);
        const float sp = f32 ? tex.specularF32()[k] : static_cast<float>(tex.specularU8()[k]) * (1.0f / 255.0f);
        pal[k] = shadeLightTexFaithful(sh, d, sp, 0);
    }
    return palettes_.emplace(key, std::move(pal)).first->second.data();
}

// The cull of one chunk's items: each item's bounding sphere (cached by mesh id, read
// only here) is placed in view space and tested kCullLanes at a time; the survivors of the
// frustum take the between-samples test. Writes the chunk's fates and counts alone.
void ObjectSetup::cullChunk(const Pass& p, std::size_t chunk) {
    const Camera& cam = p.frame.camera;
    ChunkState& cs = chunks_[chunk];
    cs = ChunkState{};
    const std::size_t begin = chunk * kChunk, end = std::min(p.items, begin + kChunk);
    const scene::TriangleMesh* lastMesh = nullptr;  // the last mesh checked and its sphere
    BoundingSphere lastBounds;
    bool lastBad = false;
    for (std::size_t b = begin; b < end; b += kCullLanes) {
        const int lanes = static_cast<int>(std::min<std::size_t>(kCullLanes, end - b));
        SphereLanes s{};
        std::uint32_t skip = 0;  // lanes culled before the test: bad items, empty meshes, padding
        for (int l = 0; l < kCullLanes; ++l) {
            if (l >= lanes) {
                skip |= 1u << l;
                continue;
            }
            const DrawItem& item = p.frame.items[b + static_cast<std::size_t>(l)];
            const scene::TriangleMesh* mesh = item.mesh;
            if (mesh != lastMesh || !mesh) {
                lastMesh = mesh;
                lastBad = !mesh || !meshConsistent(*mesh);
                if (!lastBad) {
                    if (mesh->id == 0) {
                        lastBounds = boundingSphere(*mesh);
                    } else {
                        const auto it = bounds_.find(mesh->id);
                        if (it == bounds_.end()) {
                            cs.boundsMissed = true;
                            lastMesh = nullptr;  // look again: the chunk is run again once it is cached
                            lastBad = true;
                        } else {
                            lastBounds = it->second;
                        }
                    }
                }
            }
            if (lastBad) {
                if (!mesh || !meshConsistent(*mesh)) cs.firstBadItem = std::min(cs.firstBadItem, b + std::size_t(l));
                skip |= 1u << l;
                continue;
            }
            if (mesh->indices.empty()) skip |= 1u << l;
            // The same operations as objectLighting's centreRender and the reference path.
            const glm::vec3 centreRender = glm::vec3(item.renderFromObject * glm::vec4(lastBounds.centre, 1.0f));
            const glm::mat3 lin(item.renderFromObject);
            const float scale = std::max({glm::length(lin[0]), glm::length(lin[1]), glm::length(lin[2])});
            const glm::vec3 cView = cam.viewFromRender * centreRender;
            s.x[l] = cView.x;
            s.y[l] = cView.y;
            s.z[l] = cView.z;
            s.r[l] = lastBounds.radius * scale;
        }
        const std::uint32_t out = spheresOutsideFrustum(p.planes, s) | skip;
        for (int l = 0; l < lanes; ++l) {
            const std::size_t i = b + static_cast<std::size_t>(l);
            std::uint8_t fate = kCulled;
            if (!(out >> l & 1u)) {
                const glm::vec3 cView(s.x[l], s.y[l], s.z[l]);
                fate = p.options.cullBetweenSamples &&
                               coversNoPixelCentre(p.fc, cView, s.r[l], p.xScale, p.yScale, p.xShift, p.yShift)
                           ? kBetweenSamples
                           : kDrawn;
            }
            fate_[i] = fate;
            if (fate == kDrawn) {
                ++cs.counts.drawn;
                cs.counts.triangles += p.frame.items[i].mesh->triangleCount();
            } else {
                ++cs.counts.culled;
                if (fate == kBetweenSamples) ++cs.counts.betweenSamples;
            }
        }
    }
}

// The ObjectFrames of one chunk's drawn items, at the chunk's place in `objects`. Light
// textures come through the bank (which locks); palettes are only looked up here, and a
// chunk that misses one leaves it for the calling thread.
void ObjectSetup::setupChunk(const Pass& p, std::size_t chunk, std::vector<ObjectFrame>& objects,
                             LightTextureBank& bank) {
    ChunkState& cs = chunks_[chunk];
    if (cs.counts.drawn == 0) return;
    const std::size_t begin = chunk * kChunk, end = std::min(p.items, begin + kChunk);
    std::uint64_t k = cs.firstObject, triCursor = cs.firstTriangle;
    const scene::TriangleMesh* lastMesh = nullptr;
    BoundingSphere bs;
    float lastShininess = 0.0f;
    const LightTexture* lastTexture = nullptr;
    for (std::size_t i = begin; i < end; ++i) {
        if (fate_[i] != kDrawn) continue;
        const DrawItem& item = p.frame.items[i];
        const scene::TriangleMesh& mesh = *item.mesh;
        if (&mesh != lastMesh) {
            lastMesh = &mesh;
            bs = mesh.id == 0 ? boundingSphere(mesh) : bounds_.find(mesh.id)->second;
        }
        ObjectFrame& o = objects[k++];
        o = ObjectFrame{};
        o.mesh = &mesh;
        o.renderFromObject = item.renderFromObject;
        o.clipFromObject = p.clipFromRender * item.renderFromObject;
        o.lighting = objectLighting(p.frame, item, bs.centre);

        ObjectShading& sh = o.shading;
        const scene::Material& m = item.material;
        sh.mode = item.mode;
        sh.lightCount = p.lightCount;
        sh.colour = m.colour;
        sh.ambientTerm = o.lighting.ambientTerm;
        sh.kd = m.diffuse;
        sh.ks = m.specular;
        sh.shininess = m.shininess;
        sh.highlightThreshold = m.highlightThreshold;
        sh.id = item.id;
        sh.texture = nullptr;
        for (int l = 0; l < p.lightCount; ++l) {
            sh.lightColour[l] = o.lighting.lightColour[l];
            sh.towardLight[l] = o.lighting.towardLight[l];
            sh.specWeight[l] = o.lighting.specWeight[l];
            sh.halfVector[l] = o.lighting.halfVector[l];
        }
        sh.attrCount = attributeCount(item.mode, p.lightCount);
        if (item.mode == ShadingMode::LightTex || item.mode == ShadingMode::LightTexSplit) {
            if (!lastTexture || !(m.shininess == lastShininess)) {
                lastTexture = &bank.get(m.shininess);
                lastShininess = m.shininess;
            }
            sh.texture = lastTexture;
        }
        sh.palette = nullptr;
        if (wantsPalette(sh)) {
            sh.palette = cachedPalette(sh);
            if (!sh.palette) cs.paletteMissed = true;
        }
        o.perVertexView = item.mode == ShadingMode::LightTexSplit &&
                          p.options.lightTexSplitView == RenderOptions::View::PerVertex;
        o.firstTriangle = triCursor;
        triCursor += mesh.triangleCount();
    }
}

ObjectCounts ObjectSetup::run(const FrameDesc& frame, const FrameConstants& fc, const RenderOptions& options,
                              LightTextureBank& bank, std::vector<ObjectFrame>& objects,
                              const ParallelChunks& parallel) {
    const Camera& cam = frame.camera;
    // clip = P * view, with x_clip = xScale x - xShift z, y_clip likewise, z_clip = near,
    // w = -z (render/projection.h; for a symmetric camera xScale = f/aspect, yScale = f).
    const ViewFrustum v = viewFrustum(cam, fc.width, fc.height);
    const Pass p{frame,
                 fc,
                 options,
                 frustumPlanes(v.tanLeft, v.tanRight, v.tanBottom, v.tanTop, fc.nearM),
                 clipFromView(cam, fc.nearM, fc.width, fc.height) * glm::mat4(cam.viewFromRender),
                 v.xScale,
                 v.yScale,
                 v.xShift,
                 v.yShift,
                 static_cast<int>(frame.lights.size()),
                 frame.items.size(),
                 (frame.items.size() + kChunk - 1) / kChunk};
    auto each = [&](const std::function<void(int)>& fn) {
        if (parallel && p.chunks > 1) parallel(static_cast<int>(p.chunks), fn);
        else
            for (std::size_t c = 0; c < p.chunks; ++c) fn(static_cast<int>(c));
    };
    if (bounds_.size() > 65536) bounds_.clear();  // bounded: meshes come and go
    if (palettes_.size() > kMaxPalettes) palettes_.clear();
    fate_.resize(p.items);
    chunks_.resize(p.chunks);

    // 1. The cull, on the workers. A mesh not yet measured is measured here on the calling
    //    thread (once per mesh id), and the chunks that met one run again.
    each([this, &p](int c) { cullChunk(p, static_cast<std::size_t>(c)); });
    bool missed = false;
    for (const ChunkState& cs : chunks_) missed = missed || cs.boundsMissed;
    if (missed) {
        for (const DrawItem& item : frame.items) {
            if (item.mesh && item.mesh->id != 0 && meshConsistent(*item.mesh) && !bounds_.count(item.mesh->id))
                bounds_.emplace(item.mesh->id, boundingSphere(*item.mesh));
        }
        each([this, &p](int c) {
            if (chunks_[static_cast<std::size_t>(c)].boundsMissed) cullChunk(p, static_cast<std::size_t>(c));
        });
    }
    // The first bad item in item order, as a serial pass would have met it.
    for (const ChunkState& cs : chunks_) {
        if (cs.firstBadItem == SIZE_MAX) continue;
        const std::size_t i = cs.firstBadItem;
        const scene::TriangleMesh* mesh = frame.items[i].mesh;
        if (!mesh) throw InputError("draw item " + std::to_string(i) + " has no mesh; expected one per item");
        throw InputError("mesh '" + mesh->name + "' has inconsistent arrays (" +
                         std::to_string(mesh->positions.size()) + " positions, " +
                         std::to_string(mesh->normals.size()) + " normals, " + std::to_string(mesh->indices.size()) +
                         " indices); expected a normal per position and three indices per triangle");
    }

    // 2. Where each chunk's drawn objects and their triangles start, in chunk order.
    ObjectCounts total;
    for (ChunkState& cs : chunks_) {
        cs.firstObject = total.drawn;
        cs.firstTriangle = total.triangles;
        total.drawn += cs.counts.drawn;
        total.culled += cs.counts.culled;
        total.betweenSamples += cs.counts.betweenSamples;
        total.triangles += cs.counts.triangles;
    }
    objects.resize(total.drawn);

    // 3. The drawn objects' frames, on the workers; then the palettes they missed.
    struct Setup {
        const Pass& p;
        std::vector<ObjectFrame>& objects;
        LightTextureBank& bank;
    } job{p, objects, bank};
    // A light texture is made on an object's first use, and its making may throw: the
    // chunk keeps the exception and the first chunk's, in item order, is thrown here.
    each([this, &job](int c) {
        try {
            setupChunk(job.p, static_cast<std::size_t>(c), job.objects, job.bank);
        } catch (...) {
            chunks_[static_cast<std::size_t>(c)].error = std::current_exception();
        }
    });
    for (const ChunkState& cs : chunks_)
        if (cs.error) std::rethrow_exception(cs.error);
    for (const ChunkState& cs : chunks_) {
        if (!cs.paletteMissed) continue;
        for (std::uint64_t k = cs.firstObject; k < cs.firstObject + cs.counts.drawn; ++k) {
            ObjectShading& sh = objects[k].shading;
            if (!sh.palette && wantsPalette(sh)) sh.palette = paletteFor(sh);
        }
    }
    return total;
}

std::size_t ObjectSetup::bytesHeld() const {
    std::size_t b = fate_.capacity() + chunks_.capacity() * sizeof(ChunkState) +
                    bounds_.size() * (sizeof(std::uint64_t) + sizeof(BoundingSphere) + 2 * sizeof(void*));
    for (const auto& [key, pal] : palettes_) b += sizeof key + pal.capacity() * sizeof(std::uint32_t);
    return b;
}

}  // namespace skylit::render::detail
