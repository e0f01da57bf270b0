// Stage 1, setup: the frame's constants and one ObjectFrame per draw item (setup.h).
#include "setup.h"

#include <algorithm>
#include <cmath>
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
bool coversNoPixelCentre(const FrameConstants& fc, const glm::vec3& c, float radius, float xScale, float yScale) {
    const float zNear = -c.z - radius;  // distance in front of the eye of the nearest face
    if (!(zNear >= fc.nearM)) return false;
    float x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
    for (int k = 0; k < 8; ++k) {
        const float x = c.x + ((k & 1) ? radius : -radius);
        const float y = c.y + ((k & 2) ? radius : -radius);
        const float w = -c.z + ((k & 4) ? radius : -radius);
        const float sx = (xScale * x / w + 1.0f) * 0.5f * static_cast<float>(fc.width);
        const float sy = (1.0f - yScale * y / w) * 0.5f * static_cast<float>(fc.height);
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

const std::uint32_t* ObjectSetup::paletteFor(const ObjectShading& sh) {
    const glm::vec3 c = sh.colour, lc = sh.lightColour[0];
    const PaletteKey key{
        sh.texture, {c.r, c.g, c.b, sh.ambientTerm, sh.kd, sh.specWeight[0], sh.highlightThreshold, lc.r, lc.g, lc.b}};
    auto it = palettes_.find(key);
    if (it != palettes_.end()) return it->second.data();
    if (palettes_.size() >= kMaxPalettes) palettes_.clear();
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

void ObjectSetup::run(const FrameDesc& frame, const FrameConstants& fc, const RenderOptions& options,
                      LightTextureBank& bank, std::vector<ObjectFrame>& objects) {
    const Camera& cam = frame.camera;
    const float f = 1.0f / std::tan(0.5f * cam.verticalFovRad);
    const float aspect = static_cast<float>(fc.width) / static_cast<float>(fc.height);
    // clip = P * view, with x_clip = f/aspect x, y_clip = f y, z_clip = near, w = -z.
    const glm::mat4 clipFromRender = clipFromView(cam.verticalFovRad, fc.nearM, aspect) * glm::mat4(cam.viewFromRender);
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
            auto it = bounds_.find(mesh.id);
            if (it == bounds_.end()) {
                if (bounds_.size() > 65536) bounds_.clear();  // bounded: meshes come and go
                it = bounds_.emplace(mesh.id, boundingSphere(mesh)).first;
            }
            bs = it->second;
        }
        o.lighting = objectLighting(frame, item, bs.centre);
        const glm::vec3 centreRender = o.lighting.centreRender;
        const glm::mat3 lin(item.renderFromObject);
        const float scale = std::max({glm::length(lin[0]), glm::length(lin[1]), glm::length(lin[2])});
        const float radius = bs.radius * scale;
        const glm::vec3 cView = cam.viewFromRender * centreRender;
        bool culled = mesh.indices.empty() || -cView.z + radius < fc.nearM;
        for (const auto& n : planeN) culled = culled || glm::dot(n, cView) > radius;
        if (!culled && options.cullBetweenSamples && coversNoPixelCentre(fc, cView, radius, f / aspect, f)) {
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

}  // namespace skylit::render::detail
