// skylit::Viewer (include/skylit/skylit.h): one frame is embed::FrameLoop's frame of the
// Scene's World at the Scene's current time, the frame loop `skylit run` draws with too
// (embed/frame_loop.h); then the optional copy into the caller's buffer. Stage times are
// the loop's.
#include <bit>
#include <chrono>
#include <cstring>

#include "embed/frame_loop.h"
#include "scene/scene_file.h"
#include "scene_impl.h"

namespace skylit {

static_assert(std::endian::native == std::endian::little,
              "framebuffer() hands out render's 0xAABBGGRR words as R, G, B, A bytes");

namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}

render::ShadingMode modeOf(Shading s) {
    switch (s) {
        case Shading::Flat: return render::ShadingMode::Flat;
        case Shading::Gouraud: return render::ShadingMode::Gouraud;
        case Shading::Phong: return render::ShadingMode::Phong;
        case Shading::LightTex: return render::ShadingMode::LightTex;
        case Shading::LightTexSplit: return render::ShadingMode::LightTexSplit;
    }
    throw Error("ViewerOptions.shading = " + std::to_string(static_cast<int>(s)) + ": expected a Shading value");
}

ViewerOptions checkedOptions(const ViewerOptions& o) {
    const auto side = [](int v, const char* what) {
        if (v < 1 || v > scene::kMaxOutputPx)
            throw Error(std::string("ViewerOptions.") + what + " = " + std::to_string(v) + ": expected [1, " +
                        std::to_string(scene::kMaxOutputPx) + "] pixels");
    };
    side(o.width, "width");
    side(o.height, "height");
    if (o.threads < 0 || o.threads > 1024)
        throw Error("ViewerOptions.threads = " + std::to_string(o.threads) + ": expected 0 (all cores) to 1024");
    if (!(o.budgetMs > 0.0 && o.budgetMs <= 10000.0))
        throw Error("ViewerOptions.budgetMs = " + std::to_string(o.budgetMs) + ": expected a value in (0, 10000]");
    (void)modeOf(o.shading);
    return o;
}

}  // namespace

struct Viewer::Impl {
    explicit Impl(const ViewerOptions& o)
        : options(checkedOptions(o)),
          loop(embed::frameLoopOptions(options.threads, options.governor, options.budgetMs, options.width,
                                       options.height)) {}

    void frame(Scene& scene);

    ViewerOptions options;
    embed::FrameLoop loop;
    std::int64_t frameIndex = 0;
    FrameStats stats;
};

void Viewer::Impl::frame(Scene& scene) {
    Scene::Impl& si = sceneImpl(scene);
    embed::FrameRequest rq;
    rq.frame = frameIndex;
    rq.t = si.t;
    rq.width = options.width;
    rq.height = options.height;
    rq.shading.mode = modeOf(options.shading);
    const embed::FrameOutcome& out = translateErrors(
        [&]() -> const embed::FrameOutcome& { return loop.frame(si.world, rq); });
    FrameStats s;
    s.frame = frameIndex;
    s.simMs = out.poseMs + out.simMs;
    s.sceneMs = out.sceneMs;
    s.governorMs = out.governorMs;
    s.objectsPerTier = out.objectsPerTier;
    s.predictedMs = out.predictedMs;
    for (const embed::GovernorEvent& e : out.decisions)
        s.decisions.push_back({e.objectId, e.fromTier, e.toTier, e.projectedPx, e.predictedMs, e.reason});
    const render::FrameStats& r = out.render;
    s.objectsMs = r.objectsMs;
    s.geometryMs = r.geometryMs;
    s.tilesMs = r.tilesMs;
    s.renderMs = r.totalMs;
    s.objectsDrawn = r.objectsDrawn;
    s.objectsCulled = r.objectsCulled;
    s.trianglesIn = r.trianglesIn;
    s.trianglesBinned = r.trianglesBinned;
    s.pixelsShaded = r.pixelsShaded;
    s.totalMs = out.totalMs;
    stats = std::move(s);
    ++frameIndex;
}

Scene::Impl& Viewer::sceneImpl(Scene& scene) {
    return *scene.impl_;
}

Viewer::Viewer(const ViewerOptions& options) : impl_(std::make_unique<Impl>(options)) {}
Viewer::~Viewer() = default;
Viewer::Viewer(Viewer&&) noexcept = default;
Viewer& Viewer::operator=(Viewer&&) noexcept = default;

const FrameStats& Viewer::render(Scene& scene) {
    impl_->frame(scene);
    return impl_->stats;
}

const FrameStats& Viewer::render(Scene& scene, std::span<std::uint8_t> rgba, std::size_t strideBytes) {
    const std::size_t w = static_cast<std::size_t>(impl_->options.width);
    const std::size_t h = static_cast<std::size_t>(impl_->options.height);
    const std::size_t rowBytes = 4 * w;
    if (strideBytes < rowBytes)
        throw Error("render: strideBytes = " + std::to_string(strideBytes) +
                    ": expected at least 4 * width = " + std::to_string(rowBytes));
    const std::size_t need = (h - 1) * strideBytes + rowBytes;
    if (rgba.size() < need)
        throw Error("render: the buffer has " + std::to_string(rgba.size()) + " bytes: expected at least " +
                    std::to_string(need) + " for " + std::to_string(w) + "x" + std::to_string(h) + " at stride " +
                    std::to_string(strideBytes));
    impl_->frame(scene);
    const auto tc = Clock::now();
    const std::span<const std::uint8_t> src = framebuffer();
    for (std::size_t y = 0; y < h; ++y) std::memcpy(rgba.data() + y * strideBytes, src.data() + y * rowBytes, rowBytes);
    impl_->stats.copyMs = msSince(tc);
    impl_->stats.totalMs += impl_->stats.copyMs;
    return impl_->stats;
}

std::span<const std::uint8_t> Viewer::framebuffer() const {
    const auto& c = impl_->loop.target().colour;
    // Bytes of the uint32 words (R in the low byte): unsigned char may alias any object.
    return {reinterpret_cast<const std::uint8_t*>(c.data()), c.size() * sizeof(std::uint32_t)};
}

int Viewer::width() const {
    return impl_->options.width;
}
int Viewer::height() const {
    return impl_->options.height;
}
const FrameStats& Viewer::lastStats() const {
    return impl_->stats;
}

std::string Viewer::tierName(int tier) {
    if (tier < 0 || tier >= embed::kGovernorTiers)
        throw Error("tierName(" + std::to_string(tier) + "): expected 0 to " +
                    std::to_string(embed::kGovernorTiers - 1));
    return embed::Governor::tierName(tier);
}

}  // namespace skylit
