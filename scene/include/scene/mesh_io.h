// Mesh files in and out of scene. loadMesh reads OBJ, OFF, PLY (ASCII or binary) and STL
// (ASCII or binary) through OpenMesh, then repairs what a renderer cannot take: polygons
// are triangulated, degenerate triangles dropped, faces that would make an edge or vertex
// non-manifold re-attached on duplicated vertices, and normals computed (or repaired) and
// split at creases, so that the result is a TriangleMesh (mesh.h) with one normal per
// vertex. Everything it changed is counted in a MeshImportReport. What it refuses — a
// missing, unreadable or empty file, a path that is not a regular file, a NaN or infinite
// coordinate, a count over its limit in docs/limits.md or over what the file can hold — is
// an InputError that names the file (and the line, for text formats). Time and memory are
// O(n log n) in the file's size for any input. Safe to call from several threads at once:
// OpenMesh's reader and writer objects are process-wide, so skylit serialises its calls
// into them behind one mutex (the rest of a load runs in parallel). OpenMesh stays behind
// this header.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

#include "scene/mesh.h"

namespace skylit::scene {

struct MeshImportOptions {
    // An edge whose two faces' normals differ by more than this is a crease: the vertices
    // along it are split so each side keeps its own normal (wing trailing edges, fin
    // roots, box corners). Degrees, in [0, 180]; 180 smooths everything, 0 makes every
    // face flat. 35 keeps a UV sphere of >= 12 slices smooth and a cube's edges hard.
    double creaseAngleDeg = 35.0;
    // Use per-vertex normals supplied by the file (OBJ vn, OFF NOFF, PLY nx/ny/nz) where
    // they are finite and non-zero; the rest are recomputed (and counted). STL facet
    // normals are never used: they are per face, and the face geometry says the same.
    bool useFileNormals = true;
};

// What loadMesh read and what it had to change. Counts are of triangles after polygon
// triangulation unless the name says faces.
struct MeshImportReport {
    std::size_t verticesRead = 0;          // vertex records in the file
    std::size_t facesRead = 0;             // face records (polygons) in the file
    std::size_t trianglesIn = 0;           // after fan triangulation, before any removal
    std::size_t degenerateRepeated = 0;    // removed: a vertex index repeated
    std::size_t degenerateZeroArea = 0;    // removed: area zero to float precision
    std::size_t nonManifoldTriangles = 0;  // OpenMesh refused them; re-added on copies
    std::size_t duplicatedVertices = 0;    // copies made for those triangles
    std::size_t unreferencedVertices = 0;  // read but used by no face; dropped
    bool fileNormalsUsed = false;          // per-vertex file normals were taken
    // File normals were present but per corner (OBJ f v//vn giving one vertex several
    // normals), which OpenMesh folds into one; they were dropped and all recomputed.
    bool fileNormalsPerCornerIgnored = false;
    std::size_t normalsRepaired = 0;  // file normals zero-length or NaN, recomputed
    std::size_t creaseEdges = 0;      // edges sharper than creaseAngleDeg
    std::size_t verticesOut = 0;      // after crease splitting
    std::size_t trianglesOut = 0;
};

// Reads a mesh file; the format is chosen by extension (.obj .off .ply .stl, any case).
// Positions are kept in the file's units and axes, rounded once to float. Normals: the
// angle-weighted mean of the incident face normals (Thürmer & Wüthrich 1998; independent
// of how a surface is tessellated), per crease-bounded fan of faces around each vertex,
// unit length to float rounding; or the file's own, normalised. Polygons are fanned from
// their first corner (exact for convex, planar polygons). A triangle is degenerate when
// an index repeats or its height is below 2^-23 of its longest edge (zero at float
// precision). Throws InputError for a missing, unreadable, empty, unparsable or face-less
// file, an unknown extension, a face index out of range, or a non-finite coordinate.
TriangleMesh loadMesh(const std::filesystem::path& file, const MeshImportOptions& options = {},
                      MeshImportReport* report = nullptr);

// The same for a file's bytes in memory: `name` gives the format by its extension and names
// the input in messages. (OpenMesh reads from a path, so the bytes go through a private
// temporary file.)
TriangleMesh loadMeshFromMemory(std::string_view bytes, const std::string& name, const MeshImportOptions& options = {},
                                MeshImportReport* report = nullptr);

// Writes a mesh; the format is chosen by extension. OBJ carries the split normals exactly
// (positions welded where equal, one vn per vertex, f v//vn), written with 9 significant
// digits so that every float reads back bit-exact. OFF (ASCII), PLY (binary) and STL
// (binary) go through OpenMesh and carry positions and topology only (welded where
// positions are equal, so loadMesh finds the creases again). Throws InputError if the
// file cannot be written or the extension is not one of these.
void saveMesh(const TriangleMesh& mesh, const std::filesystem::path& file);

// Recomputes normals of a mesh in place: vertices with exactly equal positions are
// welded, then normals are computed and split at creaseAngleDeg exactly as loadMesh does.
// Used by the model generator and the LOD builder so every mesh in the project gets its
// normals one way. Degenerate triangles are dropped (counted in report if given).
TriangleMesh weldAndComputeNormals(const TriangleMesh& mesh, double creaseAngleDeg = 35.0,
                                   MeshImportReport* report = nullptr);

// Signed volume enclosed by a triangle mesh, in cubed mesh units: positive when the
// triangles wind counter-clockwise seen from outside. Exact (double sums) for a closed
// mesh; for an open one it depends on the origin and only its sign is a hint.
double signedVolume(const TriangleMesh& mesh);

// Number of edges (pairs of equal positions) used by exactly one triangle: zero for a
// closed, welded-equivalent surface even when its vertices are split at creases.
std::size_t countBoundaryEdges(const TriangleMesh& mesh);

}  // namespace skylit::scene
