// The shading bench: for each scene (a tessellated sphere, a --mesh file, or a grid of
// instances) and size, it renders the phong reference once with its debug planes, then
// every mode: one frame for the error, warm-up frames, and timed frames whose median and
// 95th percentile it reports. Errors are over the pixels the geometry covers, which are the
// same for every mode because all modes share one geometry path (checked here).
#include "app/bench_shading.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <thread>

#include <glm/geometric.hpp>

#include "app/bench_scene.h"
#include "app/gl_backend.h"
#include "app/image_error.h"
#include "app/png_io.h"
#include "base/error.h"
#include "render/renderer.h"
#include "render/shading.h"
#include "scene/mesh.h"
#include "scene/mesh_io.h"
#include "view/gl_window.h"

namespace skylit::app {

namespace {

using Clock = std::chrono::steady_clock;

struct SceneSpec {
    std::string label;  // e.g. "sphere-1600", "grid-10x10", "mesh-teapot.obj"
    const scene::TriangleMesh* mesh;
    int columns, rows;
    bool analyticSphere;  // the mesh is the unit sphere: compare against it exactly
    int targetTriangles;  // for the Table 1 layout
};

struct Row {
    std::string mode, scene, interp;
    std::size_t triangles = 0, objects = 0;
    int width = 0, height = 0, threads = 0, textureSize = 0;
    double msMedian = 0, msP95 = 0, fps = 0, coverage = 0;
    ImageError err, errHighlight, errAnalytic;
    bool hasAnalytic = false;
    std::array<double, 3> stages{};  // median ms: objects, geometry, tiles
    double glMsMedian = 0;           // --backend gl: the GL backend's median, glFinish included
    ImageError glErr;                // the GL image against the software one, covered pixels
};

double percentile(std::vector<double> v, double p) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    const double pos = p * static_cast<double>(v.size() - 1);
    const auto lo = static_cast<std::size_t>(std::floor(pos));
    const auto hi = std::min(v.size() - 1, lo + 1);
    return v[lo] + (pos - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

// The exact Blinn-Phong image of the analytic unit spheres: per covered pixel, the eye ray
// through the pixel centre meets the sphere of the instance that covers it; shading uses
// the exact normal and per-pixel V. Pixels whose ray misses (possible only at silhouettes
// by rounding) are left out of the mask.
std::vector<std::uint32_t> analyticSphereImage(const BenchScene& bs, const render::FrameDesc& frame, int w, int h,
                                               const std::vector<std::uint32_t>& objectId,
                                               std::vector<std::uint8_t>& mask) {
    std::vector<std::uint32_t> img(objectId.size(), 0);
    mask.assign(objectId.size(), 0);
    const double t = std::tan(0.5 * bs.verticalFovRad);
    const double aspect = static_cast<double>(w) / h;
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            const std::size_t i = static_cast<std::size_t>(y) * w + x;
            const std::uint32_t id = objectId[i];
            if (id == render::RenderTarget::kNoObject) continue;
            const glm::dvec3 dir = glm::normalize(
                glm::dvec3(((x + 0.5) / w * 2.0 - 1.0) * t * aspect, (1.0 - (y + 0.5) / h * 2.0) * t, -1.0));
            const glm::dvec3 c = bs.instances[id].centre - glm::dvec3(0.0, 0.0, bs.eyeDistance);
            const double b = glm::dot(dir, c);
            const double disc = b * b - (glm::dot(c, c) - 1.0);
            if (disc < 0.0) continue;
            const double s = b - std::sqrt(disc);
            const glm::dvec3 p = s * dir;
            const glm::vec3 n(glm::normalize(p - c));
            const render::DrawItem& item = frame.items[id];
            const glm::vec3 col = render::blinnPhong(n, glm::vec3(-dir), frame.lights.data(),
                                                     static_cast<int>(frame.lights.size()), item.material,
                                                     frame.ambient);
            img[i] = render::packRgba8(col);
            mask[i] = 1;
        }
    }
    return img;
}

// Median ms of `frames` timed renders (frames 1.. after `warmup` untimed ones) of one scene
// in one mode: the same loop for every study of the bench.
double medianFrameMs(render::Renderer& r, const BenchScene& bs, const scene::TriangleMesh& mesh,
                     render::ShadingMode mode, int w, int h, int warmup, int frames) {
    render::RenderTarget img;
    std::vector<double> ms;
    for (int f = 0; f < warmup + frames; ++f) {
        const render::FrameDesc fd = makeBenchFrame(bs, mesh, f + 1, mode);
        const auto t0 = Clock::now();
        r.render(fd, w, h, img);
        if (f >= warmup) ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
    }
    return percentile(ms, 0.5);
}

// The pixels the reference covers, and those where its specular term is at least 0.02.
void referenceMasks(const render::RenderTarget& ref, std::vector<std::uint8_t>& covered,
                    std::vector<std::uint8_t>& highlight) {
    covered.assign(ref.objectId.size(), 0);
    highlight.assign(ref.objectId.size(), 0);
    for (std::size_t i = 0; i < covered.size(); ++i) {
        covered[i] = ref.objectId[i] != render::RenderTarget::kNoObject;
        highlight[i] = covered[i] && ref.specular[i] >= 0.02f;
    }
}

std::string fmt(double v, int digits) {
    if (std::isinf(v)) return "inf";
    if (std::isnan(v)) return "";
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", digits, v);
    return buf;
}

}  // namespace

void applyShadingBenchDefaults(ShadingBenchOptions& o) {
    const bool anyScene = !o.spheres.empty() || !o.meshes.empty() || !o.grids.empty();
    if (!anyScene) {
        if (o.quick) {
            o.spheres = {16, 160, 1600, 16000};
            o.grids = {{10, 10}};
        } else {
            o.spheres = {16, 160, 1600, 16000, 160000, 1600000};
            o.grids = {{5, 2}, {10, 10}, {40, 25}};
        }
    }
    if (o.sizes.empty()) o.sizes = {{640, 480}, {1280, 720}};
    if (o.modes.empty()) o.modes.assign(std::begin(render::kAllModes), std::end(render::kAllModes));
    if (o.quick) o.frames = std::min(o.frames, 10);
}

int runShadingBench(const ShadingBenchOptions& opt) {
    std::filesystem::create_directories(opt.out);
    // Meshes: tessellated spheres and --mesh files, loaded once.
    std::map<std::string, scene::TriangleMesh> meshes;
    std::vector<SceneSpec> scenes;
    auto sphere = [&](int target) -> const scene::TriangleMesh* {
        int s = 0, l = 0;
        if (!sphereForTarget(target, s, l)) {
            throw InputError("--sphere " + std::to_string(target) +
                             ": expected one of 16, 160, 1600, 16000, 160000, 1600000 (docs/bench-scenes.md)");
        }
        const std::string key = "sphere-" + std::to_string(target);
        if (!meshes.count(key)) scene::assignMeshId(meshes.emplace(key, scene::makeUvSphere(s, l)).first->second);
        return &meshes.at(key);
    };
    for (int t : opt.spheres) scenes.push_back({"sphere-" + std::to_string(t), sphere(t), 1, 1, true, t});
    for (const auto& file : opt.meshes) {
        scene::TriangleMesh m = scene::loadMesh(file);
        scene::normalizeToUnitRadius(m);
        scene::assignMeshId(m);
        const std::string key = "mesh-" + std::filesystem::path(file).filename().string();
        meshes.emplace(key, std::move(m));
        scenes.push_back({key, &meshes.at(key), 1, 1, false, 0});
    }
    for (const auto& [a, b] : opt.grids) {
        scenes.push_back({"grid-" + std::to_string(a) + "x" + std::to_string(b), sphere(1600), a, b, true, 1600});
    }

    render::RenderOptions ro;
    ro.threads = opt.threads;
    ro.interp = opt.interp;
    ro.texture = opt.texture;
    render::Renderer timed(ro);
    render::RenderOptions rd = ro;
    rd.writeObjectId = true;
    rd.writeSpecular = true;
    rd.threads = 0;
    render::Renderer debug(rd);
    const int threads = timed.threadCount();
    // --backend gl: a hidden window for its context; the GL backend draws offscreen.
    std::unique_ptr<GlWindow> glWindow;
    std::unique_ptr<GlRenderer> gl;
    if (opt.gl) {
        glWindow = std::make_unique<GlWindow>("skylit bench shading", 64, 64, false, false);
        gl = std::make_unique<GlRenderer>(opt.interp, opt.texture);
        std::fprintf(stderr, "bench shading: GL backend on %s\n", GlRenderer::driverDescription().c_str());
    }

    std::vector<Row> rows;
    const std::size_t total = scenes.size() * opt.sizes.size() * opt.modes.size();
    std::size_t done = 0;
    const auto benchStart = Clock::now();
    std::fprintf(stderr, "bench shading: %zu rows, %d threads, %s interpolation, %d timed frames after %d warm-up\n",
                 total, threads, opt.interp == render::Interp::Affine ? "affine" : "perspective", opt.frames,
                 opt.warmup);

    // The PNGs a person looks at: the 1600-triangle sphere (or the first scene) at the
    // first size.
    std::string pngScene = scenes.empty() ? "" : scenes.front().label;
    for (const auto& s : scenes)
        if (s.label == "sphere-1600") pngScene = s.label;

    for (const SceneSpec& sc : scenes) {
        for (const auto& [w, h] : opt.sizes) {
            const BenchScene bs = makeBenchScene(sc.columns, sc.rows, w, h);
            render::RenderTarget ref, img;
            const render::FrameDesc refFrame = makeBenchFrame(bs, *sc.mesh, 0, render::ShadingMode::Phong);
            debug.render(refFrame, w, h, ref);
            std::vector<std::uint8_t> covered, highlight;
            referenceMasks(ref, covered, highlight);
            std::size_t coveredCount = 0;
            for (std::uint8_t c : covered) coveredCount += c;
            std::vector<std::uint8_t> analyticMask;
            std::vector<std::uint32_t> analytic;
            if (sc.analyticSphere) analytic = analyticSphereImage(bs, refFrame, w, h, ref.objectId, analyticMask);

            for (render::ShadingMode mode : opt.modes) {
                Row r;
                r.mode = std::string(render::toString(mode));
                r.scene = sc.label;
                r.triangles = sc.mesh->triangleCount() * bs.instances.size();
                r.objects = bs.instances.size();
                r.width = w;
                r.height = h;
                r.threads = threads;
                r.interp = mode == render::ShadingMode::Phong || opt.interp == render::Interp::Perspective
                               ? "perspective"
                               : "affine";
                r.textureSize = opt.texture.size;
                debug.render(makeBenchFrame(bs, *sc.mesh, 0, mode), w, h, img);
                if (img.objectId != ref.objectId) {
                    std::size_t diff = 0, first = 0;
                    for (std::size_t i = img.objectId.size(); i-- > 0;)
                        if (img.objectId[i] != ref.objectId[i]) {
                            ++diff;
                            first = i;
                        }
                    throw std::logic_error(
                        "coverage of " + r.mode + " differs from phong on " + sc.label + " at " + std::to_string(diff) +
                        " pixels, first (" + std::to_string(first % w) + ", " + std::to_string(first / w) + ") ids " +
                        std::to_string(img.objectId[first]) + " vs " + std::to_string(ref.objectId[first]));
                }
                r.coverage = static_cast<double>(coveredCount) / (static_cast<double>(w) * h);
                r.err = compareImages(ref.colour, img.colour, covered);
                r.errHighlight = compareImages(ref.colour, img.colour, highlight);
                if (sc.analyticSphere) {
                    r.errAnalytic = compareImages(analytic, img.colour, analyticMask);
                    r.hasAnalytic = true;
                }
                if (sc.label == pngScene && w == opt.sizes.front().first && h == opt.sizes.front().second) {
                    writePng(opt.out / (r.mode + ".png"), w, h, img.colour.data());
                }
                // Frames are built before the clock starts: the timed span is the render
                // call, from the clear to the last pixel written with all workers joined.
                std::vector<double> ms, stageObjects, stageGeometry, stageTiles;
                render::RenderTarget frameTarget;
                for (int f = 0; f < opt.warmup + opt.frames; ++f) {
                    const render::FrameDesc fd = makeBenchFrame(bs, *sc.mesh, f + 1, mode);
                    const auto t0 = Clock::now();
                    const render::FrameStats& st = timed.render(fd, w, h, frameTarget);
                    const double dt = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
                    if (f >= opt.warmup) {
                        ms.push_back(dt);
                        stageObjects.push_back(st.objectsMs);
                        stageGeometry.push_back(st.geometryMs);
                        stageTiles.push_back(st.tilesMs);
                    }
                }
                r.stages = {percentile(stageObjects, 0.5), percentile(stageGeometry, 0.5), percentile(stageTiles, 0.5)};
                r.msMedian = percentile(ms, 0.5);
                r.msP95 = percentile(ms, 0.95);
                r.fps = r.msMedian > 0 ? 1000.0 / r.msMedian : 0;
                if (gl) {
                    gl->render(makeBenchFrame(bs, *sc.mesh, 0, mode), w, h);
                    r.glErr = compareImages(img.colour, gl->readFrame(), covered);
                    std::vector<double> glMs;
                    for (int f = 0; f < opt.warmup + opt.frames; ++f) {
                        const render::FrameDesc fd = makeBenchFrame(bs, *sc.mesh, f + 1, mode);
                        const auto t0 = Clock::now();
                        gl->render(fd, w, h);  // returns after glFinish
                        if (f >= opt.warmup)
                            glMs.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
                    }
                    r.glMsMedian = percentile(glMs, 0.5);
                }
                rows.push_back(r);
                ++done;
                std::fprintf(
                    stderr,
                    "[%3zu/%zu] %-14s %4dx%-4d %-15s %9.3f ms  %6s dB  max %3d   (objects %.3f, geometry %.3f, "
                    "tiles %.3f ms)\n",
                    done, total, sc.label.c_str(), w, h, r.mode.c_str(), r.msMedian, fmt(r.err.psnrDb, 1).c_str(),
                    r.err.maxAbs, r.stages[0], r.stages[1], r.stages[2]);
            }
        }
    }

    // shading.csv: a fixed set of columns, in this order, so that scripts can rely on them.
    {
        std::ofstream csv(opt.out / "shading.csv");
        csv << "mode,triangles,objects,width,height,threads,interp,texture_size,ms_median,ms_p95,fps,coverage,"
               "psnr_db,max_abs_err,mean_abs_err,psnr_highlight_db,psnr_analytic_db\n";
        for (const Row& r : rows) {
            csv << r.mode << ',' << r.triangles << ',' << r.objects << ',' << r.width << ',' << r.height << ','
                << r.threads << ',' << r.interp << ',' << r.textureSize << ',' << fmt(r.msMedian, 4) << ','
                << fmt(r.msP95, 4) << ',' << fmt(r.fps, 2) << ',' << fmt(r.coverage, 5) << ',' << fmt(r.err.psnrDb, 2)
                << ',' << r.err.maxAbs << ',' << fmt(r.err.meanAbs, 4) << ',' << fmt(r.errHighlight.psnrDb, 2) << ','
                << (r.hasAnalytic ? fmt(r.errAnalytic.psnrDb, 2) : "") << '\n';
        }
    }

    // shading.md: the full table, then the Table 1 layout with the paper beside it.
    std::ostringstream md;
    md << "# skylit bench shading\n\n"
       << threads << " threads, " << (opt.interp == render::Interp::Affine ? "affine" : "perspective")
       << " interpolation (phong is always perspective-correct), light texture " << opt.texture.size << " ("
       << render::toString(opt.texture.layout) << ", " << render::toString(opt.texture.format) << "), " << opt.frames
       << " timed frames after " << opt.warmup << " warm-up; times are medians of the render call.\n"
       << "Errors are against `phong` on the same geometry over covered pixels (0-255 units); the highlight PSNR "
          "is over pixels where the reference's ks*(n.H)^s >= 0.02; the analytic PSNR is against the exact "
          "sphere normal per pixel.\n\n"
       << "| scene | size | mode | triangles | ms median | ms p95 | fps | coverage | PSNR dB | max err | mean err "
          "| highlight dB | analytic dB |\n|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    for (const Row& r : rows) {
        md << "| " << r.scene << " | " << r.width << "x" << r.height << " | " << r.mode << " | " << r.triangles << " | "
           << fmt(r.msMedian, 3) << " | " << fmt(r.msP95, 3) << " | " << fmt(r.fps, 1) << " | " << fmt(r.coverage, 3)
           << " | " << fmt(r.err.psnrDb, 1) << " | " << r.err.maxAbs << " | " << fmt(r.err.meanAbs, 2) << " | "
           << fmt(r.errHighlight.psnrDb, 1) << " | " << (r.hasAnalytic ? fmt(r.errAnalytic.psnrDb, 1) : "") << " |\n";
    }
    md << "\n## Reading the figures\n\n"
          "- `phong` is the reference (per-pixel normal, per-pixel V), so its own error is zero.\n"
          "- `lighttex` is the paper, faithful: diffuse comes from n.H, not n.L, and with the bench light "
          "35 degrees from the view that shifts the whole diffuse gradient; the highlight is the paper's hard "
          "threshold (light colour above it); V is one per object. Its low PSNR is the method's, not a bug: "
          "the paper showed images but never measured this.\n"
          "- `lighttex-split` is the paper corrected: exact diffuse per vertex, the specular lobe from the "
          "shared texture, the normal turned per vertex onto the object's bisector frame (docs/rendering.md).\n"
          "- `gouraud` loses the highlight between vertices; `flat` is one colour per face.\n"
          "- The analytic column compares with the exact sphere, so it includes the tessellation's own error, "
          "which `phong` has too.\n";
    auto find = [&](const std::string& scene, int w, const std::string& mode) -> const Row* {
        for (const Row& r : rows)
            if (r.scene == scene && r.width == w && r.mode == mode) return &r;
        return nullptr;
    };
    md << "\n## Beside the paper's Table 1 (frames/s)\n\n"
          "The paper's figures are from a PC of 2000; compare the ratios, not the rates.\n\n"
          "| scene | size | phong | gouraud | lighttex | lighttex-split | lighttex/gouraud | lighttex/phong | "
          "split/gouraud | split/phong | paper lighttex/gouraud | paper lighttex/phong |\n"
          "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    const std::map<std::string, std::pair<double, double>> paper = {{"sphere-16", {113.5 / 142.6, 113.5 / 48}},
                                                                    {"sphere-160", {20.6 / 30.2, 20.6 / 5.8}},
                                                                    {"sphere-1600", {4.4 / 6.4, 4.4 / 0.73}}};
    for (const SceneSpec& sc : scenes) {
        for (const auto& [w, h] : opt.sizes) {
            const Row* p = find(sc.label, w, "phong");
            const Row* g = find(sc.label, w, "gouraud");
            const Row* l = find(sc.label, w, "lighttex");
            const Row* s = find(sc.label, w, "lighttex-split");
            if (!p || !g || !l || !s) continue;
            md << "| " << sc.label << " | " << w << "x" << h << " | " << fmt(p->fps, 1) << " | " << fmt(g->fps, 1)
               << " | " << fmt(l->fps, 1) << " | " << fmt(s->fps, 1) << " | " << fmt(l->fps / g->fps, 2) << " | "
               << fmt(l->fps / p->fps, 2) << " | " << fmt(s->fps / g->fps, 2) << " | " << fmt(s->fps / p->fps, 2)
               << " | ";
            auto it = paper.find(sc.label);
            if (it != paper.end()) md << fmt(it->second.first, 2) << " | " << fmt(it->second.second, 2) << " |\n";
            else md << " | |\n";
        }
    }

    if (gl) {
        md << "\n## GL backend beside the software renderer\n\n"
           << GlRenderer::driverDescription()
           << "; the same scenes and frames through app/gl_backend.h, each render ending in glFinish. "
              "PSNR is the GL image against the software one over covered pixels.\n\n"
              "| scene | size | mode | software ms | GL ms | GL / software | GL vs software PSNR dB |\n"
              "|---|---|---|---:|---:|---:|---:|\n";
        for (const Row& r : rows) {
            md << "| " << r.scene << " | " << r.width << "x" << r.height << " | " << r.mode << " | "
               << fmt(r.msMedian, 3) << " | " << fmt(r.glMsMedian, 3) << " | "
               << fmt(r.msMedian > 0 ? r.glMsMedian / r.msMedian : 0.0, 2) << " | " << fmt(r.glErr.psnrDb, 1) << " |\n";
        }
    }

    // The studies, on one scene (the 1600-triangle sphere when present) at the last size:
    // texture layouts and formats, then the view direction of lighttex-split.
    if (opt.textureStudy && !scenes.empty()) {
        const SceneSpec* sc = &scenes.front();
        for (const auto& s : scenes)
            if (s.label == "sphere-1600") sc = &s;
        const auto [w, h] = opt.sizes.back();
        const BenchScene bs = makeBenchScene(sc->columns, sc->rows, w, h);
        render::RenderTarget ref, img;
        debug.render(makeBenchFrame(bs, *sc->mesh, 0, render::ShadingMode::Phong), w, h, ref);
        std::vector<std::uint8_t> covered, highlight;
        referenceMasks(ref, covered, highlight);
        std::ofstream csv(opt.out / "textures.csv");
        csv << "mode,layout,format,texture_size,bytes,ms_median,psnr_db,max_abs_err\n";
        md << "\n## Light-texture layouts (" << sc->label << ", " << w << "x" << h << ", " << opt.texture.size
           << ")\n\n| mode | layout | format | bytes | ms median | PSNR dB | max err |\n|---|---|---|---:|---:|---:|---:|\n";
        for (render::ShadingMode mode : {render::ShadingMode::LightTexSplit, render::ShadingMode::LightTex}) {
            for (auto layout :
                 {render::TextureLayout::Full, render::TextureLayout::Quadrant, render::TextureLayout::Radial}) {
                for (auto format : {render::TextureFormat::U8, render::TextureFormat::F32}) {
                    render::RenderOptions o2 = ro;
                    o2.texture.layout = layout;
                    o2.texture.format = format;
                    render::Renderer r2(o2);
                    r2.render(makeBenchFrame(bs, *sc->mesh, 0, mode), w, h, img);
                    const ImageError e = compareImages(ref.colour, img.colour, covered);
                    const double med = medianFrameMs(r2, bs, *sc->mesh, mode, w, h, opt.warmup, opt.frames);
                    const std::size_t bytes = r2.textures().get(32.0f).bytes();
                    csv << render::toString(mode) << ',' << render::toString(layout) << ',' << render::toString(format)
                        << ',' << opt.texture.size << ',' << bytes << ',' << fmt(med, 4) << ',' << fmt(e.psnrDb, 2)
                        << ',' << e.maxAbs << '\n';
                    md << "| " << render::toString(mode) << " | " << render::toString(layout) << " | "
                       << render::toString(format) << " | " << bytes << " | " << fmt(med, 3) << " | "
                       << fmt(e.psnrDb, 1) << " | " << e.maxAbs << " |\n";
                }
            }
        }
        // One V per object (the paper) against the per-vertex view of lighttex-split, on
        // the same scene: what the correction buys in error, and what it costs in time.
        md << "\n## lighttex-split: V per object against V per vertex (" << sc->label << ", " << w << "x" << h
           << ")\n\n| view | ms median | PSNR dB | highlight dB | max err |\n|---|---:|---:|---:|---:|\n";
        for (auto view : {render::RenderOptions::View::PerObject, render::RenderOptions::View::PerVertex}) {
            render::RenderOptions o2 = ro;
            o2.lightTexSplitView = view;
            render::Renderer r2(o2);
            r2.render(makeBenchFrame(bs, *sc->mesh, 0, render::ShadingMode::LightTexSplit), w, h, img);
            const ImageError e = compareImages(ref.colour, img.colour, covered);
            const ImageError eh = compareImages(ref.colour, img.colour, highlight);
            const double med = medianFrameMs(r2, bs, *sc->mesh, render::ShadingMode::LightTexSplit, w, h, opt.warmup,
                                             opt.frames);
            md << "| " << (view == render::RenderOptions::View::PerObject ? "per object (paper)" : "per vertex")
               << " | " << fmt(med, 3) << " | " << fmt(e.psnrDb, 1) << " | " << fmt(eh.psnrDb, 1) << " | " << e.maxAbs
               << " |\n";
        }
    }
    {
        std::ofstream f(opt.out / "shading.md");
        f << md.str();
    }
    std::fputs(md.str().c_str(), stdout);
    const double secs = std::chrono::duration<double>(Clock::now() - benchStart).count();
    std::fprintf(stderr, "bench shading: done in %.1f s; wrote %s/{shading.csv,shading.md,textures.csv,*.png}\n", secs,
                 opt.out.string().c_str());
    return 0;
}

}  // namespace skylit::app
