// Mesh import and export. OpenMesh's readers do the parsing, but they trust their input
// (they reserve what a header claims and loop on a failed stream) and are lenient in ways
// that lose data silently (an OBJ "v nan 0 0" record is dropped, shifting every later
// index; an OFF "inf" reads as 0; an OBJ vn record that fails to parse shifts the normals),
// so the bytes are first read here under kMaxInputFileBytes and checked: OFF and PLY walk
// their whole layout as OpenMesh will (mesh_layout.h), OBJ and STL are scanned for
// coordinates that are not finite floats and for counts over the limits, and OBJ normals
// are taken from that scan. OpenMesh then reads a private copy of exactly the checked
// bytes, so a file changed meanwhile cannot reach it. Its readers are process-wide objects
// that keep per-read state (the OFF reader's header flags, the PLY reader's element list),
// so every OpenMesh IO call holds one process-wide mutex (openMeshIo below). Faces are
// recorded as OpenMesh's reader hands them over, without OpenMesh's importer (whose
// duplicate-corner test is quadratic in a polygon's corners), so degenerate and
// non-manifold faces can be counted; the cleaned soup then goes through openmesh_bridge.h
// like every other mesh. Every step is O(n log n) or better in the file's size.
#include "scene/mesh_io.h"

#include <OpenMesh/Core/IO/IOManager.hh>
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/IO/importer/ImporterT.hh>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>

#include <stdlib.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>
#include <mutex>
#include <numbers>
#include <optional>
#include <sstream>
#include <string_view>

#include <glm/geometric.hpp>

#include "base/check.h"
#include "base/error.h"
#include "mesh_layout.h"
#include "openmesh_bridge.h"
#include "sim/input_file.h"
#include "sim/input_limits.h"

namespace skylit::scene {
namespace {

using detail::OmMesh;
using detail::TriangleSoup;

enum class Format { Obj, Off, Ply, Stl };

const char* const kExpected = "expected a mesh file: .obj, .off, .ply or .stl";

Format formatOf(const std::filesystem::path& file) {
    std::string ext = file.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (ext == ".obj") return Format::Obj;
    if (ext == ".off") return Format::Off;
    if (ext == ".ply") return Format::Ply;
    if (ext == ".stl") return Format::Stl;
    throw InputError(file.string(), 0, 0, "unsupported extension '" + ext + "'; " + kExpected);
}

// ---- Text pre-scan -------------------------------------------------------------------

// What the scan learnt. OBJ normals are kept here because OpenMesh's OBJ reader loses
// their alignment to vertices when a vn record does not parse.
struct TextScan {
    bool text = false;
    std::size_t vertexRecords = 0;                // 0 when the format's layout was not followed
    std::vector<glm::dvec3> objNormals;           // vn records, NaN where unparsable
    std::vector<std::int64_t> objNormalOfVertex;  // -1 none, per v record
    bool objNormalsPerCorner = false;
    std::size_t objFaceRecords = 0;
    // Faces with fewer than three distinct vertices: OpenMesh's OBJ reader drops them
    // before its importer sees them, so only the scan can count them.
    std::size_t objFacesRepeated = 0;
    // OBJ faces with three or more distinct corners, as OpenMesh's reader would hand them
    // over (0-based vertex record indices, -1 or more for none), and the text OpenMesh is
    // given instead of the file: the same lines without the face records, and without
    // mtllib (skylit takes materials from the scene file, and the reader would open
    // whatever path a mtllib line names).
    std::vector<std::size_t> objFaceStart;
    std::vector<int> objFaceCorners;
    std::string objVerticesOnly;
};

// OpenMesh's IOManager and its readers and writers are process-wide singletons, and the
// readers keep per-read state between their header check and their read (OFFReader's
// options_, PLYReader's element list). Every OpenMesh IO call in skylit holds this lock,
// so that loads and saves on several threads (two embedded skylit::Scene objects) cannot
// see each other's state. Only the OpenMesh call is serialised; the checks, the repair and
// the normals run in parallel.
std::mutex& openMeshIo() {
    static std::mutex m;
    return m;
}

// A private file holding exactly the checked bytes, for OpenMesh's readers, which take a
// path (their stream entry points rely on state left by a path's header check). Removed
// when it goes out of scope.
class CheckedCopy {
public:
    CheckedCopy(std::string_view bytes, const std::string& ext, const std::string& name) {
        std::string tmpl;
        std::error_code ec;
        const std::filesystem::path dir = std::filesystem::temp_directory_path(ec);
        tmpl = ((ec ? std::filesystem::path("/tmp") : dir) / "skylit-mesh-XXXXXX").string() + ext;
        const int fd = ::mkstemps(tmpl.data(), static_cast<int>(ext.size()));
        if (fd < 0) {
            const int e = errno;
            throw InputError(name, 0, 0,
                             "cannot make a private copy for the mesh reader in " + tmpl + ": " + std::strerror(e) +
                                 "; set TMPDIR to a writable folder");
        }
        path_ = tmpl;
        std::size_t done = 0;
        while (done < bytes.size()) {
            const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
            if (n < 0 && errno == EINTR) continue;
            if (n <= 0) {
                const int e = errno;
                ::close(fd);
                ::unlink(path_.c_str());
                throw InputError(name, 0, 0,
                                 "cannot write a private copy for the mesh reader: " + std::string(std::strerror(e)) +
                                     "; set TMPDIR to a writable folder");
            }
            done += static_cast<std::size_t>(n);
        }
        ::close(fd);
    }
    CheckedCopy(const CheckedCopy&) = delete;
    CheckedCopy& operator=(const CheckedCopy&) = delete;
    ~CheckedCopy() { ::unlink(path_.c_str()); }
    const std::string& path() const { return path_; }

private:
    std::string path_;
};

struct Token {
    std::string_view text;
    long column;  // 1-based
};

std::vector<Token> tokenize(std::string_view line) {
    std::vector<Token> out;
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
        if (i >= line.size() || line[i] == '#') break;
        const std::size_t start = i;
        while (i < line.size() && !std::isspace(static_cast<unsigned char>(line[i]))) ++i;
        out.push_back({line.substr(start, i - start), static_cast<long>(start + 1)});
    }
    return out;
}

// A coordinate as a float reader sees it: non-finite after rounding to float (so "1e39"
// counts as infinite) or unparsable is an error at that line and column.
double finiteCoordinate(const std::filesystem::path& file, long line, const Token& t, const char* what) {
    std::string_view s = t.text;
    if (!s.empty() && s.front() == '+') s.remove_prefix(1);
    double v = 0.0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || end != s.data() + s.size()) {
        throw InputError(file.string(), line, t.column,
                         std::string(what) + " '" + std::string(t.text) +
                             "' is not a number; expected a finite decimal number");
    }
    if (!std::isfinite(v) || std::fabs(v) > std::numeric_limits<float>::max()) {
        throw InputError(file.string(), line, t.column,
                         std::string(what) + " '" + std::string(t.text) +
                             "' is not a finite float; expected a finite number");
    }
    return v;
}

// Like finiteCoordinate but for normals, which are repaired rather than rejected: an
// unusable component gives NaN, and the vertex's normal is recomputed later.
double normalComponent(const Token& t) {
    std::string_view s = t.text;
    if (!s.empty() && s.front() == '+') s.remove_prefix(1);
    double v = 0.0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || end != s.data() + s.size() || !std::isfinite(v)) {
        return std::numeric_limits<double>::quiet_NaN();
    }
    return v;
}

template <class F>
void forEachLine(std::string_view all, F&& f) {
    long number = 0;
    std::size_t pos = 0;
    while (pos < all.size()) {
        std::size_t end = all.find('\n', pos);
        if (end == std::string_view::npos) end = all.size();
        std::string_view line = all.substr(pos, end - pos);
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        ++number;
        if (!f(number, line)) return;
        pos = end + 1;
    }
}

void scanObj(const std::filesystem::path& file, std::string_view all, TextScan& scan) {
    scan.text = true;
    scan.objVerticesOnly.reserve(all.size());
    forEachLine(all, [&](long line, std::string_view text) {
        const auto tok = tokenize(text);
        if (tok.empty() || (tok[0].text != "f" && tok[0].text != "mtllib")) {
            scan.objVerticesOnly.append(text);
        }
        scan.objVerticesOnly.push_back('\n');
        if (tok.empty()) return true;
        if (tok[0].text == "v") {
            if (tok.size() < 4) {
                throw InputError(file.string(), line, 1,
                                 "vertex record has " + std::to_string(tok.size() - 1) +
                                     " numbers; expected 'v x y z'");
            }
            for (std::size_t i = 1; i < tok.size(); ++i) {
                finiteCoordinate(file, line, tok[i], "vertex coordinate");
            }
            ++scan.vertexRecords;
            if (scan.vertexRecords > limits::kMaxMeshVertices) {
                throw InputError(file.string(), line, 1,
                                 "more vertices than the " +
                                     limits::limitMessage("kMaxMeshVertices", limits::kMaxMeshVertices));
            }
            scan.objNormalOfVertex.push_back(-1);
        } else if (tok[0].text == "vn") {
            glm::dvec3 n(std::numeric_limits<double>::quiet_NaN());
            for (std::size_t i = 1; i < tok.size() && i <= 3; ++i) {
                n[static_cast<int>(i - 1)] = normalComponent(tok[i]);
            }
            scan.objNormals.push_back(n);
        } else if (tok[0].text == "f") {
            ++scan.objFaceRecords;
            if (scan.objFaceRecords > limits::kMaxMeshFaces) {
                throw InputError(file.string(), line, 1,
                                 "more faces than the " + limits::limitMessage("kMaxMeshFaces", limits::kMaxMeshFaces));
            }
            if (tok.size() - 1 > limits::kMaxPolygonCorners) {
                throw InputError(file.string(), line, 1,
                                 "a face of " + std::to_string(tok.size() - 1) + " corners is over the " +
                                     limits::limitMessage("kMaxPolygonCorners", limits::kMaxPolygonCorners));
            }
            // The corners as OpenMesh's OBJ reader takes them (the index before the first
            // '/', negative counting back from the last vertex record, 1-based), repeats
            // dropped keeping the first of each. The reader does the same with a search per
            // corner, O(n^2) (a 200 000-corner face took minutes), so faces are taken from
            // here and OpenMesh reads only the vertices; this costs O(n log n).
            std::vector<std::pair<std::int64_t, std::size_t>> corners;  // (index, position)
            corners.reserve(tok.size() - 1);
            const auto verticesSoFar = static_cast<std::int64_t>(scan.vertexRecords);
            for (std::size_t i = 1; i < tok.size(); ++i) {
                const std::string_view v = tok[i].text.substr(0, tok[i].text.find('/'));
                std::int64_t value = 0;
                const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), value);
                if (ec != std::errc() || end != v.data() + v.size() || value == 0 || value > verticesSoFar ||
                    value < -verticesSoFar) {
                    throw InputError(file.string(), line, tok[i].column,
                                     "face corner '" + std::string(tok[i].text) +
                                         "' does not name a vertex record before it; expected "
                                         "v, v/t, v/t/n or v//n with v in 1.." +
                                         std::to_string(verticesSoFar) + " or -1..-" + std::to_string(verticesSoFar));
                }
                if (value < 0) value += verticesSoFar + 1;
                corners.emplace_back(value - 1, i);
            }
            std::sort(corners.begin(), corners.end());
            std::vector<std::size_t> firsts;  // positions of each index's first corner
            for (std::size_t k = 0; k < corners.size(); ++k) {
                if (k == 0 || corners[k].first != corners[k - 1].first) {
                    firsts.push_back(corners[k].second);
                }
            }
            if (firsts.size() < 3) {
                ++scan.objFacesRepeated;
            } else {
                std::sort(firsts.begin(), firsts.end());
                scan.objFaceStart.push_back(scan.objFaceCorners.size());
                for (const std::size_t position : firsts) {
                    const std::string_view v = tok[position].text.substr(0, tok[position].text.find('/'));
                    std::int64_t value = 0;
                    std::from_chars(v.data(), v.data() + v.size(), value);
                    if (value < 0) value += verticesSoFar + 1;
                    scan.objFaceCorners.push_back(static_cast<int>(value - 1));
                }
            }
            for (std::size_t i = 1; i < tok.size(); ++i) {
                // v, v/t, v/t/n or v//n; negative indices count back from the last record.
                const std::string_view t = tok[i].text;
                const std::size_t s1 = t.find('/');
                if (s1 == std::string_view::npos) continue;
                const std::size_t s2 = t.find('/', s1 + 1);
                if (s2 == std::string_view::npos) continue;
                std::int64_t vi = 0, ni = 0;
                const std::string_view vs = t.substr(0, s1), ns = t.substr(s2 + 1);
                if (std::from_chars(vs.data(), vs.data() + vs.size(), vi).ec != std::errc() ||
                    std::from_chars(ns.data(), ns.data() + ns.size(), ni).ec != std::errc()) {
                    continue;  // OpenMesh reports malformed faces itself
                }
                const auto nv = static_cast<std::int64_t>(scan.objNormalOfVertex.size());
                const auto nn = static_cast<std::int64_t>(scan.objNormals.size());
                vi = vi < 0 ? nv + vi : vi - 1;
                ni = ni < 0 ? nn + ni : ni - 1;
                if (vi < 0 || vi >= nv || ni < 0 || ni >= nn) continue;
                auto& slot = scan.objNormalOfVertex[static_cast<std::size_t>(vi)];
                if (slot >= 0 && slot != ni) {
                    // A different normal record, but maybe the same vector (exporters
                    // often repeat "vn 0 0 1"); only a different direction is per corner.
                    const glm::dvec3 a = scan.objNormals[static_cast<std::size_t>(slot)];
                    const glm::dvec3 b = scan.objNormals[static_cast<std::size_t>(ni)];
                    if (!(a == b)) scan.objNormalsPerCorner = true;
                }
                slot = ni;
            }
        }
        return true;
    });
}

// OFF and PLY: the whole layout is checked as OpenMesh will read it (mesh_layout.h).
void scanOff(const std::filesystem::path& file, std::string_view all, TextScan& scan) {
    scan.vertexRecords = detail::checkOffLayout(file.string(), all).vertices;
}

void scanPly(const std::filesystem::path& file, std::string_view all, TextScan& scan) {
    scan.vertexRecords = detail::checkPlyLayout(file.string(), all).vertices;
}

bool isBinaryStl(std::string_view all) {
    if (all.size() < 84) return false;
    std::uint32_t n = 0;
    std::memcpy(&n, all.data() + 80, 4);
    return all.size() == 84 + 50ull * n;
}

void scanStl(const std::filesystem::path& file, std::string_view all, TextScan& scan) {
    if (isBinaryStl(all)) {
        // OpenMesh welds binary STL corners through an ordered map, which NaN breaks
        // (the facet vanishes), so check the fixed layout here: 84-byte head, then per
        // facet a normal, three vertices (float32 x 3 each) and two attribute bytes.
        const std::size_t facets = (all.size() - 84) / 50;
        if (facets > limits::kMaxMeshFaces) {
            throw InputError(file.string(), 0, 0,
                             std::to_string(facets) + " facets is over the " +
                                 limits::limitMessage("kMaxMeshFaces", limits::kMaxMeshFaces));
        }
        for (std::size_t f = 0; f < facets; ++f) {
            for (std::size_t k = 0; k < 9; ++k) {
                float x = 0.0f;
                std::memcpy(&x, all.data() + 84 + 50 * f + 12 + 4 * k, 4);
                if (!std::isfinite(x)) {
                    throw InputError(file.string(), 0, 0,
                                     "facet " + std::to_string(f + 1) + " vertex " + std::to_string(k / 3 + 1) +
                                         " has a non-finite coordinate; expected finite "
                                         "float32 values");
                }
            }
        }
        return;
    }
    // OpenMesh reads every STL whose size does not match a binary one as text, with or
    // without the "solid" keyword, so every such file gets the text scan.
    scan.text = true;
    std::size_t facets = 0;
    forEachLine(all, [&](long line, std::string_view text) {
        const auto tok = tokenize(text);
        if (text.find("outer") != std::string_view::npos || text.find("OUTER") != std::string_view::npos) {
            if (++facets > limits::kMaxMeshFaces) {
                throw InputError(file.string(), line, 1,
                                 "more facets than the " +
                                     limits::limitMessage("kMaxMeshFaces", limits::kMaxMeshFaces));
            }
        }
        if (!tok.empty() && tok[0].text == "vertex") {
            if (tok.size() != 4) {
                throw InputError(file.string(), line, tok[0].column, "expected 'vertex x y z'");
            }
            for (std::size_t i = 1; i < 4; ++i) {
                finiteCoordinate(file, line, tok[i], "vertex coordinate");
            }
        }
        return true;
    });
}

// ---- OpenMesh reading ----------------------------------------------------------------

struct PolyTraits : public OpenMesh::DefaultTraits {
    using Point = OpenMesh::Vec3d;
    using Normal = OpenMesh::Vec3d;
};
using OmPolyMesh = OpenMesh::PolyMesh_ArrayKernelT<PolyTraits>;

// Records every face as the reader hands it over, so that faces with a repeated vertex
// and non-manifold ones can be counted, and adds none to OpenMesh's mesh: buildOmMesh
// builds the mesh from the recorded corners, and ImporterT::add_face would cost O(n^2) in
// a polygon's corners (it compares every pair). It returns the face's number as a handle,
// so that the readers do not report every face as one they "could not add"; they use a
// face handle only for per-face attributes (colour, normal, texcoords, custom
// properties), which loadMesh does not request, and for a texture index, which the
// importer drops for a mesh without that property, as this one is.
class RecordingImporter : public OpenMesh::IO::ImporterT<OmPolyMesh> {
public:
    using Base = OpenMesh::IO::ImporterT<OmPolyMesh>;
    using Base::add_face;
    using Base::add_vertex;
    explicit RecordingImporter(OmPolyMesh& mesh) : Base(mesh) {}

    // Readers add vertices through all three; record indices.
    OpenMesh::VertexHandle add_vertex(const OpenMesh::Vec3f& p) override { return record(Base::add_vertex(p)); }
    OpenMesh::VertexHandle add_vertex(const OpenMesh::Vec3d& p) override { return record(Base::add_vertex(p)); }
    OpenMesh::VertexHandle add_vertex() override { return record(Base::add_vertex()); }
    OpenMesh::FaceHandle add_face(const VHandles& corners) override {
        faceStart.push_back(faceCorners.size());
        for (const auto& vh : corners) faceCorners.push_back(vh.idx());
        return OpenMesh::FaceHandle(static_cast<int>(faceStart.size() - 1));
    }

    std::vector<int> recordVertex;  // OpenMesh index of each vertex record, in file order
    std::vector<std::size_t> faceStart;
    std::vector<int> faceCorners;  // OpenMesh vertex index per corner, -1 if invalid

private:
    OpenMesh::VertexHandle record(OpenMesh::VertexHandle vh) {
        recordVertex.push_back(vh.idx());
        return vh;
    }
};

}  // namespace

namespace {

// loadMesh and loadMeshFromMemory after the bytes are in hand: checks, then OpenMesh on a
// private copy of exactly these bytes, then repair and normals.
TriangleMesh loadCheckedBytes(const std::string& all, const std::filesystem::path& file, Format format,
                              const MeshImportOptions& options, MeshImportReport* reportOut) {
    const std::string name = file.string();
    if (all.find_first_not_of(" \t\r\n") == std::string::npos) {
        throw InputError(name, 0, 0, std::string("is empty; ") + kExpected);
    }
    if (!(options.creaseAngleDeg >= 0.0 && options.creaseAngleDeg <= 180.0)) {
        throw InputError(name, 0, 0,
                         "crease angle " + std::to_string(options.creaseAngleDeg) +
                             " deg is out of range; expected 0 to 180 degrees");
    }

    TextScan scan;
    switch (format) {
        case Format::Obj: scanObj(file, all, scan); break;
        case Format::Off: scanOff(file, all, scan); break;
        case Format::Ply: scanPly(file, all, scan); break;
        case Format::Stl: scanStl(file, all, scan); break;
    }

    OmPolyMesh poly;
    poly.request_vertex_normals();
    RecordingImporter importer(poly);
    OpenMesh::IO::Options opt = OpenMesh::IO::Options::VertexNormal;
    bool ok = false;
    {
        std::string ext = file.extension().string();
        std::transform(ext.begin(), ext.end(), ext.begin(),
                       [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
        const CheckedCopy copy(format == Format::Obj ? scan.objVerticesOnly : all, ext, name);
        const std::lock_guard<std::mutex> lock(openMeshIo());
        importer.prepare();
        ok = OpenMesh::IO::IOManager().read(copy.path(), importer, opt);
        importer.finish();
    }
    if (!ok) {
        throw InputError(name, 0, 0,
                         std::string("OpenMesh could not parse it; ") + kExpected + " in a layout its readers accept");
    }

    if (format == Format::Obj) {
        // OpenMesh read the vertices only; the faces come from the scan, indexed by
        // vertex record, which for OBJ is also the OpenMesh index.
        importer.faceStart = std::move(scan.objFaceStart);
        importer.faceCorners = std::move(scan.objFaceCorners);
    }
    MeshImportReport report;
    report.verticesRead = importer.recordVertex.size();
    report.facesRead = importer.faceStart.size() + scan.objFacesRepeated;
    report.degenerateRepeated = scan.objFacesRepeated;
    if (scan.vertexRecords != 0 && scan.vertexRecords != importer.recordVertex.size()) {
        throw InputError(name, 0, 0,
                         "OpenMesh read " + std::to_string(importer.recordVertex.size()) + " of " +
                             std::to_string(scan.vertexRecords) +
                             " vertex records; expected every record to be a vertex");
    }
    if (report.facesRead == 0) {
        throw InputError(name, 0, 0,
                         "has " + std::to_string(importer.recordVertex.size()) +
                             " vertices but no faces; expected a polygon or triangle mesh");
    }

    // Positions of the records (non-manifold faces get their copies in buildOmMesh).
    TriangleSoup soup;
    soup.positions.reserve(importer.recordVertex.size());
    std::vector<int> recordOfOm(poly.n_vertices(), -1);
    for (std::size_t i = 0; i < importer.recordVertex.size(); ++i) {
        recordOfOm[static_cast<std::size_t>(importer.recordVertex[i])] = static_cast<int>(i);
        const auto p = poly.point(OpenMesh::VertexHandle(importer.recordVertex[i]));
        const glm::dvec3 q(p[0], p[1], p[2]);
        if (!std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z)) {
            throw InputError(name, 0, 0,
                             "vertex " + std::to_string(i) + " has a non-finite coordinate; expected finite numbers");
        }
        // Positions are float in TriangleMesh; rounding here makes the degenerate test
        // and the welding see what the renderer will see.
        soup.positions.emplace_back(glm::dvec3(glm::vec3(q)));
    }

    // Fan triangulation from the first corner; exact for convex planar polygons.
    const auto nv = static_cast<int>(importer.recordVertex.size());
    for (std::size_t f = 0; f < importer.faceStart.size(); ++f) {
        const std::size_t begin = importer.faceStart[f];
        const std::size_t end = f + 1 < importer.faceStart.size() ? importer.faceStart[f + 1]
                                                                  : importer.faceCorners.size();
        for (std::size_t c = begin; c < end; ++c) {
            int& v = importer.faceCorners[c];
            v = v >= 0 && v < static_cast<int>(recordOfOm.size()) ? recordOfOm[static_cast<std::size_t>(v)] : -1;
            if (v < 0) {
                throw InputError(name, 0, 0,
                                 "face " + std::to_string(f + 1) +
                                     " refers to a vertex that does not exist (the file has " + std::to_string(nv) +
                                     "); expected indices of vertex records");
            }
        }
        for (std::size_t c = begin + 1; c + 1 < end; ++c) {
            soup.triangles.push_back({static_cast<std::uint32_t>(importer.faceCorners[begin]),
                                      static_cast<std::uint32_t>(importer.faceCorners[c]),
                                      static_cast<std::uint32_t>(importer.faceCorners[c + 1])});
        }
    }
    report.trianglesIn = soup.triangles.size() + scan.objFacesRepeated;

    std::vector<std::uint32_t> sourceVertex;
    const OmMesh mesh = detail::buildOmMesh(soup, report, sourceVertex);
    if (mesh.n_faces() == 0) {
        throw InputError(name, 0, 0,
                         "all " + std::to_string(report.trianglesIn) +
                             " triangles are degenerate; expected faces with area");
    }

    // Per-vertex file normals, if the file has them and they are one per vertex.
    std::optional<std::vector<glm::dvec3>> fileNormals;
    if (options.useFileNormals && format != Format::Stl) {
        std::vector<glm::dvec3> bySource;
        if (format == Format::Obj) {
            report.fileNormalsPerCornerIgnored = scan.objNormalsPerCorner;
            if (!scan.objNormals.empty() && !scan.objNormalsPerCorner) {
                bySource.assign(soup.positions.size(), glm::dvec3(0.0));
                for (std::size_t i = 0; i < bySource.size(); ++i) {
                    const std::int64_t n = scan.objNormalOfVertex[i];
                    if (n >= 0) bySource[i] = scan.objNormals[static_cast<std::size_t>(n)];
                }
            }
        } else if (opt.check(OpenMesh::IO::Options::VertexNormal)) {
            bySource.resize(soup.positions.size());
            for (std::size_t i = 0; i < bySource.size(); ++i) {
                const auto n = poly.normal(OpenMesh::VertexHandle(importer.recordVertex[i]));
                bySource[i] = glm::dvec3(n[0], n[1], n[2]);
            }
        }
        if (!bySource.empty()) {
            std::vector<glm::dvec3> perOm(mesh.n_vertices());
            for (std::size_t i = 0; i < perOm.size(); ++i) perOm[i] = bySource[sourceVertex[i]];
            fileNormals = std::move(perOm);
            report.fileNormalsUsed = true;
        }
    }

    TriangleMesh out = detail::omToTriangleMesh(mesh, options.creaseAngleDeg, fileNormals ? &*fileNormals : nullptr,
                                                report);
    out.name = file.stem().string();
    if (reportOut) *reportOut = report;
    return out;
}

}  // namespace

TriangleMesh loadMesh(const std::filesystem::path& file, const MeshImportOptions& options,
                      MeshImportReport* reportOut) {
    const std::string name = file.string();
    const Format format = formatOf(file);
    std::error_code ec;
    if (!std::filesystem::exists(file, ec)) {
        throw InputError(name, 0, 0, std::string("does not exist; ") + kExpected);
    }
    // Refuses a directory, a device (/dev/zero) or a FIFO before a byte is read.
    const std::string all = sim::readInputFile(file, limits::kMaxInputFileBytes, "kMaxInputFileBytes", kExpected);
    return loadCheckedBytes(all, file, format, options, reportOut);
}

TriangleMesh loadMeshFromMemory(std::string_view bytes, const std::string& name, const MeshImportOptions& options,
                                MeshImportReport* reportOut) {
    const Format format = formatOf(name);
    if (bytes.size() > limits::kMaxInputFileBytes) {
        throw InputError(name, 0, 0,
                         "is " + std::to_string(bytes.size()) + " bytes, over the " +
                             limits::limitMessage("kMaxInputFileBytes", limits::kMaxInputFileBytes));
    }
    return loadCheckedBytes(std::string(bytes), name, format, options, reportOut);
}

TriangleMesh weldAndComputeNormals(const TriangleMesh& mesh, double creaseAngleDeg, MeshImportReport* reportOut) {
    SKYLIT_CHECK(creaseAngleDeg >= 0.0 && creaseAngleDeg <= 180.0);
    MeshImportReport report;
    const TriangleSoup soup = detail::weldExactPositions(mesh);
    report.verticesRead = soup.positions.size();
    report.facesRead = report.trianglesIn = soup.triangles.size();
    std::vector<std::uint32_t> sourceVertex;
    const OmMesh om = detail::buildOmMesh(soup, report, sourceVertex);
    TriangleMesh out = detail::omToTriangleMesh(om, creaseAngleDeg, nullptr, report);
    out.name = mesh.name;
    if (reportOut) *reportOut = report;
    return out;
}

namespace {

void writeObj(const TriangleMesh& mesh, const std::filesystem::path& file) {
    std::FILE* f = std::fopen(file.string().c_str(), "wb");
    if (!f) throw InputError(file.string(), 0, 0, "cannot be opened for writing");
    // Positions welded so that topology survives; the f records say which split vertex
    // (normal) each corner uses.
    const TriangleSoup welded = detail::weldExactPositions(mesh);
    std::fprintf(f, "# %s: %zu vertices, %zu triangles, written by skylit\n", mesh.name.c_str(), mesh.vertexCount(),
                 mesh.triangleCount());
    for (const auto& p : welded.positions) {
        std::fprintf(f, "v %.9g %.9g %.9g\n", p.x, p.y, p.z);
    }
    const bool hasNormals = mesh.normals.size() == mesh.positions.size();
    if (hasNormals) {
        for (const auto& n : mesh.normals) {
            std::fprintf(f, "vn %.9g %.9g %.9g\n", static_cast<double>(n.x), static_cast<double>(n.y),
                         static_cast<double>(n.z));
        }
    }
    for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
        std::fputc('f', f);
        for (int c = 0; c < 3; ++c) {
            const std::uint32_t v = mesh.indices[3 * t + static_cast<std::size_t>(c)];
            const std::uint32_t w = welded.triangles[t][static_cast<std::size_t>(c)] + 1;
            if (hasNormals) {
                std::fprintf(f, " %u//%u", w, v + 1);
            } else {
                std::fprintf(f, " %u", w);
            }
        }
        std::fputc('\n', f);
    }
    const bool failed = std::ferror(f) != 0;
    if (std::fclose(f) != 0 || failed) {
        throw InputError(file.string(), 0, 0, "could not be written completely");
    }
}

}  // namespace

void saveMesh(const TriangleMesh& mesh, const std::filesystem::path& file) {
    const Format format = formatOf(file);
    if (format == Format::Obj) {
        writeObj(mesh, file);
        return;
    }
    const TriangleSoup soup = detail::weldExactPositions(mesh);
    MeshImportReport ignored;
    std::vector<std::uint32_t> sourceVertex;
    const OmMesh om = detail::buildOmMesh(soup, ignored, sourceVertex);
    OpenMesh::IO::Options opt;
    if (format == Format::Ply || format == Format::Stl) opt += OpenMesh::IO::Options::Binary;
    // 9 significant digits read back every float exactly (the points are floats widened).
    bool written = false;
    {
        const std::lock_guard<std::mutex> lock(openMeshIo());
        written = OpenMesh::IO::write_mesh(om, file.string(), opt, 9);
    }
    if (!written) {
        throw InputError(file.string(), 0, 0, "OpenMesh could not write it");
    }
}

double signedVolume(const TriangleMesh& mesh) {
    // Sum of signed tetrahedra (origin, a, b, c); the origin cancels for a closed mesh.
    double six = 0.0;
    for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
        const glm::dvec3 a(mesh.positions[mesh.indices[3 * t]]);
        const glm::dvec3 b(mesh.positions[mesh.indices[3 * t + 1]]);
        const glm::dvec3 c(mesh.positions[mesh.indices[3 * t + 2]]);
        six += glm::dot(a, glm::cross(b, c));
    }
    return six / 6.0;
}

std::size_t countBoundaryEdges(const TriangleMesh& mesh) {
    const TriangleSoup soup = detail::weldExactPositions(mesh);
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> uses;
    for (const auto& t : soup.triangles) {
        for (int i = 0; i < 3; ++i) {
            const std::uint32_t a = t[static_cast<std::size_t>(i)];
            const std::uint32_t b = t[static_cast<std::size_t>((i + 1) % 3)];
            ++uses[{std::min(a, b), std::max(a, b)}];
        }
    }
    return static_cast<std::size_t>(
        std::count_if(uses.begin(), uses.end(), [](const auto& e) { return e.second == 1; }));
}

// ---- openmesh_bridge.h ---------------------------------------------------------------

namespace detail {

TriangleSoup weldExactPositions(const TriangleMesh& mesh) {
    TriangleSoup soup;
    std::map<std::array<float, 3>, std::uint32_t> index;
    std::vector<std::uint32_t> welded(mesh.positions.size());
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
        const glm::vec3 p = mesh.positions[i];
        const auto [it, added] = index.emplace(std::array<float, 3>{p.x, p.y, p.z},
                                               static_cast<std::uint32_t>(soup.positions.size()));
        if (added) soup.positions.emplace_back(p);
        welded[i] = it->second;
    }
    soup.triangles.reserve(mesh.triangleCount());
    for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
        soup.triangles.push_back(
            {welded[mesh.indices[3 * t]], welded[mesh.indices[3 * t + 1]], welded[mesh.indices[3 * t + 2]]});
    }
    return soup;
}

OmMesh buildOmMesh(const TriangleSoup& soup, MeshImportReport& report, std::vector<std::uint32_t>& sourceVertex) {
    // Height below 2^-23 of the longest edge: the triangle is flat at float precision,
    // its normal is noise, and it covers no pixel.
    constexpr double kFlatRatio = 1.0 / 8388608.0;
    OmMesh mesh;
    std::vector<int> omOfSource(soup.positions.size(), -1);
    sourceVertex.clear();
    auto vertexFor = [&](std::uint32_t s) {
        if (omOfSource[s] < 0) {
            const glm::dvec3 p = soup.positions[s];
            omOfSource[s] = mesh.add_vertex(OmMesh::Point(p.x, p.y, p.z)).idx();
            sourceVertex.push_back(s);
        }
        return OpenMesh::VertexHandle(omOfSource[s]);
    };
    for (const auto& t : soup.triangles) {
        for (const auto v : t) SKYLIT_CHECK_LT(v, soup.positions.size());
        if (t[0] == t[1] || t[1] == t[2] || t[2] == t[0]) {
            ++report.degenerateRepeated;
            continue;
        }
        const glm::dvec3 a = soup.positions[t[0]], b = soup.positions[t[1]], c = soup.positions[t[2]];
        const double longest2 = std::max({glm::dot(b - a, b - a), glm::dot(c - b, c - b), glm::dot(a - c, a - c)});
        const double twiceArea = glm::length(glm::cross(b - a, c - a));
        if (!(twiceArea > kFlatRatio * longest2)) {
            ++report.degenerateZeroArea;
            continue;
        }
        const OpenMesh::VertexHandle h0 = vertexFor(t[0]), h1 = vertexFor(t[1]), h2 = vertexFor(t[2]);
        if (mesh.add_face(h0, h1, h2).is_valid()) continue;
        // OpenMesh refused it (complex edge or vertex, or opposite winding across an
        // edge). Give it its own vertices: it still renders, just without sharing normals.
        ++report.nonManifoldTriangles;
        std::array<OpenMesh::VertexHandle, 3> copies;
        for (std::size_t i = 0; i < 3; ++i) {
            const glm::dvec3 p = soup.positions[t[i]];
            copies[i] = mesh.add_vertex(OmMesh::Point(p.x, p.y, p.z));
            sourceVertex.push_back(t[i]);
            ++report.duplicatedVertices;
        }
        const auto fh = mesh.add_face(copies[0], copies[1], copies[2]);
        SKYLIT_CHECK(fh.is_valid());
    }
    report.unreferencedVertices += static_cast<std::size_t>(std::count(omOfSource.begin(), omOfSource.end(), -1));
    return mesh;
}

namespace {

glm::dvec3 toGlm(const OmMesh::Point& p) {
    return {p[0], p[1], p[2]};
}

// Union-find over the few faces around one vertex.
int findRoot(std::vector<int>& parent, int i) {
    while (parent[static_cast<std::size_t>(i)] != i) {
        parent[static_cast<std::size_t>(i)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(i)])];
        i = parent[static_cast<std::size_t>(i)];
    }
    return i;
}

}  // namespace

TriangleMesh omToTriangleMesh(const OmMesh& mesh, double creaseAngleDeg, const std::vector<glm::dvec3>* vertexNormals,
                              MeshImportReport& report) {
    if (vertexNormals) SKYLIT_CHECK_EQ(vertexNormals->size(), mesh.n_vertices());
    std::vector<glm::dvec3> faceNormal(mesh.n_faces(), glm::dvec3(0.0));
    for (const auto f : mesh.faces()) {
        if (mesh.status(f).deleted()) continue;
        auto h = mesh.halfedge_handle(f);
        const glm::dvec3 a = toGlm(mesh.point(mesh.from_vertex_handle(h)));
        const glm::dvec3 b = toGlm(mesh.point(mesh.to_vertex_handle(h)));
        const glm::dvec3 c = toGlm(mesh.point(mesh.to_vertex_handle(mesh.next_halfedge_handle(h))));
        const glm::dvec3 n = glm::cross(b - a, c - a);
        const double len = glm::length(n);
        if (len > 0.0) faceNormal[static_cast<std::size_t>(f.idx())] = n / len;
    }
    // Crease test on cosines; at 180 deg nothing is a crease, at 0 every bent edge is.
    const double cosCrease = std::cos(creaseAngleDeg * std::numbers::pi / 180.0);
    std::vector<char> crease(mesh.n_edges(), 0);
    std::size_t creases = 0;
    for (const auto e : mesh.edges()) {
        if (mesh.status(e).deleted() || mesh.is_boundary(e)) continue;
        const auto f0 = mesh.face_handle(mesh.halfedge_handle(e, 0));
        const auto f1 = mesh.face_handle(mesh.halfedge_handle(e, 1));
        const double c = glm::dot(faceNormal[static_cast<std::size_t>(f0.idx())],
                                  faceNormal[static_cast<std::size_t>(f1.idx())]);
        if (c < cosCrease && creaseAngleDeg < 180.0) {
            crease[static_cast<std::size_t>(e.idx())] = 1;
            ++creases;
        }
    }

    TriangleMesh out;
    std::vector<std::uint32_t> cornerVertex(mesh.n_halfedges(), 0);
    std::vector<OpenMesh::HalfedgeHandle> around;
    std::vector<int> parent;
    std::vector<std::pair<int, int>> faceSlot;  // (face index, position in around), sorted
    std::vector<glm::dvec3> groupSum;
    std::vector<int> groupOut;
    for (const auto v : mesh.vertices()) {
        if (mesh.status(v).deleted()) continue;
        around.clear();
        for (auto h = mesh.cvoh_iter(v); h.is_valid(); ++h) {
            if (!mesh.is_boundary(*h)) around.push_back(*h);
        }
        if (around.empty()) continue;  // isolated vertex
        const std::size_t n = around.size();
        parent.resize(n);
        for (std::size_t i = 0; i < n; ++i) parent[i] = static_cast<int>(i);
        if (vertexNormals == nullptr) {
            // Join faces across each smooth edge around v. The faces on either side of
            // outgoing edge around[i] are face(around[i]) and face(opposite(around[i])),
            // the latter being the face of some around[j], found by binary search so that
            // a vertex of valence n costs O(n log n) (the centre of a fanned 200 000-gon).
            faceSlot.clear();
            for (std::size_t j = 0; j < n; ++j) {
                faceSlot.emplace_back(mesh.face_handle(around[j]).idx(), static_cast<int>(j));
            }
            std::sort(faceSlot.begin(), faceSlot.end());
            for (std::size_t i = 0; i < n; ++i) {
                const auto e = mesh.edge_handle(around[i]);
                if (mesh.is_boundary(e) || crease[static_cast<std::size_t>(e.idx())]) continue;
                const int other = mesh.face_handle(mesh.opposite_halfedge_handle(around[i])).idx();
                for (auto it = std::lower_bound(faceSlot.begin(), faceSlot.end(), std::make_pair(other, -1));
                     it != faceSlot.end() && it->first == other; ++it) {
                    parent[static_cast<std::size_t>(findRoot(parent, static_cast<int>(i)))] = findRoot(parent,
                                                                                                       it->second);
                }
            }
        }
        groupSum.assign(n, glm::dvec3(0.0));
        groupOut.assign(n, -1);
        const glm::dvec3 p = toGlm(mesh.point(v));
        for (std::size_t i = 0; i < n; ++i) {
            // Angle at v in face(around[i]) between its two edges out of v.
            const glm::dvec3 a = toGlm(mesh.point(mesh.to_vertex_handle(around[i]))) - p;
            const auto into = mesh.prev_halfedge_handle(around[i]);
            const glm::dvec3 b = toGlm(mesh.point(mesh.from_vertex_handle(into))) - p;
            const double angle = std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
            const int root = vertexNormals ? 0 : findRoot(parent, static_cast<int>(i));
            groupSum[static_cast<std::size_t>(root)] +=
                angle * faceNormal[static_cast<std::size_t>(mesh.face_handle(around[i]).idx())];
        }
        glm::dvec3 fileNormal(0.0);
        bool useFile = false;
        if (vertexNormals) {
            fileNormal = (*vertexNormals)[static_cast<std::size_t>(v.idx())];
            const double len = glm::length(fileNormal);
            useFile = std::isfinite(len) && len > 0.0;
            if (useFile) {
                fileNormal /= len;
            } else {
                ++report.normalsRepaired;
            }
        }
        for (std::size_t i = 0; i < n; ++i) {
            const int root = vertexNormals ? 0 : findRoot(parent, static_cast<int>(i));
            int& slot = groupOut[static_cast<std::size_t>(root)];
            if (slot < 0) {
                slot = static_cast<int>(out.positions.size());
                glm::dvec3 nrm = useFile ? fileNormal : groupSum[static_cast<std::size_t>(root)];
                const double len = glm::length(nrm);
                // Cannot be zero for non-degenerate faces unless they cancel exactly
                // (a fold); fall back to the first face's normal then.
                nrm = len > 0.0 ? nrm / len : faceNormal[static_cast<std::size_t>(mesh.face_handle(around[i]).idx())];
                out.positions.emplace_back(glm::vec3(p));
                out.normals.emplace_back(glm::vec3(nrm));
            }
            cornerVertex[static_cast<std::size_t>(mesh.prev_halfedge_handle(around[i]).idx())] =
                static_cast<std::uint32_t>(slot);
        }
    }
    out.indices.reserve(3 * mesh.n_faces());
    for (const auto f : mesh.faces()) {
        if (mesh.status(f).deleted()) continue;
        for (auto h = mesh.cfh_iter(f); h.is_valid(); ++h) {
            out.indices.push_back(cornerVertex[static_cast<std::size_t>(h->idx())]);
        }
    }
    report.creaseEdges = creases;
    report.verticesOut = out.positions.size();
    report.trianglesOut = out.triangleCount();
    return out;
}

}  // namespace detail
}  // namespace skylit::scene
