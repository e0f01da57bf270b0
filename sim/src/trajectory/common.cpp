// Shared plumbing of the trajectory loaders: repair counting with capped messages, the
// line splitter, strict number parsing and the string helpers every loader uses.
#include "trajectory/common.h"

#include "sim/input_limits.h"

#include <cctype>
#include <cmath>
#include <cstdio>

namespace skylit::sim::traj {

void LoadContext::repair(RepairKind k, long line, const std::string& message) {
    auto i = static_cast<std::size_t>(k);
    ++out_.repairs[i];
    if (static_cast<std::size_t>(shown_[i]) < options_.maxWarningsPerKind) {
        ++shown_[i];
        out_.warnings.push_back({line, message});
    }
}

void LoadContext::warn(long line, const std::string& message) {
    // Plain warnings are few per file by construction; the cap only guards hostile input.
    if (static_cast<std::size_t>(otherShown_) < 4 * options_.maxWarningsPerKind) {
        ++otherShown_;
        out_.warnings.push_back({line, message});
    } else {
        ++otherSuppressed_;
    }
}

void LoadContext::flushSuppressed() {
    for (std::size_t i = 0; i < kRepairKinds; ++i) {
        long more = out_.repairs[i] - shown_[i];
        if (more > 0) {
            out_.warnings.push_back({0, "... and " + std::to_string(more) + " more " +
                                            std::string(toString(static_cast<RepairKind>(i))) + " like these"});
        }
    }
    if (otherSuppressed_ > 0) {
        out_.warnings.push_back({0, "... and " + std::to_string(otherSuppressed_) + " more warnings"});
    }
}

LineReader::LineReader(std::string_view text) : text_(text) {
    if (text_.find('\n') == std::string_view::npos && text_.find('\r') != std::string_view::npos) {
        sep_ = '\r';
    }
}

bool LineReader::next(std::string_view& line) {
    if (pos_ >= text_.size()) return false;
    std::size_t end = text_.find(sep_, pos_);
    std::size_t stop = end == std::string_view::npos ? text_.size() : end;
    line = text_.substr(pos_, stop - pos_);
    while (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    pos_ = end == std::string_view::npos ? text_.size() : end + 1;
    ++lineNo_;
    return true;
}

void LoadContext::countObject(long line) {
    if (++objects_ > limits::kMaxTrajectoryObjects)
        fail(line, 0,
             "more objects than the " + limits::limitMessage("kMaxTrajectoryObjects", limits::kMaxTrajectoryObjects,
                                                             "split the recording into files with fewer objects"));
}

void LoadContext::countSample(long line) {
    if (++samples_ > limits::kMaxTrajectorySamples)
        fail(line, 0,
             "more samples than the " + limits::limitMessage("kMaxTrajectorySamples", limits::kMaxTrajectorySamples,
                                                             "split the recording into shorter files"));
}

std::optional<Instant> LoadContext::sampleTime(Instant base, double seconds, long line) {
    if (auto t = base.tryPlusSeconds(seconds)) return t;
    char buf[48];
    std::snprintf(buf, sizeof buf, "%.6g", seconds);
    repair(RepairKind::InvalidFix, line,
           std::string("time ") + buf + " s from " + base.toIso8601Utc(0) +
               " is outside 1800..2100 (docs/limits.md); sample dropped");
    return std::nullopt;
}

std::string_view trim(std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
    return s;
}

std::string_view stripBom(std::string_view s) {
    if (s.size() >= 3 && static_cast<unsigned char>(s[0]) == 0xEF && static_cast<unsigned char>(s[1]) == 0xBB &&
        static_cast<unsigned char>(s[2]) == 0xBF) {
        s.remove_prefix(3);
    }
    return s;
}

bool startsWith(std::string_view s, std::string_view prefix) {
    return s.substr(0, prefix.size()) == prefix;
}

bool iequals(std::string_view a, std::string_view b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i) {
        if (std::tolower(static_cast<unsigned char>(a[i])) != std::tolower(static_cast<unsigned char>(b[i])))
            return false;
    }
    return true;
}

std::string lower(std::string_view s) {
    std::string r(s);
    for (char& c : r) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return r;
}

std::vector<std::string_view> split(std::string_view s, char sep) {
    std::vector<std::string_view> parts;
    std::size_t start = 0;
    while (true) {
        std::size_t p = s.find(sep, start);
        if (p == std::string_view::npos) {
            parts.push_back(s.substr(start));
            break;
        }
        parts.push_back(s.substr(start, p - start));
        start = p + 1;
    }
    return parts;
}

std::string quoted(std::string_view s) {
    std::string r = "'";
    std::size_t n = 0;
    for (char c : s) {
        if (++n > 40) {
            r += "...";
            break;
        }
        auto u = static_cast<unsigned char>(c);
        if (u < 0x20 || u == 0x7F) {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\x%02X", u);
            r += buf;
        } else {
            r += c;
        }
    }
    return r + "'";
}

std::optional<double> parseDouble(std::string_view s) {
    s = trim(s);
    if (s.empty()) return std::nullopt;
    if (s.front() == '+') s.remove_prefix(1);
    double v = 0;
    auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || p != s.data() + s.size() || !std::isfinite(v)) return std::nullopt;
    return v;
}

std::optional<long long> parseInt(std::string_view s) {
    s = trim(s);
    if (s.empty()) return std::nullopt;
    if (s.front() == '+') s.remove_prefix(1);
    long long v = 0;
    auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || p != s.data() + s.size()) return std::nullopt;
    return v;
}

std::optional<int> parseDigits(std::string_view s, std::size_t pos, std::size_t n) {
    if (pos + n > s.size()) return std::nullopt;
    int v = 0;
    for (std::size_t i = pos; i < pos + n; ++i) {
        if (s[i] < '0' || s[i] > '9') return std::nullopt;
        v = v * 10 + (s[i] - '0');
    }
    return v;
}

double normaliseLonDeg(double lonDeg) {
    if (!std::isfinite(lonDeg)) return lonDeg;
    double r = std::fmod(lonDeg + 180.0, 360.0);
    if (r < 0) r += 360.0;
    return r - 180.0;
}

std::optional<Instant> utcInstant(int year, int month, int day, int hour, int minute, double second) {
    if (month < 1 || month > 12 || day < 1 || day > daysInMonth(year, month) || hour < 0 || hour > 23 || minute < 0 ||
        minute > 59 || !(second >= 0.0 && second < 61.0))
        return std::nullopt;
    try {
        if (year >= Instant::kFirstValidYear) return Instant::fromUtc(year, month, day, hour, minute, second);
        // The Instant's count reaches back to about 1708; stay well inside it.
        if (year < 1800) return std::nullopt;
        if (second >= 60.0) return std::nullopt;  // no leap seconds before 1972
        Instant base = Instant::fromUtc(Instant::kFirstValidYear, 1, 1, 0, 0, 0.0);
        auto days = daysFromCivil(year, month, day) - daysFromCivil(Instant::kFirstValidYear, 1, 1);
        auto ns = (days * 86400 + hour * 3600 + minute * 60) * std::int64_t{1000000000};
        return base.plusNanoseconds(ns).plusSeconds(second);
    } catch (const InputError&) {
        return std::nullopt;
    }
}

std::optional<Instant> parseIsoInstant(std::string_view s) {
    s = trim(s);
    try {
        return Instant::parseIso8601(s);
    } catch (const InputError&) {
    }
    // Only the plain 'YYYY-MM-DDTHH:MM:SS[.fff]Z' form is retried, for years before 1950.
    auto y = parseDigits(s, 0, 4), mo = parseDigits(s, 5, 2), d = parseDigits(s, 8, 2), h = parseDigits(s, 11, 2),
         mi = parseDigits(s, 14, 2);
    if (!y || !mo || !d || !h || !mi || *y >= Instant::kFirstValidYear || s.size() < 20 || s[4] != '-' || s[7] != '-' ||
        (s[10] != 'T' && s[10] != ' ') || s[13] != ':' || s[16] != ':' || s.back() != 'Z')
        return std::nullopt;
    auto sec = parseDouble(s.substr(17, s.size() - 18));
    if (!sec || s[17] == '-' || s[17] == '+') return std::nullopt;
    return utcInstant(*y, *mo, *d, *h, *mi, *sec);
}

Instant relativeTimeOrigin() {
    return Instant::fromUtc(2000, 1, 1, 0, 0, 0.0);
}

}  // namespace skylit::sim::traj
