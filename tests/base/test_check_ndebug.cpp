// With NDEBUG, as in a Release build, SKYLIT_DCHECK evaluates nothing and never fails, while
// SKYLIT_CHECK stays on: release builds keep the invariants that are cheap to check. Built
// with NDEBUG whatever the build type; test_check.cpp holds the other half.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#ifndef NDEBUG
#define NDEBUG  // before check.h: its DCHECKs follow NDEBUG where it is first included
#endif
#include "base/check.h"

namespace {

TEST(DcheckWithNdebug, EvaluatesNothingAndNeverFails) {
    int calls = 0;
    const auto next = [&calls] { return ++calls; };
    SKYLIT_DCHECK(next() < 0);
    SKYLIT_DCHECK_EQ(next(), -1);
    SKYLIT_DCHECK_NE(next(), next());
    SKYLIT_DCHECK_LT(next(), -1);
    SKYLIT_DCHECK_LE(next(), -1);
    SKYLIT_DCHECK_GT(next(), 1000);
    SKYLIT_DCHECK_GE(next(), 1000);
    EXPECT_EQ(calls, 0);
}

TEST(DcheckWithNdebugDeathTest, CheckStaysOn) {
    const int n = 300, cap = 256;
    EXPECT_DEATH(SKYLIT_CHECK_LT(n, cap), ::testing::HasSubstr("CHECK failed: n < cap (300 vs 256)"));
    EXPECT_DEATH(SKYLIT_CHECK(n < cap), ::testing::HasSubstr("CHECK failed: n < cap"));
}

}  // namespace
