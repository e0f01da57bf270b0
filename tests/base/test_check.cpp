// The checks print what a report from a user's machine needs: the condition, file:line and,
// for the comparison forms, both operands, each evaluated once (a second evaluation would
// print, or do, something else). This file is built without NDEBUG, whatever the build
// type, so SKYLIT_DCHECK is live here; test_check_ndebug.cpp holds the other half.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <ostream>
#include <sstream>
#include <string>

#undef NDEBUG  // before check.h: its DCHECKs follow NDEBUG where it is first included
#include "base/check.h"

namespace {

using ::testing::HasSubstr;

// "test_check.cpp:<line>: CHECK failed: <what>", the line being the caller's.
std::string failure(int line, const std::string& what) {
    return "test_check.cpp:" + std::to_string(line) + ": CHECK failed: " + what + "\n";
}

enum class Colour : std::uint8_t { red = 7, green = 9 };

struct Knot {
    int index;
    bool operator==(const Knot&) const = default;
};
std::ostream& operator<<(std::ostream& os, const Knot& k) {
    return os << "knot #" << k.index;
}

struct Opaque {
    int v;
    bool operator==(const Opaque&) const = default;
};

TEST(CheckDeathTest, ConditionPrintsItsTextAndLocation) {
    const int n = 300;
    EXPECT_DEATH(SKYLIT_CHECK(n < 256), HasSubstr(failure(__LINE__, "n < 256")));
}

TEST(CheckDeathTest, ComparisonsPrintBothOperandsAndTheLocation) {
    const int n = 300, cap = 256;
    EXPECT_DEATH(SKYLIT_CHECK_LT(n, cap), HasSubstr(failure(__LINE__, "n < cap (300 vs 256)")));
    EXPECT_DEATH(SKYLIT_CHECK_LE(n, cap), HasSubstr(failure(__LINE__, "n <= cap (300 vs 256)")));
    EXPECT_DEATH(SKYLIT_CHECK_GT(cap, n), HasSubstr(failure(__LINE__, "cap > n (256 vs 300)")));
    EXPECT_DEATH(SKYLIT_CHECK_GE(cap, n), HasSubstr(failure(__LINE__, "cap >= n (256 vs 300)")));
    EXPECT_DEATH(SKYLIT_CHECK_EQ(n, cap), HasSubstr(failure(__LINE__, "n == cap (300 vs 256)")));
    EXPECT_DEATH(SKYLIT_CHECK_NE(n, 300), HasSubstr(failure(__LINE__, "n != 300 (300 vs 300)")));
}

TEST(Check, PassingComparisonsDoNothing) {
    const int n = 3;
    SKYLIT_CHECK(n == 3);
    SKYLIT_CHECK_EQ(n, 3);
    SKYLIT_CHECK_NE(n, 4);
    SKYLIT_CHECK_LT(n, 4);
    SKYLIT_CHECK_LE(n, 3);
    SKYLIT_CHECK_GT(n, 2);
    SKYLIT_CHECK_GE(n, 3);
    // A statement like any other: an if without braces takes it whole.
    if (n == 3) SKYLIT_CHECK_EQ(n, 3);
    else SKYLIT_CHECK_EQ(n, 0);
}

TEST(CheckDeathTest, OperandsOfEveryKindArePrinted) {
    // Floating point with enough digits to tell 0.1 + 0.2 from 0.3.
    const double sum = 0.1 + 0.2;
    EXPECT_DEATH(SKYLIT_CHECK_EQ(sum, 0.3), HasSubstr("(0.30000000000000004 vs 0.29999999999999999)"));
    EXPECT_DEATH(SKYLIT_CHECK_LT(2.5f, 1.0f), HasSubstr("(2.5 vs 1)"));
    // Integers at their extremes, signed and unsigned.
    const auto big = std::numeric_limits<std::uint64_t>::max();
    const auto low = std::numeric_limits<std::int64_t>::min();
    EXPECT_DEATH(SKYLIT_CHECK_EQ(big, 0u), HasSubstr("(18446744073709551615 vs 0)"));
    EXPECT_DEATH(SKYLIT_CHECK_GT(low, 0), HasSubstr("(-9223372036854775808 vs 0)"));
    // Enums as their underlying integer, bools as words.
    EXPECT_DEATH(SKYLIT_CHECK_EQ(Colour::red, Colour::green), HasSubstr("(7 vs 9)"));
    EXPECT_DEATH(SKYLIT_CHECK_EQ(true, false), HasSubstr("(true vs false)"));
    // Pointers as addresses, nullptr as a word.
    const int x = 0;
    const int* p = &x;
    std::ostringstream address;
    address << "(" << static_cast<const void*>(p) << " vs nullptr)";
    EXPECT_DEATH(SKYLIT_CHECK_EQ(p, nullptr), HasSubstr(address.str()));
    // Anything with operator<<; anything else still compares, and says it cannot print.
    EXPECT_DEATH(SKYLIT_CHECK_EQ(Knot{1}, Knot{2}), HasSubstr("(knot #1 vs knot #2)"));
    EXPECT_DEATH(SKYLIT_CHECK_EQ(Opaque{1}, Opaque{2}), HasSubstr("((no operator<<) vs (no operator<<))"));
    // Strings quoted, with their control bytes escaped as in InputError.
    const std::string name = "a\x1b[2Jb";
    EXPECT_DEATH(SKYLIT_CHECK_EQ(name, "ab"), HasSubstr("(\"a\\x1B[2Jb\" vs \"ab\")"));
}

// Integers compare by value: a negative int is below every unsigned value, as written.
TEST(CheckDeathTest, IntegersCompareByValueWhateverTheirSignedness) {
    const int minusOne = -1;
    const std::size_t zero = 0;
    SKYLIT_CHECK_LT(minusOne, zero);
    SKYLIT_CHECK_NE(minusOne, std::numeric_limits<unsigned>::max());
    EXPECT_DEATH(SKYLIT_CHECK_GT(minusOne, zero), HasSubstr("minusOne > zero (-1 vs 0)"));
}

TEST(CheckDeathTest, EachOperandIsEvaluatedOnce) {
    int calls = 0;
    const auto next = [&calls] { return ++calls; };
    SKYLIT_CHECK_LT(next(), 10);
    SKYLIT_CHECK(next() == 2);
    EXPECT_EQ(calls, 2);
    // On failure too: a second evaluation would print 301 or 257.
    EXPECT_DEATH(
        {
            int n = 299;
            int cap = 255;
            SKYLIT_CHECK_LT(++n, ++cap);
        },
        HasSubstr("++n < ++cap (300 vs 256)"));
}

TEST(CheckDeathTest, DcheckIsLiveWithoutNdebug) {
    int calls = 0;
    const auto next = [&calls] { return ++calls; };
    SKYLIT_DCHECK(next() == 1);
    SKYLIT_DCHECK_EQ(next(), 2);
    SKYLIT_DCHECK_NE(next(), 0);
    SKYLIT_DCHECK_LT(next(), 5);
    SKYLIT_DCHECK_LE(next(), 5);
    SKYLIT_DCHECK_GT(next(), 5);
    SKYLIT_DCHECK_GE(next(), 7);
    EXPECT_EQ(calls, 7);
    const int n = 300, cap = 256;
    EXPECT_DEATH(SKYLIT_DCHECK(n < cap), HasSubstr(failure(__LINE__, "n < cap")));
    EXPECT_DEATH(SKYLIT_DCHECK_LT(n, cap), HasSubstr(failure(__LINE__, "n < cap (300 vs 256)")));
    EXPECT_DEATH(SKYLIT_DCHECK_EQ(n, cap), HasSubstr("n == cap (300 vs 256)"));
    EXPECT_DEATH(SKYLIT_DCHECK_GE(cap, n), HasSubstr("cap >= n (256 vs 300)"));
}

}  // namespace
