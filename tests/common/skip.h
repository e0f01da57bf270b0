// SKYLIT_SKIP() << "why": the one way a skylit test skips. Locally it is GTEST_SKIP; with
// CI=true in the environment it is a failure instead, because ctest counts a skipped test
// as passed and a CI run must not go green on tests that never ran (a missing xvfb-run, a
// machine without AVX2). tests/check_no_raw_skip.cmake (a ctest test) fails on any raw
// GTEST_SKIP elsewhere under tests/, and scripts/test.sh fails a CI=true run in which ctest
// reports a skipped test. Header-only; use it in a test body, as GTEST_SKIP.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>

namespace skylit::testing {

// True when skips must fail: the environment has CI=true (as scripts/test.sh reads it).
inline bool skipsFail() {
    const char* ci = std::getenv("CI");
    return ci != nullptr && std::strcmp(ci, "true") == 0;
}

}  // namespace skylit::testing

// GTEST_SKIP() is `return GTEST_MESSAGE_("", kSkip)`; this is the same statement with the
// result type chosen at run time, so the streamed reason reaches the failure as well, and
// it is one statement (safe after an unbraced if).
#define SKYLIT_SKIP()                                                                                                  \
    return ::testing::internal::AssertHelper(::skylit::testing::skipsFail() ? ::testing::TestPartResult::kFatalFailure \
                                                                            : ::testing::TestPartResult::kSkip,        \
                                             __FILE__, __LINE__,                                                       \
                                             ::skylit::testing::skipsFail() ? "skipped, and CI=true makes a skip fail" \
                                                                            : "") = ::testing::Message()
