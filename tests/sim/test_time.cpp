// Tests of sim/time.h: the TAI - UTC table and UTC -> TT / UT1 against ERFA's values
// (tests/data/sun/time_vectors.csv, made by make_sun_data.py from pyerfa), the leap-second
// rules, ISO 8601 parsing and its errors, and the calendar edges (2100 is not a leap year).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "base/error.h"
#include "sim/time.h"

namespace skylit::sim {
namespace {

std::vector<std::vector<std::string>> readRows(const std::string& kind) {
    std::ifstream in(std::string(SKYLIT_TEST_DATA) + "/sun/time_vectors.csv");
    EXPECT_TRUE(in.good());
    std::vector<std::vector<std::string>> rows;
    std::string line;
    while (std::getline(in, line)) {
        if (line.rfind(kind + ",", 0) != 0) continue;
        std::vector<std::string> f;
        std::stringstream ss(line);
        std::string cell;
        while (std::getline(ss, cell, ',')) f.push_back(cell);
        rows.push_back(f);
    }
    return rows;
}

TEST(Time, TaiMinusUtcMatchesErfaEveryMonth1950To2100) {
    const auto rows = readRows("dat");
    ASSERT_GT(rows.size(), 5000u);
    for (const auto& r : rows) {
        const double got = taiMinusUtcSeconds(std::stoi(r[1]), std::stoi(r[2]), std::stoi(r[3]), std::stod(r[4]));
        EXPECT_NEAR(got, std::stod(r[5]), 1e-9) << r[1] << "-" << r[2] << "-" << r[3] << " fd " << r[4];
    }
}

TEST(Time, LeapSecondDaysAreExactlyTheDaysErfaStepsByOne) {
    // A leap-second day is the last day of a month after which ERFA's TAI - UTC rises by
    // exactly 1 s; compare over every month 1972..2100 using the ERFA rows.
    const auto rows = readRows("dat");
    int leapDays = 0;
    for (std::size_t i = 0; i + 3 < rows.size(); i += 3) {
        const int y = std::stoi(rows[i][1]), m = std::stoi(rows[i][2]);
        if (y < 1972) continue;
        const double before = std::stod(rows[i + 2][5]);  // day 28 of this month
        const double after = std::stod(rows[i + 3][5]);   // day 1 of the next
        const bool erfaLeap = std::fabs(after - before - 1.0) < 1e-12;
        EXPECT_EQ(isLeapSecondDay(y, m, daysInMonth(y, m)), erfaLeap) << y << "-" << m;
        leapDays += erfaLeap ? 1 : 0;
        if (erfaLeap) {
            const Instant last = Instant::fromUtc(y, m, daysInMonth(y, m), 23, 59, 59.0);
            const Instant leap = Instant::fromUtc(y, m, daysInMonth(y, m), 23, 59, 60.0);
            const Instant next = Instant::fromUtc(m == 12 ? y + 1 : y, m == 12 ? 1 : m + 1, 1, 0, 0, 0.0);
            EXPECT_EQ(leap.nanosecondsSince(last), 1'000'000'000);
            EXPECT_EQ(next.nanosecondsSince(last), 2'000'000'000);
        }
    }
    EXPECT_EQ(leapDays, 27);  // 1972-06-30 .. 2016-12-31, per IERS Bulletin C
}

TEST(Time, JulianDatesMatchErfa) {
    const auto rows = readRows("jd");
    ASSERT_GT(rows.size(), 400u);
    // ERFA's second part holds the MJD-sized value, so its own resolution is about 0.6 us.
    constexpr double kTolS = 2e-6;
    for (const auto& r : rows) {
        const Instant t = Instant::parseIso8601(r[1]);
        const SplitDate tt = t.jdTt(), ut1 = t.jdUt1(), utc = t.jdUtc();
        EXPECT_NEAR(((tt.day - std::stod(r[2])) + (tt.fraction - std::stod(r[3]))) * 86400.0, 0.0, kTolS) << r[1];
        EXPECT_NEAR(((ut1.day - std::stod(r[4])) + (ut1.fraction - std::stod(r[5]))) * 86400.0, 0.0, kTolS) << r[1];
        EXPECT_NEAR(((utc.day - std::stod(r[6])) + (utc.fraction - std::stod(r[7]))) * 86400.0, 0.0, kTolS) << r[1];
    }
}

TEST(Time, TtMinusUtcIsExactAfterTheLastLeapSecond) {
    const Instant t = Instant::fromUtc(2020, 5, 17, 10, 0, 0.0);
    const SplitDate utc = t.mjdUtc(), tt = t.mjdTt();
    EXPECT_EQ(tt.day, utc.day);
    EXPECT_NEAR((tt.fraction - utc.fraction) * 86400.0, 69.184, 1e-9);
    EXPECT_DOUBLE_EQ(t.taiMinusUtcSeconds(), 37.0);
}

TEST(Time, AcceptsTheLeapSecondOnlyOnLeapSecondDays) {
    EXPECT_NO_THROW(Instant::parseIso8601("2016-12-31T23:59:60Z"));
    EXPECT_NO_THROW(Instant::parseIso8601("2015-06-30T23:59:60.999Z"));
    EXPECT_NO_THROW(Instant::parseIso8601("1972-06-30T23:59:60Z"));
    EXPECT_THROW(Instant::parseIso8601("2016-12-30T23:59:60Z"), InputError);
    EXPECT_THROW(Instant::parseIso8601("2017-12-31T23:59:60Z"), InputError);
    EXPECT_THROW(Instant::parseIso8601("2016-12-31T23:58:60Z"), InputError);
    EXPECT_THROW(Instant::fromUtc(2016, 12, 30, 23, 59, 60.0), InputError);
    EXPECT_THROW(Instant::fromUtc(2016, 12, 31, 22, 59, 60.0), InputError);
    // The UTC time, not the local one, must be 23:59:60.
    EXPECT_EQ(Instant::parseIso8601("2016-12-31T18:59:60-05:00"), Instant::parseIso8601("2016-12-31T23:59:60Z"));
    EXPECT_EQ(Instant::parseIso8601("2017-01-01T05:29:60.25+05:30"), Instant::parseIso8601("2016-12-31T23:59:60.25Z"));
    EXPECT_THROW(Instant::parseIso8601("2016-12-31T23:59:60+01:00"), InputError);
}

TEST(Time, LeapSecondPrintsAs60AndRoundTrips) {
    const Instant t = Instant::parseIso8601("2016-12-31T23:59:60.500Z");
    EXPECT_EQ(t.toIso8601Utc(3), "2016-12-31T23:59:60.500Z");
    EXPECT_EQ(t.utc().second, 60.5);
    EXPECT_EQ(t.plusSeconds(0.5).toIso8601Utc(0), "2017-01-01T00:00:00Z");
    EXPECT_EQ(t.plusSeconds(-1.0).toIso8601Utc(1), "2016-12-31T23:59:59.5Z");
    // Printing truncates, so 59.9999999996 never shows as 60 or the next minute.
    EXPECT_EQ(Instant::parseIso8601("2020-01-01T23:59:59.9999999Z").toIso8601Utc(3), "2020-01-01T23:59:59.999Z");
}

TEST(Time, RoundTripsIsoAtNanosecondsOverTheValidatedRange) {
    for (const auto& r : readRows("jd")) {
        const Instant t = Instant::parseIso8601(r[1]);
        EXPECT_EQ(t.toIso8601Utc(9), r[1]);
    }
}

TEST(Time, ParsesOffsetsFractionsAndPlainUtc) {
    const Instant z = Instant::parseIso8601("2003-10-17T19:30:30Z");
    EXPECT_EQ(Instant::parseIso8601("2003-10-17T12:30:30-07:00"), z);
    EXPECT_EQ(Instant::parseIso8601("2003-10-17T12:30:30-0700"), z);
    EXPECT_EQ(Instant::parseIso8601("2003-10-18T01:00:30+05:30"), z);
    EXPECT_EQ(Instant::parseIso8601("2003-10-17T19:30:30"), z);
    EXPECT_EQ(Instant::parseIso8601("2003-10-17 19:30:30"), z);
    EXPECT_EQ(Instant::parseIso8601("2003-10-17T19:30:30.25Z").nanosecondsSince(z), 250'000'000);
    EXPECT_EQ(Instant::parseIso8601("2003-10-17T19:30Z").nanosecondsSince(z), -30'000'000'000);
    EXPECT_EQ(z, Instant::fromUtc(2003, 10, 17, 19, 30, 30.0));
    // The offset crosses a month and a year end.
    EXPECT_EQ(Instant::parseIso8601("2000-12-31T23:30:00-01:00"), Instant::fromUtc(2001, 1, 1, 0, 30, 0.0));
}

TEST(Time, ReportsWhatIsWrongAndWhere) {
    auto columnOf = [](const char* text) {
        try {
            Instant::parseIso8601(text);
        } catch (const InputError& e) {
            return e.column();
        }
        return -1L;
    };
    EXPECT_EQ(columnOf("2020-13-01T00:00:00Z"), 6);
    EXPECT_EQ(columnOf("2020-02-30T00:00:00Z"), 9);
    EXPECT_EQ(columnOf("2020-02-01T24:00:00Z"), 12);
    EXPECT_EQ(columnOf("2020-02-01T00:00:00Q"), 20);
    EXPECT_EQ(columnOf("2020-02-01"), 11);
    EXPECT_EQ(columnOf("20x0-02-01T00:00:00Z"), 3);
    EXPECT_EQ(columnOf(""), 1);
    try {
        Instant::parseIso8601("2021-06-30T23:59:60Z");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("leap-second"), std::string::npos) << e.what();
    }
}

TEST(Time, RejectsYearsOutsideTheValidatedRange) {
    EXPECT_THROW(Instant::parseIso8601("1949-12-31T23:59:59Z"), InputError);
    EXPECT_THROW(Instant::parseIso8601("2101-01-01T00:00:00Z"), InputError);
    EXPECT_THROW(Instant::parseIso8601("2100-12-31T23:30:00-01:00"), InputError);  // 2101 in UTC
    EXPECT_NO_THROW(Instant::parseIso8601("1950-01-01T00:00:00Z"));
    EXPECT_NO_THROW(Instant::parseIso8601("2100-12-31T23:59:59.999Z"));
    EXPECT_THROW(Instant::fromUtc(1900, 1, 1, 0, 0, 0.0), InputError);
}

TEST(Time, Year2100IsNotALeapYear) {
    EXPECT_THROW(Instant::parseIso8601("2100-02-29T00:00:00Z"), InputError);
    EXPECT_NO_THROW(Instant::parseIso8601("2000-02-29T00:00:00Z"));
    const Instant feb28 = Instant::parseIso8601("2100-02-28T12:00:00Z");
    const Instant mar1 = Instant::parseIso8601("2100-03-01T12:00:00Z");
    EXPECT_EQ(mar1.secondsSince(feb28), 86400.0);
    EXPECT_EQ(feb28.plusSeconds(86400.0).toIso8601Utc(0), "2100-03-01T12:00:00Z");
}

TEST(Time, PosixSecondsSkipLeapSeconds) {
    EXPECT_EQ(Instant::fromUnixSeconds(0.0), Instant::fromUtc(1970, 1, 1, 0, 0, 0.0));
    EXPECT_EQ(Instant::fromUnixSeconds(1483228800.0), Instant::fromUtc(2017, 1, 1, 0, 0, 0.0));
    EXPECT_DOUBLE_EQ(Instant::fromUtc(2017, 1, 1, 0, 0, 0.0).unixSeconds(), 1483228800.0);
    // Two POSIX seconds apart across the leap second are three SI seconds.
    EXPECT_EQ(Instant::fromUnixSeconds(1483228801.0).secondsSince(Instant::fromUnixSeconds(1483228799.0)), 3.0);
    EXPECT_THROW(Instant::fromUnixSeconds(std::nan("")), InputError);
}

TEST(Time, TaiMinusUtcIsZeroBefore1960AndDriftsUntil1972) {
    EXPECT_EQ(Instant::fromUtc(1955, 6, 1, 0, 0, 0.0).taiMinusUtcSeconds(), 0.0);
    const double a = Instant::fromUtc(1966, 1, 1, 0, 0, 0.0).taiMinusUtcSeconds();
    const double b = Instant::fromUtc(1966, 1, 11, 0, 0, 0.0).taiMinusUtcSeconds();
    EXPECT_NEAR(b - a, 10 * 0.0025920, 1e-12);  // eraDat's 1966 drift rate, s/day
    // And the UTC label of that TAI count round-trips in the drift era too.
    EXPECT_EQ(Instant::fromUtc(1966, 1, 11, 7, 8, 9.123456789).toIso8601Utc(9), "1966-01-11T07:08:09.123456789Z");
}

TEST(Time, CivilDaysRoundTrip) {
    for (std::int64_t d = -80000; d < 80000; d += 7) {
        int y = 0, m = 0, dd = 0;
        civilFromDays(d, y, m, dd);
        ASSERT_EQ(daysFromCivil(y, m, dd), d);
        ASSERT_GE(dd, 1);
        ASSERT_LE(dd, daysInMonth(y, m));
    }
    EXPECT_EQ(daysFromCivil(2000, 1, 1), 10957);
}

}  // namespace
}  // namespace skylit::sim
