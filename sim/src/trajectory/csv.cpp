// The CSV family, read through column maps looked up by header name (never by position:
// these layouts change between versions). Four maps, documented in docs/trajectories.md:
// skylit's own CSV, JSBSim output, the Garmin G1000 data log, and OpenSky state vectors.
// Units come from the map (feet and knots are converted), times are made absolute where
// the file allows (G1000 local time minus UTCOfst; OpenSky Unix seconds) and flagged
// relative where it does not (JSBSim sim seconds). JSBSim's geocentric latitude and
// radius-based "Altitude ASL" are turned into geodetic coordinates exactly, through ECEF.
#include <cmath>
#include <map>

#include "sim/geodesy.h"
#include "trajectory/common.h"

namespace skylit::sim::traj {
namespace {

constexpr double kFtToM = 0.3048;

struct Table {
    std::vector<std::string> names;
    std::map<std::string, std::size_t> byName;  // first occurrence wins
    long headerLine = 0;

    std::optional<std::size_t> find(std::initializer_list<std::string_view> candidates) const {
        for (auto c : candidates) {
            auto it = byName.find(std::string(c));
            if (it != byName.end()) return it->second;
        }
        return std::nullopt;
    }
};

// Splits a CSV row; a cell may be wrapped in double quotes (OpenSky callsigns), with ""
// for a quote inside. Cells are trimmed.
std::vector<std::string> splitRow(std::string_view row, char sep) {
    std::vector<std::string> cells;
    std::string cur;
    bool inQuotes = false;
    for (std::size_t i = 0; i < row.size(); ++i) {
        char c = row[i];
        if (inQuotes) {
            if (c == '"' && i + 1 < row.size() && row[i + 1] == '"') {
                cur += '"';
                ++i;
            } else if (c == '"') {
                inQuotes = false;
            } else {
                cur += c;
            }
        } else if (c == '"' && trim(cur).empty()) {
            cur.clear();
            inQuotes = true;
        } else if (c == sep) {
            cells.emplace_back(trim(cur));
            cur.clear();
        } else {
            cur += c;
        }
    }
    cells.emplace_back(trim(cur));
    return cells;
}

struct Cell {
    std::string_view text;
    std::size_t column;  // 0-based
};

class RowReader {
public:
    RowReader(LoadContext& ctx, const Table& table, const std::vector<std::string>& cells, long line)
        : ctx_(ctx), table_(table), cells_(cells), line_(line) {}
    // nullopt for an empty cell; throws nothing: a bad number is reported and flagged.
    std::optional<double> number(std::optional<std::size_t> col) {
        if (!col || *col >= cells_.size() || cells_[*col].empty()) return std::nullopt;
        auto v = parseDouble(cells_[*col]);
        if (!v) {
            bad_ = true;
            if (!reported_) {
                reported_ = true;
                ctx_.repair(RepairKind::Malformed, line_,
                            "column " + std::to_string(*col + 1) + " '" + table_.names[*col] + "' value " +
                                quoted(cells_[*col]) + " is not a number; row skipped");
            }
        }
        return v;
    }
    std::string_view text(std::optional<std::size_t> col) const {
        if (!col || *col >= cells_.size()) return {};
        return cells_[*col];
    }
    bool bad() const { return bad_; }
    long line() const { return line_; }

private:
    LoadContext& ctx_;
    const Table& table_;
    const std::vector<std::string>& cells_;
    long line_;
    bool bad_ = false;
    bool reported_ = false;
};

[[noreturn]] void missing(LoadContext& ctx, const Table& t, std::string_view what, std::string_view lookedFor) {
    ctx.fail(t.headerLine, 0, "no " + std::string(what) + " column (looked for: " + std::string(lookedFor) + ")");
}

// JSBSim: ECEF from geocentric latitude, longitude and "Altitude ASL", which JSBSim
// defines as the radius minus the ellipsoid's radius at that geocentric latitude.
Geodetic geodeticFromJsbsim(double latGcDeg, double lonDeg, double altAslM) {
    constexpr double a = kWgs84A, b = kWgs84A * (1.0 - kWgs84F);
    double phi = latGcDeg * M_PI / 180.0, lam = lonDeg * M_PI / 180.0;
    double c = std::cos(phi), s = std::sin(phi);
    double rSeaLevel = a * b / std::sqrt(b * b * c * c + a * a * s * s);
    double r = rSeaLevel + altAslM;
    return geodeticFromEcef({r * c * std::cos(lam), r * c * std::sin(lam), r * s});
}

std::optional<AltitudeRef> altRefFromText(std::string_view s) {
    if (iequals(s, "ellipsoid")) return AltitudeRef::Ellipsoid;
    if (iequals(s, "msl")) return AltitudeRef::Msl;
    if (iequals(s, "pressure-isa")) return AltitudeRef::PressureIsa;
    if (iequals(s, "baro")) return AltitudeRef::BaroCorrected;
    return std::nullopt;
}

}  // namespace

void loadCsv(std::string_view text, TrajectoryFormat format, LoadContext& ctx) {
    text = stripBom(text);
    LineReader reader(text);
    std::string_view raw;
    Table table;
    char sep = ',';
    // The header: the first line that is not a '#' comment (G1000 has two of those).
    while (reader.next(raw)) {
        std::string_view l = trim(raw);
        if (l.empty() || l[0] == '#') continue;
        if (format == TrajectoryFormat::CsvJsbsim && l.find('\t') != std::string_view::npos &&
            l.find(',') == std::string_view::npos)
            sep = '\t';  // JSBSim's TABULAR output
        table.names = splitRow(l, sep);
        table.headerLine = reader.lineNumber();
        break;
    }
    if (table.names.empty()) ctx.fail(reader.lineNumber(), 0, "no header row; expected column names");
    for (std::size_t i = 0; i < table.names.size(); ++i) {
        if (!table.byName.emplace(table.names[i], i).second && !table.names[i].empty())
            ctx.warn(table.headerLine, "duplicate column " + quoted(table.names[i]) + "; using the first");
    }

    // Column maps (see docs/trajectories.md).
    std::optional<std::size_t> cTime, cDate, cOffset, cLat, cLatGc, cLon, cAlt, cAltRef, cHead, cPitch, cRoll, cMagVar,
        cId, cName, cOnGround, cLastPos, cGeoAlt, cBaroAlt;
    AltitudeRef altRef = AltitudeRef::Msl;
    double altScale = 1.0;
    bool relative = false;
    switch (format) {
        case TrajectoryFormat::CsvProject:
            cTime = table.find({"t_utc"});
            cLat = table.find({"lat_deg"});
            cLon = table.find({"lon_deg"});
            cAlt = table.find({"h_m"});
            cAltRef = table.find({"alt_ref"});
            cHead = table.find({"heading_deg"});
            cPitch = table.find({"pitch_deg"});
            cRoll = table.find({"roll_deg"});
            // entity_id: a CIGI recording (`skylit listen cigi:`), one object per entity.
            cId = table.find({"object", "entity_id"});
            altRef = AltitudeRef::Ellipsoid;
            if (!cTime) missing(ctx, table, "time", "t_utc");
            if (!cLat) missing(ctx, table, "latitude", "lat_deg");
            if (!cLon) missing(ctx, table, "longitude", "lon_deg");
            if (!cAlt) missing(ctx, table, "height", "h_m");
            break;
        case TrajectoryFormat::CsvJsbsim:
            cTime = table.find({"Time"});
            cLat = table.find({"Latitude Geodetic (deg)", "position/lat-geod-deg"});
            cLatGc = table.find({"Latitude (deg)", "position/lat-gc-deg"});
            cLon = table.find({"Longitude (deg)", "position/long-gc-deg"});
            cAlt = table.find({"Altitude ASL (ft)", "position/h-sl-ft"});
            cRoll = table.find({"Phi (deg)", "attitude/phi-deg"});
            cPitch = table.find({"Theta (deg)", "attitude/theta-deg"});
            cHead = table.find({"Psi (deg)", "attitude/psi-deg"});
            altRef = AltitudeRef::Ellipsoid;
            altScale = kFtToM;
            relative = true;
            if (!cTime) missing(ctx, table, "time", "Time");
            if (!cLat && !cLatGc)
                missing(ctx, table, "latitude",
                        "Latitude Geodetic (deg), position/lat-geod-deg, Latitude (deg), position/lat-gc-deg");
            if (!cLon) missing(ctx, table, "longitude", "Longitude (deg), position/long-gc-deg");
            if (!cAlt) missing(ctx, table, "altitude", "Altitude ASL (ft), position/h-sl-ft");
            if (cLatGc)
                ctx.warn(table.headerLine, std::string("position from geocentric '") + table.names[*cLatGc] +
                                               "' and the radius-based 'Altitude ASL', converted to geodetic" +
                                               (cLat ? "; 'Latitude Geodetic' kept as a cross-check" : ""));
            ctx.warn(0, "JSBSim time is sim seconds with no date; counted from 2000-01-01T00:00:00Z");
            break;
        case TrajectoryFormat::CsvG1000:
            cDate = table.find({"Lcl Date"});
            cTime = table.find({"Lcl Time"});
            cOffset = table.find({"UTCOfst"});
            cLat = table.find({"Latitude"});
            cLon = table.find({"Longitude"});
            if ((cAlt = table.find({"AltGPS"}))) altRef = AltitudeRef::Ellipsoid;
            else if ((cAlt = table.find({"AltMSL"}))) altRef = AltitudeRef::Msl;
            else if ((cAlt = table.find({"AltB"}))) altRef = AltitudeRef::BaroCorrected;
            altScale = kFtToM;
            cPitch = table.find({"Pitch"});
            cRoll = table.find({"Roll"});
            cHead = table.find({"HDG"});
            cMagVar = table.find({"MagVar"});
            if (!cDate || !cTime) missing(ctx, table, "date/time", "Lcl Date, Lcl Time");
            if (!cLat) missing(ctx, table, "latitude", "Latitude");
            if (!cLon) missing(ctx, table, "longitude", "Longitude");
            if (!cAlt) missing(ctx, table, "altitude", "AltGPS, AltMSL, AltB");
            if (!cOffset) ctx.warn(table.headerLine, "times are local without a UTCOfst column; treated as UTC");
            if (cHead && !cMagVar)
                ctx.warn(table.headerLine, "HDG is magnetic and there is no MagVar column; used as true");
            break;
        case TrajectoryFormat::CsvOpenSky:
            cTime = table.find({"time"});
            cId = table.find({"icao24"});
            cLat = table.find({"lat"});
            cLon = table.find({"lon"});
            cName = table.find({"callsign"});
            cOnGround = table.find({"onground"});
            cLastPos = table.find({"lastposupdate"});
            cGeoAlt = table.find({"geoaltitude"});
            cBaroAlt = table.find({"baroaltitude"});
            if (!cTime) missing(ctx, table, "time", "time");
            if (!cId) missing(ctx, table, "aircraft", "icao24");
            if (!cLat) missing(ctx, table, "latitude", "lat");
            if (!cLon) missing(ctx, table, "longitude", "lon");
            if (!cGeoAlt && !cBaroAlt) missing(ctx, table, "altitude", "geoaltitude, baroaltitude");
            if (cGeoAlt)
                ctx.warn(0, "OpenSky geoaltitude tagged as ellipsoid height; its datum depends on the transponder");
            break;
        default: ctx.fail(0, 0, "not a CSV format");
    }
    if (relative) ctx.out().timeIsRelative = true;

    std::map<std::string, std::size_t> objectIndex;
    auto objectFor = [&](std::string id) -> TrajectoryObject& {
        auto [it, fresh] = objectIndex.try_emplace(id, ctx.out().objects.size());
        if (fresh) {
            ctx.countObject(0);
            ctx.out().objects.emplace_back();
            ctx.out().objects.back().id = id.empty() ? "1" : id;
        }
        return ctx.out().objects[it->second];
    };
    if (!cId) objectFor("");
    bool warnedGcCheck = false;
    const std::size_t ncols = table.names.size();
    while (reader.next(raw)) {
        long ln = reader.lineNumber();
        std::string_view l = trim(raw);
        if (l.empty() || l[0] == '#') continue;
        std::vector<std::string> cells = splitRow(l, sep);
        if (cells == table.names) {
            ctx.warn(ln, "header row repeated; skipped");
            continue;
        }
        // JSBSim and G1000 end rows with a trailing separator on some versions; tolerate
        // one extra empty cell, report anything else.
        if (cells.size() == ncols + 1 && cells.back().empty()) cells.pop_back();
        if (cells.size() != ncols) {
            ctx.repair(RepairKind::Malformed, ln,
                       std::to_string(cells.size()) + " cells, header has " + std::to_string(ncols) + "; row skipped");
            continue;
        }
        RowReader row(ctx, table, cells, ln);
        TrajectorySample s;
        s.line = ln;
        // Time.
        std::optional<Instant> t;
        if (format == TrajectoryFormat::CsvProject) {
            t = parseIsoInstant(row.text(cTime));
            if (!t) {
                ctx.repair(RepairKind::Malformed, ln,
                           "t_utc " + quoted(row.text(cTime)) + " is not ISO 8601 UTC; row skipped");
                continue;
            }
        } else if (format == TrajectoryFormat::CsvJsbsim) {
            auto sec = row.number(cTime);
            if (row.bad()) continue;
            if (!sec || std::fabs(*sec) > 1e10) {
                ctx.repair(RepairKind::InvalidFix, ln, "no usable Time; row skipped");
                continue;
            }
            const std::optional<Instant> tt = ctx.sampleTime(relativeTimeOrigin(), *sec, ln);
            if (!tt) continue;
            t = *tt;
        } else if (format == TrajectoryFormat::CsvG1000) {
            std::string_view d = row.text(cDate), tm = row.text(cTime), off = row.text(cOffset);
            if (d.empty() || tm.empty()) {
                ctx.repair(RepairKind::InvalidFix, ln, "empty Lcl Date or Lcl Time; row skipped");
                continue;
            }
            std::string iso = std::string(d) + "T" + std::string(tm);
            auto local = parseIsoInstant(iso + "Z");
            std::optional<double> offsetS = 0.0;
            if (!off.empty()) {
                // "+hh:mm" or "-hh:mm": local = UTC + offset.
                int sign = off[0] == '-' ? -1 : 1;
                std::string_view o = (off[0] == '+' || off[0] == '-') ? off.substr(1) : off;
                auto hh = parseDigits(o, 0, 2), mm = parseDigits(o, 3, 2);
                if (o.size() != 5 || o[2] != ':' || !hh || !mm) offsetS.reset();
                else offsetS = sign * (*hh * 3600.0 + *mm * 60.0);
            }
            if (!local || !offsetS) {
                ctx.repair(RepairKind::Malformed, ln,
                           "date/time " + quoted(iso) + " offset " + quoted(off) +
                               ": expected YYYY-MM-DD, HH:MM:SS, +hh:mm; row skipped");
                continue;
            }
            const std::optional<Instant> tt = ctx.sampleTime(*local, -*offsetS, ln);
            if (!tt) continue;
            t = *tt;
        } else {
            auto sec = row.number(cTime);
            if (row.bad()) continue;
            if (!sec || std::fabs(*sec) > 1e11) {
                ctx.repair(RepairKind::InvalidFix, ln, "no usable time; row skipped");
                continue;
            }
            try {
                t = Instant::fromUnixSeconds(*sec);
            } catch (const InputError&) {
                ctx.repair(RepairKind::Malformed, ln, "time out of range; row skipped");
                continue;
            }
        }
        s.t = *t;
        // Position.
        auto lat = row.number(cLat), latGc = row.number(cLatGc), lon = row.number(cLon);
        std::optional<double> alt;
        s.altRef = altRef;
        if (format == TrajectoryFormat::CsvOpenSky) {
            alt = row.number(cGeoAlt);
            s.altRef = AltitudeRef::Ellipsoid;
            if (!alt) {
                alt = row.number(cBaroAlt);
                s.altRef = AltitudeRef::PressureIsa;
            }
        } else {
            alt = row.number(cAlt);
        }
        if (cAltRef && !row.text(cAltRef).empty()) {
            auto r = altRefFromText(row.text(cAltRef));
            if (!r) {
                ctx.repair(RepairKind::Malformed, ln,
                           "alt_ref " + quoted(row.text(cAltRef)) +
                               ": expected ellipsoid, msl, pressure-isa or baro; row skipped");
                continue;
            }
            s.altRef = *r;
        }
        auto head = row.number(cHead), pitch = row.number(cPitch), roll = row.number(cRoll);
        auto magVar = row.number(cMagVar);
        if (row.bad()) continue;
        bool haveLat = format == TrajectoryFormat::CsvJsbsim ? (latGc || lat) : lat.has_value();
        if (!haveLat || !lon || !alt) {
            ctx.repair(RepairKind::InvalidFix, ln,
                       "row without a full position (empty latitude, longitude or altitude) skipped");
            continue;
        }
        double latV = lat.value_or(0.0), lonV = *lon, altV = *alt * altScale;
        if (format == TrajectoryFormat::CsvJsbsim && latGc) {
            if (std::fabs(*latGc) > 90.0 || std::fabs(lonV) > 720.0) {
                ctx.repair(RepairKind::InvalidFix, ln, "latitude or longitude out of range; row skipped");
                continue;
            }
            Geodetic g = geodeticFromJsbsim(*latGc, lonV, altV);
            if (lat && std::fabs(g.latDeg - *lat) > 1e-4 && !warnedGcCheck) {
                warnedGcCheck = true;
                ctx.warn(ln, "converted geodetic latitude differs from 'Latitude Geodetic' by more than 1e-4°");
            }
            latV = g.latDeg;
            altV = g.heightM;
        }
        if (!(std::fabs(latV) <= 90.0) || !(std::fabs(lonV) <= 720.0)) {
            ctx.repair(RepairKind::InvalidFix, ln,
                       "latitude " + std::to_string(latV) + "° or longitude " + std::to_string(lonV) +
                           "° out of range; row skipped");
            continue;
        }
        s.latDeg = latV;
        s.lonDeg = normaliseLonDeg(lonV);
        s.heightM = altV;
        if (head && pitch && roll) {
            s.attitude = AttitudeSource::Recorded;
            s.headingDeg = *head + magVar.value_or(0.0);
            s.pitchDeg = *pitch;
            s.rollDeg = *roll;
        }
        std::string id;
        if (format == TrajectoryFormat::CsvOpenSky) {
            id = lower(row.text(cId));
            if (id.empty()) {
                ctx.repair(RepairKind::InvalidFix, ln, "empty icao24; row skipped");
                continue;
            }
            if (auto lp = row.number(cLastPos); lp && *lp < 1e11) {
                double age = s.t.secondsSince(Instant::fromUnixSeconds(*lp));
                if (age > 15.0) {
                    ctx.repair(RepairKind::InvalidFix, ln,
                               "stale position (" + std::to_string(static_cast<long>(age)) +
                                   " s after lastposupdate) dropped");
                    continue;
                }
            }
            std::string_view og = row.text(cOnGround);
            s.onGround = iequals(og, "true") || og == "1";
        } else if (cId) {
            id = std::string(row.text(cId));
        }
        TrajectoryObject& obj = objectFor(id);
        if (cName && obj.name.empty()) obj.name = std::string(trim(row.text(cName)));
        ctx.countSample(ln);
        obj.samples.push_back(s);
    }
}

}  // namespace skylit::sim::traj
