// The run's profile files (app/profile.h): statistics, machine info, and the writers for
// frames.csv, summary.json, summary.md, trace.json and frametimes.svg.
#include "app/profile.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <unordered_map>

namespace skylit::app {

namespace {

// Writes `text` to dir/name through a temporary file renamed into place (atomic on POSIX
// within one folder), so an interrupted or failed write leaves the old file or none.
std::string writeAtomically(const std::filesystem::path& dir, const std::string& name, const std::string& text) {
    const auto path = dir / name;
    const auto tmp = dir / (name + ".tmp");
    {
        std::ofstream f(tmp, std::ios::binary);
        f << text;
        f.flush();
        if (!f) {
            std::error_code ec;
            std::filesystem::remove(tmp, ec);
            throw std::runtime_error("cannot write " + path.string() + " (disk full or not writable)");
        }
    }
    std::error_code ec;
    std::filesystem::rename(tmp, path, ec);
    if (ec) throw std::runtime_error("cannot rename " + tmp.string() + " to " + path.string() + ": " + ec.message());
    return path.string();
}

std::string fmt(const char* f, double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, f, v);
    return buf;
}

struct PsnrStats {
    double minDb = 0, meanDb = 0;
    std::size_t n = 0, identical = 0;
};
// Mean over the finite samples (identical frames have infinite PSNR and are counted apart).
PsnrStats psnrStats(const RunResult& r) {
    PsnrStats s;
    s.n = r.psnr.size();
    double sum = 0;
    std::size_t finite = 0;
    s.minDb = std::numeric_limits<double>::infinity();
    for (const auto& p : r.psnr) {
        s.minDb = std::min(s.minDb, p.psnrDb);
        if (std::isfinite(p.psnrDb)) {
            sum += p.psnrDb;
            ++finite;
        } else {
            ++s.identical;
        }
    }
    s.meanDb = finite ? sum / static_cast<double>(finite) : std::numeric_limits<double>::infinity();
    return s;
}

std::string csvHeader(const std::vector<int>& channelIds) {
    std::ostringstream o;
    o << "frame,sim_time_utc,sim_ms,scene_ms,governor_ms,render_objects_ms,render_geometry_ms,"
         "render_tiles_ms,render_total_ms,total_ms,triangles_in,triangles_binned,"
         "pixels_shaded,objects_drawn,objects_culled,governor_predicted_ms,host_frame,wall_unix_us";
    for (int t = 0; t < kGovernorTiers; ++t) o << ",tier" << t << "_objects";
    if (channelIds.size() > 1)
        for (int id : channelIds) o << ",ch" << id << "_render_ms";
    o << "\n";
    return o.str();
}

std::string csvLine(const FrameRecord& x, std::size_t channelColumns) {
    std::ostringstream o;
    char buf[512];
    const auto& s = x.render;
    std::snprintf(buf, sizeof buf,
                  "%lld,%s,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%llu,%llu,%llu,%llu,%llu,%.4f,%lld,%lld",
                  static_cast<long long>(x.frame), x.simTimeIso.c_str(), x.simMs, x.sceneMs, x.governorMs, s.objectsMs,
                  s.geometryMs, s.tilesMs, s.totalMs, x.totalMs, static_cast<unsigned long long>(s.trianglesIn),
                  static_cast<unsigned long long>(s.trianglesBinned), static_cast<unsigned long long>(s.pixelsShaded),
                  static_cast<unsigned long long>(s.objectsDrawn), static_cast<unsigned long long>(s.objectsCulled),
                  x.predictedMs, static_cast<long long>(x.hostFrame), static_cast<long long>(x.wallUnixUs));
    o << buf;
    for (int t = 0; t < kGovernorTiers; ++t) {
        o << ',' << (static_cast<std::size_t>(t) < x.objectsPerTier.size() ? x.objectsPerTier[std::size_t(t)] : 0u);
    }
    for (std::size_t k = 0; k < channelColumns; ++k) {
        std::snprintf(buf, sizeof buf, ",%.4f", k < x.channelRenderMs.size() ? x.channelRenderMs[k] : 0.0);
        o << buf;
    }
    o << "\n";
    return o.str();
}

nlohmann::json summaryJson(const RunResult& r) {
    const FrameTimeSummary s = r.frameTimes.summary();
    const MachineInfo m = machineInfo();
    nlohmann::json j;
    j["scene"] = r.source;
    j["width"] = r.width;
    j["height"] = r.height;
    j["threads"] = r.threads;
    j["frames"] = s.frames;
    j["first_frame"] = r.firstFrame;
    j["last_frame"] = r.lastFrame;
    j["frame_ms"] = {{"p50", s.p50},    {"p95", s.p95},   {"p99", s.p99},
                     {"p99_9", s.p999}, {"max", s.maxMs}, {"mean", s.meanMs}};
    j["low_1pct_fps"] = s.low1Fps;
    j["low_0_1pct_fps"] = s.low01Fps;
    j["budget_ms"] = s.budgetMs;
    j["warmup_ms"] = r.warmupMs;
    j["rss_kib"] = {{"after_warmup", r.rssAfterWarmupKiB},
                    {"after_1000_frames", r.rssSettledKiB},
                    {"end", r.rssEndKiB},
                    {"growth_after_1000_frames", r.rssSettledKiB > 0 ? r.rssEndKiB - r.rssSettledKiB : 0.0}};
    j["misses"] = s.misses;
    if (r.channelsInScene > 1 || r.channelIds.size() > 1) {
        nlohmann::json chans = nlohmann::json::array();
        for (std::size_t k = 0; k < r.channelIds.size(); ++k) {
            const FrameTimeSummary c = r.channelTimes[k].summary();
            chans.push_back({{"id", r.channelIds[k]},
                             {"width", r.channelSizes[k].first},
                             {"height", r.channelSizes[k].second},
                             {"render_ms", {{"p50", c.p50}, {"p99", c.p99}, {"mean", c.meanMs}, {"max", c.maxMs}}}});
        }
        j["channels"] = chans;
        j["channels_in_scene"] = r.channelsInScene;
    }
    j["governor"] = {{"decisions", r.governorDecisions}, {"reversals", r.governorReversals}, {"tiers", r.tierNames}};
    if (!r.psnr.empty()) {
        const PsnrStats p = psnrStats(r);
        nlohmann::json samples = nlohmann::json::array();
        for (const auto& x : r.psnr) {
            // JSON has no infinity: an identical frame is written as null.
            samples.push_back({{"frame", x.frame},
                               {"psnr_db", std::isfinite(x.psnrDb) ? nlohmann::json(x.psnrDb) : nlohmann::json()},
                               {"mean_abs", x.meanAbs},
                               {"max_abs", x.maxAbs}});
        }
        j["governor"]["error_cost"] = {
            {"samples", samples},
            {"min_psnr_db", std::isfinite(p.minDb) ? nlohmann::json(p.minDb) : nlohmann::json()},
            {"mean_psnr_db", std::isfinite(p.meanDb) ? nlohmann::json(p.meanDb) : nlohmann::json()},
            {"identical_frames", p.identical}};
    }
    if (!r.liveInputs.empty()) {
        nlohmann::json live = nlohmann::json::array();
        for (const auto& x : r.liveInputs) {
            nlohmann::json dropped = nlohmann::json::object();
            for (const auto& [reason, n] : x.dropped) dropped[reason] = n;
            live.push_back({{"spec", x.spec},
                            {"port", x.port},
                            {"object", x.object},
                            {"received", x.received},
                            {"accepted", x.accepted},
                            {"dropped", dropped},
                            {"restarts", x.restarts},
                            {"sender", x.sender},
                            {"render_delay_ms", x.renderDelayMs},
                            {"added_latency_ms", {{"mean", x.latencyMeanMs}, {"max", x.latencyMaxMs}}},
                            {"frames",
                             {{"interpolated", x.framesInterpolated},
                              {"extrapolated", x.framesExtrapolated},
                              {"held", x.framesHeld},
                              {"before_data", x.framesEarly + x.framesEmpty}}}});
        }
        j["live_input"] = live;
    }
    j["machine"] = {{"cpu", m.cpuModel},
                    {"cores", m.cores},
                    {"compiler", m.compiler},
                    {"build_type", m.buildType},
                    {"raster_kernel", m.rasterKernel}};
    return j;
}

std::string summaryMd(const RunResult& r) {
    const FrameTimeSummary s = r.frameTimes.summary();
    const MachineInfo m = machineInfo();
    std::ostringstream o;
    o << "# skylit run: " << r.source << "\n\n";
    o << r.width << "x" << r.height << ", " << s.frames << " frames";
    if (r.frameTimes.frames() > 0) o << " (" << r.firstFrame << ".." << r.lastFrame << ")";
    o << ", " << r.threads << " render threads.\n\n";
    o << summaryTable(r) << "\n";
    o << "Frame time is sim + scene + governor + render, wall clock. 1 % low: the fps of the mean "
         "of the "
         "slowest 1 % of frames. Before the first frame an untimed warm-up render built the light "
         "textures ("
      << fmt("%.1f", r.warmupMs) << " ms). Resident memory: " << fmt("%.0f", r.rssAfterWarmupKiB)
      << " KiB after the warm-up, " << fmt("%.0f", r.rssSettledKiB) << " KiB after 1000 frames, "
      << fmt("%.0f", r.rssEndKiB) << " KiB at the end.\n\n";
    if (!r.psnr.empty()) {
        const PsnrStats p = psnrStats(r);
        o << "## Governor error cost\n\n"
          << r.governorDecisions << " tier changes (" << r.governorReversals
          << " reversing an object's previous change). " << p.n
          << " sample frames rendered governed and ungoverned (every tier-0 object, full mesh): "
             "PSNR min "
          << fmt("%.2f", p.minDb) << " dB, mean " << fmt("%.2f", p.meanDb) << " dB (" << p.identical
          << " identical).\n\n| frame | PSNR dB | mean abs | max abs |\n|---:|---:|---:|---:|\n";
        for (const auto& x : r.psnr) {
            o << "| " << x.frame << " | " << fmt("%.2f", x.psnrDb) << " | " << fmt("%.3f", x.meanAbs) << " | "
              << x.maxAbs << " |\n";
        }
        o << "\n";
    }
    if (!r.liveInputs.empty()) {
        o << "## Live input\n\n| stream | object | received | accepted | dropped (why) | "
             "restarts | render delay ms | added latency mean / max ms | frames interp / extrap / "
             "held / before data |\n"
             "|---|---|---:|---:|---|---:|---:|---:|---|\n";
        for (const auto& x : r.liveInputs) {
            long dropped = 0;
            std::string why;
            for (const auto& [reason, n] : x.dropped) {
                dropped += n;
                if (n > 0) why += (why.empty() ? "" : ", ") + reason + " " + std::to_string(n);
            }
            o << "| " << x.spec << " | " << x.object << " | " << x.received << " | " << x.accepted << " | " << dropped
              << (why.empty() ? "" : " (" + why + ")") << " | " << x.restarts << " | " << fmt("%.1f", x.renderDelayMs)
              << " | " << fmt("%.1f", x.latencyMeanMs) << " / " << fmt("%.1f", x.latencyMaxMs) << " | "
              << x.framesInterpolated << " / " << x.framesExtrapolated << " / " << x.framesHeld << " / "
              << x.framesEarly + x.framesEmpty << " |\n";
        }
        o << "\n";
    }
    o << "## Machine\n\n- CPU: " << m.cpuModel << " (" << m.cores << " hardware threads)\n- Compiler: " << m.compiler
      << "\n- Build: " << m.buildType << "\n- Raster kernel: " << m.rasterKernel << "\n";
    return o.str();
}

// The trace's events one at a time, so trace.json is streamed during the run.
std::string traceFrame(const FrameRecord& x) {
    std::string out;
    double ts = x.wallStartUs;
    out += nlohmann::json({{"name", "frame " + std::to_string(x.frame)},
                           {"ph", "X"},
                           {"pid", 1},
                           {"tid", 1},
                           {"ts", ts},
                           {"dur", x.totalMs * 1000.0},
                           {"args", {{"sim_time", x.simTimeIso}}}})
               .dump();
    // The stages ran one after another; their spans are laid end to end from the frame's
    // start (the render stages from the render's start).
    const std::pair<const char*, double> stages[] = {{"sim", x.simMs},
                                                     {"scene", x.sceneMs},
                                                     {"governor", x.governorMs},
                                                     {"objects", x.render.objectsMs},
                                                     {"geometry", x.render.geometryMs},
                                                     {"tiles", x.render.tilesMs}};
    for (const auto& [name, ms] : stages) {
        out += ",\n";
        out += nlohmann::json({{"name", name}, {"ph", "X"}, {"pid", 1}, {"tid", 1}, {"ts", ts}, {"dur", ms * 1000.0}})
                   .dump();
        ts += ms * 1000.0;
    }
    return out;
}

std::string traceEvent(const GovernorEvent& e) {
    return nlohmann::json({{"name", "tier " + std::to_string(e.fromTier) + "->" + std::to_string(e.toTier)},
                           {"ph", "i"},
                           {"s", "t"},
                           {"pid", 1},
                           {"tid", 1},
                           {"ts", e.wallUs},
                           {"args",
                            {{"frame", e.frame},
                             {"object", e.objectId},
                             {"from", e.fromTier},
                             {"to", e.toTier},
                             {"projected_px", e.projectedPx},
                             {"predicted_ms", e.predictedMs},
                             {"reason", e.reason}}}})
        .dump();
}

// Text for an SVG element: the scene's name may hold <, > or & ("<embedded>").
std::string xmlText(const std::string& text) {
    std::string out;
    for (const char c : text) {
        switch (c) {
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '&': out += "&amp;"; break;
            default: out += c;
        }
    }
    return out;
}

std::string svg(const RunResult& r) {
    const auto& cols = r.frameTimes.columns();
    const double w = 900, h = 300, left = 50, right = 10, top = 20, bottom = 30;
    double maxMs = r.budgetMs * 1.25;
    for (const auto& c : cols) maxMs = std::max(maxMs, static_cast<double>(c.maxMs));
    const double n = static_cast<double>(std::max<std::size_t>(cols.size(), 2) - 1);
    auto x = [&](double i) { return left + (w - left - right) * i / n; };
    auto y = [&](double v) { return top + (h - top - bottom) * (1.0 - v / maxMs); };
    std::ostringstream o;
    o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << w << "\" height=\"" << h
      << "\" font-family=\"sans-serif\" font-size=\"11\">\n";
    o << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
    o << "<text x=\"" << left << "\" y=\"14\">" << xmlText(r.source) << ": frame time (ms) per frame";
    if (r.frameTimes.framesPerColumn() > 1) {
        o << ", " << r.frameTimes.framesPerColumn() << " frames a column (band: min to max, line: mean)";
    }
    o << "</text>\n";
    for (int k = 0; k <= 4; ++k) {
        const double v = maxMs * k / 4.0;
        o << "<line x1=\"" << left << "\" x2=\"" << w - right << "\" y1=\"" << y(v) << "\" y2=\"" << y(v)
          << "\" stroke=\"#ddd\"/><text x=\"4\" y=\"" << y(v) + 4 << "\">" << fmt("%.1f", v) << "</text>\n";
    }
    if (r.frameTimes.framesPerColumn() > 1) {
        // The band keeps the spikes that a mean alone would hide.
        o << "<polygon fill=\"#aec7e8\" stroke=\"none\" points=\"";
        for (std::size_t i = 0; i < cols.size(); ++i)
            o << fmt("%.1f", x(static_cast<double>(i))) << ',' << fmt("%.1f", y(cols[i].maxMs)) << ' ';
        for (std::size_t i = cols.size(); i-- > 0;)
            o << fmt("%.1f", x(static_cast<double>(i))) << ',' << fmt("%.1f", y(cols[i].minMs)) << ' ';
        o << "\"/>\n";
    }
    o << "<polyline fill=\"none\" stroke=\"#1f77b4\" stroke-width=\"1\" points=\"";
    for (std::size_t i = 0; i < cols.size(); ++i)
        o << fmt("%.1f", x(static_cast<double>(i))) << ','
          << fmt("%.1f", y(cols[i].sumMs / std::max<std::uint32_t>(cols[i].frames, 1))) << ' ';
    o << "\"/>\n";
    o << "<line x1=\"" << left << "\" x2=\"" << w - right << "\" y1=\"" << y(r.budgetMs) << "\" y2=\"" << y(r.budgetMs)
      << "\" stroke=\"#d62728\" stroke-dasharray=\"6,3\"/><text x=\"" << w - right - 120 << "\" y=\""
      << y(r.budgetMs) - 4 << "\" fill=\"#d62728\">budget " << fmt("%.1f", r.budgetMs) << " ms</text>\n";
    if (r.frameTimes.frames() > 0) {
        o << "<text x=\"" << left << "\" y=\"" << h - 8 << "\">frame " << r.firstFrame << "</text><text x=\""
          << w - right - 80 << "\" y=\"" << h - 8 << "\">frame " << r.lastFrame << "</text>\n";
    }
    o << "</svg>\n";
    return o.str();
}

}  // namespace

MachineInfo machineInfo() {
    MachineInfo m;
    m.cpuModel = "unknown";
    std::ifstream cpu("/proc/cpuinfo");
    for (std::string line; std::getline(cpu, line);) {
        if (line.rfind("model name", 0) == 0) {
            const auto colon = line.find(':');
            if (colon != std::string::npos) m.cpuModel = line.substr(line.find_first_not_of(' ', colon + 1));
            break;
        }
    }
    m.cores = std::thread::hardware_concurrency();
#if defined(__VERSION__)
    m.compiler = __VERSION__;
#else
    m.compiler = "unknown";
#endif
#if defined(NDEBUG) && defined(__OPTIMIZE__)
    m.buildType = "Release (NDEBUG, optimized)";
#elif defined(__OPTIMIZE__)
    m.buildType = "optimized with asserts (RelWithDebInfo-like)";
#else
    m.buildType = "Debug (not optimized)";
#endif
    // render's dispatcher rule (render/src/raster.cpp): AVX2 kernels when the CPU has
    // AVX2, FMA and BMI2 and SKYLIT_RASTER is not "baseline". Render does not export its
    // choice, so this repeats the rule; it assumes the build includes the AVX2 kernels.
    const char* force = std::getenv("SKYLIT_RASTER");
    const bool avx2 = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") && __builtin_cpu_supports("bmi2");
    m.rasterKernel = (avx2 && !(force && std::strcmp(force, "baseline") == 0)) ? "avx2" : "baseline (SSE2)";
    return m;
}

ProfileWriter::ProfileWriter(const std::filesystem::path& dir, const std::vector<int>& channelIds)
    : dir_(dir), channelColumns_(channelIds.size() > 1 ? channelIds.size() : 0) {
    std::error_code ec;
    std::filesystem::create_directories(dir_, ec);
    if (ec) throw std::runtime_error("cannot create " + dir_.string() + ": " + ec.message());
    csv_.open(dir_ / "frames.csv.tmp", std::ios::binary);
    trace_.open(dir_ / "trace.json.tmp", std::ios::binary);
    csv_ << csvHeader(channelIds);
    trace_ << "{\"displayTimeUnit\":\"ms\",\"traceEvents\":[\n"
              "{\"name\":\"process_name\",\"ph\":\"M\",\"pid\":1,\"args\":{\"name\":\"skylit "
              "run\"}},\n"
              "{\"name\":\"thread_name\",\"ph\":\"M\",\"pid\":1,\"tid\":1,\"args\":{\"name\":"
              "\"frame loop\"}}";
    check();
}

ProfileWriter::~ProfileWriter() {
    if (finished_) return;
    // An abandoned run leaves no half profile behind.
    csv_.close();
    trace_.close();
    std::error_code ec;
    std::filesystem::remove(dir_ / "frames.csv.tmp", ec);
    std::filesystem::remove(dir_ / "trace.json.tmp", ec);
}

void ProfileWriter::check() {
    if (!csv_)
        throw std::runtime_error("cannot write " + (dir_ / "frames.csv").string() + " (disk full or not writable)");
    if (!trace_)
        throw std::runtime_error("cannot write " + (dir_ / "trace.json").string() + " (disk full or not writable)");
}

void ProfileWriter::frame(const FrameRecord& record) {
    csv_ << csvLine(record, channelColumns_);
    trace_ << ",\n" << traceFrame(record);
    check();
}

void ProfileWriter::event(const GovernorEvent& e) {
    trace_ << ",\n" << traceEvent(e);
    check();
}

std::vector<std::string> ProfileWriter::finish(const RunResult& result) {
    trace_ << "\n]}\n";
    csv_.flush();
    trace_.flush();
    check();
    csv_.close();
    trace_.close();
    std::vector<std::string> paths;
    for (const char* name : {"frames.csv", "trace.json"}) {
        std::error_code ec;
        std::filesystem::rename(dir_ / (std::string(name) + ".tmp"), dir_ / name, ec);
        if (ec) throw std::runtime_error("cannot rename " + (dir_ / name).string() + ".tmp: " + ec.message());
        paths.push_back((dir_ / name).string());
    }
    paths.push_back(writeAtomically(dir_, "summary.json", summaryJson(result).dump(2) + "\n"));
    paths.push_back(writeAtomically(dir_, "frametimes.svg", svg(result)));
    paths.push_back(writeAtomically(dir_, "summary.md", summaryMd(result)));
    finished_ = true;
    return paths;
}

int profileExitCode(const RunResult& result) {
    return result.frameTimes.summary().p99 > result.budgetMs ? 3 : 0;
}

std::string summaryTable(const RunResult& r) {
    const FrameTimeSummary s = r.frameTimes.summary();
    std::ostringstream o;
    o << "| frames | p50 ms | p95 ms | p99 ms | p99.9 ms | max ms | mean ms | 1% low fps | 0.1% "
         "low fps | budget ms | misses |\n"
      << "|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n"
      << "| " << s.frames << " | " << fmt("%.2f", s.p50) << " | " << fmt("%.2f", s.p95) << " | " << fmt("%.2f", s.p99)
      << " | " << fmt("%.2f", s.p999) << " | " << fmt("%.2f", s.maxMs) << " | " << fmt("%.2f", s.meanMs) << " | "
      << fmt("%.1f", s.low1Fps) << " | " << fmt("%.1f", s.low01Fps) << " | " << fmt("%.1f", s.budgetMs) << " | "
      << s.misses << " |\n";
    // Several channels (or one picked from several): each one's render, the part of the
    // frame that is per view; the rest of the frame (sim, scene, governor) is shared.
    if (r.channelsInScene > 1 || r.channelIds.size() > 1) {
        o << "\n| channel | size | render p50 ms | render p99 ms | render mean ms |\n|---:|---|---:|---:|---:|\n";
        for (std::size_t k = 0; k < r.channelIds.size(); ++k) {
            const FrameTimeSummary c = r.channelTimes[k].summary();
            o << "| " << r.channelIds[k] << " | " << r.channelSizes[k].first << "x" << r.channelSizes[k].second << " | "
              << fmt("%.2f", c.p50) << " | " << fmt("%.2f", c.p99) << " | " << fmt("%.2f", c.meanMs) << " |\n";
        }
    }
    return o.str();
}

}  // namespace skylit::app
