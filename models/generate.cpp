// skylit_make_models: writes the shipped models into a folder (models/ in the source tree)
// and, with --lod-report, prints each model's LOD chain (triangles and measured error per
// level). Every model is built here from numbers: an airliner, two fighters, a helicopter,
// a light aircraft, a glider, a ship, a ground vehicle and a missile lofted from parametric
// sections and boxes, a marker octahedron, the Newell teapot from its Bezier patches, a spur-gear blank and a UV sphere.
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

// A closed loop of `points` points round an ellipse of semi-axes a (along u) and b
// (along v) centred on c: the section of a rotor or propeller disc, a cabin or a hull.
std::vector<dvec3> ellipseLoop(const dvec3& c, const dvec3& u, const dvec3& v, double a, double b, int points) {
    std::vector<dvec3> loop;
    for (int j = 0; j < points; ++j) {
        const double phi = 2.0 * kPi * j / points;
        loop.push_back(c + u * (a * std::cos(phi)) + v * (b * std::sin(phi)));
    }
    return loop;
}

// A thin disc (a rotor or propeller seen spinning): two parallel ellipse loops `thick`
// apart along `normal`, closed by their caps.
void addDisc(TriangleMesh& mesh, const dvec3& centre, const dvec3& normal, const dvec3& u, double radius, double thick,
             int points) {
    const dvec3 v = glm::cross(normal, u);
    addLoft(mesh, {ellipseLoop(centre - normal * (0.5 * thick), u, v, radius, radius, points),
                   ellipseLoop(centre + normal * (0.5 * thick), u, v, radius, radius, points)});
}

// A box from lo to hi (axis-aligned, body axes), closed: two rectangle sections along X.
void addBox(TriangleMesh& mesh, const dvec3& lo, const dvec3& hi) {
    auto rect = [&](double x) {
        return std::vector<dvec3>{dvec3(x, lo.y, lo.z), dvec3(x, hi.y, lo.z), dvec3(x, hi.y, hi.z),
                                  dvec3(x, lo.y, hi.z)};
    };
    addLoft(mesh, {rect(hi.x), rect(lo.x)});
}

// Stations of a streamlined body from noseX to tailX: an ellipsoidal nose over noseLen,
// a constant radius, and a cone over tailLen down to tailR (0 closes it to a point).
void streamlinedBody(std::vector<double>& xs, std::vector<double>& rs, double noseX, double tailX, double radius,
                     double noseLen, double tailLen, double tailR, int noseStations, int tailStations) {
    for (int k = 0; k <= noseStations; ++k) {
        const double a = (1.0 - static_cast<double>(k) / noseStations) * kPi / 2;
        xs.push_back(noseX - noseLen + noseLen * std::sin(a));
        rs.push_back(k == 0 ? 0.0 : radius * std::cos(a));
    }
    xs.push_back(tailX + tailLen);
    rs.push_back(radius);
    for (int k = 1; k <= tailStations; ++k) {
        const double t = static_cast<double>(k) / tailStations;
        xs.push_back(tailX + tailLen * (1.0 - t));
        rs.push_back(radius + (tailR - radius) * t);
    }
}

// A jet fighter about 19 m long, 13 m span (the size of an F-15 or Su-27). twinFins:
// 40 deg swept wing, two fins canted out 15 deg (F-14, F-15, F/A-18, Su-27); else a
// 55 deg delta with one fin (F-16, Mirage, MiG-21 class shapes, canard types). Body axes
// as the airliner: +X forward, +Y right, +Z down; metres.
TriangleMesh makeFighter(bool twinFins) {
    TriangleMesh m;
    m.name = twinFins ? "fighter" : "fighter-delta";
    std::vector<double> xs, rs;
    streamlinedBody(xs, rs, 9.5, -9.0, 1.05, 5.0, 2.0, 0.55, 8, 2);
    std::vector<double> zs(xs.size(), 0.0);
    for (std::size_t k = 0; k < xs.size(); ++k) zs[k] = xs[k] > 4.5 ? 0.15 * (xs[k] - 4.5) / 5.0 : 0.0;
    addBody(m, xs, rs, zs, 0.0, 16);
    // The canopy: a small ellipsoid on the spine over the cockpit.
    addBody(m, {6.2, 5.6, 4.5, 3.2, 2.0}, {0.0, 0.35, 0.5, 0.42, 0.0}, {-0.85, -0.85, -0.85, -0.85, -0.85}, 0.0, 12);
    for (const double side : {1.0, -1.0}) {
        if (twinFins) {
            addSurface(m,
                       {dvec3(2.5, side * 0.9, 0.1), dvec3(0, side, 0), dvec3(0, 0, -1), 5.6, 6.5, 1.6, 40.0,
                        -2.0 * side, 0.05},
                       5, 14);
            addSurface(
                m, {dvec3(-5.6, side * 0.9, 0.0), dvec3(0, side, 0), dvec3(0, 0, -1), 3.2, 3.0, 1.1, 40.0, 0.0, 0.05},
                3, 10);
            // Fins canted 15 deg out from the vertical, on each side of the engines.
            const double c = std::cos(15.0 * kPi / 180), s = std::sin(15.0 * kPi / 180);
            addSurface(m,
                       {dvec3(-4.6, side * 0.7, -0.75), dvec3(0, side * s, -c), dvec3(0, c, side * s), 3.4, 3.6, 1.2,
                        38.0, 0.0, 0.06},
                       3, 10);
        } else {
            addSurface(m,
                       {dvec3(3.5, side * 0.9, 0.2), dvec3(0, side, 0), dvec3(0, 0, -1), 4.8, 10.5, 1.0, 55.0,
                        -1.0 * side, 0.05},
                       5, 14);
        }
    }
    if (!twinFins) {
        addSurface(m, {dvec3(-3.6, 0, -0.6), dvec3(0, 0, -1), dvec3(0, 1, 0), 3.8, 4.6, 1.4, 50.0, 0.0, 0.06}, 3, 10);
    }
    return finish(m);
}

// A transport helicopter about 18 m long with a 21 m rotor (an Mi-8 or a Puma): a cabin,
// a tail boom rising to a fin, the main rotor and tail rotor as thin discs (as a spinning
// rotor is seen). Body axes; metres.
TriangleMesh makeHelicopter() {
    TriangleMesh m;
    m.name = "helicopter";
    std::vector<double> xs, rs;
    streamlinedBody(xs, rs, 7.5, -3.0, 1.25, 2.5, 2.5, 0.45, 6, 3);
    addBody(m, xs, rs, std::vector<double>(xs.size(), 0.0), 0.0, 16);
    // Tail boom from inside the cabin's tail cone back to the fin, rising 0.6 m.
    addBody(m, {-1.0, -6.0, -10.8, -11.0}, {0.5, 0.35, 0.22, 0.0}, {-0.4, -0.6, -1.0, -1.0}, 0.0, 10);
    addSurface(m, {dvec3(-9.4, 0, -1.1), dvec3(0, 0, -1), dvec3(0, 1, 0), 2.0, 1.6, 0.9, 35.0, 0.0, 0.10}, 3, 10);
    // Engine fairing on the roof, then the mast and the main rotor disc above it.
    addBody(m, {3.5, 3.0, -1.0, -1.8}, {0.0, 0.6, 0.6, 0.0}, {-1.3, -1.3, -1.3, -1.3}, 0.0, 12);
    addBody(m, {0.35, 0.3, -0.3, -0.35}, {0.0, 0.25, 0.25, 0.0}, {-2.0, -2.0, -2.0, -2.0}, 0.0, 8);
    addDisc(m, dvec3(0.0, 0.0, -2.28), dvec3(0, 0, 1), dvec3(1, 0, 0), 10.6, 0.08, 32);
    addDisc(m, dvec3(-10.6, 0.3, -1.2), dvec3(0, 1, 0), dvec3(1, 0, 0), 1.9, 0.06, 16);
    return finish(m);
}

// A four-seat high-wing light aircraft, 8.3 m long, 11 m span (a Cessna 172's size):
// fuselage, a straight wing above the cabin, tailplane, fin and the propeller as a disc.
// Body axes; metres.
TriangleMesh makeLightAircraft() {
    TriangleMesh m;
    m.name = "light-aircraft";
    std::vector<double> xs, rs, zs;
    streamlinedBody(xs, rs, 3.3, -5.0, 0.62, 1.2, 4.6, 0.12, 5, 6);
    for (const double x : xs) zs.push_back(x < -0.4 ? -0.35 * (-0.4 - x) / 4.6 : 0.0);
    addBody(m, xs, rs, zs, 0.0, 14);
    for (const double side : {1.0, -1.0}) {
        addSurface(
            m,
            {dvec3(1.0, side * 0.1, -0.55), dvec3(0, side, 0), dvec3(0, 0, -1), 5.4, 1.6, 1.1, 2.0, 1.7 * side, 0.15},
            4, 14);
        addSurface(m,
                   {dvec3(-3.9, side * 0.05, -0.3), dvec3(0, side, 0), dvec3(0, 0, -1), 1.7, 1.1, 0.7, 5.0, 0.0, 0.10},
                   3, 10);
    }
    addSurface(m, {dvec3(-3.7, 0, -0.5), dvec3(0, 0, -1), dvec3(0, 1, 0), 1.4, 1.4, 0.8, 35.0, 0.0, 0.10}, 3, 10);
    addDisc(m, dvec3(3.35, 0.0, 0.0), dvec3(1, 0, 0), dvec3(0, 1, 0), 0.95, 0.04, 16);
    return finish(m);
}

// A two-seat sailplane, 8.4 m long, 17 m span (an ASK 21's size): a slender pod-and-boom
// fuselage, long tapered wings of aspect ratio about 16, a T-tail. Body axes; metres.
TriangleMesh makeGlider() {
    TriangleMesh m;
    m.name = "glider";
    std::vector<double> xs, rs, zs;
    streamlinedBody(xs, rs, 3.2, -5.2, 0.38, 1.4, 6.0, 0.08, 5, 6);
    for (const double x : xs) zs.push_back(x < 0.8 ? -0.12 * (0.8 - x) / 6.0 : 0.0);
    addBody(m, xs, rs, zs, 0.0, 12);
    for (const double side : {1.0, -1.0}) {
        addSurface(
            m,
            {dvec3(0.6, side * 0.1, -0.2), dvec3(0, side, 0), dvec3(0, 0, -1), 8.4, 1.4, 0.45, 1.0, 3.0 * side, 0.15},
            6, 14);
        // The tailplane on top of the fin (a T-tail).
        addSurface(
            m, {dvec3(-4.7, side * 0.03, -1.55), dvec3(0, side, 0), dvec3(0, 0, -1), 1.6, 0.8, 0.45, 6.0, 0.0, 0.10}, 3,
            10);
    }
    addSurface(m, {dvec3(-4.0, 0, -0.18), dvec3(0, 0, -1), dvec3(0, 1, 0), 1.4, 1.2, 0.85, 25.0, 0.0, 0.10}, 3, 10);
    return finish(m);
}

// A frigate-sized warship, 130 m long, 14 m beam: a hull with a fine bow, deck 4 m above
// the waterline and draught 5 m, a bridge block, a hangar block and a mast. The origin is
// on the waterline amidships (body +Z down, so the keel is at z = +5). Metres.
TriangleMesh makeShip() {
    TriangleMesh m;
    m.name = "ship";
    std::vector<std::vector<dvec3>> sections;
    // Half-beam along the hull, from the bow (x = +65) to the transom (x = -65).
    const double stations[][2] = {{65.0, 0.15}, {58.0, 2.6},  {48.0, 4.8},  {34.0, 6.3}, {15.0, 7.0},
                                  {-20.0, 7.0}, {-45.0, 6.6}, {-58.0, 6.0}, {-65.0, 5.4}};
    for (const auto& st : stations) {
        const double x = st[0], b = st[1];
        // Keel and deck lines: the keel rises at the bow, the deck sheers up toward it.
        const double keel = x > 40.0 ? 5.0 - 4.0 * (x - 40.0) / 25.0 : 5.0;
        const double deck = x > 30.0 ? -4.0 - 2.0 * (x - 30.0) / 35.0 : -4.0;
        sections.push_back({dvec3(x, b, deck), dvec3(x, b, 0.0), dvec3(x, 0.8 * b, 0.6 * keel),
                            dvec3(x, 0.35 * b, keel), dvec3(x, -0.35 * b, keel), dvec3(x, -0.8 * b, 0.6 * keel),
                            dvec3(x, -b, 0.0), dvec3(x, -b, deck)});
    }
    addLoft(m, sections);
    addBox(m, dvec3(5.0, -5.5, -13.0), dvec3(22.0, 5.5, -3.9));     // bridge and forward superstructure
    addBox(m, dvec3(-40.0, -6.0, -10.0), dvec3(-8.0, 6.0, -3.9));   // funnel and hangar block
    addBox(m, dvec3(-22.0, -2.5, -14.5), dvec3(-14.0, 2.5, -9.9));  // funnel top
    addBox(m, dvec3(11.0, -0.6, -30.0), dvec3(12.2, 0.6, -12.9));   // mast
    return finish(m);
}

// A tracked armoured vehicle, 7 m long, 3.5 m wide, 2.4 m high (a main battle tank's
// size): hull box, turret box and gun barrel. The origin on the ground under the hull's
// centre (body +Z down, so the roof is at z = -2.4). Metres.
TriangleMesh makeGroundVehicle() {
    TriangleMesh m;
    m.name = "ground-vehicle";
    addBox(m, dvec3(-3.5, -1.75, -1.6), dvec3(3.5, 1.75, 0.0));
    addBox(m, dvec3(-2.0, -1.3, -2.4), dvec3(1.2, 1.3, -1.55));
    addBody(m, {6.2, 6.2, 1.0, 1.0}, {0.0, 0.12, 0.12, 0.0}, {-2.0, -2.0, -2.0, -2.0}, 0.0, 8);
    return finish(m);
}

// An air-to-air missile, 3.7 m long, 0.2 m across (an AIM-7's size): an ogive nose on a
// cylinder, four cruciform canards and four tail fins. Body axes; metres.
TriangleMesh makeMissile() {
    TriangleMesh m;
    m.name = "missile";
    std::vector<double> xs, rs;
    streamlinedBody(xs, rs, 1.85, -1.85, 0.1, 0.6, 0.05, 0.085, 5, 1);
    addBody(m, xs, rs, std::vector<double>(xs.size(), 0.0), 0.0, 10);
    // The fins start inside the body (0.09 m out) so each part stays a closed shell.
    const dvec3 spans[4] = {dvec3(0, 1, 0), dvec3(0, 0, 1), dvec3(0, -1, 0), dvec3(0, 0, -1)};
    for (const auto& s : spans) {
        const dvec3 thick = glm::cross(dvec3(1, 0, 0), s);
        addSurface(m, {dvec3(1.0, 0, 0) + s * 0.09, s, thick, 0.3, 0.4, 0.2, 45.0, 0.0, 0.06}, 2, 8);
        addSurface(m, {dvec3(-1.3, 0, 0) + s * 0.09, s, thick, 0.35, 0.5, 0.3, 40.0, 0.0, 0.06}, 2, 8);
    }
    return finish(m);
}

// The marker for what is too small to model: gun shells, flares, chaff, debris. An
// octahedron of 0.5 m radius (8 triangles), drawn in their stead so that a burst of
// tracers or flares shows as points at the distances a replay is watched from (a 20 mm
// shell would cover no pixel). Body axes; metres.
TriangleMesh makeMarker() {
    TriangleMesh m;
    m.name = "marker";
    const double r = 0.5;
    m.positions = {glm::vec3(r, 0, 0),  glm::vec3(-r, 0, 0), glm::vec3(0, r, 0),
                   glm::vec3(0, -r, 0), glm::vec3(0, 0, r),  glm::vec3(0, 0, -r)};
    // Counter-clockwise seen from outside: for the face in octant (+x, +y, +z) the order
    // +x, +y, +z has its normal outward; the other seven follow by sign symmetry.
    const std::uint32_t px = 0, nx = 1, py = 2, ny = 3, pz = 4, nz = 5;
    m.indices = {px, py, pz, py, nx, pz, nx, ny, pz, ny, px, pz, py, px, nz, nx, py, nz, ny, nx, nz, px, ny, nz};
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
        {"airliner.obj", makeAirliner()},
        {"teapot-240.obj", makeTeapot(2)},
        {"teapot-992.obj", makeTeapot(4)},
        {"teapot-4032.obj", makeTeapot(8)},
        {"gear.obj", makeGear()},
        {"sphere-1600.obj", skylit::scene::makeUvSphere(21, 40)},
        {"fighter.obj", makeFighter(true)},
        {"fighter-delta.obj", makeFighter(false)},
        {"helicopter.obj", makeHelicopter()},
        {"light-aircraft.obj", makeLightAircraft()},
        {"glider.obj", makeGlider()},
        {"ship.obj", makeShip()},
        {"ground-vehicle.obj", makeGroundVehicle()},
        {"missile.obj", makeMissile()},
        {"marker.obj", makeMarker()},
    };
    // The airliner's first decimated level (LOD chain level 1, 864 triangles, 0.05 m from
    // the full mesh): for traffic that stays far from the camera, as the default scene's
    // trail ahead of the lead.
    {
        TriangleMesh far = skylit::scene::buildLodChain(models.front().second).levels.at(1).mesh;
        far.name = "airliner-864";
        models.emplace_back("airliner-864.obj", std::move(far));
    }
    for (auto& [file, mesh] : models) {
        if (mesh.name.empty()) mesh.name = file;
        skylit::scene::saveMesh(mesh, out / file);
        std::printf("%-16s %6zu triangles %6zu vertices  volume %.6g\n", file.c_str(), mesh.triangleCount(),
                    mesh.vertexCount(), skylit::scene::signedVolume(mesh));
        if (lod) report(mesh);
    }
    return 0;
}
