// Time scales for the simulation: one lossless instant type and the conversions between
// UTC, TAI, TT and UT1 that the sun and the trajectory loaders need. An Instant holds a
// count of TAI nanoseconds (a uniform scale, so differences are exact SI durations); UTC
// is a labelling of that count with leap seconds, read from a table embedded in time.cpp.
//
// Conventions (docs/architecture.md, "Time"):
// - TAI - UTC is ERFA's eraDat: 0 before 1960, the drifting "rubber second" offsets of
//   1960-1971, then whole leap seconds from 1972-01-01 (10 s) to 2017-01-01 (37 s). The
//   table is taken from the USNO file tai-utc.dat and IERS Bulletin C; see time.cpp for
//   how to add a leap second. After the last entry, 37 s is assumed: if IERS announces
//   a new leap second, instants after it are off by one second until the table is updated.
// - TT = TAI + 32.184 s exactly.
// - UT1 = UTC (DUT1 taken as 0, as ERFA does with dut1 = 0). |DUT1| <= 0.9 s, and the Earth
//   turns 15.04 arcseconds per second of time, so this costs at most 13.5" of hour angle
//   (about 13.5" cos(declination) on the sky) against the true UT1. During a leap second
//   UT1 is UTC's day plus seconds past midnight (ERFA's eraUtcut1), so it steps back 1 s.
// - Validated range: UTC years 1950 to 2100 inclusive. fromUtc and parseIso8601 reject
//   years outside it; arithmetic may leave it (the count covers about 1708 to 2292), and
//   the conversions then still run, with the table extended flat at both ends.
#pragma once

#include <compare>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace skylit::sim {

// A Julian date (or MJD) kept as two doubles whose sum is the date, so that no precision
// is lost: `day` is the whole part (for JD, a value ending in .5, i.e. the JD of 0h), and
// `fraction` the part of the day in [0, 1) (on a UTC leap-second day the UTC fraction
// follows ERFA: seconds / 86401). Resolution of `fraction`: about 1e-11 s.
struct SplitDate {
    double day = 0.0;
    double fraction = 0.0;
    double value() const { return day + fraction; }  // loses about 20 us at JD magnitude
};

// Broken-down UTC. `second` lies in [0, 60), or in [60, 61) during a positive leap second.
struct UtcFields {
    int year = 2000;
    int month = 1;
    int day = 1;
    int hour = 0;
    int minute = 0;
    double second = 0.0;
};

class Instant {
public:
    static constexpr int kFirstValidYear = 1950;
    static constexpr int kLastValidYear = 2100;
    static constexpr double kTtMinusTaiSeconds = 32.184;

    // The epoch of the count: 2000-01-01T00:00:00 TAI (MJD 51544.0 TAI).
    constexpr Instant() = default;
    static constexpr Instant fromTaiNanoseconds(std::int64_t ns) { return Instant(ns); }
    constexpr std::int64_t taiNanoseconds() const { return taiNs_; }

    // A UTC calendar instant. `second` is rounded to the nearest nanosecond. Throws
    // InputError naming the field when a field is out of range, when the year is outside
    // [1950, 2100], or when second >= 60 anywhere but 23:59 of a day ending in a positive
    // leap second (e.g. 2016-12-31).
    static Instant fromUtc(int year, int month, int day, int hour, int minute, double second);

    // ISO 8601 extended form: YYYY-MM-DDTHH:MM[:SS[.fff...]] followed by 'Z', '+hh:mm',
    // '-hh:mm' (also '+hhmm', '+hh'), or nothing (then read as UTC). 'T' may also be a
    // space. A leap second is accepted where its UTC time, after removing the offset, is
    // 23:59:60 on a leap-second day. Throws InputError (column = 1-based position of the
    // offending character) with the reason.
    static Instant parseIso8601(std::string_view text);

    // POSIX time: seconds since 1970-01-01T00:00:00 UTC counting every day as 86400 s
    // (leap seconds are not counted; a POSIX second that repeats maps to the later one).
    // Resolution: the double's, about 0.2 us in 2020. Throws InputError if not finite.
    static Instant fromUnixSeconds(double unixSeconds);
    double unixSeconds() const;  // inverse; during a leap second returns the next day's 0h

    // The range an Instant may hold after arithmetic on input: 1800-01-01T00:00:00 TAI
    // (recordings carry mission dates such as DCS's 1944) to 2101-01-01T00:00:00 TAI.
    // Conversions to calendar and the sun keep their own narrower range, 1950..2100.
    static constexpr std::int64_t kEarliestTaiNs = -73'048LL * 86'400 * 1'000'000'000;
    static constexpr std::int64_t kLatestTaiNs = 36'890LL * 86'400 * 1'000'000'000;

    // Arithmetic in SI seconds of TAI; the offset is rounded to the nearest nanosecond.
    // tryPlusSeconds gives nullopt when the offset is not finite, exceeds
    // limits::kMaxTimeOffsetS, or the result leaves [kEarliestTaiNs, kLatestTaiNs]; it never
    // overflows. plusSeconds throws InputError in those cases (callers with a location
    // use tryPlusSeconds and name it).
    std::optional<Instant> tryPlusSeconds(double seconds) const;
    Instant plusSeconds(double seconds) const;
    constexpr Instant plusNanoseconds(std::int64_t ns) const { return Instant(taiNs_ + ns); }
    // Exact to 1 ns as an integer; as a double, exact below 104 days, else to ~1e-16 relative.
    double secondsSince(Instant earlier) const;
    constexpr std::int64_t nanosecondsSince(Instant earlier) const { return taiNs_ - earlier.taiNs_; }

    UtcFields utc() const;
    // e.g. "2016-12-31T23:59:60.500Z"; fractionDigits in [0, 9], truncated (not rounded)
    // so that a printed time never rolls into the next second, minute or day.
    std::string toIso8601Utc(int fractionDigits = 3) const;

    double taiMinusUtcSeconds() const;  // eraDat at this instant's UTC date and time

    // Julian dates, split (ERFA's two-part convention, ready for eraXxx(d1, d2) calls).
    SplitDate jdTai() const;
    SplitDate jdTt() const;
    SplitDate jdUtc() const;  // ERFA's quasi-JD for UTC (as eraDtf2d gives it)
    SplitDate jdUt1() const;  // with UT1 = UTC, see the conventions above
    SplitDate mjdTai() const;
    SplitDate mjdTt() const;
    SplitDate mjdUtc() const;
    // Julian centuries of TT since J2000.0 (2000-01-01T12:00:00 TT), as one double:
    // resolution about 1e-17 centuries = 30 ns, ample for precession and the sun.
    double julianCenturiesTt() const;

    friend constexpr auto operator<=>(Instant, Instant) = default;

private:
    constexpr explicit Instant(std::int64_t taiNs) : taiNs_(taiNs) {}
    std::int64_t taiNs_ = 0;
};

// TAI - UTC in seconds at UTC (year, month, day) plus `fractionOfDay` in [0, 1), exactly
// as ERFA's eraDat: 0 before 1960, drift terms for 1960-1971, leap seconds after. Throws
// InputError on an invalid month or day (any year is accepted: the table is flat outside).
double taiMinusUtcSeconds(int year, int month, int day, double fractionOfDay = 0.0);

// True when UTC (year, month, day) ends in a positive leap second (23:59:60 exists).
bool isLeapSecondDay(int year, int month, int day);

// Days since 1970-01-01 of a proleptic Gregorian date, and its inverse; valid for any
// int year (no range check, no throw). Shared with the trajectory loaders.
std::int64_t daysFromCivil(int year, int month, int day);
void civilFromDays(std::int64_t days, int& year, int& month, int& day);
int daysInMonth(int year, int month);  // 0 when month is outside 1..12

}  // namespace skylit::sim
