// The progress display's text: grouped digits, durations, and a line that fits its width.

#include "drivesweep/report/progress_line.hpp"

#include <gtest/gtest.h>

#include <string>

namespace drivesweep {
namespace {

TEST(ProgressLine, CountsAreGroupedByThousands) {
  EXPECT_EQ(group_digits(0), "0");
  EXPECT_EQ(group_digits(999), "999");
  EXPECT_EQ(group_digits(1000), "1,000");
  EXPECT_EQ(group_digits(2939040), "2,939,040");
  EXPECT_EQ(group_digits(18446744073709551615u), "18,446,744,073,709,551,615");
}

TEST(ProgressLine, DurationsAreInUnitsAPersonReads) {
  EXPECT_EQ(human_duration(0.4), "0 s");
  EXPECT_EQ(human_duration(59.4), "59 s");
  EXPECT_EQ(human_duration(640), "10 min 40 s");  // the "ETA 6.4e+02 s" of the old bar
  EXPECT_EQ(human_duration(3600 + 125), "1 h 02 min");
  EXPECT_EQ(human_duration(2 * 86400 + 5 * 3600 + 59), "2 d 05 h");
  EXPECT_EQ(human_duration(-1), "?");
}

TEST(ProgressLine, TheFullLineHasABarAPercentageTheCountsTheRateAndTheETA) {
  // 1,000,000 of 4,000,000 in 2 s: 500,000/s, 3,000,000 left, 6 s.
  EXPECT_EQ(progress_line(1000000, 4000000, 2.0, 200),
            "[=====               ] 25.0 %  1,000,000 of 4,000,000 designs  500,000/s  ETA 6 s");
}

TEST(ProgressLine, ANarrowTerminalDropsTheETAThenTheRateThenShrinksTheBar) {
  const std::string full = progress_line(1000000, 4000000, 2.0, 200);
  for (std::size_t width = 10; width <= full.size() + 5; ++width) {
    const std::string line = progress_line(1000000, 4000000, 2.0, width);
    EXPECT_LE(line.size(), width) << line;
  }
  EXPECT_EQ(progress_line(1000000, 4000000, 2.0, 70),
            "[=====               ] 25.0 %  1,000,000 of 4,000,000 designs");
  EXPECT_EQ(progress_line(1000000, 4000000, 2.0, 55),
            "[==        ] 25.0 %  1,000,000 of 4,000,000 designs");
  EXPECT_EQ(progress_line(1000000, 4000000, 2.0, 45), "25.0 %  1,000,000 of 4,000,000 designs");
}

TEST(ProgressLine, AFinishedRunShowsNoETA) {
  EXPECT_EQ(progress_line(10, 10, 1.0, 200),
            "[====================] 100.0 %  10 of 10 designs  10/s");
}

// An NLopt search: evaluations of its budget, and the best feasible objective so far, which
// stays after the rate and the ETA have gone.
TEST(ProgressLine, ASearchCountsEvaluationsOfItsBudgetAndShowsTheBestSoFar) {
  const ProgressCount c{1500, 2000, "evaluations", "best time_to_distance_s 1.0143647"};
  // 1,500 of 2,000 in 3 s: 500/s, 500 left, 1 s.
  EXPECT_EQ(progress_line(c, 3.0, 200),
            "[===============     ] 75.0 %  1,500 of 2,000 evaluations  best "
            "time_to_distance_s 1.0143647  500/s  ETA 1 s");
  EXPECT_EQ(progress_line(c, 3.0, 95),
            "[===============     ] 75.0 %  1,500 of 2,000 evaluations  best "
            "time_to_distance_s 1.0143647");
  EXPECT_EQ(progress_line(c, 3.0, 60), "[===============     ] 75.0 %  1,500 of 2,000 evaluations");
}

TEST(ProgressLine, AnUnknownTotalShowsTheCountAndTheRateOnly) {
  // 1,234,567 pairs in 2 s: 617,283.5/s, shown whole; no percentage, bar or ETA without a total.
  EXPECT_EQ(progress_line(ProgressCount{1234567, 0, "(design, scenario) pairs", {}}, 2.0, 200),
            "1,234,567 (design, scenario) pairs  617,283/s");
}

}  // namespace
}  // namespace drivesweep
