// The Instant type's conversions: the embedded TAI - UTC table, UTC calendar <-> TAI
// nanoseconds, the ISO 8601 parser and printer, and the Julian dates of each scale. All
// day arithmetic is on integers (MJD days, nanoseconds) so that nothing drifts; doubles
// appear only for the pre-1972 drift terms and for the split Julian-date fractions.
#include "sim/time.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <limits>

#include "base/check.h"
#include "base/error.h"
#include "sim/input_limits.h"

namespace skylit::sim {
namespace {

constexpr std::int64_t kNsPerSecond = 1'000'000'000;
constexpr std::int64_t kNsPerDay = 86'400 * kNsPerSecond;
constexpr std::int64_t kEpochMjd = 51544;      // 2000-01-01, the Instant epoch (TAI)
constexpr std::int64_t kUnixEpochMjd = 40587;  // 1970-01-01
constexpr double kMjdZeroJd = 2400000.5;

// TAI - UTC from 1960, one row per change: the UTC date it takes effect (at 0h), the
// offset in seconds, and for 1960-1971 the drift term (offset += (MJD - refMjd) * rate).
// Source: USNO https://maia.usno.navy.mil/ser7/tai-utc.dat for the drift era, IERS
// Bulletin C (https://hpiers.obspm.fr/iers/bul/bulc/Leap_Second.dat) for leap seconds;
// ERFA's eraDat holds the same values and tests/data/sun/time_vectors.csv, made by
// tests/data/sun/make_vectors.py from pyerfa, pins every row.
// To add a leap second announced in Bulletin C: append {year, month (of the day after
// the leap, i.e. 1 or 7), offset + 1, 0, 0}, regenerate the vectors with a pyerfa that
// knows it, add the day to the leap-second tests, and update the header's "37 s" note.
struct OffsetRow {
    int year;
    int month;
    double offsetS;
    double refMjd;
    double rateSPerDay;
};
constexpr std::array<OffsetRow, 42> kOffsets{{
    {1960, 1, 1.4178180, 37300.0, 0.0012960},
    {1961, 1, 1.4228180, 37300.0, 0.0012960},
    {1961, 8, 1.3728180, 37300.0, 0.0012960},
    {1962, 1, 1.8458580, 37665.0, 0.0011232},
    {1963, 11, 1.9458580, 37665.0, 0.0011232},
    {1964, 1, 3.2401300, 38761.0, 0.0012960},
    {1964, 4, 3.3401300, 38761.0, 0.0012960},
    {1964, 9, 3.4401300, 38761.0, 0.0012960},
    {1965, 1, 3.5401300, 38761.0, 0.0012960},
    {1965, 3, 3.6401300, 38761.0, 0.0012960},
    {1965, 7, 3.7401300, 38761.0, 0.0012960},
    {1965, 9, 3.8401300, 38761.0, 0.0012960},
    {1966, 1, 4.3131700, 39126.0, 0.0025920},
    {1968, 2, 4.2131700, 39126.0, 0.0025920},
    {1972, 1, 10.0, 0, 0},
    {1972, 7, 11.0, 0, 0},
    {1973, 1, 12.0, 0, 0},
    {1974, 1, 13.0, 0, 0},
    {1975, 1, 14.0, 0, 0},
    {1976, 1, 15.0, 0, 0},
    {1977, 1, 16.0, 0, 0},
    {1978, 1, 17.0, 0, 0},
    {1979, 1, 18.0, 0, 0},
    {1980, 1, 19.0, 0, 0},
    {1981, 7, 20.0, 0, 0},
    {1982, 7, 21.0, 0, 0},
    {1983, 7, 22.0, 0, 0},
    {1985, 7, 23.0, 0, 0},
    {1988, 1, 24.0, 0, 0},
    {1990, 1, 25.0, 0, 0},
    {1991, 1, 26.0, 0, 0},
    {1992, 7, 27.0, 0, 0},
    {1993, 7, 28.0, 0, 0},
    {1994, 7, 29.0, 0, 0},
    {1996, 1, 30.0, 0, 0},
    {1997, 7, 31.0, 0, 0},
    {1999, 1, 32.0, 0, 0},
    {2006, 1, 33.0, 0, 0},
    {2009, 1, 34.0, 0, 0},
    {2012, 7, 35.0, 0, 0},
    {2015, 7, 36.0, 0, 0},
    {2017, 1, 37.0, 0, 0},
}};
constexpr std::size_t kFirstLeapRow = 15;  // 1972-07: rows from here are whole leap seconds

std::int64_t mjdFromCivil(int y, int m, int d) {
    return daysFromCivil(y, m, d) + kUnixEpochMjd;
}

// The MJD on which each row takes effect, computed once (every conversion looks rows up).
const std::array<std::int64_t, kOffsets.size()>& rowStartMjds() {
    static const auto starts = [] {
        std::array<std::int64_t, kOffsets.size()> s{};
        for (std::size_t i = 0; i < kOffsets.size(); ++i) s[i] = mjdFromCivil(kOffsets[i].year, kOffsets[i].month, 1);
        return s;
    }();
    return starts;
}

// Index of the row in force on UTC day `mjd`, or -1 before 1960. Searched from the end:
// most instants a simulation sees are after the last leap second.
int rowAt(std::int64_t mjd) {
    const auto& starts = rowStartMjds();
    for (int i = static_cast<int>(starts.size()) - 1; i >= 0; --i)
        if (starts[static_cast<std::size_t>(i)] <= mjd) return i;
    return -1;
}

// TAI - UTC at UTC day `mjd` plus `fractionOfDay`, in seconds (eraDat's formula).
double offsetSeconds(std::int64_t mjd, double fractionOfDay) {
    const int i = rowAt(mjd);
    if (i < 0) return 0.0;
    const OffsetRow& r = kOffsets[static_cast<std::size_t>(i)];
    return r.offsetS + (static_cast<double>(mjd) + fractionOfDay - r.refMjd) * r.rateSPerDay;
}
double driftRate(std::int64_t mjd) {
    const int i = rowAt(mjd);
    return i < 0 ? 0.0 : kOffsets[static_cast<std::size_t>(i)].rateSPerDay;
}
std::int64_t toNs(double seconds) {
    return std::llround(seconds * 1e9);
}

// TAI nanoseconds (since the epoch) at 0h UTC of day `mjd`.
std::int64_t taiAtUtcMidnight(std::int64_t mjd) {
    return (mjd - kEpochMjd) * kNsPerDay + toNs(offsetSeconds(mjd, 0.0));
}

// The UTC day containing `taiNs`, and the UTC nanoseconds since its 0h (>= 86400 s during
// a leap second). In the drift era UTC seconds were longer than SI seconds by the rate.
struct UtcDayTime {
    std::int64_t mjd;
    std::int64_t ns;
};
UtcDayTime utcFromTai(std::int64_t taiNs) {
    std::int64_t mjd = kEpochMjd + (taiNs >= 0 ? taiNs / kNsPerDay : -((-taiNs - 1) / kNsPerDay) - 1);
    while (taiAtUtcMidnight(mjd) > taiNs) --mjd;
    while (taiAtUtcMidnight(mjd + 1) <= taiNs) ++mjd;
    const std::int64_t siNs = taiNs - taiAtUtcMidnight(mjd);
    const double rate = driftRate(mjd);
    if (rate == 0.0) return {mjd, siNs};
    return {mjd, std::llround(static_cast<double>(siNs) / (1.0 + rate / 86400.0))};
}

std::int64_t taiFromUtc(std::int64_t mjd, std::int64_t utcNs) {
    const double fd = static_cast<double>(utcNs) / static_cast<double>(kNsPerDay);
    return (mjd - kEpochMjd) * kNsPerDay + utcNs + toNs(offsetSeconds(mjd, fd));
}

// Length of UTC day `mjd` in UTC seconds, as eraDtf2d counts it (86401 on a leap day).
double utcDayLengthSeconds(std::int64_t mjd) {
    const double dat0 = offsetSeconds(mjd, 0.0);
    const double dlod = 2.0 * (offsetSeconds(mjd, 0.5) - dat0);
    return 86400.0 + (offsetSeconds(mjd + 1, 0.0) - (dat0 + dlod));
}

std::int64_t floorDiv(std::int64_t a, std::int64_t b) {
    const std::int64_t q = a / b;
    return (a % b != 0 && ((a < 0) != (b < 0))) ? q - 1 : q;
}

SplitDate splitMjd(std::int64_t nsSinceEpoch) {
    const std::int64_t days = floorDiv(nsSinceEpoch, kNsPerDay);
    const std::int64_t rem = nsSinceEpoch - days * kNsPerDay;
    return {static_cast<double>(kEpochMjd + days), static_cast<double>(rem) / static_cast<double>(kNsPerDay)};
}
SplitDate jdFromMjd(SplitDate m) {
    return {m.day + kMjdZeroJd, m.fraction};
}

constexpr std::int64_t kTtMinusTaiNs = 32'184'000'000;

void checkYear(int year, const char* what) {
    if (year < Instant::kFirstValidYear || year > Instant::kLastValidYear)
        throw InputError(std::string(what) + " year " + std::to_string(year) +
                         " is outside the validated range 1950..2100");
}

}  // namespace

std::int64_t daysFromCivil(int year, int month, int day) {
    // Shift the year to start in March so that the leap day is the last day of the year.
    const std::int64_t y = static_cast<std::int64_t>(year) - (month <= 2 ? 1 : 0);
    const std::int64_t era = floorDiv(y, 400);
    const std::int64_t yoe = y - era * 400;                          // [0, 399]
    const std::int64_t mp = (month + 9) % 12;                        // March = 0
    const std::int64_t doy = (153 * mp + 2) / 5 + day - 1;           // [0, 365]
    const std::int64_t doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;  // [0, 146096]
    return era * 146097 + doe - 719468;
}

void civilFromDays(std::int64_t days, int& year, int& month, int& day) {
    const std::int64_t z = days + 719468;
    const std::int64_t era = floorDiv(z, 146097);
    const std::int64_t doe = z - era * 146097;
    const std::int64_t yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;
    const std::int64_t doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    const std::int64_t mp = (5 * doy + 2) / 153;
    day = static_cast<int>(doy - (153 * mp + 2) / 5 + 1);
    month = static_cast<int>(mp < 10 ? mp + 3 : mp - 9);
    year = static_cast<int>(yoe + era * 400 + (month <= 2 ? 1 : 0));
}

int daysInMonth(int year, int month) {
    static constexpr int kDays[12] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
    if (month < 1 || month > 12) return 0;
    const bool leap = (year % 4 == 0 && year % 100 != 0) || year % 400 == 0;
    return kDays[month - 1] + (month == 2 && leap ? 1 : 0);
}

double taiMinusUtcSeconds(int year, int month, int day, double fractionOfDay) {
    if (month < 1 || month > 12) throw InputError("month " + std::to_string(month) + " is not in 1..12");
    if (day < 1 || day > daysInMonth(year, month))
        throw InputError("day " + std::to_string(day) + " is not in 1.." + std::to_string(daysInMonth(year, month)));
    return offsetSeconds(mjdFromCivil(year, month, day), fractionOfDay);
}

bool isLeapSecondDay(int year, int month, int day) {
    if (month < 1 || month > 12 || day != daysInMonth(year, month)) return false;
    const std::int64_t next = mjdFromCivil(year, month, day) + 1;
    for (std::size_t i = kFirstLeapRow; i < kOffsets.size(); ++i)
        if (rowStartMjds()[i] == next) return true;
    return false;
}

Instant Instant::fromUtc(int year, int month, int day, int hour, int minute, double second) {
    checkYear(year, "UTC");
    if (month < 1 || month > 12) throw InputError("month " + std::to_string(month) + " is not in 1..12");
    if (day < 1 || day > daysInMonth(year, month))
        throw InputError("day " + std::to_string(day) + " is not in 1.." + std::to_string(daysInMonth(year, month)) +
                         " for " + std::to_string(year) + "-" + std::to_string(month));
    if (hour < 0 || hour > 23) throw InputError("hour " + std::to_string(hour) + " is not in 0..23");
    if (minute < 0 || minute > 59) throw InputError("minute " + std::to_string(minute) + " is not in 0..59");
    if (!std::isfinite(second) || second < 0.0 || second >= 61.0)
        throw InputError("second " + std::to_string(second) + " is not in [0, 60)");
    if (second >= 60.0) {
        if (!(hour == 23 && minute == 59 && isLeapSecondDay(year, month, day))) {
            char buf[160];
            std::snprintf(buf, sizeof buf,
                          "second %.9g is not in [0, 60): %04d-%02d-%02dT%02d:%02d is not the last "
                          "minute of a leap-second day",
                          second, year, month, day, hour, minute);
            throw InputError(buf);
        }
    }
    const std::int64_t mjd = mjdFromCivil(year, month, day);
    const std::int64_t utcNs = (hour * 3600 + minute * 60) * kNsPerSecond + toNs(second);
    return Instant(taiFromUtc(mjd, utcNs));
}

namespace {

// A cursor over ISO 8601 text that reports 1-based columns in its errors.
struct Cursor {
    std::string_view text;
    std::size_t pos = 0;

    [[noreturn]] void fail(const std::string& why) const {
        throw InputError("", 0, static_cast<long>(pos + 1), "bad ISO 8601 time '" + std::string(text) + "': " + why);
    }
    bool atEnd() const { return pos >= text.size(); }
    char peek() const { return atEnd() ? '\0' : text[pos]; }
    int digits(int count, const char* field) {
        int v = 0;
        for (int i = 0; i < count; ++i) {
            const char c = peek();
            if (c < '0' || c > '9') fail(std::string("expected ") + std::to_string(count) + " digits for the " + field);
            v = v * 10 + (c - '0');
            ++pos;
        }
        return v;
    }
    void expect(char c, const char* what) {
        if (peek() != c) fail(std::string("expected '") + c + "' " + what);
        ++pos;
    }
};

}  // namespace

Instant Instant::parseIso8601(std::string_view text) {
    Cursor c{text};
    while (!c.atEnd() && (c.peek() == ' ' || c.peek() == '\t')) ++c.pos;
    const std::size_t yearPos = c.pos;
    const int year = c.digits(4, "year");
    c.expect('-', "after the year");
    const std::size_t monthPos = c.pos;
    const int month = c.digits(2, "month");
    c.expect('-', "after the month");
    const std::size_t dayPos = c.pos;
    const int day = c.digits(2, "day");
    if (c.peek() != 'T' && c.peek() != 't' && c.peek() != ' ') c.fail("expected 'T' after the date");
    ++c.pos;
    const std::size_t hourPos = c.pos;
    const int hour = c.digits(2, "hour");
    c.expect(':', "after the hour");
    const std::size_t minutePos = c.pos;
    const int minute = c.digits(2, "minute");
    int wholeSecond = 0;
    std::int64_t fracNs = 0;
    std::size_t secondPos = c.pos;
    if (c.peek() == ':') {
        ++c.pos;
        secondPos = c.pos;
        wholeSecond = c.digits(2, "second");
        if (c.peek() == '.' || c.peek() == ',') {
            ++c.pos;
            int n = 0;
            std::int64_t scale = 100'000'000;
            while (c.peek() >= '0' && c.peek() <= '9') {
                // Digits past the nanosecond are read and dropped (truncation).
                if (scale > 0) fracNs += (c.peek() - '0') * scale;
                scale /= 10;
                ++c.pos;
                ++n;
            }
            if (n == 0) c.fail("expected digits after the decimal point");
        }
    }
    int offsetMinutes = 0;
    if (c.peek() == 'Z' || c.peek() == 'z') {
        ++c.pos;
    } else if (c.peek() == '+' || c.peek() == '-') {
        const int sign = c.peek() == '-' ? -1 : 1;
        ++c.pos;
        const int oh = c.digits(2, "offset hours");
        int om = 0;
        if (c.peek() == ':') {
            ++c.pos;
            om = c.digits(2, "offset minutes");
        } else if (c.peek() >= '0' && c.peek() <= '9') {
            om = c.digits(2, "offset minutes");
        }
        if (oh > 23 || om > 59) {
            --c.pos;
            c.fail("offset is not in -23:59..+23:59");
        }
        offsetMinutes = sign * (oh * 60 + om);
    }
    while (!c.atEnd() && (c.peek() == ' ' || c.peek() == '\t' || c.peek() == '\r')) ++c.pos;
    if (!c.atEnd()) c.fail("unexpected text after the time (expected 'Z', '+hh:mm', '-hh:mm' or the end)");

    // Field checks on the local fields first, so that errors point at what was written.
    auto failAt = [&](std::size_t p, const std::string& why) {
        c.pos = p;
        c.fail(why);
    };
    if (year < kFirstValidYear || year > kLastValidYear)
        failAt(yearPos, "year " + std::to_string(year) + " is outside the validated range 1950..2100");
    if (month < 1 || month > 12) failAt(monthPos, "month " + std::to_string(month) + " is not in 01..12");
    if (day < 1 || day > daysInMonth(year, month))
        failAt(dayPos, "day " + std::to_string(day) + " is not in 01.." + std::to_string(daysInMonth(year, month)) +
                           " for this month");
    if (hour > 23) failAt(hourPos, "hour " + std::to_string(hour) + " is not in 00..23");
    if (minute > 59) failAt(minutePos, "minute " + std::to_string(minute) + " is not in 00..59");
    if (wholeSecond > 60) failAt(secondPos, "second " + std::to_string(wholeSecond) + " is not in 00..60");

    // Move to UTC by whole minutes; the seconds field is unchanged by an offset.
    const std::int64_t localMinutes = mjdFromCivil(year, month, day) * 1440 + hour * 60 + minute - offsetMinutes;
    const std::int64_t mjd = floorDiv(localMinutes, 1440);
    const int minuteOfDay = static_cast<int>(localMinutes - mjd * 1440);
    int uy = 0, um = 0, ud = 0;
    civilFromDays(mjd - kUnixEpochMjd, uy, um, ud);
    if (wholeSecond == 60 && !(minuteOfDay == 1439 && isLeapSecondDay(uy, um, ud))) {
        char buf[160];
        std::snprintf(buf, sizeof buf,
                      "second 60 is only valid at 23:59:60 UTC of a leap-second day, "
                      "and %04d-%02d-%02d is not one",
                      uy, um, ud);
        failAt(secondPos, buf);
    }
    if (uy < kFirstValidYear || uy > kLastValidYear)
        failAt(yearPos, "the UTC year " + std::to_string(uy) + " is outside the validated range 1950..2100");
    const std::int64_t utcNs = static_cast<std::int64_t>(minuteOfDay) * 60 * kNsPerSecond + wholeSecond * kNsPerSecond +
                               fracNs;
    return Instant(taiFromUtc(mjd, utcNs));
}

Instant Instant::fromUnixSeconds(double unixSeconds) {
    if (!std::isfinite(unixSeconds)) throw InputError("POSIX time is not a finite number");
    const double days = std::floor(unixSeconds / 86400.0);
    if (std::fabs(days) > 1e6) throw InputError("POSIX time is outside the validated range 1950..2100");
    const auto d = static_cast<std::int64_t>(days);
    std::int64_t utcNs = toNs(unixSeconds - days * 86400.0);
    std::int64_t mjd = kUnixEpochMjd + d;
    if (utcNs >= kNsPerDay) {  // rounding reached the next midnight
        utcNs -= kNsPerDay;
        ++mjd;
    }
    int y = 0, m = 0, dd = 0;
    civilFromDays(mjd - kUnixEpochMjd, y, m, dd);
    checkYear(y, "POSIX time's");
    return Instant(taiFromUtc(mjd, utcNs));
}

double Instant::unixSeconds() const {
    const UtcDayTime u = utcFromTai(taiNs_);
    const std::int64_t ns = u.ns < kNsPerDay ? u.ns : kNsPerDay;
    return static_cast<double>(u.mjd - kUnixEpochMjd) * 86400.0 + static_cast<double>(ns) * 1e-9;
}

std::optional<Instant> Instant::tryPlusSeconds(double seconds) const {
    if (!std::isfinite(seconds) || std::fabs(seconds) > limits::kMaxTimeOffsetS) return std::nullopt;
    std::int64_t out = 0;
    if (__builtin_add_overflow(taiNs_, toNs(seconds), &out)) return std::nullopt;
    if (out < kEarliestTaiNs || out > kLatestTaiNs) return std::nullopt;
    return Instant(out);
}

Instant Instant::plusSeconds(double seconds) const {
    const std::optional<Instant> r = tryPlusSeconds(seconds);
    if (!r) {
        char buf[64];
        std::snprintf(buf, sizeof buf, "%.6g", seconds);
        throw InputError(std::string("a time offset of ") + buf +
                         " s leaves the range 1800-01-01..2101-01-01 an instant may hold");
    }
    return *r;
}

double Instant::secondsSince(Instant earlier) const {
    const std::int64_t d = taiNs_ - earlier.taiNs_;
    const std::int64_t whole = d / kNsPerSecond;
    return static_cast<double>(whole) + static_cast<double>(d - whole * kNsPerSecond) * 1e-9;
}

UtcFields Instant::utc() const {
    const UtcDayTime u = utcFromTai(taiNs_);
    UtcFields f;
    civilFromDays(u.mjd - kUnixEpochMjd, f.year, f.month, f.day);
    std::int64_t ns = u.ns;
    if (ns >= kNsPerDay) {  // the leap second: 23:59:60.x
        f.hour = 23;
        f.minute = 59;
        ns -= (23 * 3600 + 59 * 60) * kNsPerSecond;
    } else {
        f.hour = static_cast<int>(ns / (3600 * kNsPerSecond));
        ns -= f.hour * 3600 * kNsPerSecond;
        f.minute = static_cast<int>(ns / (60 * kNsPerSecond));
        ns -= f.minute * 60 * kNsPerSecond;
    }
    f.second = static_cast<double>(ns / kNsPerSecond) + static_cast<double>(ns % kNsPerSecond) * 1e-9;
    return f;
}

std::string Instant::toIso8601Utc(int fractionDigits) const {
    SKYLIT_CHECK(fractionDigits >= 0 && fractionDigits <= 9);
    const UtcDayTime u = utcFromTai(taiNs_);
    int y = 0, m = 0, d = 0;
    civilFromDays(u.mjd - kUnixEpochMjd, y, m, d);
    std::int64_t ns = u.ns;
    int hour = 23, minute = 59;
    if (ns >= kNsPerDay) {
        ns -= (23 * 3600 + 59 * 60) * kNsPerSecond;
    } else {
        hour = static_cast<int>(ns / (3600 * kNsPerSecond));
        ns -= hour * 3600 * kNsPerSecond;
        minute = static_cast<int>(ns / (60 * kNsPerSecond));
        ns -= minute * 60 * kNsPerSecond;
    }
    const auto sec = static_cast<int>(ns / kNsPerSecond);
    char buf[64];
    int n = std::snprintf(buf, sizeof buf, "%04d-%02d-%02dT%02d:%02d:%02d", y, m, d, hour, minute, sec);
    if (fractionDigits > 0) {
        std::int64_t frac = ns % kNsPerSecond;
        for (int i = fractionDigits; i < 9; ++i) frac /= 10;
        n += std::snprintf(buf + n, sizeof buf - static_cast<std::size_t>(n), ".%0*lld", fractionDigits,
                           static_cast<long long>(frac));
    }
    std::snprintf(buf + n, sizeof buf - static_cast<std::size_t>(n), "Z");
    return buf;
}

double Instant::taiMinusUtcSeconds() const {
    const UtcDayTime u = utcFromTai(taiNs_);
    return offsetSeconds(u.mjd, static_cast<double>(u.ns) / static_cast<double>(kNsPerDay));
}

SplitDate Instant::mjdTai() const {
    return splitMjd(taiNs_);
}
SplitDate Instant::mjdTt() const {
    return splitMjd(taiNs_ + kTtMinusTaiNs);
}
SplitDate Instant::mjdUtc() const {
    const UtcDayTime u = utcFromTai(taiNs_);
    return {static_cast<double>(u.mjd), static_cast<double>(u.ns) * 1e-9 / utcDayLengthSeconds(u.mjd)};
}
SplitDate Instant::jdTai() const {
    return jdFromMjd(mjdTai());
}
SplitDate Instant::jdTt() const {
    return jdFromMjd(mjdTt());
}
SplitDate Instant::jdUtc() const {
    return jdFromMjd(mjdUtc());
}
SplitDate Instant::jdUt1() const {
    // eraUtcut1 with dut1 = 0: UT1 = TAI - (TAI - UTC at 0h of the UTC day).
    const UtcDayTime u = utcFromTai(taiNs_);
    return jdFromMjd(splitMjd(taiNs_ - toNs(offsetSeconds(u.mjd, 0.0))));
}

double Instant::julianCenturiesTt() const {
    const std::int64_t sinceJ2000 = taiNs_ + kTtMinusTaiNs - kNsPerDay / 2;
    return static_cast<double>(sinceJ2000) / (36525.0 * 86400.0 * 1e9);
}

}  // namespace skylit::sim
