// `skylit view [CONFIG]`: the scene in a GLFW window. The same World and frame loop
// (embed::FrameLoop) as `skylit run`, on the wall clock, with keys for the
// shading mode, the camera, the clock and the time of day, a HUD in the window title, and
// screenshots read back from the window. `--backend gl` draws with the GL backend
// (app/gl_backend.h) instead of presenting the software frame.
//
// With `--frames N` the clock is the virtual one of `skylit run`: frame i is at sim time
// i / output.frame_rate_hz * time.rate after the start, drawn by the same loop as runScene's,
// so frame N-1 (the one `--screenshot FILE` saves, read from the window) is `skylit run`'s
// frame N-1 of the same config; with the software backend, pixel for pixel (tests/view).
// GLFW is initialised only when this command runs (gl_window.h), never by headless commands.
#include <epoxy/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "app/gl_backend.h"
#include "app/live_input.h"
#include "app/png_io.h"
#include "app/run.h"
#include "base/error.h"
#include "commands.h"
#include "embed/frame_loop.h"
#include "render/renderer.h"
#include "scene/world.h"
#include "view/gl_window.h"

namespace skylit::app {

namespace {

using Clock = std::chrono::steady_clock;

struct ViewArgs {
    std::string config = "config/default.toml";
    bool embedded = false, noVsync = false, governor = false;
    std::vector<std::string> sets, listen;
    std::string backend = "soft", mode = "lighttex-split", screenshot, shots = "out/view", keys;
    std::string background = "cells";
    int frames = 0, threads = 0;
    int channel = -1;  // --channel: a view id, -1: every channel side by side
};

constexpr scene::CameraMode kCameraCycle[] = {scene::CameraMode::Chase, scene::CameraMode::Cockpit,
                                              scene::CameraMode::Orbit, scene::CameraMode::Tower};

// What the keys and the mouse change; the callbacks only record, the loop acts.
struct ViewState {
    render::ShadingMode mode = render::ShadingMode::LightTexSplit;
    std::optional<scene::CameraConfig> camera;  // set once the user picks a camera; else the scene's
    bool cameraChanged = false;
    bool paused = false, hud = true, screenshotRequested = false;
    double seekS = 0.0;      // virtual seconds to add at the next frame
    double speed = 1.0;      // virtual seconds per wall second
    int timeOfDayStepH = 0;  // hours to move the scene's start by (rebuilds the World)
    bool dragging = false;
    double lastX = 0, lastY = 0;
    const scene::CameraConfig* sceneCamera = nullptr;
};

scene::CameraConfig& userCamera(ViewState& s) {
    if (!s.camera) s.camera = *s.sceneCamera;
    s.cameraChanged = true;
    return *s.camera;
}

// One key press, from the window or from --keys.
void applyKey(GLFWwindow* w, ViewState& s, int key, bool shift) {
    switch (key) {
        case GLFW_KEY_M: {
            const int n = static_cast<int>(std::size(render::kAllModes));
            s.mode = render::kAllModes[(static_cast<int>(s.mode) + (shift ? n - 1 : 1)) % n];
            break;
        }
        case GLFW_KEY_C: {
            scene::CameraConfig& c = userCamera(s);
            int i = 0;
            while (kCameraCycle[i] != c.mode) ++i;
            c.mode = kCameraCycle[(i + (shift ? 3 : 1)) % 4];
            break;
        }
        case GLFW_KEY_R:
            s.camera.reset();
            s.cameraChanged = true;
            break;
        case GLFW_KEY_SPACE: s.paused = !s.paused; break;
        case GLFW_KEY_RIGHT: s.seekS += shift ? 60.0 : 5.0; break;
        case GLFW_KEY_LEFT: s.seekS -= shift ? 60.0 : 5.0; break;
        case GLFW_KEY_UP: s.speed = std::min(s.speed * 2.0, 64.0); break;
        case GLFW_KEY_DOWN: s.speed = std::max(s.speed / 2.0, 1.0 / 64.0); break;
        case GLFW_KEY_T: s.timeOfDayStepH += shift ? -1 : 1; break;
        case GLFW_KEY_H: s.hud = !s.hud; break;
        case GLFW_KEY_P:
        case GLFW_KEY_F12: s.screenshotRequested = true; break;
        case GLFW_KEY_ESCAPE:
        case GLFW_KEY_Q: glfwSetWindowShouldClose(w, GLFW_TRUE); break;
        default: break;
    }
}

void onKey(GLFWwindow* w, int key, int, int action, int mods) {
    if (action != GLFW_PRESS && action != GLFW_REPEAT) return;
    applyKey(w, *static_cast<ViewState*>(glfwGetWindowUserPointer(w)), key, (mods & GLFW_MOD_SHIFT) != 0);
}

// --keys (letters only, checked before the window opens): pressed before the first frame, upper
// case meaning with Shift ("mmT": M, M, Shift+T), so that a scripted view (and a test) can reach a
// state without a person.
void applyScriptedKeys(GLFWwindow* w, ViewState& s, const std::string& keys) {
    for (const char ch : keys) {
        const bool upper = ch >= 'A' && ch <= 'Z';
        const char lower = upper ? static_cast<char>(ch - 'A' + 'a') : ch;
        applyKey(w, s, GLFW_KEY_A + (lower - 'a'), upper);
    }
}

void onMouseButton(GLFWwindow* w, int button, int action, int) {
    auto& s = *static_cast<ViewState*>(glfwGetWindowUserPointer(w));
    if (button != GLFW_MOUSE_BUTTON_LEFT) return;
    s.dragging = action == GLFW_PRESS;
    glfwGetCursorPos(w, &s.lastX, &s.lastY);
}

// Dragging orbits the target: 0.3 degrees of azimuth or elevation per screen pixel.
void onCursor(GLFWwindow* w, double x, double y) {
    auto& s = *static_cast<ViewState*>(glfwGetWindowUserPointer(w));
    if (!s.dragging) return;
    scene::CameraConfig& c = userCamera(s);
    c.mode = scene::CameraMode::Orbit;
    c.orbitAzimuthDeg = std::fmod(c.orbitAzimuthDeg - 0.3 * (x - s.lastX) + 360.0, 360.0);
    c.orbitElevationDeg = std::clamp(c.orbitElevationDeg + 0.3 * (y - s.lastY), -89.0, 89.0);
    s.lastX = x;
    s.lastY = y;
}

// The wheel zooms the orbit: 10 % of the distance per notch.
void onScroll(GLFWwindow* w, double, double dy) {
    auto& s = *static_cast<ViewState*>(glfwGetWindowUserPointer(w));
    scene::CameraConfig& c = userCamera(s);
    c.mode = scene::CameraMode::Orbit;
    c.orbitDistanceM = std::clamp(c.orbitDistanceM * std::pow(0.9, dy), 1.0, 1e7);
}

void writeScreenshot(const std::filesystem::path& path, int w, int h) {
    if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
    const std::vector<std::uint32_t> pixels = readWindowPixels(w, h);
    writePng(path, w, h, pixels.data());
    std::fprintf(stderr, "skylit view: wrote %s (%dx%d)\n", path.string().c_str(), w, h);
}

void runView(const ViewArgs& a, bool configGiven) {
    RunOptions ro;
    ro.config = a.config;
    ro.embedded = a.embedded || (!configGiven && !std::filesystem::exists(ro.config));
    if (ro.embedded) ro.embeddedBaseDir = embeddedBaseDir();
    ro.overrides = a.sets;
    scene::SceneConfig cfg = loadRunConfig(ro);
    const bool gl = a.backend == "gl";
    ViewState state;
    if (!render::parseShadingMode(a.mode, state.mode))
        throw InputError("--mode '" + a.mode + "': expected flat, gouraud, phong, lighttex or lighttex-split");
    if (!a.screenshot.empty() && a.frames == 0)
        std::fprintf(stderr, "skylit view: --screenshot without --frames: P writes %s\n", a.screenshot.c_str());

    for (const char ch : a.keys) {
        if (!std::isalpha(static_cast<unsigned char>(ch)))
            throw InputError("--keys '" + a.keys + "': expected letters only (upper case: with Shift)");
    }
    // --governor (software backend): the frame-budget governor of `skylit run`, calibrated
    // on this window's measured frames; the HUD's tiers are its tiers.
    if (a.governor && gl)
        throw InputError(
            "--governor: only with the software backend (it calibrates on render's stage "
            "times)");
    // The channels, left to right in the scene's order, or the one --channel names.
    if (a.channel >= 0) pickChannel(cfg, a.channel);
    const std::size_t nch = cfg.channels.size();
    if (nch > 1 && gl)
        throw InputError("--backend gl draws one channel; " + std::to_string(nch) +
                         " channels side by side are the software backend's (pick one with --channel)");
    if (nch > 1 && a.governor)
        throw InputError("--governor with " + std::to_string(nch) +
                         " channels: expected one (pick one with --channel)");
    // The window holds the channels side by side at their sizes; as it is resized, each
    // channel gets an equal share of its width and all of its height.
    int windowW = 0, windowH = 0;
    for (const scene::ChannelConfig& c : cfg.channels) {
        windowW += c.width > 0 ? c.width : cfg.output.width;
        windowH = std::max(windowH, c.height > 0 ? c.height : cfg.output.height);
    }
    // The window last: a bad scene or option, a bad --listen spec or a port in use is
    // reported without opening one.
    auto world = std::make_unique<scene::World>(cfg);
    std::unique_ptr<LiveInputs> live;
    if (!a.listen.empty()) live = std::make_unique<LiveInputs>(a.listen);
    GlWindow window("skylit view", windowW, windowH, true, !a.noVsync);
    state.sceneCamera = &cfg.camera;
    glfwSetWindowUserPointer(window.handle(), &state);
    glfwSetKeyCallback(window.handle(), onKey);
    glfwSetMouseButtonCallback(window.handle(), onMouseButton);
    glfwSetCursorPosCallback(window.handle(), onCursor);
    glfwSetScrollCallback(window.handle(), onScroll);
    applyScriptedKeys(window.handle(), state, a.keys);

    embed::FrameLoopOptions lo = embed::frameLoopOptions(a.threads, a.governor, cfg.frameBudgetMs, cfg.output.width,
                                                         cfg.output.height);
    lo.render.backgroundPerPixel = a.background == "per-pixel";
    embed::FrameLoop loop(lo);
    // Live poses at the wall clock, polled without blocking (app/live_input.h).
    if (live) loop.setPoseSource(live->poseSource());
    std::unique_ptr<GlRenderer> glRenderer;
    std::unique_ptr<FramePresenter> presenter;
    if (gl) {
        glRenderer = std::make_unique<GlRenderer>(lo.render.interp, lo.render.texture);
    } else {
        presenter = std::make_unique<FramePresenter>();
    }
    std::fprintf(stderr, "skylit view: %s backend on %s\n", gl ? "gl" : "software",
                 GlRenderer::driverDescription().c_str());

    std::vector<scene::ChannelConfig> viewChannels;  // the channels at this frame's window size
    std::vector<std::uint32_t> composite;            // several channels side by side
    double virtualS = 0.0;                           // the view's clock: virtual seconds since the scene's start
    auto wallLast = Clock::now(), titleLast = wallLast;
    double frameMsSum = 0.0, frameMsMax = 0.0;
    int framesSinceTitle = 0, shotCount = 0;
    double totalMs = 0.0;  // sim + scene + render + present, per frame, for the closing line
    std::int64_t totalFrames = 0;
    for (std::int64_t frame = 0; !glfwWindowShouldClose(window.handle()); ++frame) {
        glfwPollEvents();
        if (state.timeOfDayStepH != 0) {
            // Moving the start keeps every object at the same scene seconds; only the sun
            // (and so the lights, sky and ambient) moves. The chase camera restarts its lag.
            cfg.time.startUtc = cfg.time.startUtc.plusSeconds(3600.0 * state.timeOfDayStepH);
            state.timeOfDayStepH = 0;
            world = std::make_unique<scene::World>(cfg);
            state.cameraChanged = true;
        }
        if (state.cameraChanged) {
            state.cameraChanged = false;
            world->setCameraConfig(state.camera ? *state.camera : cfg.camera);
        }
        const auto t0 = Clock::now();
        const double wallDt = std::chrono::duration<double>(t0 - wallLast).count();
        wallLast = t0;
        sim::Instant t;
        if (a.frames > 0) {
            t = world->instantOfFrame(frame);
            virtualS = static_cast<double>(frame) / cfg.output.frameRateHz;
        } else {
            if (!state.paused) virtualS += wallDt * state.speed;
            virtualS = std::max(0.0, virtualS + state.seekS);
            state.seekS = 0.0;
            t = cfg.time.startUtc.plusSeconds(virtualS * cfg.time.rate);
        }

        int w = 0, h = 0;
        window.framebufferSize(w, h);
        if (w < 1 || h < 1) {  // minimised: nothing to draw, but the clock and camera go on
            loop.skip(*world, t);
            glfwWaitEventsTimeout(0.1);
            continue;
        }
        if (a.frames > 0 && frame == 0 && (w != windowW || h != windowH)) {
            // Frames follow the window; one the screen or window manager resized is not the
            // headless frame of the config, so say so rather than let a comparison puzzle.
            std::fprintf(stderr,
                         "skylit view: the window is %dx%d, not the config's %dx%d; frames are "
                         "rendered at %dx%d\n",
                         w, h, windowW, windowH, w, h);
        }
        embed::FrameRequest rq;
        rq.frame = frame;
        rq.t = t;
        rq.width = w;
        rq.height = h;
        rq.shading.mode = state.mode;
        // Each channel's share of the window: equal widths (the last takes the remainder).
        viewChannels = cfg.channels;
        for (std::size_t k = 0; k < nch; ++k) {
            const int x0 = static_cast<int>(static_cast<std::int64_t>(w) * static_cast<std::int64_t>(k) /
                                            static_cast<std::int64_t>(nch));
            const int x1 = static_cast<int>(static_cast<std::int64_t>(w) * static_cast<std::int64_t>(k + 1) /
                                            static_cast<std::int64_t>(nch));
            viewChannels[k].width = std::max(1, x1 - x0);
            viewChannels[k].height = h;
        }
        rq.channels = &viewChannels;
        if (gl) {
            rq.draw = [&glRenderer](const render::FrameDesc& desc, int dw, int dh) {
                glRenderer->render(desc, dw, dh);
                glRenderer->blitToWindow();
            };
        }
        const embed::FrameOutcome& out = loop.frame(*world, rq);
        if (!gl && nch == 1) presenter->present(loop.target().colour.data(), w, h);
        if (!gl && nch > 1) {
            // Side by side, row by row: channel k's rows at its column offset.
            composite.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
            int x0 = 0;
            for (std::size_t k = 0; k < nch; ++k) {
                const render::RenderTarget& ct = loop.channelTarget(k);
                for (int y = 0; y < h; ++y) {
                    std::copy_n(ct.colour.begin() + static_cast<std::ptrdiff_t>(y) * ct.width, ct.width,
                                composite.begin() + static_cast<std::ptrdiff_t>(y) * w + x0);
                }
                x0 += ct.width;
            }
            presenter->present(composite.data(), w, h);
        }
        const double frameMs = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
        frameMsSum += frameMs;
        totalMs += frameMs;
        ++totalFrames;
        frameMsMax = std::max(frameMsMax, frameMs);
        ++framesSinceTitle;

        const bool last = a.frames > 0 && frame + 1 == a.frames;
        if (state.screenshotRequested || (last && !a.screenshot.empty())) {
            state.screenshotRequested = false;
            std::filesystem::path path = a.screenshot;
            if (path.empty() || (!last && a.frames > 0)) {
                char name[48];
                std::snprintf(name, sizeof name, "view_%04d.png", shotCount++);
                path = std::filesystem::path(a.shots) / name;
            }
            writeScreenshot(path, w, h);
        }
        glfwSwapBuffers(window.handle());
        if (last) break;

        // The HUD, in the window title (four times a second): frame time against the budget,
        // the governor's tiers (without --governor every drawn object is at tier 0), the mode,
        // camera and clock.
        const double sinceTitle = std::chrono::duration<double>(Clock::now() - titleLast).count();
        if (sinceTitle >= 0.25) {
            char title[320];
            if (state.hud) {
                const double mean = frameMsSum / framesSinceTitle;
                // Without the governor: the objects drawn (the software renderer's count after
                // culling; the GL backend draws every item).
                std::string tiers = std::to_string(gl ? out.objectsPerTier[0] : out.render.objectsDrawn) + "/0/0/0";
                if (a.governor) {
                    tiers.clear();
                    for (const std::uint32_t n : out.objectsPerTier)
                        tiers += (tiers.empty() ? "" : "/") + std::to_string(n);
                }
                std::snprintf(title, sizeof title,
                              "skylit view | %s %s | %.1f ms (max %.1f) / budget %.1f ms%s | tiers %s | "
                              "%s | %s x%g%s",
                              gl ? "gl" : "soft", std::string(render::toString(state.mode)).c_str(), mean, frameMsMax,
                              cfg.frameBudgetMs, frameMsMax > cfg.frameBudgetMs ? " MISS" : "", tiers.c_str(),
                              std::string(scene::toString(state.camera ? state.camera->mode : cfg.camera.mode)).c_str(),
                              t.toIso8601Utc(1).c_str(), state.speed, state.paused ? " paused" : "");
            } else {
                std::snprintf(title, sizeof title, "skylit view");
            }
            glfwSetWindowTitle(window.handle(), title);
            titleLast = Clock::now();
            frameMsSum = frameMsMax = 0.0;
            framesSinceTitle = 0;
        }
    }
    if (totalFrames > 0) {
        std::fprintf(stderr,
                     "skylit view: %lld frames, mean %.2f ms (sim, scene, render, present; budget "
                     "%.1f ms)\n",
                     static_cast<long long>(totalFrames), totalMs / static_cast<double>(totalFrames),
                     cfg.frameBudgetMs);
    }
    if (live) printLiveInputs(live->report(world.get()));
}

}  // namespace

void registerViewCommand(CLI::App& root, int& exitCode) {
    auto a = std::make_shared<ViewArgs>();
    auto* view = root.add_subcommand(
        "view",
        "The scene in a window (GLFW, OpenGL 3.3 core): the same sim loop as `run`, on the wall "
        "clock.\n"
        "The software backend presents the CPU renderer's frame 1:1; --backend gl draws the same "
        "modes in\n"
        "GLSL. With --frames N the clock is run's virtual one, and --screenshot FILE saves frame "
        "N-1 as\n"
        "read back from the window (equal to `skylit run`'s frame N-1 with the software backend).\n"
        "Needs a display: use `skylit run` headless, or xvfb-run -a skylit view ... See "
        "docs/view.md.");
    auto* cfgOpt =
        view->add_option("CONFIG", a->config, "Scene file; when absent, the embedded default")->capture_default_str();
    view->add_flag("--embedded", a->embedded, "View the built-in default scene");
    view->add_option("--set", a->sets, "Override a scene key: section.key=value (repeatable)");
    view->add_option("--backend", a->backend, "soft (the CPU renderer) or gl (GLSL 3.30)")
        ->check(CLI::IsMember({"soft", "gl"}))
        ->capture_default_str();
    view->add_option("--mode", a->mode, "Shading mode of the objects at start (M cycles it)")->capture_default_str();
    view->add_option("--frames", a->frames,
                     "Render frames 0..N-1 on the virtual clock of `skylit run`, then exit (0: "
                     "until closed)")
        ->check(CLI::Range(0, 100000000));
    view->add_option("--screenshot", a->screenshot,
                     "With --frames: save the last frame, read back from the window, as this PNG; else "
                     "where P saves");
    view->add_option("--shots", a->shots, "Folder for screenshots taken with P")->capture_default_str();
    view->add_option("--keys", a->keys,
                     "Letters pressed before the first frame, upper case with Shift (e.g. mmT: M, M, Shift+T)");
    view->add_flag("--governor", a->governor,
                   "Software backend: hold the frame budget with run's governor (the HUD shows its tiers)");
    view->add_flag("--no-vsync", a->noVsync, "Swap without waiting for the vertical blank");
    view->add_option("--background", a->background,
                     "Software backend's sky and ground: cells (fast: shaded every 4 pixels, interpolated) "
                     "or per-pixel (the reference, as the gl backend draws them)")
        ->check(CLI::IsMember({"cells", "per-pixel"}))
        ->capture_default_str();
    view->add_option("--threads", a->threads, "Software render threads (0: all cores)")->check(CLI::Range(0, 256));
    view->add_option("--channel", a->channel,
                     "Show only the scene's channel of this view id ([[channels]], docs/channels.md); "
                     "without it, every channel side by side (software backend)")
        ->check(CLI::Range(0, 65535));
    view->add_option("--listen", a->listen,
                     "native-fdm:udp:[HOST:]PORT[,from=ADDR[:PORT]]: drive the scene's k-th object "
                     "from the k-th FlightGear native-FDM stream (repeatable; docs/live-input.md); or "
                     "cigi:udp:[HOST:]PORT[,reply=ADDR:PORT]: be a CIGI 3.3 image generator, its "
                     "entities driving the next objects in the order they first appear (docs/cigi.md)");
    view->footer(
        "\nKeys:\n"
        "  M / Shift+M     next / previous shading mode (flat, gouraud, phong, lighttex, "
        "lighttex-split)\n"
        "  C / Shift+C     next / previous camera (chase, cockpit, orbit, tower); R: the scene's "
        "camera\n"
        "  Space           pause / resume\n"
        "  Right / Left    seek +5 s / -5 s (with Shift: 60 s)\n"
        "  Up / Down       speed x2 / /2 (1/64 .. 64)\n"
        "  T / Shift+T     time of day +1 h / -1 h (the sun moves, the aircraft do not)\n"
        "  H               HUD on / off (in the window title: frame time, budget, tiers, camera, "
        "clock)\n"
        "  P or F12        screenshot (PNG, read back from the window)\n"
        "  Esc or Q        quit\n"
        "Mouse: drag to orbit the target, wheel to zoom. The window resizes; frames follow its "
        "size.\n"
        "\nExamples:\n"
        "  skylit view config/default.toml\n"
        "  skylit view --backend gl --mode phong\n"
        "  xvfb-run -a skylit view --frames 30 --screenshot out/view/shot.png --set "
        "output.width=640 "
        "--set output.height=360\n");
    view->callback([a, cfgOpt, &exitCode] {
        runView(*a, cfgOpt->count() > 0);
        exitCode = 0;
    });
}

}  // namespace skylit::app
