// The cap on repeated trajectory warnings (TrajectoryLoadOptions::maxWarningsPerKind,
// sim/src/trajectory/common.cpp): a file with more repairs of one kind than the cap keeps
// exactly the cap's messages for that kind, in file order with their lines, plus one
// "... and N more <kind> like these" line (line 0) with N the exact remainder, while
// Trajectory::repairs counts every repair. At or below the cap there is no such line.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "sim/trajectory.h"

using namespace skylit::sim;

namespace {

// skylit's CSV with one good row, then `malformed` rows whose latitude is not a number
// (lines 3 ..), then `duplicates` rows repeating the time of the last good row, then a last
// good row. Each malformed row and each duplicate is one repair of its kind.
std::string csvWith(int malformed, int duplicates) {
    std::string csv = "t_utc,lat_deg,lon_deg,h_m\n2020-01-01T00:00:00Z,1,2,3\n";
    for (int i = 0; i < malformed; ++i) csv += "2020-01-01T00:00:01Z,1.2.3,2,3\n";
    csv += "2020-01-01T00:00:02Z,1,2,3\n";
    for (int i = 0; i < duplicates; ++i) csv += "2020-01-01T00:00:02Z,1,2,3\n";
    csv += "2020-01-01T00:00:03Z,1,2.00001,3\n";
    return csv;
}

long countContaining(const Trajectory& t, const std::string& text) {
    return std::count_if(t.warnings.begin(), t.warnings.end(),
                         [&](const TrajectoryWarning& w) { return w.message.find(text) != std::string::npos; });
}

std::vector<std::string> moreLines(const Trajectory& t) {
    std::vector<std::string> out;
    for (const TrajectoryWarning& w : t.warnings)
        if (w.message.rfind("... and ", 0) == 0) out.push_back(w.message);
    return out;
}

TEST(TrajectoryWarningCap, OverTheCapGivesExactlyTheCapPlusOneCountedLinePerKind) {
    const TrajectoryLoadOptions options;  // the default cap
    ASSERT_EQ(options.maxWarningsPerKind, 20u);
    const Trajectory t = parseTrajectory(csvWith(27, 23), "cap.csv", options);
    ASSERT_EQ(t.objects.size(), 1u);
    EXPECT_EQ(t.objects[0].samples.size(), 3u);
    // Counts stay exact whatever the cap.
    EXPECT_EQ(t.count(RepairKind::Malformed), 27);
    EXPECT_EQ(t.count(RepairKind::Duplicate), 23);
    EXPECT_EQ(t.dropped(), 50);
    // The first 20 messages of each kind are kept, with their lines, in file order.
    EXPECT_EQ(countContaining(t, "'lat_deg' value '1.2.3' is not a number"), 20);
    long expectLine = 3;
    for (const TrajectoryWarning& w : t.warnings) {
        if (w.message.find("is not a number") == std::string::npos) continue;
        EXPECT_EQ(w.line, expectLine++) << w.message;
    }
    const std::vector<std::string> more = moreLines(t);
    ASSERT_EQ(more.size(), 2u) << "one summary line per capped kind";
    EXPECT_EQ(std::count(more.begin(), more.end(), "... and 7 more malformed like these"), 1);
    EXPECT_EQ(std::count(more.begin(), more.end(), "... and 3 more duplicate like these"), 1);
    for (const TrajectoryWarning& w : t.warnings) {
        if (w.message.rfind("... and ", 0) == 0) {
            EXPECT_EQ(w.line, 0) << "a summary concerns the whole file";
        }
    }
    // Nothing else: 20 + 20 kept, 2 summaries, no other warning on this clean file.
    EXPECT_EQ(t.warnings.size(), 42u);
}

TEST(TrajectoryWarningCap, ASmallerCapIsHonouredAndTheRemainderCounted) {
    TrajectoryLoadOptions options;
    options.maxWarningsPerKind = 3;
    const Trajectory t = parseTrajectory(csvWith(10, 4), "cap3.csv", options);
    EXPECT_EQ(t.count(RepairKind::Malformed), 10);
    EXPECT_EQ(t.count(RepairKind::Duplicate), 4);
    EXPECT_EQ(countContaining(t, "is not a number"), 3);
    const std::vector<std::string> more = moreLines(t);
    ASSERT_EQ(more.size(), 2u);
    EXPECT_EQ(std::count(more.begin(), more.end(), "... and 7 more malformed like these"), 1);
    EXPECT_EQ(std::count(more.begin(), more.end(), "... and 1 more duplicate like these"), 1);
    EXPECT_EQ(t.warnings.size(), 3u + 3u + 2u);
}

TEST(TrajectoryWarningCap, AtTheCapThereIsNoSummaryLine) {
    const Trajectory t = parseTrajectory(csvWith(20, 20), "at_cap.csv");
    EXPECT_EQ(t.count(RepairKind::Malformed), 20);
    EXPECT_EQ(t.count(RepairKind::Duplicate), 20);
    EXPECT_TRUE(moreLines(t).empty());
    EXPECT_EQ(t.warnings.size(), 40u);
}

}  // namespace
