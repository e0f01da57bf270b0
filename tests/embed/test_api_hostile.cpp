// The library's promise (include/skylit/skylit.h): it never aborts on user input. Hostile
// scene text, overrides, mesh files, recordings, times, poses and sizes go in through the
// API; each must come back as skylit::Error naming what was wrong, in this process (an
// abort, a stack overflow or a std::bad_alloc would end or fail the test), and the Scene
// and Viewer must stay usable afterwards.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>

#include "skylit/skylit.h"

namespace skylit {
namespace {

const std::filesystem::path kSource = SKYLIT_SOURCE_DIR;
const std::filesystem::path kAirliner = kSource / "models/airliner.obj";

std::filesystem::path tempFile(const std::string& name, const std::string& bytes) {
    const auto p = std::filesystem::temp_directory_path() /
                   ("skylit-api-hostile-" + std::to_string(::getpid()) + "-" + name);
    std::ofstream(p, std::ios::binary) << bytes;
    return p;
}

// Runs f and returns skylit::Error's message; fails the test when f returns, or throws
// anything else.
template <class F>
std::string errorOf(F&& f) {
    try {
        f();
    } catch (const Error& e) {
        return e.what();
    } catch (const std::exception& e) {
        ADD_FAILURE() << "threw a std::exception that is not skylit::Error: " << e.what();
        return "";
    }
    ADD_FAILURE() << "accepted";
    return "";
}

const std::string kMinimalScene =
    "[origin]\nlat_deg = 47.0\nlon_deg = 8.0\nheight_m = 450.0\n"
    "[time]\nstart_utc = 2024-06-21T08:00:00Z\n";

}  // namespace

TEST(EmbedHostile, SceneTextAndOverrides) {
    std::string deep = "a";
    for (int i = 0; i < 300'000; ++i) deep += ".a";
    EXPECT_NE(errorOf([&] { Scene::fromToml(deep + " = 1\n", "deep.toml", kSource); }).find("deep.toml:1"),
              std::string::npos);
    const std::string arrays = "x = " + std::string(200'000, '[') + std::string(200'000, ']') + "\n";
    EXPECT_NE(errorOf([&] { Scene::fromToml(arrays, "arrays.toml", kSource); }).find("arrays.toml:1"),
              std::string::npos);
    const auto cfg = kSource / "config/default.toml";
    EXPECT_NE(errorOf([&] { Scene::fromFile(cfg, {"objects.99999999999999999999.count=2"}); }).find("--set"),
              std::string::npos);
    EXPECT_NE(errorOf([&] { Scene::fromFile(cfg, {"output.frame_rate_hz=1e-10"}); }).find("--set"), std::string::npos);
    EXPECT_NE(errorOf([&] { Scene::fromFile(cfg, {"objects.0.count=100000000000"}); }).find("--set"),
              std::string::npos);
    EXPECT_NE(errorOf([&] { Scene::fromFile("/dev/zero"); }).find("/dev/zero"), std::string::npos);
}

TEST(EmbedHostile, MeshFiles) {
    Scene scene;
    const auto counts = tempFile("counts.off", "OFF\n3 1000000000 0\n0 0 0\n1 0 0\n0 1 0\n2000000000 0 1 2\n");
    EXPECT_NE(errorOf([&] { scene.addObject("a", counts); }).find(counts.filename().string()), std::string::npos);
    const auto corners = tempFile("corners.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n1000000000 0 1 2\n");
    EXPECT_NE(errorOf([&] { scene.addObject("b", corners); }).find(corners.filename().string()), std::string::npos);
    const auto ply = tempFile("huge.ply",
                              "ply\nformat ascii 1.0\nelement vertex 4000000000\nproperty float x\n"
                              "property float y\nproperty float z\nend_header\n0 0 0\n");
    EXPECT_NE(errorOf([&] { scene.addObject("c", ply); }).find(ply.filename().string()), std::string::npos);
    EXPECT_NE(errorOf([&] { scene.addObject("d", "/dev/zero"); }).find("/dev/zero"), std::string::npos);
    EXPECT_NE(errorOf([&] { scene.addObject("e", std::filesystem::temp_directory_path()); }), "");
    for (const auto& p : {counts, corners, ply}) std::filesystem::remove(p);
    // The scene is still usable.
    EXPECT_NO_THROW(scene.addObject("ok", kAirliner));
}

TEST(EmbedHostile, RecordingsInAScene) {
    const auto csv = tempFile("ball.csv",
                              "Time,Latitude Geodetic (deg),Longitude (deg),Altitude ASL (ft)\n"
                              "0,47,8,3000\n1,47,8.00001,3000\n9.99e9,47,8.00002,3000\n2,47,8.00003,3000\n");
    const std::string text = kMinimalScene + "[[objects]]\nname = \"r\"\nmodel = \"" + kAirliner.string() +
                             "\"\nmotion = { type = \"trajectory\", file = \"" + csv.string() +
                             "\", object = \"*\" }\n";
    // The row at 1e10 s is dropped and counted by the loader; the scene loads.
    EXPECT_NO_THROW(Scene::fromToml(text, "rec.toml", kSource));
    const std::string zero = kMinimalScene + "[[objects]]\nname = \"r\"\nmodel = \"" + kAirliner.string() +
                             "\"\nmotion = { type = \"trajectory\", file = \"/dev/zero\", object = \"*\" }\n";
    EXPECT_NE(errorOf([&] { Scene::fromToml(zero, "zero.toml", kSource); }).find("/dev/zero"), std::string::npos);
    std::filesystem::remove(csv);
}

TEST(EmbedHostile, TimesPosesAndSizes) {
    Scene scene;
    const ObjectId id = scene.addObject("a", kAirliner);
    const double inf = std::numeric_limits<double>::infinity(), nan = std::nan("");
    EXPECT_NE(errorOf([&] { scene.setTimeUtc(UtcTime{1800, 1, 1, 0, 0, 0.0}); }), "");
    EXPECT_NE(errorOf([&] { scene.setTimeUtc(UtcTime{2024, 6, 21, 12, 0, 1e300}); }), "");
    EXPECT_NE(errorOf([&] { scene.setTimeUtc(UtcTime{2024, 6, 21, 12, 0, nan}); }), "");
    EXPECT_NE(errorOf([&] { scene.setTimeUtc("99999999-01-01T00:00:00Z"); }), "");
    EXPECT_NE(errorOf([&] { scene.setTimeUtc(std::string(100'000, '9')); }), "");
    EXPECT_NE(errorOf([&] { scene.setPose(id, GeodeticPose{{nan, 8.0, 1000.0}, {}}); }), "");
    EXPECT_NE(errorOf([&] { scene.setPose(id, GeodeticPose{{47.0, 8.0, 1e308}, {}}); }), "");
    EXPECT_NE(errorOf([&] { scene.setPose(id, GeodeticPose{{47.0, 8.0, 1000.0}, {inf, 0, 0}}); }), "");
    EXPECT_NE(errorOf([&] { scene.setPose(id, EcefPose{1e300, 0, 0, {}}); }), "");
    EXPECT_NE(errorOf([&] { scene.setPose(id, EcefPose{6.4e6, 0, 0, {0, 0, 0, 0}}); }), "");
    EXPECT_NE(errorOf([&] { scene.setPose(ObjectId{999'999}, GeodeticPose{}); }), "");
    EXPECT_NE(errorOf([&] { scene.setCamera(GeodeticPose{{47.0, 8.0, 1000.0}, {}}, nan); }), "");
    EXPECT_NE(errorOf([&] { scene.setCamera(GeodeticPose{{47.0, 8.0, 1000.0}, {}}, 0.0); }), "");
    EXPECT_NE(errorOf([&] { scene.setCamera(GeodeticPose{{47.0, 8.0, 1000.0}, {}}, 180.0); }), "");
    ViewerOptions bad;
    bad.width = 1 << 30;
    EXPECT_NE(errorOf([&] { Viewer v(bad); }), "");
    bad.width = 0;
    EXPECT_NE(errorOf([&] { Viewer v(bad); }), "");
    ViewerOptions small;
    small.width = 64;
    small.height = 48;
    Viewer viewer(small);
    std::vector<std::uint8_t> tiny(10);
    EXPECT_NE(errorOf([&] { viewer.render(scene, tiny, 64 * 4); }), "");
    EXPECT_NE(errorOf([&] { viewer.render(scene, tiny, 1); }), "");
    // Still usable after every refusal.
    scene.setPose(id, GeodeticPose{{47.0, 8.0, 1000.0}, {}});
    EXPECT_NO_THROW(viewer.render(scene));
}

}  // namespace skylit
