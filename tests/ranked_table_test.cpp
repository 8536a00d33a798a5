// Tests of ranked_table (src/report/ranked_table.cpp): which columns the ranked table of a run
// has and how each cell is written. The result is built by hand, with metric values chosen so
// that each cell's text can be written out here: parameters to 6 significant digits, metrics
// to 5, "-" where unknown, "yes"/"no" for a yes/no metric, a round-off mismatch as "0".

#include "drivesweep/report/ranked_table.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <string>
#include <vector>

#include "drivesweep/model/metrics.hpp"
#include "drivesweep/sweep/sweep.hpp"
#include "support/study_text.hpp"

namespace drivesweep {
namespace {

using Row = std::vector<std::string>;

// Gearbox and front pulley vary, the rear pulley follows the front one, the current limit is
// fixed; ranked by top speed, with a 16 ft distance and two limits.
const Study& study() {
  static const Study s = test::study_from(R"({
    "parameters": {"gearbox_reduction": [8.123456789, 19], "front_pulley_teeth": [18, 20],
                   "rear_pulley_teeth": {"same_as": "front_pulley_teeth"}, "current_limit_a": 60},
    "constraints": {"limits": [{"metric": "stall_torque_nm", "max": 1},
                               {"metric": "traction_limited_at_stall", "min": 1}]},
    "objective": {"maximize": "top_speed_mph", "distance_ft": 16}})");
  return s;
}

Candidate candidate(std::size_t rank, double gearbox, double pulley, double top_mph) {
  Candidate c;
  c.rank = rank;
  c.design.gearbox_reduction = gearbox;
  c.design.front_pulley_teeth = c.design.rear_pulley_teeth = pulley;
  c.metrics[Metric::top_speed_mph] = top_mph;
  c.metrics[Metric::time_to_distance_s] = 1.234567;
  c.metrics[Metric::pushing_force_robot_n] = 123.456;
  c.metrics[Metric::traction_ratio] = 1.0;
  c.metrics[Metric::max_accel_g] = std::numeric_limits<double>::quiet_NaN();
  c.metrics[Metric::wheel_speed_mismatch_percent] = 1e-14;
  c.metrics[Metric::stall_torque_nm] = 0.436543;
  c.metrics[Metric::traction_limited_at_stall] = 1.0;
  return c;
}

SweepResult three_candidates() {
  SweepResult r;
  r.candidates = {candidate(1, 8.123456789, 18, 19.648341553), candidate(2, 19, 20, 15.5),
                  candidate(3, 19, 18, 12.25)};
  r.candidates[1].metrics[Metric::wheel_speed_mismatch_percent] = 2.5;
  r.candidates[1].metrics[Metric::traction_limited_at_stall] = 0.0;
  r.candidates[2].metrics[Metric::time_to_distance_s] = std::numeric_limits<double>::infinity();
  return r;
}

TEST(RankedTable, HeadersAreRankTheVaryingParametersThenTheKeyMetricsEachOnce) {
  // The objective first, then the time to the distance, the usual trade-offs, the limits'
  // metrics; the fixed current limit is left out, the linked rear pulley is not.
  const Row want{"rank",    "gearbox",    "front pulley T", "rear pulley T",
                 "top mph", "time s",     "push N",         "traction ratio",
                 "accel g", "mismatch %", "stall N m",      "limited at stall"};
  EXPECT_EQ(ranked_table(study(), three_candidates(), 20).headers, want);
}

TEST(RankedTable, CellsAreWrittenToTheirDigitsWithDashesForUnknownValues) {
  const TextTable t = ranked_table(study(), three_candidates(), 20);
  ASSERT_EQ(t.rows.size(), 3u);
  EXPECT_EQ(t.rows[0], (Row{"1", "8.12346", "18", "18", "19.648", "1.2346", "123.46", "1", "-", "0",
                            "0.43654", "yes"}));
  EXPECT_EQ(t.rows[1], (Row{"2", "19", "20", "20", "15.5", "1.2346", "123.46", "1", "-", "2.5",
                            "0.43654", "no"}));
  EXPECT_EQ(t.rows[2][5], "-");  // the distance not reached: an infinite time
}

TEST(RankedTable, ShowsAtMostTopRows) {
  EXPECT_EQ(ranked_table(study(), three_candidates(), 2).rows.size(), 2u);
  EXPECT_EQ(ranked_table(study(), three_candidates(), 0).rows.size(), 0u);
  EXPECT_EQ(ranked_table(study(), SweepResult{}, 20).rows.size(), 0u);
}

TEST(RankedTable, AStudyWithoutADistanceHasNoTimeColumnUnlessItIsTheObjective) {
  const Study speed = test::study_from(
      R"({"parameters": {"gearbox_reduction": [15, 19]}, "objective": {"maximize": "top_speed_mph"}})");
  EXPECT_EQ(
      ranked_table(speed, SweepResult{}, 20).headers,
      (Row{"rank", "gearbox", "top mph", "push N", "traction ratio", "accel g", "mismatch %"}));
}

}  // namespace
}  // namespace drivesweep
