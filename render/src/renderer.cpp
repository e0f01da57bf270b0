// The renderer's frame: object setup, the geometry stage (vertex transform, clipping,
// binning and vertex attributes, fused per block of triangles), and the tile stage that
// rasterizes and shades. The per-pixel loops live in raster.h, templated on the shading
// mode and interpolation so that each combination compiles to straight code.
#include "render/renderer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <unordered_map>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "background.h"
#include "base/error.h"
#include "pipeline.h"
#include "raster.h"
#include "render/object_lighting.h"
#include "render/projection.h"
#include "render/shading.h"
#include "thread_pool.h"

namespace skylit::render {

std::string_view toString(ShadingMode m) {
    switch (m) {
        case ShadingMode::Flat: return "flat";
        case ShadingMode::Gouraud: return "gouraud";
        case ShadingMode::Phong: return "phong";
        case ShadingMode::LightTex: return "lighttex";
        case ShadingMode::LightTexSplit: return "lighttex-split";
    }
    return "?";
}

bool parseShadingMode(std::string_view s, ShadingMode& out) {
    for (ShadingMode m : kAllModes) {
        if (s == toString(m)) {
            out = m;
            return true;
        }
    }
    return false;
}

void RenderTarget::resize(int w, int h) {
    width = w;
    height = h;
    const auto n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
    colour.resize(n);
    depth.resize(n);
}

using namespace detail;

namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// Triangles per geometry block: blocks are contiguous ranges of the frame's global
// triangle numbering, so small objects share a block and large ones span several. A frame
// of few triangles gets smaller blocks, so that it still has a block for every worker;
// which blocks there are does not change the image (every tile takes its triangles in
// the global order whatever the partition).
constexpr std::uint64_t kMaxTrianglesPerBlock = 8192;
constexpr std::uint64_t kMinTrianglesPerBlock = 256;
constexpr std::uint64_t kMinBlocks = 16;
std::uint64_t trianglesPerBlock(std::uint64_t totalTris) {
    return std::clamp((totalTris + kMinBlocks - 1) / kMinBlocks, kMinTrianglesPerBlock, kMaxTrianglesPerBlock);
}

// float to the nearest int, ties to even (the default rounding mode), as std::lrint; the
// library call it compiles to otherwise spills the whole vertex loop's state around it.
// In range for every caller: snapped coordinates lie within the guard band.
inline std::int32_t roundToInt(float x) {
#if defined(__SSE__) || defined(__x86_64__)
    return _mm_cvtss_si32(_mm_set_ss(x));
#else
    return static_cast<std::int32_t>(std::lrint(x));
#endif
}

// A clip-space vertex with attributes, for the clipping path only.
struct ClipVertex {
    glm::vec4 clip;
    float attr[kMaxAttrs];
};

// One geometry block's output: its binned triangles per tile, and the vertices they use
// (transformed, with attributes), each stored once per block. Vertices made by clipping
// are stored here too. Only what is binned is kept: on scenes of many small objects most
// triangles are back-facing or cover no pixel centre, so the frame's memory traffic is
// the binned set, not every transformed vertex. Cache-line aligned: two workers fill
// neighbouring blocks at once, and the counters and vector ends they bump per triangle
// would otherwise share a line (measured: 1.8x slower geometry on 2 threads).
struct alignas(64) Block {
    std::vector<std::vector<BinnedTri>> bins;  // per tile
    std::vector<PostVertex> verts;
    std::vector<float> attrs;  // kMaxAttrs per vertex of verts
    std::uint64_t binned = 0, clippedTris = 0, backfacing = 0, shaded = 0;
};

// A worker's view of the object it is binning: the transformed vertices, and where each
// already stands in the current block. Entries are valid where their generation stamp
// equals `gen`, so nothing is cleared between objects. Aligned as Block, for the same reason.
struct alignas(64) Scratch {
    // The depth of the tile being rasterized, when the frame's depth is not kept: it stays
    // in the worker's cache instead of streaming 4 B a pixel to memory and back.
    std::vector<float> tileDepth = std::vector<float>(static_cast<std::size_t>(kTileSizePx) * kTileSizePx);
    // The tile's background depth, for the haze (background.h, hazeObjects).
    std::vector<float> backgroundDepth = std::vector<float>(static_cast<std::size_t>(kTileSizePx) * kTileSizePx);
    std::vector<PostVertex> pv;
    std::vector<std::uint32_t> transformedGen, slotGen, slot;
    std::uint32_t gen = 0;
    void begin(std::size_t vertexCount) {
        if (pv.size() < vertexCount) {
            pv.resize(vertexCount);
            transformedGen.resize(vertexCount, 0);
            slotGen.resize(vertexCount, 0);
            slot.resize(vertexCount, 0);
        }
        if (++gen == 0) {  // wrapped: stale stamps could match again
            std::fill(transformedGen.begin(), transformedGen.end(), 0u);
            std::fill(slotGen.begin(), slotGen.end(), 0u);
            gen = 1;
        }
    }
};

// The pixel-centre box of a binned triangle, in tiles.
struct TileSpan {
    int tx0, tx1, ty0, ty1;
};

}  // namespace

struct Renderer::Impl {
    RenderOptions options;
    std::unique_ptr<ThreadPool> pool;
    LightTextureBank bank;
    FrameStats stats;
    // Bounding spheres by mesh id, cached across frames. An id is never reused in the process
    // and stands for one content (scene/mesh.h), so a mesh freed and another made at its
    // address, even in the same positions buffer, is measured afresh. Id 0 is not cached.
    std::unordered_map<std::uint64_t, BoundingSphere> bounds;

    std::vector<ObjectFrame> objects;
    std::vector<Scratch> scratch;  // per pool thread
    std::vector<Block> blocks;
    std::vector<std::uint64_t> pixelsPerTile;
    std::vector<int> rowSplit;            // each thread's share of the tile rows (pool boundaries)
    std::vector<double> rowCost;          // predicted cost per tile row
    std::vector<double> rowNs;            // measured time per tile row, last frame
    int rowNsWidth = 0, rowNsHeight = 0;  // the target size rowNs was measured at

    // Frame constants.
    int width = 0, height = 0, tilesX = 0, tilesY = 0;
    float nearM = 0.1f;
    float gxLo = 0, gxHi = 0, gyLo = 0, gyHi = 0;  // guard band in NDC
    std::uint32_t clearColour = 0;
    bool background = false;  // the environment's per-pixel background instead of clearColour
    BackgroundFrame backgroundFrame;

    // Palettes of the faithful mode, keyed by everything they depend on. Bounded: cleared
    // when it grows past kMaxPalettes (a scene whose light colour changes every frame
    // would otherwise grow it without end).
    struct PaletteKey {
        const LightTexture* texture;
        float values[10];
        bool operator==(const PaletteKey& o) const {
            return texture == o.texture && std::memcmp(values, o.values, sizeof values) == 0;
        }
    };
    struct PaletteHash {
        std::size_t operator()(const PaletteKey& k) const {
            std::size_t h = std::hash<const void*>()(k.texture);
            for (float v : k.values) h = h * 1099511628211ull ^ std::hash<float>()(v);
            return h;
        }
    };
    static constexpr std::size_t kMaxPalettes = 4096;
    std::unordered_map<PaletteKey, std::vector<std::uint32_t>, PaletteHash> palettes;
    const std::uint32_t* paletteFor(const ObjectShading& sh);

    explicit Impl(const RenderOptions& o) : options(o), bank(o.texture) {
        int n = o.threads;
        if (n <= 0) n = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
        pool = std::make_unique<ThreadPool>(n);
        scratch.resize(static_cast<std::size_t>(pool->size()));
    }

    void beginFrame(const FrameDesc& frame, int width, int height, RenderTarget& target);
    void setupObjects(const FrameDesc& frame);
    bool coversNoPixelCentre(const glm::vec3& centreView, float radius, float xScale, float yScale) const;
    void transformVertex(const glm::mat4& clipFromObject, const glm::vec3& p, PostVertex& v) const;
    void computeAttributes(const ObjectFrame& o, std::uint32_t local, float* out) const;
    void geometryBlock(std::size_t blockIndex, std::uint64_t begin, std::uint64_t end, Scratch& sc);
    void binTriangle(Block& block, std::uint32_t objectIndex, Scratch& sc, const std::uint32_t idx[3]);
    void clipAndBin(Block& block, std::uint32_t objectIndex, const PostVertex* src[3], const std::uint32_t idx[3]);
    bool coverage(Block& block, const PostVertex* const pv[3], TileSpan& span) const;
    void pushBins(Block& block, const TileSpan& span, const BinnedTri& bt) const;
    void rasterTile(int tile, RenderTarget& target, Scratch& sc);
    void finishVertex(PostVertex& v) const;
};

Renderer::Renderer(const RenderOptions& options) : impl_(std::make_unique<Impl>(options)) {}
Renderer::~Renderer() = default;
const RenderOptions& Renderer::options() const {
    return impl_->options;
}
int Renderer::threadCount() const {
    return impl_->pool->size();
}
void Renderer::parallelFor(int count, const std::function<void(int)>& fn) {
    impl_->pool->parallelFor(count, [&fn](int i, int) { fn(i); });
}
LightTextureBank& Renderer::textures() {
    return impl_->bank;
}
const FrameStats& Renderer::lastStats() const {
    return impl_->stats;
}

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

const std::uint32_t* Renderer::Impl::paletteFor(const ObjectShading& sh) {
    const glm::vec3 c = sh.colour, lc = sh.lightColour[0];
    const PaletteKey key{
        sh.texture, {c.r, c.g, c.b, sh.ambientTerm, sh.kd, sh.specWeight[0], sh.highlightThreshold, lc.r, lc.g, lc.b}};
    auto it = palettes.find(key);
    if (it != palettes.end()) return it->second.data();
    if (palettes.size() >= kMaxPalettes) palettes.clear();
    const LightTexture& tex = *sh.texture;
    std::vector<std::uint32_t> pal(static_cast<std::size_t>(tex.entries()) + 1);
    const bool f32 = tex.desc().format == TextureFormat::F32;
    for (std::size_t k = 0; k < pal.size(); ++k) {
        const float d = f32 ? tex.diffuseF32()[k] : static_cast<float>(tex.diffuseU8()[k]) * (1.0f / 255.0f);
        const float sp = f32 ? tex.specularF32()[k] : static_cast<float>(tex.specularU8()[k]) * (1.0f / 255.0f);
        pal[k] = shadeLightTexFaithful(sh, d, sp, 0);
    }
    return palettes.emplace(key, std::move(pal)).first->second.data();
}

// True when the sphere (view space, looking down -Z; radius in metres) lies wholly in
// front of the near plane and its projection holds no pixel centre, so no triangle inside
// it can cover a sample. Conservative: the projection of the sphere's view-space box
// (the convex hull of its eight projected corners) bounds the sphere's, and a margin of
// kSnapMarginPx covers the 1/2^kSubpixelBits snapping of the vertices and the float
// rounding between this path and the vertex path (about 1e-6 of the coordinate).
// xScale, yScale: clip x and y per unit of view x and y at unit depth.
bool Renderer::Impl::coversNoPixelCentre(const glm::vec3& c, float radius, float xScale, float yScale) const {
    const float zNear = -c.z - radius;  // distance in front of the eye of the nearest face
    if (!(zNear >= nearM)) return false;
    float x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
    for (int k = 0; k < 8; ++k) {
        const float x = c.x + ((k & 1) ? radius : -radius);
        const float y = c.y + ((k & 2) ? radius : -radius);
        const float w = -c.z + ((k & 4) ? radius : -radius);
        const float sx = (xScale * x / w + 1.0f) * 0.5f * static_cast<float>(width);
        const float sy = (1.0f - yScale * y / w) * 0.5f * static_cast<float>(height);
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

void Renderer::Impl::setupObjects(const FrameDesc& frame) {
    const Camera& cam = frame.camera;
    const float f = 1.0f / std::tan(0.5f * cam.verticalFovRad);
    const float aspect = static_cast<float>(width) / static_cast<float>(height);
    // clip = P * view, with x_clip = f/aspect x, y_clip = f y, z_clip = near, w = -z.
    const glm::mat4 clipFromRender = clipFromView(cam.verticalFovRad, nearM, aspect) * glm::mat4(cam.viewFromRender);
    // Frustum side planes in view space through the origin, for sphere culling.
    const float tx = aspect / f, ty = 1.0f / f;  // tan of the half angles
    const glm::vec3 planeN[4] = {glm::normalize(glm::vec3(1.0f, 0.0f, tx)), glm::normalize(glm::vec3(-1.0f, 0.0f, tx)),
                                 glm::normalize(glm::vec3(0.0f, 1.0f, ty)), glm::normalize(glm::vec3(0.0f, -1.0f, ty))};

    objects.clear();
    objects.reserve(frame.items.size());
    std::uint64_t triCursor = 0;
    const int lightCount = static_cast<int>(frame.lights.size());
    for (std::size_t i = 0; i < frame.items.size(); ++i) {
        const DrawItem& item = frame.items[i];
        if (!item.mesh) throw InputError("draw item " + std::to_string(i) + " has no mesh; expected one per item");
        const scene::TriangleMesh& mesh = *item.mesh;
        if (mesh.normals.size() != mesh.positions.size() || mesh.indices.size() % 3 != 0) {
            throw InputError("mesh '" + mesh.name + "' has inconsistent arrays (" +
                             std::to_string(mesh.positions.size()) + " positions, " +
                             std::to_string(mesh.normals.size()) + " normals, " + std::to_string(mesh.indices.size()) +
                             " indices); expected a normal per position and three indices per triangle");
        }
        ObjectFrame o{};
        o.mesh = &mesh;
        o.renderFromObject = item.renderFromObject;
        o.clipFromObject = clipFromRender * item.renderFromObject;

        BoundingSphere bs;
        if (mesh.id == 0) {
            bs = boundingSphere(mesh);
        } else {
            auto it = bounds.find(mesh.id);
            if (it == bounds.end()) {
                if (bounds.size() > 65536) bounds.clear();  // bounded: meshes come and go
                it = bounds.emplace(mesh.id, boundingSphere(mesh)).first;
            }
            bs = it->second;
        }
        o.lighting = objectLighting(frame, item, bs.centre);
        const glm::vec3 centreRender = o.lighting.centreRender;
        const glm::mat3 lin(item.renderFromObject);
        const float scale = std::max({glm::length(lin[0]), glm::length(lin[1]), glm::length(lin[2])});
        const float radius = bs.radius * scale;
        const glm::vec3 cView = cam.viewFromRender * centreRender;
        bool culled = mesh.indices.empty() || -cView.z + radius < nearM;
        for (const auto& n : planeN) culled = culled || glm::dot(n, cView) > radius;
        if (!culled && options.cullBetweenSamples && coversNoPixelCentre(cView, radius, f / aspect, f)) {
            culled = true;
            o.betweenSamples = true;
        }
        o.culled = culled;

        ObjectShading& sh = o.shading;
        const scene::Material& m = item.material;
        sh.mode = item.mode;
        sh.lightCount = lightCount;
        sh.colour = m.colour;
        sh.ambientTerm = o.lighting.ambientTerm;
        sh.kd = m.diffuse;
        sh.ks = m.specular;
        sh.shininess = m.shininess;
        sh.highlightThreshold = m.highlightThreshold;
        sh.id = item.id;
        sh.texture = nullptr;
        for (int l = 0; l < lightCount; ++l) {
            sh.lightColour[l] = o.lighting.lightColour[l];
            sh.towardLight[l] = o.lighting.towardLight[l];
            sh.specWeight[l] = o.lighting.specWeight[l];
            sh.halfVector[l] = o.lighting.halfVector[l];
        }
        sh.attrCount = attributeCount(item.mode, lightCount);
        if (item.mode == ShadingMode::LightTex || item.mode == ShadingMode::LightTexSplit) {
            sh.texture = &bank.get(m.shininess);
        }
        sh.palette = nullptr;
        if (!culled && item.mode == ShadingMode::LightTex && lightCount == 1 &&
            sh.texture->desc().layout == TextureLayout::Radial) {
            sh.palette = paletteFor(sh);
        }
        o.perVertexView = item.mode == ShadingMode::LightTexSplit &&
                          options.lightTexSplitView == RenderOptions::View::PerVertex;
        o.firstTriangle = triCursor;
        if (!culled) triCursor += mesh.triangleCount();
        objects.push_back(o);
    }
}

void Renderer::Impl::finishVertex(PostVertex& v) const {
    const glm::vec4& c = v.clip;
    std::uint8_t oc = 0;
    if (c.x < -c.w) oc |= kOutLeft;
    if (c.x > c.w) oc |= kOutRight;
    if (c.y < -c.w) oc |= kOutBottom;
    if (c.y > c.w) oc |= kOutTop;
    if (c.w < nearM) oc |= kOutNear;
    if (!(oc & kOutNear)) {
        if (c.x < gxLo * c.w || c.x > gxHi * c.w || c.y < gyLo * c.w || c.y > gyHi * c.w) {
            oc |= kOutGuard;
        }
    }
    // NaN positions (non-finite input) go to the clip path, which drops them.
    if (!(c.w == c.w) || !(c.x == c.x) || !(c.y == c.y)) oc |= kOutNear;
    v.outcode = oc;
    if (!(oc & (kOutNear | kOutGuard))) {
        v.invW = 1.0f / c.w;
        const glm::vec2 s = screenFromNdc(c.x * v.invW, c.y * v.invW, width, height);
        v.X = roundToInt(s.x * static_cast<float>(kSubpixelOne));
        v.Y = roundToInt(s.y * static_cast<float>(kSubpixelOne));
    } else {
        v.invW = 0.0f;
        v.X = v.Y = 0;
    }
}

// x turned by the rotation that takes unit `from` onto unit `to` about from x to
// (Rodrigues). Accurate to float rounding for angles up to ~170 degrees; beyond that (an
// eye almost inside the object, where one frame cannot serve it) x is returned unturned.
static glm::vec3 rotateOnto(const glm::vec3& x, const glm::vec3& from, const glm::vec3& to) {
    const float c = glm::dot(from, to);
    if (c < -0.985f) return x;
    const glm::vec3 k = glm::cross(from, to);
    return x * c + glm::cross(k, x) + k * (glm::dot(k, x) / (1.0f + c));
}

void Renderer::Impl::transformVertex(const glm::mat4& clipFromObject, const glm::vec3& p, PostVertex& v) const {
    v.clip = clipFromObject * glm::vec4(p, 1.0f);
    finishVertex(v);
}

// Per-vertex attributes of each mode (see pipeline.h for the layout).
void Renderer::Impl::computeAttributes(const ObjectFrame& o, std::uint32_t i, float* attr) const {
    const ObjectShading& sh = o.shading;
    const scene::TriangleMesh& mesh = *o.mesh;
    const LightTexture* tex = sh.texture;
    float texScale = 0.0f, texOffset = 0.0f;
    if (tex) {
        const float m = static_cast<float>(tex->desc().size);
        switch (tex->desc().layout) {
            // Kept from the formatter: one row per layout.
            // clang-format off
            case TextureLayout::Full: texScale = 0.5f * m; texOffset = 0.5f * m; break;
            case TextureLayout::Quadrant: texScale = 0.5f * m; texOffset = 0.0f; break;
            // clang-format on
            case TextureLayout::Radial:
                texScale = std::sqrt(static_cast<float>(tex->side()));
                texOffset = 0.0f;
                break;
        }
    }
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
                const float len = glm::length(t);
                t = len > 0.0f ? t / len : glm::vec3(0.0f, 0.0f, 1.0f);
                if (t.z < 0.0f) {
                    // Back side: clamp to the rim, where the texture is dark, so that
                    // interpolation toward a front vertex never crosses bright texels.
                    const float r = std::sqrt(t.x * t.x + t.y * t.y);
                    // Kept from the formatter: the two cases side by side.
                    // clang-format off
                    if (r > 0.0f) { t.x /= r; t.y /= r; } else { t.x = 1.0f; t.y = 0.0f; }
                    // clang-format on
                }
                attr[a + 2 * l] = t.x * texScale + texOffset;
                attr[a + 2 * l + 1] = t.y * texScale + texOffset;
            }
            break;
        }
    }
}

// Whether a snapped triangle (no vertex behind the near plane or beyond the guard band)
// covers a pixel centre, and if so the tiles its pixel-centre box touches. Counts
// back faces in the block.
bool Renderer::Impl::coverage(Block& block, const PostVertex* const pv[3], TileSpan& span) const {
    const std::int64_t X0 = pv[0]->X, Y0 = pv[0]->Y, X1 = pv[1]->X, Y1 = pv[1]->Y;
    const std::int64_t X2 = pv[2]->X, Y2 = pv[2]->Y;
    const std::int64_t area = (X1 - X0) * (Y2 - Y0) - (X2 - X0) * (Y1 - Y0);
    if (area == 0) return false;
    // Counter-clockwise in NDC (y up) is front; the y flip to screen rows makes a front
    // face's area negative in this formula.
    if (area > 0 && options.cullBackFaces) {
        ++block.backfacing;
        return false;
    }
    // Pixels whose centre (i + 1/2) lies in [min, max] of the snapped vertices.
    const std::int64_t half = kSubpixelOne / 2;
    auto ceilDiv = [](std::int64_t a, std::int64_t b) { return a >= 0 ? (a + b - 1) / b : -((-a) / b); };
    auto floorDiv = [](std::int64_t a, std::int64_t b) { return a >= 0 ? a / b : -((-a + b - 1) / b); };
    const std::int64_t minX = std::max<std::int64_t>(0, ceilDiv(std::min({X0, X1, X2}) - half, kSubpixelOne));
    const std::int64_t maxX = std::min<std::int64_t>(width - 1, floorDiv(std::max({X0, X1, X2}) - half, kSubpixelOne));
    const std::int64_t minY = std::max<std::int64_t>(0, ceilDiv(std::min({Y0, Y1, Y2}) - half, kSubpixelOne));
    const std::int64_t maxY = std::min<std::int64_t>(height - 1, floorDiv(std::max({Y0, Y1, Y2}) - half, kSubpixelOne));
    if (minX > maxX || minY > maxY) return false;
    // Small triangles (a box of at most 4 pixel centres) often cover none of them: test the
    // centres with the rasterizer's exact edge functions and top-left rule, and drop the
    // triangle here so that neither its vertices nor a tile ever see it. On the 1000-sphere
    // bench scene most binned triangles are of this size.
    if ((maxX - minX + 1) * (maxY - minY + 1) <= 4) {
        std::int64_t X[3] = {X0, X1, X2}, Y[3] = {Y0, Y1, Y2};
        if (area < 0) {  // the interior is where the edge functions are positive
            std::swap(X[1], X[2]);
            std::swap(Y[1], Y[2]);
        }
        bool any = false;
        for (std::int64_t py = minY; py <= maxY && !any; ++py) {
            for (std::int64_t px = minX; px <= maxX && !any; ++px) {
                const std::int64_t cx = px * kSubpixelOne + half, cy = py * kSubpixelOne + half;
                bool inside = true;
                for (int k = 0; k < 3 && inside; ++k) {
                    const int k1 = (k + 1) % 3;
                    const std::int64_t dx = X[k1] - X[k], dy = Y[k1] - Y[k];
                    const bool topLeft = dy < 0 || (dy == 0 && dx > 0);
                    const std::int64_t e = -dy * cx + dx * cy + (dy * X[k] - dx * Y[k]) - (topLeft ? 0 : 1);
                    inside = e >= 0;
                }
                any = inside;
            }
        }
        if (!any) return false;
    }
    span = {static_cast<int>(minX) / kTileSizePx, static_cast<int>(maxX) / kTileSizePx,
            static_cast<int>(minY) / kTileSizePx, static_cast<int>(maxY) / kTileSizePx};
    return true;
}

void Renderer::Impl::pushBins(Block& block, const TileSpan& span, const BinnedTri& bt) const {
    for (int ty = span.ty0; ty <= span.ty1; ++ty)
        for (int tx = span.tx0; tx <= span.tx1; ++tx) block.bins[ty * tilesX + tx].push_back(bt);
    ++block.binned;
}

// idx: the triangle's vertices, local to the object, all transformed in sc.pv.
void Renderer::Impl::binTriangle(Block& block, std::uint32_t objectIndex, Scratch& sc, const std::uint32_t idx[3]) {
    const PostVertex* pv[3] = {&sc.pv[idx[0]], &sc.pv[idx[1]], &sc.pv[idx[2]]};
    const std::uint8_t all = pv[0]->outcode & pv[1]->outcode & pv[2]->outcode;
    if (all & (kOutLeft | kOutRight | kOutBottom | kOutTop | kOutNear)) return;
    const std::uint8_t any = pv[0]->outcode | pv[1]->outcode | pv[2]->outcode;
    if (any & (kOutNear | kOutGuard)) {
        clipAndBin(block, objectIndex, pv, idx);
        return;
    }
    TileSpan span;
    if (!coverage(block, pv, span)) return;
    // The block keeps each vertex it uses once, shaded when first used.
    const ObjectFrame& o = objects[objectIndex];
    BinnedTri bt{{0, 0, 0}, objectIndex};
    for (int k = 0; k < 3; ++k) {
        const std::uint32_t i = idx[k];
        if (sc.slotGen[i] != sc.gen) {
            sc.slotGen[i] = sc.gen;
            sc.slot[i] = static_cast<std::uint32_t>(block.verts.size());
            block.verts.push_back(*pv[k]);
            block.attrs.resize(block.attrs.size() + kMaxAttrs);
            if (o.shading.attrCount > 0) computeAttributes(o, i, block.attrs.data() + block.attrs.size() - kMaxAttrs);
            ++block.shaded;
        }
        bt.v[k] = sc.slot[i];
    }
    pushBins(block, span, bt);
}

// Sutherland-Hodgman in homogeneous clip space against the near plane and the guard band.
// An intersection is always computed from the inside vertex toward the outside one, so a
// shared edge clipped by two triangles yields the same point: the mesh stays watertight.
void Renderer::Impl::clipAndBin(Block& block, std::uint32_t objectIndex, const PostVertex* src[3],
                                const std::uint32_t idx[3]) {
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
            case 0: return c.w - nearM;
            case 1: return c.x - gxLo * c.w;
            case 2: return gxHi * c.w - c.x;
            case 3: return c.y - gyLo * c.w;
            default: return gyHi * c.w - c.y;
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
        finishVertex(v);
        // On the guard band or near plane by construction; rounding may set the bit.
        v.outcode &= static_cast<std::uint8_t>(~(kOutGuard | kOutNear));
        if (!(v.invW > 0.0f)) {
            v.invW = 1.0f / std::max(v.clip.w, nearM);
            const glm::vec2 s = screenFromNdc(v.clip.x * v.invW, v.clip.y * v.invW, width, height);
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

// Transforms, clips, bins and shades the vertices of the triangles [begin, end) of the
// frame's numbering. An object wholly inside the block is transformed in one pass over its
// vertices; one that spans blocks has only the vertices its triangles here use
// transformed, so a large mesh costs each block its share and not the whole mesh.
void Renderer::Impl::geometryBlock(std::size_t blockIndex, std::uint64_t begin, std::uint64_t end, Scratch& sc) {
    Block& block = blocks[blockIndex];
    for (auto& b : block.bins) b.clear();
    block.verts.clear();
    block.attrs.clear();
    block.binned = block.clippedTris = block.backfacing = block.shaded = 0;
    // Find the first object whose triangles overlap [begin, end).
    auto it = std::upper_bound(objects.begin(), objects.end(), begin,
                               [](std::uint64_t t, const ObjectFrame& o) { return t < o.firstTriangle; });
    std::size_t oi = static_cast<std::size_t>(it - objects.begin()) - 1;
    for (std::uint64_t t = begin; t < end;) {
        while (objects[oi].culled || t >= objects[oi].firstTriangle + objects[oi].mesh->triangleCount()) ++oi;
        const ObjectFrame& o = objects[oi];
        const std::uint64_t objTris = o.mesh->triangleCount();
        const std::uint64_t objEnd = std::min(end, o.firstTriangle + objTris);
        const bool whole = t == o.firstTriangle && objEnd == o.firstTriangle + objTris;
        const auto& ind = o.mesh->indices;
        const glm::vec3* positions = o.mesh->positions.data();
        const std::size_t nv = o.mesh->positions.size();
        const glm::mat4 clipFromObject = o.clipFromObject;
        sc.begin(nv);
        if (whole) {
            PostVertex* out = sc.pv.data();
            for (std::size_t i = 0; i < nv; ++i) transformVertex(clipFromObject, positions[i], out[i]);
        }
        for (; t < objEnd; ++t) {
            const std::size_t local = static_cast<std::size_t>(t - o.firstTriangle);
            const std::uint32_t idx[3] = {ind[3 * local], ind[3 * local + 1], ind[3 * local + 2]};
            if (!whole) {
                for (std::uint32_t i : idx) {
                    if (sc.transformedGen[i] != sc.gen) {
                        sc.transformedGen[i] = sc.gen;
                        transformVertex(clipFromObject, positions[i], sc.pv[i]);
                    }
                }
            }
            binTriangle(block, static_cast<std::uint32_t>(oi), sc, idx);
        }
    }
}

void Renderer::Impl::rasterTile(int tile, RenderTarget& target, Scratch& sc) {
    const int tx = tile % tilesX, ty = tile / tilesX;
    TileRect rect;
    rect.x0 = tx * kTileSizePx;
    rect.y0 = ty * kTileSizePx;
    rect.x1 = std::min(width, rect.x0 + kTileSizePx);
    rect.y1 = std::min(height, rect.y0 + kTileSizePx);
    RasterTarget rt;
    rt.width = width;
    rt.colour = target.colour.data();
    if (options.keepDepth) {
        rt.depth = target.depth.data();
        rt.depthStride = width;
        rt.depthX0 = rt.depthY0 = 0;
    } else {
        rt.depth = sc.tileDepth.data();
        rt.depthStride = kTileSizePx;
        rt.depthX0 = rect.x0;
        rt.depthY0 = rect.y0;
    }
    rt.objectId = options.writeObjectId ? target.objectId.data() : nullptr;
    rt.coverage = options.writeCoverageCount ? target.coverageCount.data() : nullptr;
    rt.specular = options.writeSpecular ? target.specular.data() : nullptr;
    rt.nearM = nearM;
    rt.depthTest = options.depthTest;
    const BackgroundTarget bt{rt.colour, width, rt.depth, rt.depthStride, rt.depthX0, rt.depthY0};
    bool haze = false;
    if (background) {
        fillBackgroundTile(backgroundFrame, rect.x0, rect.x1, rect.y0, rect.y1, bt);
        // The haze needs the background's depth to tell the objects' pixels from it; only
        // tiles with triangles keep a copy.
        if (backgroundFrame.extinctionPerM > 0.0f) {
            for (const Block& block : blocks) haze = haze || !block.bins[static_cast<std::size_t>(tile)].empty();
        }
        if (haze) {
            for (int y = rect.y0; y < rect.y1; ++y)
                std::copy(bt.depthRow(y) + rect.x0, bt.depthRow(y) + rect.x1,
                          sc.backgroundDepth.data() + static_cast<std::size_t>(y - rect.y0) * kTileSizePx);
        }
    }
    for (int y = rect.y0; y < rect.y1; ++y) {
        const std::size_t row = static_cast<std::size_t>(y) * width;
        if (!background) {
            float* const depthRow = rt.depth + static_cast<std::size_t>(y - rt.depthY0) * rt.depthStride - rt.depthX0;
            std::fill(rt.colour + row + rect.x0, rt.colour + row + rect.x1, clearColour);
            std::fill(depthRow + rect.x0, depthRow + rect.x1, 0.0f);
        }
        if (rt.objectId) std::fill(rt.objectId + row + rect.x0, rt.objectId + row + rect.x1, RenderTarget::kNoObject);
        if (rt.coverage) std::fill(rt.coverage + row + rect.x0, rt.coverage + row + rect.x1, std::uint8_t{0});
        if (rt.specular) std::fill(rt.specular + row + rect.x0, rt.specular + row + rect.x1, 0.0f);
    }
    std::uint64_t pixels = 0;
    for (const Block& block : blocks) {
        for (const BinnedTri& bt : block.bins[tile]) {
            const ObjectFrame& o = objects[bt.object];
            const PostVertex* pv[3];
            const float* pa[3];
            for (int k = 0; k < 3; ++k) {
                pv[k] = &block.verts[bt.v[k]];
                pa[k] = block.attrs.data() + static_cast<std::size_t>(bt.v[k]) * kMaxAttrs;
            }
            // Flat: the mean of the three vertex colours, which is close to the colour at
            // the centroid and costs nothing beyond the (lazily shaded) vertices. The
            // provoking-vertex rule of OpenGL measured 5 dB worse on the bench sphere.
            std::uint32_t flat = 0;
            if (o.shading.mode == ShadingMode::Flat) {
                const float third = 1.0f / 3.0f;
                flat = packRgba8({(pa[0][0] + pa[1][0] + pa[2][0]) * third, (pa[0][1] + pa[1][1] + pa[2][1]) * third,
                                  (pa[0][2] + pa[1][2] + pa[2][2]) * third});
            }
            pixels += rasterTriangle(pv, pa, o.shading, flat, options.interp, rect, rt);
        }
    }
    if (haze) hazeObjects(backgroundFrame, rect.x0, rect.x1, rect.y0, rect.y1, bt, sc.backgroundDepth.data());
    pixelsPerTile[tile] = pixels;
}

void Renderer::Impl::beginFrame(const FrameDesc& frame, int w, int h, RenderTarget& target) {
    if (w < 1 || h < 1 || w > kMaxTargetPx || h > kMaxTargetPx) {
        throw InputError("render target " + std::to_string(w) + "x" + std::to_string(h) + ": expected 1.." +
                         std::to_string(kMaxTargetPx) + " pixels per side");
    }
    if (frame.lights.size() > static_cast<std::size_t>(kMaxLights)) {
        throw InputError(std::to_string(frame.lights.size()) + " lights in the frame; expected at most " +
                         std::to_string(kMaxLights));
    }
    stats = FrameStats{};
    width = w;
    height = h;
    tilesX = (width + kTileSizePx - 1) / kTileSizePx;
    tilesY = (height + kTileSizePx - 1) / kTileSizePx;
    nearM = std::max(frame.camera.nearM, 1e-6f);
    gxHi = 2.0f * kGuardBandPx / static_cast<float>(width) - 1.0f;
    gxLo = -2.0f * kGuardBandPx / static_cast<float>(width) - 1.0f;
    gyLo = 1.0f - 2.0f * kGuardBandPx / static_cast<float>(height);
    gyHi = 1.0f + 2.0f * kGuardBandPx / static_cast<float>(height);
    clearColour = packRgba8(frame.clearColour);
    background = frame.environment.enabled;
    if (background) prepareBackground(frame, w, h, backgroundFrame);
    const std::size_t npx = static_cast<std::size_t>(width) * height;
    target.width = w;
    target.height = h;
    target.colour.resize(npx);
    if (options.keepDepth) target.depth.resize(npx);
    else target.depth = {};
    if (options.writeObjectId) target.objectId.resize(npx);
    if (options.writeCoverageCount) target.coverageCount.resize(npx);
    if (options.writeSpecular) target.specular.resize(npx);
}

void Renderer::reserve(const FrameDesc& frame, int width, int height, RenderTarget& target) {
    Impl& s = *impl_;
    s.beginFrame(frame, width, height, target);
    // Builds the light textures and bounding spheres of every object, and the palettes of
    // those in view.
    s.setupObjects(frame);
    std::size_t most = 0;
    for (const DrawItem& item : frame.items) most = std::max(most, item.mesh->positions.size());
    for (Scratch& sc : s.scratch) sc.begin(most);
    s.stats = FrameStats{};
}

const FrameStats& Renderer::render(const FrameDesc& frame, int width, int height, RenderTarget& target) {
    Impl& s = *impl_;
    const auto t0 = Clock::now();
    s.beginFrame(frame, width, height, target);
    s.setupObjects(frame);
    s.stats.objectsMs = msSince(t0);

    std::uint64_t totalTris = 0;
    for (const ObjectFrame& o : s.objects) {
        if (o.culled) {
            ++s.stats.objectsCulled;
            if (o.betweenSamples) ++s.stats.objectsBetweenSamples;
            continue;
        }
        ++s.stats.objectsDrawn;
        totalTris += o.mesh->triangleCount();
    }
    s.stats.trianglesIn = totalTris;

    // Geometry: blocks of the global triangle numbering (sized by trianglesPerBlock), each
    // transformed, clipped, binned and shaded by one worker, so that a vertex is used
    // while it is still in that worker's cache.
    const auto t1 = Clock::now();
    const std::uint64_t perBlock = trianglesPerBlock(totalTris);
    const std::size_t nBlocks = static_cast<std::size_t>((totalTris + perBlock - 1) / perBlock);
    const std::size_t nTiles = static_cast<std::size_t>(s.tilesX) * s.tilesY;
    if (s.blocks.size() < nBlocks) s.blocks.resize(nBlocks);
    for (std::size_t b = 0; b < nBlocks; ++b) {
        if (s.blocks[b].bins.size() != nTiles) s.blocks[b].bins.assign(nTiles, {});
    }
    s.blocks.resize(nBlocks);
    // The jobs capture at most two references: std::function keeps a callable of up to 16
    // bytes in place, and a larger one (three references) is a heap allocation per frame
    // (tests/alloc/test_frame_allocations.cpp holds later frames to none).
    const struct { std::uint64_t perBlock, totalTris; } range{perBlock, totalTris};
    s.pool->parallelFor(static_cast<int>(nBlocks), [&s, &range](int b, int thread) {
        const std::uint64_t begin = static_cast<std::uint64_t>(b) * range.perBlock;
        s.geometryBlock(static_cast<std::size_t>(b), begin, std::min(range.totalTris, begin + range.perBlock),
                        s.scratch[static_cast<std::size_t>(thread)]);
    });
    for (const Block& b : s.blocks) {
        s.stats.trianglesBinned += b.binned;
        s.stats.trianglesClipped += b.clippedTris;
        s.stats.trianglesBackfacing += b.backfacing;
        s.stats.verticesShaded += b.shaded;
    }
    s.stats.geometryMs = msSince(t1);

    // Tiles: each worker clears, rasterizes and shades whole tiles.
    const auto t3 = Clock::now();
    s.pixelsPerTile.assign(nTiles, 0);
    // Workers take whole rows of tiles: handing out single tiles interleaves the threads
    // along each pixel row, which measured 2x slower than one thread on this 2-core VM
    // (a 1280x720 clear: 0.84 ms on 2 threads against 0.13 ms on 1), while rows scale.
    // Each thread's share is a contiguous run of rows of about equal predicted cost (the
    // pool's shares keep a row on one thread from frame to frame, so its pixels stay in
    // that core's cache; a thread that finishes early takes rows from the others). The
    // cost of a row is its time in the previous frame at the same size (frames change
    // little from one to the next, and a row's time is mostly its pixels, which the
    // triangle count does not tell: a row of sky and one of ground differ 5x with a
    // handful of triangles each); on a first frame, the row's binned triangles. Rows are
    // disjoint, so who draws which cannot change the image.
    const auto rows = static_cast<std::size_t>(s.tilesY);
    s.rowCost.assign(rows, 0.0);
    if (s.rowNsWidth == s.width && s.rowNsHeight == s.height && s.rowNs.size() == rows) {
        s.rowCost = s.rowNs;
    } else {
        for (const Block& b : s.blocks) {
            for (std::size_t t = 0; t < nTiles; ++t)
                s.rowCost[t / static_cast<std::size_t>(s.tilesX)] += static_cast<double>(b.bins[t].size());
        }
    }
    const int threads = s.pool->size();
    s.rowSplit.assign(static_cast<std::size_t>(threads) + 1, s.tilesY);
    s.rowSplit[0] = 0;
    {
        double total = 0.0;
        for (double c : s.rowCost) total += c;
        double cum = 0.0;
        int t = 1;
        for (int r = 0; r < s.tilesY && t < threads; ++r) {
            cum += s.rowCost[static_cast<std::size_t>(r)];
            // Row r ends share t-1 once the shares so far hold t/threads of the cost.
            while (t < threads && cum >= total * t / threads) s.rowSplit[static_cast<std::size_t>(t++)] = r + 1;
        }
    }
    s.rowNs.assign(rows, 0.0);
    s.pool->parallelFor(
        s.tilesY,
        [&](int ty, int thread) {
            const auto tr = Clock::now();
            Scratch& sc = s.scratch[static_cast<std::size_t>(thread)];
            for (int tx = 0; tx < s.tilesX; ++tx) s.rasterTile(ty * s.tilesX + tx, target, sc);
            s.rowNs[static_cast<std::size_t>(ty)] = std::chrono::duration<double, std::nano>(Clock::now() - tr).count();
        },
        s.rowSplit.data());
    s.rowNsWidth = s.width;
    s.rowNsHeight = s.height;
    for (auto p : s.pixelsPerTile) s.stats.pixelsShaded += p;
    s.stats.tilesMs = msSince(t3);
    s.stats.totalMs = msSince(t0);
    return s.stats;
}

}  // namespace skylit::render
