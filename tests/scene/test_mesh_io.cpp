// loadMesh and saveMesh: each format reads the same cube, round-trips through every writer,
// creases split where they should and nowhere else, and each kind of bad input is either
// repaired and counted (degenerate faces, complex edges, bad file normals) or refused with
// an InputError that names the file (and line, for text) and what was expected.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>

#include <glm/geometric.hpp>

#include "base/error.h"
#include "scene/mesh.h"
#include "scene/mesh_io.h"

namespace skylit::scene {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const fs::path kData = fs::path(SKYLIT_TEST_DATA) / "meshes";

fs::path tempDir() {
    const fs::path d = fs::temp_directory_path() /
                       ("skylit_mesh_io_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
    fs::create_directories(d);
    return d;
}

// Flat unit-cube checks: 12 triangles, 24 vertices (4 per face, one normal each), every
// normal an axis direction pointing out of the cube, volume 1.
void expectFlatUnitCube(const TriangleMesh& m, const std::string& what) {
    SCOPED_TRACE(what);
    ASSERT_EQ(m.triangleCount(), 12u);
    EXPECT_EQ(m.vertexCount(), 24u);
    ASSERT_EQ(m.normals.size(), m.positions.size());
    for (std::size_t i = 0; i < m.vertexCount(); ++i) {
        const glm::vec3 n = m.normals[i];
        const glm::vec3 p = m.positions[i] - glm::vec3(0.5f);
        EXPECT_NEAR(glm::length(n), 1.0f, 1e-6f);
        // Flat: exactly one component is +-1, and it points the way the vertex is offset.
        int axis = 0;
        for (int k = 1; k < 3; ++k) {
            if (std::fabs(n[k]) > std::fabs(n[axis])) axis = k;
        }
        EXPECT_NEAR(std::fabs(n[axis]), 1.0f, 1e-6f) << "vertex " << i;
        EXPECT_GT(n[axis] * p[axis], 0.0f) << "vertex " << i;
    }
    EXPECT_NEAR(signedVolume(m), 1.0, 1e-6);  // cubic metres, float rounding
    EXPECT_EQ(countBoundaryEdges(m), 0u);
}

TEST(LoadMesh, EveryFormatReadsTheSameCube) {
    for (const char* name : {"cube.obj", "cube.off", "cube.ply", "cube.stl"}) {
        MeshImportReport r;
        const TriangleMesh m = loadMesh(kData / name, {}, &r);
        expectFlatUnitCube(m, name);
        EXPECT_EQ(r.verticesRead, 8u) << name;  // OpenMesh welds STL corners
        EXPECT_EQ(r.creaseEdges, 12u) << name;  // the diagonals of the faces are not creases
        EXPECT_EQ(r.degenerateRepeated + r.degenerateZeroArea, 0u) << name;
        EXPECT_EQ(r.nonManifoldTriangles, 0u) << name;
        EXPECT_EQ(m.name, "cube");
    }
}

TEST(LoadMesh, QuadsAreTriangulatedAndCounted) {
    MeshImportReport r;
    loadMesh(kData / "cube.obj", {}, &r);
    EXPECT_EQ(r.facesRead, 6u);
    EXPECT_EQ(r.trianglesIn, 12u);
    EXPECT_EQ(r.trianglesOut, 12u);
}

TEST(SaveMesh, EveryFormatRoundTrips) {
    const TriangleMesh cube = loadMesh(kData / "cube.obj");
    const TriangleMesh sphere = weldAndComputeNormals(makeUvSphere(12, 24), 40.0);
    for (const char* ext : {".obj", ".off", ".ply", ".stl"}) {
        for (const TriangleMesh* original : {&cube, &sphere}) {
            const fs::path file = tempDir() / ("roundtrip" + std::string(ext));
            saveMesh(*original, file);
            MeshImportOptions o;
            o.creaseAngleDeg = 40.0;
            const TriangleMesh back = loadMesh(file, o);
            SCOPED_TRACE(std::string(ext) + " " + std::to_string(original->triangleCount()));
            ASSERT_EQ(back.triangleCount(), original->triangleCount());
            EXPECT_EQ(back.vertexCount(), original->vertexCount());
            // Same set of (position, normal) vertices, to float rounding in the normal
            // (positions are written exactly; normals are recomputed by some formats).
            std::multiset<std::array<float, 3>> a, b;
            for (const auto& p : original->positions) a.insert({p.x, p.y, p.z});
            for (const auto& p : back.positions) b.insert({p.x, p.y, p.z});
            EXPECT_EQ(a, b);
            EXPECT_NEAR(signedVolume(back), signedVolume(*original), 1e-6);
            for (std::size_t t = 0; t < back.indices.size(); ++t) {
                // The same corner has the same normal: find it by position in the original.
                const glm::vec3 p = back.positions[back.indices[t]];
                const glm::vec3 n = back.normals[back.indices[t]];
                bool found = false;
                for (std::size_t i = 0; i < original->vertexCount() && !found; ++i) {
                    found = original->positions[i] == p && glm::length(original->normals[i] - n) < 1e-5f;
                }
                EXPECT_TRUE(found) << "corner " << t;
            }
        }
    }
}

TEST(Creases, SphereWithFortyDegreeCreaseStaysSmooth) {
    // 21x40: neighbouring faces differ by at most 360/40 = 9 deg, far below 40.
    const TriangleMesh raw = makeUvSphere(21, 40);
    MeshImportReport r;
    const TriangleMesh m = weldAndComputeNormals(raw, 40.0, &r);
    EXPECT_EQ(r.creaseEdges, 0u);
    EXPECT_EQ(m.vertexCount(), raw.vertexCount());
    EXPECT_EQ(m.triangleCount(), raw.triangleCount());
    // Angle-weighted normals of a sphere are close to radial: within 1 deg here.
    for (std::size_t i = 0; i < m.vertexCount(); ++i) {
        EXPECT_GT(glm::dot(m.normals[i], glm::normalize(m.positions[i])), std::cos(1.0 * M_PI / 180.0))
            << "vertex " << i;
    }
}

TEST(Creases, ZeroAngleMakesEveryFaceFlatAndStraightAngleSmoothsTheCube) {
    const TriangleMesh raw = makeUvSphere(6, 8);
    MeshImportReport r;
    const TriangleMesh flat = weldAndComputeNormals(raw, 0.0, &r);
    EXPECT_EQ(flat.vertexCount(), 3 * raw.triangleCount());

    MeshImportOptions smooth;
    smooth.creaseAngleDeg = 180.0;
    const TriangleMesh cube = loadMesh(kData / "cube.obj", smooth, &r);
    EXPECT_EQ(cube.vertexCount(), 8u);
    EXPECT_EQ(r.creaseEdges, 0u);
    for (std::size_t i = 0; i < cube.vertexCount(); ++i) {
        // Each corner's normal is the mean of its three faces: along the diagonal.
        const glm::vec3 diag = glm::normalize(cube.positions[i] - glm::vec3(0.5f));
        EXPECT_GT(glm::dot(cube.normals[i], diag), 0.99999f);
    }
}

TEST(LoadMesh, DegenerateFacesAreRemovedAndCounted) {
    MeshImportReport r;
    const TriangleMesh m = loadMesh(kData / "degenerate.obj", {}, &r);
    // OpenMesh's own importer drops the repeated-index faces before we see its mesh; the
    // counts come from the faces as the reader handed them over.
    EXPECT_EQ(r.facesRead, 6u);
    EXPECT_EQ(r.degenerateRepeated, 2u);
    EXPECT_EQ(r.degenerateZeroArea, 2u);
    EXPECT_EQ(r.unreferencedVertices, 2u);  // (2,0,0) and the copy of (0,0,0)
    EXPECT_EQ(m.triangleCount(), 2u);
    EXPECT_EQ(m.vertexCount(), 4u);
    for (const auto& n : m.normals) EXPECT_EQ(n, glm::vec3(0.0f, 0.0f, 1.0f));
}

TEST(LoadMesh, ComplexEdgeIsKeptOnDuplicatedVertices) {
    MeshImportReport r;
    const TriangleMesh m = loadMesh(kData / "nonmanifold.obj", {}, &r);
    EXPECT_EQ(m.triangleCount(), 3u);
    EXPECT_EQ(r.nonManifoldTriangles, 1u);
    EXPECT_EQ(r.duplicatedVertices, 3u);
    // Triangle 3 stands at 90 deg to the others; its own vertices carry its own normal.
    EXPECT_EQ(m.vertexCount(), 4u + 3u);
}

TEST(LoadMesh, BadFileNormalsAreRecomputedAndCounted) {
    MeshImportReport r;
    const TriangleMesh m = loadMesh(kData / "bad_normals.obj", {}, &r);
    EXPECT_TRUE(r.fileNormalsUsed);
    EXPECT_EQ(r.normalsRepaired, 2u);
    ASSERT_EQ(m.vertexCount(), 4u);
    for (const auto& n : m.normals) {
        EXPECT_NEAR(n.z, 1.0f, 1e-6f);  // the file's (0,0,2) normalised, or recomputed
    }
}

TEST(LoadMesh, PerCornerObjNormalsAreRecomputedWithCreases) {
    // A cube written with one vn per corner (f v//vn): OpenMesh keeps one normal per
    // vertex, so the file's normals cannot be used as written; creases recover them.
    const fs::path file = tempDir() / "cube_vn.obj";
    saveMesh(loadMesh(kData / "cube.obj"), file);
    MeshImportReport r;
    const TriangleMesh m = loadMesh(file, {}, &r);
    EXPECT_TRUE(r.fileNormalsPerCornerIgnored);
    EXPECT_FALSE(r.fileNormalsUsed);
    expectFlatUnitCube(m, "per-corner vn");
}

void expectInputError(const fs::path& file, long line, const std::string& says) {
    try {
        loadMesh(file);
        ADD_FAILURE() << file << " loaded";
    } catch (const InputError& e) {
        EXPECT_EQ(e.file(), file.string());
        EXPECT_THAT(e.what(), HasSubstr(file.string()));
        EXPECT_EQ(e.line(), line) << e.what();
        EXPECT_THAT(e.what(), HasSubstr(says));
    }
}

TEST(LoadMesh, NonFiniteCoordinatesAreRejectedWithFileAndLine) {
    expectInputError(kData / "nan_vertex.obj", 4, "'nan' is not a finite float");
    expectInputError(kData / "inf_vertex.off", 5, "'inf' is not a finite float");
    expectInputError(kData / "nan_vertex.ply", 11, "'NaN' is not a finite float");
    expectInputError(kData / "overflow_vertex.stl", 5, "'1e39' is not a finite float");
}

TEST(LoadMesh, NonFiniteCoordinateInBinaryFileNamesTheVertex) {
    // Binary STL: 80-byte header, count, then per facet a normal, 3 vertices, 2 bytes.
    const fs::path file = tempDir() / "nan_binary.stl";
    {
        std::ofstream out(file, std::ios::binary);
        const std::string header(80, ' ');
        out.write(header.data(), 80);
        const std::uint32_t count = 1;
        out.write(reinterpret_cast<const char*>(&count), 4);
        const float facet[12] = {0, 0, 1, 0, 0, 0, 1, 0, 0, 0, NAN, 0};
        out.write(reinterpret_cast<const char*>(facet), sizeof facet);
        const std::uint16_t attr = 0;
        out.write(reinterpret_cast<const char*>(&attr), 2);
    }
    try {
        loadMesh(file);
        ADD_FAILURE() << "loaded";
    } catch (const InputError& e) {
        EXPECT_EQ(e.file(), file.string());
        EXPECT_THAT(e.what(), HasSubstr("non-finite coordinate"));
    }
}

TEST(LoadMesh, MissingEmptyOrFacelessFilesSayWhatWasExpected) {
    expectInputError(kData / "does_not_exist.obj", 0, "does not exist; expected a mesh file");
    expectInputError(kData / "empty.obj", 0, "is empty; expected a mesh file");
    expectInputError(kData / "no_faces.obj", 0, "no faces; expected a polygon or triangle mesh");
    expectInputError(kData / "README.md", 0, "unsupported extension '.md'");
    expectInputError(kData, 0, "unsupported extension ''");
}

TEST(LoadMesh, VerticesOpenMeshSkipsSilentlyAreAnError) {
    // OpenMesh 9's OFF reader returns success with no vertices when a comment follows the
    // header; the layout check refuses the comment where the counts should be, with its line.
    expectInputError(kData / "off_comment.off", 2, "the vertex count '#' is not an unsigned integer");
}

TEST(LoadMesh, FaceIndexOutOfRangeIsAnError) {
    const fs::path file = tempDir() / "out_of_range.off";
    std::ofstream(file) << "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n";
    expectInputError(file, 6, "refers to a vertex that does not exist");
}

}  // namespace
}  // namespace skylit::scene
