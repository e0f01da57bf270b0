// Shading with several lights, and the faithful `lighttex` colour rules, against per-pixel
// references written here in double from the definitions (docs/rendering.md), on a sphere
// rasterized by both the fast renderer and the reference rasterizer (reference_rasterizer.h),
// which give each pixel the same triangle and the reference's perspective-correct
// attributes:
// - `phong` with three coloured lights against the Blinn-Phong sum
//   C*(ka*A + sum kd*max(n.L,0)*Ic) + sum ks*w*max(n.H,0)^s*Ic, within 1 level of 255;
// - faithful `lighttex`, one light (the palette path) and two lights (the per-pixel path),
//   against the paper's rules as docs/rendering.md states them: per light
//   t = kd*(n.H) + ks*w*(n.H)^s read from the texture; t >= the highlight threshold adds the
//   light's colour, otherwise C*Ic*max(t - ka*A, 0); C*ka*A is added once. H is per object:
//   L + V with V from the object's bounding-box centre toward the eye; the normal's (x, y)
//   in the H frame is interpolated and the radial texture read at the nearest texel of
//   r^2 = x^2 + y^2 (4M entries, texel k holding the analytic values at r^2 = (k + 1/2)/4M).
//   A pixel matches when its colour is within 1 level of 255 of the rules' colour at the
//   texel the reference picks or at a neighbouring one (float and double may round r^2 to
//   either side of a texel boundary); nearly all pixels match at the reference's own texel.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "reference_rasterizer.h"
#include "render/renderer.h"
#include "render_test_util.h"
#include "scene/mesh.h"

namespace skylit::test {
namespace {

using render::ShadingMode;

constexpr int kW = 200, kH = 150;
constexpr int kLevelTolerance = 1;  // 8-bit levels (of 255) per channel
constexpr int kTextureM = 256;      // the light texture's side M (radial, float: the default)
constexpr int kRadialEntries = render::kRadialPerSide * kTextureM;  // texels in r^2 on [0, 1)

// A UV sphere of radius 1 turned and placed 3.5 m in front of the camera, in the render
// frame (so both rasterizers start from the same float vertices with renderFromObject = I).
scene::TriangleMesh placedSphere() {
    scene::TriangleMesh m = scene::makeUvSphere(18, 28);
    const glm::dmat3 turn = glm::dmat3(glm::rotate(glm::dmat4(1.0), 0.6, glm::dvec3(0.3, 1.0, 0.2)));
    const glm::dvec3 at(0.35, -0.2, -3.5);
    for (std::size_t i = 0; i < m.positions.size(); ++i) {
        m.positions[i] = glm::vec3(turn * glm::dvec3(m.positions[i]) + at);
        m.normals[i] = glm::vec3(glm::normalize(turn * glm::dvec3(m.normals[i])));
    }
    return m;
}

std::uint32_t pack8(const glm::dvec3& c) {
    auto q = [](double v) { return static_cast<std::uint32_t>(std::floor(std::clamp(v, 0.0, 1.0) * 255.0 + 0.5)); };
    return q(c.r) | (q(c.g) << 8) | (q(c.b) << 16) | 0xFF000000u;
}

int maxLevelDiff(std::uint32_t a, std::uint32_t b) {
    int d = 0;
    for (int k = 0; k < 3; ++k) d = std::max(d, std::abs(channel(a, k) - channel(b, k)));
    return d;
}

struct Rendered {
    RefImage ref;
    render::RenderTarget fast;
};

// Both rasterizers on the mesh, with per-vertex reference attributes from `attrsOf`.
template <class AttrsOf>
Rendered renderBoth(const scene::TriangleMesh& mesh, const render::FrameDesc& frame, AttrsOf attrsOf) {
    std::vector<RefTriangle> tris;
    for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
        RefTriangle tri;
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t v = mesh.indices[3 * t + static_cast<std::size_t>(k)];
            tri.p[k] = mesh.positions[v];
            tri.attr[k] = attrsOf(v);
        }
        tris.push_back(tri);
    }
    Rendered out;
    RefOptions ro;
    ro.depthTest = true;
    out.ref = referenceRasterize(frame.camera, kW, kH, tris, ro);
    render::RenderOptions opt;
    opt.threads = 1;
    opt.writeObjectId = true;
    opt.texture = {kTextureM, render::TextureLayout::Radial, render::TextureFormat::F32};
    render::Renderer r(opt);
    r.render(frame, kW, kH, out.fast);
    return out;
}

render::FrameDesc sphereFrame(const scene::TriangleMesh& mesh, ShadingMode mode, const scene::Material& mat) {
    render::FrameDesc f;
    render::DrawItem item;
    item.mesh = &mesh;
    item.material = mat;
    item.mode = mode;
    item.id = 7;
    f.items.push_back(item);
    return f;
}

// Covered pixels must be the same in both (same snapped vertices, same fill rule).
void expectSameCoverage(const Rendered& r, std::uint32_t id) {
    long differ = 0, covered = 0;
    for (std::size_t i = 0; i < r.ref.owner.size(); ++i) {
        const bool a = r.ref.owner[i] >= 0, b = r.fast.objectId[i] == id;
        differ += a != b;
        covered += a;
    }
    EXPECT_EQ(differ, 0);
    EXPECT_GT(covered, 4000) << "the sphere covers a good part of the image";
}

// --- phong, three lights ----------------------------------------------------------------

glm::dvec3 blinnPhongLights(const glm::dvec3& n, const glm::dvec3& towardEye,
                            const std::vector<render::DirectionalLight>& lights, const scene::Material& m,
                            double ambientLevel) {
    const glm::dvec3 c(m.colour);
    glm::dvec3 diffuse(m.ambient * ambientLevel), spec(0.0);
    for (const render::DirectionalLight& l : lights) {
        const glm::dvec3 L = glm::normalize(glm::dvec3(l.towardLight));
        const glm::dvec3 ic = glm::dvec3(l.colour) * double(l.intensity);
        diffuse += double(m.diffuse) * std::max(glm::dot(n, L), 0.0) * ic;
        const glm::dvec3 sum = L + towardEye;
        const double len = glm::length(sum);
        if (len > 0)
            spec += double(m.specular) * std::min(len / 1e-3, 1.0) *
                    std::pow(std::max(glm::dot(n, sum / len), 0.0), double(m.shininess)) * ic;
    }
    return c * diffuse + spec;
}

std::vector<render::DirectionalLight> threeLights() {
    return {{glm::normalize(glm::vec3(-1.0f, 1.0f, 2.0f)), glm::vec3(1.0f, 1.0f, 1.0f), 0.55f},
            {glm::normalize(glm::vec3(1.2f, 0.3f, 0.8f)), glm::vec3(0.9f, 0.6f, 0.3f), 0.5f},
            {glm::normalize(glm::vec3(0.1f, -1.0f, 0.6f)), glm::vec3(0.2f, 0.45f, 1.0f), 0.45f}};
}

TEST(LightingReference, PhongWithThreeColouredLightsMatchesThePerPixelSum) {
    const scene::TriangleMesh mesh = placedSphere();
    const scene::Material mat = benchMaterial();
    render::FrameDesc frame = sphereFrame(mesh, ShadingMode::Phong, mat);
    frame.lights = threeLights();
    const Rendered r = renderBoth(mesh, frame, [&](std::uint32_t v) {
        const glm::dvec3 n(mesh.normals[v]), p(mesh.positions[v]);
        return RefAttrs{n.x, n.y, n.z, p.x, p.y, p.z};
    });
    expectSameCoverage(r, 7);
    int worst = 0;
    long compared = 0, firstLightOnlyOff = 0;
    for (std::size_t i = 0; i < r.ref.owner.size(); ++i) {
        if (r.ref.owner[i] < 0) continue;
        const RefAttrs& a = r.ref.attr[i];
        const glm::dvec3 n = glm::normalize(glm::dvec3(a[0], a[1], a[2]));
        const glm::dvec3 towardEye = -glm::normalize(glm::dvec3(a[3], a[4], a[5]));
        const std::uint32_t want = pack8(blinnPhongLights(n, towardEye, frame.lights, mat, frame.ambient));
        worst = std::max(worst, maxLevelDiff(want, r.fast.colour[i]));
        ++compared;
        // The test's power: the first light alone is far off on most of the sphere.
        const std::vector<render::DirectionalLight> first(frame.lights.begin(), frame.lights.begin() + 1);
        if (maxLevelDiff(pack8(blinnPhongLights(n, towardEye, first, mat, frame.ambient)), r.fast.colour[i]) > 10)
            ++firstLightOnlyOff;
    }
    EXPECT_GT(compared, 4000);
    EXPECT_LE(worst, kLevelTolerance) << "8-bit levels";
    EXPECT_GT(firstLightOnlyOff, compared / 2) << "the other two lights must show";
    std::printf("phong, 3 lights: %ld pixels, worst %d levels\n", compared, worst);
}

// --- faithful lighttex ------------------------------------------------------------------

// The radial texture's texel k, analytic at its centre r^2 = (k + 1/2) / N (zero at and
// beyond the rim): z = n.H and z^s.
struct Texel {
    double diffuse = 0, specular = 0;
};
Texel texel(int k, double shininess) {
    const double r2 = (k + 0.5) / kRadialEntries;
    if (k >= kRadialEntries || r2 >= 1.0) return {};
    const double z = std::sqrt(1.0 - r2);
    return {z, std::pow(z, shininess)};
}

struct LightTerms {
    glm::dvec3 h;       // the object's half vector
    double weight;      // the half-vector fade, min(|L + V| / 1e-3, 1)
    glm::dvec3 colour;  // colour * intensity
};

// The rules of docs/rendering.md for the texels `k` (one per light).
enum class Kind { Highlight, Body, Floor };
glm::dvec3 faithfulColour(const std::vector<LightTerms>& lights, const int* k, const scene::Material& m,
                          double ambientLevel, Kind* kindOfFirst = nullptr) {
    const glm::dvec3 c(m.colour);
    const double ka = m.ambient * ambientLevel;
    glm::dvec3 out = c * ka;
    for (std::size_t l = 0; l < lights.size(); ++l) {
        const Texel tx = texel(k[l], m.shininess);
        const double t = m.diffuse * tx.diffuse + m.specular * lights[l].weight * tx.specular;
        if (t >= m.highlightThreshold) {
            out += lights[l].colour;
        } else {
            out += c * lights[l].colour * std::max(t - ka, 0.0);
        }
        if (l == 0 && kindOfFirst)
            *kindOfFirst = t >= m.highlightThreshold ? Kind::Highlight : (t > ka ? Kind::Body : Kind::Floor);
    }
    return out;
}

struct FaithfulResult {
    long compared = 0, atOwnTexel = 0, mismatched = 0;
    long kinds[3] = {0, 0, 0};
    int worstAtOwnTexel = 0;
};

FaithfulResult faithfulAgainstReference(const std::vector<render::DirectionalLight>& lights) {
    const scene::TriangleMesh mesh = placedSphere();
    scene::Material mat = benchMaterial(glm::vec3(0.8f, 0.5f, 0.3f));
    render::FrameDesc frame = sphereFrame(mesh, ShadingMode::LightTex, mat);
    frame.lights = lights;
    // V: from the mesh's bounding-box centre toward the eye at the origin.
    glm::dvec3 lo(mesh.positions[0]), hi = lo;
    for (const glm::vec3& p : mesh.positions) {
        lo = glm::min(lo, glm::dvec3(p));
        hi = glm::max(hi, glm::dvec3(p));
    }
    const glm::dvec3 towardEye = -glm::normalize(0.5 * (lo + hi));
    std::vector<LightTerms> terms;
    for (const render::DirectionalLight& l : lights) {
        const glm::dvec3 sum = glm::normalize(glm::dvec3(l.towardLight)) + towardEye;
        terms.push_back(
            {glm::normalize(sum), std::min(glm::length(sum) / 1e-3, 1.0), glm::dvec3(l.colour) * double(l.intensity)});
    }
    // Per vertex and light: the normal's part across H (its (x, y) in any frame of H), on
    // the rim (unit) for normals facing away from H.
    const Rendered r = renderBoth(mesh, frame, [&](std::uint32_t v) {
        RefAttrs a{};
        const glm::dvec3 n = glm::normalize(glm::dvec3(mesh.normals[v]));
        for (std::size_t l = 0; l < terms.size(); ++l) {
            const double nh = glm::dot(n, terms[l].h);
            glm::dvec3 q = n - nh * terms[l].h;
            if (nh < 0) q /= glm::length(q);
            a[3 * l] = q.x, a[3 * l + 1] = q.y, a[3 * l + 2] = q.z;
        }
        return a;
    });
    expectSameCoverage(r, 7);
    FaithfulResult res;
    const int nl = static_cast<int>(terms.size());
    for (std::size_t i = 0; i < r.ref.owner.size(); ++i) {
        if (r.ref.owner[i] < 0) continue;
        int own[2] = {0, 0};
        for (int l = 0; l < nl; ++l) {
            const RefAttrs& a = r.ref.attr[i];
            const double r2 = a[3 * l] * a[3 * l] + a[3 * l + 1] * a[3 * l + 1] + a[3 * l + 2] * a[3 * l + 2];
            own[l] = std::clamp(static_cast<int>(std::floor(r2 * kRadialEntries)), 0, kRadialEntries);
        }
        Kind kind = Kind::Floor;
        const std::uint32_t got = r.fast.colour[i];
        const int d0 = maxLevelDiff(pack8(faithfulColour(terms, own, mat, frame.ambient, &kind)), got);
        ++res.compared;
        ++res.kinds[static_cast<int>(kind)];
        if (d0 <= kLevelTolerance) {
            ++res.atOwnTexel;
            res.worstAtOwnTexel = std::max(res.worstAtOwnTexel, d0);
            continue;
        }
        // A neighbouring texel for any light (r^2 rounded across a texel boundary).
        bool near = false;
        for (int d = 0; d < (nl == 1 ? 3 : 9) && !near; ++d) {
            int k[2] = {std::clamp(own[0] + d % 3 - 1, 0, kRadialEntries),
                        nl > 1 ? std::clamp(own[1] + d / 3 - 1, 0, kRadialEntries) : 0};
            near = maxLevelDiff(pack8(faithfulColour(terms, k, mat, frame.ambient)), got) <= kLevelTolerance;
        }
        if (!near) {
            if (res.mismatched < 5)
                ADD_FAILURE() << "pixel " << i % kW << "," << i / kW << ": got 0x" << std::hex << got
                              << ", rules give 0x" << pack8(faithfulColour(terms, own, mat, frame.ambient)) << std::dec
                              << " (texel " << own[0] << ")";
            ++res.mismatched;
        }
    }
    return res;
}

void expectFaithful(const FaithfulResult& r, const char* what) {
    EXPECT_GT(r.compared, 4000) << what;
    EXPECT_EQ(r.mismatched, 0) << what << ": pixels off the rules by more than " << kLevelTolerance << " level";
    EXPECT_GE(r.atOwnTexel, r.compared * 99 / 100) << what << ": at the reference's own texel";
    EXPECT_LE(r.worstAtOwnTexel, kLevelTolerance) << what;
    // Every branch of the rules is exercised (for the first light).
    EXPECT_GT(r.kinds[static_cast<int>(Kind::Highlight)], 50) << what << ": highlight pixels";
    EXPECT_GT(r.kinds[static_cast<int>(Kind::Body)], 1000) << what << ": body pixels";
    EXPECT_GT(r.kinds[static_cast<int>(Kind::Floor)], 10) << what << ": pixels at the ambient floor";
    std::printf(
        "%s: %ld pixels, %ld at the reference's texel, %ld at a neighbour; highlight %ld body %ld "
        "floor %ld\n",
        what, r.compared, r.atOwnTexel, r.compared - r.atOwnTexel - r.mismatched, r.kinds[0], r.kinds[1], r.kinds[2]);
}

TEST(LightingReference, FaithfulLightTexOneLightFollowsThePapersColourRules) {
    // One light and the radial layout: the renderer goes through its per-material palette.
    const FaithfulResult r = faithfulAgainstReference(
        {{glm::normalize(glm::vec3(-1.0f, 1.0f, 2.0f)), glm::vec3(1.0f, 0.95f, 0.9f), 0.9f}});
    expectFaithful(r, "lighttex, 1 light (palette)");
}

TEST(LightingReference, FaithfulLightTexTwoColouredLightsFollowThePapersColourRules) {
    // Two lights: the per-pixel rules, each light's term added.
    const FaithfulResult r = faithfulAgainstReference(
        {{glm::normalize(glm::vec3(-1.0f, 1.0f, 2.0f)), glm::vec3(1.0f, 0.95f, 0.9f), 0.8f},
         {glm::normalize(glm::vec3(1.2f, -0.4f, 1.0f)), glm::vec3(0.3f, 0.5f, 1.0f), 0.6f}});
    expectFaithful(r, "lighttex, 2 lights");
}

}  // namespace
}  // namespace skylit::test
