// The light-texture frame (render/bisector.h): the paper's printed formula (1) fails to
// take H to +Z (docs/method.md's two counterexamples), while frameFromDirection does, in float
// within 1e-6 and in double within 1e-12, for H over a dense Fibonacci sphere plus the six
// axes and directions within 1e-7 of -Z (the branch point of Duff's basis); the frame is
// orthonormal and right-handed; and normalMatrix keeps normals perpendicular to
// transformed tangents under non-uniform scale and shear.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/matrix.hpp>

#include "render/bisector.h"

namespace skylit::render {
namespace {

std::vector<glm::dvec3> denseDirections() {
    std::vector<glm::dvec3> dirs = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    // Within 1e-7 (and closer) of -Z and +Z, from several sides.
    for (double eps : {1e-7, 3e-8, 1e-9, 1e-12}) {
        for (int k = 0; k < 8; ++k) {
            const double a = k * std::numbers::pi / 4;
            dirs.push_back(glm::normalize(glm::dvec3(eps * std::cos(a), eps * std::sin(a), -1.0)));
            dirs.push_back(glm::normalize(glm::dvec3(eps * std::cos(a), eps * std::sin(a), 1.0)));
        }
    }
    // Across the plane z = 0, where the spin about H jumps.
    for (double z : {1e-7, -1e-7, 0.0}) dirs.push_back(glm::normalize(glm::dvec3(0.6, 0.8, z)));
    const int n = 20000;  // Fibonacci sphere: mean spacing ~1.4 degrees
    const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
    for (int i = 0; i < n; ++i) {
        const double z = 1.0 - 2.0 * (i + 0.5) / n, r = std::sqrt(1.0 - z * z);
        dirs.push_back({r * std::cos(golden * i), r * std::sin(golden * i), z});
    }
    return dirs;
}

TEST(Bisector, PaperFormula1FailsToTakeHToPlusZ) {
    // docs/method.md: H = +Z maps to the zero vector, H = (1,1,1)/sqrt3 to (0.41, 0.82, 0.41).
    const glm::dvec3 z = paperFormula1({0, 0, 1}) * glm::dvec3(0, 0, 1);
    EXPECT_LT(glm::length(z), 1e-12);
    const glm::dvec3 h = glm::normalize(glm::dvec3(1, 1, 1));
    const glm::dvec3 r = paperFormula1(h) * h;
    EXPECT_NEAR(r.x, 0.41, 0.01);
    EXPECT_NEAR(r.y, 0.82, 0.01);
    EXPECT_NEAR(r.z, 0.41, 0.01);
    EXPECT_GT(glm::length(r - glm::dvec3(0, 0, 1)), 0.5);
}

TEST(Bisector, FrameTakesEveryDirectionToPlusZOrthonormalRightHanded) {
    double worstF = 0, worstD = 0, worstOrthoF = 0, worstOrthoD = 0;
    for (const glm::dvec3& d : denseDirections()) {
        const glm::dmat3 md = frameFromDirection(d);
        const glm::mat3 mf = frameFromDirection(glm::vec3(d));
        worstD = std::max(worstD, glm::length(md * d - glm::dvec3(0, 0, 1)));
        worstF = std::max(worstF, double(glm::length(mf * glm::vec3(d) - glm::vec3(0, 0, 1))));
        const glm::dmat3 ed = md * glm::transpose(md) - glm::dmat3(1.0);
        const glm::mat3 ef = mf * glm::transpose(mf) - glm::mat3(1.0f);
        for (int c = 0; c < 3; ++c)
            for (int r = 0; r < 3; ++r) {
                worstOrthoD = std::max(worstOrthoD, std::abs(ed[c][r]));
                worstOrthoF = std::max(worstOrthoF, double(std::abs(ef[c][r])));
            }
        EXPECT_NEAR(glm::determinant(md), 1.0, 1e-12) << d.x << " " << d.y << " " << d.z;  // a rotation
        ASSERT_TRUE(std::isfinite(glm::determinant(md)));
    }
    EXPECT_LT(worstF, 1e-6);  // float: the bound of docs/method.md
    EXPECT_LT(worstD, 1e-12);
    EXPECT_LT(worstOrthoF, 1e-6);
    EXPECT_LT(worstOrthoD, 1e-12);
}

TEST(Bisector, NormalMatrixKeepsNormalsPerpendicularUnderNonUniformScale) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    for (int k = 0; k < 200; ++k) {
        glm::mat4 m = glm::translate(glm::mat4(1.0f), glm::vec3(u(rng), u(rng), u(rng)) * 10.0f);
        m = glm::rotate(m, 3.0f * u(rng), glm::normalize(glm::vec3(u(rng), u(rng), u(rng)) + 0.01f));
        m = glm::scale(m, glm::vec3(std::exp(2.0f * u(rng)), std::exp(2.0f * u(rng)), std::exp(2.0f * u(rng))));
        m[1][0] += 0.5f * u(rng);  // and a shear
        const glm::vec3 n = glm::normalize(glm::vec3(u(rng), u(rng), u(rng)) + 0.01f);
        const glm::vec3 t1 = glm::normalize(glm::cross(n, glm::vec3(0.3f, 0.5f, 0.8f)));
        const glm::vec3 t2 = glm::cross(n, t1);
        const glm::vec3 nr = glm::normalize(normalMatrix(m) * n);
        const glm::mat3 lin(m);
        // Cosine of the angle between the normal and each transformed tangent: 0 within
        // 1e-5 (float); the plain upper 3x3 fails this by up to ~0.9 under these scales.
        EXPECT_NEAR(glm::dot(nr, glm::normalize(lin * t1)), 0.0f, 1e-5f);
        EXPECT_NEAR(glm::dot(nr, glm::normalize(lin * t2)), 0.0f, 1e-5f);
    }
    // The contrast: with non-uniform scale the upper 3x3 is not a normal transform.
    const glm::mat4 s = glm::scale(glm::mat4(1.0f), glm::vec3(4.0f, 1.0f, 1.0f));
    const glm::vec3 n = glm::normalize(glm::vec3(1, 1, 0)), t = glm::normalize(glm::vec3(1, -1, 0));
    EXPECT_GT(std::abs(glm::dot(glm::normalize(glm::mat3(s) * n), glm::normalize(glm::mat3(s) * t))), 0.5f);
    EXPECT_NEAR(glm::dot(glm::normalize(normalMatrix(s) * n), glm::normalize(glm::mat3(s) * t)), 0.0f, 1e-6f);
}

}  // namespace
}  // namespace skylit::render
