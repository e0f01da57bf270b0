// The triangle mesh that scene hands to render: plain arrays, no OpenMesh types.
// Positions are in the object frame in metres (or model units for bench meshes); normals
// are unit vectors per vertex; indices are three per triangle, counter-clockwise seen
// from the front. Vertices are split wherever a normal is discontinuous (crease edges),
// so every vertex has exactly one normal. A mesh's id names its contents for the caches
// that outlive a frame (render's bounding spheres, the GL backend's buffers, the governor's
// LOD chains): unlike its address, an id is never reused in the process.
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
    // 0: none, and then every cache takes the mesh afresh each frame (right, only slower).
    // Otherwise from assignMeshId, unique in the process, and a promise that the arrays
    // above stay as they are while the id does: a copy keeps the id (its arrays are equal),
    // and whoever changes a mesh's arrays after drawing it must assign it a new id.
    std::uint64_t id = 0;

    std::size_t triangleCount() const { return indices.size() / 3; }
    std::size_t vertexCount() const { return positions.size(); }
};

// Gives `mesh` the next id of one process-wide atomic counter and returns it: never 0, never
// handed out twice in the process (across Scenes, Worlds and threads; 2^64 ids do not run
// out). Safe to call from any thread. Call it where a mesh is made for drawing, and again
// after changing a mesh that has been drawn.
std::uint64_t assignMeshId(TriangleMesh& mesh);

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
