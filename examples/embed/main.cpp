// The smallest embedding of skylit: a scene built in code (an airliner banking over Zurich
// airport on a June morning), one camera pose, one frame rendered into our own buffer and
// written to a PNG. Usage: embed_example [OUT.png]
#include <skylit/skylit.h>

#include <cstdio>
#include <filesystem>
#include <vector>

int main(int argc, char** argv) {
    const std::filesystem::path out = argc > 1 ? argv[1] : "frame.png";
    try {
        skylit::SceneSettings settings;
        settings.origin = {47.458, 8.548, 420.0};    // Zurich airport, metres above WGS84
        settings.time = {2024, 6, 21, 10, 30, 0.0};  // UTC: the sun high in the south-east
        settings.groundHeightM = 420.0;
        skylit::Scene scene(settings);

        skylit::Material paint;
        paint.red = 0.85f, paint.green = 0.86f, paint.blue = 0.9f;
        const auto model = std::filesystem::path(SKYLIT_MODELS_DIR) / "airliner.obj";
        const skylit::ObjectId jet = scene.addObject("jet", model, paint);

        // 1000 m above the ellipsoid, nose to the east-north-east, banking 20 degrees right.
        scene.setPose(jet, {{47.458, 8.548, 1000.0}, {0.35, 0.05, 1.2}});
        // The eye 80 m south of the jet and 10 m above it, looking north, slightly down.
        scene.setCamera({{47.458 - 80.0 / 111190.0, 8.548, 1010.0}, {0.0, -0.08, 0.0}}, 40.0);

        skylit::ViewerOptions options;
        options.width = 640;
        options.height = 360;
        skylit::Viewer viewer(options);
        const std::size_t stride = 4 * static_cast<std::size_t>(options.width);
        std::vector<std::uint8_t> rgba(stride * static_cast<std::size_t>(options.height));
        const skylit::FrameStats& s = viewer.render(scene, rgba, stride);
        skylit::writePng(out, options.width, options.height, rgba, stride);

        std::printf(
            "%s: %llu triangles binned, %llu pixels shaded, %.2f ms (tiles %.2f ms); sun %.1f deg "
            "up\n",
            out.string().c_str(), static_cast<unsigned long long>(s.trianglesBinned),
            static_cast<unsigned long long>(s.pixelsShaded), s.totalMs, s.tilesMs, scene.sunElevationDeg());
        return 0;
    } catch (const skylit::Error& e) {
        std::fprintf(stderr, "embed_example: %s\n", e.what());
        return 2;
    }
}
