// loadMesh against hostile files: counts in OFF and PLY headers and face records that claim
// more than the file holds or than docs/limits.md allows are located errors naming the
// limit, before anything is reserved; one huge polygon loads in O(n log n); paths that are
// not regular files are refused before they are read; and loads on several threads at
// once (OpenMesh's readers are process-wide objects with per-read state) give the same
// meshes as loads one after another. Each test is named after the failure it pins.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "base/error.h"
#include "scene/mesh.h"
#include "scene/mesh_io.h"

namespace skylit::scene {
namespace {

namespace fs = std::filesystem;

const fs::path kData = fs::path(SKYLIT_TEST_DATA) / "meshes";

fs::path tempDir() {
    const fs::path d = fs::temp_directory_path() / ("skylit_mesh_limits_" + std::to_string(::getpid()));
    fs::create_directories(d);
    return d;
}

fs::path writeFile(const std::string& name, const std::string& bytes) {
    const fs::path p = tempDir() / name;
    std::ofstream(p, std::ios::binary) << bytes;
    return p;
}

// The message of the InputError that loading `p` throws; fails the test when none is.
std::string errorOf(const fs::path& p) {
    try {
        loadMesh(p);
    } catch (const InputError& e) {
        return e.what();
    }
    ADD_FAILURE() << "no InputError for " << p;
    return {};
}

template <class T>
void put(std::string& s, T v) {
    char b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    s.append(b, sizeof(T));
}

const std::string kTriangleVertices = "0 0 0\n1 0 0\n0 1 0\n";

TEST(MeshLimits, OffFaceClaimingBillionsOfCornersIsALimitError) {
    // Was: std::bad_alloc (OpenMesh pushes one handle per claimed corner).
    const std::string msg = errorOf(
        writeFile("corners.off", "OFF\n3 1 0\n" + kTriangleVertices + "4000000000 0 1 2\n"));
    EXPECT_NE(msg.find("kMaxPolygonCorners"), std::string::npos) << msg;
    EXPECT_NE(msg.find(":6:"), std::string::npos) << msg;  // names the face's line
}

TEST(MeshLimits, OffFaceClaimingMoreCornersThanTheFileHoldsIsAnError) {
    // Below the limit, but 45 bytes cannot hold 900 000 indices.
    const std::string msg = errorOf(writeFile("corners2.off", "OFF\n3 1 0\n" + kTriangleVertices + "900000 0 1 2\n"));
    EXPECT_NE(msg.find("900000"), std::string::npos) << msg;
    EXPECT_NE(msg.find("left in the file"), std::string::npos) << msg;
}

TEST(MeshLimits, OffHeaderClaimingMoreFacesThanBytesIsAnError) {
    // Was: std::bad_alloc from OpenMesh's reserve of 2e9 faces.
    const std::string msg = errorOf(writeFile("faces.off", "OFF\n3 2000000000 0\n" + kTriangleVertices + "3 0 1 2\n"));
    EXPECT_NE(msg.find("kMaxMeshFaces"), std::string::npos) << msg;
    const std::string msg2 = errorOf(writeFile("faces2.off", "OFF\n3 1000 0\n" + kTriangleVertices + "3 0 1 2\n"));
    EXPECT_NE(msg2.find("left in the file"), std::string::npos) << msg2;
}

TEST(MeshLimits, OffBadTokenInAFaceIsALocatedError) {
    // OpenMesh's stream would fail here and repeat the last count for every later face.
    const std::string msg = errorOf(writeFile("badtok.off", "OFF\n3 2 0\n" + kTriangleVertices + "3 0 x 2\n3 0 1 2\n"));
    EXPECT_NE(msg.find(":6:"), std::string::npos) << msg;
}

TEST(MeshLimits, BinaryOffHeaderClaimingHugeCountsIsAnError) {
    std::string s = "OFF BINARY\n";
    put<std::uint32_t>(s, 3);
    put<std::uint32_t>(s, 3'000'000'000u);
    put<std::uint32_t>(s, 0);
    for (float f : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f}) put(s, f);
    put<std::uint32_t>(s, 3);
    for (std::uint32_t i : {0u, 1u, 2u}) put(s, i);
    const std::string msg = errorOf(writeFile("faces.bin.off", s));
    EXPECT_NE(msg.find("kMaxMeshFaces"), std::string::npos) << msg;
}

TEST(MeshLimits, PlyDeclaringFourBillionVerticesIsALimitError) {
    // Was: "internal error", exit 1.
    const std::string msg = errorOf(
        writeFile("verts.ply",
                  "ply\nformat ascii 1.0\nelement vertex 4000000000\nproperty float x\nproperty float y\n"
                  "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n" +
                      kTriangleVertices + "3 0 1 2\n"));
    EXPECT_NE(msg.find("kMaxMeshVertices"), std::string::npos) << msg;
    EXPECT_NE(msg.find(":3:"), std::string::npos) << msg;
}

TEST(MeshLimits, PlyFaceListClaimingMoreCornersThanTheFileHoldsIsAnError) {
    const std::string head =
        "element vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
        "element face 1\nproperty list int int vertex_indices\nend_header\n";
    const std::string msg = errorOf(
        writeFile("list.ply", "ply\nformat ascii 1.0\n" + head + kTriangleVertices + "4000000000 0 1 2\n"));
    EXPECT_NE(msg.find("kMaxPolygonCorners"), std::string::npos) << msg;

    std::string bin = "ply\nformat binary_little_endian 1.0\n" + head;
    for (float f : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f}) put(bin, f);
    put<std::uint32_t>(bin, 500'000);  // under the limit, over the bytes left
    for (std::int32_t i : {0, 1, 2}) put(bin, i);
    const std::string msg2 = errorOf(writeFile("list.bin.ply", bin));
    EXPECT_NE(msg2.find("left in the file"), std::string::npos) << msg2;
}

// The layout checks must pass what OpenMesh reads correctly: binary OFF, NOFF, and binary
// PLY of either byte order, each a tetrahedron.
TEST(MeshLimits, ValidBinaryAndNormalLayoutsStillLoad) {
    const float v[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    const int f[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
    std::string off = "OFF BINARY\n";
    for (std::uint32_t n : {4u, 4u, 0u}) put(off, n);
    for (const auto& p : v) {
        for (float x : p) put(off, x);
    }
    for (const auto& t : f) {
        put<std::uint32_t>(off, 3);
        for (int i : t) put(off, static_cast<std::uint32_t>(i));
    }
    EXPECT_EQ(loadMesh(writeFile("tetra.bin.off", off)).triangleCount(), 4u);

    std::string noff = "NOFF\n4 4 0\n";
    for (const auto& p : v) {
        for (float x : p) noff.append(std::to_string(x)).append(" ");
        noff.append("0 0 1\n");
    }
    for (const auto& t : f) {
        noff.append("3");
        for (int i : t) noff.append(" ").append(std::to_string(i));
        noff.append("\n");
    }
    EXPECT_EQ(loadMesh(writeFile("tetra.noff.off", noff)).triangleCount(), 4u);

    for (const bool big : {false, true}) {
        std::string ply = big ? "ply\nformat binary_big_endian 1.0\n" : "ply\nformat binary_little_endian 1.0\n";
        ply.append(
            "comment a tetrahedron\nelement vertex 4\nproperty float x\nproperty float y\n"
            "property float z\nelement face 4\nproperty list uchar int vertex_indices\n"
            "end_header\n");
        auto putBig = [&](auto x) {
            std::string b;
            put(b, x);
            if (big) std::reverse(b.begin(), b.end());
            ply.append(b);
        };
        for (const auto& p : v) {
            for (float x : p) putBig(x);
        }
        for (const auto& t : f) {
            ply.push_back(3);
            for (int i : t) putBig(static_cast<std::int32_t>(i));
        }
        const TriangleMesh m = loadMesh(writeFile(big ? "tetra.be.ply" : "tetra.le.ply", ply));
        EXPECT_EQ(m.triangleCount(), 4u) << (big ? "big endian" : "little endian");
        EXPECT_NEAR(signedVolume(m), 1.0 / 6.0, 1e-6);  // cubic units, float rounding
    }
}

TEST(MeshLimits, ObjPolygonWith200000CornersLoadsWhole) {
    // Was: did not finish in 20 s (a quadratic duplicate test in the scan, in OpenMesh's
    // importer, and in the face-around-vertex loop of the normal computation). Speed is not
    // asserted here: the hostile corpus (tests/app/test_hostile_corpus.cpp) holds the same
    // polygon to its 20 s limit; this test holds what the load gives.
    constexpr int n = 200'000;
    std::string s;
    s.reserve(static_cast<std::size_t>(n) * 40);
    for (int i = 0; i < n; ++i) {
        const double a = 2.0 * 3.141592653589793 * i / n;
        s.append("v ").append(std::to_string(std::cos(a))).append(" ");
        s.append(std::to_string(std::sin(a))).append(" 0\n");
    }
    s += "f";
    for (int i = 1; i <= n; ++i) s.append(" ").append(std::to_string(i));
    s += "\n";
    const fs::path p = writeFile("ring.obj", s);
    MeshImportReport r;
    const TriangleMesh m = loadMesh(p, {}, &r);
    EXPECT_EQ(r.verticesRead, static_cast<std::size_t>(n));
    EXPECT_EQ(r.facesRead, 1u);
    EXPECT_EQ(r.trianglesIn, static_cast<std::size_t>(n - 2));  // one fan
    EXPECT_EQ(m.triangleCount() + r.degenerateZeroArea, static_cast<std::size_t>(n - 2));
}

TEST(MeshLimits, ObjPolygonOverTheCornerLimitIsAnError) {
    std::string s = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf";
    s.reserve(2'000'050 * 3);
    for (std::size_t i = 0; i < 1'000'001; ++i) s += " 1";
    s += "\n";
    const std::string msg = errorOf(writeFile("toomany.obj", s));
    EXPECT_NE(msg.find("kMaxPolygonCorners"), std::string::npos) << msg;
}

TEST(MeshLimits, PathsThatAreNotRegularFilesAreRefused) {
    const fs::path dir = tempDir() / "folder.obj";
    fs::create_directories(dir);
    EXPECT_NE(errorOf(dir).find("not a regular file"), std::string::npos);
    const fs::path link = tempDir() / "zero.obj";
    fs::remove(link);
    fs::create_symlink("/dev/zero", link);
    EXPECT_NE(errorOf(link).find("not a regular file"), std::string::npos);
    const fs::path fifo = tempDir() / "fifo.off";
    fs::remove(fifo);
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    EXPECT_NE(errorOf(fifo).find("not a regular file"), std::string::npos);
}

// The OFF reader keeps the header's flags (normals: NOFF) in the reader object between
// its header check and its read; two loads at once could read one file with the other's
// layout. Each thread loads both kinds many times and must always get what a lone load gets.
TEST(MeshLimits, LoadsOnSeveralThreadsAtOnceGiveTheSameMeshes) {
    const fs::path noff = writeFile("tri.noff.off", "NOFF\n3 1 0\n0 0 0 0 0 1\n1 0 0 0 0 1\n0 1 0 0 0 1\n3 0 1 2\n");
    const std::vector<fs::path> files = {kData / "cube.off", noff, kData / "cube.ply", kData / "cube.obj",
                                         kData / "cube.stl"};
    std::vector<TriangleMesh> expected;
    for (const auto& f : files) expected.push_back(loadMesh(f));
    std::vector<int> mismatches(8, 0);
    std::vector<std::thread> threads;
    for (std::size_t t = 0; t < mismatches.size(); ++t) {
        threads.emplace_back([&, t] {
            for (int k = 0; k < 40; ++k) {
                const std::size_t i = (t + static_cast<std::size_t>(k)) % files.size();
                try {
                    const TriangleMesh m = loadMesh(files[i]);
                    if (m.positions != expected[i].positions || m.indices != expected[i].indices) {
                        ++mismatches[t];
                    }
                } catch (const std::exception&) {
                    ++mismatches[t];
                }
            }
        });
    }
    for (auto& th : threads) th.join();
    for (std::size_t t = 0; t < mismatches.size(); ++t) EXPECT_EQ(mismatches[t], 0) << "thread " << t;
}

}  // namespace
}  // namespace skylit::scene
