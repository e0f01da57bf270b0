// Stage 1 of the renderer's frame, setup: the frame's constants from the request, and per
// object its culling (frustum and between-samples tests of its bounding sphere), its
// transforms, its lighting (render/object_lighting.h, shared with the GL backend) and the
// shading constants the later stages read, as one ObjectFrame per draw item. Runs on the
// calling thread. It owns the caches that outlive a frame (bounding spheres by mesh id,
// the faithful mode's palettes) and writes nothing else but its output and the light
// texture bank it is handed.
#pragma once

#include <cstring>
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
// yScale: clip x and y per unit of view x and y at unit depth.
bool coversNoPixelCentre(const FrameConstants& fc, const glm::vec3& centreView, float radius, float xScale,
                         float yScale);

class ObjectSetup {
public:
    // One ObjectFrame per item of `frame`, in order, into `objects` (cleared first; its
    // capacity is kept). Unculled objects' triangles are numbered consecutively in item
    // order (ObjectFrame::firstTriangle). Light textures come from `bank`, made there on
    // first use. Throws InputError for a null mesh or one with inconsistent arrays.
    void run(const FrameDesc& frame, const FrameConstants& fc, const RenderOptions& options, LightTextureBank& bank,
             std::vector<ObjectFrame>& objects);

private:
    const std::uint32_t* paletteFor(const ObjectShading& sh);

    // Bounding spheres by mesh id, cached across frames. An id is never reused in the process
    // and stands for one content (scene/mesh.h), so a mesh freed and another made at its
    // address, even in the same positions buffer, is measured afresh. Id 0 is not cached.
    std::unordered_map<std::uint64_t, BoundingSphere> bounds_;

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
    std::unordered_map<PaletteKey, std::vector<std::uint32_t>, PaletteHash> palettes_;
};

}  // namespace skylit::render::detail
