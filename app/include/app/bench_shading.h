// `skylit bench shading`: the paper's Table 1 reproduced on the scenes of docs/bench-scenes.md,
// with what the paper never gave, the error of each mode against per-pixel Phong on the
// same geometry (and, for spheres, against the exact analytic sphere), all in one run.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "render/light_texture.h"
#include "render/types.h"

namespace skylit::app {

struct ShadingBenchOptions {
    std::vector<int> spheres;                // target triangle counts (docs/bench-scenes.md)
    std::vector<std::string> meshes;         // --mesh files, each normalised to radius 1
    std::vector<std::pair<int, int>> grids;  // A x B grids of the 1600-triangle sphere
    std::vector<std::pair<int, int>> sizes;  // W x H
    std::vector<render::ShadingMode> modes;
    int frames = 20;
    int warmup = 3;
    int threads = 0;
    render::Interp interp = render::Interp::Affine;
    render::LightTextureDesc texture;
    std::filesystem::path out = "out/bench-shading";
    bool quick = false;
    bool textureStudy = true;  // the layout x format comparison table
    // Also time every row with the GL backend (app/gl_backend.h) in a hidden window, on
    // whatever OpenGL is present (Mesa llvmpipe without a GPU), and report GL beside the
    // software renderer in shading.md: ms, the ratio, and the GL image's PSNR against the
    // software one. Needs a display (xvfb-run); InputError without one.
    bool gl = false;
};

// Fills unset lists with the full (or --quick) defaults.
void applyShadingBenchDefaults(ShadingBenchOptions& o);

// Runs the bench, writes DIR/shading.csv, DIR/shading.md, DIR/textures.csv and one PNG per
// mode, and prints progress to stderr and the table to stdout. Returns the exit code.
int runShadingBench(const ShadingBenchOptions& o);

}  // namespace skylit::app
