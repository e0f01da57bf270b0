// Tacview ACMI 2.x text loader. Decodes each `T=` line by its own field count (3, 5, 6 or
// 9; real DCS files mix them on one object), treats empty fields as "unchanged", keeps the
// last attitude across 3- and 5-field updates, joins backslash-continued values, honours
// escaped commas, and adds ReferenceLongitude/Latitude and ReferenceTime (any date, also
// before 1970) once the whole file is read, since the spec lets them appear anywhere in
// object 0. An object removed with `-id` that reappears starts a new lifespan: the gap
// between is marked, never bridged.
#include <cmath>
#include <map>
#include <string>

#include "trajectory/common.h"

namespace skylit::sim::traj {
namespace {

struct RawSample {
    double tRel;  // seconds after ReferenceTime
    double lon, lat, alt;
    bool hasAttitude;
    double roll, pitch, yaw;
    bool breakBefore;
    long line;
};

struct ObjectState {
    std::size_t index = 0;         // into objects
    std::array<double, 6> last{};  // lon, lat, alt, roll, pitch, yaw
    std::array<bool, 6> known{};
    bool removed = false;
    bool pendingBreak = false;
    bool warnedNoPosition = false;
};

struct RawObject {
    std::string id, name, type, colour;
    std::vector<RawSample> samples;
};

// Splits "a=b,c=d\,e" on unescaped commas and unescapes "\," and "\\".
std::vector<std::string> splitProperties(std::string_view s) {
    std::vector<std::string> out;
    std::string cur;
    for (std::size_t i = 0; i < s.size(); ++i) {
        char c = s[i];
        if (c == '\\' && i + 1 < s.size()) {
            cur += s[++i];
        } else if (c == ',') {
            out.push_back(std::move(cur));
            cur.clear();
        } else {
            cur += c;
        }
    }
    out.push_back(std::move(cur));
    return out;
}

std::optional<std::uint64_t> parseHexId(std::string_view s) {
    if (s.empty() || s.size() > 16) return std::nullopt;
    std::uint64_t v = 0;
    for (char c : s) {
        int d;
        if (c >= '0' && c <= '9') d = c - '0';
        else if (c >= 'a' && c <= 'f') d = c - 'a' + 10;
        else if (c >= 'A' && c <= 'F') d = c - 'A' + 10;
        else return std::nullopt;
        v = v * 16 + static_cast<std::uint64_t>(d);
    }
    return v;
}

// Does the line end in an odd number of backslashes (an escaped newline)?
bool continues(std::string_view line) {
    std::size_t n = 0;
    while (n < line.size() && line[line.size() - 1 - n] == '\\') ++n;
    return n % 2 == 1;
}

}  // namespace

void loadAcmiText(std::string_view text, LoadContext& ctx) {
    text = stripBom(text);
    LineReader reader(text);
    std::string_view raw;
    long headerLines = 0;
    while (headerLines < 2) {
        if (!reader.next(raw))
            ctx.fail(reader.lineNumber(), 0,
                     "expected 'FileType=text/acmi/tacview' and 'FileVersion=2.x' header lines");
        std::string_view l = trim(raw);
        if (headerLines == 0) {
            if (l != "FileType=text/acmi/tacview")
                ctx.fail(reader.lineNumber(), 1, "expected 'FileType=text/acmi/tacview', found " + quoted(l));
        } else {
            if (!startsWith(l, "FileVersion="))
                ctx.fail(reader.lineNumber(), 1, "expected 'FileVersion=2.x', found " + quoted(l));
            std::string_view v = l.substr(12);
            auto ver = parseDouble(v);
            if (!ver) ctx.fail(reader.lineNumber(), 13, "FileVersion " + quoted(v) + " is not a number");
            if (*ver < 2.0 || *ver >= 3.0)
                ctx.fail(reader.lineNumber(), 13, "FileVersion " + std::string(v) + " not supported (ACMI 2.x only)");
            if (*ver > 2.2 + 1e-9)
                ctx.warn(reader.lineNumber(),
                         "FileVersion " + std::string(v) + " is newer than 2.2; unknown features ignored");
        }
        ++headerLines;
    }

    std::vector<RawObject> objects;
    std::map<std::uint64_t, ObjectState> state;
    double refLon = 0, refLat = 0;
    bool haveRefLon = false, haveRefLat = false;
    std::optional<Instant> refTime;
    long refTimeLine = 0;
    double frameT = 0;
    bool frameOk = true;
    bool sawFrame = false;
    bool warnedMixedForms = false;
    std::array<long, 10> formCount{};
    std::string logical;

    while (reader.next(raw)) {
        long lineNo = reader.lineNumber();
        std::string_view line = raw;
        // Join continued values: the escaped newline becomes part of the value.
        if (continues(line)) {
            logical.assign(line.substr(0, line.size() - 1));
            bool closed = false;
            std::string_view more;
            while (reader.next(more)) {
                logical += '\n';
                if (continues(more)) {
                    logical.append(more.substr(0, more.size() - 1));
                } else {
                    logical.append(more);
                    closed = true;
                    break;
                }
            }
            if (!closed) ctx.warn(lineNo, "text value continues past end of file");
            line = logical;
        }
        std::string_view t = trim(line);
        if (t.empty() || startsWith(t, "//")) continue;
        if (t[0] == '#') {
            auto v = parseDouble(t.substr(1));
            // An offset beyond ~127 years cannot be an instant of a recording, and would
            // overflow the Instant's nanoseconds (found by fuzz_detect).
            constexpr double kMaxFrameSeconds = 4.0e9;
            if (!v) {
                ctx.repair(RepairKind::Malformed, lineNo,
                           "time frame " + quoted(t) + " is not a number; its records skipped");
                frameOk = false;
            } else if (!std::isfinite(*v) || std::fabs(*v) > kMaxFrameSeconds) {
                ctx.repair(RepairKind::Malformed, lineNo,
                           "time frame " + quoted(t) + " is outside +-4e9 s of ReferenceTime; its records skipped");
                frameOk = false;
            } else {
                frameT = *v;
                frameOk = true;
                sawFrame = true;
            }
            continue;
        }
        if (!frameOk) {
            ctx.repair(RepairKind::Malformed, lineNo, "record under a bad time frame skipped");
            continue;
        }
        if (t[0] == '-') {
            auto id = parseHexId(t.substr(1));
            if (!id) {
                ctx.repair(RepairKind::Malformed, lineNo, "removal " + quoted(t) + ": expected '-<hex id>'");
                continue;
            }
            auto it = state.find(*id);
            if (it == state.end()) ctx.warn(lineNo, "removal of unknown object " + std::string(t.substr(1)));
            else it->second.removed = true;
            continue;
        }
        std::size_t comma = t.find(',');
        std::string_view idText = t.substr(0, comma);
        auto id = parseHexId(idText);
        if (!id) {
            ctx.repair(RepairKind::Malformed, lineNo,
                       "object id " + quoted(idText) + " is not hexadecimal (up to 16 digits)");
            continue;
        }
        if (comma == std::string_view::npos) continue;  // an id with no properties
        auto props = splitProperties(t.substr(comma + 1));
        if (*id == 0) {
            for (const auto& p : props) {
                auto eq = p.find('=');
                if (eq == std::string::npos) continue;
                std::string_view key(p.data(), eq), val(p.data() + eq + 1, p.size() - eq - 1);
                if (key == "ReferenceTime") {
                    refTime = parseIsoInstant(trim(val));
                    refTimeLine = lineNo;
                    if (!refTime)
                        ctx.warn(lineNo, "ReferenceTime " + quoted(val) +
                                             " is not ISO 8601 (YYYY-MM-DDTHH:MM:SS[.sss]Z); ignored");
                } else if (key == "ReferenceLongitude" || key == "ReferenceLatitude") {
                    auto v = parseDouble(val);
                    if (!v) {
                        ctx.repair(RepairKind::Malformed, lineNo,
                                   std::string(key) + " " + quoted(val) + " is not a number");
                    } else if (key == "ReferenceLongitude") {
                        refLon = *v;
                        haveRefLon = true;
                    } else {
                        refLat = *v;
                        haveRefLat = true;
                    }
                }
            }
            continue;
        }
        auto [it, fresh] = state.try_emplace(*id);
        ObjectState& os = it->second;
        if (fresh) {
            ctx.countObject(lineNo);
            os.index = objects.size();
            char buf[20];
            std::snprintf(buf, sizeof buf, "%llx", static_cast<unsigned long long>(*id));
            objects.push_back({buf, "", "", "", {}});
        } else if (os.removed) {
            // A new lifespan: the object comes back after `-id`; do not bridge the gap.
            os.removed = false;
            os.pendingBreak = true;
        }
        RawObject& obj = objects[os.index];
        for (std::size_t pi = 0; pi < props.size(); ++pi) {
            const std::string& p = props[pi];
            auto eq = p.find('=');
            if (eq == std::string::npos) {
                ctx.repair(RepairKind::Malformed, lineNo, "property " + quoted(p) + ": expected Name=Value");
                continue;
            }
            std::string_view key(p.data(), eq), val(p.data() + eq + 1, p.size() - eq - 1);
            if (key == "Name") obj.name = std::string(val);
            else if (key == "Type") obj.type = std::string(val);
            else if (key == "Color") obj.colour = std::string(trim(val));
            if (key != "T") continue;
            auto fields = split(val, '|');
            std::size_t n = fields.size();
            if (n != 3 && n != 5 && n != 6 && n != 9) {
                ctx.repair(RepairKind::Malformed, lineNo,
                           "T has " + std::to_string(n) + " fields; expected 3, 5, 6 or 9");
                continue;
            }
            ++formCount[n];
            // Field slots in `last`: 0 lon, 1 lat, 2 alt, 3 roll, 4 pitch, 5 yaw. In the
            // 5-field form fields 4-5 are U/V, not attitude.
            static constexpr const char* kNames[6] = {"longitude", "latitude", "altitude", "roll", "pitch", "yaw"};
            std::size_t used = (n == 3 || n == 5) ? 3 : 6;
            bool bad = false;
            std::array<double, 6> next = os.last;
            std::array<bool, 6> nextKnown = os.known;
            for (std::size_t f = 0; f < used; ++f) {
                if (trim(fields[f]).empty()) continue;
                auto v = parseDouble(fields[f]);
                if (!v) {
                    ctx.repair(RepairKind::Malformed, lineNo,
                               "T field " + std::to_string(f + 1) + " (" + kNames[f] + ") " + quoted(fields[f]) +
                                   " is not a number");
                    bad = true;
                    break;
                }
                next[f] = *v;
                nextKnown[f] = true;
            }
            if (bad) continue;
            os.last = next;
            os.known = nextKnown;
            if (!(os.known[0] && os.known[1] && os.known[2])) {
                if (!os.warnedNoPosition) {
                    os.warnedNoPosition = true;
                    ctx.repair(RepairKind::InvalidFix, lineNo,
                               "object " + obj.id + " has no full position yet; hidden until one arrives");
                } else {
                    ctx.repair(RepairKind::InvalidFix, lineNo, "object " + obj.id + " still without a full position");
                }
                continue;
            }
            // Tacview reads an angle never given as 0 (ships send only yaw).
            bool att = os.known[3] || os.known[4] || os.known[5];
            ctx.countSample(lineNo);
            obj.samples.push_back({frameT, os.last[0], os.last[1], os.last[2], att, os.last[3], os.last[4], os.last[5],
                                   os.pendingBreak, lineNo});
            if (os.pendingBreak) {
                ctx.repair(RepairKind::Gap, lineNo, "object " + obj.id + " reappears after removal; not bridged");
                os.pendingBreak = false;
            }
        }
    }
    if (!sawFrame && objects.empty()) ctx.fail(reader.lineNumber(), 0, "no time frames ('#<seconds>') and no objects");

    int forms = (formCount[3] > 0) + (formCount[5] > 0) + (formCount[6] > 0) + (formCount[9] > 0);
    if (forms > 1 && !warnedMixedForms) {
        warnedMixedForms = true;
        ctx.warn(0, "T lines mix forms (3:" + std::to_string(formCount[3]) + ", 5:" + std::to_string(formCount[5]) +
                        ", 6:" + std::to_string(formCount[6]) + ", 9:" + std::to_string(formCount[9]) +
                        "); each decoded by its own field count");
    }
    Instant origin = refTime ? *refTime : relativeTimeOrigin();
    if (!refTime) {
        ctx.out().timeIsRelative = true;
        ctx.warn(0, "no ReferenceTime; times are relative, counted from 2000-01-01T00:00:00Z");
    }
    (void)refTimeLine;
    bool allSmall = true;
    for (auto& o : objects) {
        TrajectoryObject out;
        out.id = o.id;
        out.name = o.name;
        out.type = o.type;
        out.colour = o.colour;
        out.samples.reserve(o.samples.size());
        for (const RawSample& r : o.samples) {
            TrajectorySample s;
            const std::optional<Instant> t = ctx.sampleTime(origin, r.tRel, r.line);
            if (!t) continue;
            s.t = *t;
            s.latDeg = r.lat + refLat;
            double lon = r.lon + refLon;
            if (std::fabs(r.lat) > 10 || std::fabs(r.lon) > 10) allSmall = false;
            if (!(s.latDeg >= -90.0 && s.latDeg <= 90.0) || std::fabs(lon) > 720.0) {
                ctx.repair(RepairKind::InvalidFix, r.line,
                           "position lat " + std::to_string(s.latDeg) + "°, lon " + std::to_string(lon) +
                               "° out of range (after reference offsets)");
                continue;
            }
            s.lonDeg = normaliseLonDeg(lon);
            s.heightM = r.alt;
            s.altRef = AltitudeRef::Msl;
            if (r.hasAttitude) {
                s.attitude = AttitudeSource::Recorded;
                s.headingDeg = r.yaw;
                s.pitchDeg = r.pitch;
                s.rollDeg = r.roll;
            }
            s.segmentBreakBefore = r.breakBefore;
            s.line = r.line;
            out.samples.push_back(s);
        }
        ctx.out().objects.push_back(std::move(out));
    }
    if (!haveRefLon && !haveRefLat && allSmall && !objects.empty())
        ctx.warn(
            0,
            "no ReferenceLongitude/ReferenceLatitude and all coordinates are within ±10°; offsets may be missing (real-time stream?)");
}

}  // namespace skylit::sim::traj
