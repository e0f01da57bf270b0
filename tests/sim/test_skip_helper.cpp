// SKYLIT_SKIP (tests/common/skip.h): a skip where CI is not "true", a fatal failure that
// keeps the reason where CI=true. The part results are intercepted, so this test itself
// neither skips nor fails.
#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <optional>
#include <string>

#include "skip.h"

namespace {

void skipWithAReason() {
    SKYLIT_SKIP() << "the reason given";
}

// Sets CI for the scope, restores it after.
class ScopedCi {
public:
    explicit ScopedCi(const char* value) {
        if (const char* old = std::getenv("CI")) saved_ = old;
        if (value) ::setenv("CI", value, 1);
        else ::unsetenv("CI");
    }
    ~ScopedCi() {
        if (saved_) ::setenv("CI", saved_->c_str(), 1);
        else ::unsetenv("CI");
    }

private:
    std::optional<std::string> saved_;
};

void runInto(void (*fn)(), ::testing::TestPartResultArray& results) {
    ::testing::ScopedFakeTestPartResultReporter reporter(
        ::testing::ScopedFakeTestPartResultReporter::INTERCEPT_ONLY_CURRENT_THREAD, &results);
    fn();
}

TEST(SkipHelper, FailsWithTheReasonUnderCiTrue) {
    const ScopedCi ci("true");
    ::testing::TestPartResultArray r;
    runInto(skipWithAReason, r);
    ASSERT_EQ(r.size(), 1);
    EXPECT_TRUE(r.GetTestPartResult(0).fatally_failed());
    EXPECT_NE(std::string(r.GetTestPartResult(0).message()).find("the reason given"), std::string::npos)
        << r.GetTestPartResult(0).message();
}

TEST(SkipHelper, SkipsWhereCiIsUnsetOrNotTrue) {
    for (const char* value : {static_cast<const char*>(nullptr), "false", "1", ""}) {
        const ScopedCi ci(value);
        ::testing::TestPartResultArray r;
        runInto(skipWithAReason, r);
        ASSERT_EQ(r.size(), 1);
        EXPECT_TRUE(r.GetTestPartResult(0).skipped()) << (value ? value : "(unset)");
    }
}

}  // namespace
