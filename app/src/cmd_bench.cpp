// `skylit bench ...`: whole-frame benchmarks. `shading` is the light-texture bench; the
// other benches register themselves here from their own files.
#include <cstdio>
#include <string>

#include "app/bench_shading.h"
#include "base/error.h"
#include "commands.h"

#if __has_include("bench_sun.h")
#include "bench_sun.h"
#define SKYLIT_HAVE_BENCH_SUN 1
#endif

namespace skylit::app {

namespace {

// "WxH" or "AxB" with both parts in [lo, hi]; throws CLI::ValidationError otherwise.
std::pair<int, int> parsePair(const std::string& flag, const std::string& s, int lo, int hi) {
    const auto x = s.find('x');
    try {
        if (x == std::string::npos) throw std::invalid_argument("no x");
        std::size_t used1 = 0, used2 = 0;
        const int a = std::stoi(s.substr(0, x), &used1);
        const int b = std::stoi(s.substr(x + 1), &used2);
        if (used1 != x || used2 != s.size() - x - 1 || a < lo || b < lo || a > hi || b > hi) {
            throw std::invalid_argument("range");
        }
        return {a, b};
    } catch (const std::exception&) {
        throw CLI::ValidationError(flag, "'" + s + "': expected AxB with integers in " + std::to_string(lo) + ".." +
                                             std::to_string(hi));
    }
}

}  // namespace

void registerBenchCommand(CLI::App& root, int& exitCode) {
    auto* bench = root.add_subcommand("bench", "Benchmarks of whole frames and stages (speed and error in one run)");
    bench->require_subcommand(1);

    struct Args {
        std::vector<int> spheres;
        std::vector<std::string> meshes, grids, sizes, modes;
        int frames = 20, warmup = 3, threads = 0, textureSize = 256;
        std::string interp = "affine", layout = "radial", format = "f32", out = "out/bench-shading";
        bool quick = false, noTextureStudy = false;
        std::string backend = "soft";
    };
    auto args = std::make_shared<Args>();
    auto* sh = bench->add_subcommand(
        "shading",
        "The paper's Table 1 on the docs/bench-scenes.md scenes: frames/s of every shading mode with its error "
        "against per-pixel Phong (PSNR, max and mean absolute error, highlight PSNR, analytic-sphere PSNR).\n"
        "Writes DIR/shading.csv, DIR/shading.md, DIR/textures.csv and a PNG per mode.\n"
        "Defaults: spheres of 16..1.6M triangles, grids 5x2, 10x10, 40x25, sizes 640x480 and 1280x720, all modes.");
    sh->add_option("--sphere", args->spheres,
                   "Sphere of N triangles: 16, 160, 1600, 16000, 160000 or 1600000 (repeatable)")
        ->check(CLI::IsMember({16, 160, 1600, 16000, 160000, 1600000}));
    sh->add_option("--mesh", args->meshes,
                   "A mesh file (OBJ, OFF, PLY, STL), centred and scaled to radius 1 (repeatable)");
    sh->add_option("--grid", args->grids, "A grid of AxB instances of the 1600-triangle sphere (repeatable)");
    sh->add_option("--size", args->sizes, "Output size WxH, each side 1..8192 (repeatable)");
    sh->add_option("--mode", args->modes, "Shading mode: flat, gouraud, phong, lighttex, lighttex-split (repeatable)")
        ->check(CLI::IsMember({"flat", "gouraud", "phong", "lighttex", "lighttex-split"}));
    sh->add_option("--frames", args->frames, "Timed frames per row, after warm-up")
        ->check(CLI::Range(1, 100000))
        ->capture_default_str();
    sh->add_option("--warmup", args->warmup, "Warm-up frames per row")
        ->check(CLI::Range(0, 100000))
        ->capture_default_str();
    sh->add_option("--threads", args->threads, "Render threads (0: all cores)")
        ->check(CLI::Range(0, 256))
        ->capture_default_str();
    sh->add_option("--interp", args->interp, "Attribute interpolation for the non-phong modes")
        ->check(CLI::IsMember({"affine", "perspective"}))
        ->capture_default_str();
    sh->add_option("--texture-size", args->textureSize, "Light texture side M (>= 2)")
        ->check(CLI::Range(2, 8192))
        ->capture_default_str();
    sh->add_option("--texture-layout", args->layout, "Light texture layout: full, quadrant, radial")
        ->check(CLI::IsMember({"full", "quadrant", "radial"}))
        ->capture_default_str();
    sh->add_option("--texture-format", args->format, "Light texture format: u8 or f32")
        ->check(CLI::IsMember({"u8", "f32"}))
        ->capture_default_str();
    sh->add_option("--out", args->out, "Output directory")->capture_default_str();
    sh->add_flag("--quick", args->quick,
                 "A subset that finishes within a minute (spheres to 16000, grid 10x10, 10 frames)");
    sh->add_flag("--no-texture-study", args->noTextureStudy, "Skip the layout x format comparison");
    sh->add_option("--backend", args->backend,
                   "soft, or gl: also time each row with the GL backend (needs a display: xvfb-run) and put "
                   "GL beside software in shading.md")
        ->check(CLI::IsMember({"soft", "gl"}))
        ->capture_default_str();
    sh->footer(
        "\nExamples:\n"
        "  skylit bench shading --quick                       # the subset, under a minute\n"
        "  skylit bench shading --sphere 1600 --size 1280x720 --mode lighttex --mode phong\n"
        "  skylit bench shading --mesh models/teapot-240.obj --interp perspective --threads 1\n");
    sh->callback([args, &exitCode] {
        ShadingBenchOptions o;
        o.spheres = args->spheres;
        o.meshes = args->meshes;
        for (const auto& g : args->grids) o.grids.push_back(parsePair("--grid", g, 1, 1000));
        for (const auto& s : args->sizes) o.sizes.push_back(parsePair("--size", s, 1, 8192));
        for (const auto& m : args->modes) {
            render::ShadingMode mode;
            render::parseShadingMode(m, mode);
            o.modes.push_back(mode);
        }
        o.frames = args->frames;
        o.warmup = args->warmup;
        o.threads = args->threads;
        o.interp = args->interp == "affine" ? render::Interp::Affine : render::Interp::Perspective;
        o.texture.size = args->textureSize;
        render::parseTextureLayout(args->layout, o.texture.layout);
        render::parseTextureFormat(args->format, o.texture.format);
        o.out = args->out;
        o.quick = args->quick;
        o.textureStudy = !args->noTextureStudy;
        o.gl = args->backend == "gl";
        applyShadingBenchDefaults(o);
        exitCode = runShadingBench(o);
    });
#ifdef SKYLIT_HAVE_BENCH_SUN
    addBenchSunSubcommand(*bench, exitCode);
#endif
}

}  // namespace skylit::app
