// The benchmark scenes of docs/bench-scenes.md, built exactly as specified there so
// that another renderer (OpenGL on llvmpipe, say) can rebuild them with the same pixel
// coverage: a grid of A x B instances of one mesh, each spinning about its own seeded
// axis, seen by a camera whose distance frames the grid, lit by one white light.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "render/types.h"
#include "scene/mesh.h"

namespace skylit::app {

// docs/bench-scenes.md's rand(seed, i, k): splitmix64 of a hashed triple, as a double in [0,1).
double benchRand(std::uint64_t seed, std::uint64_t i, std::uint64_t k);

// HSV (h, s, v in [0,1]) to linear RGB, the standard hexcone model.
glm::vec3 hsvToRgb(double h, double s, double v);

// The (stacks, slices) for a target triangle count in docs/bench-scenes.md's table (16, 160,
// 1600, 16000, 160000, 1600000); false if the target is not in the table.
bool sphereForTarget(int target, int& stacks, int& slices);

struct BenchInstance {
    glm::dvec3 centre;
    glm::dvec3 axis;  // unit
    double startAngleRad;
    glm::vec3 colour;
};

struct BenchScene {
    int columns = 1, rows = 1;
    std::vector<BenchInstance> instances;
    double eyeDistance = 0;  // D: the eye is at (0, 0, D) looking at the origin
    double nearM = 0, farM = 0;
    double verticalFovRad = 0;
};

// The grid and camera for A columns x B rows at an output of width x height.
BenchScene makeBenchScene(int columns, int rows, int width, int height);

// The render frame for frame index f (model matrix T(centre) R(axis, start + f degrees)),
// camera-relative to the eye, with the light L = normalize(-1, 1, 2) and the material of
// docs/bench-scenes.md, every item in `mode`.
render::FrameDesc makeBenchFrame(const BenchScene& scene, const scene::TriangleMesh& mesh, int frame,
                                 render::ShadingMode mode);

}  // namespace skylit::app
