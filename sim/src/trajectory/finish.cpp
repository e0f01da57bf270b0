// Format detection by content, the public load entry points, and the rules every loader's
// output goes through, in this order, per object: (1) time order — a sample not later
// than the one kept before it is dropped, counted as a duplicate (same instant, the first
// kept) or a step back; (2) speed outliers, IGC and GPX only — a fix that implies more
// than maxSpeedMps from the last kept fix is dropped as invalid, and in every format a
// sample outside the plausible ranges of docs/limits.md (height, speed) is; (3) gaps — a step above
// max(minGapS, gapFactor × median step) splits the track (not ACMI, which sends states
// only on change); (4) derived attitude where the track has none. Objects left empty are
// removed with a warning; a file with nothing usable fails.
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#include "sim/geodesy.h"
#include "sim/input_file.h"
#include "sim/input_limits.h"
#include "trajectory/common.h"
#include "trajectory/derive.h"

namespace skylit::sim {

std::string_view toString(TrajectoryFormat f) {
    switch (f) {
        case TrajectoryFormat::AcmiText: return "acmi";
        case TrajectoryFormat::AcmiZip: return "acmi-zip";
        case TrajectoryFormat::Igc: return "igc";
        case TrajectoryFormat::Gpx: return "gpx";
        case TrajectoryFormat::CsvProject: return "csv";
        case TrajectoryFormat::CsvJsbsim: return "jsbsim-csv";
        case TrajectoryFormat::CsvG1000: return "g1000-csv";
        case TrajectoryFormat::CsvOpenSky: return "opensky-csv";
    }
    return "?";
}

std::optional<TrajectoryFormat> parseTrajectoryFormat(std::string_view name) {
    for (auto f : {TrajectoryFormat::AcmiText, TrajectoryFormat::AcmiZip, TrajectoryFormat::Igc, TrajectoryFormat::Gpx,
                   TrajectoryFormat::CsvProject, TrajectoryFormat::CsvJsbsim, TrajectoryFormat::CsvG1000,
                   TrajectoryFormat::CsvOpenSky}) {
        if (toString(f) == name) return f;
    }
    return std::nullopt;
}

std::string_view toString(AltitudeRef r) {
    switch (r) {
        case AltitudeRef::Ellipsoid: return "ellipsoid";
        case AltitudeRef::Msl: return "msl";
        case AltitudeRef::PressureIsa: return "pressure-isa";
        case AltitudeRef::BaroCorrected: return "baro";
    }
    return "?";
}

std::string_view toString(RepairKind k) {
    switch (k) {
        case RepairKind::Duplicate: return "duplicate";
        case RepairKind::StepBack: return "step_back";
        case RepairKind::InvalidFix: return "invalid_fix";
        case RepairKind::Malformed: return "malformed";
        case RepairKind::Gap: return "gap";
        case RepairKind::Flagged: return "flagged";
        case RepairKind::AttitudeFilled: return "attitude_filled";
        case RepairKind::Count_: break;
    }
    return "?";
}

bool TrajectoryObject::hasAttitude() const {
    return std::any_of(samples.begin(), samples.end(),
                       [](const TrajectorySample& s) { return s.attitude != AttitudeSource::None; });
}

bool TrajectoryObject::hasRecordedAttitude() const {
    return std::any_of(samples.begin(), samples.end(),
                       [](const TrajectorySample& s) { return s.attitude == AttitudeSource::Recorded; });
}

long Trajectory::dropped() const {
    long n = 0;
    for (std::size_t i = 0; i < kRepairKinds; ++i)
        if (isDrop(static_cast<RepairKind>(i))) n += repairs[i];
    return n;
}

std::optional<Instant> parseTrajectoryInstant(std::string_view text) {
    return traj::parseIsoInstant(text);
}

namespace {

std::string firstLine(std::string_view s) {
    s = traj::stripBom(s);
    auto nl = s.find_first_of("\r\n");
    return traj::quoted(s.substr(0, std::min<std::size_t>(nl, 60)));
}

}  // namespace

TrajectoryFormat detectTrajectoryFormat(std::string_view bytes, const std::string& file) {
    using namespace traj;
    if (bytes.empty()) throw InputError(file, 0, 0, "file is empty");
    if (startsWith(bytes, std::string_view("PK\x03\x04", 4))) return TrajectoryFormat::AcmiZip;
    if (startsWith(bytes, std::string_view("7z\xBC\xAF\x27\x1C", 6)))
        throw InputError(file, 0, 0, "7z archives are not supported; extract the .txt.acmi first");
    std::string_view text = stripBom(bytes);
    std::size_t lead = 0;
    while (lead < text.size() && std::strchr(" \t\r\n", text[lead]) && text[lead] != '\0') ++lead;
    text.remove_prefix(lead);
    if (startsWith(text, "FileType=text/acmi/tacview")) return TrajectoryFormat::AcmiText;
    std::string_view head = text.substr(0, 4096);
    if (startsWith(text, "<?xml") || startsWith(text, "<gpx") || head.find("<gpx") != std::string_view::npos)
        return TrajectoryFormat::Gpx;
    if (startsWith(text, "#airframe_info")) return TrajectoryFormat::CsvG1000;
    if (!text.empty() && text[0] == 'A' &&
        (head.find("\nHFDTE") != std::string_view::npos || head.find("\nB") != std::string_view::npos ||
         head.find("\nH") != std::string_view::npos))
        return TrajectoryFormat::Igc;
    // CSV family: read the first non-comment line as the header.
    LineReader reader(text);
    std::string_view line;
    while (reader.next(line)) {
        line = trim(line);
        if (line.empty() || line[0] == '#') continue;
        if (line.find("t_utc") != std::string_view::npos && line.find("lat_deg") != std::string_view::npos)
            return TrajectoryFormat::CsvProject;
        if (startsWith(line, "Time") &&
            (line.find("(deg)") != std::string_view::npos || line.find("position/") != std::string_view::npos))
            return TrajectoryFormat::CsvJsbsim;
        if (line.find("icao24") != std::string_view::npos) return TrajectoryFormat::CsvOpenSky;
        break;
    }
    if (startsWith(text, "FileType="))
        throw InputError(file, 1, 1, "expected 'FileType=text/acmi/tacview', found " + firstLine(text));
    throw InputError(file, 1, 0,
                     "unrecognised format (first line: " + firstLine(text) +
                         "); supported: ACMI 2.x (text or zip), IGC, GPX 1.0/1.1, skylit CSV, JSBSim CSV, "
                         "Garmin G1000 CSV, OpenSky state-vector CSV");
}

namespace traj {
namespace {

double chordM(const TrajectorySample& a, const TrajectorySample& b) {
    glm::dvec3 pa = ecefFromGeodetic({a.latDeg, a.lonDeg, a.heightM});
    glm::dvec3 pb = ecefFromGeodetic({b.latDeg, b.lonDeg, b.heightM});
    return glm::length(pb - pa);
}

void finishObject(TrajectoryObject& obj, TrajectoryFormat format, LoadContext& ctx) {
    const auto& opt = ctx.options();
    std::vector<TrajectorySample> kept;
    kept.reserve(obj.samples.size());
    bool speedFilter = format == TrajectoryFormat::Igc || format == TrajectoryFormat::Gpx;
    bool pendingBreak = false;
    // The last kept valid fix, tracked as samples are kept, so that the speed check below
    // costs O(1) a sample whatever the run of 'V' fixes before it.
    std::optional<std::size_t> lastValid;
    for (TrajectorySample& s : obj.samples) {
        if (s.segmentBreakBefore) pendingBreak = true;
        if (!(s.latDeg >= -90.0 && s.latDeg <= 90.0) || !std::isfinite(s.lonDeg) ||
            !(s.heightM >= limits::kMinPlausibleHeightM && s.heightM <= limits::kMaxPlausibleHeightM)) {
            char buf[160];
            std::snprintf(buf, sizeof buf,
                          "position %.6g deg, %.6g deg, %.6g m is outside the plausible range "
                          "(height %.0f..%.0f m, docs/limits.md); sample dropped",
                          s.latDeg, s.lonDeg, s.heightM, limits::kMinPlausibleHeightM, limits::kMaxPlausibleHeightM);
            ctx.repair(RepairKind::InvalidFix, s.line, "object " + obj.id + ": " + buf);
            continue;
        }
        if (!kept.empty()) {
            const TrajectorySample& prev = kept.back();
            if (s.t == prev.t) {
                ctx.repair(RepairKind::Duplicate, s.line,
                           "object " + obj.id + ": timestamp " + s.t.toIso8601Utc(3) + " repeats the sample at line " +
                               std::to_string(prev.line) + "; kept the first");
                continue;
            }
            if (s.t < prev.t) {
                ctx.repair(RepairKind::StepBack, s.line,
                           "object " + obj.id + ": time goes back " + std::to_string(prev.t.secondsSince(s.t)) +
                               " s (" + prev.t.toIso8601Utc(3) + " -> " + s.t.toIso8601Utc(3) + "); sample dropped");
                continue;
            }
            // Speeds are judged from the last kept valid fix: a 'V' fix's position is
            // itself doubtful, so a jump away from it says nothing about this one.
            const TrajectorySample* ref = lastValid ? &kept[*lastValid] : nullptr;
            // Every format: no aircraft or orbiting object is faster than this.
            if (ref) {
                const double dt = s.t.secondsSince(ref->t);
                const double d = chordM(*ref, s);
                if (d > limits::kMaxPlausibleSpeedMps * dt) {
                    ctx.repair(RepairKind::InvalidFix, s.line,
                               "object " + obj.id + ": jump of " + std::to_string(d / 1000.0) + " km in " +
                                   std::to_string(dt) + " s (above the plausible " +
                                   std::to_string(static_cast<long>(limits::kMaxPlausibleSpeedMps)) +
                                   " m/s, docs/limits.md); sample dropped");
                    continue;
                }
            }
            if (speedFilter && ref) {
                double dt = s.t.secondsSince(ref->t);
                double d = chordM(*ref, s);
                if (d > opt.maxSpeedMps * dt) {
                    ctx.repair(RepairKind::InvalidFix, s.line,
                               "object " + obj.id + ": jump of " + std::to_string(d / 1000.0) + " km in " +
                                   std::to_string(dt) + " s (above " + std::to_string(opt.maxSpeedMps) +
                                   " m/s); fix dropped");
                    continue;
                }
            }
        }
        s.segmentBreakBefore = pendingBreak && !kept.empty();
        pendingBreak = false;
        if (s.valid) lastValid = kept.size();
        kept.push_back(s);
    }
    obj.samples = std::move(kept);
    if (obj.samples.size() >= 3 && format != TrajectoryFormat::AcmiText && format != TrajectoryFormat::AcmiZip) {
        std::vector<double> steps;
        steps.reserve(obj.samples.size() - 1);
        for (std::size_t i = 1; i < obj.samples.size(); ++i)
            steps.push_back(obj.samples[i].t.secondsSince(obj.samples[i - 1].t));
        std::vector<double> sorted = steps;
        std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2), sorted.end());
        double median = sorted[sorted.size() / 2];
        double threshold = std::max(opt.minGapS, opt.gapFactor * median);
        for (std::size_t i = 1; i < obj.samples.size(); ++i) {
            if (steps[i - 1] > threshold && !obj.samples[i].segmentBreakBefore) {
                obj.samples[i].segmentBreakBefore = true;
                ctx.repair(RepairKind::Gap, obj.samples[i].line,
                           "object " + obj.id + ": gap of " + std::to_string(static_cast<long>(steps[i - 1])) +
                               " s (above " + std::to_string(threshold) + " s); track split");
            }
        }
    }
    if (opt.deriveAttitude && !obj.samples.empty()) {
        long missing = 0;
        for (const auto& s : obj.samples) missing += s.attitude == AttitudeSource::None;
        bool recorded = missing < static_cast<long>(obj.samples.size());
        if (missing > 0) {
            deriveAttitude(obj.samples, /*onlyMissing=*/recorded);
            if (recorded) {
                ctx.repair(RepairKind::AttitudeFilled, obj.samples.front().line,
                           "object " + obj.id + ": " + std::to_string(missing) +
                               " samples without recorded attitude; derived from the track");
                // repair() counted one; the count is per sample.
                ctx.out().repairs[static_cast<std::size_t>(RepairKind::AttitudeFilled)] += missing - 1;
            }
        }
    }
}

}  // namespace

void finishTrajectory(LoadContext& ctx) {
    Trajectory& t = ctx.out();
    std::vector<TrajectoryObject> kept;
    for (auto& obj : t.objects) {
        finishObject(obj, t.format, ctx);
        if (obj.samples.empty()) {
            ctx.warn(0, "object " + obj.id + " has no usable samples; left out");
            continue;
        }
        kept.push_back(std::move(obj));
    }
    t.objects = std::move(kept);
    if (t.objects.empty()) ctx.fail(0, 0, "no usable samples (need position and time)");
}

}  // namespace traj

Trajectory parseTrajectory(std::string_view bytes, const std::string& file, const TrajectoryLoadOptions& options) {
    Trajectory out;
    out.format = options.format ? *options.format : detectTrajectoryFormat(bytes, file);
    traj::LoadContext ctx(file, options, out);
    // Kept from the formatter: one row per format.
    // clang-format off
    switch (out.format) {
    case TrajectoryFormat::AcmiText: traj::loadAcmiText(bytes, ctx); break;
    case TrajectoryFormat::AcmiZip: traj::loadAcmiZip(bytes, ctx); break;
    case TrajectoryFormat::Igc: traj::loadIgc(bytes, ctx); break;
    case TrajectoryFormat::Gpx: traj::loadGpx(bytes, ctx); break;
    default: traj::loadCsv(bytes, out.format, ctx); break;
    }
    // clang-format on
    traj::finishTrajectory(ctx);
    ctx.flushSuppressed();
    return out;
}

Trajectory loadTrajectory(const std::string& path, const TrajectoryLoadOptions& options) {
    std::string bytes = readInputFile(path, limits::kMaxInputFileBytes, "kMaxInputFileBytes",
                                      "a recording (ACMI, IGC, GPX or CSV)");
    if (bytes.empty()) throw InputError(path, 0, 0, "file is empty");
    return parseTrajectory(bytes, path, options);
}

}  // namespace skylit::sim
