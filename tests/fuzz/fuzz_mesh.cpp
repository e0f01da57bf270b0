// libFuzzer entry point for the mesh loaders, built once per format with SKYLIT_FUZZ_MESH_EXT
// set to its extension (".obj", ".off", ".ply", ".stl"): the bytes go to loadMeshFromMemory
// under a name with that extension, so each target drives one format's checks, OpenMesh's
// reader, the repair and the normals. An InputError is the expected outcome for bad input;
// anything else (a crash, a sanitizer report, another exception, a SKYLIT_CHECK, a run past
// libFuzzer's -timeout or -rss_limit_mb) is a bug. A loaded mesh must also be renderable:
// every index in range, one unit normal per vertex.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "base/check.h"
#include "base/error.h"
#include "scene/mesh_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);
    try {
        const skylit::scene::TriangleMesh m = skylit::scene::loadMeshFromMemory(bytes, "fuzz" SKYLIT_FUZZ_MESH_EXT);
        SKYLIT_CHECK_EQ(m.normals.size(), m.positions.size());
        SKYLIT_CHECK_EQ(m.indices.size() % 3, 0u);
        for (const auto i : m.indices) SKYLIT_CHECK_LT(i, m.positions.size());
        for (const auto& n : m.normals) {
            const float len = std::sqrt(n.x * n.x + n.y * n.y + n.z * n.z);
            SKYLIT_CHECK_LT(std::fabs(len - 1.0f), 1e-3f);
        }
    } catch (const skylit::InputError&) {
    }
    return 0;
}
