// The per-object rotation of the light-texture method: a rotation whose third row is the
// half vector H, so that H lands on the texture's centre (docs/method.md).
//
// The paper's formula (1), R = Ry(theta) Rx(phi) with angles from two projections, is
// wrong as printed (it maps H = +Z to the zero vector); paperFormula1 reproduces it only so
// a test can show that. We build the basis with Duff et al., "Building an Orthonormal
// Basis, Revisited" (JCGT 6(1), 2017), which has no singular direction: it is continuous
// except across the plane H.z = 0, where the (irrelevant, by symmetry) spin about H jumps.
#pragma once

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

namespace skylit::render {

// Rows (b1, b2, dir) of a right-handed orthonormal frame: frameFromRender(dir) * dir = +Z.
// Domain: |dir| = 1 (any direction, including exactly -Z). Accuracy: orthonormal and
// mapping dir to +Z within 1e-6 in float (the test holds 1e-6 over a dense sphere of H).
glm::mat3 frameFromDirection(const glm::vec3& dir);

// Double-precision form, for per-object setup and the tests' reference.
glm::dmat3 frameFromDirection(const glm::dvec3& dir);

// The paper's printed formula (1), upper 3x3, with its printed sin/cos definitions.
// Kept only to show that it is wrong: it is never used for shading.
glm::dmat3 paperFormula1(const glm::dvec3& h);

// The inverse-transpose of the upper 3x3 of renderFromObject: transforms normals
// correctly under non-uniform scale (lengths are not preserved; renormalise after).
glm::mat3 normalMatrix(const glm::mat4& renderFromObject);

}  // namespace skylit::render
