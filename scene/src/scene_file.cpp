// The scene-file loader: toml++ parses, then a checker walks the document table by table.
// Each table is read through a TableReader that records every key it was asked for, so
// that whatever is left over is an unknown key, reported with the nearest known key by
// edit distance. Every value is checked for type and range where it is read, and every
// error carries the toml++ source region of the offending node. Overrides are parsed as
// TOML documents of their own ("a.b.c = value", named "--set a.b.c=value") and merged
// into the file's tree before the check, so their nodes carry their own source and an
// error in one names it. Before toml++ sees any text (file or override), a linear scan
// bounds its nesting by kMaxTomlDepth (toml++ recurses per level and a 300 000-deep key
// overflows the stack), and the file is read with readInputFile under kMaxSceneFileBytes,
// so a device or a directory is refused before it is read. After the check no setting is
// outside a documented range: object counts are bounded by kMaxSceneObjects, and the run
// (frames over the frame rate, times the time rate) ends within the years Instant holds.
#include "scene/scene_file.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include <toml++/toml.h>

#include "base/error.h"
#include "sim/input_file.h"
#include "sim/input_limits.h"

namespace skylit::scene {

std::string_view toString(MotionKind k) {
    switch (k) {
        case MotionKind::Static: return "static";
        case MotionKind::Circle: return "circle";
        case MotionKind::Line: return "line";
        case MotionKind::FigureEight: return "figure-eight";
        case MotionKind::Trajectory: return "trajectory";
    }
    return "?";
}

std::string_view toString(CameraMode m) {
    switch (m) {
        case CameraMode::Chase: return "chase";
        case CameraMode::Tower: return "tower";
        case CameraMode::Cockpit: return "cockpit";
        case CameraMode::Orbit: return "orbit";
    }
    return "?";
}

std::size_t editDistance(std::string_view a, std::string_view b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diag = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t up = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0u : 1u)});
            diag = up;
        }
    }
    return row[b.size()];
}

namespace {

constexpr std::string_view kOverridePrefix = "--set ";

// Refuses TOML nested deeper than kMaxTomlDepth, before toml++ parses it: its parser
// recurses once per level of arrays, inline tables and dotted keys, so depth is stack. The
// scan is linear and follows TOML's lexical structure just far enough: strings (basic,
// literal, both multi-line) and comments are skipped, brackets and braces of values are
// counted across lines, and the dots of each key (table headers included) are counted up
// to its '='. A key's depth is the enclosing table header's, plus its own dots, plus the
// open brackets and braces around it; any depth over the limit is an InputError at the
// line where it is reached. Malformed text is left for toml++ to report.
void checkNesting(std::string_view text, const std::string& name) {
    const int limit = limits::kMaxTomlDepth;
    long line = 1;
    std::size_t lineStart = 0;
    std::vector<char> open;      // '[' or '{' of values
    std::vector<int> savedDots;  // the key dots outside each of them
    int outerDots = 0;           // their sum
    int headerDepth = 0;         // levels of the last [table] header
    int keyDots = 0;
    bool expectKey = true;  // at a statement's start, or after '{' or ',' in an inline table
    bool inKey = false;
    auto fail = [&](std::size_t at, int depth) {
        const bool isOverride = name.rfind(kOverridePrefix, 0) == 0;
        throw InputError(name, isOverride ? 0 : line, isOverride ? 0 : static_cast<long>(at - lineStart + 1),
                         "nesting " + std::to_string(depth) +
                             " deep (tables, arrays, inline tables and dotted keys) is over the " +
                             limits::limitMessage("kMaxTomlDepth", static_cast<std::uint64_t>(limit)));
    };
    auto depthNow = [&] { return headerDepth + outerDots + static_cast<int>(open.size()) + keyDots + 1; };
    // Skips a string starting at i (at its quote); returns the index after it.
    auto skipString = [&](std::size_t i) {
        const char q = text[i];
        const bool multi = text.substr(i, 3) == std::string_view(q == '"' ? "\"\"\"" : "'''");
        std::size_t j = i + (multi ? 3 : 1);
        while (j < text.size()) {
            const char c = text[j];
            if (c == '\\' && q == '"') {
                if (j + 1 < text.size() && text[j + 1] == '\n') {  // a line-ending backslash
                    ++line;
                    lineStart = j + 2;
                }
                j += 2;
                continue;
            }
            if (c == '\n') {
                if (!multi) return j;  // unterminated: toml++ reports it
                ++line;
                lineStart = j + 1;
            }
            if (c == q) {
                if (!multi) return j + 1;
                if (text.substr(j, 3) == std::string_view(q == '"' ? "\"\"\"" : "'''")) {
                    j += 3;
                    while (j < text.size() && text[j] == q) ++j;  // up to two quotes end the content
                    return j;
                }
            }
            ++j;
        }
        return j;
    };
    std::size_t i = 0;
    while (i < text.size()) {
        const char c = text[i];
        if (c == '\n') {
            ++line;
            lineStart = i + 1;
            if (open.empty()) {
                expectKey = true;
                inKey = false;
                keyDots = 0;
                outerDots = 0;
                savedDots.clear();
            }
            ++i;
            continue;
        }
        if (c == ' ' || c == '\t' || c == '\r') {
            ++i;
            continue;
        }
        if (c == '#') {
            while (i < text.size() && text[i] != '\n') ++i;
            continue;
        }
        if (expectKey && open.empty() && c == '[') {
            // A table header: [a.b] or [[a.b]].
            std::size_t j = i + 1;
            if (j < text.size() && text[j] == '[') ++j;
            int dots = 0;
            while (j < text.size() && text[j] != ']' && text[j] != '\n') {
                if (text[j] == '"' || text[j] == '\'') {
                    j = skipString(j);
                    continue;
                }
                if (text[j] == '.' && ++dots + 1 > limit) fail(j, dots + 1);
                ++j;
            }
            headerDepth = dots + (text.substr(i, 2) == "[[" ? 2 : 1);
            expectKey = false;
            i = j;
            while (i < text.size() && text[i] == ']') ++i;
            continue;
        }
        if (c == '"' || c == '\'') {
            if (expectKey) inKey = true, expectKey = false;
            i = skipString(i);
            continue;
        }
        if (expectKey) inKey = true, expectKey = false;
        if (inKey) {
            if (c == '.') {
                ++keyDots;
                if (depthNow() > limit) fail(i, depthNow());
            } else if (c == '=') {
                inKey = false;
            }
            ++i;
            continue;
        }
        if (c == '[' || c == '{') {
            open.push_back(c);
            savedDots.push_back(keyDots);
            outerDots += keyDots;
            keyDots = 0;
            if (depthNow() > limit) fail(i, depthNow());
            if (c == '{') expectKey = true;
        } else if ((c == ']' || c == '}') && !open.empty()) {
            open.pop_back();
            outerDots -= savedDots.back();
            savedDots.pop_back();
            keyDots = 0;
        } else if (c == ',' && !open.empty() && open.back() == '{') {
            expectKey = true;
            keyDots = 0;
        }
        ++i;
    }
}

// The nearest candidate, if it is close enough to be a likely typo: within a third of the
// word's length (at least 2 edits), so "radius" suggests "radius_m" but "zzz" suggests nothing.
// The edit distance costs the product of the lengths, so a candidate that cannot be within
// the limit (the length difference alone exceeds it) or is over 1024 characters is not
// measured: a long unknown name must not take minutes to report.
std::string suggestion(std::string_view word, const std::vector<std::string>& candidates) {
    std::string best;
    std::size_t bestD = std::numeric_limits<std::size_t>::max();
    for (const auto& c : candidates) {
        const std::size_t longer = std::max(word.size(), c.size());
        const std::size_t gap = longer - std::min(word.size(), c.size());
        if (longer > 1024 || gap > std::max<std::size_t>(2, longer / 3)) continue;
        const std::size_t d = editDistance(word, c);
        if (d < bestD) bestD = d, best = c;
    }
    const std::size_t limit = std::max<std::size_t>(2, std::max(word.size(), best.size()) / 3);
    return bestD <= limit ? best : std::string();
}

std::string joinQuoted(const std::vector<std::string>& names) {
    std::string out;
    for (std::size_t i = 0; i < names.size(); ++i) {
        if (i) out += i + 1 == names.size() ? " or " : ", ";
        out += "\"" + names[i] + "\"";
    }
    return out;
}

std::string formatNumber(double v) {
    std::ostringstream s;
    s.precision(10);
    s << v;
    return s.str();
}

// Where a node came from. An override's nodes are named "--set a.b=v": their line and
// column are those of the one-line document the override was parsed as, which would only
// confuse, so they are dropped.
[[noreturn]] void failAt(const toml::source_region& where, const std::string& fallbackFile,
                         const std::string& message) {
    std::string file = where.path ? *where.path : fallbackFile;
    long line = static_cast<long>(where.begin.line), col = static_cast<long>(where.begin.column);
    if (file.rfind(kOverridePrefix, 0) == 0) line = col = 0;
    if (file.empty()) file = fallbackFile;
    throw InputError(file, line, col, message);
}

std::string typeName(const toml::node& n) {
    switch (n.type()) {
        case toml::node_type::table: return "a table";
        case toml::node_type::array: return "an array";
        case toml::node_type::string: return "a string";
        case toml::node_type::integer: return "an integer";
        case toml::node_type::floating_point: return "a float";
        case toml::node_type::boolean: return "a boolean";
        case toml::node_type::date: return "a date";
        case toml::node_type::time: return "a time";
        case toml::node_type::date_time: return "a date-time";
        default: return "nothing";
    }
}

// A closed or half-open interval for a number, with its unit for messages.
struct Range {
    double lo = -std::numeric_limits<double>::infinity();
    double hi = std::numeric_limits<double>::infinity();
    bool loOpen = false, hiOpen = false;
    const char* unit = "";
    bool contains(double v) const { return (loOpen ? v > lo : v >= lo) && (hiOpen ? v < hi : v <= hi); }
    std::string describe() const {
        std::string s = loOpen ? "(" : "[";
        s += std::isinf(lo) ? "-inf" : formatNumber(lo);
        s += ", ";
        s += std::isinf(hi) ? "inf" : formatNumber(hi);
        s += hiOpen ? ")" : "]";
        if (*unit) s += std::string(" ") + unit;
        return s;
    }
};
Range closed(double lo, double hi, const char* unit = "") {
    return {lo, hi, false, false, unit};
}
Range openLo(double lo, double hi, const char* unit = "") {
    return {lo, hi, true, false, unit};
}

// Reads one table. Every key asked for (found or not) becomes a known key; finish()
// reports the first key present but never asked for, with a suggestion among the known.
class TableReader {
public:
    TableReader(const toml::table& table, std::string path, const std::string& file)
        : t_(table), path_(std::move(path)), file_(file) {}
    TableReader(const TableReader&) = delete;
    TableReader& operator=(const TableReader&) = delete;

    const std::string& path() const { return path_; }
    const std::string& file() const { return file_; }
    std::string keyPath(std::string_view key) const {
        return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
    }

    const toml::node* find(std::string_view key) {
        known_.insert(std::string(key));
        return t_.get(key);
    }

    [[noreturn]] void fail(const toml::node& n, const std::string& message) const {
        failAt(n.source(), file_, message);
    }
    [[noreturn]] void failHere(const std::string& message) const { failAt(t_.source(), file_, message); }
    [[noreturn]] void wrongType(const toml::node& n, std::string_view key, const std::string& expected) const {
        fail(n, keyPath(key) + ": expected " + expected + ", got " + typeName(n));
    }

    const toml::node& required(std::string_view key, const std::string& form) {
        const toml::node* n = find(key);
        if (!n) {
            failHere(std::string(path_.empty() ? "the file" : "[" + path_ + "]") + " has no key '" + std::string(key) +
                     "'; expected " + form);
        }
        return *n;
    }

    double numberOf(const toml::node& n, std::string_view key, const Range& r) const {
        double v = 0.0;
        if (auto* i = n.as_integer()) v = static_cast<double>(i->get());
        else if (auto* f = n.as_floating_point()) v = f->get();
        else wrongType(n, key, std::string("a number in ") + r.describe());
        if (!std::isfinite(v)) fail(n, keyPath(key) + ": expected a finite number in " + r.describe());
        if (!r.contains(v)) {
            fail(n, keyPath(key) + ": " + formatNumber(v) + " is out of range; expected a number in " + r.describe());
        }
        return v;
    }
    double number(std::string_view key, double def, const Range& r) {
        const toml::node* n = find(key);
        return n ? numberOf(*n, key, r) : def;
    }
    bool has(std::string_view key) { return find(key) != nullptr; }

    int integer(std::string_view key, int def, int lo, int hi) {
        const toml::node* n = find(key);
        if (!n) return def;
        const std::string form = "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
        auto* i = n->as_integer();
        if (!i) wrongType(*n, key, form);
        const std::int64_t v = i->get();
        if (v < lo || v > hi) fail(*n, keyPath(key) + ": " + std::to_string(v) + " is out of range; expected " + form);
        return static_cast<int>(v);
    }

    bool boolean(std::string_view key, bool def) {
        const toml::node* n = find(key);
        if (!n) return def;
        auto* b = n->as_boolean();
        if (!b) wrongType(*n, key, "true or false");
        return b->get();
    }

    std::string stringOf(const toml::node& n, std::string_view key, const std::string& form) const {
        auto* s = n.as_string();
        if (!s) wrongType(n, key, form);
        return s->get();
    }
    std::string string(std::string_view key, const std::string& def, const std::string& form = "a string") {
        const toml::node* n = find(key);
        return n ? stringOf(*n, key, form) : def;
    }

    // One of `names` (an enum's spellings); returns its index.
    std::size_t choiceOf(const toml::node& n, std::string_view key, const std::vector<std::string>& names) const {
        const std::string form = "one of " + joinQuoted(names);
        const std::string v = stringOf(n, key, form);
        for (std::size_t i = 0; i < names.size(); ++i)
            if (names[i] == v) return i;
        std::string msg = keyPath(key) + ": unknown value \"" + v + "\"; expected " + form;
        if (auto s = suggestion(v, names); !s.empty()) msg += " (did you mean \"" + s + "\"?)";
        fail(n, msg);
    }
    std::size_t choice(std::string_view key, std::size_t def, const std::vector<std::string>& names) {
        const toml::node* n = find(key);
        return n ? choiceOf(*n, key, names) : def;
    }

    // [a, b, c], each number in r.
    glm::dvec3 vec3(std::string_view key, const glm::dvec3& def, const Range& r) {
        const toml::node* n = find(key);
        if (!n) return def;
        const std::string form = "an array of 3 numbers, each in " + r.describe();
        auto* a = n->as_array();
        if (!a) wrongType(*n, key, form);
        if (a->size() != 3)
            fail(*n, keyPath(key) + ": expected " + form + ", got " + std::to_string(a->size()) + " elements");
        glm::dvec3 v;
        for (int i = 0; i < 3; ++i)
            v[i] = numberOf(*a->get(static_cast<std::size_t>(i)), std::string(key) + "[" + std::to_string(i) + "]", r);
        return v;
    }
    glm::dvec3 colour(std::string_view key, const glm::dvec3& def) { return vec3(key, def, closed(0.0, 1.0)); }

    const toml::table* table(std::string_view key) {
        const toml::node* n = find(key);
        if (!n) return nullptr;
        auto* t = n->as_table();
        if (!t) wrongType(*n, key, "a table ([" + keyPath(key) + "])");
        return t;
    }

    void finish() const {
        std::vector<std::string> known(known_.begin(), known_.end());
        for (auto&& [k, v] : t_) {
            if (known_.count(std::string(k.str()))) continue;
            std::string msg = "unknown key '" + keyPath(k.str()) + "'";
            if (auto s = suggestion(k.str(), known); !s.empty()) msg += "; did you mean '" + s + "'?";
            else msg += "; expected one of " + joinQuoted(known);
            // A key made by an override has no source of its own; its value has.
            failAt(k.source().begin.line ? k.source() : v.source(), file_, msg);
        }
    }

private:
    const toml::table& t_;
    std::string path_;
    const std::string& file_;
    std::set<std::string> known_;
};

// Degrees of latitude and longitude, and heights, as every section takes them.
const Range kLat = closed(-90.0, 90.0, "degrees");
const Range kLon = closed(-360.0, 360.0, "degrees");
const Range kAngle = closed(-3600.0, 3600.0, "degrees");
const Range kHeight = closed(-500.0, 100000.0, "metres above the WGS84 ellipsoid");

sim::Instant readInstant(TableReader& r, std::string_view key, sim::Instant def) {
    const toml::node* n = r.find(key);
    if (!n) return def;
    const std::string form = "a UTC date-time (1950-2100), e.g. 2024-06-21T12:00:00Z";
    try {
        if (auto* dt = n->as_date_time()) {
            const toml::date_time& v = dt->get();
            const double sec = v.time.second + v.time.nanosecond * 1e-9;
            sim::Instant t = sim::Instant::fromUtc(v.date.year, v.date.month, v.date.day, v.time.hour, v.time.minute,
                                                   sec);
            if (v.offset) t = t.plusSeconds(-60.0 * v.offset->minutes);
            return t;
        }
        if (auto* s = n->as_string()) return sim::Instant::parseIso8601(s->get());
    } catch (const InputError& e) {
        r.fail(*n, r.keyPath(key) + ": " + e.what() + "; expected " + form);
    }
    r.wrongType(*n, key, form);
}

Material readMaterial(TableReader& r) {
    Material m;
    const glm::dvec3 c = r.colour("colour", glm::dvec3(m.colour));
    m.colour = glm::vec3(c);
    m.ambient = static_cast<float>(r.number("ambient", m.ambient, closed(0.0, 1.0)));
    m.diffuse = static_cast<float>(r.number("diffuse", m.diffuse, closed(0.0, 1.0)));
    m.specular = static_cast<float>(r.number("specular", m.specular, closed(0.0, 1.0)));
    m.shininess = static_cast<float>(r.number("shininess", m.shininess, openLo(0.0, 10000.0)));
    m.highlightThreshold = static_cast<float>(r.number("highlight_threshold", m.highlightThreshold, closed(0.0, 1.0)));
    r.finish();
    return m;
}

std::filesystem::path resolve(const std::filesystem::path& baseDir, const std::string& p) {
    std::filesystem::path path(p);
    if (path.is_relative()) path = baseDir / path;
    return path.lexically_normal();
}

MotionConfig readMotion(TableReader& r, const std::filesystem::path& baseDir) {
    MotionConfig m;
    static const std::vector<std::string> kinds = {"static", "circle", "line", "figure-eight", "trajectory"};
    m.kind = static_cast<MotionKind>(
        r.choiceOf(r.required("type", "type = one of " + joinQuoted(kinds)), "type", kinds));
    switch (m.kind) {
        case MotionKind::Static:
            m.position.latDeg = r.numberOf(r.required("lat_deg", "lat_deg = <degrees>"), "lat_deg", kLat);
            m.position.lonDeg = r.numberOf(r.required("lon_deg", "lon_deg = <degrees>"), "lon_deg", kLon);
            m.position.heightM = r.number("height_m", 1000.0, kHeight);
            m.attitude.headingDeg = r.number("heading_deg", 0.0, kAngle);
            m.attitude.pitchDeg = r.number("pitch_deg", 0.0, closed(-90.0, 90.0, "degrees"));
            m.attitude.rollDeg = r.number("roll_deg", 0.0, kAngle);
            break;
        case MotionKind::Circle:
        case MotionKind::Line:
        case MotionKind::FigureEight:
            m.centreLatDeg = r.numberOf(r.required("centre_lat_deg", "centre_lat_deg = <degrees>"), "centre_lat_deg",
                                        kLat);
            m.centreLonDeg = r.numberOf(r.required("centre_lon_deg", "centre_lon_deg = <degrees>"), "centre_lon_deg",
                                        kLon);
            m.altitudeM = r.number("altitude_m", m.altitudeM, kHeight);
            m.speedMps = r.number("speed_mps", m.speedMps, closed(0.0, 3000.0, "m/s"));
            m.phaseDeg = r.number("phase_deg", 0.0, kAngle);
            if (m.kind == MotionKind::Line) {
                m.lengthM = r.number("length_m", m.lengthM, openLo(0.0, 1e7, "metres"));
                m.headingDeg = r.number("heading_deg", 0.0, kAngle);
                m.climbDeg = r.number("climb_deg", 0.0, closed(-30.0, 30.0, "degrees"));
                // The leg's ends must stay within the heights a scene may hold.
                const double rise = 0.5 * m.lengthM * std::tan(std::fabs(m.climbDeg) * 3.14159265358979323846 / 180.0);
                if (m.climbDeg != 0.0 && (m.altitudeM - rise < kHeight.lo || m.altitudeM + rise > kHeight.hi)) {
                    r.fail(*r.find("climb_deg"),
                           r.keyPath("climb_deg") + ": the leg runs from " + formatNumber(m.altitudeM - rise) +
                               " m to " + formatNumber(m.altitudeM + rise) +
                               " m; expected both ends within [-500, 100000] m (a shorter leg or a shallower climb)");
                }
            } else {
                m.radiusM = r.number("radius_m", m.radiusM, openLo(0.0, 1e6, "metres"));
                if (m.kind == MotionKind::Circle) m.clockwise = r.boolean("clockwise", false);
            }
            break;
        case MotionKind::Trajectory: {
            m.file = resolve(baseDir, r.stringOf(r.required("file", "file = \"path/to/recording\""), "file",
                                                 "a path to a recording (ACMI, IGC, GPX, CSV)"));
            m.objectId = r.stringOf(r.required("object", "object = \"<id in the file>\" or \"*\""), "object",
                                    "the recording's object id, or \"*\" for all");
            if (m.objectId.empty())
                r.fail(*r.find("object"),
                       r.keyPath("object") + ": expected an object id or \"*\", got an empty string");
            m.alignToSceneStart = r.boolean("align_to_scene_start", true);
            m.holdInGaps = r.boolean("hold_in_gaps", false);
            break;
        }
    }
    r.finish();
    return m;
}

void readCamera(TableReader& r, CameraConfig& c) {
    static const std::vector<std::string> modes = {"chase", "tower", "cockpit", "orbit"};
    c.mode = static_cast<CameraMode>(r.choice("mode", static_cast<std::size_t>(c.mode), modes));
    c.target = r.string("target", c.target, "an object name");
    c.verticalFovDeg = r.number("fov_deg", c.verticalFovDeg, Range{1.0, 170.0, true, true, "degrees"});
    c.nearM = r.number("near_m", c.nearM, openLo(0.0, 1000.0, "metres"));
    if (const toml::table* t = r.table("chase")) {
        TableReader s(*t, r.keyPath("chase"), r.file());
        c.chaseDistanceM = s.number("distance_m", c.chaseDistanceM, closed(0.0, 1e5, "metres"));
        c.chaseHeightM = s.number("height_m", c.chaseHeightM, closed(-1e5, 1e5, "metres"));
        c.chaseTimeConstantS = s.number("time_constant_s", c.chaseTimeConstantS, closed(0.0, 60.0, "seconds"));
        s.finish();
    }
    if (const toml::table* t = r.table("tower")) {
        TableReader s(*t, r.keyPath("tower"), r.file());
        c.tower.latDeg = s.numberOf(s.required("lat_deg", "lat_deg = <degrees>"), "lat_deg", kLat);
        c.tower.lonDeg = s.numberOf(s.required("lon_deg", "lon_deg = <degrees>"), "lon_deg", kLon);
        c.tower.heightM = s.number("height_m", c.tower.heightM, kHeight);
        s.finish();
    } else if (c.mode == CameraMode::Tower) {
        r.failHere("camera.mode = \"tower\" needs a [camera.tower] table with lat_deg and lon_deg");
    }
    if (const toml::table* t = r.table("cockpit")) {
        TableReader s(*t, r.keyPath("cockpit"), r.file());
        c.cockpitOffsetBodyM = s.vec3("offset_body_m", c.cockpitOffsetBodyM, closed(-1000.0, 1000.0, "metres"));
        s.finish();
    }
    if (const toml::table* t = r.table("orbit")) {
        TableReader s(*t, r.keyPath("orbit"), r.file());
        c.orbitAzimuthDeg = s.number("azimuth_deg", c.orbitAzimuthDeg, kAngle);
        c.orbitElevationDeg = s.number("elevation_deg", c.orbitElevationDeg, closed(-90.0, 90.0, "degrees"));
        c.orbitDistanceM = s.number("distance_m", c.orbitDistanceM, openLo(0.0, 1e7, "metres"));
        c.orbitRateDegPerS = s.number("rate_deg_per_s", c.orbitRateDegPerS,
                                      closed(-3600.0, 3600.0, "degrees per second"));
        s.finish();
    }
    r.finish();
}

// One [[channels]] table (ChannelConfig). The half-angles are all four or none.
ChannelConfig readChannel(TableReader& r) {
    ChannelConfig c;
    c.id = r.integer("id", 0, 0, 65535);
    c.headingDeg = r.number("heading_deg", 0.0, closed(-180.0, 180.0, "degrees"));
    c.pitchDeg = r.number("pitch_deg", 0.0, closed(-90.0, 90.0, "degrees"));
    c.rollDeg = r.number("roll_deg", 0.0, closed(-180.0, 180.0, "degrees"));
    static const char* const kSides[4] = {"left_deg", "right_deg", "bottom_deg", "top_deg"};
    int given = 0;
    for (const char* k : kSides) given += r.has(k) ? 1 : 0;
    if (given != 0 && given != 4) {
        std::string missing;
        for (const char* k : kSides) {
            if (!r.has(k)) missing += std::string(missing.empty() ? "" : ", ") + k;
        }
        r.failHere("[" + r.path() + "] gives " + std::to_string(given) +
                   " of the frustum's four half-angles; expected all of left_deg, right_deg, bottom_deg, top_deg "
                   "or none (missing: " +
                   missing + ")");
    }
    if (given == 4) {
        const Range side{-89.0, 89.0, true, true, "degrees"};
        c.frustumGiven = true;
        c.leftDeg = r.number("left_deg", 0.0, side);
        c.rightDeg = r.number("right_deg", 0.0, side);
        c.bottomDeg = r.number("bottom_deg", 0.0, side);
        c.topDeg = r.number("top_deg", 0.0, side);
        if (!(c.leftDeg + c.rightDeg > 0.0))
            r.fail(*r.find("right_deg"), r.keyPath("right_deg") +
                                             ": left_deg + right_deg = " + formatNumber(c.leftDeg + c.rightDeg) +
                                             "; expected a frustum of positive width (left_deg + right_deg > 0)");
        if (!(c.bottomDeg + c.topDeg > 0.0))
            r.fail(*r.find("top_deg"), r.keyPath("top_deg") +
                                           ": bottom_deg + top_deg = " + formatNumber(c.bottomDeg + c.topDeg) +
                                           "; expected a frustum of positive height (bottom_deg + top_deg > 0)");
    }
    c.width = r.integer("width", 0, 1, kMaxOutputPx);
    c.height = r.integer("height", 0, 1, kMaxOutputPx);
    r.finish();
    return c;
}

// Moves `src` into `dst`, table into table, so that the moved nodes keep their source.
void mergeTable(toml::table& dst, toml::table& src);

void assignInto(toml::table& dst, const toml::key& k, toml::node& v) {
    v.visit([&](auto& n) { dst.insert_or_assign(k, std::move(n)); });
}

void mergeNode(toml::table& parent, const toml::key& k, toml::node& v, const std::string& name) {
    toml::node* existing = parent.get(k.str());
    if (existing && existing->is_table() && v.is_table()) {
        mergeTable(*existing->as_table(), *v.as_table());
        return;
    }
    if (existing && existing->is_array() && v.is_table()) {
        // objects.2.count: a numbered key indexes an array of tables.
        toml::array& arr = *existing->as_array();
        for (auto&& [ik, iv] : *v.as_table()) {
            const std::string idx(ik.str());
            std::size_t pos = 0;
            // An index too large for size_t is simply out of range (it was std::stoul's
            // out_of_range, an internal error).
            const auto [end, ec] = std::from_chars(idx.data(), idx.data() + idx.size(), pos);
            const bool digits = !idx.empty() && idx[0] != '-' && idx[0] != '+' && ec == std::errc() &&
                                end == idx.data() + idx.size();
            if (!digits || pos >= arr.size()) {
                throw InputError(name, 0, 0,
                                 "'" + std::string(k.str()) + "' is an array of " + std::to_string(arr.size()) +
                                     "; expected an index in [0, " + std::to_string(arr.size()) + "), got '" + idx +
                                     "'");
            }
            toml::node* elem = arr.get(pos);
            if (elem->is_table() && iv.is_table()) {
                mergeTable(*elem->as_table(), *iv.as_table());
            } else {
                iv.visit([&](auto& n) { arr.replace(arr.cbegin() + static_cast<std::ptrdiff_t>(pos), std::move(n)); });
            }
        }
        return;
    }
    assignInto(parent, k, v);
}

void mergeTable(toml::table& dst, toml::table& src) {
    const std::string name = src.source().path ? *src.source().path : std::string("--set");
    for (auto&& [k, v] : src) mergeNode(dst, k, v, name);
}

void applyOverride(toml::table& root, const std::string& text) {
    const std::string name = std::string(kOverridePrefix) + text;
    const std::size_t eq = text.find('=');
    if (eq == std::string::npos || eq == 0) {
        throw InputError(name, 0, 0, "expected section.key=value");
    }
    const std::string key = text.substr(0, eq), value = text.substr(eq + 1);
    checkNesting(key + " = " + value, name);
    toml::table parsed;
    try {
        parsed = toml::parse(key + " = " + value, name);
    } catch (const toml::parse_error& first) {
        // A bare word is taken as a string (camera.mode=orbit), unless it looks like an
        // attempt at a TOML value: then the TOML error is the helpful one.
        const bool bare = !value.empty() && value.find_first_of("\"'[]{}\\\n") == std::string::npos;
        try {
            if (!bare) throw first;
            parsed = toml::parse(key + " = \"" + value + "\"", name);
        } catch (const toml::parse_error&) {
            throw InputError(name, 0, 0, std::string(first.description()) + "; expected section.key=<TOML value>");
        }
    }
    mergeTable(root, parsed);
}

// A type or name pattern of [[models.map]]: printable ASCII (no control bytes reach a
// message), at most kMaxModelPatternChars; a type's tags are letters, digits, '_' and '-'.
std::string readPattern(TableReader& r, std::string_view key, bool isType) {
    const toml::node* n = r.find(key);
    if (!n) return {};
    const std::string form = isType ? "Tacview type tags joined by '+' (\"Air+FixedWing\")"
                                    : "a name glob ('*' any run, '|' between alternatives: \"F-15*|F-16*\")";
    const std::string v = r.stringOf(*n, key, form);
    if (v.size() > limits::kMaxModelPatternChars) {
        r.fail(*n, r.keyPath(key) + ": " + std::to_string(v.size()) + " characters is over the " +
                       limits::limitMessage("kMaxModelPatternChars", limits::kMaxModelPatternChars));
    }
    for (const char c : v) {
        const auto u = static_cast<unsigned char>(c);
        const bool ok = isType ? (std::isalnum(u) || c == '+' || c == '_' || c == '-') : (u >= 0x20 && u < 0x7f);
        if (!ok) {
            char code[8];
            std::snprintf(code, sizeof code, "0x%02x", u);
            r.fail(*n, r.keyPath(key) + ": character " + code + " is not allowed; expected " + form);
        }
    }
    return v;
}

// A [[models.map]] rule's cigi_type: CIGI entity types (0 to 65535) as an integer, a
// string of numbers and inclusive ranges separated by commas ("1001", "2000-2099",
// "1001, 1003, 2000-2099"), or an array of integers and such strings. Empty: no cigi_type.
std::vector<CigiTypeRange> readCigiTypes(TableReader& r) {
    const toml::node* n = r.find("cigi_type");
    if (!n) return {};
    const std::string form =
        "a CIGI entity type 0..65535, a string of types and ranges (\"2000-2099\", \"1001, 1003, 2000-2099\"), or an "
        "array of them";
    std::vector<CigiTypeRange> out;
    const auto add = [&](const toml::node& at, std::int64_t first, std::int64_t last) {
        if (first < 0 || first > 65535 || last < 0 || last > 65535)
            r.fail(at, r.keyPath("cigi_type") + ": " + std::to_string(first < 0 || first > 65535 ? first : last) +
                           " is out of range; expected entity types in [0, 65535]");
        if (last < first)
            r.fail(at, r.keyPath("cigi_type") + ": the range " + std::to_string(first) + "-" + std::to_string(last) +
                           " runs backwards; expected FIRST-LAST with FIRST <= LAST");
        if (out.size() >= limits::kMaxModelCigiTypeRanges)
            r.fail(at, r.keyPath("cigi_type") + ": more than " + std::to_string(limits::kMaxModelCigiTypeRanges) +
                           " types and ranges is over the " +
                           limits::limitMessage("kMaxModelCigiTypeRanges", limits::kMaxModelCigiTypeRanges));
        out.push_back({static_cast<std::uint16_t>(first), static_cast<std::uint16_t>(last)});
    };
    // One number of a string: decimal digits only (at most 6, so that the value is exact
    // and the range check above speaks of the number written).
    const auto number = [&](const toml::node& at, std::string_view text, std::string_view item) -> std::int64_t {
        const bool digits = !text.empty() && text.size() <= 6 &&
                            std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; });
        if (!digits) {
            std::string shown;
            for (const char c : item) shown += (static_cast<unsigned char>(c) >= 0x20 && c != 0x7f) ? c : '?';
            r.fail(at, r.keyPath("cigi_type") + ": \"" + shown + "\" is not a type or a range; expected " + form);
        }
        return std::stoll(std::string(text));
    };
    const auto trim = [](std::string_view v) {
        while (!v.empty() && (v.front() == ' ' || v.front() == '\t')) v.remove_prefix(1);
        while (!v.empty() && (v.back() == ' ' || v.back() == '\t')) v.remove_suffix(1);
        return v;
    };
    const auto item = [&](const toml::node& at) {
        if (const auto* i = at.as_integer()) {
            add(at, i->get(), i->get());
            return;
        }
        const auto* str = at.as_string();
        if (!str) r.wrongType(at, "cigi_type", form);
        const std::string_view all = str->get();
        if (all.size() > limits::kMaxModelPatternChars)
            r.fail(at, r.keyPath("cigi_type") + ": " + std::to_string(all.size()) + " characters is over the " +
                           limits::limitMessage("kMaxModelPatternChars", limits::kMaxModelPatternChars));
        std::size_t start = 0;
        while (true) {
            const std::size_t end = all.find(',', start);
            const std::string_view part = trim(
                all.substr(start, end == std::string_view::npos ? std::string_view::npos : end - start));
            const std::size_t dash = part.find('-');
            if (dash == std::string_view::npos) {
                const std::int64_t v = number(at, part, part);
                add(at, v, v);
            } else {
                add(at, number(at, trim(part.substr(0, dash)), part), number(at, trim(part.substr(dash + 1)), part));
            }
            if (end == std::string_view::npos) break;
            start = end + 1;
        }
    };
    if (const auto* arr = n->as_array()) {
        if (arr->empty()) r.fail(*n, r.keyPath("cigi_type") + ": an empty array; expected " + form);
        for (const toml::node& e : *arr) item(e);
    } else {
        item(*n);
    }
    return out;
}

// [models]: builtin, dir, tint and the [[models.map]] rules, each located for messages.
void readModels(TableReader& r, const std::filesystem::path& baseDir, ModelsConfig& models) {
    models.builtin = r.boolean("builtin", models.builtin);
    models.tint = r.boolean("tint", models.tint);
    if (const toml::node* d = r.find("dir")) models.dir = resolve(baseDir, r.stringOf(*d, "dir", "a folder path"));
    const toml::node* n = r.find("map");
    if (n) {
        auto* arr = n->as_array();
        if (!arr || !arr->is_array_of_tables()) r.wrongType(*n, "map", "an array of tables ([[models.map]])");
        if (arr->size() > limits::kMaxModelRules) {
            r.fail(*n, "models.map: " + std::to_string(arr->size()) + " rules is over the " +
                           limits::limitMessage("kMaxModelRules", limits::kMaxModelRules));
        }
        for (std::size_t i = 0; i < arr->size(); ++i) {
            const toml::table& et = *arr->get(i)->as_table();
            TableReader e(et, "models.map[" + std::to_string(i) + "]", r.file());
            ModelRule rule;
            rule.type = readPattern(e, "type", true);
            rule.name = readPattern(e, "name", false);
            rule.cigiTypes = readCigiTypes(e);
            const bool draw = e.boolean("draw", true);
            const toml::node* mn = e.find("model");
            if (mn) rule.model = resolve(baseDir, e.stringOf(*mn, "model", "a mesh path (.obj, .off, .ply, .stl)"));
            rule.scale = e.number("scale", 1.0, openLo(0.0, 1e6));
            e.finish();  // a misspelt key is the likelier mistake than a missing one
            if (!e.has("type") && !e.has("name") && !e.has("cigi_type"))
                e.failHere("[" + e.path() +
                           "] has neither 'type' nor 'name' (a recorded object's rule) nor 'cigi_type' (a CIGI "
                           "entity type's); expected at least one of them");
            if (e.has("cigi_type") && (e.has("type") || e.has("name")))
                e.fail(*e.find("cigi_type"), e.keyPath("cigi_type") +
                                                 ": expected no 'type' or 'name' with it: a rule is for recorded "
                                                 "objects (type, name) or for CIGI entity types (cigi_type)");
            if (draw && !mn)
                e.failHere("[" + e.path() +
                           "] has no key 'model'; expected model = \"path/to/mesh.obj\" (or draw = false)");
            if (!draw && mn) e.fail(*mn, e.keyPath("model") + ": expected no model with draw = false");
            rule.kind = draw ? rule.model.stem().string() : "not drawn";
            const auto& where = et.source();
            rule.where = (where.path ? *where.path : r.file()) + ":" + std::to_string(where.begin.line);
            models.rules.push_back(std::move(rule));
        }
    }
    r.finish();
}

SceneConfig check(const toml::table& root, const std::string& file, const std::filesystem::path& baseDir,
                  double countScale) {
    checkCountScale(countScale);
    SceneConfig cfg;
    cfg.source = file;
    TableReader top(root, "", file);

    if (const toml::table* t = top.table("origin")) {
        TableReader r(*t, "origin", file);
        cfg.origin.latDeg = r.numberOf(r.required("lat_deg", "lat_deg = <degrees>"), "lat_deg", kLat);
        cfg.origin.lonDeg = r.numberOf(r.required("lon_deg", "lon_deg = <degrees>"), "lon_deg", kLon);
        cfg.origin.heightM = r.number("height_m", 0.0, kHeight);
        r.finish();
    } else {
        top.failHere("the file has no [origin] table; expected [origin] with lat_deg, lon_deg (and height_m)");
    }
    if (const toml::table* t = top.table("time")) {
        TableReader r(*t, "time", file);
        cfg.time.startUtc = readInstant(r, "start_utc", cfg.time.startUtc);
        cfg.time.rate = r.number("rate", cfg.time.rate, closed(0.0, 1e4, "simulated seconds per second"));
        cfg.time.stepHz = r.number("step_hz", cfg.time.stepHz, closed(1.0, 10000.0, "Hz"));
        r.finish();
    }
    if (const toml::table* t = top.table("sun")) {
        TableReader r(*t, "sun", file);
        cfg.sun.enabled = r.boolean("enabled", cfg.sun.enabled);
        cfg.sun.colour = r.colour("colour", cfg.sun.colour);
        cfg.sun.intensity = r.number("intensity", cfg.sun.intensity, closed(0.0, 100.0));
        r.finish();
    }
    if (const toml::node* n = top.find("lights")) {
        auto* arr = n->as_array();
        if (!arr || !arr->is_array_of_tables()) top.wrongType(*n, "lights", "an array of tables ([[lights]])");
        if (arr->size() > static_cast<std::size_t>(kMaxExtraLights)) {
            top.fail(*n, "lights: " + std::to_string(arr->size()) + " lights; expected at most " +
                             std::to_string(kMaxExtraLights) + " (the renderer takes 4 with the sun)");
        }
        for (std::size_t i = 0; i < arr->size(); ++i) {
            TableReader r(*arr->get(i)->as_table(), "lights[" + std::to_string(i) + "]", file);
            LightConfig l;
            const glm::dvec3 d = r.vec3("toward_enu", l.towardLightEnu, closed(-1e6, 1e6));
            if (glm::length(d) < 1e-9)
                r.fail(*r.find("toward_enu"), r.keyPath("toward_enu") + ": expected a non-zero direction");
            l.towardLightEnu = glm::normalize(d);
            l.colour = r.colour("colour", l.colour);
            l.intensity = r.number("intensity", l.intensity, closed(0.0, 100.0));
            r.finish();
            cfg.lights.push_back(l);
        }
    }
    if (const toml::table* t = top.table("ground")) {
        TableReader r(*t, "ground", file);
        cfg.ground.enabled = r.boolean("enabled", cfg.ground.enabled);
        cfg.ground.colour = r.colour("colour", cfg.ground.colour);
        cfg.ground.heightM = r.number("height_m", cfg.ground.heightM, closed(-500.0, 9000.0, "metres"));
        cfg.ground.halfSizeM = r.number("half_size_m", cfg.ground.halfSizeM, closed(1.0, 1e6, "metres"));
        r.finish();
    }
    if (const toml::table* t = top.table("sky")) {
        TableReader r(*t, "sky", file);
        cfg.sky.day = r.colour("day", cfg.sky.day);
        cfg.sky.twilight = r.colour("twilight", cfg.sky.twilight);
        cfg.sky.night = r.colour("night", cfg.sky.night);
        cfg.sky.dayElevationDeg = r.number("day_elevation_deg", cfg.sky.dayElevationDeg, openLo(0.0, 90.0, "degrees"));
        cfg.sky.nightElevationDeg = r.number("night_elevation_deg", cfg.sky.nightElevationDeg,
                                             Range{-90.0, 0.0, false, true, "degrees"});
        cfg.sky.ambientDay = r.number("ambient_day", cfg.sky.ambientDay, closed(0.0, 10.0));
        cfg.sky.ambientNight = r.number("ambient_night", cfg.sky.ambientNight, closed(0.0, 10.0));
        if (const toml::node* n = r.find("model")) {
            const std::string m = r.string("model", "");
            if (m == "preetham") cfg.sky.model = SkyConfig::Model::Preetham;
            else if (m == "flat") cfg.sky.model = SkyConfig::Model::Flat;
            else r.fail(*n, r.keyPath("model") + ": expected \"preetham\" or \"flat\"");
        }
        r.finish();
    }
    if (const toml::table* t = top.table("atmosphere")) {
        TableReader r(*t, "atmosphere", file);
        cfg.atmosphere.visibilityM = r.number("visibility_m", cfg.atmosphere.visibilityM, closed(0.0, 1e6, "metres"));
        if (cfg.atmosphere.visibilityM > 0.0 && cfg.atmosphere.visibilityM < 100.0)
            r.fail(*r.find("visibility_m"), r.keyPath("visibility_m") + ": expected 0 (no haze) or 100 to 1e6 metres");
        cfg.atmosphere.turbidity = r.number("turbidity", cfg.atmosphere.turbidity, closed(1.7, 10.0));
        r.finish();
    }
    std::map<std::string, Material> materials;
    if (const toml::table* t = top.table("materials")) {
        TableReader r(*t, "materials", file);
        for (auto&& [k, v] : *t) {
            const std::string name(k.str());
            r.find(name);  // every name is a key of its own
            auto* mt = v.as_table();
            if (!mt) r.wrongType(v, name, "a table ([materials." + name + "])");
            TableReader mr(*mt, "materials." + name, file);
            materials[name] = readMaterial(mr);
        }
        r.finish();
    }
    if (const toml::table* t = top.table("output")) {
        TableReader r(*t, "output", file);
        cfg.output.width = r.integer("width", cfg.output.width, 1, kMaxOutputPx);
        cfg.output.height = r.integer("height", cfg.output.height, 1, kMaxOutputPx);
        cfg.output.frames = r.integer("frames", cfg.output.frames, 1, 10000000);
        cfg.output.frameRateHz = r.number("frame_rate_hz", cfg.output.frameRateHz,
                                          closed(limits::kMinFrameRateHz, limits::kMaxFrameRateHz, "Hz"));
        r.finish();
    }
    if (const toml::table* t = top.table("budget")) {
        TableReader r(*t, "budget", file);
        cfg.frameBudgetMs = r.number("frame_ms", cfg.frameBudgetMs, openLo(0.0, 10000.0, "milliseconds"));
        r.finish();
    }

    if (const toml::table* t = top.table("models")) {
        TableReader r(*t, "models", file);
        readModels(r, baseDir, cfg.models);
    }

    const toml::node& objs = top.required("objects", "one or more [[objects]] tables");
    auto* arr = objs.as_array();
    if (!arr || !arr->is_array_of_tables() || arr->empty())
        top.wrongType(objs, "objects", "one or more [[objects]] tables");
    if (arr->size() > limits::kMaxSceneObjectGroups) {
        top.fail(objs, "objects: " + std::to_string(arr->size()) + " [[objects]] groups is over the " +
                           limits::limitMessage("kMaxSceneObjectGroups", limits::kMaxSceneObjectGroups));
    }
    std::set<std::string> names;
    std::uint64_t totalObjects = 0;
    for (std::size_t i = 0; i < arr->size(); ++i) {
        const toml::table& ot = *arr->get(i)->as_table();
        TableReader r(ot, "objects[" + std::to_string(i) + "]", file);
        ObjectConfig o;
        o.name = r.string("name", "object" + std::to_string(i), "a name (unique)");
        if (o.name.empty() || o.name.find('#') != std::string::npos) {
            r.fail(*r.find("name"),
                   r.keyPath("name") + ": expected a non-empty name without '#' (copies are named name#k)");
        }
        if (!names.insert(o.name).second)
            r.fail(*r.find("name"), r.keyPath("name") + ": \"" + o.name + "\" is already used; expected a unique name");
        o.model = resolve(baseDir, r.stringOf(r.required("model", "model = \"path/to/mesh.obj\""), "model",
                                              "a mesh path (.obj, .off, .ply, .stl)"));
        o.scale = r.number("scale", 1.0, openLo(0.0, 1e6));
        if (const toml::node* mn = r.find("material")) {
            if (auto* ms = mn->as_string()) {
                auto it = materials.find(ms->get());
                if (it == materials.end()) {
                    std::vector<std::string> known;
                    for (auto& [k, v] : materials) known.push_back(k);
                    std::string msg = r.keyPath("material") + ": no material \"" + ms->get() + "\" in [materials]";
                    if (auto s = suggestion(ms->get(), known); !s.empty()) msg += " (did you mean \"" + s + "\"?)";
                    else
                        msg += "; expected one of " +
                               (known.empty() ? std::string("(none defined)") : joinQuoted(known));
                    r.fail(*mn, msg);
                }
                o.material = it->second;
            } else if (auto* mt = mn->as_table()) {
                TableReader mr(*mt, r.keyPath("material"), file);
                o.material = readMaterial(mr);
            } else {
                r.wrongType(*mn, "material", "a material name or an inline table");
            }
        }
        o.count = r.integer("count", 1, 1, static_cast<int>(limits::kMaxObjectsPerGroup));
        o.offsetEnuM = r.vec3("offset_enu_m", glm::dvec3(0.0), closed(-1e6, 1e6, "metres"));
        o.offsetStepEnuM = r.vec3("offset_step_enu_m", glm::dvec3(0.0), closed(-1e6, 1e6, "metres"));
        const toml::table* mt = r.table("motion");
        if (!mt)
            r.failHere(
                "[" + r.path() +
                "] has no [objects.motion] table; expected motion = { type = \"static\" | \"circle\" | \"line\" | \"figure-eight\" | \"trajectory\", ... }");
        TableReader mr(*mt, r.keyPath("motion"), file);
        o.motion = readMotion(mr, baseDir);
        if (o.motion.kind == MotionKind::Trajectory && o.count != 1) {
            r.fail(*r.find("count"),
                   r.keyPath("count") + ": expected 1 for a trajectory (use object = \"*\" for every recorded object)");
        }
        const toml::node* cn = r.find("count");
        // The scaled count, formed in double and checked before it becomes an int: a huge
        // factor is refused by the limit, never by an overflowing cast.
        if (countScale != 1.0 && o.motion.kind != MotionKind::Trajectory) {
            const double scaled = std::max(1.0, std::round(static_cast<double>(o.count) * countScale));
            if (scaled > static_cast<double>(limits::kMaxObjectsPerGroup)) {
                failAt(cn ? cn->source() : ot.source(), file,
                       r.keyPath("count") + ": " + std::to_string(o.count) + " times --scale-counts " +
                           formatNumber(countScale) + " is over the " +
                           limits::limitMessage("kMaxObjectsPerGroup", limits::kMaxObjectsPerGroup));
            }
            o.count = static_cast<int>(scaled);
        }
        totalObjects += static_cast<std::uint64_t>(o.count);
        if (totalObjects > limits::kMaxSceneObjects) {
            failAt(cn ? cn->source() : ot.source(), file,
                   r.keyPath("count") + ": the groups so far place " + std::to_string(totalObjects) +
                       " objects, over the " + limits::limitMessage("kMaxSceneObjects", limits::kMaxSceneObjects));
        }
        const bool closedPath = o.motion.kind == MotionKind::Circle || o.motion.kind == MotionKind::FigureEight;
        o.phaseStepDeg = r.number("phase_step_deg", closedPath ? 360.0 / o.count : 0.0, kAngle);
        r.finish();
        cfg.objects.push_back(std::move(o));
    }
    if (const toml::table* t = top.table("camera")) {
        TableReader r(*t, "camera", file);
        readCamera(r, cfg.camera);
    }
    if (const toml::node* cn = top.find("channels")) {
        auto* carr = cn->as_array();
        if (!carr || !carr->is_array_of_tables() || carr->empty())
            top.wrongType(*cn, "channels", "one or more [[channels]] tables");
        if (carr->size() > static_cast<std::size_t>(kMaxChannels)) {
            top.fail(*cn, "channels: " + std::to_string(carr->size()) + " [[channels]] tables; expected at most " +
                              std::to_string(kMaxChannels));
        }
        cfg.channels.clear();
        std::set<int> ids;
        for (std::size_t i = 0; i < carr->size(); ++i) {
            const toml::table& ct = *carr->get(i)->as_table();
            TableReader r(ct, "channels[" + std::to_string(i) + "]", file);
            ChannelConfig c = readChannel(r);
            if (!ids.insert(c.id).second) {
                const toml::node* idn = ct.get("id");
                failAt(idn ? idn->source() : ct.source(), file,
                       "channels[" + std::to_string(i) + "].id: " + std::to_string(c.id) +
                           " is already used by an earlier channel; expected a unique view id");
            }
            cfg.channels.push_back(c);
        }
    }
    top.finish();

    // The target must name an object (or a copy of one).
    if (!cfg.camera.target.empty()) {
        bool found = false;
        std::vector<std::string> candidates;
        // The '#' is found once, and names are compared as views: a long target against
        // many objects stays linear in their sizes.
        const std::string_view target = cfg.camera.target;
        const auto hash = target.find('#');
        const std::string_view base = hash == std::string_view::npos ? target : target.substr(0, hash);
        const std::string_view copy = hash == std::string_view::npos ? std::string_view() : target.substr(hash + 1);
        for (const auto& o : cfg.objects) {
            candidates.push_back(o.name);
            if (target == o.name) found = true;
            if (hash == std::string_view::npos || base != o.name) continue;
            if (o.motion.kind == MotionKind::Trajectory && o.motion.objectId == "*") {
                found = true;  // a recorded id: World checks it when it reads the file
            } else {
                found = !copy.empty() && copy.size() < 7 &&
                        std::all_of(copy.begin(), copy.end(), [](char c) { return c >= '0' && c <= '9'; }) &&
                        std::stoi(std::string(copy)) < o.count;
            }
        }
        if (!found) {
            const toml::node* n = root.at_path("camera.target").node();
            std::string msg = "camera.target: no object \"" + cfg.camera.target + "\"";
            if (auto s = suggestion(cfg.camera.target, candidates); !s.empty()) msg += " (did you mean \"" + s + "\"?)";
            else msg += "; expected an object's name, or name#k for its copy k";
            failAt(n ? n->source() : root.source(), file, msg);
        }
    }
    if (cfg.sky.nightElevationDeg >= cfg.sky.dayElevationDeg) {
        top.failHere("sky: night_elevation_deg must be below day_elevation_deg");
    }
    // The headless run covers frames / frame_rate_hz virtual seconds, time.rate simulated
    // seconds each; the last frame's instant must be one Instant holds (up to kLastYear).
    const double runS = static_cast<double>(cfg.output.frames) / cfg.output.frameRateHz * cfg.time.rate;
    const sim::Instant lastInstant = sim::Instant::fromUtc(limits::kLastYear, 12, 31, 23, 59, 59.0);
    if (runS > lastInstant.secondsSince(cfg.time.startUtc)) {
        const toml::node* n = root.at_path("output.frames").node();
        failAt(n ? n->source() : root.source(), file,
               "output: " + std::to_string(cfg.output.frames) + " frames at " + formatNumber(cfg.output.frameRateHz) +
                   " Hz and time.rate " + formatNumber(cfg.time.rate) + " cover " + formatNumber(runS) +
                   " simulated seconds, ending after " + std::to_string(limits::kLastYear) +
                   "; expected a run that ends by the end of " + std::to_string(limits::kLastYear) +
                   " (fewer frames, a higher frame rate or a lower time.rate)");
    }
    return cfg;
}

}  // namespace

void checkCountScale(double countScale) {
    if (!(std::isfinite(countScale) && countScale > 0.0)) {
        throw InputError("--scale-counts " + formatNumber(countScale) +
                         ": expected a finite factor > 0 (e.g. 0.1 for a tenth of every group's count)");
    }
}

SceneConfig parseSceneText(std::string_view text, const std::string& name, const std::filesystem::path& baseDir,
                           const std::vector<std::string>& overrides, double countScale) {
    checkNesting(text, name);
    toml::table root;
    try {
        root = toml::parse(text, name);
    } catch (const toml::parse_error& e) {
        failAt(e.source(), name, std::string(e.description()) + " (the file is not valid TOML)");
    }
    for (const auto& o : overrides) applyOverride(root, o);
    return check(root, name, baseDir, countScale);
}

SceneConfig loadSceneFile(const std::filesystem::path& path, const std::vector<std::string>& overrides,
                          double countScale) {
    const std::string text = sim::readInputFile(path, limits::kMaxSceneFileBytes, "kMaxSceneFileBytes",
                                                "a readable TOML scene file");
    return parseSceneText(text, path.string(), path.parent_path(), overrides, countScale);
}

}  // namespace skylit::scene
