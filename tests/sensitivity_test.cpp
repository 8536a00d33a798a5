// Tests of the sensitivity table (src/report/sensitivity.cpp). Expected values come from direct
// compute_metrics calls on the changed designs written out here, the constraint check and the
// ranking rule are re-implemented plainly, and two values follow from the spec's formulas
// alone: top speed is proportional to the speed factor (eq. 66, 72), and a design that is
// traction-limited at stall accelerates at mu g (eq. 49, 68).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <string_view>
#include <tuple>
#include <vector>

#include "drivesweep/model/metrics.hpp"
#include "drivesweep/sweep/sensitivity.hpp"
#include "drivesweep/sweep/sweep.hpp"
#include "support/by_hand.hpp"
#include "support/study_text.hpp"

namespace drivesweep {
namespace {

constexpr double kMetresPerFoot = 0.3048;

constexpr std::string_view kStudy = R"({
  "parameters": {
    "front_pulley_teeth": {"from": 12, "to": 40, "step": 1},
    "rear_pulley_teeth": {"from": 12, "to": 40, "step": 1},
    "front_wheel_diameter_in": [2, 2.5, 3],
    "rear_wheel_diameter_in": [3, 3.5, 4],
    "current_limit_a": [60, 80, 100]
  },
  "constraints": {
    "ride_height": {"rear_radius_minus_front_radius_in": 0.5},
    "wheel_speed_match": {"max_mismatch_percent": 0.5},
    "limits": [{"metric": "traction_ratio", "min": 1.0}]
  },
  "objective": {"minimize": "time_to_distance_s", "distance_ft": 16},
  "output": {"top": 8},
  "report": {"sensitivity": {"friction_coefficient": [0.7, 1.1],
                             "drivetrain_efficiency": [0.7, 0.9],
                             "speed_factor": [0.8, 0.9]}}
})";

struct Fixture {
  Study study = test::study_from(kStudy, "t.json");
  SweepResult result;
  SensitivityTable table;
  Fixture() {
    SweepOptions o;
    o.jobs = 2;
    o.top = study.top;
    result = run_sweep(study, o);
    table = compute_sensitivity(study, result.candidates);
  }
};

const Fixture& fixture() {
  static const Fixture f;
  return f;
}

struct Change {
  double Design::*member;
  double value;
};
// The order the table's cases follow: parameter_table order (friction, speed factor,
// efficiency), low then high.
const std::vector<Change> kChanges{
    {&Design::friction_coefficient, 0.7},  {&Design::friction_coefficient, 1.1},
    {&Design::speed_factor, 0.8},          {&Design::speed_factor, 0.9},
    {&Design::drivetrain_efficiency, 0.7}, {&Design::drivetrain_efficiency, 0.9}};

Metrics direct(const Study& s, Design d, const Change& c) {
  d.*c.member = c.value;
  return compute_metrics(d, s.simulation, 16 * kMetresPerFoot);
}

// The ranking's tie rule: objectives equal to 40 bits of mantissa tie (designs #1-#3 reach the
// same K_sys with other parts and differ by round-off only).
using test::rounded_to_40_bits;

// The study's one limit and its objective, checked plainly (the geometry does not change).
bool meets_constraints(const Metrics& m) {
  return m[Metric::traction_ratio] >= 1.0 && std::isfinite(m[Metric::time_to_distance_s]);
}

TEST(Sensitivity, OneRowPerRankedDesignAndTwoCasesPerRange) {
  const Fixture& f = fixture();
  ASSERT_EQ(f.result.candidates.size(), 8u);
  ASSERT_EQ(f.table.rows.size(), 8u);
  for (std::size_t i = 0; i < f.table.rows.size(); ++i) {
    EXPECT_EQ(f.table.rows[i].rank, i + 1);
    EXPECT_EQ(f.table.rows[i].cases.size(), kChanges.size());
  }
}

TEST(Sensitivity, OneDesignMatchesDirectEvaluations) {
  const Fixture& f = fixture();
  const Candidate& pick = f.result.candidates.front();
  const SensitivityRow& row = f.table.rows.front();
  EXPECT_EQ(row.rank, 1u);
  EXPECT_EQ(row.grid_index, pick.grid_index);
  EXPECT_EQ(row.objective, pick.metrics[Metric::time_to_distance_s]);
  ASSERT_EQ(row.cases.size(), kChanges.size());
  for (std::size_t k = 0; k < kChanges.size(); ++k) {
    const Metrics want = direct(f.study, pick.design, kChanges[k]);
    const SensitivityCase& got = row.cases[k];
    EXPECT_EQ(got.value, kChanges[k].value) << k;
    EXPECT_EQ(got.objective, want[Metric::time_to_distance_s]) << k;
    for (std::size_t m = 0; m < kMetricCount; ++m) {
      const double w = want.values[m];
      if (std::isnan(w)) {
        EXPECT_TRUE(std::isnan(got.metrics.values[m])) << k << " metric " << m;
      } else {
        EXPECT_EQ(got.metrics.values[m], w) << k << " metric " << m;
      }
    }
    EXPECT_EQ(got.verdict == Verdict::feasible, meets_constraints(want)) << k;
  }
}

TEST(Sensitivity, ValuesFollowTheSpecsFormulas) {
  const Fixture& f = fixture();
  const Candidate& pick = f.result.candidates.front();
  const SensitivityRow& row = f.table.rows.front();
  const double top = pick.metrics[Metric::top_speed_mph];
  // omega_NL = Kv V s 2 pi / 60: the top speed scales with the speed factor s (nominal 0.85).
  EXPECT_NEAR(row.cases[2].metrics[Metric::top_speed_mph], top * 0.8 / 0.85, 1e-12 * top);
  EXPECT_NEAR(row.cases[3].metrics[Metric::top_speed_mph], top * 0.9 / 0.85, 1e-12 * top);
  // The pick is traction-limited at stall (ratio >= 1): it accelerates at mu g while it is.
  ASSERT_GE(pick.metrics[Metric::traction_ratio], 1.1);
  EXPECT_NEAR(row.cases[0].metrics[Metric::max_accel_g], 0.7, 1e-12);
  EXPECT_NEAR(row.cases[1].metrics[Metric::max_accel_g], 1.1, 1e-12);
  // Less grip, slower; more grip (still traction-limited), faster.
  EXPECT_GT(row.cases[0].objective, row.objective);
  EXPECT_LT(row.cases[1].objective, row.objective);
}

TEST(Sensitivity, RanksFollowThePlainRule) {
  const Fixture& f = fixture();
  for (std::size_t k = 0; k < kChanges.size(); ++k) {
    // (fails a constraint, objective, nominal rank) for each design, sorted.
    std::vector<std::tuple<bool, double, std::size_t>> order;
    for (const Candidate& c : f.result.candidates) {
      const Metrics m = direct(f.study, c.design, kChanges[k]);
      order.emplace_back(!meets_constraints(m), rounded_to_40_bits(m[Metric::time_to_distance_s]),
                         c.rank);
    }
    std::sort(order.begin(), order.end());
    // Objectives within the stated tolerance of a run's first tie: the run keeps nominal order.
    for (std::size_t begin = 0; begin < order.size() && !std::get<0>(order[begin]);) {
      std::size_t end = begin + 1;
      const double first = std::get<1>(order[begin]);
      while (end < order.size() && !std::get<0>(order[end]) &&
             std::get<1>(order[end]) - first <= 1e-5 * std::fabs(first)) {
        ++end;
      }
      std::sort(order.begin() + static_cast<std::ptrdiff_t>(begin),
                order.begin() + static_cast<std::ptrdiff_t>(end),
                [](const auto& a, const auto& b) { return std::get<2>(a) < std::get<2>(b); });
      begin = end;
    }
    for (std::size_t place = 0; place < order.size(); ++place) {
      const std::size_t nominal = std::get<2>(order[place]);
      const SensitivityRow& row = f.table.rows[nominal - 1];
      EXPECT_EQ(row.cases[k].rank, place + 1) << "change " << k << ", nominal #" << nominal;
    }
  }
}

TEST(Sensitivity, WorstCaseIsOverTheNominalAndEveryChange) {
  const Fixture& f = fixture();
  for (const SensitivityRow& row : f.table.rows) {
    double worst = row.objective;
    std::size_t worst_rank = row.rank;
    for (const SensitivityCase& c : row.cases) {
      worst = std::max(worst, c.objective);
      worst_rank = std::max(worst_rank, c.rank);
    }
    EXPECT_EQ(row.worst_objective, worst) << "#" << row.rank;
    EXPECT_EQ(row.worst_rank, worst_rank) << "#" << row.rank;
    // Friction 0.7 slows every traction-limited design most.
    ASSERT_LT(row.worst_objective_case, row.cases.size());
    EXPECT_EQ(row.cases[row.worst_objective_case].parameter->name, "friction_coefficient");
    EXPECT_EQ(row.cases[row.worst_objective_case].value, 0.7);
  }
}

// Two designs: 19:1 at 32 A is traction-limited with little margin (traction ratio 1.04; the
// current that just breaks traction is 30.65 A) and the faster; 40:1 has ratio 2.2. At mu = 1.1
// (and at efficiency 0.7) the 19:1 design can no longer break traction: it fails the limit and
// ranks after the 40:1 design although it is still faster.
TEST(Sensitivity, ADesignThatBreaksALimitRanksAfterThoseThatDoNot) {
  const Study study = test::study_from(R"({
    "parameters": {"gearbox_reduction": [19, 40], "current_limit_a": 32},
    "constraints": {"limits": [{"metric": "traction_ratio", "min": 1.0}]},
    "objective": {"minimize": "time_to_distance_s", "distance_ft": 16},
    "report": {"sensitivity": {"friction_coefficient": [0.7, 1.1],
                               "drivetrain_efficiency": [0.7, 0.9]}}})",
                                       "t.json");
  SweepOptions o;
  o.top = 2;
  const SweepResult r = run_sweep(study, o);
  ASSERT_EQ(r.candidates.size(), 2u);
  ASSERT_EQ(r.candidates[0].design.gearbox_reduction, 19.0);
  ASSERT_NEAR(r.candidates[0].metrics[Metric::traction_ratio], 32 / 30.649664825844773, 1e-9);
  const SensitivityTable t = compute_sensitivity(study, r.candidates);
  const SensitivityCase& mu_high = t.rows[0].cases[1];
  ASSERT_EQ(mu_high.value, 1.1);
  EXPECT_EQ(mu_high.verdict, Verdict::limits);
  EXPECT_LT(mu_high.objective, t.rows[1].cases[1].objective);  // still the faster
  EXPECT_EQ(mu_high.rank, 2u);
  EXPECT_EQ(t.rows[1].cases[1].rank, 1u);
  const SensitivityCase& eta_low = t.rows[0].cases[2];
  ASSERT_EQ(eta_low.value, 0.7);
  EXPECT_EQ(eta_low.verdict, Verdict::limits);
  EXPECT_EQ(eta_low.rank, 2u);
  EXPECT_EQ(t.rows[0].worst_rank, 2u);
  EXPECT_EQ(t.rows[0].cases[0].verdict, Verdict::feasible);  // mu = 0.7: more margin
}

// physical-sweep's tie at the traction bound, on a smaller grid: at a changed efficiency or
// winding resistance the tied designs' times move apart by far less than the stated tolerance
// (1e-5, relative), which is a tie, not a rank change; a design is passed only by one better by
// more than it.
TEST(Sensitivity, ADifferenceBelowTheToleranceIsATieNotARankChange) {
  const Study study = test::study_from(R"({"model": "physical", "parameters": {
      "gearbox_reduction": [19], "front_motor_pulley_teeth": 30,
      "rear_motor_pulley_teeth": {"same_as": "front_motor_pulley_teeth"},
      "front_pulley_teeth": {"from": 12, "to": 21, "step": 1},
      "rear_pulley_teeth": {"from": 18, "to": 27, "step": 1},
      "front_wheel_diameter_in": {"from": 2, "to": 3.5, "step": 0.25},
      "rear_wheel_diameter_in": {"from": 2.5, "to": 4, "step": 0.25},
      "current_limit_a": {"from": 60, "to": 100, "step": 20},
      "motor_resistance_ohm": 0.035, "motor_no_load_current_a": 1.8,
      "battery_resistance_ohm": [0.015, 0.040], "motors_per_side": [1, 2]},
    "simulation": {"method": "exact", "time_step_s": 0.02, "total_time_s": 5},
    "constraints": {
      "ride_height": {"rear_radius_minus_front_radius_in": 0.5},
      "wheel_speed_match": {"max_mismatch_percent": 0.5},
      "limits": [{"metric": "traction_ratio", "min": 1.0}]},
    "objective": {"minimize": "time_to_distance_s", "distance_ft": 16},
    "output": {"top": 20},
    "report": {"sensitivity": {"drivetrain_efficiency": [0.7, 0.9],
                               "motor_resistance_ohm": [0.025, 0.050]}}})");
  SweepOptions o;
  o.top = study.top;
  const SweepResult result = run_sweep(study, o);
  const SensitivityTable t = compute_sensitivity(study, result.candidates);
  constexpr double kTolerance = 1e-5;
  bool below_tolerance_swap = false;  // what the rank key alone would have called a change
  for (std::size_t k = 0; k < t.ranges.size() * 2; ++k) {
    for (const SensitivityRow& a : t.rows) {
      for (const SensitivityRow& b : t.rows) {
        const SensitivityCase& ca = a.cases[k];
        const SensitivityCase& cb = b.cases[k];
        if (a.rank >= b.rank || ca.verdict != Verdict::feasible ||
            cb.verdict != Verdict::feasible) {
          continue;
        }
        const double gain = ca.objective - cb.objective;  // b faster than a by this much
        if (gain > 0 && gain <= kTolerance * ca.objective &&
            rounded_to_40_bits(cb.objective) < rounded_to_40_bits(ca.objective)) {
          below_tolerance_swap = true;
        }
        if (cb.rank < ca.rank) {
          EXPECT_GT(gain, kTolerance * ca.objective)
              << "change " << k << ": #" << b.rank << " passes #" << a.rank;
        }
      }
    }
  }
  EXPECT_TRUE(below_tolerance_swap);
}

}  // namespace
}  // namespace drivesweep
