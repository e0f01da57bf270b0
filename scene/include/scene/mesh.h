// The triangle mesh that scene hands to render: plain arrays, no OpenMesh types.
// Positions are in the object frame in metres (or model units for bench meshes); normals
// are unit vectors per vertex; indices are three per triangle, counter-clockwise seen
// from the front. Vertices are split wherever a normal is discontinuous (crease edges),
// so every vertex has exactly one normal.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

namespace skylit::scene {

struct TriangleMesh {
    std::string name;
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;
    std::vector<std::uint32_t> indices;

    std::size_t triangleCount() const { return indices.size() / 3; }
    std::size_t vertexCount() const { return positions.size(); }
};

// The UV sphere of docs/bench-scenes.md, radius 1, exactly as specified there: a north pole
// vertex (0,1,0), rings i = 1..S-1 at theta = pi*i/S with L vertices at phi = 2*pi*j/L,
// position (sin t cos p, cos t, -sin t sin p), a south pole; normals equal positions;
// 2*L*(S-1) triangles. Domain: stacks >= 2, slices >= 3 (throws InputError otherwise).
// Vertex positions are exact to float rounding (computed in double, rounded once).
TriangleMesh makeUvSphere(int stacks, int slices);

// Centres a mesh on its bounding-box centre and scales it to bounding radius 1 (the
// largest vertex distance from that centre), as docs/bench-scenes.md asks of --mesh files.
// Normals are unchanged (uniform scale). A mesh with all vertices equal is left as is.
void normalizeToUnitRadius(TriangleMesh& mesh);

}  // namespace skylit::scene
