// Stage 1 of the renderer's frame, setup: the frame's constants from the request, and per
// draw item its culling (its bounding sphere against the frustum, 8 items at a time, then
// the between-samples test), and, for the items that survive only, its transforms, its
// lighting (render/object_lighting.h, shared with the GL backend) and the shading
// constants the later stages read, as one ObjectFrame per drawn item. A culled item costs
// the cull and nothing more: at 10^5 aircraft a few thousand are drawn. The items are
// taken in fixed chunks that may run on the workers; each chunk writes its own items'
// results, and the chunks' counts are summed in chunk order, so nothing depends on the
// thread count or on which thread ran a chunk. It owns the caches that outlive a frame
// (bounding spheres by mesh id, the faithful mode's palettes); the workers only read
// them, and what a chunk misses is added between the parallel passes on the calling
// thread. It writes nothing else but its output and the light texture bank it is handed.
#pragma once

#include <cstdint>
#include <cstring>
#include <exception>
#include <functional>
#include <unordered_map>
#include <vector>

#include "pipeline.h"
#include "render/renderer.h"

namespace skylit::render::detail {

// The constants of a frame of width x height pixels. Throws InputError if the size is
// outside [1, kMaxTargetPx] or the frame has more than kMaxLights lights.
FrameConstants frameConstants(const FrameDesc& frame, int width, int height);

// True when the sphere (view space, looking down -Z; centre and radius in metres) lies
// wholly in front of the near plane and its projection holds no pixel centre of the
// fc.width x fc.height target, so no triangle inside it can cover a sample. xScale,
// yScale: clip x and y per unit of view x and y at unit depth; xShift, yShift: the off-axis
// frustum's shift of NDC (render/projection.h, ViewFrustum; 0 for a symmetric one).
bool coversNoPixelCentre(const FrameConstants& fc, const glm::vec3& centreView, float radius, float xScale,
                         float yScale, float xShift = 0.0f, float yShift = 0.0f);

// The view frustum for sphere culling, view space (looking down -Z, metres): the unit
// outward normals of its four side planes, which pass through the eye (left, right,
// bottom, top), and the near plane's distance in front of the eye.
struct FrustumPlanes {
    glm::vec3 side[4];
    float nearM;
};
// The planes of a camera whose horizontal and vertical half angles have the tangents
// tanHalfX and tanHalfY.
FrustumPlanes frustumPlanes(float tanHalfX, float tanHalfY, float nearM);
// The planes of an off-axis frustum by the tangents of its four half-angles (render/types.h,
// Camera); for tanLeft = tanRight and tanBottom = tanTop the planes above, bit for bit.
FrustumPlanes frustumPlanes(float tanLeft, float tanRight, float tanBottom, float tanTop, float nearM);

// The reference test: true when the sphere (view-space centre, radius in metres) lies
// wholly behind the near plane or wholly outside a side plane (its centre farther than
// its radius beyond it). Conservative: a sphere outside two planes' corner region but
// inside each plane is kept. A sphere that touches a plane (distance equal to the radius)
// is kept. NaN anywhere keeps the sphere (every comparison is false).
bool sphereOutsideFrustum(const FrustumPlanes& planes, const glm::vec3& centreView, float radius);

// kCullLanes spheres laid out by coordinate, as the cull reads them: lane l is the sphere
// (x[l], y[l], z[l]) of radius r[l], view space, metres.
inline constexpr int kCullLanes = 8;
struct alignas(32) SphereLanes {
    float x[kCullLanes], y[kCullLanes], z[kCullLanes], r[kCullLanes];
};
static_assert(sizeof(SphereLanes) == 4 * kCullLanes * sizeof(float), "SphereLanes: four planes of lanes, no padding");

// The spheres of `lanes` that sphereOutsideFrustum rejects, as bit l of the result for
// lane l: the same float operations in the same order per lane (so the same answer bit
// for bit, NaN and infinities included), written as one pass over the lanes that the
// compiler turns into vector instructions.
std::uint32_t spheresOutsideFrustum(const FrustumPlanes& planes, const SphereLanes& lanes);

// What the object stage found in a frame's items.
struct ObjectCounts {
    std::uint64_t drawn = 0, culled = 0;
    std::uint64_t betweenSamples = 0;  // of culled: in view, but covering no pixel centre
    std::uint64_t triangles = 0;       // of the drawn objects
};

// Runs fn(chunk) for every chunk in [0, count), on several threads or not, returning when
// all are done. Empty: on the calling thread, in order.
using ParallelChunks = std::function<void(int count, const std::function<void(int)>& fn)>;

class ObjectSetup {
public:
    // Items per chunk: a culled item costs tens of nanoseconds, so a chunk is tens of
    // microseconds, well above the cost of handing it out.
    static constexpr std::size_t kChunk = 1024;
    static_assert(kChunk % kCullLanes == 0, "a chunk is whole blocks of cull lanes");

    // One ObjectFrame per drawn (unculled) item of `frame`, in item order, into `objects`
    // (resized; its capacity is kept). Their triangles are numbered consecutively in that
    // order (ObjectFrame::firstTriangle). Light textures come from `bank`, made there on
    // first use. The chunks run through `parallel`; the result is the same for any
    // partition of them between threads. Throws InputError for the first item, in item
    // order, with a null mesh or one with inconsistent arrays.
    ObjectCounts run(const FrameDesc& frame, const FrameConstants& fc, const RenderOptions& options,
                     LightTextureBank& bank, std::vector<ObjectFrame>& objects, const ParallelChunks& parallel = {});

    // Heap bytes of the stage's per-item arrays and caches (for the memory breakdown).
    std::size_t bytesHeld() const;

private:
    struct Pass;  // one run's inputs, shared by its chunks (setup.cpp)
    void cullChunk(const Pass& p, std::size_t chunk);
    void setupChunk(const Pass& p, std::size_t chunk, std::vector<ObjectFrame>& objects, LightTextureBank& bank);
    const std::uint32_t* paletteFor(const ObjectShading& sh);
    const std::uint32_t* cachedPalette(const ObjectShading& sh) const;  // null if not cached; read-only

    // Bounding spheres by mesh id, cached across frames. An id is never reused in the process
    // and stands for one content (scene/mesh.h), so a mesh freed and another made at its
    // address, even in the same positions buffer, is measured afresh. Id 0 is not cached.
    // Read by the chunks, written only between passes.
    std::unordered_map<std::uint64_t, BoundingSphere> bounds_;

    // Per item: what the cull made of it (kDrawn, kCulled, kBetweenSamples).
    std::vector<std::uint8_t> fate_;
    // Per chunk: its counts, where its drawn objects start, and what it could not finish
    // on the workers. A line each: neighbouring chunks run on different threads.
    struct alignas(64) ChunkState {
        ObjectCounts counts;
        std::uint64_t firstObject = 0, firstTriangle = 0;
        std::size_t firstBadItem = SIZE_MAX;  // the first item with a null or inconsistent mesh
        bool boundsMissed = false;            // an item's mesh had no cached bounding sphere
        bool paletteMissed = false;           // a drawn object's palette was not cached
        std::exception_ptr error;             // what setting up its objects threw
    };
    std::vector<ChunkState> chunks_;

    // Palettes of the faithful mode, keyed by everything they depend on. Bounded: cleared
    // at the start of a frame when it holds more than kMaxPalettes (a scene whose light
    // colour changes every frame would otherwise grow it without end); never within one,
    // because the frame's objects point into it.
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
    static PaletteKey paletteKey(const ObjectShading& sh);
    static constexpr std::size_t kMaxPalettes = 4096;
    std::unordered_map<PaletteKey, std::vector<std::uint32_t>, PaletteHash> palettes_;
};

}  // namespace skylit::render::detail
