// The belts constraint: the stock belt chosen for a pulley pair (src/sweep/belt_fit.*) and the
// designs it rejects, counted by the pruned plan and by the plain enumeration (--no-prune) alike
// and checked against a nested-loop brute force written here, with its own belt search (every
// stock belt's centre distance by bisection on the closed-form length).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <numbers>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "drivesweep/io/number_format.hpp"
#include "drivesweep/model/metrics.hpp"
#include "drivesweep/report/ranked_table.hpp"
#include "drivesweep/report/results_csv.hpp"
#include "drivesweep/study/study.hpp"
#include "drivesweep/sweep/belt_fit.hpp"
#include "drivesweep/sweep/evaluator.hpp"
#include "drivesweep/sweep/sweep.hpp"
#include "support/brute_force.hpp"
#include "support/study_text.hpp"

namespace drivesweep {
namespace {

// --- an independent belt search -------------------------------------------------------------

double closed_form_length(double big, double small, double c) {
  const double d = big - small;
  return 2.0 * std::sqrt(c * c - d * d) + std::numbers::pi * (big + small) +
         2.0 * d * std::asin(d / c);
}

// Bisection on the closed form over (R + r, L / 2 + |R - r|]; NaN when the pulleys would touch.
double bisected_center_distance(double big, double small, double length) {
  double lo = big + small;
  double hi = length / 2.0 + std::fabs(big - small);
  if (!(closed_form_length(big, small, lo) < length)) return std::nan("");
  for (int i = 0; i < 100; ++i) {
    const double mid = 0.5 * (lo + hi);
    (closed_form_length(big, small, mid) < length ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// Every stock belt in turn (1 to 200 teeth for "any", past any belt these tests need), the
// closest centre distance kept, ties to the shorter.
BeltFit brute_force_fit(const BeltDrive& belt, double teeth_a, double teeth_b) {
  const double pitch_in = belt.pitch_mm / 25.4;
  const double big = std::max(teeth_a, teeth_b) * pitch_in / (2.0 * std::numbers::pi);
  const double small = std::min(teeth_a, teeth_b) * pitch_in / (2.0 * std::numbers::pi);
  std::vector<double> stock = belt.lengths_teeth;
  if (stock.empty()) {
    for (int n = 1; n <= 200; ++n) stock.push_back(n);
  }
  BeltFit best;
  for (const double teeth : stock) {
    const double c = bisected_center_distance(big, small, teeth * pitch_in);
    if (std::isnan(c)) continue;
    const double error = c - belt.center_distance_in;
    if (std::isnan(best.teeth) || std::fabs(error) < std::fabs(best.center_error_in)) {
      best.teeth = teeth;
      best.center_error_in = error;
    }
  }
  best.fits = !std::isnan(best.teeth) && std::fabs(best.center_error_in) <= belt.tolerance_in;
  return best;
}

void expect_same_fit(const BeltDrive& belt, double a, double b) {
  const BeltFit got = fit_belt(belt, a, b);
  const BeltFit want = brute_force_fit(belt, a, b);
  EXPECT_EQ(got.fits, want.fits) << a << " and " << b << " teeth";
  if (std::isnan(want.teeth)) {
    EXPECT_TRUE(std::isnan(got.teeth));
    return;
  }
  EXPECT_EQ(got.teeth, want.teeth) << a << " and " << b << " teeth";
  EXPECT_NEAR(got.center_error_in, want.center_error_in, 1e-12);
}

TEST(BeltFit, ChoosesTheStockBeltABruteForceChooses) {
  BeltDrive listed{.pitch_mm = 5,
                   .center_distance_in = 3.0,
                   .lengths_teeth = {44, 48, 50, 53, 56, 60, 75},
                   .tolerance_in = 0.05};
  BeltDrive any{
      .pitch_mm = 3, .center_distance_in = 2.2, .lengths_teeth = {}, .tolerance_in = 0.01};
  for (double a = 10; a <= 60; a += 3) {
    for (double b = 10; b <= 40; b += 5) {
      expect_same_fit(listed, a, b);
      expect_same_fit(any, a, b);
    }
  }
}

TEST(BeltFit, AHandCheckedHtd5Belt) {
  // 20 and 28 teeth of 5 mm: pitch radii 100 / (2 pi) and 140 / (2 pi) mm, 0.62659 and
  // 0.87723 in. At C = 4 in the belt is 2 sqrt(16 - 0.25064^2) + pi 1.50383 +
  // 2 0.25064 asin(0.25064 / 4) = 7.98428 + 4.72441 + 0.03143 = 12.74012 in = 64.720 teeth of
  // 0.19685 in: the 65-tooth belt is closest.
  const BeltDrive belt{.pitch_mm = 5,
                       .center_distance_in = 4.0,
                       .lengths_teeth = {60, 65, 70},
                       .tolerance_in = 0.05};
  const BeltFit fit = fit_belt(belt, 20, 28);
  EXPECT_EQ(fit.teeth, 65);
  // 0.280 teeth is 0.0551 in of belt, and dL/dC = 2 sqrt(16 - 0.25064^2) / 4 = 1.99607: the
  // centre moves out by 0.0276 in.
  EXPECT_NEAR(fit.center_error_in, 0.0276, 1e-4);
  EXPECT_TRUE(fit.fits);
}

TEST(BeltFit, PassesOverBeltsTooShortToClearThePulleys) {
  // Pulleys of 60 and 40 teeth of 5 mm touch at 3.906 in: no 20-tooth belt reaches round them.
  const BeltDrive belt{
      .pitch_mm = 5, .center_distance_in = 1.0, .lengths_teeth = {20}, .tolerance_in = 10};
  const BeltFit fit = fit_belt(belt, 60, 40);
  EXPECT_TRUE(std::isnan(fit.teeth));
  EXPECT_FALSE(fit.fits);
}

// --- counts: pruned, --no-prune and the brute force --------------------------------------------

constexpr const char* kParameters = R"(
    "gearbox_reduction": 19,
    "front_motor_pulley_teeth": [12, 16, 20, 24],
    "rear_motor_pulley_teeth": {"from": 12, "to": 24, "step": 4},
    "front_pulley_teeth": {"from": 12, "to": 40, "step": 4},
    "rear_pulley_teeth": {"from": 12, "to": 36, "step": 4},
    "front_wheel_diameter_in": {"from": 1.5, "to": 3.5, "step": 0.5},
    "rear_wheel_diameter_in": {"from": 1.5, "to": 4.0, "step": 0.5},
    "current_limit_a": [10, 70])";
constexpr const char* kConstraints = R"(
    "ride_height": {"rear_radius_minus_front_radius_in": 0.5},
    "wheel_speed_match": {"max_mismatch_percent": 3},
    "belts": {
      "front": {"pitch_mm": 5, "center_distance_in": 3.0,
                "lengths_teeth": [44, 48, 50, 53, 56, 60], "tolerance_in": 0.05},
      "rear": {"pitch_mm": 5, "center_distance_in": 3.5, "lengths_teeth": "any",
               "tolerance_in": 0.03}},
    "limits": [{"metric": "traction_ratio", "min": 1.0}])";

Study belt_study() {
  return test::study_from(test::StudyText{.name = "belts",
                                          .parameters = kParameters,
                                          .simulation = std::string(test::kExact5s),
                                          .constraints = kConstraints,
                                          .objective = std::string(test::kFastestTo16Ft),
                                          .top = 500});
}

// The study's designs one by one, in nested loops, each judged here in the counts' order.
Counts brute_force_counts(const Study& study) {
  Counts c = counts_for(study);
  const Belts& belts = *study.constraints.belts;
  std::map<std::tuple<const BeltDrive*, double, double>, bool> fit_of;  // each pair searched once
  auto fits = [&](const std::optional<BeltDrive>& belt, double pulley, double motor_pulley) {
    const auto key = std::make_tuple(&*belt, pulley, motor_pulley);
    const auto at = fit_of.find(key);
    if (at != fit_of.end()) return at->second;
    return fit_of[key] = brute_force_fit(*belt, pulley, motor_pulley).fits;
  };
  for (const double fm : {12.0, 16.0, 20.0, 24.0}) {
    for (double rm = 12; rm <= 24; rm += 4) {
      for (double fp = 12; fp <= 40; fp += 4) {
        for (double rp = 12; rp <= 36; rp += 4) {
          for (double fw = 1.5; fw <= 3.5; fw += 0.5) {
            for (double rw = 1.5; rw <= 4.0; rw += 0.5) {
              for (const double current : {10.0, 70.0}) {
                ++c.total;
                if (std::fabs((rw - fw) / 2.0 - 0.5) > 1e-9) {
                  c.reject({Verdict::ride_height, 0});
                  continue;
                }
                // K = r_w / (G T_pulley / T_motor), eq. (14); the mismatch in percent of K_front.
                const double k_front = fw / 2.0 * 0.0254 / (19.0 * fp / fm);
                const double k_rear = rw / 2.0 * 0.0254 / (19.0 * rp / rm);
                if (100.0 * std::fabs(k_front - k_rear) / k_front > 3.0) {
                  c.reject({Verdict::wheel_speed_match, 0});
                  continue;
                }
                if (!fits(belts.front, fp, fm) || !fits(belts.rear, rp, rm)) {
                  c.reject({Verdict::belt, 0});
                  continue;
                }
                Design d = study.base;
                d.front_motor_pulley_teeth = fm;
                d.rear_motor_pulley_teeth = rm;
                d.front_pulley_teeth = fp;
                d.rear_pulley_teeth = rp;
                d.front_wheel_diameter_in = fw;
                d.rear_wheel_diameter_in = rw;
                d.current_limit_a = current;
                test::count_traction_limited_design(study, d, c);
              }
            }
          }
        }
      }
    }
  }
  return c;
}

void expect_counts(const Counts& want, const Counts& got, const char* run) {
  EXPECT_EQ(got.total, want.total) << run;
  EXPECT_EQ(got.feasible, want.feasible) << run;
  for (const Verdict v : {Verdict::ride_height, Verdict::wheel_speed_match, Verdict::belt,
                          Verdict::limits, Verdict::unreachable}) {
    EXPECT_EQ(got.rejected(v), want.rejected(v)) << run << ": " << to_string(v);
  }
}

TEST(BeltConstraint, PrunedAndPlainCountTheBruteForcesRejections) {
  const Study study = belt_study();
  const Counts want = brute_force_counts(study);
  // The study is one that tells the filters apart: each rejects some designs, some pass all.
  EXPECT_GT(want.rejected(Verdict::belt), 0u);
  EXPECT_GT(want.rejected(Verdict::limits), 0u);
  EXPECT_GT(want.feasible, 0u);
  const SweepResult plain = test::sweep(study, false);
  const SweepResult pruned = test::sweep(study, true);
  expect_counts(want, plain.counts, "--no-prune");
  expect_counts(want, pruned.counts, "pruned");
  EXPECT_EQ(results_csv(study, plain), results_csv(study, pruned));
  EXPECT_EQ(results_csv(study, pruned), results_csv(study, test::sweep(study, true, 3)));
}

TEST(BeltConstraint, RankedDesignsCarryTheirBelts) {
  const Study study = belt_study();
  const SweepResult r = test::sweep(study, true);
  ASSERT_FALSE(r.candidates.empty());
  for (const Candidate& c : r.candidates) {
    const Design& d = c.design;
    const BeltFit front = brute_force_fit(*study.constraints.belts->front, d.front_pulley_teeth,
                                          d.front_motor_pulley_teeth);
    const BeltFit rear = brute_force_fit(*study.constraints.belts->rear, d.rear_pulley_teeth,
                                         d.rear_motor_pulley_teeth);
    EXPECT_EQ(c.metrics[Metric::front_belt_teeth], front.teeth);
    EXPECT_EQ(c.metrics[Metric::rear_belt_teeth], rear.teeth);
    EXPECT_NEAR(c.metrics[Metric::front_belt_center_error_in], front.center_error_in, 1e-12);
    EXPECT_NEAR(c.metrics[Metric::rear_belt_center_error_in], rear.center_error_in, 1e-12);
  }
  // The ranked table shows each design's belts: its last two columns are the brute force's teeth.
  const TextTable t = ranked_table(study, r, r.candidates.size());
  ASSERT_GE(t.headers.size(), 2u);
  EXPECT_EQ(t.headers[t.headers.size() - 2], "front belt T");
  EXPECT_EQ(t.headers.back(), "rear belt T");
  for (std::size_t i = 0; i < r.candidates.size(); ++i) {
    const Design& d = r.candidates[i].design;
    const auto& row = t.rows[i];
    EXPECT_EQ(row[row.size() - 2],
              format_value(brute_force_fit(*study.constraints.belts->front, d.front_pulley_teeth,
                                           d.front_motor_pulley_teeth)
                               .teeth));
    EXPECT_EQ(row.back(),
              format_value(brute_force_fit(*study.constraints.belts->rear, d.rear_pulley_teeth,
                                           d.rear_motor_pulley_teeth)
                               .teeth));
  }
}

// A baseline's metrics are shown whatever its verdict: both belts' metrics are those of its
// pulleys, also when the check stops before the belts or at a front belt that does not fit.
TEST(BeltConstraint, MetricsShownWithAnyVerdictCarryBothBelts) {
  const Study study = belt_study();
  const Belts& belts = *study.constraints.belts;
  const Evaluator evaluator(study);
  struct Case {
    Verdict verdict;
    double front_wheel, rear_wheel, front_pulley, rear_pulley, front_motor, rear_motor;
  };
  // 2.5 in wheels both miss the ride height; 2.5 and 3.5 in ones meet it, and with 12/40 front
  // and 12/56 rear teeth the same K (1.25 * 12 / 40 = 1.75 * 12 / 56 in), but the front pair
  // takes no stock belt at 3.0 in (the brute force says so below).
  for (const Case& c : {Case{Verdict::ride_height, 2.5, 2.5, 20, 28, 20, 20},
                        Case{Verdict::belt, 2.5, 3.5, 40, 56, 12, 12}}) {
    Design d = study.base;
    d.front_wheel_diameter_in = c.front_wheel;
    d.rear_wheel_diameter_in = c.rear_wheel;
    d.front_pulley_teeth = c.front_pulley;
    d.rear_pulley_teeth = c.rear_pulley;
    d.front_motor_pulley_teeth = c.front_motor;
    d.rear_motor_pulley_teeth = c.rear_motor;
    const BeltFit front = brute_force_fit(*belts.front, c.front_pulley, c.front_motor);
    const BeltFit rear = brute_force_fit(*belts.rear, c.rear_pulley, c.rear_motor);
    if (c.verdict == Verdict::belt) {
      ASSERT_FALSE(front.fits);
    }
    const Evaluation e = evaluator.evaluate_with_metrics(d);
    EXPECT_EQ(e.verdict, c.verdict);
    EXPECT_EQ(e.metrics[Metric::front_belt_teeth], front.teeth);
    EXPECT_EQ(e.metrics[Metric::rear_belt_teeth], rear.teeth);
    EXPECT_NEAR(e.metrics[Metric::front_belt_center_error_in], front.center_error_in, 1e-12);
    EXPECT_NEAR(e.metrics[Metric::rear_belt_center_error_in], rear.center_error_in, 1e-12);
  }
}

}  // namespace
}  // namespace drivesweep
