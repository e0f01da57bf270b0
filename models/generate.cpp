// skylit_make_models: writes the shipped models into a folder (models/ in the source tree)
// and, with --lod-report, prints each model's LOD chain (triangles and measured error per
// level). Every model is built here from numbers: an airliner lofted from parametric
// sections, the Newell teapot from its Bezier patches, a spur-gear blank and a UV sphere.
// Normals come from scene's own crease splitting, so the files carry what loadMesh would
// compute. Usage: skylit_make_models OUTDIR [--lod-report]
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "scene/lod.h"
#include "scene/mesh.h"
#include "scene/mesh_io.h"

namespace {

using glm::dvec3;
using skylit::scene::TriangleMesh;

#include "teapot_data.inc"

constexpr double kPi = std::numbers::pi;

// Welds, splits normals at 35 deg as loadMesh would, and says what the welding repaired:
// a generated model should need nothing beyond dropping collapsed-edge triangles.
TriangleMesh finish(const TriangleMesh& raw) {
    skylit::scene::MeshImportReport r;
    TriangleMesh m = skylit::scene::weldAndComputeNormals(raw, 35.0, &r);
    std::printf("%-16s dropped %zu zero-area, %zu non-manifold triangles, %zu crease edges\n", raw.name.c_str(),
                r.degenerateZeroArea + r.degenerateRepeated, r.nonManifoldTriangles, r.creaseEdges);
    return m;
}

// Appends a closed surface lofted through `sections` (each a loop with the same point
// count, corresponding points in order), capped at both ends by a fan to each end
// section's centroid. The part is wound outward: if its signed volume comes out
// negative the winding is flipped, so section and loop direction do not matter.
void addLoft(TriangleMesh& mesh, const std::vector<std::vector<dvec3>>& sections) {
    const std::size_t rings = sections.size(), n = sections[0].size();
    std::vector<dvec3> pts;
    for (const auto& s : sections) pts.insert(pts.end(), s.begin(), s.end());
    auto centroid = [&](const std::vector<dvec3>& s) {
        dvec3 c(0.0);
        for (const auto& p : s) c += p;
        return c / static_cast<double>(s.size());
    };
    const auto first = static_cast<std::uint32_t>(pts.size());
    pts.push_back(centroid(sections.front()));
    pts.push_back(centroid(sections.back()));
    std::vector<std::uint32_t> tri;
    auto at = [n](std::size_t r, std::size_t j) { return static_cast<std::uint32_t>(r * n + j % n); };
    for (std::size_t r = 0; r + 1 < rings; ++r) {
        for (std::size_t j = 0; j < n; ++j) {
            tri.insert(tri.end(), {at(r, j), at(r + 1, j), at(r + 1, j + 1), at(r, j), at(r + 1, j + 1), at(r, j + 1)});
        }
    }
    for (std::size_t j = 0; j < n; ++j) {
        // Each cap edge runs opposite to the side triangle that shares it.
        tri.insert(tri.end(), {first, at(0, j), at(0, j + 1)});
        tri.insert(tri.end(), {first + 1, at(rings - 1, j + 1), at(rings - 1, j)});
    }
    double six = 0.0;
    for (std::size_t t = 0; t < tri.size(); t += 3) {
        six += glm::dot(pts[tri[t]], glm::cross(pts[tri[t + 1]], pts[tri[t + 2]]));
    }
    if (six < 0.0) {
        for (std::size_t t = 0; t < tri.size(); t += 3) std::swap(tri[t + 1], tri[t + 2]);
    }
    const auto base = static_cast<std::uint32_t>(mesh.positions.size());
    for (const auto& p : pts) mesh.positions.emplace_back(p);
    for (const auto i : tri) mesh.indices.push_back(base + i);
}

// NACA 4-digit symmetric half-thickness at chord fraction x, with the closed trailing
// edge coefficient (-0.1036) so upper and lower meet in one sharp edge.
double nacaHalfThickness(double x, double thickness) {
    return 5.0 * thickness *
           (0.2969 * std::sqrt(x) - 0.1260 * x - 0.3516 * x * x + 0.2843 * x * x * x - 0.1036 * x * x * x * x);
}

// A lifting surface (wing, tailplane or fin) in its own span frame: chord runs along -X
// from the leading edge, thickness along `thicknessAxis`, span along `spanAxis`. Sections
// at `stations` span fractions; the loop has `points` points, cosine-spaced so the
// leading edge is fine and the trailing edge is a single point.
struct Surface {
    dvec3 rootLeadingEdge;
    dvec3 spanAxis, thicknessAxis;
    double span, rootChord, tipChord, sweepDeg, dihedralDeg, thickness;
};

void addSurface(TriangleMesh& mesh, const Surface& s, int stations, int points) {
    std::vector<std::vector<dvec3>> sections;
    const dvec3 rise = glm::cross(dvec3(-1, 0, 0), s.spanAxis);  // dihedral direction
    for (int k = 0; k < stations; ++k) {
        const double f = static_cast<double>(k) / (stations - 1);
        const double chord = s.rootChord + f * (s.tipChord - s.rootChord);
        const dvec3 le = s.rootLeadingEdge + s.spanAxis * (f * s.span) +
                         dvec3(-1, 0, 0) * (f * s.span * std::tan(s.sweepDeg * kPi / 180)) +
                         rise * (f * s.span * std::tan(s.dihedralDeg * kPi / 180));
        std::vector<dvec3> loop;
        for (int i = 0; i < points; ++i) {
            const double beta = 2.0 * kPi * i / points;
            const double x = 0.5 * (1.0 + std::cos(beta));  // 1 at the TE, 0 at the LE
            const double side = beta < kPi ? 1.0 : -1.0;
            loop.push_back(le + dvec3(-x * chord, 0, 0) +
                           s.thicknessAxis * (side * nacaHalfThickness(x, s.thickness) * chord));
        }
        sections.push_back(loop);
    }
    addLoft(mesh, sections);
}

// A body of revolution about an axis parallel to X: radius r(x) and centre-line height
// zc(x) given at stations; the ends close to points if the radius there is zero.
void addBody(TriangleMesh& mesh, const std::vector<double>& xs, const std::vector<double>& rs,
             const std::vector<double>& zs, double y, int around) {
    std::vector<std::vector<dvec3>> sections;
    for (std::size_t k = 0; k < xs.size(); ++k) {
        std::vector<dvec3> loop;
        for (int j = 0; j < around; ++j) {
            const double phi = 2.0 * kPi * j / around;
            loop.emplace_back(xs[k], y + rs[k] * std::cos(phi), zs[k] + rs[k] * std::sin(phi));
        }
        sections.push_back(loop);
    }
    addLoft(mesh, sections);
}

// A twin-engined airliner, 40 m long, 34 m span. Body axes: +X forward (nose at
// x = +20), +Y right wing, +Z down; origin mid-fuselage on the cabin axis; metres.
TriangleMesh makeAirliner() {
    TriangleMesh m;
    m.name = "airliner";
    // Fuselage: ellipsoidal nose over 6 m, 2 m radius cabin, tail cone over 12 m that
    // rises (z negative) to meet the fin.
    std::vector<double> xs, rs, zs;
    for (int k = 0; k <= 12; ++k) {  // nose, x 20 -> 14
        const double t = k / 12.0;
        const double a = (1.0 - t) * kPi / 2;  // tip at t = 0
        xs.push_back(14.0 + 6.0 * std::sin(a));
        rs.push_back(k == 0 ? 0.0 : 2.0 * std::cos(a));  // exactly 0 so the tip welds
        zs.push_back(0.3 * std::sin(a));                 // the nose droops slightly
    }
    for (int k = 1; k <= 10; ++k) {  // cabin, x 14 -> -8
        xs.push_back(14.0 - 22.0 * k / 10.0);
        rs.push_back(2.0);
        zs.push_back(0.0);
    }
    for (int k = 1; k <= 12; ++k) {  // tail cone, x -8 -> -20
        const double t = k / 12.0;
        xs.push_back(-8.0 - 12.0 * t);
        rs.push_back(2.0 - 1.75 * t);
        zs.push_back(-1.2 * t * t);
    }
    addBody(m, xs, rs, zs, 0.0, 24);
    // Wings: 25 deg sweep, 5 deg dihedral, 12 % thick, root chord 7 m, tip 1.6 m, set low.
    for (const double side : {1.0, -1.0}) {
        addSurface(
            m,
            {dvec3(4.0, side * 1.5, 1.0), dvec3(0, side, 0), dvec3(0, 0, -1), 15.5, 7.0, 1.6, 25.0, 5.0 * side, 0.12},
            12, 20);
        // Tailplane: 30 deg sweep, root chord 3.5 m.
        addSurface(
            m,
            {dvec3(-14.5, side * 0.5, -0.6), dvec3(0, side, 0), dvec3(0, 0, -1), 6.0, 3.5, 1.2, 30.0, 6.0 * side, 0.10},
            6, 16);
        // Engine nacelles slung under the wings, 1 m radius, 4.8 m long, intakes closed.
        addBody(m, {4.0, 3.5, 0.5, -0.8}, {0.55, 1.0, 1.0, 0.6}, {1.75, 1.75, 1.75, 1.75}, side * 6.0, 16);
    }
    // Fin: span upward (-Z), 35 deg sweep, root chord 5 m.
    addSurface(m, {dvec3(-13.5, 0, -1.0), dvec3(0, 0, -1), dvec3(0, 1, 0), 6.5, 5.0, 1.8, 35.0, 0.0, 0.10}, 7, 16);
    return finish(m);
}

// The Newell teapot at `n` x `n` quads per patch. Parameters are k/n, dyadic for n a
// power of two, so points on edges shared between patches evaluate bit-identically and
// weld. Quads with a collapsed edge (lid top and bottom centre) become one triangle.
// Z up, spout toward +X, in the data's units (height 3.15).
TriangleMesh makeTeapot(int n) {
    auto bernstein = [](double t, int i) {
        const double s = 1.0 - t;
        switch (i) {
            case 0: return s * s * s;
            case 1: return 3.0 * t * s * s;
            case 2: return 3.0 * t * t * s;
            default: return t * t * t;
        }
    };
    TriangleMesh m;
    m.name = "teapot-" + std::to_string(n) + "x" + std::to_string(n);
    for (const auto& patch : kTeapotPatches) {
        const auto base = static_cast<std::uint32_t>(m.positions.size());
        for (int iu = 0; iu <= n; ++iu) {
            for (int iv = 0; iv <= n; ++iv) {
                const double u = static_cast<double>(iu) / n, v = static_cast<double>(iv) / n;
                dvec3 p(0.0);
                for (int a = 0; a < 4; ++a) {
                    for (int b = 0; b < 4; ++b) {
                        const double* c = kTeapotPoints[patch[4 * a + b] - 1];
                        p += bernstein(u, a) * bernstein(v, b) * dvec3(c[0], c[1], c[2]);
                    }
                }
                m.positions.emplace_back(p);
            }
        }
        auto at = [&](int iu, int iv) { return base + static_cast<std::uint32_t>(iu * (n + 1) + iv); };
        for (int iu = 0; iu < n; ++iu) {
            for (int iv = 0; iv < n; ++iv) {
                // Winding chosen so the normal, d/dv x d/du of the data, points outward.
                m.indices.insert(m.indices.end(), {at(iu, iv), at(iu, iv + 1), at(iu + 1, iv + 1), at(iu, iv),
                                                   at(iu + 1, iv + 1), at(iu + 1, iv)});
            }
        }
    }
    // weldAndComputeNormals drops the triangles on collapsed edges (zero area).
    return finish(m);
}

// A spur-gear blank: 24 trapezoidal teeth (tip radius 50 mm, root 42 mm), a 12 mm bore,
// 20 mm thick; in metres, axis +Z, centred on the origin. Every edge is hard.
TriangleMesh makeGear() {
    constexpr int teeth = 24;
    constexpr double tip = 0.050, root = 0.042, bore = 0.012, half = 0.010;
    // Per tooth: root start, flank up, tip end, flank down (fractions of the pitch).
    const double frac[4] = {0.0, 0.2, 0.45, 0.65};
    const double rad[4] = {root, tip, tip, root};
    std::vector<dvec3> outer, inner;
    for (int t = 0; t < teeth; ++t) {
        for (int k = 0; k < 4; ++k) {
            const double a = 2.0 * kPi * (t + frac[k]) / teeth;
            outer.emplace_back(rad[k] * std::cos(a), rad[k] * std::sin(a), 0.0);
            inner.emplace_back(bore * std::cos(a), bore * std::sin(a), 0.0);
        }
    }
    const auto n = static_cast<std::uint32_t>(outer.size());
    TriangleMesh m;
    m.name = "gear";
    // Vertex blocks: outer top, outer bottom, inner top, inner bottom.
    for (const auto* ring : {&outer, &inner}) {
        for (const double z : {half, -half}) {
            for (const auto& p : *ring) m.positions.emplace_back(dvec3(p.x, p.y, z));
        }
    }
    auto ot = [&](std::uint32_t i) { return i % n; };
    auto ob = [&](std::uint32_t i) { return n + i % n; };
    auto it = [&](std::uint32_t i) { return 2 * n + i % n; };
    auto ib = [&](std::uint32_t i) { return 3 * n + i % n; };
    for (std::uint32_t i = 0; i < n; ++i) {
        // +Z face (counter-clockwise seen from +Z), -Z face, outer wall, bore wall.
        m.indices.insert(m.indices.end(), {it(i), ot(i), ot(i + 1), it(i), ot(i + 1), it(i + 1)});
        m.indices.insert(m.indices.end(), {ib(i), ob(i + 1), ob(i), ib(i), ib(i + 1), ob(i + 1)});
        m.indices.insert(m.indices.end(), {ot(i), ob(i), ob(i + 1), ot(i), ob(i + 1), ot(i + 1)});
        m.indices.insert(m.indices.end(), {it(i), it(i + 1), ib(i + 1), it(i), ib(i + 1), ib(i)});
    }
    return finish(m);
}

void report(const TriangleMesh& mesh) {
    const auto chain = skylit::scene::buildLodChain(mesh);
    std::printf("%s\n  level  triangles  maxToFull  rmsToFull  maxFromFull  (mesh units)\n", mesh.name.c_str());
    for (std::size_t i = 0; i < chain.levels.size(); ++i) {
        const auto& l = chain.levels[i];
        std::printf("  %5zu  %9zu  %9.3g  %9.3g  %11.3g\n", i, l.triangles, l.maxToFull, l.rmsToFull, l.maxFromFull);
    }
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2) {
        std::fprintf(stderr, "usage: %s OUTDIR [--lod-report]\n", argv[0]);
        return 2;
    }
    const std::filesystem::path out = argv[1];
    const bool lod = argc > 2 && std::string(argv[2]) == "--lod-report";
    std::filesystem::create_directories(out);
    std::vector<std::pair<std::string, TriangleMesh>> models = {
        {"airliner.obj", makeAirliner()},  {"teapot-240.obj", makeTeapot(2)},
        {"teapot-992.obj", makeTeapot(4)}, {"teapot-4032.obj", makeTeapot(8)},
        {"gear.obj", makeGear()},          {"sphere-1600.obj", skylit::scene::makeUvSphere(21, 40)},
    };
    for (auto& [file, mesh] : models) {
        if (mesh.name.empty()) mesh.name = file;
        skylit::scene::saveMesh(mesh, out / file);
        std::printf("%-16s %6zu triangles %6zu vertices  volume %.6g\n", file.c_str(), mesh.triangleCount(),
                    mesh.vertexCount(), skylit::scene::signedVolume(mesh));
        if (lod) report(mesh);
    }
    return 0;
}
