// The per-object step of the light-texture method (docs/method.md, "Mapping an object onto
// it"), computed once per object and frame, in one place for the CPU renderer's object stage
// and app's GL backend, so that the two cannot drift apart: the direction to the eye from the
// object's centre, per light the half vector H and its fade weight, the rotation taking H to
// +Z (frameFromDirection, render/bisector.h) and its product with the normal matrix,
// texFromObject, whose rows give a vertex normal's light-texture coordinates; and what the
// other shading modes take per object (normal matrix, light colours, ambient term).
//
// Everything is in the render frame (world axes, origin at the eye, metres) and float, as
// render's inputs are; the frame H -> +Z is built in double and rounded once.
#pragma once

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include "render/limits.h"
#include "render/types.h"
#include "scene/mesh.h"

namespace skylit::render {

// The sphere about the centre of a mesh's axis-aligned bounding box that holds every vertex:
// the centre is where an object's view direction is taken from, the radius what the frustum
// cull tests. Object frame, mesh units. Exact to float rounding for the centre; the radius is
// the largest vertex distance from it, rounded once (sqrt of a float sum of squares). An
// empty mesh gives centre 0, radius 0. O(vertices).
struct BoundingSphere {
    glm::vec3 centre{0.0f};
    float radius = 0.0f;
};
BoundingSphere boundingSphere(const scene::TriangleMesh& mesh);

// What both renderers need of one object in one frame. Per light l < lightCount:
//   halfVector[l]    H = normalize(L + V), unit; where |L + V| = 0 (L = -V, H undefined)
//                    H is V and the specular term is faded out (shading.h's halfVector)
//   specWeight[l]    material ks times the fade weight in [0, 1] (0 at L = -V, linear in
//                    |L + V| below kHalfVectorFade, 1 above)
//   texFromRender[l] rows (b1, b2, H): a rotation, texFromRender * H = +Z
//   texFromObject[l] texFromRender * normalRenderFromObject: n' = texFromObject * n for an
//                    object-frame vertex normal n; after normalising n', the texel is
//                    p = M/2 (1 + n'.x), q = M/2 (1 + n'.y) of an M x M texture
struct ObjectLighting {
    glm::vec3 centreRender{0.0f};            // the bounding sphere's centre, render frame, metres
    glm::vec3 towardEye{0.0f, 0.0f, 1.0f};   // V, unit, from centreRender toward the eye
    glm::mat3 normalRenderFromObject{1.0f};  // inverse-transpose of renderFromObject, not normalised
    float ambientTerm = 0.0f;                // material ka times the frame's ambient level
    int lightCount = 0;
    glm::vec3 towardLight[kMaxLights]{};  // L per light, as the frame gives it
    glm::vec3 lightColour[kMaxLights]{};  // colour times intensity, linear RGB
    glm::vec3 halfVector[kMaxLights]{};
    float specWeight[kMaxLights]{};
    glm::mat3 texFromRender[kMaxLights]{};
    glm::mat3 texFromObject[kMaxLights]{};
};

// The per-object step for `item` in `frame`, V taken from centreObject (the item's bounding
// sphere centre, boundingSphere(*item.mesh).centre, object frame) toward the eye at the render
// origin. Domain: frame.lights.size() <= kMaxLights (throws InputError beyond),
// unit towardLight, finite renderFromObject with an invertible upper 3x3. Where the centre
// is at the eye (|centreRender| = 0 in float, so within about 1e-19 m) V is taken as +Z.
// Accuracy: V within 1e-6 of the exact direction to the eye; H unit within 1e-6 and within
// 1e-6 / |L + V| of the exact normalize(L + V) per component (float rounding of L + V, which
// cancels as L nears -V; there the fade weight takes the specular term to 0); texFromRender
// orthonormal and taking H to +Z within 1e-6 (bisector.h, built in double); texFromObject
// the float product of the two matrices. Reads neither the camera's orientation (V and L are
// render-frame directions) nor the mesh.
ObjectLighting objectLighting(const FrameDesc& frame, const DrawItem& item, const glm::vec3& centreObject);

}  // namespace skylit::render
