// Orthonormal bases for the light-texture frame and the paper's formula (1) for contrast.
#include "render/bisector.h"

#include <cmath>

#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>

namespace skylit::render {

namespace {
template <class T>
glm::mat<3, 3, T> duffFrame(const glm::vec<3, T>& n) {
    const T sign = std::copysign(T(1), n.z);
    const T a = T(-1) / (sign + n.z);
    const T b = n.x * n.y * a;
    const glm::vec<3, T> b1(T(1) + sign * n.x * n.x * a, sign * b, -sign * n.x);
    const glm::vec<3, T> b2(b, sign + n.y * n.y * a, -n.y);
    // glm is column-major: build the transpose (columns b1, b2, n), then transpose so the
    // rows are b1, b2, n and the matrix maps n to +Z.
    return glm::transpose(glm::mat<3, 3, T>(b1, b2, n));
}
}  // namespace

glm::mat3 frameFromDirection(const glm::vec3& dir) {
    return duffFrame(dir);
}
glm::dmat3 frameFromDirection(const glm::dvec3& dir) {
    return duffFrame(dir);
}

glm::dmat3 paperFormula1(const glm::dvec3& h) {
    // sin(phi) = x/sqrt(x^2+z^2), cos(phi) = z/sqrt(x^2+z^2),
    // sin(theta) = y/sqrt(y^2+z^2), cos(theta) = z/sqrt(y^2+z^2), as printed.
    const double rxz = std::sqrt(h.x * h.x + h.z * h.z);
    const double ryz = std::sqrt(h.y * h.y + h.z * h.z);
    const double sp = h.x / rxz, cp = h.z / rxz;
    const double st = h.y / ryz, ct = h.z / ryz;
    // The printed product, row by row (upper 3x3):
    //   [ ct,  st*cp, -st*sp ]
    //   [ 0,   cp,     sp    ]
    //   [ st, -st*cp,  ct*sp ]
    glm::dmat3 r;
    r[0] = glm::dvec3(ct, 0.0, st);
    r[1] = glm::dvec3(st * cp, cp, -st * cp);
    r[2] = glm::dvec3(-st * sp, sp, ct * sp);
    return r;
}

glm::mat3 normalMatrix(const glm::mat4& renderFromObject) {
    return glm::transpose(glm::inverse(glm::mat3(renderFromObject)));
}

}  // namespace skylit::render
