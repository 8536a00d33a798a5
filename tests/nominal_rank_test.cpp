// The nominal rank of an uncertain run's designs, counted over every design feasible at the
// nominal values (never "beyond the best N"), against a brute force written here: every design
// of the grid in turn through the plain one-design model (compute_metrics) at the nominal
// values, ranked by the objective (rounded to 40 significant bits, test::rounded_to_40_bits),
// the wheel-speed mismatch (in units of 1e-9 %) and grid order.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <tuple>
#include <vector>

#include "drivesweep/model/metrics.hpp"
#include "drivesweep/study/study.hpp"
#include "drivesweep/sweep/evaluator.hpp"
#include "drivesweep/sweep/grid.hpp"
#include "drivesweep/sweep/sweep.hpp"
#include "support/brute_force.hpp"
#include "support/by_hand.hpp"
#include "support/study_text.hpp"

namespace drivesweep {
namespace {

// 360 designs of robust_sweep_test's question, each in 1800 copies that differ only in the
// centre of gravity, which moves the normal loads and nothing that is ranked. On the scenarios'
// slippery floor (friction 0.2) a 30 A design is fastest; at the nominal friction six distinct
// designs beat it, each in every copy: its nominal rank is past 6 x 1800.
Study copied_study() {
  return test::study_from(R"({"name": "copies", "parameters": {
      "gearbox_reduction": [11, 15, 19, 23, 27],
      "front_motor_pulley_teeth": [14, 18],
      "rear_motor_pulley_teeth": [14, 18],
      "front_wheel_diameter_in": [2.5, 3],
      "rear_wheel_diameter_in": [3, 3.5, 4],
      "current_limit_a": [30, 40, 70],
      "cog_from_rear_contact_in": {"from": 1, "to": 45.975, "step": 0.025},
      "cog_to_front_contact_in": 10},
    "constraints": {
      "ride_height": {"rear_radius_minus_front_radius_in": 0.5},
      "wheel_speed_match": {"max_mismatch_percent": 0.5},
      "limits": [{"metric": "traction_ratio", "min": 1.0}]},
    "objective": {"minimize": "time_to_distance_s", "distance_ft": 16},
    "uncertainty": {"parameters": {"friction_coefficient": [0.2],
                                   "drivetrain_efficiency": [0.8, 0.9]}},
    "output": {"top": 5}})");
}

// The feasible designs at the nominal values, best first, as (objective key, mismatch key,
// grid index).
std::vector<std::tuple<double, double, std::uint64_t>> nominal_order(const Study& study) {
  const Grid grid(study);
  const Evaluator evaluator(study);
  std::vector<std::tuple<double, double, std::uint64_t>> order;
  for (std::uint64_t i = 0; i < grid.size(); ++i) {
    Design d;
    grid.design_at(i, d);
    if (evaluator.geometric_verdict(d) != Verdict::feasible) continue;
    const Metrics m = compute_metrics(d, study.simulation, study.distance_m);
    const double t = m[Metric::time_to_distance_s];
    if (!(m[Metric::traction_ratio] >= 1.0) || !std::isfinite(t)) continue;
    order.emplace_back(test::rounded_to_40_bits(t),
                       std::nearbyint(m[Metric::wheel_speed_mismatch_percent] / 1e-9), i);
  }
  std::sort(order.begin(), order.end());
  return order;
}

TEST(NominalRank, IsCountedExactlyBeyondTheNominalTopTenThousand) {
  const Study study = copied_study();
  const auto order = nominal_order(study);
  auto rank_of = [&](std::uint64_t index) -> std::optional<std::size_t> {
    const auto at = std::find_if(order.begin(), order.end(),
                                 [&](const auto& o) { return std::get<2>(o) == index; });
    if (at == order.end()) return std::nullopt;
    return static_cast<std::size_t>(at - order.begin()) + 1;
  };
  for (const bool prune : {true, false}) {
    for (const unsigned jobs : {1u, 2u}) {
      SCOPED_TRACE(testing::Message() << "prune " << prune << ", jobs " << jobs);
      const SweepResult got = test::sweep(study, prune, jobs);
      ASSERT_FALSE(got.candidates.empty());
      const std::optional<std::size_t> pick = rank_of(got.candidates.front().grid_index);
      ASSERT_TRUE(pick.has_value());
      ASSERT_GT(*pick, 10000u) << "the robust pick lies beyond the nominal top 10000";
      for (const Candidate& c : got.candidates) {
        EXPECT_EQ(c.nominal_rank, rank_of(c.grid_index)) << "rank " << c.rank;
      }
    }
  }
}

}  // namespace
}  // namespace drivesweep
