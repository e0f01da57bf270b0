// What render takes per frame and what it produces. Everything here is float and
// camera-relative: the "render frame" has world axes with its origin at the eye, so the
// conversion from double world positions happens once, before this point. No time, no
// geodesy, no OpenMesh: meshes and materials are scene's plain types.
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "render/environment.h"
#include "scene/material.h"
#include "scene/mesh.h"

namespace skylit::render {

enum class ShadingMode : std::uint8_t { Flat, Gouraud, Phong, LightTex, LightTexSplit };
inline constexpr ShadingMode kAllModes[] = {ShadingMode::Flat, ShadingMode::Gouraud, ShadingMode::Phong,
                                            ShadingMode::LightTex, ShadingMode::LightTexSplit};
std::string_view toString(ShadingMode m);
// Parses "flat", "gouraud", "phong", "lighttex", "lighttex-split"; false if unknown.
bool parseShadingMode(std::string_view s, ShadingMode& out);

// Attribute interpolation across a triangle in screen space. Affine is the paper's (and
// is cheaper); perspective-correct divides by interpolated 1/w per pixel.
enum class Interp : std::uint8_t { Affine, Perspective };

struct DirectionalLight {
    glm::vec3 towardLight{0.0f, 0.0f, 1.0f};  // unit vector toward the light, render frame
    glm::vec3 colour{1.0f, 1.0f, 1.0f};       // linear RGB
    float intensity = 1.0f;
};

// A pinhole camera at the render-frame origin. viewFromRender is a rotation; in view space
// the camera looks down -Z with +Y up (OpenGL convention). Depth is reversed-Z with an
// infinite far plane: stored depth = nearM / w, 1 at the near plane, 0 at infinity, so
// float depth keeps ~7 significant digits of relative precision at any distance.
//
// The frustum is symmetric by default: verticalFovRad vertically, and horizontally as wide
// as the target's aspect makes it. A display channel (docs/channels.md) may give it off
// axis instead (offAxis): by the tangents of its four half-angles, each measured from the
// line of sight outward to its side, so that the view-space ray (x, y, -1) is in view for
// -tanLeft <= x <= tanRight and -tanBottom <= y <= tanTop (tanLeft + tanRight > 0 and
// tanBottom + tanTop > 0; one may be negative, putting that side past the axis). Pixels
// are then as wide as (tanLeft + tanRight) / width and as high as (tanBottom + tanTop) /
// height, square only where the two agree. verticalFovRad then only informs what reads it
// as a size (the governor's pixel estimate): set it to atan(tanBottom) + atan(tanTop).
struct Camera {
    glm::mat3 viewFromRender{1.0f};
    float verticalFovRad = 0.6981317f;  // 40 degrees
    float nearM = 0.1f;
    bool offAxis = false;
    float tanLeft = 0.0f, tanRight = 0.0f, tanBottom = 0.0f, tanTop = 0.0f;  // with offAxis
};

struct DrawItem {
    const scene::TriangleMesh* mesh = nullptr;
    glm::mat4 renderFromObject{1.0f};  // camera-relative, may carry non-uniform scale
    scene::Material material;
    ShadingMode mode = ShadingMode::LightTexSplit;
    std::uint32_t id = 0;  // written to the optional object-id buffer
};

struct FrameDesc {
    Camera camera;
    std::vector<DrawItem> items;
    std::vector<DirectionalLight> lights;        // at most kMaxLights
    float ambient = 1.0f;                        // scales each material's ka
    glm::vec3 clearColour{0.05f, 0.06f, 0.09f};  // behind the objects when the environment is off
    Environment environment;                     // sky, ground and haze (render/environment.h)
};

// The output of a frame: W*H RGBA8 (row 0 at the top) and reversed-Z float depth.
// Optional debug planes are filled only when enabled in RenderOptions.
struct RenderTarget {
    int width = 0;
    int height = 0;
    std::vector<std::uint32_t> colour;  // 0xAABBGGRR little-endian: bytes R,G,B,A
    std::vector<float> depth;
    std::vector<std::uint32_t> objectId;      // kNoObject where uncovered
    std::vector<std::uint8_t> coverageCount;  // fragments written per pixel (saturating)
    std::vector<float> specular;              // phong only: ks*max(n.H,0)^s of the first light

    static constexpr std::uint32_t kNoObject = 0xFFFFFFFFu;
    void resize(int w, int h);
};

}  // namespace skylit::render
