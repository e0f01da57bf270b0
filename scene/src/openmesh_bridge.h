// Private to scene: the one OpenMesh mesh type scene works in, and the two conversions
// that every mesh path shares — a triangle soup into an OpenMesh mesh (dropping
// degenerate triangles, re-attaching non-manifold ones on copied vertices) and an OpenMesh
// mesh back into a renderable TriangleMesh (angle-weighted normals split at creases).
// mesh_io.cpp and lod.cpp both use it, so an imported mesh and its LOD levels get their
// normals one way. No public header includes this file.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <glm/vec3.hpp>

#include "scene/mesh.h"
#include "scene/mesh_io.h"

namespace skylit::scene::detail {

// Doubles, so that quadric decimation and normal sums do not lose float bits twice.
struct OmTraits : public OpenMesh::DefaultTraits {
    using Point = OpenMesh::Vec3d;
    using Normal = OpenMesh::Vec3d;
    VertexAttributes(OpenMesh::Attributes::Status);
    EdgeAttributes(OpenMesh::Attributes::Status);
    FaceAttributes(OpenMesh::Attributes::Status | OpenMesh::Attributes::Normal);
    HalfedgeAttributes(OpenMesh::Attributes::PrevHalfedge);
};
using OmMesh = OpenMesh::TriMesh_ArrayKernelT<OmTraits>;

// Triangles over shared positions, before any cleaning. Indices must be < positions.size()
// (callers check; a bad index here is a broken invariant).
struct TriangleSoup {
    std::vector<glm::dvec3> positions;
    std::vector<std::array<std::uint32_t, 3>> triangles;
};

// Welds vertices whose positions are bit-equal (crease splits, OBJ-style duplicates), so
// the soup has the topology the normals were split from.
TriangleSoup weldExactPositions(const TriangleMesh& mesh);

// Drops degenerate triangles and builds the OpenMesh mesh. A triangle OpenMesh refuses
// (it would make a complex edge or vertex, or its winding disagrees with a neighbour
// sharing the edge) is added on fresh copies of its three vertices. sourceVertex[i] is the
// soup index of OpenMesh vertex i. Counts go to report's degenerate*, nonManifold*,
// duplicatedVertices and unreferencedVertices fields (added to, not reset).
OmMesh buildOmMesh(const TriangleSoup& soup, MeshImportReport& report, std::vector<std::uint32_t>& sourceVertex);

// Converts to a TriangleMesh with angle-weighted normals, vertices split per fan of faces
// between crease edges (dihedral angle > creaseAngleDeg) or boundary edges. If
// vertexNormals is not null it holds one normal per OpenMesh vertex and no splitting is
// done: finite non-zero ones are normalised and used, the rest recomputed over all
// incident faces and counted in report.normalsRepaired. Sets creaseEdges, verticesOut and
// trianglesOut. Deleted elements are skipped.
TriangleMesh omToTriangleMesh(const OmMesh& mesh, double creaseAngleDeg, const std::vector<glm::dvec3>* vertexNormals,
                              MeshImportReport& report);

}  // namespace skylit::scene::detail
