// The main job: embed::FrameLoop's frames over a range, on the virtual clock or paced to
// the wall clock, with the PNGs, the video, the PSNR samples and the profile around them
// (app/run.h says what is deterministic).
#include "app/run.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <thread>
#include <unordered_map>

#include "app/image_error.h"
#include "app/png_io.h"
#include "app/profile.h"
#include "base/error.h"
#include "embed/frame_loop.h"
#include "embed/governor.h"
#include "scene/scene_file.h"
#include "scene/world.h"
#include "sim/input_limits.h"

namespace skylit::app {

namespace {

using Clock = std::chrono::steady_clock;

// Resident memory is sampled again after this many frames: the renderer's arenas and the
// allocator's pools grow over the first frames as objects come into view (about 2 MB on
// the default scene), after which a long run should stay flat.
constexpr std::int64_t kSettledFrames = 1000;

// Resident set size in KiB from /proc/self/statm (0 where it cannot be read).
double residentKiB() {
    std::ifstream f("/proc/self/statm");
    long long pages = 0, resident = 0;
    if (!(f >> pages >> resident)) return 0.0;
    return static_cast<double>(resident) * static_cast<double>(sysconf(_SC_PAGESIZE)) / 1024.0;
}

// Creates `dir` and writes and removes a probe file in it, so that an output folder that
// cannot be written is reported before the World is built or a frame rendered.
void checkWritable(const std::filesystem::path& dir) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) throw InputError("--out " + dir.string() + ": cannot create the folder: " + ec.message());
    const auto probe = dir / ".skylit-write-probe";
    {
        std::ofstream f(probe);
        if (!(f << "probe") || !(f.flush())) {
            throw InputError("--out " + dir.string() + ": the folder cannot be written");
        }
    }
    std::filesystem::remove(probe, ec);
}

// Raw RGBA frames piped into ffmpeg. pclose's status is checked at the end: an encoder
// that failed is an error, not a silently missing file.
class VideoPipe {
public:
    VideoPipe(const std::filesystem::path& ffmpeg, const std::filesystem::path& mp4, int w, int h, double fps) {
        for (const auto& p : {ffmpeg.string(), mp4.string()}) {
            if (p.find('\'') != std::string::npos) throw InputError("--video: the path " + p + " contains a quote");
        }
        char size[64], rate[64];
        std::snprintf(size, sizeof size, "%dx%d", w, h);
        std::snprintf(rate, sizeof rate, "%.6g", fps);
        // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on "'" + std::string.
        std::string cmd(1, '\'');
        cmd.append(ffmpeg.string());
        cmd.append("' -loglevel error -y -f rawvideo -pix_fmt rgba -s ");
        cmd.append(size);
        cmd.append(" -r ");
        cmd.append(rate);
        cmd.append(" -i - -pix_fmt yuv420p '");
        cmd.append(mp4.string());
        cmd.push_back('\'');
        // A dead encoder must be a write error here, not a SIGPIPE that kills the run.
        std::signal(SIGPIPE, SIG_IGN);
        pipe_ = popen(cmd.c_str(), "w");
        if (!pipe_) throw std::runtime_error("--video: cannot start ffmpeg (" + cmd + ")");
        path_ = mp4;
    }
    ~VideoPipe() {
        if (pipe_) pclose(pipe_);
    }
    VideoPipe(const VideoPipe&) = delete;
    VideoPipe& operator=(const VideoPipe&) = delete;
    void write(const std::vector<std::uint32_t>& rgba) {
        if (std::fwrite(rgba.data(), sizeof(std::uint32_t), rgba.size(), pipe_) != rgba.size()) {
            throw std::runtime_error("--video: writing to ffmpeg failed (" + path_.string() + ")");
        }
    }
    void finish() {
        const int status = pclose(pipe_);
        pipe_ = nullptr;
        if (status != 0) throw std::runtime_error("--video: ffmpeg failed writing " + path_.string());
    }

private:
    std::FILE* pipe_ = nullptr;
    std::filesystem::path path_;
};

}  // namespace

scene::SceneConfig loadRunConfig(const RunOptions& o) {
    if (o.embedded || o.config.empty()) {
        const auto base = o.embeddedBaseDir.empty() ? std::filesystem::current_path() : o.embeddedBaseDir;
        return scene::parseSceneText(scene::embeddedDefaultScene(), "<embedded>", base, o.overrides, o.countScale);
    }
    if (!std::filesystem::exists(o.config)) throw InputError(o.config.string() + ": no such scene file");
    return scene::loadSceneFile(o.config, o.overrides, o.countScale);
}

void pickChannel(scene::SceneConfig& cfg, int id) {
    std::string ids;
    for (const scene::ChannelConfig& c : cfg.channels) {
        if (c.id == id) {
            const scene::ChannelConfig one = c;
            cfg.channels = {one};
            return;
        }
        ids += (ids.empty() ? "" : ", ") + std::to_string(c.id);
    }
    throw InputError("--channel " + std::to_string(id) + ": " + cfg.source +
                     " has no channel of that id; expected one of " + ids);
}

std::optional<std::filesystem::path> findOnPath(const std::string& name) {
    const char* path = std::getenv("PATH");
    if (!path) return std::nullopt;
    std::string dirs = path;
    std::size_t start = 0;
    while (start <= dirs.size()) {
        const std::size_t end = std::min(dirs.find(':', start), dirs.size());
        const std::filesystem::path candidate = std::filesystem::path(dirs.substr(start, end - start)) / name;
        if (end > start && access(candidate.c_str(), X_OK) == 0) return candidate;
        start = end + 1;
    }
    return std::nullopt;
}

std::pair<std::int64_t, std::int64_t> parseFrameRange(const std::string& flag, const std::string& text) {
    const auto colon = text.find(':');
    try {
        if (colon == std::string::npos) throw std::invalid_argument("no colon");
        std::size_t usedA = 0, usedB = 0;
        const std::string a = text.substr(0, colon), b = text.substr(colon + 1);
        const long long first = std::stoll(a, &usedA), last = std::stoll(b, &usedB);
        if (usedA != a.size() || usedB != b.size() || first < 0 || last < first) throw std::invalid_argument("range");
        return {first, last};
    } catch (const std::invalid_argument&) {
    } catch (const std::out_of_range&) {
    }
    throw InputError(flag + " '" + text + "': expected A:B, integers with 0 <= A <= B (both frames included)");
}

double parseCountScale(const std::string& text) {
    // strtod alone would take "nan", "inf", hex floats and leading blanks: only plain
    // decimals are a factor.
    const bool plain = !text.empty() && text.size() < 64 &&
                       text.find_first_not_of("0123456789.eE+-") == std::string::npos;
    char* end = nullptr;
    const double f = plain ? std::strtod(text.c_str(), &end) : 0.0;
    if (!plain || end != text.c_str() + text.size() || !std::isfinite(f) || !(f > 0.0)) {
        throw InputError("--scale-counts '" + text +
                         "': expected a finite factor > 0 (e.g. 0.1 for a tenth of every group's count)");
    }
    return f;
}

RunResult runScene(const RunOptions& o) {
    // --video without ffmpeg is a usage error, found before anything is loaded or drawn:
    // a run that renders for minutes and then cannot write its MP4 wastes those minutes.
    std::optional<std::filesystem::path> ffmpeg;
    if (o.video) {
        ffmpeg = findOnPath("ffmpeg");
        if (!ffmpeg)
            throw InputError(
                "--video needs ffmpeg on PATH (scripts/install-deps.sh installs it); "
                "none found, so nothing was rendered");
    }
    scene::SceneConfig cfg = loadRunConfig(o);
    if (o.frames) {
        if (*o.frames < 1) throw InputError("--frames " + std::to_string(*o.frames) + ": expected at least 1");
        cfg.output.frames = *o.frames;
    }
    const std::int64_t first = o.range ? o.range->first : 0;
    const std::int64_t last = o.range ? o.range->second : cfg.output.frames - 1;
    if (o.every < 0) throw InputError("--every: expected 0 or more");
    // The last frame's instant must be one the sim can hold; checked here, before any frame,
    // so that a huge --frames fails at once rather than hours into the run.
    const double lastOffsetS = static_cast<double>(last) / cfg.output.frameRateHz * cfg.time.rate;
    const auto lastT = cfg.time.startUtc.tryPlusSeconds(lastOffsetS);
    if (!lastT || lastT->utc().year > limits::kLastYear || lastT->utc().year < limits::kFirstYear)
        throw InputError("--frames: frame " + std::to_string(last) + " would be " + std::to_string(lastOffsetS) +
                         " s of sim time from the scene's start, outside " + std::to_string(limits::kFirstYear) + ".." +
                         std::to_string(limits::kLastYear) + "; expected fewer frames");
    // The channels to draw: every one of the scene's, or the one --channel names.
    const std::size_t channelsInScene = cfg.channels.size();
    if (o.channel) {
        pickChannel(cfg, *o.channel);
    } else if (o.viewChannel && !scene::defaultChannelOnly(cfg.channels)) {
        pickChannel(cfg, *o.viewChannel);
    }
    if (cfg.channels.size() > 1 && o.governor)
        throw InputError("--governor with " + std::to_string(cfg.channels.size()) +
                         " channels: expected one (the governor plans one view; pick one with --channel)");
    if (cfg.channels.size() > 1 && o.video)
        throw InputError("--video with " + std::to_string(cfg.channels.size()) +
                         " channels: expected one (pick one with --channel)");
    // A scene of several channels writes each one's frames to frames/ch<id>/, --channel or
    // not; a scene of one writes them to frames/ as it always did.
    std::vector<std::filesystem::path> frameDirs;
    for (const scene::ChannelConfig& c : cfg.channels) {
        frameDirs.push_back(channelsInScene > 1 ? o.out / "frames" / ("ch" + std::to_string(c.id)) : o.out / "frames");
    }
    if (o.writeProfile) checkWritable(o.out / "profile");
    if (o.every > 0)
        for (const auto& d : frameDirs) checkWritable(d);

    RunResult result;
    result.channelsInScene = channelsInScene;
    for (const scene::ChannelConfig& c : cfg.channels) {
        result.channelIds.push_back(c.id);
        result.channelSizes.emplace_back(c.width > 0 ? c.width : cfg.output.width,
                                         c.height > 0 ? c.height : cfg.output.height);
        result.channelTimes.emplace_back(cfg.frameBudgetMs);
    }
    result.source = cfg.source;
    result.width = result.channelSizes[0].first;  // the first channel's (the output's without [[channels]])
    result.height = result.channelSizes[0].second;
    result.budgetMs = cfg.frameBudgetMs;
    for (int t = 0; t < kGovernorTiers; ++t) result.tierNames.push_back(Governor::tierName(t));

    std::optional<ProfileWriter> profile;
    if (o.writeProfile)
        profile.emplace(o.out / "profile", result.channelIds.size() > 1 ? result.channelIds : std::vector<int>{});
    result.firstFrame = first;
    // Reserved before the RSS baseline so the vector does not reallocate mid-run; capped so a
    // huge --frames range does not ask for it all up front.
    result.frameTimes = FrameTimeRecorder(cfg.frameBudgetMs);
    std::unordered_map<std::uint32_t, int> lastDirection;  // per object, for reversals

    std::unique_ptr<VideoPipe> video;
    if (ffmpeg) {
        checkWritable(o.out);
        video = std::make_unique<VideoPipe>(*ffmpeg, o.out / "run.mp4", result.channelSizes[0].first,
                                            result.channelSizes[0].second, cfg.output.frameRateHz);
    }

    scene::World world(cfg);
    if (std::string models = world.modelSummary(); !models.empty()) result.notes.push_back(std::move(models));
    embed::FrameLoopOptions lo = embed::frameLoopOptions(o.threads, o.governor, cfg.frameBudgetMs, cfg.output.width,
                                                         cfg.output.height);
    lo.warmUp = true;  // the profile's first frame is no outlier
    std::optional<Clock::time_point> pacingStart;
    lo.afterWarmUp = [&] {
        result.rssAfterWarmupKiB = residentKiB();
        pacingStart = Clock::now();  // --realtime paces from here, after the warm-up
    };
    embed::FrameLoop loop(lo);
    if (o.poseSource) loop.setPoseSource(o.poseSource);
    if (o.snapshotObserver) loop.setSnapshotObserver(o.snapshotObserver);
    result.threads = loop.renderer().threadCount();
    render::RenderTarget reference;

    const double fps = cfg.output.frameRateHz;
    const std::int64_t total = last - first + 1;

    for (std::int64_t f = 0; f <= last; ++f) {
        const sim::Instant tf = world.instantOfFrame(f);
        if (f < first) {
            loop.skip(world, tf);  // replayed for the chase camera's history, not drawn
            continue;
        }
        const bool psnrFrame = o.governor && o.psnrEvery > 0 && (f - first) % o.psnrEvery == 0;
        embed::FrameRequest rq;
        rq.frame = f;
        rq.t = tf;
        rq.width = cfg.output.width;
        rq.height = cfg.output.height;
        rq.reference = psnrFrame ? &reference : nullptr;
        rq.channels = &cfg.channels;
        if (o.beforeFrame) o.beforeFrame();
        const auto wallUnix = std::chrono::system_clock::now();
        const embed::FrameOutcome& out = loop.frame(world, rq);
        const render::RenderTarget& target = loop.target();

        FrameRecord rec;
        rec.frame = f;
        rec.simTimeIso = tf.toIso8601Utc(3);
        rec.wallStartUs = out.wallStartUs;
        rec.wallUnixUs = std::chrono::duration_cast<std::chrono::microseconds>(wallUnix.time_since_epoch()).count();
        rec.hostFrame = o.hostFrame ? o.hostFrame() : -1;
        rec.simMs = out.poseMs + out.simMs;
        rec.sceneMs = out.sceneMs;
        rec.governorMs = out.governorMs;
        rec.predictedMs = out.predictedMs;
        rec.objectsPerTier = out.objectsPerTier;
        rec.objectsUnposed = out.objectsUnposed;
        rec.render = out.render;
        rec.totalMs = out.totalMs;
        for (std::size_t k = 0; k < out.channels.size(); ++k) {
            rec.channelRenderMs.push_back(out.channels[k].totalMs);
            result.channelTimes[k].add(out.channels[k].totalMs);
        }
        if (f == first) result.warmupMs = loop.warmupMs();
        if (psnrFrame) {
            const ImageError e = compareImages(reference.colour, target.colour, {});
            result.psnr.push_back({f, e.psnrDb, e.meanAbs, e.maxAbs});
        }
        if (o.every > 0 && f % o.every == 0) {
            char name[32];
            std::snprintf(name, sizeof name, "frame_%06lld.png", static_cast<long long>(f));
            for (std::size_t k = 0; k < frameDirs.size(); ++k) {
                const render::RenderTarget& ct = loop.channelTarget(k);
                const auto path = frameDirs[k] / name;
                writePng(path, ct.width, ct.height, ct.colour.data());
                result.written.push_back(path.string());
            }
        }
        if (video) video->write(target.colour);  // outside the frame's timing, as the PNGs
        if (o.keepFrames) result.frames.push_back(target.colour);
        for (const GovernorEvent& e : out.decisions) {
            const int dir = e.toTier > e.fromTier ? 1 : -1;
            int& lastDir = lastDirection[e.objectId];
            if (lastDir != 0 && lastDir != dir) ++result.governorReversals;
            lastDir = dir;
            ++result.governorDecisions;
            if (profile) profile->event(e);
            if (o.keepRecords) result.governorEvents.push_back(e);
        }
        result.frameTimes.add(rec.totalMs);
        if (f - first + 1 == kSettledFrames) result.rssSettledKiB = residentKiB();
        result.lastFrame = f;
        if (profile) profile->frame(rec);
        if (o.keepRecords) result.records.push_back(std::move(rec));
        if (o.progress) o.progress(f - first + 1, total);
        if (o.realtime) {
            // Each frame starts no earlier than its wall-clock time; a late frame is not
            // skipped, so sim time stays frame / fps and the frames are those of a virtual run.
            std::this_thread::sleep_until(*pacingStart +
                                          std::chrono::duration_cast<Clock::duration>(
                                              std::chrono::duration<double>(static_cast<double>(f - first + 1) / fps)));
        }
    }
    result.rssEndKiB = residentKiB();
    if (o.finishHook) o.finishHook(result);
    if (video) {
        video->finish();
        result.written.push_back((o.out / "run.mp4").string());
    }
    if (profile) {
        for (auto& p : profile->finish(result)) result.written.push_back(std::move(p));
    }
    return result;
}

}  // namespace skylit::app
