// The NLopt search on a match study (its limits on the match's metrics) against the grid on the
// same study, the reference: a discrete study's buildable search is exact, so the two give the
// same counts and the same ranking.

#include <gtest/gtest.h>

#include <string>

#include "drivesweep/search/search.hpp"
#include "drivesweep/study/study_loader.hpp"
#include "drivesweep/sweep/sweep.hpp"
#include "support/study_text.hpp"

namespace drivesweep {
namespace {

std::string match_question(const std::string& search) {
  return R"({"model": "physical",
    "parameters": {"front_pulley_teeth": {"from": 12, "to": 40, "step": 1},
      "rear_pulley_teeth": {"from": 12, "to": 40, "step": 1},
      "front_wheel_diameter_in": {"from": 1.5, "to": 4.5, "step": 0.5},
      "rear_wheel_diameter_in": {"from": 1.5, "to": 4.5, "step": 0.5},
      "current_limit_a": [40, 80], "motors_per_side": [1, 2],
      "motor_resistance_ohm": 0.035, "motor_no_load_current_a": 1.8,
      "battery_resistance_ohm": 0.015,
      "motor_winding_to_case_k_per_w": 0.5, "motor_case_to_ambient_k_per_w": 4,
      "motor_heat_capacity_j_per_k": 20, "motor_case_heat_capacity_j_per_k": 90,
      "motor_max_winding_temperature_c": 120, "battery_capacity_mah": 1300,
      "wheelbase_in": 8, "track_width_in": 12},
    "match": {"duration_s": 60, "cycle": [{"sprint_ft": 16}, {"push_s": 3},
                                          {"turn_deg": 180}, {"rest_s": 2}]},
    "constraints": {
      "ride_height": {"rear_radius_minus_front_radius_in": 0.5},
      "wheel_speed_match": {"max_mismatch_percent": 0.5},
      "limits": [{"metric": "traction_ratio", "min": 1.0},
                 {"metric": "match_peak_winding_temperature_c", "max": 60},
                 {"metric": "match_battery_used_fraction", "max": 0.2}]},
    "objective": {"minimize": "time_to_distance_s", "distance_ft": 16,
                  "then": {"minimize": "match_peak_winding_temperature_c"}},
    "search": {"method": ")" +
         search + R"("}})";
}

TEST(MatchSearch, TheNloptSearchOnAMatchStudyMatchesTheGrid) {
  const Study g = test::study_from(match_question("grid"), "grid.json");
  const Study s = test::study_from(match_question("nlopt"), "nlopt.json");
  SweepOptions go;
  go.jobs = 2;
  const SweepResult grid = run_sweep(g, go);
  const SearchResult search = run_search(s, SearchRunOptions{});
  // The match's limits bind: they reject designs the sprint alone would keep.
  ASSERT_GT(grid.counts.feasible, 0u);
  ASSERT_GT(grid.counts.by_limit.size(), 2u);
  EXPECT_GT(grid.counts.by_limit[1] + grid.counts.by_limit[2], 0u);
  EXPECT_EQ(search.sweep.counts.total, grid.counts.total);
  EXPECT_EQ(search.sweep.counts.feasible, grid.counts.feasible);
  EXPECT_EQ(search.sweep.counts.by_verdict, grid.counts.by_verdict);
  ASSERT_EQ(search.sweep.candidates.size(), grid.candidates.size());
  for (std::size_t i = 0; i < grid.candidates.size(); ++i) {
    EXPECT_EQ(search.sweep.candidates[i].grid_index, grid.candidates[i].grid_index)
        << "rank " << i + 1;
  }
}

}  // namespace
}  // namespace drivesweep
