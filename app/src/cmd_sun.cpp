// `skylit sun`: the sun's direction for one observer and instant, or for every row of a
// CSV file. Rows are read whole and checked before anything is written, so a bad row
// leaves no partial output; the error names the file, line and column (exit code 2).
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "base/error.h"
#include "commands.h"
#include "sim/input_file.h"
#include "sim/sun.h"

namespace skylit::app {
namespace {

struct SunArgs {
    double lat = NAN, lon = NAN, height = 0.0;
    std::string utc, csvIn, csvOut, tier = "precise";
    double pressureHpa = 1010.0, temperatureC = 10.0;
};

// Splits one CSV line; double-quoted fields may hold commas and "" for a quote.
std::vector<std::string> splitCsv(const std::string& line) {
    std::vector<std::string> out(1);
    bool quoted = false;
    for (std::size_t i = 0; i < line.size(); ++i) {
        const char c = line[i];
        if (quoted) {
            if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
                out.back() += '"';
                ++i;
            } else if (c == '"') {
                quoted = false;
            } else {
                out.back() += c;
            }
        } else if (c == '"') {
            quoted = true;
        } else if (c == ',') {
            out.emplace_back();
        } else {
            out.back() += c;
        }
    }
    return out;
}

std::string trim(const std::string& s) {
    const auto b = s.find_first_not_of(" \t");
    if (b == std::string::npos) return "";
    return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

// A finite number filling the whole field, else an InputError at (file, line, column).
double parseNumber(const std::string& text, const std::string& file, long line, long column, const char* name) {
    const std::string t = trim(text);
    double v = 0.0;
    const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (t.empty() || ec != std::errc() || end != t.data() + t.size() || !std::isfinite(v))
        throw InputError(file, line, column, std::string("column ") + name + ": '" + text + "' is not a finite number");
    return v;
}

sim::SunTier parseTier(const std::string& s) {
    return s == "almanac" ? sim::SunTier::Almanac : sim::SunTier::Precise;
}

void checkLatitude(double lat, const std::string& file, long line, long column) {
    if (!(lat >= -90.0 && lat <= 90.0))
        throw InputError(file, line, column, "column lat_deg: " + std::to_string(lat) + " is outside -90..90");
}

void printOne(const SunArgs& a) {
    if (std::isnan(a.lat) || std::isnan(a.lon) || a.utc.empty())
        throw CLI::ValidationError("sun", "give --lat, --lon and --utc, or --csv IN --out OUT");
    checkLatitude(a.lat, "--lat", 0, 0);
    const sim::Instant t = sim::Instant::parseIso8601(a.utc);
    const sim::SunDirection d = sim::sunDirection({a.lat, a.lon, a.height}, t, parseTier(a.tier),
                                                  {a.pressureHpa, a.temperatureC});
    std::printf("utc                     %s\n", t.toIso8601Utc(9).c_str());
    std::printf("tier                    %s\n", a.tier.c_str());
    std::printf("azimuth_deg             %.17g\n", d.azimuthDeg);
    std::printf("elevation_deg           %.17g\n", d.elevationDeg);
    std::printf("apparent_elevation_deg  %.17g\n", d.apparentElevationDeg);
    std::printf("enu                     %.17g %.17g %.17g\n", d.enu.x, d.enu.y, d.enu.z);
    std::printf("ecef                    %.17g %.17g %.17g\n", d.ecef.x, d.ecef.y, d.ecef.z);
}

void runCsv(const SunArgs& a) {
    sim::requireRegularFile(a.csvIn, "a CSV with utc_iso,lat_deg,lon_deg,height_m");
    std::ifstream in(a.csvIn);
    if (!in) throw InputError(a.csvIn, 0, 0, "cannot open the input CSV");
    std::string line;
    long lineNo = 0;
    std::vector<std::string> header;
    while (header.empty() && std::getline(in, line)) {
        ++lineNo;
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (!trim(line).empty()) header = splitCsv(line);
    }
    if (header.empty())
        throw InputError(a.csvIn, lineNo, 0, "empty file: expected a header with utc_iso,lat_deg,lon_deg,height_m");
    const char* names[4] = {"utc_iso", "lat_deg", "lon_deg", "height_m"};
    std::size_t col[4];
    for (int k = 0; k < 4; ++k) {
        col[k] = header.size();
        for (std::size_t i = 0; i < header.size(); ++i)
            if (trim(header[i]) == names[k]) col[k] = i;
        if (col[k] == header.size())
            throw InputError(a.csvIn, lineNo, 0,
                             std::string("the header has no column ") + names[k] +
                                 " (needs utc_iso,lat_deg,lon_deg,height_m in any order)");
    }
    const sim::SunTier tier = parseTier(a.tier);
    const sim::Atmosphere air{a.pressureHpa, a.temperatureC};
    std::string out =
        "utc_iso,lat_deg,lon_deg,height_m,az_deg,el_deg,el_apparent_deg,enu_x,enu_y,enu_z,ecef_x,ecef_y,ecef_z\n";
    char buf[512];
    while (std::getline(in, line)) {
        ++lineNo;
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (trim(line).empty()) continue;
        const std::vector<std::string> f = splitCsv(line);
        for (int k = 0; k < 4; ++k)
            if (col[k] >= f.size())
                throw InputError(a.csvIn, lineNo, static_cast<long>(col[k] + 1),
                                 std::string("missing column ") + names[k] + " (the row has " +
                                     std::to_string(f.size()) + " fields)");
        auto colNo = [&](int k) { return static_cast<long>(col[k] + 1); };
        sim::Instant t;
        try {
            t = sim::Instant::parseIso8601(trim(f[col[0]]));
        } catch (const InputError& e) {
            throw InputError(a.csvIn, lineNo, colNo(0), std::string("column utc_iso: ") + e.what());
        }
        const double lat = parseNumber(f[col[1]], a.csvIn, lineNo, colNo(1), "lat_deg");
        checkLatitude(lat, a.csvIn, lineNo, colNo(1));
        const double lon = parseNumber(f[col[2]], a.csvIn, lineNo, colNo(2), "lon_deg");
        const double h = parseNumber(f[col[3]], a.csvIn, lineNo, colNo(3), "height_m");
        const sim::SunDirection d = sim::sunDirection({lat, lon, h}, t, tier, air);
        // The four input columns are echoed as written, so that nothing read is altered.
        std::snprintf(buf, sizeof buf, ",%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", d.azimuthDeg,
                      d.elevationDeg, d.apparentElevationDeg, d.enu.x, d.enu.y, d.enu.z, d.ecef.x, d.ecef.y, d.ecef.z);
        out += trim(f[col[0]]) + "," + trim(f[col[1]]) + "," + trim(f[col[2]]) + "," + trim(f[col[3]]) + buf;
    }
    std::ofstream o(a.csvOut, std::ios::binary);
    if (!o) throw InputError(a.csvOut, 0, 0, "cannot open the output CSV for writing");
    o << out;
    if (!o) throw InputError(a.csvOut, 0, 0, "write failed");
}

}  // namespace

void registerSunCommand(CLI::App& root, int& exitCode) {
    auto args = std::make_shared<SunArgs>();
    auto* sub = root.add_subcommand(
        "sun",
        "The sun's topocentric direction: azimuth (from north, clockwise), geometric and apparent (refracted)\n"
        "elevation, and unit vectors in ENU and ECEF. Precise tier: within 1\" of IAU 2006/2000A (ERFA),\n"
        "1950-2100, UT1 = UTC. One point (--lat --lon [--height] --utc) or a CSV (--csv IN --out OUT) with\n"
        "columns utc_iso,lat_deg,lon_deg,height_m in any order; output has 17 significant digits.");
    sub->add_option("--lat", args->lat, "Geodetic latitude, degrees (WGS84), -90..90");
    sub->add_option("--lon", args->lon, "Longitude, degrees east");
    sub->add_option("--height", args->height, "Height above the WGS84 ellipsoid, metres")->capture_default_str();
    sub->add_option("--utc", args->utc, "Instant, ISO 8601: 2003-10-17T19:30:30Z, offsets +hh:mm allowed");
    auto* csv = sub->add_option("--csv", args->csvIn, "Input CSV with utc_iso,lat_deg,lon_deg,height_m");
    auto* out = sub->add_option("--out", args->csvOut, "Output CSV");
    csv->needs(out);
    out->needs(csv);
    csv->excludes("--lat")->excludes("--lon")->excludes("--utc");
    sub->add_option("--tier", args->tier, "precise (<= 1\") or almanac (< 60\", no table)")
        ->check(CLI::IsMember({"precise", "almanac"}))
        ->capture_default_str();
    sub->add_option("--pressure", args->pressureHpa, "Air pressure for refraction, hPa")->capture_default_str();
    sub->add_option("--temperature", args->temperatureC, "Air temperature for refraction, C")->capture_default_str();
    sub->callback([args, &exitCode] {
        if (!args->csvIn.empty()) {
            runCsv(*args);
        } else {
            printOne(*args);
        }
        exitCode = 0;
    });
}

}  // namespace skylit::app
