// Construction of the docs/bench-scenes.md grid, camera, light and material.
#include "app/bench_scene.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

namespace skylit::app {

double benchRand(std::uint64_t seed, std::uint64_t i, std::uint64_t k) {
    std::uint64_t x = seed * 0x9E3779B97F4A7C15ull ^ i * 0xD1B54A32D192ED03ull ^ k * 0x8CB92BA72F3D8DD7ull;
    x += 0x9E3779B97F4A7C15ull;
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
    x ^= x >> 31;
    return static_cast<double>(x >> 11) * 0x1.0p-53;
}

glm::vec3 hsvToRgb(double h, double s, double v) {
    const double hh = (h - std::floor(h)) * 6.0;
    const int sector = static_cast<int>(hh) % 6;
    const double f = hh - std::floor(hh);
    const double p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
    double r = v, g = t, b = p;
    // Kept from the formatter: one row per sector.
    // clang-format off
    switch (sector) {
        case 0: r = v; g = t; b = p; break;
        case 1: r = q; g = v; b = p; break;
        case 2: r = p; g = v; b = t; break;
        case 3: r = p; g = q; b = v; break;
        case 4: r = t; g = p; b = v; break;
        default: r = v; g = p; b = q; break;
    }
    // clang-format on
    return {static_cast<float>(r), static_cast<float>(g), static_cast<float>(b)};
}

bool sphereForTarget(int target, int& stacks, int& slices) {
    struct Row {
        int target, s, l;
    };
    static constexpr Row rows[] = {{16, 3, 4},       {160, 6, 16},       {1600, 21, 40},
                                   {16000, 64, 127}, {160000, 201, 400}, {1600000, 633, 1266}};
    for (const Row& r : rows) {
        if (r.target == target) {
            stacks = r.s;
            slices = r.l;
            return true;
        }
    }
    return false;
}

BenchScene makeBenchScene(int columns, int rows, int width, int height) {
    BenchScene s;
    s.columns = columns;
    s.rows = rows;
    const double tan20 = std::tan(20.0 * std::numbers::pi / 180.0);
    const double aspect = static_cast<double>(width) / height;
    s.eyeDistance = std::max(0.5 * 2.2 * rows / tan20, 0.5 * 2.2 * columns / (tan20 * aspect)) + 0.5;
    s.nearM = std::max(0.05, s.eyeDistance - 2.0);
    s.farM = s.eyeDistance + 2.0;
    s.verticalFovRad = 40.0 * std::numbers::pi / 180.0;
    for (int r = 0; r < rows; ++r) {
        for (int c = 0; c < columns; ++c) {
            const auto i = static_cast<std::uint64_t>(r * columns + c);
            double u[5];
            for (int k = 0; k < 5; ++k) u[k] = benchRand(1, i, static_cast<std::uint64_t>(k));
            BenchInstance inst;
            inst.centre = {(c - (columns - 1) / 2.0) * 2.2, ((rows - 1) / 2.0 - r) * 2.2, 0.0};
            inst.axis = glm::normalize(glm::dvec3(2 * u[0] - 1, 2 * u[1] - 1, 2 * u[2] - 1));
            inst.startAngleRad = 2.0 * std::numbers::pi * u[3];
            inst.colour = hsvToRgb(u[4], 0.55, 0.9);
            s.instances.push_back(inst);
        }
    }
    return s;
}

render::FrameDesc makeBenchFrame(const BenchScene& scene, const scene::TriangleMesh& mesh, int frame,
                                 render::ShadingMode mode) {
    render::FrameDesc f;
    f.camera.verticalFovRad = static_cast<float>(scene.verticalFovRad);
    f.camera.nearM = static_cast<float>(scene.nearM);
    f.camera.viewFromRender = glm::mat3(1.0f);
    f.lights.push_back({glm::normalize(glm::vec3(-1.0f, 1.0f, 2.0f)), glm::vec3(1.0f), 1.0f});
    f.ambient = 1.0f;
    f.clearColour = {0.05f, 0.06f, 0.09f};
    const glm::dvec3 eye(0.0, 0.0, scene.eyeDistance);
    for (std::size_t i = 0; i < scene.instances.size(); ++i) {
        const BenchInstance& inst = scene.instances[i];
        const double angle = inst.startAngleRad + frame * std::numbers::pi / 180.0;
        // Composed in double, then rounded once: the camera-relative conversion.
        const glm::dmat4 m = glm::rotate(glm::translate(glm::dmat4(1.0), inst.centre - eye), angle, inst.axis);
        render::DrawItem item;
        item.mesh = &mesh;
        item.renderFromObject = glm::mat4(m);
        item.material.colour = inst.colour;
        item.material.ambient = 0.1f;
        item.material.diffuse = 0.7f;
        item.material.specular = 0.6f;
        item.material.shininess = 32.0f;
        item.mode = mode;
        item.id = static_cast<std::uint32_t>(i);
        f.items.push_back(item);
    }
    return f;
}

}  // namespace skylit::app
