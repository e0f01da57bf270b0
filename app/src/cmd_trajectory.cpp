// `skylit trajectory info|sample`: load a recorded trajectory (any supported format,
// detected by content unless --format says otherwise) and print a JSON summary, or the
// interpolated state as CSV at a fixed rate or at the instants listed in a file. Bad
// input throws skylit::InputError (exit code 2); the output formats are those of
// docs/trajectories.md.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "app/trajectory_csv.h"
#include "base/error.h"
#include "commands.h"
#include "scene/model_map.h"
#include "sim/input_file.h"
#include "sim/trajectory.h"
#include "sim/trajectory_interp.h"

namespace skylit::app {
namespace {

using namespace skylit::sim;

struct CommonOptions {
    std::string file;
    std::string format;
    std::string gpxEle = "msl";
};

TrajectoryLoadOptions loadOptions(const CommonOptions& o) {
    TrajectoryLoadOptions opt;
    if (!o.format.empty()) {
        auto f = parseTrajectoryFormat(o.format);
        if (!f)
            throw InputError("--format " + o.format +
                             ": expected acmi, acmi-zip, igc, gpx, csv, jsbsim-csv, g1000-csv or opensky-csv");
        opt.format = *f;
    }
    if (o.gpxEle == "msl") opt.gpxElevationRef = AltitudeRef::Msl;
    else if (o.gpxEle == "baro") opt.gpxElevationRef = AltitudeRef::BaroCorrected;
    else if (o.gpxEle == "ellipsoid") opt.gpxElevationRef = AltitudeRef::Ellipsoid;
    else throw InputError("--gpx-ele " + o.gpxEle + ": expected msl, baro or ellipsoid");
    return opt;
}

void addCommon(CLI::App* sub, CommonOptions& o) {
    sub->add_option("FILE", o.file, "trajectory file (ACMI, IGC, GPX or CSV)")->required();
    sub->add_option("--format", o.format,
                    "skip detection: acmi, acmi-zip, igc, gpx, csv, jsbsim-csv, g1000-csv, opensky-csv");
    sub->add_option("--gpx-ele", o.gpxEle, "what GPX <ele> is measured from: msl (schema), baro, ellipsoid");
}

std::string altRefOf(const TrajectoryObject& obj) {
    std::map<AltitudeRef, long> n;
    for (const auto& s : obj.samples) ++n[s.altRef];
    if (n.size() == 1) return std::string(toString(n.begin()->first));
    return "mixed";
}

void runInfo(const CommonOptions& o) {
    Trajectory tr = loadTrajectory(o.file, loadOptions(o));
    nlohmann::ordered_json j;
    j["format"] = std::string(toString(tr.format));
    j["time_is_relative"] = tr.timeIsRelative;
    nlohmann::ordered_json objs = nlohmann::ordered_json::array();
    // What a scene would draw each object as, by the built-in model table alone (a scene
    // file's [[models.map]] may say otherwise); counted so nothing is left out unseen.
    const scene::ModelsConfig builtinModels;
    std::map<std::string, std::size_t> notDrawn;
    for (const auto& obj : tr.objects) {
        const scene::ModelRule* rule = scene::chooseModelRule(builtinModels, obj, tr.format);
        double latMin = 90, latMax = -90, lonMin = 180, lonMax = -180, hMin = INFINITY, hMax = -INFINITY;
        long segments = 1;
        for (const auto& s : obj.samples) {
            latMin = std::min(latMin, s.latDeg);
            latMax = std::max(latMax, s.latDeg);
            lonMin = std::min(lonMin, s.lonDeg);
            lonMax = std::max(lonMax, s.lonDeg);
            hMin = std::min(hMin, s.heightM);
            hMax = std::max(hMax, s.heightM);
            segments += s.segmentBreakBefore;
        }
        nlohmann::ordered_json jo;
        jo["id"] = obj.id;
        jo["name"] = obj.name;
        jo["type"] = obj.type;
        jo["colour"] = obj.colour;
        jo["drawn_as"] = !rule ? "the scene entry's model" : rule->drawn() ? rule->kind : "not drawn: " + rule->kind;
        if (rule && !rule->drawn()) ++notDrawn[rule->kind];
        jo["samples"] = obj.samples.size();
        jo["t_start"] = obj.samples.front().t.toIso8601Utc(3);
        jo["t_end"] = obj.samples.back().t.toIso8601Utc(3);
        jo["has_attitude"] = obj.hasRecordedAttitude();
        jo["attitude"] = obj.hasRecordedAttitude() ? "recorded" : obj.hasAttitude() ? "derived" : "none";
        jo["lat_min"] = latMin;
        jo["lat_max"] = latMax;
        jo["lon_min"] = lonMin;
        jo["lon_max"] = lonMax;
        jo["alt_min"] = hMin;
        jo["alt_max"] = hMax;
        jo["alt_ref"] = altRefOf(obj);
        jo["segments"] = segments;
        objs.push_back(jo);
    }
    j["objects"] = objs;
    nlohmann::ordered_json nd = nlohmann::ordered_json::object();
    for (const auto& [kind, n] : notDrawn) nd[kind] = n;
    j["not_drawn"] = nd;
    nlohmann::ordered_json warns = nlohmann::ordered_json::array();
    for (const auto& w : tr.warnings) warns.push_back({{"line", w.line}, {"message", w.message}});
    j["warnings"] = warns;
    j["dropped"] = tr.dropped();
    nlohmann::ordered_json rep;
    for (std::size_t i = 0; i < kRepairKinds; ++i)
        rep[std::string(toString(static_cast<RepairKind>(i)))] = tr.repairs[i];
    j["repairs"] = rep;
    std::string out = j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace);
    std::fwrite(out.data(), 1, out.size(), stdout);
    std::fputc('\n', stdout);
}

struct SampleOptions {
    CommonOptions common;
    std::string object;
    double rateHz = 0;
    std::string timesFile;
    std::string gaps = "hide";
};

std::vector<Instant> readTimes(const std::string& path) {
    sim::requireRegularFile(path, "a --times file, one ISO 8601 instant a line");
    std::ifstream in(path);
    if (!in) throw InputError(path, 0, 0, "cannot open the --times file");
    std::vector<Instant> times;
    std::string line;
    long n = 0;
    while (std::getline(in, line)) {
        ++n;
        while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
        if (line.empty() || line[0] == '#') continue;
        auto t = parseTrajectoryInstant(line);
        if (!t)
            throw InputError(path, n, 1,
                             "expected an ISO 8601 UTC instant (e.g. 2020-12-26T21:04:15.365Z), found '" + line + "'");
        times.push_back(*t);
    }
    return times;
}

void runSample(const SampleOptions& o) {
    Trajectory tr = loadTrajectory(o.common.file, loadOptions(o.common));
    const TrajectoryObject* obj = nullptr;
    if (o.object.empty()) {
        obj = &tr.objects.front();
        if (tr.objects.size() > 1)
            std::fprintf(stderr, "skylit trajectory sample: %zu objects; sampling the first, '%s' (use --object)\n",
                         tr.objects.size(), obj->id.c_str());
    } else {
        for (const auto& x : tr.objects)
            if (x.id == o.object) obj = &x;
        if (!obj)
            throw InputError(o.common.file, 0, 0,
                             "no object with id '" + o.object + "' (see 'skylit trajectory info')");
    }
    GapPolicy gp = o.gaps == "hold" ? GapPolicy::Hold : GapPolicy::Hide;
    if (o.gaps != "hold" && o.gaps != "hide") throw InputError("--gaps " + o.gaps + ": expected hide or hold");
    TrajectoryInterpolator interp(*obj, gp);
    const char* header = kTrajectoryCsvHeader;
    if (!o.timesFile.empty()) {
        std::vector<Instant> times = readTimes(o.timesFile);  // all checked before any output
        std::fputs(header, stdout);
        for (const Instant& t : times) writeTrajectoryCsvRow(stdout, t, interp.at(t));
        return;
    }
    if (!(o.rateHz > 0) || !std::isfinite(o.rateHz) || o.rateHz > 1e6)
        throw InputError("--rate " + std::to_string(o.rateHz) + ": expected a rate in Hz in (0, 1e6]");
    std::fputs(header, stdout);
    double span = interp.end().secondsSince(interp.start());
    auto count = static_cast<long long>(std::floor(span * o.rateHz + 1e-9)) + 1;
    for (long long k = 0; k < count; ++k) {
        Instant t = interp.start().plusSeconds(static_cast<double>(k) / o.rateHz);
        writeTrajectoryCsvRow(stdout, t, interp.at(t));
    }
}

}  // namespace

void registerTrajectoryCommand(CLI::App& root, int& exitCode) {
    auto* sub = root.add_subcommand("trajectory", "Load recorded flights: summary and interpolated samples");
    sub->require_subcommand(1);

    auto info = std::make_shared<CommonOptions>();
    auto* infoCmd = sub->add_subcommand("info", "Print a JSON summary of a trajectory file");
    addCommon(infoCmd, *info);
    infoCmd->callback([info, &exitCode] {
        runInfo(*info);
        exitCode = 0;
    });

    auto samp = std::make_shared<SampleOptions>();
    auto* sampCmd = sub->add_subcommand("sample", "Print the interpolated state as CSV");
    addCommon(sampCmd, samp->common);
    sampCmd->add_option("--object", samp->object, "object id (default: the first)");
    auto* rate = sampCmd->add_option("--rate", samp->rateHz, "sample at this rate in Hz from the first sample");
    auto* times = sampCmd->add_option("--times", samp->timesFile, "file with one ISO 8601 instant per line");
    rate->excludes(times);
    sampCmd->add_option("--gaps", samp->gaps, "inside a gap: hide (empty row, default) or hold the last state");
    sampCmd->callback([samp, rate, times, &exitCode] {
        if (rate->count() == 0 && times->count() == 0) throw CLI::RequiredError("--rate or --times");
        runSample(*samp);
        exitCode = 0;
    });
}

}  // namespace skylit::app
