// The per-object step of the light-texture method (render/object_lighting.h), the one
// function the CPU renderer and the GL backend both call, against a slow reference written
// out here in double from docs/method.md: V = normalize(eye - centre) from the object's
// bounding centre, H = normalize(L + V), a rotation that takes H to +Z (checked by applying
// it, and by its being orthonormal and right-handed), and the texel p = M/2 (1 + n'.x),
// q = M/2 (1 + n'.y) of a vertex normal n. The spin of the frame about H is free (the
// texture is round), so the coordinates are checked by what a rotation must keep: n'.z is
// n.H, and the (p, q) offsets from the centre have the dot and cross products of the
// normals' projections onto the plane across H. Normals are transformed in the reference
// as R (n / s) for a rotation R and per-axis scale s, not through a matrix inverse.
// Hard cases: L = V, L = -V (H undefined) and its fade, H along +Z, -Z, within 1e-7 of -Z
// and in the plane z = 0 (the branch of Duff's basis), non-uniform scale, the centre away
// from the object's origin, objects at the eye. Unit vectors are unitless; their errors are
// per component (about radians for small errors); positions are metres, texels texels.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/matrix.hpp>

#include "base/error.h"
#include "render/object_lighting.h"
#include "render/shading.h"
#include "scene/mesh.h"

namespace skylit::render {
namespace {

constexpr double kUnitTol = 1e-6;  // unitless: float unit vectors and matrix entries, per component
constexpr double kM = 256.0;       // texture side for the (p, q) checks, texels

double maxAbs(const glm::dvec3& v) {
    return std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
}

// An object placed T(t) R(angle about axis) S(scale), kept apart in double for the reference.
struct Placement {
    glm::dvec3 translation{0.0};
    glm::dvec3 axis{0.0, 0.0, 1.0};
    double angleRad = 0.0;
    glm::dvec3 scale{1.0};
    glm::dmat3 rotation() const { return glm::dmat3(glm::rotate(glm::dmat4(1.0), angleRad, glm::normalize(axis))); }
    glm::dmat4 renderFromObject() const {
        return glm::scale(glm::rotate(glm::translate(glm::dmat4(1.0), translation), angleRad, glm::normalize(axis)),
                          scale);
    }
    // A normal of the object in the render frame, unit: R (n / s), as a normal goes under scale.
    glm::dvec3 normalToRender(const glm::dvec3& n) const { return glm::normalize(rotation() * (n / scale)); }
};

struct Case {
    Placement place;
    glm::dvec3 centreObject{0.0};
    std::vector<DirectionalLight> lights;
    scene::Material material;
};

FrameDesc frameOf(const Case& c) {
    FrameDesc f;
    f.lights = c.lights;
    f.ambient = 0.75f;
    return f;
}

DrawItem itemOf(const Case& c) {
    DrawItem item;
    item.renderFromObject = glm::mat4(c.place.renderFromObject());
    item.material = c.material;
    return item;
}

ObjectLighting run(const Case& c) {
    return objectLighting(frameOf(c), itemOf(c), glm::vec3(c.centreObject));
}

// The reference: the centre, V and H of docs/method.md in double from the same inputs.
struct Reference {
    glm::dvec3 centre, towardEye;
    std::vector<glm::dvec3> h;  // per light; zero where L + V = 0
};
Reference reference(const Case& c) {
    Reference r;
    r.centre = glm::dvec3(c.place.renderFromObject() * glm::dvec4(c.centreObject, 1.0));
    const double len = glm::length(r.centre);
    r.towardEye = len > 0.0 ? -r.centre / len : glm::dvec3(0, 0, 1);
    for (const DirectionalLight& l : c.lights) {
        const glm::dvec3 sum = glm::dvec3(l.towardLight) + r.towardEye;
        r.h.push_back(glm::length(sum) > 0.0 ? glm::normalize(sum) : glm::dvec3(0.0));
    }
    return r;
}

// Normals spread over the sphere (object frame), Fibonacci, plus the axes.
std::vector<glm::dvec3> someNormals() {
    std::vector<glm::dvec3> ns = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    const int n = 200;
    const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
    for (int i = 0; i < n; ++i) {
        const double z = 1.0 - 2.0 * (i + 0.5) / n, r = std::sqrt(1.0 - z * z);
        ns.push_back({r * std::cos(golden * i), r * std::sin(golden * i), z});
    }
    return ns;
}

// The frame of light l: orthonormal, right-handed, and taking the reference H to +Z.
void expectFrameTakesHToPlusZ(const glm::mat3& texFromRender, const glm::dvec3& h, const char* what) {
    const glm::dmat3 m(texFromRender);
    const glm::dmat3 mmT = m * glm::transpose(m);
    for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) EXPECT_NEAR(mmT[i][j], i == j ? 1.0 : 0.0, kUnitTol) << what;
    }
    EXPECT_NEAR(glm::determinant(m), 1.0, kUnitTol) << what << ": a rotation, not a reflection";
    EXPECT_LT(maxAbs(m * h - glm::dvec3(0, 0, 1)), 2 * kUnitTol) << what << ": H must land on the texture's centre";
}

// Texture coordinates of every normal of someNormals() under light l, against the definition.
void expectTexCoordsFollowTheDefinition(const Case& c, const ObjectLighting& o, int l, const glm::dvec3& h) {
    struct Texel {
        glm::dvec2 offset;  // (p, q) - (M/2, M/2), texels
        glm::dvec3 across;  // the reference normal's part across H, render frame
    };
    std::vector<Texel> texels;
    for (const glm::dvec3& n : someNormals()) {
        const glm::dvec3 t = glm::normalize(glm::dvec3(o.texFromObject[l] * glm::vec3(n)));
        const glm::dvec3 nr = c.place.normalToRender(n);
        const double cosNH = glm::dot(nr, h);
        EXPECT_NEAR(t.z, cosNH, 2 * kUnitTol)
            << "n'.z must be n.H for n = (" << n.x << ", " << n.y << ", " << n.z << ")";
        const double p = kM / 2 * (1 + t.x), q = kM / 2 * (1 + t.y);
        const glm::dvec2 off(p - kM / 2, q - kM / 2);
        // Distance from the centre squared: (M/2)^2 (1 - (n.H)^2), texels^2.
        // texels^2
        EXPECT_NEAR(glm::dot(off, off), kM * kM / 4 * (1 - cosNH * cosNH), kM * kM / 4 * 4 * kUnitTol);
        texels.push_back({off, nr - cosNH * h});
    }
    // A rotation about H keeps the angles between the normals' parts across H, and their
    // sense (right-handed about H). Tolerances in texels^2.
    for (std::size_t a = 0; a < texels.size(); a += 7) {
        for (std::size_t b = a + 1; b < texels.size(); b += 13) {
            const double scale = kM * kM / 4;
            const glm::dvec2 oa = texels[a].offset, ob = texels[b].offset;
            EXPECT_NEAR(glm::dot(oa, ob), scale * glm::dot(texels[a].across, texels[b].across), scale * 4 * kUnitTol);
            EXPECT_NEAR(oa.x * ob.y - oa.y * ob.x, scale * glm::dot(h, glm::cross(texels[a].across, texels[b].across)),
                        scale * 4 * kUnitTol);
        }
    }
}

// Everything the step returns for case c, against the reference.
void expectMatchesTheReference(const Case& c) {
    const ObjectLighting o = run(c);
    const Reference r = reference(c);
    // metres: float rounding of a position of |centre| metres
    EXPECT_LT(maxAbs(glm::dvec3(o.centreRender) - r.centre), 1e-6 * std::max(1.0, glm::length(r.centre)));
    EXPECT_LT(maxAbs(glm::dvec3(o.towardEye) - r.towardEye), kUnitTol);
    EXPECT_NEAR(o.ambientTerm, c.material.ambient * 0.75, 1e-7);  // unitless reflectance
    ASSERT_EQ(o.lightCount, static_cast<int>(c.lights.size()));
    for (int l = 0; l < o.lightCount; ++l) {
        const DirectionalLight& light = c.lights[static_cast<std::size_t>(l)];
        EXPECT_EQ(o.towardLight[l], light.towardLight);
        // linear RGB, per channel
        EXPECT_LT(maxAbs(glm::dvec3(o.lightColour[l]) - glm::dvec3(light.colour) * double(light.intensity)), 1e-6);
        const double sumLen = glm::length(glm::dvec3(light.towardLight) + r.towardEye);
        ASSERT_GT(sumLen, 1e-2) << "cases with L near -V have their own test";  // unitless length
        EXPECT_LT(maxAbs(glm::dvec3(o.halfVector[l]) - r.h[l]), kUnitTol / sumLen) << "light " << l;
        EXPECT_NEAR(glm::length(glm::dvec3(o.halfVector[l])), 1.0, kUnitTol);
        EXPECT_FLOAT_EQ(o.specWeight[l], c.material.specular) << "no fade away from L = -V";
        expectFrameTakesHToPlusZ(o.texFromRender[l], r.h[l], "texFromRender");
        // texFromObject = texFromRender * the normal matrix, checked on the normals themselves.
        expectTexCoordsFollowTheDefinition(c, o, l, r.h[l]);
    }
}

DirectionalLight light(const glm::dvec3& towardLight, glm::vec3 colour = glm::vec3(1.0f), float intensity = 1.0f) {
    return {glm::vec3(glm::normalize(towardLight)), colour, intensity};
}

TEST(ObjectLighting, MatchesTheReferenceForAPlacedObjectAndTwoLights) {
    Case c;
    c.place.translation = {3.0, -2.0, -10.0};
    c.place.axis = {1.0, 2.0, -0.5};
    c.place.angleRad = 0.7;
    c.place.scale = glm::dvec3(2.5);
    c.centreObject = {0.3, -0.1, 0.2};
    c.lights = {light({-1, 1, 2}, {1.0f, 0.9f, 0.8f}, 1.5f), light({0.2, -1, 0.4}, {0.3f, 0.4f, 1.0f}, 0.5f)};
    expectMatchesTheReference(c);
}

TEST(ObjectLighting, MatchesTheReferenceUnderNonUniformScale) {
    // The scene scales uniformly, but DrawItem allows any scale: the normal matrix must then
    // differ from the rotation, and texFromObject must carry it.
    Case c;
    c.place.translation = {-4.0, 1.0, -6.0};
    c.place.axis = {0.3, -1.0, 0.2};
    c.place.angleRad = -1.1;
    c.place.scale = {1.0, 3.0, 0.5};
    c.lights = {light({0.5, 0.5, 1}), light({-1, -0.2, 0.1}), light({0, 1, 0}), light({0.3, -0.6, -0.7})};
    expectMatchesTheReference(c);
}

TEST(ObjectLighting, VIsTakenFromTheBoundingCentreNotTheObjectOrigin) {
    // The object's origin is at the eye, its bounding centre 5 m ahead and 5 m right: V must
    // point back from the centre (a V from the origin would be undefined here).
    Case c;
    c.centreObject = {5.0, 0.0, -5.0};
    c.lights = {light({0, 1, 1})};
    const ObjectLighting o = run(c);
    EXPECT_LT(maxAbs(glm::dvec3(o.towardEye) - glm::normalize(glm::dvec3(-1, 0, 1))), kUnitTol);
    expectMatchesTheReference(c);
}

TEST(ObjectLighting, LightFromTheEyePutsHOnV) {
    // L = V: the paper's texture set-up itself; H = V, nothing faded.
    Case c;
    c.place.translation = {2.0, 3.0, -20.0};
    const glm::dvec3 v = glm::normalize(-c.place.translation);
    c.lights = {light(v)};
    const ObjectLighting o = run(c);
    EXPECT_LT(maxAbs(glm::dvec3(o.halfVector[0]) - v), kUnitTol);
    expectMatchesTheReference(c);
}

TEST(ObjectLighting, LightOppositeTheViewHasNoHalfVectorAndFadesOut) {
    // L = -V exactly (V = +Z from a centre straight ahead): L + V = 0 and H is undefined.
    // The step must still give a unit H (V, by shading.h's rule), a proper rotation taking it
    // to +Z, finite texture coordinates, and no specular weight.
    Case c;
    c.place.translation = {0.0, 0.0, -10.0};
    c.material.specular = 0.6f;
    c.lights = {light({0, 0, -1})};
    const ObjectLighting o = run(c);
    ASSERT_EQ(o.towardEye, glm::vec3(0, 0, 1));
    EXPECT_EQ(o.specWeight[0], 0.0f);
    EXPECT_EQ(o.halfVector[0], o.towardEye);
    expectFrameTakesHToPlusZ(o.texFromRender[0], glm::dvec3(o.towardEye), "L = -V");
    for (const glm::dvec3& n : someNormals()) {
        const glm::vec3 t = o.texFromObject[0] * glm::vec3(n);
        EXPECT_TRUE(std::isfinite(t.x) && std::isfinite(t.y) && std::isfinite(t.z));
    }
}

TEST(ObjectLighting, SpecularWeightFadesLinearlyAsLNearsMinusV) {
    // |L + V| = d below kHalfVectorFade scales ks by d / kHalfVectorFade (shading.h), so the
    // highlight dims continuously into the undefined case instead of jumping.
    for (double d : {0.9e-3, 0.5e-3, 0.1e-3}) {
        Case c;
        c.place.translation = {0.0, 0.0, -10.0};  // V = +Z exactly
        c.material.specular = 0.5f;
        // L = (sin a, 0, -cos a) has |L + V| = 2 sin(a/2) = d.
        const double a = 2.0 * std::asin(d / 2.0);
        c.lights = {light({std::sin(a), 0.0, -std::cos(a)})};
        const ObjectLighting o = run(c);
        // Float L + V is exact to about 6e-8 absolute, so the weight to 6e-8 / 1e-3.
        EXPECT_NEAR(o.specWeight[0], 0.5 * d / kHalfVectorFade, 0.5 * 1e-4) << "d = " << d;  // unitless weight
        EXPECT_NEAR(glm::length(glm::dvec3(o.halfVector[0])), 1.0, kUnitTol);
        expectFrameTakesHToPlusZ(o.texFromRender[0], glm::dvec3(o.halfVector[0]), "near L = -V");
    }
}

TEST(ObjectLighting, HAlongTheAxesAndAcrossTheBranchOfTheBasis) {
    // Duff's basis branches on the sign of H.z: H = +Z, H = -Z exactly and within 1e-7 of it,
    // and H in the plane z = 0 (z = +0 and -0 take different branches). L = V puts H on V.
    const std::vector<glm::dvec3> directions = {{0, 0, 1},       {0, 0, -1},       {1, 0, 0},        {-1, 0, 0},
                                                {0, 1, 0},       {0, -1, 0},       {1e-7, 0, -1},    {0, -1e-7, -1},
                                                {0.6, 0.8, 0.0}, {0.6, 0.8, -0.0}, {-0.8, 0.6, 1e-7}};
    for (const glm::dvec3& d : directions) {
        Case c;
        c.place.translation = -10.0 * glm::normalize(d);  // V = d
        c.place.axis = {0.2, 0.9, -0.4};
        c.place.angleRad = 2.0;
        c.lights = {light(d)};
        SCOPED_TRACE("H = (" + std::to_string(d.x) + ", " + std::to_string(d.y) + ", " + std::to_string(d.z) + ")");
        expectMatchesTheReference(c);
    }
}

TEST(ObjectLighting, AnObjectCentredOnTheEyeTakesVAsPlusZ) {
    // At the eye there is no direction to it. Exactly 0, and 1e-30 m (whose squared length
    // underflows in float), give V = +Z and a usable frame; 1 mm away, V is exact again.
    for (double at : {0.0, 1e-30}) {
        Case c;
        c.place.translation = {at, -at, at};
        c.lights = {light({0.3, 1.0, 0.2})};
        const ObjectLighting o = run(c);
        EXPECT_EQ(o.towardEye, glm::vec3(0, 0, 1)) << at;
        const glm::dvec3 h = glm::normalize(glm::dvec3(c.lights[0].towardLight) + glm::dvec3(0, 0, 1));
        EXPECT_LT(maxAbs(glm::dvec3(o.halfVector[0]) - h), kUnitTol);
        expectFrameTakesHToPlusZ(o.texFromRender[0], h, "at the eye");
    }
    Case near;
    near.place.translation = {1e-3, 0.0, 0.0};
    near.lights = {light({0.3, 1.0, 0.2})};
    expectMatchesTheReference(near);
}

TEST(ObjectLighting, TakesNoLightsAndRefusesMoreThanTheLimit) {
    Case c;
    c.place.translation = {0.0, 0.0, -5.0};
    EXPECT_EQ(run(c).lightCount, 0);
    c.lights.assign(static_cast<std::size_t>(kMaxLights) + 1, light({0, 0, 1}));
    EXPECT_THROW(run(c), skylit::InputError);
}

TEST(ObjectLighting, BoundingSphereIsTheBoxCentreAndTheFarthestVertex) {
    scene::TriangleMesh m;
    m.positions = {{1, 2, 3}, {-3, 2, 5}, {1, -4, 3}, {0, 0, 4}};
    const BoundingSphere s = boundingSphere(m);
    // Box x [-3, 1], y [-4, 2], z [3, 5]: centre (-1, -1, 4); farthest vertices at sqrt(14) m.
    EXPECT_EQ(s.centre, glm::vec3(-1, -1, 4));
    EXPECT_NEAR(s.radius, std::sqrt(14.0), 1e-6);  // mesh units
    EXPECT_EQ(boundingSphere(scene::TriangleMesh{}).radius, 0.0f);
}

}  // namespace
}  // namespace skylit::render
